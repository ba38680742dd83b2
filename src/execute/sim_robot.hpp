// The built-in simulated robot: a Controller over a true scene. Trajectories move the arm
// kinematically (checked against the true scene with FCL at fine resolution: a collision stops the
// arm there and fails the call); closing the gripper attaches the object whose mesh lies between
// the fingers (none: the grasp fails); opening releases it and lets it settle with Bullet (the
// other objects frozen); observations render the true scene from the head camera (CPU rasterizer,
// the table, the objects; the robot itself is not rendered) through the Kinect-like sensor model.
// Failures can be injected (fail_trajectory) to exercise replanning.
#pragma once

#include "core/scene.hpp"
#include "execute/controller.hpp"
#include "model/catalog.hpp"
#include "motion/robot_model.hpp"

#include <memory>

namespace srp::execute {

struct SimOptions {
  std::optional<Pose> table_from_base;  // default: the robot config's
  double table_size_x = 1.2, table_size_y = 0.8;
  Camera camera{572.4114, 573.57043, 325.2611, 242.04899, 640, 480};  // head camera intrinsics
  bool sensor_noise = true;
  uint64_t seed = 1;
  int fail_trajectory = -1;  // this (0-based) execute_trajectory call fails before moving; -1 = none
  double check_resolution = 0.01;
};

class SimulatedRobot : public Controller {
 public:
  // `truth` must have camera_from_table; its camera is replaced by the head camera's.
  SimulatedRobot(const motion::RobotModel& robot, const Catalog& catalog, const Scene& truth, const SimOptions& options);
  ~SimulatedRobot() override;

  bool execute_trajectory(const motion::Trajectory& trajectory, std::string& why) override;
  bool set_gripper(double opening, bool close, std::string& why) override;
  std::optional<Eigen::VectorXd> joint_state() override;
  std::optional<Observation> observe() override;

  // The true scene now (camera = the head camera, camera_from_table from its kinematics).
  Scene scene() const;
  int held() const;  // scene object index, -1 when nothing is held
  int trajectories_run() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Where the head camera sees the table from: camera_from_table for the robot standing at
// table_from_base with its arm at home.
Pose head_camera_from_table(const motion::RobotModel& robot, const Pose& table_from_base);

}  // namespace srp::execute
