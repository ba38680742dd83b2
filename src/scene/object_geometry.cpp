// Vertex transform + projections for one object.
#include "scene/object_geometry.hpp"

#include <algorithm>

namespace srp::scene {

ObjectGeometry compute_object_geometry(const ObjectModel& model, const Pose& table_from_object, int lod,
                                       double band, double alignment_cos) {
  ObjectGeometry g;
  g.model = &model;
  g.lod = lod;
  g.table_from_object = table_from_object;
  const Mesh& mesh = model.mesh_at_lod(lod);
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(mesh.vertices.size());
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) {
    pts.push_back(table_from_object * v.cast<double>());
    box.extend(pts.back());
  }
  if (pts.empty()) return g;
  g.z_min = box.min().z();
  g.z_max = box.max().z();
  g.centroid = box.center();
  const double b = std::min(band, 0.25 * g.height());
  std::vector<Eigen::Vector2d> low, high, all;
  all.reserve(pts.size());
  for (const auto& p : pts) {
    if (p.z() <= g.z_min + b) low.emplace_back(p.x(), p.y());
    if (p.z() >= g.z_max - b) high.emplace_back(p.x(), p.y());
    all.emplace_back(p.x(), p.y());
  }
  g.bottom = convex_hull(std::move(low));
  g.top = convex_hull(std::move(high));
  g.radius = polygon_radius(convex_hull(std::move(all)), g.centroid.head<2>());
  const Eigen::Matrix3d r = table_from_object.linear();
  g.axis_aligned = false;
  for (int k = 0; k < 3; ++k) g.axis_aligned = g.axis_aligned || std::abs(r(2, k)) >= alignment_cos;
  return g;
}

}  // namespace srp::scene
