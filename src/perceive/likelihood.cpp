// The truncated depth likelihood (definition in likelihood.hpp). roi_cost is the innermost loop of
// perception after the rasterizer: branch-free float code over contiguous arrays so that the
// compiler vectorises it (AVX2: 8 pixels per step).
#include "perceive/likelihood.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace srp {

void roi_resolution(const Box& box, int max_side, int& out_w, int& out_h) {
  const int side = std::max(box.w, box.h);
  const double s = side > max_side ? double(max_side) / side : 1.0;
  out_w = std::max(1, int(std::lround(box.w * s)));
  out_h = std::max(1, int(std::lround(box.h * s)));
}

RoiView make_roi_view(const DepthImage& depth, const Camera& camera, const Box& box_in, int out_w, int out_h) {
  Box box = box_in;
  const int x1 = std::min(box.x + box.w, depth.width), y1 = std::min(box.y + box.h, depth.height);
  box.x = std::max(box.x, 0);
  box.y = std::max(box.y, 0);
  box.w = x1 - box.x;
  box.h = y1 - box.y;
  if (box.w <= 0 || box.h <= 0 || out_w <= 0 || out_h <= 0)
    fail(SRP_E_INVALID_ARG, "roi: empty region of interest");
  RoiView v;
  v.box = box;
  v.camera = camera.crop(box.x, box.y, box.w, box.h, out_w, out_h);
  v.observed.resize(size_t(out_w) * size_t(out_h));
  v.ray_norm.resize(v.observed.size());
  const double sx = double(box.w) / out_w, sy = double(box.h) / out_h;
  for (int j = 0; j < out_h; ++j) {
    const int y = std::clamp(int(std::floor(box.y + (j + 0.5) * sy)), box.y, y1 - 1);
    for (int i = 0; i < out_w; ++i) {
      const int x = std::clamp(int(std::floor(box.x + (i + 0.5) * sx)), box.x, x1 - 1);
      const float o = depth.at(x, y);
      const size_t k = size_t(j) * size_t(out_w) + size_t(i);
      v.observed[k] = (o > 0 && std::isfinite(o)) ? o : 0.f;
      const double rx = (i - v.camera.cx) / v.camera.fx, ry = (j - v.camera.cy) / v.camera.fy;
      v.ray_norm[k] = float(std::sqrt(rx * rx + ry * ry + 1.0));
    }
  }
  v.pixel_weight = 1.0 / double(v.observed.size());
  return v;
}

void plane_depth(const Camera& camera, const Pose& camera_from_plane, float* out) {
  const Eigen::Vector3d n = camera_from_plane.linear().col(2), p0 = camera_from_plane.translation();
  const double np0 = n.dot(p0);
  for (int j = 0; j < camera.height; ++j)
    for (int i = 0; i < camera.width; ++i) {
      const Eigen::Vector3d d((i - camera.cx) / camera.fx, (j - camera.cy) / camera.fy, 1.0);
      const double nd = n.dot(d);
      const double z = std::fabs(nd) > 1e-12 ? np0 / nd : -1.0;
      out[size_t(j) * size_t(camera.width) + size_t(i)] = (z > 0 && z < 20.0) ? float(z) : 0.f;
    }
}

namespace {

inline float pixel_cost(float o, float r, float ray, float tau) {
  const float both = std::min(std::fabs(r - o) * ray, tau);
  const bool ho = o > 0.f, hr = r > 0.f;
  return ho ? (hr ? both : tau) : (hr ? 0.25f * tau : 0.f);
}

// Sums 8 interleaved lanes (the compiler turns the lane loop into one AVX2 vector, which a plain
// float reduction would not get without -ffast-math), then the lanes in a fixed order: the same
// bits on every run and thread.
template <bool Masked>
double sum_costs(const RoiView& view, const float* rendered, float tau) {
  const size_t n = view.observed.size();
  const float* o = view.observed.data();
  const float* ray = view.ray_norm.data();
  const float* m = view.mask.data();
  double total = 0;
  size_t k = 0;
  while (k + 8 <= n) {
    float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const size_t block_end = std::min(n - (n - k) % 8, k + 2048);  // float partials stay short
    for (; k < block_end; k += 8)
      for (int l = 0; l < 8; ++l) {
        const float c = pixel_cost(o[k + l], rendered[k + l], ray[k + l], tau);
        acc[l] += Masked ? m[k + l] * c : c;
      }
    total += double((acc[0] + acc[1]) + (acc[2] + acc[3])) + double((acc[4] + acc[5]) + (acc[6] + acc[7]));
  }
  for (; k < n; ++k) {
    const float c = pixel_cost(o[k], rendered[k], ray[k], tau);
    total += Masked ? m[k] * c : c;
  }
  return total;
}

}  // namespace

double roi_cost(const RoiView& view, const float* rendered, const LikelihoodParams& params) {
  const double total = view.mask.empty() ? sum_costs<false>(view, rendered, params.truncation)
                                         : sum_costs<true>(view, rendered, params.truncation);
  return total * view.pixel_weight;
}

}  // namespace srp
