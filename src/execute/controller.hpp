// What executes a plan: a robot arm's driver (through the C ABI's srp_controller callbacks) or the
// built-in simulated robot (sim_robot.hpp). Calls are blocking and made from the executing thread.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "motion/trajectory.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srp::execute {

struct Observation {
  DepthImage depth;                       // metres, 0 = no reading
  Camera camera;
  std::optional<Pose> camera_from_table;  // known from the robot's head kinematics, when it is
  std::optional<LabelImage> labels;       // simulation only: the true instance per pixel (-1 none)
};

// One executed step, as reported to the controller and in the execution report.
struct StepReport {
  int index = 0;                 // step number in execution order (replans continue counting)
  std::string action;            // "(place-on mug plate)"
  bool success = false;
  std::string message;           // why it failed, or what was observed
  std::vector<std::string> observed_relations;  // scene graph after the step, when perceived
  double seconds = 0;            // wall time of the step (motion + perception)
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Runs the trajectory to its end. false: the arm failed; `why` says how.
  virtual bool execute_trajectory(const motion::Trajectory& trajectory, std::string& why) = 0;
  // close = true: grasp (close until contact; false when nothing was grasped); else open to `opening`.
  virtual bool set_gripper(double opening, bool close, std::string& why) = 0;
  // The arm's current joint positions, when the controller can tell (after a failure).
  virtual std::optional<Eigen::VectorXd> joint_state() { return std::nullopt; }
  // A fresh RGB-D observation for closed-loop checks; nullopt = open loop.
  virtual std::optional<Observation> observe() { return std::nullopt; }
  // After every step; false cancels the execution.
  virtual bool report(const StepReport& step) { return true; }
};

}  // namespace srp::execute
