// Shared by the scene-graph and planner tests: a small catalog of box-shaped tableware built in code
// (closed boxes for convex supporters and objects, open-top boxes for containers), origin at the
// bottom centre, and helpers to place objects on a tilted table seen by a camera.
#pragma once

#include "core/scene.hpp"
#include "model/catalog.hpp"

#include <Eigen/Geometry>

namespace srp::test {

inline void add_slab(Mesh& m, Eigen::Vector3f lo, Eigen::Vector3f hi) {
  const uint32_t b = uint32_t(m.vertices.size());
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.push_back({b + t[0], b + t[1], b + t[2]});
}

// Closed box sx * sy * sz with the origin at the bottom centre.
inline Mesh box_mesh(float sx, float sy, float sz) {
  Mesh m;
  add_slab(m, {-sx / 2, -sy / 2, 0}, {sx / 2, sy / 2, sz});
  return m;
}

// Open-top box (floor and four walls of thickness w).
inline Mesh open_box_mesh(float sx, float sy, float sz, float w) {
  Mesh m;
  add_slab(m, {-sx / 2, -sy / 2, 0}, {sx / 2, sy / 2, w});
  add_slab(m, {-sx / 2, -sy / 2, w}, {-sx / 2 + w, sy / 2, sz});
  add_slab(m, {sx / 2 - w, -sy / 2, w}, {sx / 2, sy / 2, sz});
  add_slab(m, {-sx / 2 + w, -sy / 2, w}, {sx / 2 - w, -sy / 2 + w, sz});
  add_slab(m, {-sx / 2 + w, sy / 2 - w, w}, {sx / 2 - w, sy / 2, sz});
  return m;
}

inline ObjectModel make_model(int id, const char* name, Mesh mesh, Support support) {
  ObjectModel o;
  o.id = id;
  o.name = name;
  o.mesh = std::move(mesh);
  o.support = support;
  finish_object(o, CatalogOptions{});
  return o;
}

// tray 1 (in), plate 2 (on), bowl 3 (in), mug 4, cup 5, can 6, box 7 (on), book 8 (on), blocks 11-13 (on).
inline Catalog make_test_catalog() {
  Catalog c;
  c.objects.push_back(make_model(1, "tray", open_box_mesh(0.40f, 0.30f, 0.03f, 0.005f), Support::In));
  c.objects.push_back(make_model(2, "plate", box_mesh(0.22f, 0.22f, 0.015f), Support::On));
  c.objects.push_back(make_model(3, "bowl", open_box_mesh(0.14f, 0.14f, 0.06f, 0.005f), Support::In));
  c.objects.push_back(make_model(4, "mug", box_mesh(0.08f, 0.08f, 0.10f), Support::None));
  c.objects.push_back(make_model(5, "cup", box_mesh(0.06f, 0.06f, 0.08f), Support::None));
  c.objects.push_back(make_model(6, "can", box_mesh(0.066f, 0.066f, 0.12f), Support::None));
  c.objects.push_back(make_model(7, "box", box_mesh(0.20f, 0.10f, 0.06f), Support::On));
  c.objects.push_back(make_model(8, "book", box_mesh(0.15f, 0.05f, 0.22f), Support::On));
  c.objects.push_back(make_model(11, "block-a", box_mesh(0.05f, 0.05f, 0.05f), Support::On));
  c.objects.push_back(make_model(12, "block-b", box_mesh(0.05f, 0.05f, 0.05f), Support::On));
  c.objects.push_back(make_model(13, "block-c", box_mesh(0.05f, 0.05f, 0.05f), Support::On));
  return c;
}

// A camera 0.8 m above the table looking down at 60 degrees: a non-trivial camera_from_table.
inline Pose test_camera_from_table() {
  Pose t = Pose::Identity();
  t.linear() = Eigen::AngleAxisd(M_PI - M_PI / 3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.05, 0.1, 0.9);
  return t;
}

// Builds a scene in table coordinates: add(id, x, y, z_bottom[, rotation]) puts the object's lowest
// vertex at height z_bottom.
struct TableScene {
  const Catalog& catalog;
  Scene scene;
  explicit TableScene(const Catalog& c, bool with_table = true) : catalog(c) {
    scene.camera.fx = scene.camera.fy = 500;
    scene.camera.cx = 320;
    scene.camera.cy = 240;
    scene.camera.width = 640;
    scene.camera.height = 480;
    if (with_table) scene.camera_from_table = test_camera_from_table();
  }
  TableScene& add(int id, double x, double y, double z_bottom,
                  const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
    const ObjectModel* m = catalog.find(id);
    double zmin = 1e9;
    for (const auto& v : m->mesh.vertices) zmin = std::min(zmin, (rotation * v.cast<double>()).z());
    Pose table_from_object = Pose::Identity();
    table_from_object.linear() = rotation;
    table_from_object.translation() = Eigen::Vector3d(x, y, z_bottom - zmin);
    scene.objects.push_back({id, test_camera_from_table() * table_from_object, 1.0});
    return *this;
  }
};

}  // namespace srp::test
