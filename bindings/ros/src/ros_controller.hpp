// srp_execute's controller over a ROS robot (srp_controller of include/srp/srp_execute.h):
//   execute_trajectory -> a control_msgs/FollowJointTrajectory goal (~arm_action),
//   set_gripper        -> a control_msgs/GripperCommand goal (~gripper_action),
//   joint_state        <- sensor_msgs/JointState on ~joint_states (the arm joints by name),
//   observe            <- the head camera (CameraInput).
// A goal that is rejected, aborted or not finished within its trajectory's duration *
// ~timeout_factor + ~timeout_margin_s (then cancelled), or a server that is not there, is a
// controller failure: srp_execute replans. Each failure is a ROS error saying why.
// The callbacks block the calling thread: spin the node on others (ros::AsyncSpinner).
#pragma once

#include "camera_input.hpp"

#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace srp_ros {

struct ControllerParams {
  std::string arm_action = "arm_controller/follow_joint_trajectory";
  std::string gripper_action = "gripper_controller/gripper_action";
  std::string joint_states = "joint_states";
  double server_wait_s = 5;     // per goal, for a server that is not (yet) connected
  double timeout_factor = 1.5;  // of the trajectory's duration
  double timeout_margin_s = 5;
  double gripper_timeout_s = 10;
  double gripper_max_effort = 60;  // N (Fetch's gripper)
  double observe_timeout_s = 5;
  double joint_state_timeout_s = 2;
};
// ~arm_action, ~gripper_action, ~joint_states, ~server_wait_s, ~timeout_factor,
// ~timeout_margin_s, ~gripper_timeout_s, ~gripper_max_effort, ~observe_timeout_s,
// ~joint_state_timeout_s.
ControllerParams controller_params(const ros::NodeHandle& pnh);

class RosController {
 public:
  // camera may be null (open loop: no observe). robot and camera must outlive the controller.
  RosController(ros::NodeHandle& nh, const srp_robot* robot, const ControllerParams& params, CameraInput* camera);
  // The callbacks (user = this); report calls on_step when set and cancels the execution once the
  // node shuts down.
  srp_controller controller();
  std::function<void(const srp_execution_step&)> on_step;
  int failures() const { return failures_; }

 private:
  static int32_t execute_cb(void* user, int32_t n, int32_t dof, const double* t, const double* q, const double* v);
  static int32_t gripper_cb(void* user, double opening, int32_t close);
  static int32_t joints_cb(void* user, double* q, int32_t dof);
  static int32_t observe_cb(void* user, srp_frame* out);
  static int32_t report_cb(void* user, const srp_execution_step* step);
  int32_t execute(int32_t n, int32_t dof, const double* t, const double* q, const double* v);
  int32_t gripper(double opening, bool close);
  int32_t joints(double* q, int32_t dof);
  int32_t observe(srp_frame* out);
  int32_t fail(const std::string& why);
  void on_joint_state(const sensor_msgs::JointStateConstPtr& msg);

  ControllerParams params_;
  std::vector<std::string> joint_names_;
  double min_opening_ = 0;
  CameraInput* camera_;
  CameraShot shot_;  // the frame observe() handed out, alive until the next call
  actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction> arm_;
  actionlib::SimpleActionClient<control_msgs::GripperCommandAction> gripper_;
  ros::Subscriber joint_sub_;
  std::mutex joint_mutex_;
  std::map<std::string, double> joint_positions_;
  ros::WallTime joint_time_;
  int failures_ = 0;
};

}  // namespace srp_ros
