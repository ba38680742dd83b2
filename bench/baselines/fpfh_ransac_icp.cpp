// FPFH + RANSAC + ICP, the paper's 6-DoF baseline, with PCL: both clouds voxel-downsampled,
// FPFH descriptors (pcl::FPFHEstimation) on the model (once per object) and on the scene, a
// prerejective RANSAC alignment of the model onto the scene (pcl::SampleConsensusPrerejective,
// Buch et al. 2013: 3-point samples from feature correspondences, polygon prerejection, inlier
// fraction), then ICP (icp_refine.hpp; upright sets: snapped upright and refined in 3-DoF).
// PCL's RANSAC draws with std::rand, seeded per detection: the same seed gives the same poses.
#include "baseline_common.hpp"

#include <pcl/features/fpfh.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include <cstdlib>

namespace srp::baselines {

namespace {

using Features = pcl::PointCloud<pcl::FPFHSignature33>;

constexpr double kVoxel = 0.005;          // metres, both clouds
constexpr double kFeatureRadius = 0.025;  // FPFH support
constexpr int kRansacIterations = 20000;

Features::Ptr fpfh(const NormalCloud::ConstPtr& cloud) {
  auto features = pcl::make_shared<Features>();
  pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> estimation;
  estimation.setInputCloud(cloud);
  estimation.setInputNormals(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  estimation.setRadiusSearch(kFeatureRadius);
  estimation.compute(*features);
  return features;
}

struct ModelFeatures {
  NormalCloud::Ptr cloud;
  Features::Ptr features;
};

class FpfhRansacIcp : public PoseMethod {
 public:
  std::optional<PoseEstimate> estimate(const DetectionInput& in) override {
    auto it = models_.find(in.model.obj_id);
    if (it == models_.end()) {
      NormalCloud::Ptr cloud = voxel_downsample(in.model.surface, kVoxel);
      it = models_.emplace(in.model.obj_id, ModelFeatures{cloud, fpfh(cloud)}).first;
    }
    const NormalCloud::Ptr scene = voxel_downsample(in.scene, kVoxel);
    if (scene->size() < 10) return std::nullopt;
    const Features::Ptr scene_features = fpfh(scene);

    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> align;
    align.setInputSource(it->second.cloud);
    align.setSourceFeatures(it->second.features);
    align.setInputTarget(scene);
    align.setTargetFeatures(scene_features);
    align.setMaximumIterations(kRansacIterations);
    align.setNumberOfSamples(3);
    align.setCorrespondenceRandomness(5);
    align.setSimilarityThreshold(0.9f);
    align.setMaxCorrespondenceDistance(2.0 * kVoxel);
    align.setInlierFraction(0.15f);  // of the model's points: the camera sees about half of it
    std::srand(unsigned(in.seed));
    NormalCloud aligned;
    align.align(aligned);
    if (!align.hasConverged()) return std::nullopt;
    Pose start = Pose::Identity();
    start.matrix() = align.getFinalTransformation().cast<double>();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(start.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    start.linear() = svd.matrixU() * svd.matrixV().transpose();
    const Pose pose = refine_with_icp(in.model, *in.scene, start, in.upright ? in.camera_from_table : std::nullopt);
    return PoseEstimate{pose, alignment_score(in.model, *in.scene, pose)};
  }

 private:
  std::map<int, ModelFeatures> models_;
};

}  // namespace

std::unique_ptr<PoseMethod> make_fpfh_ransac_icp() { return std::make_unique<FpfhRansacIcp>(); }

}  // namespace srp::baselines
