// Forward state-space search over a ground task: breadth-first (the paper's planner; optimal in
// plan length), A* with h_FF (f = g + h; h_FF is not admissible, so plans are short but not
// guaranteed shortest) and greedy best-first with h_FF. Node and time limits.
#pragma once

#include "task/grounding.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace srp::task {

enum class Planner { BFS, AStar, GBFS };

struct SearchOptions {
  Planner planner = Planner::AStar;
  size_t max_nodes = 500000;  // distinct states stored (generated); 0 = no limit
  double time_limit_s = 30;   // <= 0: no limit
  // Ground actions (GroundTask::action_name text, e.g. "(pick-from-table mug n0)") that may not be
  // the plan's first action: task-level replanning after a motion failure ("try another order").
  std::vector<std::string> forbidden_first;
  // Ground actions that may not occur anywhere in the plan: every action whose name begins with
  // one of these texts ("(place-in plate tray n1" forbids putting the plate into the tray while it
  // holds one object or more, "(place-on mug box)" that one place). What task-and-motion planning
  // learns from a place that geometry refused.
  std::vector<std::string> forbidden;
};

enum class SearchStatus {
  Solved,
  Unsolvable,  // the reachable state space was exhausted (or the goal is relaxed-unreachable)
  NodeLimit,
  TimeLimit,
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<int> plan;  // ground action indices
  size_t expanded = 0, generated = 0;
  double seconds = 0;
};

SearchResult search(const GroundTask& task, const SearchOptions& options);

const char* to_string(Planner planner);
const char* to_string(SearchStatus status);

}  // namespace srp::task
