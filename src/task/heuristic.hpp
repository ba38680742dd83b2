// Delete-relaxation heuristics over a ground task: h_add and h_FF (the cost of a relaxed plan
// extracted from h_add's best supporters, Hoffmann & Nebel 2001), with action costs. h_FF also
// yields the preferred operators ("helpful actions"): relaxed-plan actions applicable in the state.
// Buffers are sized once at construction: evaluate() allocates nothing.
#pragma once

#include "task/grounding.hpp"

#include <cstdint>
#include <vector>

namespace srp::task {

class RelaxedHeuristic {
 public:
  enum class Kind { Add, FF, Max };  // Max: h_max, admissible (cost-optimal A*)
  static constexpr int kDeadEnd = 1 << 30;

  RelaxedHeuristic(const GroundTask& task, Kind kind);

  // `state`: one bit per fact (words of 64). Returns kDeadEnd when some goal is unreachable even
  // ignoring deletes.
  // With `preferred`, h_FF fills it (cleared) with the helpful actions, in increasing index.
  int evaluate(const uint64_t* state, std::vector<int>* preferred = nullptr);

 private:
  const GroundTask& task_;
  Kind kind_;
  std::vector<std::vector<int>> pre_of_;   // fact -> actions that need it
  std::vector<int> no_pre_;                // actions without fluent preconditions
  std::vector<int> cost_, supporter_, unsat_, action_cost_;
  std::vector<char> marked_fact_, marked_action_;
  std::vector<std::pair<int, int>> heap_;  // (cost, fact), a min-heap via std::push_heap
  std::vector<int> stack_;
};

}  // namespace srp::task
