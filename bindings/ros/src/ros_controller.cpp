#include "ros_controller.hpp"

#include "srp_handles.hpp"

namespace srp_ros {

ControllerParams controller_params(const ros::NodeHandle& pnh) {
  ControllerParams p;
  pnh.param("arm_action", p.arm_action, p.arm_action);
  pnh.param("gripper_action", p.gripper_action, p.gripper_action);
  pnh.param("joint_states", p.joint_states, p.joint_states);
  pnh.param("server_wait_s", p.server_wait_s, p.server_wait_s);
  pnh.param("timeout_factor", p.timeout_factor, p.timeout_factor);
  pnh.param("timeout_margin_s", p.timeout_margin_s, p.timeout_margin_s);
  pnh.param("gripper_timeout_s", p.gripper_timeout_s, p.gripper_timeout_s);
  pnh.param("gripper_max_effort", p.gripper_max_effort, p.gripper_max_effort);
  pnh.param("observe_timeout_s", p.observe_timeout_s, p.observe_timeout_s);
  pnh.param("joint_state_timeout_s", p.joint_state_timeout_s, p.joint_state_timeout_s);
  return p;
}

RosController::RosController(ros::NodeHandle& nh, const srp_robot* robot, const ControllerParams& params,
                             CameraInput* camera)
    : params_(params), camera_(camera), arm_(nh, params.arm_action, false), gripper_(nh, params.gripper_action, false) {
  srp_robot_info info{};
  info.struct_size = sizeof info;
  check(srp_robot_get_info(robot, &info), "srp_robot_get_info");
  min_opening_ = info.min_opening;
  for (int32_t i = 0; i < info.dof; ++i) {
    srp_joint_info j{};
    j.struct_size = sizeof j;
    check(srp_robot_joint(robot, i, &j), "srp_robot_joint");
    joint_names_.push_back(j.name);
  }
  joint_sub_ = nh.subscribe(params.joint_states, 10, &RosController::on_joint_state, this);
}

srp_controller RosController::controller() {
  srp_controller c;
  srp_controller_init(&c);
  c.user = this;
  c.execute_trajectory = execute_cb;
  c.set_gripper = gripper_cb;
  c.joint_state = joints_cb;
  if (camera_) c.observe = observe_cb;
  c.report = report_cb;
  return c;
}

// No exception may cross back into libsrp: each callback answers with a status.
int32_t RosController::execute_cb(void* user, int32_t n, int32_t dof, const double* t, const double* q, const double* v) {
  try {
    return static_cast<RosController*>(user)->execute(n, dof, t, q, v);
  } catch (const std::exception& e) {
    return static_cast<RosController*>(user)->fail(std::string("arm: ") + e.what());
  }
}
int32_t RosController::gripper_cb(void* user, double opening, int32_t close) {
  try {
    return static_cast<RosController*>(user)->gripper(opening, close != 0);
  } catch (const std::exception& e) {
    return static_cast<RosController*>(user)->fail(std::string("gripper: ") + e.what());
  }
}
int32_t RosController::joints_cb(void* user, double* q, int32_t dof) {
  try {
    return static_cast<RosController*>(user)->joints(q, dof);
  } catch (const std::exception&) {
    return 1;
  }
}
int32_t RosController::observe_cb(void* user, srp_frame* out) {
  try {
    return static_cast<RosController*>(user)->observe(out);
  } catch (const std::exception& e) {
    ROS_ERROR("controller: observe: %s", e.what());
    return 1;
  }
}

int32_t RosController::report_cb(void* user, const srp_execution_step* step) {
  auto* self = static_cast<RosController*>(user);
  try {
    if (self->on_step) self->on_step(*step);
  } catch (const std::exception& e) {
    ROS_ERROR("controller: progress report: %s", e.what());
  }
  // Nonzero cancels the execution: the node is shutting down.
  return ros::ok() ? 0 : 1;
}

int32_t RosController::fail(const std::string& why) {
  ++failures_;
  ROS_ERROR("controller: %s (a controller failure: execution replans)", why.c_str());
  return 1;
}

int32_t RosController::execute(int32_t n, int32_t dof, const double* t, const double* q, const double* v) {
  if (dof != int32_t(joint_names_.size()) || n < 1)
    return fail("trajectory of " + std::to_string(n) + " points x " + std::to_string(dof) + " joints for a " +
                std::to_string(joint_names_.size()) + "-joint arm");
  if (!arm_.isServerConnected() && !arm_.waitForServer(ros::Duration(params_.server_wait_s)))
    return fail("no FollowJointTrajectory server on " + params_.arm_action + " after " +
                std::to_string(params_.server_wait_s) + " s");
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = joint_names_;
  for (int32_t i = 0; i < n; ++i) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(q + size_t(i) * size_t(dof), q + size_t(i + 1) * size_t(dof));
    p.velocities.assign(v + size_t(i) * size_t(dof), v + size_t(i + 1) * size_t(dof));
    p.time_from_start = ros::Duration(t[i]);
    goal.trajectory.points.push_back(p);
  }
  goal.trajectory.header.stamp = ros::Time::now();
  const double timeout = t[n - 1] * params_.timeout_factor + params_.timeout_margin_s;
  arm_.sendGoal(goal);
  if (!arm_.waitForResult(ros::Duration(timeout))) {
    arm_.cancelGoal();
    return fail("FollowJointTrajectory goal not finished after " + std::to_string(timeout) + " s (" +
                std::to_string(t[n - 1]) + " s of motion): cancelled");
  }
  const auto state = arm_.getState();
  const auto result = arm_.getResult();
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED || (result && result->error_code != 0))
    return fail("FollowJointTrajectory goal " + state.toString() + " (error_code " +
                std::to_string(result ? result->error_code : 0) + ": " + (result ? result->error_string : "") + ")");
  return 0;
}

int32_t RosController::gripper(double opening, bool close) {
  if (!gripper_.isServerConnected() && !gripper_.waitForServer(ros::Duration(params_.server_wait_s)))
    return fail("no GripperCommand server on " + params_.gripper_action);
  control_msgs::GripperCommandGoal goal;
  // A grasp commands the closed gripper: it stalls on the object.
  goal.command.position = close ? min_opening_ : opening;
  goal.command.max_effort = params_.gripper_max_effort;
  gripper_.sendGoal(goal);
  if (!gripper_.waitForResult(ros::Duration(params_.gripper_timeout_s))) {
    gripper_.cancelGoal();
    return fail("GripperCommand goal not finished after " + std::to_string(params_.gripper_timeout_s) + " s: cancelled");
  }
  const auto state = gripper_.getState();
  const auto result = gripper_.getResult();
  if (close) {
    // Holding something: the fingers stalled on it before closing fully.
    if (result && result->stalled && !result->reached_goal) return 0;
    ROS_WARN("controller: the gripper closed on nothing (%s)", state.toString().c_str());
    return 1;
  }
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED) return fail("GripperCommand open " + state.toString());
  return 0;
}

void RosController::on_joint_state(const sensor_msgs::JointStateConstPtr& msg) {
  std::lock_guard<std::mutex> lock(joint_mutex_);
  for (size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) joint_positions_[msg->name[i]] = msg->position[i];
  joint_time_ = ros::WallTime::now();
}

int32_t RosController::joints(double* q, int32_t dof) {
  if (dof != int32_t(joint_names_.size())) return 1;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.joint_state_timeout_s);
  while (ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(joint_mutex_);
      bool all = true;
      for (int32_t i = 0; i < dof; ++i) {
        const auto it = joint_positions_.find(joint_names_[size_t(i)]);
        if (it == joint_positions_.end()) all = false;
        else q[i] = it->second;
      }
      if (all) return 0;
    }
    if (ros::WallTime::now() > deadline) break;
    ros::WallDuration(0.02).sleep();
  }
  ROS_ERROR("controller: no joint_states for every arm joint within %.1f s", params_.joint_state_timeout_s);
  return 1;
}

int32_t RosController::observe(srp_frame* out) {
  CameraShot shot;
  // A frame taken after the arm stopped: stamped after this call.
  if (!camera_->wait_for(ros::Time::now(), params_.observe_timeout_s, shot)) {
    ROS_ERROR("controller: no camera frame within %.1f s", params_.observe_timeout_s);
    return 1;
  }
  shot_ = shot;
  *out = camera_->frame_of(shot_);
  return 0;
}

}  // namespace srp_ros
