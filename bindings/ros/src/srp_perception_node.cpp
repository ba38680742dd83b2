// srp_perception_node: DIGEST on a ROS camera. Subscribes (relative names, remap them)
//   rgb/image_raw (rgb8 | bgr8), depth_registered/image_raw (16UC1 mm | 32FC1 m), rgb/camera_info,
//   detections (srp_msgs/DetectionArray; with ~detector topic)
// paired by exact stamp, and publishes per frame ~poses (geometry_msgs/PoseArray, camera frame,
// in scene order), ~markers (visualization_msgs/MarkerArray), ~scene_graph_json and
// ~scene_graph_dot (std_msgs/String), ~scene_json (std_msgs/String: scene JSON) and a TF frame
// per object (~frame_prefix + name + _k, parent: the image's frame). Parameters: perception.hpp.
// Bad input (no CameraInfo, an unknown encoding, a stamp older than the last frame's) is a ROS
// error naming it; the frame is skipped and the node keeps running.
#include "frame_conversion.hpp"
#include "perception.hpp"
#include "scene_messages.hpp"

#include <geometry_msgs/PoseArray.h>
#include <message_filters/subscriber.h>
#include <message_filters/time_synchronizer.h>
#include "node_main.hpp"

#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>

namespace srp_ros {

using sensor_msgs::CameraInfoConstPtr;
using sensor_msgs::ImageConstPtr;

class PerceptionNode {
 public:
  PerceptionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : perceiver_(perception_params(pnh)),
        rgb_(nh, "rgb/image_raw", 5),
        depth_(nh, "depth_registered/image_raw", 5),
        info_(nh, "rgb/camera_info", 5) {
    pnh.param<std::string>("frame_prefix", frame_prefix_, "srp/");
    poses_ = pnh.advertise<geometry_msgs::PoseArray>("poses", 5);
    markers_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 5);
    graph_json_ = pnh.advertise<std_msgs::String>("scene_graph_json", 5);
    graph_dot_ = pnh.advertise<std_msgs::String>("scene_graph_dot", 5);
    scene_json_ = pnh.advertise<std_msgs::String>("scene_json", 5);
    if (perceiver_.uses_linemod()) {
      sync3_ = std::make_unique<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::Image, sensor_msgs::CameraInfo>>(
          rgb_, depth_, info_, 10);
      sync3_->registerCallback(&PerceptionNode::on_rgbd, this);
    } else {
      detections_ = std::make_unique<message_filters::Subscriber<srp_msgs::DetectionArray>>(nh, "detections", 5);
      sync4_ = std::make_unique<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::Image,
                                                                  sensor_msgs::CameraInfo, srp_msgs::DetectionArray>>(
          rgb_, depth_, info_, *detections_, 10);
      sync4_->registerCallback(&PerceptionNode::on_rgbd_detections, this);
    }
    // What the synchroniser cannot say: frames arrive but one of their partners never does.
    depth_.registerCallback(&PerceptionNode::on_depth, this);
    info_.registerCallback(&PerceptionNode::on_info, this);
    watchdog_ = nh.createWallTimer(ros::WallDuration(2.0), [this](const ros::WallTimerEvent&) { check_partners(); });
    ROS_INFO("srp_perception_node: catalog %s, detections from %s, seed %d", perceiver_.params().catalog.c_str(),
             perceiver_.uses_linemod() ? "the built-in LINEMOD detector" : "the detections topic",
             perceiver_.params().seed);
  }

 private:
  void on_depth(const ImageConstPtr&) { ++depth_seen_; }
  void on_info(const CameraInfoConstPtr&) { ++info_seen_; }
  void on_rgbd(const ImageConstPtr& rgb, const ImageConstPtr& depth, const CameraInfoConstPtr& info) {
    on_frame(*rgb, *depth, *info, nullptr);
  }
  void on_rgbd_detections(const ImageConstPtr& rgb, const ImageConstPtr& depth, const CameraInfoConstPtr& info,
                          const srp_msgs::DetectionArrayConstPtr& detections) {
    on_frame(*rgb, *depth, *info, detections.get());
  }

  void check_partners() {
    if (depth_seen_ > depth_checked_ && info_seen_ == info_checked_)
      ROS_ERROR("srp_perception_node: %d depth frames on %s but no CameraInfo on %s: nothing is estimated",
                depth_seen_ - depth_checked_, depth_.getTopic().c_str(), info_.getTopic().c_str());
    depth_checked_ = depth_seen_;
    info_checked_ = info_seen_;
  }

  void on_frame(const sensor_msgs::Image& rgb, const sensor_msgs::Image& depth, const sensor_msgs::CameraInfo& info,
                const srp_msgs::DetectionArray* detections) {
    const ros::Time stamp = depth.header.stamp;
    if (have_last_ && stamp <= last_stamp_) {
      ROS_ERROR("srp_perception_node: frame stamped %.6f is not newer than the last one (%.6f): skipped "
                "(out-of-order stamps)",
                stamp.toSec(), last_stamp_.toSec());
      return;
    }
    try {
      const srp_frame frame = frame_of(&rgb, depth, info, perceiver_.params().depth_unit_mm);
      std::vector<srp_detection> given;
      if (detections) given = detections_of(*detections);
      const Scene scene = perceiver_.estimate(frame, detections ? &given : nullptr);
      last_stamp_ = stamp;
      have_last_ = true;
      publish(scene.get(), depth.header);
    } catch (const FrameError& e) {
      ROS_ERROR("srp_perception_node: frame %.6f skipped: %s", stamp.toSec(), e.what());
    } catch (const Error& e) {
      ROS_ERROR("srp_perception_node: frame %.6f: %s", stamp.toSec(), e.what());
    }
  }

  void publish(const srp_scene* scene, const std_msgs::Header& header) {
    const SceneGraph graph = build_graph(perceiver_.catalog(), scene);
    std_msgs::String s;
    s.data = graph_json(graph.get());
    graph_json_.publish(s);
    s.data = graph_dot(graph.get());
    graph_dot_.publish(s);
    s.data = scene_json(scene);
    scene_json_.publish(s);
    markers_.publish(markers_of(perceiver_.catalog(), scene, header, "srp"));
    for (const auto& t : transforms_of(perceiver_.catalog(), scene, header, frame_prefix_)) tf_.sendTransform(t);
    // Last: a client waiting for the poses finds the rest already sent.
    poses_.publish(pose_array_of(scene, header));
  }

  Perceiver perceiver_;
  message_filters::Subscriber<sensor_msgs::Image> rgb_, depth_;
  message_filters::Subscriber<sensor_msgs::CameraInfo> info_;
  std::unique_ptr<message_filters::Subscriber<srp_msgs::DetectionArray>> detections_;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::Image, sensor_msgs::CameraInfo>> sync3_;
  std::unique_ptr<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::Image, sensor_msgs::CameraInfo,
                                                    srp_msgs::DetectionArray>>
      sync4_;
  ros::Publisher poses_, markers_, graph_json_, graph_dot_, scene_json_;
  tf2_ros::TransformBroadcaster tf_;
  std::string frame_prefix_;
  ros::WallTimer watchdog_;
  int depth_seen_ = 0, depth_checked_ = 0, info_seen_ = 0, info_checked_ = 0;
  ros::Time last_stamp_;
  bool have_last_ = false;
};

}  // namespace srp_ros

int main(int argc, char** argv) {
  return srp_ros::run_node<srp_ros::PerceptionNode>(argc, argv, "srp_perception_node", 0);
}
