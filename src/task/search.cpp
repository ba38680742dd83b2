// Breadth-first and eager best-first search (A*, GBFS) over the shared state space
// (search_space.hpp); the lazy search is in search_lazy.cpp. Limits are checked at every
// generated state, so that one expansion of a large state cannot run far past them.
#include "task/search.hpp"

#include "task/heuristic.hpp"
#include "task/search_space.hpp"

#include <algorithm>
#include <deque>
#include <new>
#include <queue>

namespace srp::task {

const char* to_string(Planner p) {
  switch (p) {
    case Planner::BFS: return "bfs";
    case Planner::AStar: return "astar";
    case Planner::GBFS: return "gbfs";
    case Planner::Lazy: return "lazy";
  }
  return "?";
}

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::NodeLimit: return "node_limit";
    case SearchStatus::TimeLimit: return "time_limit";
    case SearchStatus::MemoryLimit: return "memory_limit";
  }
  return "?";
}

namespace detail {

bool Limits::out_of_time(size_t counter) const { return (counter & 15) == 0 && deadline.passed(); }

bool Limits::out_of_memory(size_t bytes) const { return options.max_state_bytes && bytes > options.max_state_bytes; }

bool Limits::out_of_nodes(size_t stored) const { return options.max_nodes && stored >= options.max_nodes; }

long plan_cost(const GroundTask& task, const std::vector<int>& plan) {
  long c = 0;
  for (int a : plan) c += task.actions[size_t(a)].cost;
  return c;
}

}  // namespace detail

namespace {

using namespace detail;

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
  if (!rest.started) rest.started = std::chrono::steady_clock::now();
  SearchResult r = search(allowed, rest);
  for (int& a : r.plan) a = original[size_t(a)];
  return r;
}

// Which actions may not be the plan's first (SearchOptions::forbidden_first), by index.
std::vector<char> forbidden_at_root(const GroundTask& task, const SearchOptions& options) {
  std::vector<char> out(task.actions.size(), 0);
  for (size_t a = 0; a < task.actions.size() && !options.forbidden_first.empty(); ++a)
    for (const auto& text : options.forbidden_first)
      if (task.action_name(task.actions[a]) == text) out[a] = 1;
  return out;
}

void breadth_first(const GroundTask& task, const Limits& limits, Space& sp, const std::vector<char>& no_root, SearchResult& r) {
  std::deque<int> open;
  auto finish = [&](SearchStatus st, int goal_id) {
    r.status = st;
    if (st == SearchStatus::Solved) r.plan = extract(sp.store, goal_id);
    r.generated = sp.store.size();
    r.memory_bytes = sp.store.bytes() + open.size() * sizeof(int);
  };
  sp.store.insert(sp.init.data(), -1, -1);
  if (holds_all(sp.init.data(), task.goal)) return finish(SearchStatus::Solved, 0);
  open.push_back(0);
  std::vector<int> applicable;
  size_t generated = 0;
  // Goal test at generation: the first goal state generated lies at the smallest depth.
  while (!open.empty()) {
    const int id = open.front();
    open.pop_front();
    ++r.expanded;
    sp.succ.applicable(sp.store.state(id), applicable);
    for (int a : applicable) {
      if (id == 0 && no_root[size_t(a)]) continue;
      if (limits.out_of_time(++generated)) return finish(SearchStatus::TimeLimit, -1);
      if (limits.out_of_memory(sp.store.bytes_after_insert() + open.size() * sizeof(int) * 2))
        return finish(SearchStatus::MemoryLimit, -1);
      apply(task.actions[size_t(a)], sp.store.state(id), sp.next.data(), sp.words);
      const auto [nid, fresh] = sp.store.insert(sp.next.data(), id, a);
      if (!fresh) continue;
      if (holds_all(sp.store.state(nid), task.goal)) return finish(SearchStatus::Solved, nid);
      if (limits.out_of_nodes(sp.store.size())) return finish(SearchStatus::NodeLimit, -1);
      open.push_back(nid);
    }
  }
  return finish(SearchStatus::Unsolvable, -1);
}

// A* (f = g + h) or GBFS (f = h); ties broken by smaller h, then older node (FIFO).
void best_first(const GroundTask& task, const Limits& limits, Space& sp, const std::vector<char>& no_root, SearchResult& r) {
  const bool astar = limits.options.planner == Planner::AStar;
  // With action costs A* is cost-optimal: h_max never overestimates. Unit costs keep h_FF (short,
  // not always shortest plans, far fewer states).
  bool unit = true;
  for (const auto& a : task.actions) unit = unit && a.cost == 1;
  RelaxedHeuristic h(task, astar && !unit ? RelaxedHeuristic::Kind::Max : RelaxedHeuristic::Kind::FF);
  struct Entry {
    long f;
    int h;
    long g;
    long order;
    int id;
    bool operator<(const Entry& o) const {  // priority_queue pops the largest
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return order > o.order;
    }
  };
  std::priority_queue<Entry> open;
  std::vector<long> g_of{0};
  std::vector<int> h_of;
  std::vector<char> closed{0};
  long order = 0;
  const auto bytes = [&] {
    return sp.store.bytes_after_insert() + open.size() * sizeof(Entry) * 2 + g_of.capacity() * 13;
  };
  auto finish = [&](SearchStatus st, int goal_id) {
    r.status = st;
    if (st == SearchStatus::Solved) r.plan = extract(sp.store, goal_id);
    r.generated = sp.store.size();
    r.memory_bytes = bytes();
  };
  sp.store.insert(sp.init.data(), -1, -1);
  const int h0 = h.evaluate(sp.init.data());
  h_of.push_back(h0);
  if (h0 >= RelaxedHeuristic::kDeadEnd) return finish(SearchStatus::Unsolvable, -1);
  open.push({h0, h0, 0, order++, 0});
  std::vector<int> applicable;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.g > g_of[size_t(e.id)] || (closed[size_t(e.id)] && e.g >= g_of[size_t(e.id)])) continue;
    if (holds_all(sp.store.state(e.id), task.goal)) return finish(SearchStatus::Solved, e.id);
    closed[size_t(e.id)] = 1;
    ++r.expanded;
    sp.succ.applicable(sp.store.state(e.id), applicable);
    for (int a : applicable) {
      if (e.id == 0 && no_root[size_t(a)]) continue;
      if (limits.out_of_time(0)) return finish(SearchStatus::TimeLimit, -1);
      if (limits.out_of_memory(bytes())) return finish(SearchStatus::MemoryLimit, -1);
      apply(task.actions[size_t(a)], sp.store.state(e.id), sp.next.data(), sp.words);
      const long g = e.g + task.actions[size_t(a)].cost;
      const auto [nid, fresh] = sp.store.insert(sp.next.data(), e.id, a);
      if (fresh) {
        g_of.push_back(g);
        closed.push_back(0);
        h_of.push_back(h.evaluate(sp.store.state(nid)));
        if (limits.out_of_nodes(sp.store.size())) return finish(SearchStatus::NodeLimit, -1);
      } else if (g < g_of[size_t(nid)] && astar) {
        g_of[size_t(nid)] = g;  // a cheaper path: relink and reopen
        closed[size_t(nid)] = 0;
        sp.store.relink(nid, e.id, a);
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

}  // namespace

SearchResult search(const GroundTask& task, const SearchOptions& options) {
  if (!options.forbidden.empty()) return search_without_forbidden(task, options);
  const Limits limits{options, Deadline{options.started.value_or(Deadline::Clock::now()), options.time_limit_s}};
  const Deadline clock;
  SearchResult r;
  try {
    switch (options.planner) {
      case Planner::Lazy: lazy_search(task, limits, r); break;
      case Planner::BFS: {
        Space sp(task);
        breadth_first(task, limits, sp, forbidden_at_root(task, options), r);
        break;
      }
      default: {
        Space sp(task);
        best_first(task, limits, sp, forbidden_at_root(task, options), r);
        break;
      }
    }
  } catch (const std::bad_alloc&) {
    // The memory limit is an estimate; a machine with less free memory than it still ends here.
    r = SearchResult{};
    r.status = SearchStatus::MemoryLimit;
  }
  r.cost = plan_cost(task, r.plan);
  r.seconds = clock.elapsed_s();
  return r;
}

}  // namespace srp::task
