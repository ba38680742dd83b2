// The search engines share one state store (states as bitsets in a flat arena, open-addressing
// hash index, parent links) and one successor generator (each action is triggered by its rarest
// precondition fact, so a state only tests actions whose trigger fact is true).
#include "task/search.hpp"

#include "task/heuristic.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <queue>

namespace srp::task {

const char* to_string(Planner p) {
  switch (p) {
    case Planner::BFS: return "bfs";
    case Planner::AStar: return "astar";
    case Planner::GBFS: return "gbfs";
  }
  return "?";
}

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::NodeLimit: return "node_limit";
    case SearchStatus::TimeLimit: return "time_limit";
  }
  return "?";
}

namespace {

class StateStore {
 public:
  explicit StateStore(size_t words) : words_(words) { index_.assign(1 << 16, -1); }
  size_t size() const { return parent_.size(); }
  const uint64_t* state(int id) const { return &arena_[size_t(id) * words_]; }
  int parent(int id) const { return parent_[size_t(id)]; }
  int via(int id) const { return via_[size_t(id)]; }
  // Returns (id, inserted).
  std::pair<int, bool> insert(const uint64_t* s, int parent, int via) {
    if (parent_.size() * 2 >= index_.size()) grow();
    size_t slot = hash(s) & (index_.size() - 1);
    while (index_[slot] >= 0) {
      if (std::equal(s, s + words_, state(index_[slot]))) return {index_[slot], false};
      slot = (slot + 1) & (index_.size() - 1);
    }
    const int id = int(parent_.size());
    index_[slot] = id;
    arena_.insert(arena_.end(), s, s + words_);
    parent_.push_back(parent);
    via_.push_back(via);
    return {id, true};
  }
  void relink(int id, int parent, int via) {
    parent_[size_t(id)] = parent;
    via_[size_t(id)] = via;
  }

 private:
  size_t hash(const uint64_t* s) const {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (size_t i = 0; i < words_; ++i) {
      h ^= s[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
    }
    return size_t(h ^ (h >> 33));
  }
  void grow() {
    std::vector<int> bigger(index_.size() * 2, -1);
    for (size_t id = 0; id < parent_.size(); ++id) {
      size_t slot = hash(state(int(id))) & (bigger.size() - 1);
      while (bigger[slot] >= 0) slot = (slot + 1) & (bigger.size() - 1);
      bigger[slot] = int(id);
    }
    index_.swap(bigger);
  }
  size_t words_;
  std::vector<uint64_t> arena_;
  std::vector<int> index_, parent_, via_;
};

class Successors {
 public:
  explicit Successors(const GroundTask& t) : task_(t) {
    std::vector<int> uses(t.facts.size(), 0);
    for (const auto& a : t.actions)
      for (int f : a.pre) ++uses[size_t(f)];
    by_trigger_.resize(t.facts.size());
    for (size_t a = 0; a < t.actions.size(); ++a) {
      const auto& pre = t.actions[a].pre;
      if (pre.empty()) {
        always_.push_back(int(a));
        continue;
      }
      int best = pre[0];
      for (int f : pre)
        if (uses[size_t(f)] < uses[size_t(best)]) best = f;
      by_trigger_[size_t(best)].push_back(int(a));
    }
  }
  // Fills `out` (cleared) with the applicable actions, in increasing action index (determinism).
  void applicable(const uint64_t* s, size_t words, std::vector<int>& out) const {
    out.clear();
    for (int a : always_) out.push_back(a);
    for (size_t w = 0; w < words; ++w)
      for (uint64_t bits = s[w]; bits; bits &= bits - 1) {
        const size_t f = w * 64 + size_t(__builtin_ctzll(bits));
        for (int a : by_trigger_[f])
          if (holds_all(s, task_.actions[size_t(a)].pre)) out.push_back(a);
      }
    std::sort(out.begin(), out.end());
  }
  static bool holds_all(const uint64_t* s, const std::vector<int>& facts) {
    for (int f : facts)
      if (!(s[size_t(f) >> 6] >> (size_t(f) & 63) & 1)) return false;
    return true;
  }

 private:
  const GroundTask& task_;
  std::vector<std::vector<int>> by_trigger_;
  std::vector<int> always_;
};

void apply(const GroundAction& a, const uint64_t* from, uint64_t* to, size_t words) {
  std::copy(from, from + words, to);
  for (int f : a.del) to[size_t(f) >> 6] &= ~(uint64_t(1) << (size_t(f) & 63));
  for (int f : a.add) to[size_t(f) >> 6] |= uint64_t(1) << (size_t(f) & 63);
}

struct Clock {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

std::vector<int> extract(const StateStore& store, int id) {
  std::vector<int> plan;
  for (; store.parent(id) >= 0; id = store.parent(id)) plan.push_back(store.via(id));
  std::reverse(plan.begin(), plan.end());
  return plan;
}

bool starts_with_any(const std::string& name, const std::vector<std::string>& prefixes) {
  for (const auto& p : prefixes)
    if (name.compare(0, p.size(), p) == 0) return true;
  return false;
}

// The search over the task without the forbidden actions (so that the heuristic does not count on
// them either); the plan's indices are mapped back to `task`'s.
SearchResult search_without_forbidden(const GroundTask& task, const SearchOptions& options) {
  GroundTask allowed = task;
  allowed.actions.clear();
  std::vector<int> original;
  for (size_t a = 0; a < task.actions.size(); ++a)
    if (!starts_with_any(task.action_name(task.actions[a]), options.forbidden)) {
      allowed.actions.push_back(task.actions[a]);
      original.push_back(int(a));
    }
  SearchOptions rest = options;
  rest.forbidden.clear();
  SearchResult r = search(allowed, rest);
  for (int& a : r.plan) a = original[size_t(a)];
  return r;
}

}  // namespace

SearchResult search(const GroundTask& task, const SearchOptions& options) {
  if (!options.forbidden.empty()) return search_without_forbidden(task, options);
  const Clock clock;
  SearchResult r;
  const size_t words = std::max<size_t>(1, (task.facts.size() + 63) / 64);
  StateStore store(words);
  const Successors succ(task);
  std::vector<uint64_t> init(words, 0), next(words, 0);
  for (int f : task.init) init[size_t(f) >> 6] |= uint64_t(1) << (size_t(f) & 63);
  auto is_goal = [&](const uint64_t* s) { return Successors::holds_all(s, task.goal); };
  auto out_of_time = [&] { return options.time_limit_s > 0 && clock.seconds() > options.time_limit_s; };
  auto finish = [&](SearchStatus st, int goal_id) {
    r.status = st;
    if (st == SearchStatus::Solved) r.plan = extract(store, goal_id);
    r.generated = store.size();
    r.seconds = clock.seconds();
    return r;
  };
  store.insert(init.data(), -1, -1);
  if (is_goal(init.data())) return finish(SearchStatus::Solved, 0);
  std::vector<int> applicable;
  std::vector<char> forbidden_at_root(task.actions.size(), 0);
  for (size_t a = 0; a < task.actions.size() && !options.forbidden_first.empty(); ++a)
    for (const auto& text : options.forbidden_first)
      if (task.action_name(task.actions[a]) == text) forbidden_at_root[a] = 1;
  // The applicable actions of state `id`, without the forbidden first actions at the root.
  auto expand = [&](int id) {
    succ.applicable(store.state(id), words, applicable);
    if (id == 0 && !options.forbidden_first.empty())
      applicable.erase(std::remove_if(applicable.begin(), applicable.end(), [&](int a) { return forbidden_at_root[size_t(a)] != 0; }),
                       applicable.end());
  };

  if (options.planner == Planner::BFS) {
    // Goal test at generation: the first goal state generated lies at the smallest depth.
    std::deque<int> open{0};
    while (!open.empty()) {
      const int id = open.front();
      open.pop_front();
      ++r.expanded;
      if ((r.expanded & 255) == 0 && out_of_time()) return finish(SearchStatus::TimeLimit, -1);
      expand(id);
      for (int a : applicable) {
        apply(task.actions[size_t(a)], store.state(id), next.data(), words);
        const auto [nid, fresh] = store.insert(next.data(), id, a);
        if (!fresh) continue;
        if (is_goal(store.state(nid))) return finish(SearchStatus::Solved, nid);
        if (options.max_nodes && store.size() >= options.max_nodes) return finish(SearchStatus::NodeLimit, -1);
        open.push_back(nid);
      }
    }
    return finish(SearchStatus::Unsolvable, -1);
  }

  // Best-first: A* (f = g + h) or GBFS (f = h); ties broken by smaller h, then older node (FIFO).
  RelaxedHeuristic h(task, RelaxedHeuristic::Kind::FF);
  const bool astar = options.planner == Planner::AStar;
  struct Entry {
    int f, h, g;
    long order;
    int id;
    bool operator<(const Entry& o) const {  // priority_queue pops the largest
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return order > o.order;
    }
  };
  std::priority_queue<Entry> open;
  std::vector<int> g_of{0}, h_of;
  std::vector<char> closed{0};
  long order = 0;
  const int h0 = h.evaluate(init.data());
  h_of.push_back(h0);
  if (h0 >= RelaxedHeuristic::kDeadEnd) return finish(SearchStatus::Unsolvable, -1);
  open.push({astar ? h0 : h0, h0, 0, order++, 0});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.g > g_of[size_t(e.id)] || (closed[size_t(e.id)] && e.g >= g_of[size_t(e.id)])) continue;
    if (is_goal(store.state(e.id))) return finish(SearchStatus::Solved, e.id);
    closed[size_t(e.id)] = 1;
    ++r.expanded;
    if ((r.expanded & 63) == 0 && out_of_time()) return finish(SearchStatus::TimeLimit, -1);
    expand(e.id);
    for (int a : applicable) {
      apply(task.actions[size_t(a)], store.state(e.id), next.data(), words);
      const int g = e.g + 1;
      const auto [nid, fresh] = store.insert(next.data(), e.id, a);
      if (fresh) {
        g_of.push_back(g);
        closed.push_back(0);
        h_of.push_back(h.evaluate(store.state(nid)));
        if (options.max_nodes && store.size() >= options.max_nodes) return finish(SearchStatus::NodeLimit, -1);
      } else if (g < g_of[size_t(nid)] && astar) {
        g_of[size_t(nid)] = g;  // a cheaper path: relink and reopen
        closed[size_t(nid)] = 0;
        store.relink(nid, e.id, a);
      } else {
        continue;
      }
      const int hv = h_of[size_t(nid)];
      if (hv >= RelaxedHeuristic::kDeadEnd) continue;
      open.push({astar ? g + hv : hv, hv, g, order++, nid});
    }
  }
  return finish(SearchStatus::Unsolvable, -1);
}

}  // namespace srp::task
