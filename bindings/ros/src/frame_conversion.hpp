// sensor_msgs/Image + CameraInfo <-> srp_frame. Depth: 16UC1 (ROS's convention: millimetres,
// `depth_unit_mm` of them per unit) or 32FC1 (metres); colour: rgb8 or bgr8. The frame's views
// point into the messages, so they must outlive it. Anything else is a FrameError naming the topic
// field that is wrong; the nodes log it and wait for the next frame.
#pragma once

#include <srp/srp.h>

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <stdexcept>
#include <vector>

namespace srp_ros {

class FrameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The pinhole intrinsics of a CameraInfo (K; distortion is ignored: the frames are expected
// rectified). FrameError when K is unset (fx or fy 0: an uncalibrated camera) or the size is 0.
srp_intrinsics intrinsics_of(const sensor_msgs::CameraInfo& info);

// rgb may be null (no colour). The colour image must have the depth's size.
srp_frame frame_of(const sensor_msgs::Image* rgb, const sensor_msgs::Image& depth,
                   const sensor_msgs::CameraInfo& info, double depth_unit_mm);

// The other way, for the simulated camera: CameraInfo of intrinsics (plumb-bob, no distortion)
// and a 32FC1 image of an SRP_DEPTH_F32 view.
sensor_msgs::CameraInfo camera_info_of(const srp_intrinsics& k, const std_msgs::Header& header);
sensor_msgs::Image depth_image_of(const srp_depth_view& depth, const std_msgs::Header& header);

}  // namespace srp_ros
