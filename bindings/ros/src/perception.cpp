#include "perception.hpp"

#include <ros/ros.h>

#include <filesystem>

namespace srp_ros {

PerceptionParams perception_params(const ros::NodeHandle& nh, PerceptionParams p) {
  nh.param("catalog", p.catalog, p.catalog);
  nh.param("scratch_dir", p.scratch_dir, p.scratch_dir);
  nh.param("count", p.count, p.count);
  nh.param("mode", p.mode, p.mode);
  nh.param("particles", p.particles, p.particles);
  nh.param("iterations", p.iterations, p.iterations);
  nh.param("seed", p.seed, p.seed);
  nh.param("threads", p.threads, p.threads);
  nh.param("detector", p.detector, p.detector);
  nh.param("detector_cache", p.detector_cache, p.detector_cache);
  nh.param("depth_unit_mm", p.depth_unit_mm, p.depth_unit_mm);
  return p;
}

std::vector<srp_detection> detections_of(const srp_msgs::DetectionArray& msg) {
  std::vector<srp_detection> out;
  for (const auto& d : msg.detections) {
    srp_detection c{};
    c.x = d.x;
    c.y = d.y;
    c.width = d.width;
    c.height = d.height;
    c.label = d.label;
    c.score = d.score;
    if (d.class_ids.size() != d.class_scores.size())
      throw Error("detection: " + std::to_string(d.class_ids.size()) + " class_ids but " +
                      std::to_string(d.class_scores.size()) + " class_scores",
                  SRP_E_INVALID_ARG);
    c.num_scores = int32_t(d.class_ids.size());
    c.class_ids = d.class_ids.empty() ? nullptr : d.class_ids.data();
    c.class_scores = d.class_scores.empty() ? nullptr : d.class_scores.data();
    out.push_back(c);
  }
  return out;
}

Perceiver::Perceiver(const PerceptionParams& params) : params_(params) {
  if (params_.mode != "6dof" && params_.mode != "3dof" && params_.mode != "upright")
    throw Error("parameter mode is '" + params_.mode + "' (expected 6dof, 3dof or upright)", SRP_E_INVALID_ARG);
  if (params_.detector != "topic" && params_.detector != "linemod")
    throw Error("parameter detector is '" + params_.detector + "' (expected topic or linemod)", SRP_E_INVALID_ARG);
  if (params_.count < 0 || params_.count > 64)
    throw Error("parameter count is " + std::to_string(params_.count) + " (expected 0..64)", SRP_E_INVALID_ARG);
  if (params_.seed < 0) throw Error("parameter seed must be >= 0", SRP_E_INVALID_ARG);
  if (params_.catalog == "tableware") std::filesystem::create_directories(params_.scratch_dir);
  catalog_ = load_catalog(params_.catalog, params_.scratch_dir + "/tableware");
  srp_estimate_options_init(&options_);
  options_.mode = params_.mode == "3dof" ? SRP_MODE_3DOF : params_.mode == "upright" ? SRP_MODE_UPRIGHT : SRP_MODE_6DOF;
  if (params_.particles > 0) options_.particles = params_.particles;
  if (params_.iterations > 0) options_.iterations = params_.iterations;
  options_.seed = uint64_t(params_.seed);
  options_.threads = params_.threads;
  // A node shutting down cancels the frame it is estimating (SRP_E_CANCELLED) rather than finish it.
  options_.progress = [](const srp_progress*, void*) { return ros::ok() ? 0 : 1; };
}

std::vector<srp_detection> Perceiver::detect(const srp_frame& frame) {
  const srp_intrinsics& k = frame.intrinsics;
  const srp_intrinsics& d = detector_camera_;
  if (!detector_ || k.fx != d.fx || k.fy != d.fy || k.cx != d.cx || k.cy != d.cy || k.width != d.width ||
      k.height != d.height) {
    srp_detector* made = nullptr;
    check(srp_detector_create_linemod(catalog_.get(), &k, nullptr,
                                      params_.detector_cache.empty() ? nullptr : params_.detector_cache.c_str(), &made),
          "srp_detector_create_linemod");
    detector_.reset(made);
    detector_camera_ = k;
  }
  srp_detections* found = nullptr;
  check(srp_detect(detector_.get(), catalog_.get(), &frame, &found), "srp_detect");
  last_detections_.reset(found);
  const srp_detection* array = nullptr;
  size_t n = 0;
  check(srp_detections_get(found, &array, &n), "srp_detections_get");
  return std::vector<srp_detection>(array, array + n);
}

Scene Perceiver::estimate(const srp_frame& frame, const std::vector<srp_detection>* detections) {
  const std::vector<srp_detection> found = detections ? *detections : detect(frame);
  const int count = params_.count > 0 ? params_.count : int(found.size());
  if (found.empty() || count == 0) throw Error("no detections in the frame", SRP_E_NO_SOLUTION);
  srp_scene* s = nullptr;
  check(srp_estimate(catalog_.get(), &frame, found.data(), found.size(), count, &options_, &s), "srp_estimate");
  return Scene(s);
}

}  // namespace srp_ros
