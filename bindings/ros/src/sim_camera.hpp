// The simulated head camera's topics (srp_sim_robot_node): one srp_frame of the simulator (depth
// with its table frame) and the true scene it was taken of become depth (32FC1), an rgb8 picture
// of the objects (srp_render's label image, a colour per catalog id over grey), CameraInfo,
// srp_msgs/DetectionArray (each visible object's box of at least 40 pixels, scored larger
// first, as `srp tray-demo` does) and TF camera -> table, all with one stamp.
#pragma once

#include <srp/srp.h>

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <string>

namespace srp_ros {

class SimCamera {
 public:
  // Topics under head_camera/ of nh; ~camera_frame, ~table_frame from pnh.
  SimCamera(ros::NodeHandle& nh, ros::NodeHandle& pnh, const srp_catalog* catalog);
  void publish(const srp_frame& frame, const srp_scene* truth, const ros::Time& stamp);

 private:
  const srp_catalog* catalog_;
  std::string camera_frame_, table_frame_;
  ros::Publisher depth_, rgb_, info_, detections_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace srp_ros
