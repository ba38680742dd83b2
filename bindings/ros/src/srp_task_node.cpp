// srp_task_node: the paper's two user steps as ROS services.
//   ~remember_goal (srp_msgs/RememberGoal): perceives what the head camera sees now and keeps it as
//     the goal (its scene graph's relations are the goal).
//   ~set_table (srp_msgs/SetTable): perceives the scene now, plans task and motion to the goal's
//     relations (srp_plan with the robot) and executes the plan (srp_execute) through the robot's
//     FollowJointTrajectory and GripperCommand servers (RosController), re-perceiving after each
//     place and replanning on a controller failure; every step goes out on ~progress
//     (srp_msgs/ExecutionProgress) and to the log.
// Camera topics as srp_perception_node's (depth_registered/image_raw, rgb/camera_info, detections;
// remap them); perception parameters as its (perception.hpp), controller parameters
// ros_controller.hpp; ~robot (robot config JSON, required), ~table_frame ("table"),
// ~max_replans, ~motion_seed.
#include "perception.hpp"
#include "ros_controller.hpp"
#include "scene_messages.hpp"

#include <srp_msgs/ExecutionProgress.h>
#include <srp_msgs/RememberGoal.h>
#include <srp_msgs/SetTable.h>

#include "node_main.hpp"

#include <ros/ros.h>

#include <mutex>

namespace srp_ros {

class TaskNode {
 public:
  TaskNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : perceiver_(perception_params(pnh, task_defaults())),
        robot_(load_robot(required(pnh, "robot"))),
        camera_(nh, pnh.param<std::string>("table_frame", "table"), !perceiver_.uses_linemod(),
                perceiver_.params().depth_unit_mm),
        controller_(nh, robot_.get(), controller_params(pnh), &camera_) {
    pnh.param("max_replans", max_replans_, 3);
    pnh.param("motion_seed", motion_seed_, 1);
    pnh.param("frame_timeout_s", frame_timeout_s_, 10.0);
    progress_ = pnh.advertise<srp_msgs::ExecutionProgress>("progress", 20);
    remember_ = pnh.advertiseService("remember_goal", &TaskNode::on_remember, this);
    set_table_ = pnh.advertiseService("set_table", &TaskNode::on_set_table, this);
    controller_.on_step = [this](const srp_execution_step& step) { on_step(step); };
    ROS_INFO("srp_task_node: ready (~remember_goal, ~set_table)");
  }

 private:
  static PerceptionParams task_defaults() {
    PerceptionParams p;
    p.particles = 250;  // as `srp tray-demo` perceives its scenes
    p.iterations = 200;
    return p;
  }

  static std::string required(const ros::NodeHandle& pnh, const char* name) {
    std::string v;
    if (!pnh.getParam(name, v) || v.empty()) throw Error(std::string("parameter ~") + name + " is required", SRP_E_INVALID_ARG);
    return v;
  }

  // The scene the camera sees in a frame taken after this call.
  Scene perceive_now() {
    CameraShot shot;
    if (!camera_.wait_for(ros::Time::now(), frame_timeout_s_, shot))
      throw Error("no camera frame within " + std::to_string(frame_timeout_s_) + " s", SRP_E_TIMEOUT);
    const srp_frame frame = camera_.frame_of(shot);
    std::vector<srp_detection> given;
    if (shot.detections) given = detections_of(*shot.detections);
    return perceiver_.estimate(frame, shot.detections ? &given : nullptr);
  }

  bool on_remember(srp_msgs::RememberGoal::Request&, srp_msgs::RememberGoal::Response& res) {
    std::lock_guard<std::mutex> lock(busy_);
    try {
      Scene goal = perceive_now();
      res.relations = relations_of(build_graph(perceiver_.catalog(), goal.get()).get());
      res.scene_json = scene_json(goal.get());
      goal_ = std::move(goal);
      res.success = true;
      std::string joined;
      for (const auto& r : res.relations) joined += (joined.empty() ? "" : ", ") + r;
      res.message = "goal remembered: " + joined;
      ROS_INFO("srp_task_node: %s", res.message.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      ROS_ERROR("srp_task_node: remember_goal: %s", e.what());
    }
    return true;
  }

  void on_step(const srp_execution_step& step) {
    srp_msgs::ExecutionProgress p;
    p.index = step.index;
    p.action = step.action;
    p.success = step.success != 0;
    p.message = step.message;
    p.observed = step.observed;
    p.seconds = step.seconds;
    progress_.publish(p);
    if (p.success)
      ROS_INFO("srp_task_node: step %d %s: done%s%s", p.index + 1, p.action.c_str(), p.observed.empty() ? "" : "; seen: ",
               p.observed.c_str());
    else
      ROS_WARN("srp_task_node: step %d %s: failed: %s", p.index + 1, p.action.c_str(), p.message.c_str());
  }

  void set_table(srp_msgs::SetTable::Response& res) {
    const Scene start = perceive_now();
    srp_plan_options po;
    srp_plan_options_init(&po);
    po.robot = robot_.get();
    po.motion_seed = uint64_t(motion_seed_);
    srp_task_plan* made = nullptr;
    check(srp_plan(perceiver_.catalog(), start.get(), goal_.get(), nullptr, &po, &made), "srp_plan");
    const TaskPlan plan(made);
    int32_t actions = 0;
    check(srp_task_plan_action_count(plan.get(), &actions), "srp_task_plan_action_count");
    ROS_INFO("srp_task_node: set_table: a plan of %d actions", actions);
    const srp_controller c = controller_.controller();
    srp_execute_options eo;
    srp_execute_options_init(&eo);
    eo.max_replans = max_replans_;
    srp_execution_report* done = nullptr;
    check(srp_execute(perceiver_.catalog(), robot_.get(), plan.get(), &c, &eo, &done), "srp_execute");
    const ExecutionReport report(done);
    srp_execution_summary s{};
    s.struct_size = sizeof s;
    check(srp_execution_report_summary(report.get(), &s), "srp_execution_report_summary");
    res.success = s.success != 0;
    res.steps = s.num_steps;
    res.replans = s.replans;
    res.seconds = s.seconds;
    res.message = s.success ? "the goal's relations hold" : s.message;
  }

  bool on_set_table(srp_msgs::SetTable::Request&, srp_msgs::SetTable::Response& res) {
    std::lock_guard<std::mutex> lock(busy_);
    try {
      if (!goal_) throw Error("no goal yet: call remember_goal first", SRP_E_INVALID_ARG);
      set_table(res);
      ROS_INFO("srp_task_node: set_table: %s after %d steps, %d replans, %.1f s (%s)",
               res.success ? "done" : "NOT done", res.steps, res.replans, res.seconds, res.message.c_str());
    } catch (const std::exception& e) {
      res.success = false;
      res.message = e.what();
      ROS_ERROR("srp_task_node: set_table: %s", e.what());
    }
    return true;
  }

  Perceiver perceiver_;
  Robot robot_;
  CameraInput camera_;
  RosController controller_;
  Scene goal_;
  std::mutex busy_;
  int max_replans_ = 3, motion_seed_ = 1;
  double frame_timeout_s_ = 10;
  ros::Publisher progress_;
  ros::ServiceServer remember_, set_table_;
};

}  // namespace srp_ros

// A service call blocks its thread for the whole execution; the action clients, joint_states and
// the camera keep being served on the others.
int main(int argc, char** argv) {
  return srp_ros::run_node<srp_ros::TaskNode>(argc, argv, "srp_task_node", 4);
}
