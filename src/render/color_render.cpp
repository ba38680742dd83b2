// Colour rasterizer (see color_render.hpp).
#include "render/color_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srp {
namespace {

// Edge function with the top-left rule: a pixel centre on an edge belongs to the triangle only for
// top or left edges.
inline bool inside_edge(double e, double ax, double ay, double bx, double by) {
  if (e > 0) return true;
  if (e < 0) return false;
  const double dx = bx - ax, dy = by - ay;
  return (dy == 0 && dx < 0) || dy > 0;  // top edge (CCW in y-down image coordinates) or left edge
}

}  // namespace

RgbImage render_color(const Camera& camera, const std::vector<ColorItem>& items, const Lighting& lighting) {
  const int w = camera.width, h = camera.height;
  RgbImage image(w, h, lighting.background);
  std::vector<double> zbuf(size_t(w) * size_t(h), std::numeric_limits<double>::infinity());
  const Eigen::Vector3d light = lighting.towards_light.normalized();
  std::vector<Eigen::Vector3d> cam;
  std::vector<Eigen::Vector2d> pix;
  for (const ColorItem& item : items) {
    const Mesh& m = *item.mesh;
    cam.resize(m.vertices.size());
    pix.resize(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      cam[i] = item.camera_from_object * m.vertices[i].cast<double>();
      pix[i] = cam[i].z() > 1e-6 ? camera.project(cam[i]) : Eigen::Vector2d(0, 0);
    }
    const bool has_colors = m.colors.size() == m.vertices.size();
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d &p0 = cam[t[0]], &p1 = cam[t[1]], &p2 = cam[t[2]];
      if (p0.z() < 0.01 || p1.z() < 0.01 || p2.z() < 0.01) continue;  // no clipping: skip
      Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0);
      if (normal.dot(p0) >= 0) continue;  // back face (facing away from the camera centre)
      normal.normalize();
      const double shade = lighting.ambient + (1 - lighting.ambient) * std::max(0.0, normal.dot(light));
      const Eigen::Vector2d &a = pix[t[0]], &b = pix[t[1]], &c = pix[t[2]];
      // In y-down pixel coordinates a front-facing CCW triangle has negative signed area; flip to
      // make the edge functions positive inside.
      double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      const Eigen::Vector2d* v[3] = {&a, &b, &c};
      int order[3] = {0, 1, 2};
      if (area < 0) std::swap(order[1], order[2]), area = -area;
      if (area <= 0) continue;
      const Eigen::Vector2d &A = *v[order[0]], &B = *v[order[1]], &C = *v[order[2]];
      const double iz[3] = {1 / cam[t[order[0]]].z(), 1 / cam[t[order[1]]].z(), 1 / cam[t[order[2]]].z()};
      Eigen::Vector3d col[3];
      for (int k = 0; k < 3; ++k) {
        const auto& c8 = has_colors ? m.colors[t[order[k]]] : item.color;
        col[k] = Eigen::Vector3d(c8[0], c8[1], c8[2]) * iz[k];  // perspective-correct
      }
      const int x0 = std::max(0, int(std::ceil(std::min({A.x(), B.x(), C.x()}) - 1e-9)));
      const int x1 = std::min(w - 1, int(std::floor(std::max({A.x(), B.x(), C.x()}))));
      const int y0 = std::max(0, int(std::ceil(std::min({A.y(), B.y(), C.y()}) - 1e-9)));
      const int y1 = std::min(h - 1, int(std::floor(std::max({A.y(), B.y(), C.y()}))));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const double e0 = (C.x() - B.x()) * (y - B.y()) - (C.y() - B.y()) * (x - B.x());
          const double e1 = (A.x() - C.x()) * (y - C.y()) - (A.y() - C.y()) * (x - C.x());
          const double e2 = (B.x() - A.x()) * (y - A.y()) - (B.y() - A.y()) * (x - A.x());
          if (!inside_edge(e0, B.x(), B.y(), C.x(), C.y()) || !inside_edge(e1, C.x(), C.y(), A.x(), A.y()) ||
              !inside_edge(e2, A.x(), A.y(), B.x(), B.y()))
            continue;
          const double l0 = e0 / area, l1 = e1 / area, l2 = e2 / area;
          const double inv_z = l0 * iz[0] + l1 * iz[1] + l2 * iz[2];
          const double z = 1 / inv_z;
          double& zb = zbuf[size_t(y) * size_t(w) + size_t(x)];
          if (z >= zb) continue;
          zb = z;
          const Eigen::Vector3d rgb = (l0 * col[0] + l1 * col[1] + l2 * col[2]) * (z * shade);
          auto& px = image.at(x, y);
          for (int k = 0; k < 3; ++k) px[size_t(k)] = uint8_t(std::clamp(std::lround(rgb[k]), 0L, 255L));
        }
      }
    }
  }
  return image;
}

}  // namespace srp
