// The loop every baseline shares: per frame of a BOP dataset (sim/bench_frames.hpp: the same frames
// and detections as `srp bench`) and per detection, the scene cloud inside the box, the model cloud
// of the detection's label, one pose from the method, one BOP results row.
#pragma once

#include "icp_refine.hpp"
#include "io/bop.hpp"
#include "model/catalog.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srp::baselines {

// What a method gets for one detection.
struct DetectionInput {
  const ObjectModel& object;
  const ModelCloud& model;
  NormalCloud::ConstPtr scene;             // camera frame, table removed, 3 mm voxels, with normals
  std::optional<Pose> camera_from_table;   // the dataset's, else fitted (may be absent in 6-DoF)
  bool upright = false;                    // a 3-DoF set: objects stand on the table (table known)
  uint64_t seed = 0;                       // this detection's own stream
};

struct PoseEstimate {
  Pose camera_from_model = Pose::Identity();
  double score = 0;  // alignment_score of the final pose
};

class PoseMethod {
 public:
  virtual ~PoseMethod() = default;
  // Empty when the method finds no pose (too few points, no match).
  virtual std::optional<PoseEstimate> estimate(const DetectionInput& input) = 0;
};

std::unique_ptr<PoseMethod> make_fpfh_ransac_icp();
std::unique_ptr<PoseMethod> make_ppf_icp();
std::unique_ptr<PoseMethod> make_bf_icp();

struct RunOptions {
  std::string method;  // fpfh | ppf | bficp
  int max_scenes = 1 << 30, max_images = 1 << 30;
  uint64_t seed = 1;
  double scene_voxel = 0.003;   // metres
  int model_points = 4000;      // surface samples per object
};

struct RunSummary {
  int images = 0, detections = 0, estimated = 0;
  std::vector<double> seconds;  // per image
};

// Runs the method over the dataset; fills `results` (one row per estimated detection, time = the
// image's seconds). Throws srp::Error naming the file on bad input.
RunSummary run_baseline(const std::string& dataset, const RunOptions& options, std::vector<BopResult>& results);

}  // namespace srp::baselines
