// h_add by a generalized Dijkstra over facts (action costs; a zero-cost action counts as cost 1
// in the Dijkstra so that relaxed plans stay finite), then h_FF's relaxed-plan extraction through
// the best supporters.
#include "task/heuristic.hpp"

#include <algorithm>
#include <functional>

namespace srp::task {

RelaxedHeuristic::RelaxedHeuristic(const GroundTask& task, Kind kind) : task_(task), kind_(kind) {
  const size_t nf = task.facts.size(), na = task.actions.size();
  pre_of_.resize(nf);
  for (size_t a = 0; a < na; ++a) {
    if (task.actions[a].pre.empty()) no_pre_.push_back(int(a));
    for (int f : task.actions[a].pre) pre_of_[size_t(f)].push_back(int(a));
  }
  cost_.resize(nf);
  supporter_.resize(nf);
  marked_fact_.resize(nf);
  unsat_.resize(na);
  action_cost_.resize(na);
  marked_action_.resize(na);
  heap_.reserve(nf + na);
  stack_.reserve(nf);
}

int RelaxedHeuristic::evaluate(const uint64_t* state, std::vector<int>* preferred) {
  if (preferred) preferred->clear();
  const size_t nf = task_.facts.size(), na = task_.actions.size();
  std::fill(cost_.begin(), cost_.end(), kDeadEnd);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  for (size_t a = 0; a < na; ++a) {
    unsat_[a] = int(task_.actions[a].pre.size());
    action_cost_[a] = 0;
  }
  heap_.clear();
  const auto cmp = std::greater<std::pair<int, int>>();
  for (size_t f = 0; f < nf; ++f)
    if (state[f >> 6] >> (f & 63) & 1) {
      cost_[f] = 0;
      heap_.emplace_back(0, int(f));
    }
  std::make_heap(heap_.begin(), heap_.end(), cmp);
  auto apply = [&](int a) {
    const int own = task_.actions[size_t(a)].cost;
    const int c = action_cost_[size_t(a)] + (kind_ == Kind::Max ? own : std::max(1, own));
    for (int g : task_.actions[size_t(a)].add)
      if (c < cost_[size_t(g)]) {
        cost_[size_t(g)] = c;
        supporter_[size_t(g)] = a;
        heap_.emplace_back(c, g);
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
  };
  for (int a : no_pre_) apply(a);
  size_t goals_left = task_.goal.size();
  for (int g : task_.goal)
    if (cost_[size_t(g)] == 0) --goals_left;
  while (!heap_.empty() && goals_left > 0) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const auto [c, f] = heap_.back();
    heap_.pop_back();
    if (c > cost_[size_t(f)]) continue;  // stale entry
    if (c > 0 && std::binary_search(task_.goal.begin(), task_.goal.end(), f)) --goals_left;
    for (int a : pre_of_[size_t(f)]) {
      action_cost_[size_t(a)] = kind_ == Kind::Max ? std::max(action_cost_[size_t(a)], c) : action_cost_[size_t(a)] + c;
      if (--unsat_[size_t(a)] == 0) apply(a);
    }
  }
  if (kind_ == Kind::Max) {
    int m = 0;
    for (int g : task_.goal) m = std::max(m, cost_[size_t(g)]);
    return m;
  }
  if (kind_ == Kind::Add) {
    long sum = 0;
    for (int g : task_.goal) {
      if (cost_[size_t(g)] >= kDeadEnd) return kDeadEnd;
      sum += cost_[size_t(g)];
    }
    return int(std::min<long>(sum, kDeadEnd - 1));
  }
  // h_FF: collect the best supporters backwards from the goals; count distinct actions.
  std::fill(marked_fact_.begin(), marked_fact_.end(), 0);
  std::fill(marked_action_.begin(), marked_action_.end(), 0);
  stack_.clear();
  for (int g : task_.goal) {
    if (cost_[size_t(g)] >= kDeadEnd) return kDeadEnd;
    if (!marked_fact_[size_t(g)]) {
      marked_fact_[size_t(g)] = 1;
      stack_.push_back(g);
    }
  }
  int h = 0, steps = 0;
  while (!stack_.empty()) {
    const int f = stack_.back();
    stack_.pop_back();
    const int a = supporter_[size_t(f)];
    if (cost_[size_t(f)] == 0 || a < 0 || marked_action_[size_t(a)]) continue;
    marked_action_[size_t(a)] = 1;
    h += task_.actions[size_t(a)].cost;
    ++steps;
    bool applicable = true;
    for (int p : task_.actions[size_t(a)].pre) {
      applicable = applicable && cost_[size_t(p)] == 0;
      if (!marked_fact_[size_t(p)]) {
        marked_fact_[size_t(p)] = 1;
        stack_.push_back(p);
      }
    }
    if (preferred && applicable) preferred->push_back(a);
  }
  if (preferred) std::sort(preferred->begin(), preferred->end());
  // A relaxed plan of zero-cost actions still needs steps: h = 0 is kept for goal states only.
  return steps > 0 ? std::max(h, 1) : 0;
}

}  // namespace srp::task
