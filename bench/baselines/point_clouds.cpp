// Scene and model clouds for the baselines (see point_clouds.hpp).
#include "point_clouds.hpp"

#include "model/mesh.hpp"
#include "sim/rng.hpp"

#include <pcl/common/transforms.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>

namespace srp::baselines {

pcl::PointCloud<pcl::PointXYZ>::Ptr box_cloud(const DepthImage& depth, const Camera& camera, const Box& box,
                                              const std::optional<Pose>& camera_from_table,
                                              const SceneCloudOptions& options) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const int x0 = std::max(0, box.x), y0 = std::max(0, box.y);
  const int x1 = std::min(depth.width, box.x + box.w), y1 = std::min(depth.height, box.y + box.h);
  const Pose table_from_camera = camera_from_table ? camera_from_table->inverse() : Pose::Identity();
  std::vector<Eigen::Vector3d> points;
  std::vector<float> depths;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const float z = depth.at(x, y);
      if (!(z > 0) || !std::isfinite(z)) continue;
      const Eigen::Vector3d p = camera.unproject(x, y, z);
      if (camera_from_table && (table_from_camera * p).z() < options.table_margin) continue;
      points.push_back(p);
      depths.push_back(z);
    }
  if (points.empty()) return cloud;
  std::vector<float> sorted = depths;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (const Eigen::Vector3d& p : points)
    if (std::abs(p.z() - median) <= options.depth_window) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return cloud;
}

NormalCloud::Ptr sample_surface(const Mesh& mesh, int count, uint64_t seed) {
  std::vector<double> cumulative;
  std::vector<Eigen::Vector3f> normals;
  double total = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    total += 0.5 * double(n.norm());
    cumulative.push_back(total);
    normals.push_back(n.norm() > 0 ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f(0, 0, 1));
  }
  auto cloud = pcl::make_shared<NormalCloud>();
  if (total <= 0) return cloud;
  sim::Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const size_t k = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), rng.uniform() * total) - cumulative.begin());
    const auto& t = mesh.triangles[std::min(k, mesh.triangles.size() - 1)];
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Eigen::Vector3f p = mesh.vertices[t[0]] + float(u) * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                              float(v) * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const Eigen::Vector3f& n = normals[std::min(k, normals.size() - 1)];
    pcl::PointNormal q;
    q.x = p.x(), q.y = p.y(), q.z = p.z();
    q.normal_x = n.x(), q.normal_y = n.y(), q.normal_z = n.z();
    cloud->push_back(q);
  }
  return cloud;
}

namespace {
template <class Point>
typename pcl::PointCloud<Point>::Ptr voxel_grid(const typename pcl::PointCloud<Point>::ConstPtr& cloud, double leaf) {
  auto out = pcl::make_shared<pcl::PointCloud<Point>>();
  pcl::VoxelGrid<Point> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(float(leaf), float(leaf), float(leaf));
  grid.filter(*out);
  return out;
}
}  // namespace

pcl::PointCloud<pcl::PointXYZ>::Ptr voxel_downsample(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double leaf) {
  return voxel_grid<pcl::PointXYZ>(cloud, leaf);
}

NormalCloud::Ptr voxel_downsample(const NormalCloud::ConstPtr& cloud, double leaf) {
  NormalCloud::Ptr out = voxel_grid<pcl::PointNormal>(cloud, leaf);
  for (auto& p : out->points) {  // averaged normals: back to unit length
    const Eigen::Vector3f n = p.getNormalVector3fMap();
    if (n.norm() > 1e-6f) p.getNormalVector3fMap() = n.normalized();
  }
  return out;
}

NormalCloud::Ptr with_normals(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double radius) {
  pcl::PointCloud<pcl::Normal> normals;
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setRadiusSearch(radius);
  estimation.setViewPoint(0, 0, 0);
  estimation.compute(normals);
  auto out = pcl::make_shared<NormalCloud>();
  for (size_t i = 0; i < cloud->size(); ++i) {
    const pcl::Normal& n = normals[i];
    if (!std::isfinite(n.normal_x) || !std::isfinite(n.normal_y) || !std::isfinite(n.normal_z)) continue;
    pcl::PointNormal q;
    q.x = (*cloud)[i].x, q.y = (*cloud)[i].y, q.z = (*cloud)[i].z;
    q.normal_x = n.normal_x, q.normal_y = n.normal_y, q.normal_z = n.normal_z;
    q.curvature = n.curvature;
    out->push_back(q);
  }
  return out;
}

NormalCloud::Ptr transformed(const NormalCloud& cloud, const Pose& pose) {
  auto out = pcl::make_shared<NormalCloud>();
  pcl::transformPointCloudWithNormals(cloud, *out, Eigen::Matrix4d(pose.matrix()));
  return out;
}

Eigen::Vector3d centroid(const NormalCloud& cloud) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points) sum += p.getVector3fMap().cast<double>();
  return cloud.empty() ? sum : Eigen::Vector3d(sum / double(cloud.size()));
}

}  // namespace srp::baselines
