// Forward and inverse kinematics of a RobotModel's arm chain. Poses are in the robot's base (root
// link) frame. IK is damped least squares on the geometric Jacobian with joint limits (continuous
// joints wrap into [-pi, pi]), restarted from several seeds; deterministic for a given seed.
#pragma once

#include "motion/robot_model.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace srp::motion {

// Poses of every link (base_from_link, indexed like model.links) for arm configuration q and a
// gripper opening (metres between the pads). `out` is resized once and reused by callers in loops.
void link_poses(const RobotModel& model, const Eigen::VectorXd& q, double opening, std::vector<Pose>& out);

// base_from_tcp for arm configuration q.
Pose tcp_pose(const RobotModel& model, const Eigen::VectorXd& q);

// The 6 x dof geometric Jacobian of the TCP in the base frame (rows: linear velocity, then angular).
Eigen::MatrixXd tcp_jacobian(const RobotModel& model, const Eigen::VectorXd& q);

// Position (metres) and rotation (radians) error between two poses.
struct PoseError {
  double position = 0, rotation = 0;
};
PoseError pose_error(const Pose& a, const Pose& b);

struct IkOptions {
  int max_iterations = 150;         // per seed
  int seeds = 12;                   // the given seed, home, then random configurations
  double position_tolerance = 1e-3; // metres
  double rotation_tolerance = 5e-3; // radians
  double damping = 0.02;
  double max_step = 0.3;            // radians (or metres) per iteration and joint
  uint64_t random_seed = 1;
};

// A configuration whose TCP is within tolerance of base_from_tcp, starting from `seed` (clamped
// into the limits), or nullopt. `accept` (optional) rejects solutions, e.g. ones in collision; the
// search then continues from the next seed.
std::optional<Eigen::VectorXd> solve_ik(const RobotModel& model, const Pose& base_from_tcp, const Eigen::VectorXd& seed,
                                        const IkOptions& options = {},
                                        const std::function<bool(const Eigen::VectorXd&)>& accept = nullptr);

}  // namespace srp::motion
