// BF-ICP, the paper's brute-force ICP baseline: ICP (icp_refine.hpp) from many initial poses, the
// model's bounding-box centre at the scene cloud's centroid pushed back along the view ray by a
// quarter of the model's diameter (the camera sees the front), orientations from a fixed grid:
// for upright sets yaws about the table normal only, else a uniform grid on SO(3) (a
// super-Fibonacci spiral, Alexa 2022). The pose with the best alignment score wins.
#include "baseline_common.hpp"

#include <cmath>

namespace srp::baselines {

namespace {

constexpr int kYaws = 24;         // upright sets: every 15 degrees
constexpr int kRotations = 48;    // 6-DoF sets: about 50 degrees apart
constexpr double kCoarseVoxel = 0.008;  // metres

// Alexa, "Super-Fibonacci Spirals: Fast, Low-Discrepancy Sampling of SO(3)", CVPR 2022.
std::vector<Eigen::Matrix3d> so3_grid(int n) {
  const double phi = std::sqrt(2.0), psi = 1.533751168755204288118041;
  std::vector<Eigen::Matrix3d> out;
  for (int i = 0; i < n; ++i) {
    const double s = i + 0.5, r = std::sqrt(s / n), R = std::sqrt(1.0 - s / n);
    const double alpha = 2 * M_PI * s / phi, beta = 2 * M_PI * s / psi;
    const Eigen::Quaterniond q(r * std::cos(alpha), R * std::sin(beta), R * std::cos(beta), r * std::sin(alpha));
    out.push_back(q.normalized().toRotationMatrix());
  }
  return out;
}

class BruteForceIcp : public PoseMethod {
 public:
  BruteForceIcp() : rotations_(so3_grid(kRotations)) {
    for (int i = 0; i < kYaws; ++i)
      yaws_.push_back(Eigen::AngleAxisd(2 * M_PI * i / kYaws, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  }

  std::optional<PoseEstimate> estimate(const DetectionInput& in) override {
    const Eigen::Vector3d c = centroid(*in.scene);
    const Eigen::Vector3d centre = c + c.normalized() * (0.25 * in.model.diameter);
    const Eigen::Vector3d box_centre = in.object.bbox.center();
    const std::optional<Pose> table = in.upright ? in.camera_from_table : std::nullopt;
    // The grid runs on a coarser cloud; the winner is refined and scored on the full one.
    const NormalCloud::Ptr coarse = voxel_downsample(in.scene, kCoarseVoxel);
    const RefineOptions quick{{{0.03, 8}, {0.01, 8}}};
    std::optional<PoseEstimate> best;
    for (const Eigen::Matrix3d& r : in.upright ? yaws_ : rotations_) {
      Pose start = Pose::Identity();
      // Upright: the yaw is about the table normal (refine_with_icp snaps onto the table).
      start.linear() = in.upright ? Eigen::Matrix3d(in.camera_from_table->linear() * r) : r;
      start.translation() = centre - start.linear() * box_centre;
      const Pose pose = refine_with_icp(in.model, *coarse, start, table, quick);
      const double score = alignment_score(in.model, *coarse, pose, 0.008);
      if (!best || score > best->score) best = PoseEstimate{pose, score};
    }
    if (!best) return best;
    const Pose pose = refine_with_icp(in.model, *in.scene, best->camera_from_model, table);
    return PoseEstimate{pose, alignment_score(in.model, *in.scene, pose)};
  }

 private:
  std::vector<Eigen::Matrix3d> rotations_, yaws_;
};

}  // namespace

std::unique_ptr<PoseMethod> make_bf_icp() { return std::make_unique<BruteForceIcp>(); }

}  // namespace srp::baselines
