// What srp_plan shares with the declared-goal and PDDL-problem entry points (capi_goal.cpp).
#pragma once

#include "capi/handles.hpp"
#include "scene/rearrange.hpp"

#include <srp/srp.h>

#include <utility>
#include <vector>

namespace srp::capi {

// srp_plan_options -> the pipeline's options; goal_near_pairs gets the declared (parent id, child id)
// pairs. Throws SRP_E_INVALID_ARG naming the field.
scene::RearrangeOptions plan_options_from_c(const srp_plan_options* in, std::vector<std::pair<int, int>>& goal_near_pairs);

// Fills h.steps (the C view of h.plan.steps); object indices are into `initial`.
void fill_steps(srp_task_plan& h, const Scene& initial, const task::Domain& domain);

}  // namespace srp::capi
