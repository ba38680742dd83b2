// Task-level planning (`srp_plan`): initial + goal scenes -> scene graphs -> PDDL problem -> ground
// -> search -> grounded pick/place actions, each with the goal relation it establishes.
#pragma once

#include "scene/pddl_problem.hpp"
#include "scene/scene_graph.hpp"
#include "task/search.hpp"

#include <string>
#include <vector>

namespace srp::scene {

struct PlanStep {
  std::string action;                  // schema name, e.g. "place-on"
  std::vector<std::string> args;       // PDDL object names
  std::vector<int> arg_object_ids;     // catalog id per argument, -1 for regions and levels
  std::string establishes;             // e.g. "(on mug plate)": goal atoms it adds, else its first add effect
};

struct RearrangeOptions {
  SceneGraphOptions graph;   // for both scenes
  ProblemOptions problem;    // problem.near is overwritten by graph.near
  task::SearchOptions search;
};

struct RearrangePlan {
  std::vector<PlanStep> steps;
  RearrangeProblem problem;
  SceneGraph init_graph, goal_graph;
  task::SearchResult search;  // statistics (plan = action indices into the ground task)
  size_t ground_actions = 0, ground_facts = 0;
};

// Throws srp::Error: SRP_E_NO_SOLUTION (unsatisfiable goal with the reason, exhausted search, node
// limit), SRP_E_TIMEOUT, SRP_E_FORMAT (a user domain lacking the predicates the problem uses),
// plus the scene graph's errors. `domain` nullptr = the built-in domain; it must outlive the call.
RearrangePlan plan_rearrangement(const Catalog& catalog, const Scene& init, const Scene* goal,
                                 const task::Domain* domain, const RearrangeOptions& options);

// Plans an already-built problem (shared by the above and the PDDL tool path).
void solve_problem(const task::Domain& domain, RearrangePlan& plan, const task::SearchOptions& options);

}  // namespace srp::scene
