// The srp_plan pipeline (see rearrange.hpp).
#include "scene/rearrange.hpp"

#include "core/error.hpp"
#include "task/default_domain.hpp"
#include "task/grounding.hpp"

#include <algorithm>

namespace srp::scene {

void solve_problem(const task::Domain& domain, RearrangePlan& plan, const task::SearchOptions& options) {
  // One deadline for grounding and search: the time limit bounds the whole call.
  task::SearchOptions o = options;
  if (!o.started) o.started = task::Deadline::Clock::now();
  const task::Deadline deadline{*o.started, o.time_limit_s};
  const task::GroundResult g = task::ground(domain, plan.problem.problem, 2000000, &deadline);
  if (!g.unreachable_goal.empty())
    fail(SRP_E_NO_SOLUTION, "goal " + g.unreachable_goal + " cannot be reached by any action sequence, even ignoring "
                                                         "delete effects (domain '" + domain.name + "')");
  plan.ground_actions = g.task.actions.size();
  plan.ground_facts = g.task.facts.size();
  plan.search = task::search(g.task, o);
  const auto& r = plan.search;
  const std::string stats = std::to_string(r.expanded) + " states expanded, " + std::to_string(r.generated) +
                            " generated, " + std::to_string(r.seconds) + " s, planner " + task::to_string(options.planner);
  switch (r.status) {
    case task::SearchStatus::Solved: break;
    case task::SearchStatus::Unsolvable:
      fail(SRP_E_NO_SOLUTION, "no plan exists: every reachable state was searched (" + stats + ")");
    case task::SearchStatus::NodeLimit:
      fail(SRP_E_NO_SOLUTION, "no plan found within max_nodes = " + std::to_string(options.max_nodes) + " (" + stats +
                                  "); try the astar planner or a larger limit");
    case task::SearchStatus::TimeLimit:
      fail(SRP_E_TIMEOUT, "no plan found within time_limit_s = " + std::to_string(options.time_limit_s) + " (" +
                              stats + ")");
    case task::SearchStatus::MemoryLimit:
      fail(SRP_E_NO_SOLUTION, "no plan found within max_state_bytes = " + std::to_string(options.max_state_bytes) +
                                  " bytes of states (" + stats + "); try the lazy planner or a larger limit");
  }
  std::vector<task::Atom> goal = plan.problem.problem.goal;
  std::sort(goal.begin(), goal.end());
  for (int ai : r.plan) {
    const task::GroundAction& a = g.task.actions[size_t(ai)];
    const task::ActionSchema& schema = domain.actions[size_t(a.schema)];
    PlanStep step;
    step.action = schema.name;
    for (int o : a.args) {
      step.args.push_back(g.task.objects[size_t(o)]);
      auto it = plan.problem.object_ids.find(step.args.back());
      step.arg_object_ids.push_back(it == plan.problem.object_ids.end() ? -1 : it->second);
    }
    std::string first;
    for (int f : a.add) {
      const task::Atom& atom = g.task.facts[size_t(f)];
      if (std::binary_search(goal.begin(), goal.end(), atom))
        step.establishes += (step.establishes.empty() ? "" : " ") + task::to_string(atom);
    }
    if (step.establishes.empty() && !schema.add_effects.empty()) {
      // The schema's first add effect, instantiated (e.g. "(holding mug)").
      task::Atom atom = schema.add_effects[0];
      for (auto& arg : atom.args)
        for (size_t k = 0; k < schema.params.size(); ++k)
          if (arg == schema.params[k].name) arg = step.args[k];
      step.establishes = task::to_string(atom);
    }
    plan.steps.push_back(std::move(step));
  }
}

RearrangePlan plan_rearrangement(const Catalog& catalog, const Scene& init, const Scene* goal,
                                 const task::Domain* domain, const RearrangeOptions& options) {
  task::SearchOptions search = options.search;  // the time limit counts from here
  if (!search.started) search.started = task::Deadline::Clock::now();
  RearrangePlan plan;
  plan.init_graph = build_scene_graph(catalog, init, options.graph);
  if (goal) plan.goal_graph = build_scene_graph(catalog, *goal, options.graph);
  ProblemOptions po = options.problem;
  po.near = options.graph.near;
  plan.problem = make_rearrange_problem(catalog, plan.init_graph, goal ? &plan.goal_graph : nullptr, po);
  solve_problem(domain ? *domain : task::default_domain(), plan, search);
  return plan;
}

}  // namespace srp::scene
