// The robot's head camera as the task node sees it: depth_registered/image_raw + rgb/camera_info
// (+ detections, srp_msgs/DetectionArray, when the detections come from a topic) paired by
// exact stamp, the newest pair kept; the table's pose in the camera frame from TF (~table_frame,
// "" = none: srp_estimate then fits the table plane to the depth).
#pragma once

#include "frame_conversion.hpp"

#include <srp_msgs/DetectionArray.h>

#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

namespace srp_ros {

struct CameraShot {
  sensor_msgs::ImageConstPtr depth;
  sensor_msgs::CameraInfoConstPtr info;
  srp_msgs::DetectionArrayConstPtr detections;  // null without a detections topic
  bool has_camera_from_table = false;
  srp_pose camera_from_table{};
};

class CameraInput {
 public:
  // with_detections: also pair srp_msgs/DetectionArray on `detections`.
  CameraInput(ros::NodeHandle& nh, const std::string& table_frame, bool with_detections, double depth_unit_mm);
  // Waits (up to timeout_s, wall clock) for a frame stamped after `after` and returns it; false on
  // a timeout. Called from a thread other than the one spinning the callbacks.
  bool wait_for(const ros::Time& after, double timeout_s, CameraShot& out);
  // An srp_frame viewing `shot` (which must outlive it). FrameError on bad input.
  srp_frame frame_of(const CameraShot& shot) const;

 private:
  void on_depth_frame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info);
  void on_frame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info,
                const srp_msgs::DetectionArrayConstPtr& detections);

  std::string table_frame_;
  double depth_unit_mm_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::Image> depth_;
  message_filters::Subscriber<sensor_msgs::CameraInfo> info_;
  message_filters::Subscriber<srp_msgs::DetectionArray> detections_;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo>> sync2_;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo, srp_msgs::DetectionArray>>
      sync3_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  CameraShot latest_;
};

}  // namespace srp_ros
