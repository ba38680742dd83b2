// Fixtures the perception tests share: the Kinect-like VGA camera and the built-in tableware.
#pragma once

#include "core/camera.hpp"
#include "core/scene.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"

namespace srp::test {

constexpr double kDeg = 3.14159265358979 / 180.0;

// 640 x 480, fx = fy = 575, principal point at the centre.
inline Camera vga_camera() {
  Camera c;
  c.fx = c.fy = 575;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

// Object `id` standing upright on the table at (x, y) metres, turned yaw_deg about the table normal
// (a table_from_object pose for render_synthetic_frame).
inline SceneObject on_table(int id, double x, double y, double yaw_deg) {
  SceneObject o;
  o.object_id = id;
  o.camera_from_object = Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ());
  return o;
}

// make_tableware(), made once per test program.
inline const Catalog& tableware_catalog() {
  static const Catalog c = make_tableware();
  return c;
}

}  // namespace srp::test
