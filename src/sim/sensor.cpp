// The Kinect-like depth model (see sensor.hpp).
#include "sim/sensor.hpp"

#include "core/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace srp::sim {

DepthImage simulate_depth(const DepthImage& clean, const Camera& camera, const SensorOptions& o, Rng& rng) {
  if (clean.width != camera.width || clean.height != camera.height)
    fail(SRP_E_INVALID_ARG, "simulate_depth: depth is " + std::to_string(clean.width) + "x" +
                                std::to_string(clean.height) + " but the camera is " + std::to_string(camera.width) +
                                "x" + std::to_string(camera.height));
  const int w = clean.width, h = clean.height;
  DepthImage out(w, h, 0.0f);
  const double cos_start = std::cos(o.grazing_start_deg * M_PI / 180);
  const double cos_end = std::cos(o.grazing_end_deg * M_PI / 180);
  const double fb = camera.fx * o.baseline;
  auto z_at = [&](int x, int y) -> double {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return clean.at(x, y);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double z = clean.at(x, y);
      if (z <= 0) continue;
      // Discontinuities: any 4-neighbour missing or far away.
      const double zl = z_at(x - 1, y), zr = z_at(x + 1, y), zu = z_at(x, y - 1), zd = z_at(x, y + 1);
      const double jump = std::max({std::abs(zl - z), std::abs(zr - z), std::abs(zu - z), std::abs(zd - z)});
      if (jump > o.discontinuity) continue;
      // Grazing angle from the back-projected neighbours (central differences).
      const Eigen::Vector3d px = camera.unproject(x + 1, y, zr) - camera.unproject(x - 1, y, zl);
      const Eigen::Vector3d py = camera.unproject(x, y + 1, zd) - camera.unproject(x, y - 1, zu);
      const Eigen::Vector3d n = px.cross(py);
      const Eigen::Vector3d ray = camera.unproject(x, y, 1.0);
      const double nn = n.norm();
      const double cos_angle = nn > 0 ? std::abs(n.dot(ray)) / (nn * ray.norm()) : 1.0;
      // Always draw the same number of variates per pixel so the stream does not depend on
      // which branch was taken before (easier to reason about; still deterministic either way).
      const double u_graze = rng.uniform(), u_drop = rng.uniform();
      const double jx = rng.normal() * o.lateral_sigma_px, jy = rng.normal() * o.lateral_sigma_px;
      const double axial = rng.normal();
      if (cos_angle < cos_start) {
        const double p = cos_angle <= cos_end ? 1.0 : (cos_start - cos_angle) / (cos_start - cos_end);
        if (u_graze < p) continue;
      }
      if (u_drop < o.dropout) continue;
      const double zs = z_at(x + int(std::lround(jx)), y + int(std::lround(jy)));
      if (zs <= 0) continue;
      double zn = zs + axial * axial_sigma(o, zs);
      if (zn <= 0) continue;
      if (o.disparity_step > 0 && fb > 0) {
        const double d = std::round(fb / zn / o.disparity_step) * o.disparity_step;
        if (d <= 0) continue;
        zn = fb / d;
      }
      if (zn < o.min_range || zn > o.max_range) continue;
      out.at(x, y) = float(zn);
    }
  }
  return out;
}

}  // namespace srp::sim
