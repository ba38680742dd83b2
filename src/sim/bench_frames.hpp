// The frames of a BOP dataset as the pose benchmarks read them (`srp bench` and the baselines in
// bench/baselines): per image of DATASET/test/<scene>/ (scenes in name order, images in id order)
// the depth, the camera (scene_camera.json; its cam_R_w2c / cam_t_w2c, when present, is the table
// pose), the detections and the number of targets.
// Detections: from `detections_file` in the scene folder (default detections_gt.json, as `srp gen`
// writes it, keyed by image id); without it the GT visible boxes of scene_gt_info.json with
// visib_fract >= 0.1 (or 100 visible pixels where the file has no visib_fract). The target count
// is the image's GT instance count (the number of detections without scene_gt.json).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "perceive/detections.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace srp::sim {

struct BenchFrame {
  int scene_id = 0, im_id = 0;
  DepthImage depth;
  Camera camera;  // width and height those of the depth image
  std::optional<Pose> camera_from_table;
  std::vector<srp::Detection> detections;  // perceive's type (not sim::Detection)
  int target_count = 0;
  bool target_count_from_gt = false;  // scene_gt.json gave it (else it is the detections' count)
  // The GT visible boxes that `srp eval` counts as targets (empty without scene_gt_info.json), to
  // score a detector against; and the colour image's path (the file may not exist).
  std::vector<srp::Detection> gt_boxes;
  std::string rgb_path;
};

struct BenchFrameOptions {
  std::string detections_file = "detections_gt.json";
  int max_scenes = 1 << 30;
  int max_images = 1 << 30;  // per scene
};

// True when DATASET/dataset_info.json says "pose_mode": "upright" (objects stand on the table:
// a 3-DoF set); false when it says otherwise or is missing or unreadable.
bool dataset_is_upright(const std::string& dataset);

// How many frames for_each_bench_frame visits (reads only the scene_camera.json files).
int count_bench_frames(const std::string& dataset, const BenchFrameOptions& options);

// Calls visit once per frame, in order. Throws srp::Error naming the file (no test/ folder, no
// detections for a scene, malformed files); exceptions from visit propagate.
void for_each_bench_frame(const std::string& dataset, const BenchFrameOptions& options,
                          const std::function<void(const BenchFrame&)>& visit);

}  // namespace srp::sim
