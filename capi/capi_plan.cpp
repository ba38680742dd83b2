// PDDL domains and task-level planning (srp_plan) through the C ABI.
#include "capi/capi_plan.hpp"

#include "capi/capi_graph.hpp"
#include "capi/capi_motion.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "task/default_domain.hpp"
#include "task/pddl_parser.hpp"
#include "task/pddl_writer.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <system_error>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {
namespace {

const srp_domain& domain_ref(const srp_domain* domain) {
  require_not_null(domain, "domain");
  return *domain;
}

const srp_task_plan& plan_ref(const srp_task_plan* plan) {
  require_not_null(plan, "plan");
  return *plan;
}

const scene::PlanStep& step_at(const srp_task_plan& p, int32_t index) {
  const auto n = int32_t(p.plan.steps.size());
  if (index < 0 || index >= n)
    fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
  return p.plan.steps[size_t(index)];
}

}  // namespace

scene::RearrangeOptions plan_options_from_c(const srp_plan_options* in, std::vector<std::pair<int, int>>& goal_near_pairs) {
  srp_plan_options defaults;
  srp_plan_options_init(&defaults);
  const srp_plan_options o = read_versioned(in, defaults, "options");
  scene::RearrangeOptions out;
  switch (o.planner) {
    case SRP_PLANNER_BFS: out.search.planner = task::Planner::BFS; break;
    case SRP_PLANNER_ASTAR: out.search.planner = task::Planner::AStar; break;
    case SRP_PLANNER_GBFS: out.search.planner = task::Planner::GBFS; break;
    case SRP_PLANNER_LAZY: out.search.planner = task::Planner::Lazy; break;
    default:
      fail(SRP_E_INVALID_ARG, "options->planner is " + std::to_string(o.planner) +
                                  " (expected SRP_PLANNER_BFS, SRP_PLANNER_ASTAR, SRP_PLANNER_GBFS or SRP_PLANNER_LAZY)");
  }
  if (o.max_nodes < 0) fail(SRP_E_INVALID_ARG, "options->max_nodes is " + std::to_string(o.max_nodes) + " (expected >= 0)");
  out.search.max_nodes = size_t(o.max_nodes);
  if (std::isnan(o.time_limit_s)) fail(SRP_E_INVALID_ARG, "options->time_limit_s is NaN");
  out.search.time_limit_s = std::isinf(o.time_limit_s) ? 0.0 : o.time_limit_s;
  if (o.table_goals != 0 && o.table_goals != 1)
    fail(SRP_E_INVALID_ARG, "options->table_goals is " + std::to_string(o.table_goals) + " (expected 0 or 1)");
  out.problem.table_goals = o.table_goals != 0;
  out.graph = graph_options_from_c(o.graph, "options->graph");
  goal_near_pairs = id_pairs_from_c(o.goal_near_pairs, o.num_goal_near_pairs, "options->goal_near_pairs");
  if (o.max_state_bytes < 0)
    fail(SRP_E_INVALID_ARG, "options->max_state_bytes is " + std::to_string(o.max_state_bytes) + " (expected >= 0)");
  out.search.max_state_bytes = size_t(o.max_state_bytes);
  return out;
}

namespace {

// What one step makes true, read off its schema's add effects instantiated with its arguments,
// in the built-in domain's vocabulary: (on x y), (ontable x), (in x c) for items, (in v x) for a
// region v of parent p (has p v), (holding x). A user domain with other predicates gets SRP_REL_NONE.
srp_plan_action classify(const scene::RearrangePlan& plan, const scene::PlanStep& step, const task::Domain& domain,
                         const std::map<int, int>& index_of_id, const std::map<std::string, std::string>& region_parent,
                         const std::set<task::Atom>& goal) {
  srp_plan_action a{};
  a.struct_size = sizeof(srp_plan_action);
  a.relation = SRP_REL_NONE;
  a.object_id = a.object_index = a.target_id = a.target_index = a.near_parent_id = a.near_parent_index = -1;
  const auto id_of = [&](const std::string& name) {
    auto it = plan.problem.object_ids.find(name);
    return it == plan.problem.object_ids.end() ? -1 : it->second;
  };
  const auto index_of = [&](int id) {
    auto it = index_of_id.find(id);
    return it == index_of_id.end() ? -1 : it->second;
  };
  const task::ActionSchema* schema = domain.find_action(step.action);
  if (!schema) return a;
  std::string held;
  for (task::Atom atom : schema->add_effects) {
    for (auto& arg : atom.args)
      for (size_t k = 0; k < schema->params.size() && k < step.args.size(); ++k)
        if (arg == schema->params[k].name) arg = step.args[k];
    if (goal.count(atom)) a.establishes_goal = 1;
    const auto& x = atom.args;
    if (atom.predicate == "ontable" && x.size() == 1 && id_of(x[0]) >= 0) {
      a.relation = SRP_REL_ON, a.object_id = id_of(x[0]), a.target_is_table = 1;
    } else if ((atom.predicate == "on" || atom.predicate == "in") && x.size() == 2 && id_of(x[0]) >= 0 &&
               id_of(x[1]) >= 0) {
      a.relation = atom.predicate == "on" ? SRP_REL_ON : SRP_REL_IN;
      a.object_id = id_of(x[0]), a.target_id = id_of(x[1]), a.target_is_table = 0;
    } else if (atom.predicate == "in" && x.size() == 2 && id_of(x[1]) >= 0 && region_parent.count(x[0])) {
      a.near_parent_id = id_of(region_parent.at(x[0]));
      if (a.object_id < 0) a.object_id = id_of(x[1]);
    } else if (atom.predicate == "holding" && x.size() == 1 && id_of(x[0]) >= 0) {
      held = x[0];
    }
  }
  if (a.relation == SRP_REL_NONE && !held.empty()) a.relation = SRP_REL_HOLDING, a.object_id = id_of(held);
  if (a.object_id < 0)  // unclassified: the first argument that is a scene object
    for (const auto& arg : step.args)
      if (id_of(arg) >= 0) {
        a.object_id = id_of(arg);
        break;
      }
  a.object_index = a.object_id >= 0 ? index_of(a.object_id) : -1;
  a.target_index = a.target_id >= 0 ? index_of(a.target_id) : -1;
  a.near_parent_index = a.near_parent_id >= 0 ? index_of(a.near_parent_id) : -1;
  return a;
}

}  // namespace

void fill_steps(srp_task_plan& h, const Scene& initial, const task::Domain& domain) {
  std::map<int, int> index_of_id;
  for (size_t i = 0; i < initial.objects.size(); ++i) index_of_id.emplace(initial.objects[i].object_id, int(i));
  std::map<std::string, std::string> region_parent;  // (has p v): v -> p
  for (const auto& atom : h.plan.problem.problem.init)
    if (atom.predicate == "has" && atom.args.size() == 2) region_parent[atom.args[1]] = atom.args[0];
  const std::set<task::Atom> goal(h.plan.problem.problem.goal.begin(), h.plan.problem.problem.goal.end());
  h.steps.resize(h.plan.steps.size());
  for (size_t i = 0; i < h.plan.steps.size(); ++i) {
    const scene::PlanStep& s = h.plan.steps[i];
    srp_task_plan_step& out = h.steps[i];
    out.text = "(" + s.action;
    for (const auto& arg : s.args) out.text += " " + arg;
    out.text += ")";
    out.action = classify(h.plan, s, domain, index_of_id, region_parent, goal);
    out.action.name = s.action.c_str();
    out.action.text = out.text.c_str();
    out.action.num_args = int32_t(s.args.size());
    out.action.establishes = s.establishes.c_str();
  }
}

// plan_rearrangement's pipeline, except that the declared near pairs apply to the goal scene
// only: they say what the demonstration means, not what the initial scene already holds (and in
// the goal graph they win over a geometric near parent, one parent per child).
scene::RearrangePlan task_plan(const Catalog& catalog, const Scene& initial, const Scene& goal, const task::Domain& d,
                               const scene::RearrangeOptions& o, const std::vector<std::pair<int, int>>& goal_near_pairs,
                               const motion::PlanConstraints& constraints) {
  task::SearchOptions search = o.search;  // the time limit counts from here (scene graphs included)
  if (!search.started) search.started = task::Deadline::Clock::now();
  scene::RearrangePlan plan;
  plan.init_graph = scene::build_scene_graph(catalog, initial, o.graph);
  scene::SceneGraphOptions goal_graph_options = o.graph;
  goal_graph_options.near.declared.insert(goal_graph_options.near.declared.end(), goal_near_pairs.begin(), goal_near_pairs.end());
  plan.goal_graph = scene::build_scene_graph(catalog, goal, goal_graph_options);
  scene::ProblemOptions po = o.problem;
  po.near = o.graph.near;
  plan.problem = scene::make_rearrange_problem(catalog, plan.init_graph, &plan.goal_graph, po);
  // A declared pair whose objects are not both in the goal scene is a goal over unknown objects.
  for (const auto& [parent, child] : goal_near_pairs) {
    bool found = false;
    for (const auto& e : plan.goal_graph.edges)
      if (e.relation == scene::Relation::InRegion) {
        const auto& v = plan.goal_graph.nodes[size_t(e.from)];
        found = found || (plan.goal_graph.nodes[size_t(v.parent)].object_id == parent &&
                          plan.goal_graph.nodes[size_t(e.to)].object_id == child);
      }
    if (!found)
      fail(catalog.find(parent) && catalog.find(child) ? SRP_E_NO_SOLUTION : SRP_E_NOT_FOUND,
           "options->goal_near_pairs: (" + std::to_string(parent) + ", " + std::to_string(child) +
               ") is not a near pair of the goal scene (both objects must be in it, neither on or in the other)");
  }
  motion::apply_constraints(constraints, search);
  scene::solve_problem(d, plan, search);
  return plan;
}

}  // namespace srp::capi

extern "C" {

SRP_API srp_status srp_domain_load(const char* path, srp_domain** out) {
  if (out) *out = nullptr;
  return guarded("srp_domain_load", [&] {
    require_not_null(out, "out");
    require_not_null(path, "path");
    auto handle = std::make_unique<srp_domain>();
    handle->domain = srp::task::load_domain_file(path);
    handle->pddl = srp::task::write_domain(handle->domain);
    *out = handle.release();
  });
}

SRP_API srp_status srp_domain_default(srp_domain** out) {
  if (out) *out = nullptr;
  return guarded("srp_domain_default", [&] {
    require_not_null(out, "out");
    auto handle = std::make_unique<srp_domain>();
    handle->domain = srp::task::default_domain();
    handle->pddl = srp::task::default_domain_pddl();
    *out = handle.release();
  });
}

SRP_API void srp_domain_destroy(srp_domain* domain) { delete domain; }

SRP_API srp_status srp_domain_to_pddl(const srp_domain* domain, char* buf, size_t capacity, size_t* needed) {
  return guarded("srp_domain_to_pddl", [&] {
    const srp_domain& d = srp::capi::domain_ref(domain);
    srp::capi::copy_out_string(d.pddl, buf, capacity, needed, "domain PDDL");
  });
}

SRP_API void srp_plan_options_init(srp_plan_options* options) {
  if (!options) return;
  const srp::task::SearchOptions search;
  const srp::scene::ProblemOptions problem;
  *options = srp_plan_options{};
  options->struct_size = sizeof(srp_plan_options);
  options->planner = SRP_PLANNER_ASTAR;
  options->max_nodes = int64_t(search.max_nodes);
  options->time_limit_s = search.time_limit_s;
  options->table_goals = problem.table_goals ? 1 : 0;
  options->graph = nullptr;
  options->goal_near_pairs = nullptr;
  options->num_goal_near_pairs = 0;
  srp::capi::motion_options_init(*options);
  options->max_state_bytes = int64_t(search.max_state_bytes);
}

SRP_API srp_status srp_plan(const srp_catalog* catalog, const srp_scene* initial, const srp_scene* goal,
                            const srp_domain* domain, const srp_plan_options* options, srp_task_plan** out) {
  if (out) *out = nullptr;
  return guarded("srp_plan", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(initial, "initial");
    require_not_null(goal, "goal");
    std::vector<std::pair<int, int>> goal_near_pairs;
    const srp::scene::RearrangeOptions o = srp::capi::plan_options_from_c(options, goal_near_pairs);
    const srp::task::Domain& d = domain ? domain->domain : srp::task::default_domain();
    auto handle = std::make_unique<srp_task_plan>();
    const auto task_plan = [&](const srp::Scene& from, const srp::motion::PlanConstraints& constraints) {
      return srp::capi::task_plan(catalog->catalog, from, goal->scene, d, o, goal_near_pairs, constraints);
    };
    const srp_plan_options* robot_options = options;
    if (robot_options && robot_options->struct_size >= sizeof(srp_plan_options) && robot_options->robot) {
      const srp::motion::ManipulationOptions mo = srp::capi::motion_options_from_c(*robot_options);
      if (!initial->scene.camera_from_table) srp::fail(SRP_E_INVALID_ARG, "initial: motion planning needs the scene's table frame (camera_from_table)");
      handle->motion = srp::motion::plan_task_and_motion(robot_options->robot->model, catalog->catalog, initial->scene, &goal->scene,
                                                         task_plan, mo, robot_options->max_replans);
      handle->plan = handle->motion->first_task;
      handle->plan.steps = handle->motion->steps;
      handle->inputs = srp_task_plan::Inputs{initial->scene, goal->scene, d, o, goal_near_pairs, mo, robot_options->robot};
    } else {
      handle->plan = task_plan(initial->scene, {});
    }
    handle->domain_pddl = domain ? domain->pddl : srp::task::default_domain_pddl();
    srp::capi::fill_steps(*handle, initial->scene, d);
    *out = handle.release();
  });
}

SRP_API void srp_task_plan_destroy(srp_task_plan* plan) { delete plan; }

SRP_API srp_status srp_task_plan_action_count(const srp_task_plan* plan, int32_t* out_count) {
  return guarded("srp_task_plan_action_count", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    require_not_null(out_count, "out_count");
    *out_count = int32_t(p.steps.size());
  });
}

SRP_API srp_status srp_task_plan_action(const srp_task_plan* plan, int32_t index, srp_plan_action* out) {
  return guarded("srp_task_plan_action", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    require_not_null(out, "out");
    srp::capi::step_at(p, index);
    srp::capi::write_versioned(out, p.steps[size_t(index)].action, "out");
  });
}

SRP_API srp_status srp_task_plan_action_arg(const srp_task_plan* plan, int32_t index, int32_t arg_index,
                                            const char** out_name, int32_t* out_object_id) {
  return guarded("srp_task_plan_action_arg", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    const srp::scene::PlanStep& s = srp::capi::step_at(p, index);
    const auto n = int32_t(s.args.size());
    if (arg_index < 0 || arg_index >= n)
      srp::fail(SRP_E_INVALID_ARG, "arg_index " + std::to_string(arg_index) + " is outside 0.." +
                                       std::to_string(n - 1) + " for action " + std::to_string(index) + " (" +
                                       s.action + ")");
    if (out_name) *out_name = s.args[size_t(arg_index)].c_str();
    if (out_object_id) *out_object_id = s.arg_object_ids[size_t(arg_index)];
  });
}

SRP_API srp_status srp_task_plan_stats(const srp_task_plan* plan, srp_plan_stats* out) {
  return guarded("srp_task_plan_stats", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    srp_plan_stats s{};
    s.struct_size = sizeof(srp_plan_stats);
    s.expanded = int64_t(p.plan.search.expanded);
    s.generated = int64_t(p.plan.search.generated);
    s.seconds = p.plan.search.seconds;
    s.ground_actions = int64_t(p.plan.ground_actions);
    s.ground_facts = int64_t(p.plan.ground_facts);
    s.plan_cost = int64_t(p.plan.search.cost);
    s.state_bytes = int64_t(p.plan.search.memory_bytes);
    srp::capi::write_versioned(out, s, "out");
  });
}

SRP_API srp_status srp_task_plan_problem_pddl(const srp_task_plan* plan, char* buf, size_t capacity, size_t* needed) {
  return guarded("srp_task_plan_problem_pddl", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    srp::capi::copy_out_string(srp::task::write_problem(p.plan.problem.problem), buf, capacity, needed,
                               "problem PDDL");
  });
}

SRP_API srp_status srp_task_plan_write_pddl(const srp_task_plan* plan, const char* directory) {
  return guarded("srp_task_plan_write_pddl", [&] {
    const srp_task_plan& p = srp::capi::plan_ref(plan);
    require_not_null(directory, "directory");
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    if (ec) srp::fail(SRP_E_IO, std::string("could not create directory '") + directory + "': " + ec.message());
    const std::string dir(directory);
    srp::task::write_text_file(dir + "/domain.pddl", p.domain_pddl);
    srp::task::write_text_file(dir + "/problem.pddl", srp::task::write_problem(p.plan.problem.problem));
  });
}

}  // extern "C"
