// Forward state-space search over a ground task: breadth-first (the paper's planner; optimal in
// plan length), A* (f = g + h: with unit costs h_FF, not admissible, so plans are short but not
// guaranteed shortest; with :action-costs h_max, admissible, so plans are cheapest), greedy best-first with h_FF, and a LAMA-style lazy greedy
// search with preferred operators (search_lazy.cpp) for large problems. Node, memory and time
// limits; the time limit may have started counting before the search (SearchOptions::started).
#pragma once

#include "task/grounding.hpp"

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace srp::task {

enum class Planner { BFS, AStar, GBFS, Lazy };

struct SearchOptions {
  Planner planner = Planner::AStar;
  size_t max_nodes = 500000;  // distinct states stored (generated); 0 = no limit
  double time_limit_s = 30;   // <= 0: no limit
  // Bytes of the state store and the open lists; the search stops cleanly (MemoryLimit) before
  // it holds more. 0 = no limit.
  size_t max_state_bytes = size_t(1) << 30;
  // When time_limit_s began counting (the caller's entry, so that grounding and the scene graphs
  // count too); unset: at the start of search().
  std::optional<std::chrono::steady_clock::time_point> started;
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
  MemoryLimit,
};

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<int> plan;  // ground action indices
  long cost = 0;          // sum of the plan's action costs (its length without :action-costs)
  size_t expanded = 0, generated = 0;
  size_t memory_bytes = 0;  // the state store and open lists at the end
  double seconds = 0;       // search time
};

SearchResult search(const GroundTask& task, const SearchOptions& options);

const char* to_string(Planner planner);
const char* to_string(SearchStatus status);

}  // namespace srp::task
