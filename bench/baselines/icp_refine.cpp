// ICP refinement, pose scores and the upright snap (see icp_refine.hpp).
#include "icp_refine.hpp"

#include <pcl/common/transforms.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <cmath>

namespace srp::baselines {

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr xyz_of(const NormalCloud& cloud, const Pose& pose) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  out->reserve(cloud.size());
  const Eigen::Isometry3f f = pose.cast<float>();
  for (const auto& p : cloud.points) {
    const Eigen::Vector3f q = f * p.getVector3fMap();
    out->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return out;
}

}  // namespace

Pose upright_snap(const Pose& camera_from_model, const Pose& camera_from_table, double bottom_z) {
  const Pose table_from_model = camera_from_table.inverse() * camera_from_model;
  const Eigen::Vector3d x = table_from_model.linear().col(0);
  const double yaw = std::hypot(x.x(), x.y()) > 1e-6 ? std::atan2(x.y(), x.x()) : 0.0;
  Pose snapped = Pose::Identity();
  snapped.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  snapped.translation() = Eigen::Vector3d(table_from_model.translation().x(), table_from_model.translation().y(), -bottom_z);
  return camera_from_table * snapped;
}

Pose refine_with_icp(const ModelCloud& model, const NormalCloud& scene, const Pose& camera_from_model,
                     const std::optional<Pose>& upright_table, const RefineOptions& options) {
  if (scene.size() < 3) return camera_from_model;
  // ICP moves the scene onto the model: the source frame is the camera's (6-DoF) or the table's
  // (3-DoF, where the 2-D estimation keeps the table normal and the height fixed).
  const Pose frame_from_camera = upright_table ? upright_table->inverse() : Pose::Identity();
  const Pose start = upright_table ? upright_snap(camera_from_model, *upright_table, model.bottom_z) : camera_from_model;
  auto source = xyz_of(scene, frame_from_camera);
  Pose model_from_frame = (frame_from_camera * start).inverse();

  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  if (upright_table)
    icp.setTransformationEstimation(
        pcl::make_shared<pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>>());
  icp.setInputSource(source);
  icp.setInputTarget(model.points);
  icp.setSearchMethodTarget(model.tree, true);
  icp.setTransformationEpsilon(1e-8);
  icp.setEuclideanFitnessEpsilon(1e-9);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  for (const IcpStage& stage : options.stages) {
    icp.setMaxCorrespondenceDistance(stage.max_distance);
    icp.setMaximumIterations(stage.iterations);
    icp.align(aligned, model_from_frame.matrix().cast<float>());
    if (!icp.hasConverged()) continue;  // too few correspondences at this distance: keep the guess
    model_from_frame.matrix() = icp.getFinalTransformation().cast<double>();
    // Re-orthonormalise: float matrices drift.
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(model_from_frame.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    model_from_frame.linear() = svd.matrixU() * svd.matrixV().transpose();
  }
  return frame_from_camera.inverse() * model_from_frame.inverse();
}

double alignment_score(const ModelCloud& model, const NormalCloud& scene, const Pose& camera_from_model,
                       double inlier_distance) {
  if (scene.empty()) return 0;
  const Pose model_from_camera = camera_from_model.inverse();
  const Eigen::Isometry3f f = model_from_camera.cast<float>();
  std::vector<int> index(1);
  std::vector<float> sq(1);
  int inliers = 0;
  for (const auto& p : scene.points) {
    const Eigen::Vector3f q = f * p.getVector3fMap();
    if (model.tree->nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 1, index, sq) < 1) continue;
    if (sq[0] > inlier_distance * inlier_distance) continue;
    const Eigen::Vector3f n = f.linear() * p.getNormalVector3fMap();
    if (n.dot((*model.surface)[size_t(index[0])].getNormalVector3fMap()) > 0.5f) ++inliers;
  }
  return double(inliers) / double(scene.size());
}

}  // namespace srp::baselines
