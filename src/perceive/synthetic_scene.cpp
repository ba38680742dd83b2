// Synthetic tabletop frames (see synthetic_scene.hpp).
#include "perceive/synthetic_scene.hpp"

#include "core/error.hpp"
#include "model/catalog.hpp"
#include "core/random.hpp"
#include "render/cpu_rasterizer.hpp"

#include <algorithm>
#include <cmath>

namespace srp {
namespace {

Mesh make_slab(double sx, double sy, double sz) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(float((i & 1) ? sx / 2 : -sx / 2), float((i & 2) ? sy / 2 : -sy / 2),
                            float((i & 4) ? 0.0 : -sz));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])});
    m.triangles.push_back({uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])});
  }
  return m;
}

}  // namespace

Pose camera_from_table_looking_down(double distance, double elevation_deg) {
  const double e = elevation_deg * 3.14159265358979 / 180.0;
  // Camera position in the table frame: behind (-y) and above; looking at the origin.
  const Eigen::Vector3d eye(0, -distance * std::cos(e), distance * std::sin(e));
  const Eigen::Vector3d fwd = (-eye).normalized();
  const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = fwd.cross(right);
  Pose table_from_camera = Pose::Identity();
  table_from_camera.linear().col(0) = right;
  table_from_camera.linear().col(1) = down;
  table_from_camera.linear().col(2) = fwd;
  table_from_camera.translation() = eye;
  return table_from_camera.inverse();
}

SyntheticFrame render_synthetic_frame(const Catalog& catalog, const std::vector<SceneObject>& table_from_objects,
                                      const Camera& camera, const Pose& camera_from_table, double noise_sigma,
                                      double dropout, uint64_t seed, bool with_table) {
  SyntheticFrame f;
  f.truth.camera = camera;
  f.truth.camera_from_table = camera_from_table;
  const Mesh table = make_slab(1.2, 0.8, 0.03);
  std::vector<RenderItem> items;
  if (with_table) {
    RenderItem t;
    t.mesh = &table;
    t.camera_from_object = camera_from_table.cast<float>();
    t.label = -2;
    items.push_back(t);
  }
  for (size_t i = 0; i < table_from_objects.size(); ++i) {
    const ObjectModel* m = catalog.find(table_from_objects[i].object_id);
    if (!m) fail(SRP_E_NOT_FOUND, "objects[" + std::to_string(i) + "].object_id: not in the catalog");
    SceneObject so = table_from_objects[i];
    so.camera_from_object = camera_from_table * table_from_objects[i].camera_from_object;
    so.score = 1;
    f.truth.objects.push_back(so);
    RenderItem it;
    it.mesh = &m->mesh;
    it.camera_from_object = so.camera_from_object.cast<float>();
    it.label = int32_t(i);
    items.push_back(it);
  }
  f.depth = DepthImage(camera.width, camera.height, 0.f);
  LabelImage labels(camera.width, camera.height, -1);
  Rasterizer r;
  r.rasterize(camera, items.data(), items.size(), f.depth.data(), labels.data());
  Rng rng(mix_seed(seed, 0x5E75));
  for (auto& z : f.depth.pixels) {
    if (z <= 0) continue;
    if (rng.uniform() < dropout) {
      z = 0;
      continue;
    }
    z = float(std::max(0.0, z + noise_sigma * rng.normal()));
  }
  for (size_t i = 0; i < table_from_objects.size(); ++i) {
    int x0 = camera.width, y0 = camera.height, x1 = -1, y1 = -1, count = 0;
    for (int y = 0; y < camera.height; ++y)
      for (int x = 0; x < camera.width; ++x)
        if (labels.at(x, y) == int32_t(i)) {
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
          ++count;
        }
    if (count < 30) continue;
    Detection d;
    d.box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    d.scores[table_from_objects[i].object_id] = 0.9 - 0.05 * double(i);
    f.detections.push_back(d);
  }
  return f;
}

PoseError pose_error(const ObjectModel& model, const Pose& estimate, const Pose& truth) {
  PoseError e;
  e.translation = (estimate.translation() - truth.translation()).norm();
  const Eigen::Matrix3d re = estimate.linear(), rt = truth.linear();
  auto angle = [](const Eigen::Matrix3d& r) {
    return std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0));
  };
  if (model.symmetry == Symmetry::Continuous) {
    const Eigen::Vector3d a = (re * model.symmetry_axis).normalized(), b = (rt * model.symmetry_axis).normalized();
    e.rotation = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    return e;
  }
  // Every truth * s is an equally valid ground truth: take the one nearest in rotation.
  e.rotation = angle(re.transpose() * rt);
  for (const Pose& s : model.symmetries) {
    const Pose ts = truth * s;
    const double a = angle(re.transpose() * ts.linear());
    if (a < e.rotation) {
      e.rotation = a;
      e.translation = (estimate.translation() - ts.translation()).norm();
    }
  }
  return e;
}

}  // namespace srp
