// The motion half of srp_plan_options (robot, placement, table, speed, seed) and its checks.
#pragma once

#include "motion/manipulation.hpp"

#include <srp/srp.h>

namespace srp::capi {

void motion_options_init(srp_plan_options& options);
// Throws SRP_E_INVALID_ARG naming the field (options->velocity_scale, ...).
motion::ManipulationOptions motion_options_from_c(const srp_plan_options& options);

}  // namespace srp::capi
