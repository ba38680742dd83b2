#include "sim/scatter.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace srp::sim {

namespace {

// An upright object's footprint as a rectangle in the table plane: the distance from a point to it.
struct Footprint {
  Eigen::Vector2d centre;
  Eigen::Matrix2d table_from_box;  // rotation
  Eigen::Vector2d half;
  double distance(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d local = table_from_box.transpose() * (p - centre);
    return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
  }
};

}  // namespace

double upright_footprint_radius(const ObjectModel& m) {
  double r = 0;
  const Eigen::Vector2d c = m.bbox.center().head<2>();
  for (const auto& v : m.mesh_at_lod(1).vertices) r = std::max(r, (v.head<2>().cast<double>() - c).norm());
  return r;
}

std::vector<PlacedObject> scatter_upright(const Catalog& catalog, const std::vector<int>& object_ids,
                                          const Eigen::AlignedBox2d& region, Rng& rng, double gap,
                                          const std::vector<PlacedObject>& keep_clear,
                                          const std::function<bool(const Eigen::Vector2d&, double)>& allowed) {
  std::vector<PlacedObject> out;
  std::vector<std::pair<Eigen::Vector2d, double>> circles;  // the scattered ones: centre, radius
  std::vector<Footprint> fixed;  // keep_clear: their box footprints (a tray is far from round)
  for (const auto& k : keep_clear) {
    const ObjectModel* m = catalog.find(k.object_id);
    if (!m) fail(SRP_E_NOT_FOUND, "scatter: object id " + std::to_string(k.object_id) + " not in the catalog");
    Footprint f;
    f.centre = (k.table_from_object * m->bbox.center()).head<2>();
    const Eigen::Vector3d x_axis = k.table_from_object.linear().col(0);
    const double yaw = std::atan2(x_axis.y(), x_axis.x());
    f.table_from_box << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
    f.half = 0.5 * m->bbox.sizes().head<2>();
    fixed.push_back(f);
  }
  // Largest first (they are the hardest to fit); the result keeps the given order.
  std::vector<int> order = object_ids;
  auto radius_of = [&](int id) {
    const ObjectModel* m = catalog.find(id);
    return m ? upright_footprint_radius(*m) : 0.0;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return radius_of(a) > radius_of(b); });
  for (int id : order) {
    const ObjectModel* m = catalog.find(id);
    if (!m) fail(SRP_E_NOT_FOUND, "scatter: object id " + std::to_string(id) + " not in the catalog");
    const double r = upright_footprint_radius(*m);
    bool placed = false;
    const int draws = allowed ? 400 : 200;
    for (int attempt = 0; attempt < draws && !placed; ++attempt) {
      const Eigen::Vector2d c(rng.uniform(region.min().x() + r, region.max().x() - r),
                              rng.uniform(region.min().y() + r, region.max().y() - r));
      bool free = !allowed || allowed(c, r);
      for (const auto& [oc, orad] : circles) free = free && (c - oc).norm() >= r + orad + gap;
      for (const Footprint& f : fixed) free = free && f.distance(c) >= r + gap;
      if (!free) continue;
      const double yaw = rng.uniform(-3.14159265358979, 3.14159265358979);
      PlacedObject p;
      p.object_id = id;
      p.table_from_object.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d centre = p.table_from_object.linear() * m->bbox.center();
      p.table_from_object.translation() = Eigen::Vector3d(c.x() - centre.x(), c.y() - centre.y(), -m->bbox.min().z());
      out.push_back(p);
      circles.emplace_back(c, r);
      placed = true;
    }
    if (!placed) fail(SRP_E_NO_SOLUTION, "scatter: no free place for object " + std::to_string(id) + " after " + std::to_string(draws) + " draws");
  }
  std::vector<PlacedObject> in_order;
  for (int id : object_ids)
    for (const auto& p : out)
      if (p.object_id == id) in_order.push_back(p);
  return in_order;
}

}  // namespace srp::sim
