// srp_sim_robot_node: libsrp's simulated robot (srp_sim_robot) behind a Fetch's ROS interfaces,
// so srp_task_node and the perception node run in a real ROS graph without hardware:
//   arm_controller/follow_joint_trajectory (control_msgs/FollowJointTrajectory action server),
//   gripper_controller/gripper_action (control_msgs/GripperCommand action server),
//   joint_states (sensor_msgs/JointState, ~joint_rate Hz),
//   head_camera/depth_registered/image_raw (32FC1), head_camera/rgb/image_raw (rgb8: the true
//   scene's objects drawn in a colour per catalog id over grey), head_camera/rgb/camera_info,
//   head_camera/detections (srp_msgs/DetectionArray: the true visible boxes of at least 40 pixels,
//   the stand-in detector of `srp tray-demo`), all at ~camera_rate Hz with one stamp, and TF
//   ~camera_frame -> ~table_frame.
// Parameters: ~robot (robot config JSON), ~scene (the true start, scene JSON with a table frame),
// ~catalog ("tableware"), ~scratch_dir, ~seed, ~sensor_noise, ~camera_rate, ~joint_rate, and
// ~stall_goal: the arm goal of this (0-based) index is accepted and never finished (a dead
// controller; -1 = none); ~abort_goal: the arm goal of this index is aborted at once
// (PATH_TOLERANCE_VIOLATED, as a controller reports a collision; -1 = none).
#include "frame_conversion.hpp"
#include "scene_messages.hpp"
#include "sim_camera.hpp"
#include "srp_handles.hpp"

#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>

#include <actionlib/server/simple_action_server.h>
#include "node_main.hpp"

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>

#include <filesystem>
#include <mutex>

namespace srp_ros {

using ArmServer = actionlib::SimpleActionServer<control_msgs::FollowJointTrajectoryAction>;
using GripperServer = actionlib::SimpleActionServer<control_msgs::GripperCommandAction>;

class SimRobotNode {
 public:
  SimRobotNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        arm_(nh, "arm_controller/follow_joint_trajectory", [this](const auto& g) { on_arm_goal(*g); }, false),
        gripper_(nh, "gripper_controller/gripper_action", [this](const auto& g) { on_gripper_goal(*g); }, false) {
    std::string robot_path, scene_path, catalog_path, scratch;
    pnh.param<std::string>("robot", robot_path, "");
    pnh.param<std::string>("scene", scene_path, "");
    pnh.param<std::string>("catalog", catalog_path, "tableware");
    pnh.param<std::string>("scratch_dir", scratch, "/tmp/srp_ros_sim");
    pnh.param("stall_goal", stall_goal_, -1);
    pnh.param("abort_goal", abort_goal_, -1);
    int seed = 1;
    bool noise = true;
    pnh.param("seed", seed, seed);
    pnh.param("sensor_noise", noise, noise);
    if (robot_path.empty() || scene_path.empty()) throw Error("parameters ~robot and ~scene are required", SRP_E_INVALID_ARG);
    std::filesystem::create_directories(scratch);
    catalog_ = load_catalog(catalog_path, scratch + "/tableware");
    robot_ = load_robot(robot_path);
    const Scene truth = load_scene(scene_path);
    srp_sim_options o;
    srp_sim_options_init(&o);
    o.seed = uint64_t(seed);
    o.sensor_noise = noise ? 1 : 0;
    srp_sim_robot* sim = nullptr;
    check(srp_sim_robot_create(catalog_.get(), robot_.get(), truth.get(), &o, &sim), "srp_sim_robot_create");
    sim_.reset(sim);
    sim_controller_.struct_size = sizeof sim_controller_;
    check(srp_sim_robot_controller(sim_.get(), &sim_controller_), "srp_sim_robot_controller");
    srp_robot_info info{};
    info.struct_size = sizeof info;
    check(srp_robot_get_info(robot_.get(), &info), "srp_robot_get_info");
    min_opening_ = info.min_opening;
    for (int32_t i = 0; i < info.dof; ++i) {
      srp_joint_info j{};
      j.struct_size = sizeof j;
      check(srp_robot_joint(robot_.get(), i, &j), "srp_robot_joint");
      joint_names_.push_back(j.name);
    }
    camera_ = std::make_unique<SimCamera>(nh, pnh, catalog_.get());
    double camera_rate = 2, joint_rate = 20;
    pnh.param("camera_rate", camera_rate, camera_rate);
    pnh.param("joint_rate", joint_rate, joint_rate);
    joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    joint_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / joint_rate), [this](const ros::WallTimerEvent&) { publish_joints(); });
    camera_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / camera_rate), [this](const ros::WallTimerEvent&) { publish_camera(); });
    arm_.start();
    gripper_.start();
    ROS_INFO("srp_sim_robot_node: %zu arm joints, scene %s%s", joint_names_.size(), scene_path.c_str(),
             stall_goal_ >= 0 ? (", arm goal " + std::to_string(stall_goal_) + " stalls").c_str() : "");
  }

 private:
  void publish_joints() {
    std::vector<double> q(joint_names_.size());
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (sim_controller_.joint_state(sim_controller_.user, q.data(), int32_t(q.size())) != 0) return;
    }
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    js.name = joint_names_;
    js.position = q;
    joints_pub_.publish(js);
  }

  void publish_camera() {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      srp_frame frame;
      srp_frame_init(&frame);
      if (sim_controller_.observe(sim_controller_.user, &frame) != 0) throw Error("the simulator did not observe", SRP_E_INTERNAL);
      srp_scene* truth = nullptr;
      check(srp_sim_robot_scene(sim_.get(), &truth), "srp_sim_robot_scene");
      camera_->publish(frame, Scene(truth).get(), ros::Time::now());
    } catch (const std::exception& e) {
      ROS_ERROR("srp_sim_robot_node: camera: %s", e.what());
    }
  }

  // The goal's points in the robot's joint order (by name); false when a joint is missing.
  bool arm_order(const trajectory_msgs::JointTrajectory& t, std::vector<double>& times, std::vector<double>& q,
                 std::vector<double>& v, std::string& why) const {
    std::vector<size_t> column;
    for (const auto& name : joint_names_) {
      const auto it = std::find(t.joint_names.begin(), t.joint_names.end(), name);
      if (it == t.joint_names.end()) {
        why = "the goal has no joint " + name;
        return false;
      }
      column.push_back(size_t(it - t.joint_names.begin()));
    }
    for (const auto& p : t.points) {
      if (p.positions.size() != t.joint_names.size()) {
        why = "a point has " + std::to_string(p.positions.size()) + " positions for " +
              std::to_string(t.joint_names.size()) + " joints";
        return false;
      }
      times.push_back(p.time_from_start.toSec());
      for (size_t c : column) {
        q.push_back(p.positions[c]);
        v.push_back(p.velocities.size() == p.positions.size() ? p.velocities[c] : 0.0);
      }
    }
    if (times.empty()) why = "the trajectory has no points";
    return !times.empty();
  }

  void on_arm_goal(const control_msgs::FollowJointTrajectoryGoal& goal) {
    const int index = goals_++;
    control_msgs::FollowJointTrajectoryResult result;
    if (index == stall_goal_) {
      ROS_WARN("srp_sim_robot_node: arm goal %d accepted and left unfinished (~stall_goal)", index);
      while (ros::ok() && !arm_.isPreemptRequested()) ros::WallDuration(0.01).sleep();
      arm_.setPreempted(result, "stalled (~stall_goal)");
      return;
    }
    std::vector<double> times, q, v;
    std::string why;
    if (index == abort_goal_) {
      result.error_code = control_msgs::FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED;
      result.error_string = "aborted (~abort_goal)";
      arm_.setAborted(result, result.error_string);
      return;
    }
    if (!arm_order(goal.trajectory, times, q, v, why)) {
      result.error_code = control_msgs::FollowJointTrajectoryResult::INVALID_JOINTS;
      result.error_string = why;
      arm_.setAborted(result, why);
      return;
    }
    int32_t r = 0;
    const ros::WallTime t0 = ros::WallTime::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      r = sim_controller_.execute_trajectory(sim_controller_.user, int32_t(times.size()), int32_t(joint_names_.size()),
                                             times.data(), q.data(), v.data());
    }
    ROS_INFO("srp_sim_robot_node: arm goal %d (%zu points, %.2f s of motion) %s in %.2f s", index, times.size(),
             times.back(), r == 0 ? "done" : "stopped", (ros::WallTime::now() - t0).toSec());
    publish_joints();
    if (r != 0) {
      result.error_code = control_msgs::FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED;
      result.error_string = "the simulated arm stopped (a collision, or the trajectory does not start where the arm is)";
      arm_.setAborted(result, result.error_string);
      return;
    }
    result.error_code = control_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
    arm_.setSucceeded(result);
  }

  void on_gripper_goal(const control_msgs::GripperCommandGoal& goal) {
    const bool close = goal.command.position <= min_opening_ + 1e-6;
    int32_t r = 0;
    const ros::WallTime t0 = ros::WallTime::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      r = sim_controller_.set_gripper(sim_controller_.user, goal.command.position, close ? 1 : 0);
    }
    ROS_INFO("srp_sim_robot_node: gripper %s in %.2f s%s", close ? "closed" : "opened",
             (ros::WallTime::now() - t0).toSec(), close && r != 0 ? " on nothing" : "");
    control_msgs::GripperCommandResult result;
    result.position = goal.command.position;
    result.effort = close && r == 0 ? goal.command.max_effort : 0.0;
    // Fetch's convention: closing on an object stalls short of the goal.
    result.stalled = close && r == 0;
    result.reached_goal = !result.stalled && r == 0;
    if (close && r != 0) result.reached_goal = true;  // closed fully: nothing between the fingers
    if (!close && r != 0) {
      gripper_.setAborted(result, "the simulated gripper did not open");
      return;
    }
    gripper_.setSucceeded(result);
  }

  ros::NodeHandle nh_;
  Catalog catalog_;
  Robot robot_;
  SimRobot sim_;
  srp_controller sim_controller_{};
  std::vector<std::string> joint_names_;
  double min_opening_ = 0;
  int stall_goal_ = -1, abort_goal_ = -1, goals_ = 0;
  std::mutex mutex_;
  std::unique_ptr<SimCamera> camera_;
  ros::Publisher joints_pub_;
  ros::WallTimer joint_timer_, camera_timer_;
  ArmServer arm_;
  GripperServer gripper_;
};

}  // namespace srp_ros

// The action servers run their goals on their own threads; timers and topics on two more.
int main(int argc, char** argv) {
  return srp_ros::run_node<srp_ros::SimRobotNode>(argc, argv, "srp_sim_robot", 2);
}
