// Point clouds for the baselines: the depth inside a detection box back-projected to a scene cloud
// (table removed), a catalog mesh sampled to a model cloud with normals, PCL conversions, voxel
// downsampling and normals (PCL).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "perceive/detections.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

namespace srp {
struct Mesh;
}

namespace srp::baselines {

using NormalCloud = pcl::PointCloud<pcl::PointNormal>;

// Scene points of one detection: depth pixels inside the box, in the camera frame (metres), less
// those within table_margin of the table plane or below it (when the table is known) and those
// farther than depth_window from the box's median depth.
struct SceneCloudOptions {
  double table_margin = 0.006;
  double depth_window = 0.3;
};
pcl::PointCloud<pcl::PointXYZ>::Ptr box_cloud(const DepthImage& depth, const Camera& camera, const Box& box,
                                              const std::optional<Pose>& camera_from_table,
                                              const SceneCloudOptions& options = {});

// `count` points on the mesh surface, area-weighted, each with its triangle's outward normal
// (counter-clockwise winding); deterministic in `seed`.
NormalCloud::Ptr sample_surface(const Mesh& mesh, int count, uint64_t seed);

// A voxel-grid average (pcl::VoxelGrid) with the given leaf size.
pcl::PointCloud<pcl::PointXYZ>::Ptr voxel_downsample(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double leaf);
NormalCloud::Ptr voxel_downsample(const NormalCloud::ConstPtr& cloud, double leaf);

// Normals from the `radius` neighbourhood (pcl::NormalEstimation), flipped towards the camera at
// the origin; points without a normal (too few neighbours) are dropped.
NormalCloud::Ptr with_normals(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double radius);

// The cloud transformed by `pose` (points and normals).
NormalCloud::Ptr transformed(const NormalCloud& cloud, const Pose& pose);

Eigen::Vector3d centroid(const NormalCloud& cloud);

}  // namespace srp::baselines
