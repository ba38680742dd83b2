// Motion of plans made with a robot: options, and the per-action grasp/place poses, segments and
// trajectories (srp_task_plan_motion, srp_task_plan_segment, srp_task_plan_segment_points).
#include "capi/capi_motion.hpp"

#include "capi/guard.hpp"
#include "capi/handles.hpp"

#include <cmath>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {

void motion_options_init(srp_plan_options& o) {
  const motion::ManipulationOptions d;
  o.robot = nullptr;
  o.use_table_from_base = 0;
  o.table_from_base = pose_to_c(Pose::Identity());
  o.table_size_x = d.table_size_x;
  o.table_size_y = d.table_size_y;
  o.velocity_scale = d.velocity_scale;
  o.motion_time_limit_s = d.planner.time_limit;
  o.motion_seed = d.planner.seed;
  o.max_replans = 8;
}

motion::ManipulationOptions motion_options_from_c(const srp_plan_options& o) {
  motion::ManipulationOptions m;
  if (o.use_table_from_base != 0 && o.use_table_from_base != 1)
    fail(SRP_E_INVALID_ARG, "options->use_table_from_base is " + std::to_string(o.use_table_from_base) + " (expected 0 or 1)");
  if (o.use_table_from_base) m.table_from_base = pose_from_c(o.table_from_base, "options->table_from_base");
  require_finite(o.table_size_x, "options->table_size_x");
  require_finite(o.table_size_y, "options->table_size_y");
  if (o.table_size_x <= 0 || o.table_size_y <= 0) fail(SRP_E_INVALID_ARG, "options->table_size_x/y must be > 0");
  m.table_size_x = o.table_size_x;
  m.table_size_y = o.table_size_y;
  require_finite(o.velocity_scale, "options->velocity_scale");
  if (o.velocity_scale <= 0 || o.velocity_scale > 1)
    fail(SRP_E_INVALID_ARG, "options->velocity_scale is " + std::to_string(o.velocity_scale) + " (expected (0, 1])");
  m.velocity_scale = o.velocity_scale;
  require_finite(o.motion_time_limit_s, "options->motion_time_limit_s");
  if (o.motion_time_limit_s <= 0) fail(SRP_E_INVALID_ARG, "options->motion_time_limit_s must be > 0");
  m.planner.time_limit = o.motion_time_limit_s;
  m.planner.seed = o.motion_seed;
  if (o.max_replans < 0) fail(SRP_E_INVALID_ARG, "options->max_replans is " + std::to_string(o.max_replans) + " (expected >= 0)");
  return m;
}

namespace {

const motion::TaskMotionPlan& motion_of(const srp_task_plan* plan) {
  require_not_null(plan, "plan");
  if (!plan->motion) fail(SRP_E_NOT_FOUND, "plan: made without a robot (srp_plan_options.robot was NULL): it has no motion");
  return *plan->motion;
}

const motion::MotionSegment& segment_at(const motion::TaskMotionPlan& m, int32_t action, int32_t segment) {
  const std::vector<motion::MotionSegment>* segments = nullptr;
  std::vector<motion::MotionSegment> home;
  if (action == -1) {
    if (!m.motion.home) fail(SRP_E_NOT_FOUND, "action -1: the plan has no return-home motion");
    if (segment != 0) fail(SRP_E_INVALID_ARG, "segment " + std::to_string(segment) + " is outside 0..0 for the return home");
    return *m.motion.home;
  }
  const auto n = int32_t(m.motion.actions.size());
  if (action < 0 || action >= n) fail(SRP_E_INVALID_ARG, "action " + std::to_string(action) + " is outside -1.." + std::to_string(n - 1));
  segments = &m.motion.actions[size_t(action)].segments;
  const auto k = int32_t(segments->size());
  if (segment < 0 || segment >= k)
    fail(SRP_E_INVALID_ARG, "segment " + std::to_string(segment) + " is outside 0.." + std::to_string(k - 1));
  return (*segments)[size_t(segment)];
}

srp_segment_kind kind_to_c(motion::MotionSegment::Kind k) {
  switch (k) {
    case motion::MotionSegment::Kind::Transit: return SRP_SEGMENT_TRANSIT;
    case motion::MotionSegment::Kind::Approach: return SRP_SEGMENT_APPROACH;
    case motion::MotionSegment::Kind::Lift: return SRP_SEGMENT_LIFT;
    case motion::MotionSegment::Kind::Descend: return SRP_SEGMENT_DESCEND;
    case motion::MotionSegment::Kind::Retreat: return SRP_SEGMENT_RETREAT;
    case motion::MotionSegment::Kind::Home: return SRP_SEGMENT_HOME;
  }
  return SRP_SEGMENT_TRANSIT;
}

}  // namespace
}  // namespace srp::capi

extern "C" {

SRP_API srp_status srp_task_plan_motion(const srp_task_plan* plan, int32_t action, srp_action_motion* out) {
  return guarded("srp_task_plan_motion", [&] {
    const srp::motion::TaskMotionPlan& m = srp::capi::motion_of(plan);
    const auto n = int32_t(m.motion.actions.size());
    if (action < 0 || action >= n) srp::fail(SRP_E_INVALID_ARG, "action " + std::to_string(action) + " is outside 0.." + std::to_string(n - 1));
    const srp::motion::ActionMotion& a = m.motion.actions[size_t(action)];
    srp_action_motion info{};
    info.struct_size = sizeof(srp_action_motion);
    info.pick = a.pick ? 1 : 0;
    info.object_index = a.instance;
    info.object_from_tcp = srp::pose_to_c(a.object_from_tcp);
    info.grasp_index = a.grasp_index;
    info.table_from_object = srp::pose_to_c(a.table_from_object);
    info.num_segments = int32_t(a.segments.size());
    for (const auto& s : a.segments) info.duration_s += s.trajectory.duration();
    info.planning_s = a.planning_seconds;
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_task_plan_segment(const srp_task_plan* plan, int32_t action, int32_t segment, srp_motion_segment* out) {
  return guarded("srp_task_plan_segment", [&] {
    const srp::motion::MotionSegment& s = srp::capi::segment_at(srp::capi::motion_of(plan), action, segment);
    srp_motion_segment info{};
    info.struct_size = sizeof(srp_motion_segment);
    info.kind = srp::capi::kind_to_c(s.kind);
    info.gripper_after = s.gripper_after == srp::motion::MotionSegment::Gripper::Close  ? SRP_GRIPPER_CLOSE
                         : s.gripper_after == srp::motion::MotionSegment::Gripper::Open ? SRP_GRIPPER_OPEN
                                                                                         : SRP_GRIPPER_KEEP;
    info.num_points = int32_t(s.trajectory.size());
    info.dof = s.trajectory.size() ? int32_t(s.trajectory.positions.front().size()) : 0;
    info.duration_s = s.trajectory.duration();
    info.smoothed = s.smoothed ? 1 : 0;
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_task_plan_segment_points(const srp_task_plan* plan, int32_t action, int32_t segment, double* times,
                                                double* positions, double* velocities, int32_t capacity_points) {
  return guarded("srp_task_plan_segment_points", [&] {
    const srp::motion::MotionSegment& s = srp::capi::segment_at(srp::capi::motion_of(plan), action, segment);
    const srp::motion::Trajectory& t = s.trajectory;
    const auto n = int32_t(t.size());
    if ((times || positions || velocities) && capacity_points < n)
      srp::fail(SRP_E_BUFFER_TOO_SMALL, "capacity_points is " + std::to_string(capacity_points) + ", the segment has " +
                                            std::to_string(n) + " points");
    for (int32_t i = 0; i < n; ++i) {
      const auto dof = t.positions[size_t(i)].size();
      if (times) times[i] = t.times[size_t(i)];
      for (Eigen::Index j = 0; j < dof; ++j) {
        if (positions) positions[i * dof + j] = t.positions[size_t(i)][j];
        if (velocities) velocities[i * dof + j] = t.velocities[size_t(i)][j];
      }
    }
  });
}

SRP_API srp_status srp_task_plan_replans(const srp_task_plan* plan, int32_t* out) {
  return guarded("srp_task_plan_replans", [&] {
    const srp::motion::TaskMotionPlan& m = srp::capi::motion_of(plan);
    require_not_null(out, "out");
    *out = m.replans;
  });
}

}  // extern "C"
