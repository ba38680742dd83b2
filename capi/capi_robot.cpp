// Robots through the C ABI: load, info, joints, forward/inverse kinematics, head camera.
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "core/pose.hpp"
#include "motion/kinematics.hpp"

#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {
namespace {

const motion::RobotModel& robot_ref(const srp_robot* robot) {
  require_not_null(robot, "robot");
  return robot->model;
}

Eigen::VectorXd configuration(const motion::RobotModel& m, const double* q, int32_t n, const char* name, bool allow_null) {
  if (!q && allow_null) return m.home;
  require_not_null(q, name);
  if (n != m.dof())
    fail(SRP_E_INVALID_ARG, "num_joints is " + std::to_string(n) + ", the robot has " + std::to_string(m.dof()) + " arm joints");
  Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(q, n);
  m.check_configuration(v, name);
  return v;
}

}  // namespace
}  // namespace srp::capi

extern "C" {

SRP_API srp_status srp_robot_load(const char* config_path, srp_robot** out) {
  if (out) *out = nullptr;
  return guarded("srp_robot_load", [&] {
    require_not_null(out, "out");
    require_not_null(config_path, "config_path");
    auto handle = std::make_unique<srp_robot>();
    handle->model = srp::motion::load_robot(config_path);
    *out = handle.release();
  });
}

SRP_API void srp_robot_destroy(srp_robot* robot) { delete robot; }

SRP_API srp_status srp_robot_get_info(const srp_robot* robot, srp_robot_info* out) {
  return guarded("srp_robot_get_info", [&] {
    const srp::motion::RobotModel& m = srp::capi::robot_ref(robot);
    srp_robot_info info{};
    info.struct_size = sizeof(srp_robot_info);
    info.name = m.name.c_str();
    info.dof = m.dof();
    info.min_opening = m.min_opening;
    info.max_opening = m.max_opening;
    info.table_from_base = srp::pose_to_c(m.table_from_base);
    info.has_camera = m.camera_link >= 0 ? 1 : 0;
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_robot_joint(const srp_robot* robot, int32_t index, srp_joint_info* out) {
  return guarded("srp_robot_joint", [&] {
    const srp::motion::RobotModel& m = srp::capi::robot_ref(robot);
    if (index < 0 || index >= m.dof())
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(m.dof() - 1));
    const srp::motion::RobotJoint& j = m.joints[size_t(m.arm[size_t(index)])];
    srp_joint_info info{};
    info.struct_size = sizeof(srp_joint_info);
    info.name = j.name.c_str();
    info.type = j.type == srp::motion::JointType::Prismatic    ? SRP_JOINT_PRISMATIC
                : j.type == srp::motion::JointType::Continuous ? SRP_JOINT_CONTINUOUS
                                                                : SRP_JOINT_REVOLUTE;
    info.lower = j.lower;
    info.upper = j.upper;
    info.max_velocity = j.max_velocity;
    info.max_acceleration = m.acceleration_limits[index];
    info.home = m.home[index];
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_robot_fk(const srp_robot* robot, const double* q, int32_t num_joints, srp_pose* out_base_from_tcp) {
  return guarded("srp_robot_fk", [&] {
    const srp::motion::RobotModel& m = srp::capi::robot_ref(robot);
    require_not_null(out_base_from_tcp, "out_base_from_tcp");
    const Eigen::VectorXd v = srp::capi::configuration(m, q, num_joints, "q", false);
    *out_base_from_tcp = srp::pose_to_c(srp::motion::tcp_pose(m, v));
  });
}

SRP_API srp_status srp_robot_ik(const srp_robot* robot, const srp_pose* base_from_tcp, const double* seed, int32_t num_joints,
                                double* out_q) {
  return guarded("srp_robot_ik", [&] {
    const srp::motion::RobotModel& m = srp::capi::robot_ref(robot);
    require_not_null(base_from_tcp, "base_from_tcp");
    require_not_null(out_q, "out_q");
    if (num_joints != m.dof())
      srp::fail(SRP_E_INVALID_ARG, "num_joints is " + std::to_string(num_joints) + ", the robot has " + std::to_string(m.dof()) + " arm joints");
    const srp::Pose target = srp::pose_from_c(*base_from_tcp, "base_from_tcp");
    const Eigen::VectorXd s = srp::capi::configuration(m, seed, num_joints, "seed", true);
    const auto q = srp::motion::solve_ik(m, target, s);
    if (!q) srp::fail(SRP_E_NO_SOLUTION, "srp_robot_ik: no joint configuration within the limits reaches base_from_tcp");
    for (int i = 0; i < m.dof(); ++i) out_q[i] = (*q)[i];
  });
}

SRP_API srp_status srp_robot_camera_pose(const srp_robot* robot, const double* q, int32_t num_joints, srp_pose* out_base_from_camera) {
  return guarded("srp_robot_camera_pose", [&] {
    const srp::motion::RobotModel& m = srp::capi::robot_ref(robot);
    require_not_null(out_base_from_camera, "out_base_from_camera");
    if (m.camera_link < 0) srp::fail(SRP_E_NOT_FOUND, "robot '" + m.name + "': its config names no head_camera_link");
    const Eigen::VectorXd v = srp::capi::configuration(m, q, num_joints, "q", true);
    std::vector<srp::Pose> links;
    srp::motion::link_poses(m, v, m.max_opening, links);
    *out_base_from_camera = srp::pose_to_c(links[size_t(m.camera_link)]);
  });
}

}  // extern "C"
