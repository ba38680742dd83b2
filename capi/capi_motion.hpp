// The motion half of srp_plan_options (robot, placement, table, speed, seed) and its checks.
#pragma once

#include "motion/manipulation.hpp"
#include "motion/task_and_motion.hpp"
#include "scene/rearrange.hpp"

#include <srp/srp.h>

namespace srp::capi {

void motion_options_init(srp_plan_options& options);
// Throws SRP_E_INVALID_ARG naming the field (options->velocity_scale, ...).
motion::ManipulationOptions motion_options_from_c(const srp_plan_options& options);

// srp_plan's task pipeline from a scene (defined in capi_plan.cpp): declared near pairs apply to
// the goal only; `constraints` come from task-and-motion replanning (motion/task_and_motion.hpp).
scene::RearrangePlan task_plan(const Catalog& catalog, const Scene& initial, const Scene& goal, const task::Domain& d,
                               const scene::RearrangeOptions& o, const std::vector<std::pair<int, int>>& goal_near_pairs,
                               const motion::PlanConstraints& constraints);

}  // namespace srp::capi
