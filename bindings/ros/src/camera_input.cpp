#include "camera_input.hpp"

#include "scene_messages.hpp"

namespace srp_ros {

CameraInput::CameraInput(ros::NodeHandle& nh, const std::string& table_frame, bool with_detections, double depth_unit_mm)
    : table_frame_(table_frame),
      depth_unit_mm_(depth_unit_mm),
      tf_listener_(tf_buffer_),
      depth_(nh, "depth_registered/image_raw", 3),
      info_(nh, "rgb/camera_info", 3) {
  if (with_detections) {
    detections_.subscribe(nh, "detections", 3);
    sync3_ = std::make_unique<
        message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo, srp_msgs::DetectionArray>>(
        depth_, info_, detections_, 10);
    sync3_->registerCallback(&CameraInput::on_frame, this);
  } else {
    sync2_ = std::make_unique<message_filters::TimeSynchronizer<sensor_msgs::Image, sensor_msgs::CameraInfo>>(depth_, info_, 10);
    sync2_->registerCallback(&CameraInput::on_depth_frame, this);
  }
}

void CameraInput::on_depth_frame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info) {
  on_frame(depth, info, nullptr);
}

void CameraInput::on_frame(const sensor_msgs::ImageConstPtr& depth, const sensor_msgs::CameraInfoConstPtr& info,
                           const srp_msgs::DetectionArrayConstPtr& detections) {
  CameraShot shot;
  shot.depth = depth;
  shot.info = info;
  shot.detections = detections;
  if (!table_frame_.empty()) {
    try {
      const auto t = tf_buffer_.lookupTransform(depth->header.frame_id, table_frame_, depth->header.stamp,
                                                ros::Duration(0.5));
      shot.camera_from_table = pose_of(t.transform);
      shot.has_camera_from_table = true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5, "camera: no %s -> %s transform (%s): the table plane is fitted to the depth",
                        depth->header.frame_id.c_str(), table_frame_.c_str(), e.what());
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (latest_.depth && depth->header.stamp <= latest_.depth->header.stamp) {
    ROS_ERROR("camera: frame stamped %.6f is not newer than the last one (%.6f): skipped (out-of-order stamps)",
              depth->header.stamp.toSec(), latest_.depth->header.stamp.toSec());
    return;
  }
  latest_ = shot;
  arrived_.notify_all();
}

bool CameraInput::wait_for(const ros::Time& after, double timeout_s, CameraShot& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  const bool ok = arrived_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    return latest_.depth && latest_.depth->header.stamp > after;
  });
  if (ok) out = latest_;
  return ok;
}

srp_frame CameraInput::frame_of(const CameraShot& shot) const {
  srp_frame f = srp_ros::frame_of(nullptr, *shot.depth, *shot.info, depth_unit_mm_);
  f.has_camera_from_table = shot.has_camera_from_table ? 1 : 0;
  if (shot.has_camera_from_table) f.camera_from_table = shot.camera_from_table;
  return f;
}

}  // namespace srp_ros
