// View sampling and rendering for LINEMOD templates (see linemod_views.hpp).
#include "perceive/linemod_views.hpp"

#include "core/error.hpp"
#include "model/catalog.hpp"
#include "render/color_render.hpp"
#include "render/cpu_rasterizer.hpp"

#include <algorithm>
#include <cmath>

namespace srp {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The rotation whose optical axis (z) points along `forward` (object frame) with the image's up
// (-y) as near the object's +z as possible, rolled by `roll` radians about the optical axis; returned
// as camera_from_object.
Eigen::Matrix3d look_rotation(const Eigen::Vector3d& forward, double roll) {
  const Eigen::Vector3d z = forward.normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::fabs(z.dot(up)) > 0.99) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = z.cross(up).normalized();  // right = forward x up (y down)
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d object_from_camera;
  object_from_camera << x, y, z;
  const Eigen::Matrix3d rolled = object_from_camera * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return rolled.transpose();
}

}  // namespace

std::vector<View> sample_views(const ViewSampling& s) {
  std::vector<View> views;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < s.num_distances; ++k) {
    const double d = s.num_distances == 1
                         ? std::sqrt(s.min_distance * s.max_distance)
                         : s.min_distance * std::pow(s.max_distance / s.min_distance, double(k) / (s.num_distances - 1));
    for (int i = 0; i < s.view_points; ++i) {
      const double z = 1.0 - (2.0 * i + 1.0) / s.view_points;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const Eigen::Vector3d towards_camera(r * std::cos(golden * i), r * std::sin(golden * i), z);
      for (int j = 0; j < s.in_plane_steps; ++j) {
        View v;
        v.camera_from_object = look_rotation(-towards_camera, 2 * kPi * j / s.in_plane_steps);
        v.distance = d;
        views.push_back(v);
      }
    }
  }
  return views;
}

RenderedView render_view(const ObjectModel& object, const Camera& camera, const View& view) {
  const Eigen::Vector3d centre = object.bbox.center();
  const double radius = 0.5 * object.bbox.diagonal().norm();
  Pose camera_from_object = Pose::Identity();
  camera_from_object.linear() = view.camera_from_object;
  camera_from_object.translation() = Eigen::Vector3d(0, 0, view.distance) - view.camera_from_object * centre;
  const double f = std::max(camera.fx, camera.fy);
  const int half = std::min(2000, int(std::ceil(f * radius / std::max(view.distance - radius, 0.05))) + 4);
  RenderedView out;
  out.width = out.height = 2 * half + 1;
  out.crop_x = int(std::lround(camera.cx)) - half;
  out.crop_y = int(std::lround(camera.cy)) - half;
  const Camera crop = camera.crop(out.crop_x, out.crop_y, out.width, out.height, out.width, out.height);

  DepthImage depth(out.width, out.height, 0.f);
  RenderItem item;
  item.mesh = &object.mesh;
  item.camera_from_object = camera_from_object.cast<float>();
  Rasterizer().rasterize(crop, &item, 1, depth.data(), nullptr);

  ColorItem color;
  color.mesh = &object.mesh;
  color.camera_from_object = camera_from_object;
  Lighting lighting;
  lighting.background = {0, 0, 0};
  out.color = render_color(crop, {color}, lighting);

  out.depth_mm.assign(depth.size(), 0);
  out.mask.assign(depth.size(), 0);
  int x0 = out.width, y0 = out.height, x1 = -1, y1 = -1;
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const float z = depth.at(x, y);
      if (z <= 0) continue;
      const size_t i = size_t(y) * size_t(out.width) + size_t(x);
      out.depth_mm[i] = uint16_t(std::clamp(std::lround(z * 1000.0), 1L, 65535L));
      out.mask[i] = 255;
      ++out.mask_pixels;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  if (out.mask_pixels > 0) out.box_x = x0, out.box_y = y0, out.box_w = x1 - x0 + 1, out.box_h = y1 - y0 + 1;
  return out;
}

}  // namespace srp
