// Visible Surface Discrepancy (see vsd.hpp).
#include "eval/vsd.hpp"

#include "core/error.hpp"

#include <cmath>

namespace srp::eval {

std::vector<double> vsd(const DepthImage& test, const DepthImage& estimate, const DepthImage& truth,
                        const Camera& camera, double delta, const std::vector<double>& taus) {
  const int w = camera.width, h = camera.height;
  for (const DepthImage* d : {&test, &estimate, &truth})
    if (d->width != w || d->height != h)
      fail(SRP_E_INVALID_ARG, "vsd: a depth image is " + std::to_string(d->width) + "x" + std::to_string(d->height) +
                                  ", the camera " + std::to_string(w) + "x" + std::to_string(h));
  std::vector<size_t> within(taus.size(), 0);
  size_t union_count = 0;
  for (int y = 0; y < h; ++y) {
    const double ry = (y - camera.cy) / camera.fy;
    for (int x = 0; x < w; ++x) {
      const double rx = (x - camera.cx) / camera.fx;
      const double scale = std::sqrt(rx * rx + ry * ry + 1);  // depth -> distance along the ray
      const double dt = test.at(x, y) * scale, de = estimate.at(x, y) * scale, dg = truth.at(x, y) * scale;
      const bool visib_gt = dg > 0 && (dt == 0 || dg - dt <= delta);
      const bool visib_est = (de > 0 && (dt == 0 || de - dt <= delta)) || (visib_gt && de > 0);
      if (!visib_gt && !visib_est) continue;
      ++union_count;
      if (!(visib_gt && visib_est)) continue;
      const double diff = std::abs(dg - de);
      for (size_t k = 0; k < taus.size(); ++k)
        if (diff < taus[k]) ++within[k];
    }
  }
  std::vector<double> errors(taus.size(), 1.0);
  if (union_count == 0) return errors;
  for (size_t k = 0; k < taus.size(); ++k) errors[k] = 1.0 - double(within[k]) / double(union_count);
  return errors;
}

}  // namespace srp::eval
