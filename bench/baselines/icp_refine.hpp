// The stage every baseline ends with: point-to-point ICP (pcl::IterativeClosestPoint) of the scene
// cloud onto the model surface, in 6-DoF, or for upright sets in 3-DoF (rotation about the table
// normal and translation along the table: pcl::registration::TransformationEstimation2D in the
// table frame, the model standing on the table). Plus the score of a pose and the upright snap.
#pragma once

#include "point_clouds.hpp"

#include <pcl/search/kdtree.h>

#include <optional>
#include <vector>

namespace srp::baselines {

// One catalog object as the baselines see it, built once per object id and run.
struct ModelCloud {
  int obj_id = 0;
  NormalCloud::Ptr surface;                         // model frame, dense, outward normals
  pcl::PointCloud<pcl::PointXYZ>::Ptr points;       // the same points (the ICP target)
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree;     // over `points`
  double diameter = 0;
  double bottom_z = 0;                              // lowest model z: resting height on a table
};

struct IcpStage {
  double max_distance;  // correspondence distance, metres
  int iterations;
};

struct RefineOptions {
  std::vector<IcpStage> stages{{0.02, 20}, {0.01, 20}, {0.005, 20}};
};

// camera_from_model refined. `upright_table` (camera_from_table) selects the 3-DoF mode; the
// initial pose is then snapped upright first (upright_snap).
Pose refine_with_icp(const ModelCloud& model, const NormalCloud& scene, const Pose& camera_from_model,
                     const std::optional<Pose>& upright_table, const RefineOptions& options = {});

// Fraction of scene points within inlier_distance of the posed model surface whose normals agree
// with the nearest model point's (cosine > 0.5): 1 is a perfect fit of every scene point.
double alignment_score(const ModelCloud& model, const NormalCloud& scene, const Pose& camera_from_model,
                       double inlier_distance = 0.005);

// The upright pose nearest camera_from_model: the model's x axis keeps its direction projected on
// the table, the model z is the table normal, the origin keeps its place along the table and rests
// at height -bottom_z.
Pose upright_snap(const Pose& camera_from_model, const Pose& camera_from_table, double bottom_z);

}  // namespace srp::baselines
