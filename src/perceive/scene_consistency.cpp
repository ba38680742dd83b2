#include "perceive/scene_consistency.hpp"

#include "core/error.hpp"
#include "scene/contact.hpp"
#include "scene/scene_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace srp {

namespace {

struct Extent {
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  Eigen::Vector2d lo{z_min, z_min}, hi{-z_min, -z_min};
};

Extent extent_of(const ObjectModel& m, const Pose& table_from_object) {
  Extent e;
  for (const auto& v : m.mesh_at_lod(1).vertices) {
    const Eigen::Vector3d p = table_from_object * v.cast<double>();
    e.z_min = std::min(e.z_min, p.z()), e.z_max = std::max(e.z_max, p.z());
    e.lo = e.lo.cwiseMin(p.head<2>()), e.hi = e.hi.cwiseMax(p.head<2>());
  }
  return e;
}

bool overlaps(const Extent& a, const Extent& b) {
  return a.lo.x() < b.hi.x() && b.lo.x() < a.hi.x() && a.lo.y() < b.hi.y() && b.lo.y() < a.hi.y();
}

}  // namespace

Scene explain_hidden_objects(const Catalog& catalog, const Scene& scene, const std::vector<int>& known_ids,
                             std::vector<std::string>* notes) {
  if (!scene.camera_from_table) fail(SRP_E_INVALID_ARG, "hidden objects: the scene needs camera_from_table");
  const Pose table_from_camera = scene.camera_from_table->inverse();
  Scene out = scene;
  std::vector<Extent> extents;
  for (const auto& o : scene.objects) {
    const ObjectModel* m = catalog.find(o.object_id);
    if (!m) fail(SRP_E_NOT_FOUND, "hidden objects: object id " + std::to_string(o.object_id) + " not in the catalog");
    extents.push_back(extent_of(*m, table_from_camera * o.camera_from_object));
  }
  // Whether an estimated object already explains what holds it up (its top where the other's bottom is).
  std::vector<bool> covered(scene.objects.size(), false);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    for (size_t j = 0; j < scene.objects.size(); ++j)
      if (i != j && std::abs(extents[j].z_max - extents[i].z_min) < 0.01 && overlaps(extents[i], extents[j])) covered[i] = true;
  for (int id : known_ids) {
    if (std::any_of(out.objects.begin(), out.objects.end(), [&](const SceneObject& o) { return o.object_id == id; })) continue;
    const ObjectModel* m = catalog.find(id);
    if (!m) fail(SRP_E_NOT_FOUND, "hidden objects: known id " + std::to_string(id) + " not in the catalog");
    const double height = m->bbox.sizes().z();
    int best = -1;
    double best_gap = 0.03;  // its top within 3 cm of the raised object's bottom
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      if (covered[i] || m->support == Support::None || extents[i].z_min < 0.01) continue;
      const double gap = std::abs(extents[i].z_min - height);
      if (gap < best_gap) best = int(i), best_gap = gap;
    }
    if (best < 0) {
      if (notes) notes->push_back(m->name + " (id " + std::to_string(id) + ") is not seen and nothing estimated could hide it");
      continue;
    }
    covered[size_t(best)] = true;
    const Eigen::Vector2d centre = 0.5 * (extents[size_t(best)].lo + extents[size_t(best)].hi);
    Pose table_from_object = Pose::Identity();
    table_from_object.translation() =
        Eigen::Vector3d(centre.x() - m->bbox.center().x(), centre.y() - m->bbox.center().y(), -m->bbox.min().z());
    out.objects.push_back({id, *scene.camera_from_table * table_from_object, 0.0});
    if (notes)
      notes->push_back(m->name + " (id " + std::to_string(id) + ") is not seen: placed under " +
                       catalog.find(scene.objects[size_t(best)].object_id)->name + ", which stands raised above the table");
  }
  return out;
}

Scene rest_on_supports(const Catalog& catalog, const Scene& scene, std::vector<std::string>* notes) {
  if (!scene.camera_from_table) fail(SRP_E_INVALID_ARG, "rest on supports: the scene needs camera_from_table");
  Scene out = scene;
  const Pose table_from_camera = scene.camera_from_table->inverse();
  const scene::SceneGraph g = scene::build_scene_graph(catalog, scene);
  std::vector<size_t> floating;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (!g.nodes[size_t(g.node_of_instance(int(i)))].supported) floating.push_back(i);
  std::sort(floating.begin(), floating.end(), [&](size_t a, size_t b) { return g.geometry[a].z_min < g.geometry[b].z_min; });
  scene::ContactChecker contact;
  for (size_t i : floating) {
    const ObjectModel& m = *catalog.find(scene.objects[i].object_id);
    const Pose pose = table_from_camera * out.objects[i].camera_from_object;
    const Extent e = extent_of(m, pose);
    auto lowered = [&](double dz) {
      Pose p = pose;
      p.translation().z() -= dz;
      return p;
    };
    double drop = std::max(0.0, e.z_min);  // down to the table
    for (size_t j = 0; j < out.objects.size(); ++j) {
      if (j == i) continue;
      const ObjectModel& o = *catalog.find(out.objects[j].object_id);
      const Pose other = table_from_camera * out.objects[j].camera_from_object;
      const Extent f = extent_of(o, other);
      if (f.z_min >= e.z_min) continue;  // not below it
      if (!overlaps(e, f) || contact.distance(m, lowered(drop), o, other, 1) > 0) continue;
      // It would meet j on the way down: the largest drop that keeps them apart (bisection).
      double lo = 0, hi = drop;
      if (contact.distance(m, pose, o, other, 1) <= 0) continue;  // touches already
      while (hi - lo > 0.0005) {
        const double mid = 0.5 * (lo + hi);
        (contact.distance(m, lowered(mid), o, other, 1) > 0 ? lo : hi) = mid;
      }
      drop = lo;
    }
    if (drop <= 0) continue;
    out.objects[i].camera_from_object = *scene.camera_from_table * lowered(drop);
    if (notes) notes->push_back(m.name + " lowered " + std::to_string(int(std::lround(drop * 1000))) + " mm onto its support");
  }
  return out;
}

}  // namespace srp
