// LAMA-style search (Richter & Westphal 2010) without landmarks: a lazy greedy best-first search
// with h_FF and preferred operators (Richter & Helmert 2009) finds a first plan fast; lazy weighted
// A* passes (w = 5, 3, 2, 1) under the best cost found so far then look for cheaper plans within an
// evaluation budget proportional to the first search's, so the same task gives the same plan on any
// machine; every plan found is shortened by action elimination (Nakhost & Müller 2010).
//
// Lazy: a successor is queued with its parent's heuristic value and evaluated only when it leaves
// the queue, so a state with many successors costs one evaluation, not one per successor. Two
// queues alternate — all successors, and only those reached by a preferred operator (an action of
// the relaxed plan applicable in the state) — and the preferred queue is boosted whenever the
// heuristic reaches a new best value.
#include "task/heuristic.hpp"
#include "task/search_space.hpp"

#include <limits>
#include <queue>

namespace srp::task::detail {
namespace {

struct Entry {
  long key;
  long order;
  int parent;
  int action;
  long g;
  bool operator<(const Entry& o) const {  // priority_queue pops the largest: smallest key, then oldest
    return key != o.key ? key > o.key : order > o.order;
  }
};

struct Pass {
  int weight = 0;                                   // 0: greedy (key = h), else key = g + weight * h
  long bound = std::numeric_limits<long>::max();    // prune g >= bound
  size_t max_evaluations = 0;                       // 0: none
};

struct PassResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<int> plan;
  size_t evaluations = 0;
  bool budget_spent = false;
};

class LazySearch {
 public:
  LazySearch(const GroundTask& task, const Limits& limits, SearchResult& r)
      : task_(task), limits_(limits), r_(r), words_(std::max<size_t>(1, (task.facts.size() + 63) / 64)),
        succ_(task), h_(task, RelaxedHeuristic::Kind::FF) {
    const std::vector<uint64_t> init = initial_state(task, words_);
    init_ = init;
  }

  PassResult run(const Pass& pass) {
    PassResult out;
    StateStore store(words_);
    std::vector<long> g_of;
    std::vector<int> h_of;
    std::priority_queue<Entry> all, pref;
    long order = 0;
    int prio_all = 0, prio_pref = 0, best_h = RelaxedHeuristic::kDeadEnd;
    std::vector<int> applicable, preferred;
    std::vector<uint64_t> next(words_, 0);
    const auto bytes = [&] {
      return store.bytes_after_insert() + (all.size() + pref.size()) * sizeof(Entry) * 2 + g_of.capacity() * 12;
    };
    const auto finish = [&](SearchStatus st) {
      out.status = st;
      r_.generated += store.size();
      r_.memory_bytes = std::max(r_.memory_bytes, bytes());
      return out;
    };
    // The root is "reached" by no action from no parent.
    Entry e{0, order++, -1, -1, 0};
    for (;;) {
      int id;
      if (e.parent < 0) {
        id = store.insert(init_.data(), -1, -1).first;
        g_of.push_back(0);
        h_of.push_back(-1);
      } else {
        apply(task_.actions[size_t(e.action)], store.state(e.parent), next.data(), words_);
        auto [nid, fresh] = store.insert(next.data(), e.parent, e.action);
        id = nid;
        if (fresh) {
          g_of.push_back(e.g);
          h_of.push_back(-1);
        } else if (pass.weight > 0 && e.g < g_of[size_t(id)]) {
          g_of[size_t(id)] = e.g;  // a cheaper path to a known state: relink and expand again
          store.relink(id, e.parent, e.action);
        } else {
          id = -1;
        }
      }
      if (id >= 0 && expand(id, pass, store, g_of, h_of, out, applicable, preferred, best_h, prio_pref, all, pref, order)) {
        out.plan = extract(store, id);
        return finish(SearchStatus::Solved);
      }
      if (limits_.out_of_time(0)) return finish(SearchStatus::TimeLimit);
      if (limits_.out_of_memory(bytes())) return finish(SearchStatus::MemoryLimit);
      if (limits_.out_of_nodes(store.size())) return finish(SearchStatus::NodeLimit);
      if (pass.max_evaluations && out.evaluations >= pass.max_evaluations) {
        out.budget_spent = true;
        return finish(SearchStatus::Unsolvable);
      }
      // Alternate between the queues: the one with the lower priority counter goes next.
      std::priority_queue<Entry>* q = nullptr;
      if (!pref.empty() && (all.empty() || prio_pref <= prio_all)) q = &pref, ++prio_pref;
      else if (!all.empty()) q = &all, ++prio_all;
      if (!q) return finish(SearchStatus::Unsolvable);
      e = q->top();
      q->pop();
    }
  }

 private:
  // Evaluates state `id` (once) and queues its successors; true when it is a goal state.
  bool expand(int id, const Pass& pass, const StateStore& store, const std::vector<long>& g_of, std::vector<int>& h_of,
              PassResult& out, std::vector<int>& applicable, std::vector<int>& preferred, int& best_h, int& prio_pref,
              std::priority_queue<Entry>& all, std::priority_queue<Entry>& pref, long& order) {
    const uint64_t* s = store.state(id);
    const long g = g_of[size_t(id)];
    if (g >= pass.bound) return false;
    if (holds_all(s, task_.goal)) return true;
    h_of[size_t(id)] = h_.evaluate(s, &preferred);
    ++out.evaluations;
    const int h = h_of[size_t(id)];
    if (h >= RelaxedHeuristic::kDeadEnd) return false;
    if (h < best_h) {
      best_h = h;
      prio_pref -= 1000;  // progress: boost the preferred queue
    }
    ++r_.expanded;
    succ_.applicable(s, applicable);
    const bool root = store.parent(id) < 0;
    for (int pass_preferred = 1; pass_preferred >= 0; --pass_preferred)  // preferred successors first
      for (int a : applicable) {
        if (root && forbidden_first(a)) continue;
        const bool is_pref = std::binary_search(preferred.begin(), preferred.end(), a);
        if (is_pref != (pass_preferred == 1)) continue;
        const long ga = g + task_.actions[size_t(a)].cost;
        const long key = pass.weight == 0 ? h : ga + long(pass.weight) * h;
        all.push({key, order, id, a, ga});
        if (is_pref) pref.push({key, order, id, a, ga});
        ++order;
      }
    return false;
  }

  bool forbidden_first(int a) const {
    if (limits_.options.forbidden_first.empty()) return false;
    const std::string name = task_.action_name(task_.actions[size_t(a)]);
    for (const auto& text : limits_.options.forbidden_first)
      if (name == text) return true;
    return false;
  }

  const GroundTask& task_;
  const Limits& limits_;
  SearchResult& r_;
  size_t words_;
  Successors succ_;
  RelaxedHeuristic h_;
  std::vector<uint64_t> init_;
};

bool applicable_in(const GroundAction& a, const uint64_t* s) { return holds_all(s, a.pre) && holds_none(s, a.pre_false); }

// Action elimination: drop action i and every later action that is then inapplicable; keep the
// shorter plan when it still reaches the goal (and its first action is not a forbidden first one).
std::vector<int> eliminate(const GroundTask& task, std::vector<int> plan, const std::vector<std::string>& forbidden_first) {
  const size_t words = std::max<size_t>(1, (task.facts.size() + 63) / 64);
  const std::vector<uint64_t> init = initial_state(task, words);
  std::vector<uint64_t> s(words), t(words);
  auto first_ok = [&](const std::vector<int>& p) {
    if (p.empty() || forbidden_first.empty()) return true;
    const std::string name = task.action_name(task.actions[size_t(p[0])]);
    return std::find(forbidden_first.begin(), forbidden_first.end(), name) == forbidden_first.end();
  };
  for (size_t i = 0; i < plan.size();) {
    s = init;
    for (size_t k = 0; k < i; ++k) apply(task.actions[size_t(plan[k])], s.data(), s.data(), words);
    std::vector<int> candidate(plan.begin(), plan.begin() + long(i));
    for (size_t k = i + 1; k < plan.size(); ++k) {
      const GroundAction& a = task.actions[size_t(plan[k])];
      if (!applicable_in(a, s.data())) continue;
      apply(a, s.data(), t.data(), words);
      s.swap(t);
      candidate.push_back(plan[k]);
    }
    if (holds_all(s.data(), task.goal) && first_ok(candidate)) plan.swap(candidate);
    else ++i;
  }
  return plan;
}

}  // namespace

void lazy_search(const GroundTask& task, const Limits& limits, SearchResult& r) {
  LazySearch search(task, limits, r);
  const PassResult first = search.run(Pass{});
  r.status = first.status;
  if (first.status != SearchStatus::Solved) return;
  const auto& ff = limits.options.forbidden_first;
  r.plan = eliminate(task, first.plan, ff);
  long best = plan_cost(task, r.plan);
  const size_t budget = std::max<size_t>(2 * first.evaluations, 500);
  for (int w : {5, 3, 2, 1}) {
    Pass pass;
    pass.weight = w;
    pass.bound = best;
    pass.max_evaluations = budget;
    const PassResult better = search.run(pass);
    if (better.status == SearchStatus::Solved) {
      r.plan = eliminate(task, better.plan, ff);
      best = plan_cost(task, r.plan);
    } else if (!better.budget_spent) {
      // Out of time, memory or nodes: the best plan so far stands. Exhausted under the bound: no
      // cheaper plan exists.
      break;
    }
  }
}

}  // namespace srp::task::detail
