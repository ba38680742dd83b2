// Declared goals (srp_goal_*, srp_plan_goal) and PDDL problems (srp_problem_*, srp_plan_pddl)
// through the C ABI; they share srp_plan's options and result handle.
#include "capi/capi_plan.hpp"
#include "capi/guard.hpp"
#include "scene/declared_goal.hpp"
#include "task/default_domain.hpp"
#include "task/pddl_parser.hpp"

#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {
namespace {

using Kind = scene::GoalRelation::Kind;

const srp_goal& goal_ref(const srp_goal* goal) {
  require_not_null(goal, "goal");
  return *goal;
}

// The options for a plan without a goal scene: no robot (task plans only); declared near pairs
// become near relations.
scene::RearrangeOptions sceneless_options(const srp_plan_options* options, std::vector<scene::GoalRelation>* near) {
  std::vector<std::pair<int, int>> pairs;
  const scene::RearrangeOptions o = plan_options_from_c(options, pairs);
  if (options && options->robot)
    fail(SRP_E_INVALID_ARG, "options->robot: declared goals and PDDL problems plan tasks only (set it to NULL)");
  if (near)
    for (const auto& [parent, child] : pairs) near->push_back({Kind::Near, child, parent});
  return o;
}

// srp_problem_load / _parse: the checks, then `read` against the domain.
template <class Read>
void read_problem(const srp_domain* domain, const char* input, const char* input_name, srp_problem** out, Read read) {
  require_not_null(out, "out");
  require_not_null(domain, "domain");
  require_not_null(input, input_name);
  auto handle = std::make_unique<srp_problem>();
  handle->problem = read(domain->domain);
  handle->domain_name = domain->domain.name;
  *out = handle.release();
}

void finish(srp_task_plan& h, const Scene& initial, const task::Domain& d, const srp_domain* domain) {
  h.domain_pddl = domain ? domain->pddl : task::default_domain_pddl();
  fill_steps(h, initial, d);
}

}  // namespace
}  // namespace srp::capi

extern "C" {

SRP_API srp_status srp_goal_create(const srp_goal_relation* relations, int32_t num_relations, srp_goal** out) {
  if (out) *out = nullptr;
  return guarded("srp_goal_create", [&] {
    require_not_null(out, "out");
    if (num_relations < 0) srp::fail(SRP_E_INVALID_ARG, "num_relations is " + std::to_string(num_relations) + " (expected >= 0)");
    if (num_relations > 0) require_not_null(relations, "relations");
    auto handle = std::make_unique<srp_goal>();
    for (int32_t i = 0; i < num_relations; ++i) {
      const srp_goal_relation& r = relations[i];
      using Kind = srp::scene::GoalRelation::Kind;
      Kind kind;
      switch (r.kind) {
        case SRP_GOAL_ON: kind = Kind::On; break;
        case SRP_GOAL_IN: kind = Kind::In; break;
        case SRP_GOAL_ON_TABLE: kind = Kind::OnTable; break;
        case SRP_GOAL_NEAR: kind = Kind::Near; break;
        default:
          srp::fail(SRP_E_INVALID_ARG, "relations[" + std::to_string(i) + "].kind is " + std::to_string(r.kind) +
                                           " (expected SRP_GOAL_ON, SRP_GOAL_IN, SRP_GOAL_ON_TABLE or SRP_GOAL_NEAR)");
      }
      handle->relations.push_back({kind, r.child_id, kind == Kind::OnTable ? 0 : r.parent_id});
    }
    *out = handle.release();
  });
}

SRP_API srp_status srp_goal_parse(const srp_catalog* catalog, const char* text, srp_goal** out) {
  if (out) *out = nullptr;
  return guarded("srp_goal_parse", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(text, "text");
    auto handle = std::make_unique<srp_goal>();
    handle->relations = srp::scene::parse_goal_text(text, catalog->catalog, "goal");
    *out = handle.release();
  });
}

SRP_API void srp_goal_destroy(srp_goal* goal) { delete goal; }

SRP_API srp_status srp_goal_relation_count(const srp_goal* goal, int32_t* out_count) {
  return guarded("srp_goal_relation_count", [&] {
    const srp_goal& g = srp::capi::goal_ref(goal);
    require_not_null(out_count, "out_count");
    *out_count = int32_t(g.relations.size());
  });
}

SRP_API srp_status srp_goal_relation_at(const srp_goal* goal, int32_t index, srp_goal_relation* out) {
  return guarded("srp_goal_relation_at", [&] {
    const srp_goal& g = srp::capi::goal_ref(goal);
    require_not_null(out, "out");
    const auto n = int32_t(g.relations.size());
    if (index < 0 || index >= n)
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    const auto& r = g.relations[size_t(index)];
    using Kind = srp::scene::GoalRelation::Kind;
    out->kind = r.kind == Kind::On ? SRP_GOAL_ON : r.kind == Kind::In ? SRP_GOAL_IN : r.kind == Kind::OnTable ? SRP_GOAL_ON_TABLE : SRP_GOAL_NEAR;
    out->child_id = r.child_id;
    out->parent_id = r.parent_id;
  });
}

SRP_API srp_status srp_plan_goal(const srp_catalog* catalog, const srp_scene* initial, const srp_goal* goal,
                                 const srp_domain* domain, const srp_plan_options* options, srp_task_plan** out) {
  if (out) *out = nullptr;
  return guarded("srp_plan_goal", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(initial, "initial");
    const srp_goal& g = srp::capi::goal_ref(goal);
    std::vector<srp::scene::GoalRelation> relations = g.relations;
    srp::scene::RearrangeOptions o = srp::capi::sceneless_options(options, &relations);
    o.problem.extra_goals = relations;
    const srp::task::Domain& d = domain ? domain->domain : srp::task::default_domain();
    auto handle = std::make_unique<srp_task_plan>();
    handle->plan = srp::scene::plan_rearrangement(catalog->catalog, initial->scene, nullptr, &d, o);
    srp::capi::finish(*handle, initial->scene, d, domain);
    *out = handle.release();
  });
}

SRP_API srp_status srp_problem_load(const srp_domain* domain, const char* path, srp_problem** out) {
  if (out) *out = nullptr;
  return guarded("srp_problem_load", [&] {
    srp::capi::read_problem(domain, path, "path", out,
                            [&](const srp::task::Domain& d) { return srp::task::load_problem_file(path, d); });
  });
}

SRP_API srp_status srp_problem_parse(const srp_domain* domain, const char* text, srp_problem** out) {
  if (out) *out = nullptr;
  return guarded("srp_problem_parse", [&] {
    srp::capi::read_problem(domain, text, "text", out,
                            [&](const srp::task::Domain& d) { return srp::task::parse_problem(text, "problem", d); });
  });
}

SRP_API void srp_problem_destroy(srp_problem* problem) { delete problem; }

SRP_API srp_status srp_plan_pddl(const srp_domain* domain, const srp_problem* problem, const srp_plan_options* options,
                                 srp_task_plan** out) {
  if (out) *out = nullptr;
  return guarded("srp_plan_pddl", [&] {
    require_not_null(out, "out");
    require_not_null(domain, "domain");
    require_not_null(problem, "problem");
    if (problem->domain_name != domain->domain.name)
      srp::fail(SRP_E_INVALID_ARG, "problem was read against domain '" + problem->domain_name + "', not '" +
                                       domain->domain.name + "'");
    const srp::scene::RearrangeOptions o = srp::capi::sceneless_options(options, nullptr);
    auto handle = std::make_unique<srp_task_plan>();
    handle->plan.problem.problem = problem->problem;
    srp::scene::solve_problem(domain->domain, handle->plan, o.search);
    srp::capi::finish(*handle, srp::Scene{}, domain->domain, domain);
    *out = handle.release();
  });
}

}  // extern "C"
