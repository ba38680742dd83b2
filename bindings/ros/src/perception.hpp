// DIGEST through the C ABI for the nodes: a catalog, the estimate options from ROS parameters,
// detections from srp_msgs/DetectionArray or the built-in LINEMOD detector (made for the first
// camera it sees, rebuilt when the intrinsics change).
#pragma once

#include "srp_handles.hpp"

#include <srp_msgs/DetectionArray.h>

#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace srp_ros {

struct PerceptionParams {
  std::string catalog = "tableware";  // "tableware", a catalog JSON file or a BOP models folder
  std::string scratch_dir = "/tmp/srp_ros";  // where "tableware" is written
  int count = 0;                      // objects to estimate; 0 = one per detection
  std::string mode = "6dof";          // or "3dof", "upright"
  int particles = 0, iterations = 0;  // 0 = srp_estimate_options_init's
  int seed = 1;
  int threads = 0;                    // 0 = all cores
  std::string detector = "topic";     // "topic" (srp_msgs/DetectionArray) or "linemod"
  std::string detector_cache;         // LINEMOD template cache file ("" = build in memory)
  double depth_unit_mm = 1.0;         // millimetres per 16UC1 unit (ROS: 1)
};

// Reads the parameters under `nh` (~catalog, ~count, ~mode, ~particles, ~iterations, ~seed,
// ~threads, ~detector, ~detector_cache, ~depth_unit_mm, ~scratch_dir); unset ones keep the defaults.
PerceptionParams perception_params(const ros::NodeHandle& nh, PerceptionParams defaults = {});

// Views into `msg` (its class arrays): valid while msg lives.
std::vector<srp_detection> detections_of(const srp_msgs::DetectionArray& msg);

class Perceiver {
 public:
  explicit Perceiver(const PerceptionParams& params);
  const srp_catalog* catalog() const { return catalog_.get(); }
  const PerceptionParams& params() const { return params_; }
  bool uses_linemod() const { return params_.detector == "linemod"; }
  // The estimated scene of `frame`; detections == nullptr runs the built-in detector. Error on a
  // failed call (no detections: SRP_E_NO_SOLUTION).
  Scene estimate(const srp_frame& frame, const std::vector<srp_detection>* detections);

 private:
  std::vector<srp_detection> detect(const srp_frame& frame);

  PerceptionParams params_;
  Catalog catalog_;
  srp_estimate_options options_;
  Detector detector_;
  srp_intrinsics detector_camera_{};
  Detections last_detections_;
};

}  // namespace srp_ros
