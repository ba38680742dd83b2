// PPF + ICP with OpenCV's surface_matching (Drost et al. 2010): a cv::ppf_match_3d::PPF3DDetector
// trained once per object on its sampled surface (points + outward normals), matched on the
// detection's scene cloud (normals towards the camera); its best poses are refined with
// cv::ppf_match_3d::ICP (Picky ICP, point-to-plane, multi-resolution) and the one with the best
// alignment score is kept, each first refined like every baseline (icp_refine.hpp: the scene onto
// the model; upright sets: snapped upright and refined in 3-DoF).
// PPF voting and OpenCV's ICP draw no random numbers: the same input gives the same poses.
#include "baseline_common.hpp"

#include <opencv2/core.hpp>
#include <opencv2/surface_matching.hpp>

namespace srp::baselines {

namespace {

constexpr double kModelSampling = 0.1;   // of the model diameter (PPF3DDetector's relativeSamplingStep)
constexpr double kSceneSampling = 0.1;   // of the model diameter (match's relativeSceneDistance)
constexpr double kSceneReferenceStep = 0.2;  // every fifth sampled scene point is a reference point
constexpr size_t kRefinedPoses = 5;

cv::Mat to_mat(const NormalCloud& cloud) {
  cv::Mat m(int(cloud.size()), 6, CV_32F);
  for (int i = 0; i < m.rows; ++i) {
    const auto& p = cloud[size_t(i)];
    float* row = m.ptr<float>(i);
    row[0] = p.x, row[1] = p.y, row[2] = p.z;
    row[3] = p.normal_x, row[4] = p.normal_y, row[5] = p.normal_z;
  }
  return m;
}

Pose to_pose(const cv::Matx44d& m) {
  Pose pose = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = m(r, c);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(pose.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  return pose;
}

struct TrainedModel {
  cv::Mat cloud;  // N x 6
  std::unique_ptr<cv::ppf_match_3d::PPF3DDetector> detector;
};

class PpfIcp : public PoseMethod {
 public:
  std::optional<PoseEstimate> estimate(const DetectionInput& in) override {
    auto it = models_.find(in.model.obj_id);
    if (it == models_.end()) {
      TrainedModel t{to_mat(*in.model.surface), std::make_unique<cv::ppf_match_3d::PPF3DDetector>(kModelSampling)};
      t.detector->trainModel(t.cloud);
      it = models_.emplace(in.model.obj_id, std::move(t)).first;
    }
    const cv::Mat scene = to_mat(*in.scene);
    std::vector<cv::ppf_match_3d::Pose3DPtr> poses;
    it->second.detector->match(scene, poses, kSceneReferenceStep, kSceneSampling);
    if (poses.empty()) return std::nullopt;
    if (poses.size() > kRefinedPoses) poses.resize(kRefinedPoses);  // sorted by votes, most first
    cv::ppf_match_3d::ICP icp(100, 0.005f, 2.5f, 6);
    icp.registerModelToScene(it->second.cloud, scene, poses);
    std::optional<PoseEstimate> best;
    for (const auto& p : poses) {
      const Pose pose = refine_with_icp(in.model, *in.scene, to_pose(p->pose), in.upright ? in.camera_from_table : std::nullopt);
      const double score = alignment_score(in.model, *in.scene, pose);
      if (!best || score > best->score) best = PoseEstimate{pose, score};
    }
    return best;
  }

 private:
  std::map<int, TrainedModel> models_;
};

}  // namespace

std::unique_ptr<PoseMethod> make_ppf_icp() { return std::make_unique<PpfIcp>(); }

}  // namespace srp::baselines
