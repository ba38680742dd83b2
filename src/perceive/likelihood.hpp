// The depth likelihood of DIGEST: w = exp(-lambda * d), d a robust, truncated distance between the
// 3D points back-projected from the observed depth and from a rendered depth, pixel by pixel over a
// region of interest (ROI) sampled at some resolution.
//
// Per pixel, with o the observed and r the rendered depth (0 = none) and ||ray|| the length of the
// pixel's ray at unit depth, |r - o| * ||ray|| is exactly the Euclidean distance between the two
// back-projected points (they lie on the same ray). The cost of a pixel:
//   o > 0, r > 0, r <= o (rendered in front, or on it):  min((o - r) ||ray||, tau)
//       — a surface in front of what the sensor saw is a free-space violation: up to the full tau;
//   o > 0, r > o (rendered behind the observed surface):   min((r - o) ||ray||, tau / 2)
//       — something unmodelled may occlude it: never worse than leaving the point unexplained;
//   o > 0, r = 0 (an observed point nothing explains):      tau / 2;
//   o = 0, r > 0 (rendered where the sensor has no depth):  tau / 4 (missing depth is common at
//       edges and on dark or shiny surfaces; a small cost keeps objects from hiding in holes);
//   o = 0, r = 0:                                           0.
// So covering an observed point with a matching surface gains up to tau / 2, and covering the
// table beside the object with a floating surface loses tau / 2: the silhouette and the depth both
// count, and outliers (sensor noise, unmodelled clutter) cost a bounded amount. Truncation tau
// defaults to 2 cm. d is the MEAN of the pixel costs over the ROI (metres), so lambda does not
// depend on the ROI's size or on its sampling resolution (coarse-to-fine changes it).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "perceive/detections.hpp"

#include <vector>

namespace srp {

struct LikelihoodParams {
  float truncation = 0.02f;  // tau, metres
};

// The observed depth seen through an ROI camera: the crop [box) of the image resampled to
// width x height (nearest full-resolution pixel of each sample's centre), with each pixel's ray
// length and an optional 0/1 weight mask (empty = every pixel counts).
struct RoiView {
  Camera camera;  // the crop camera
  Box box;        // the ROI in full-image pixels
  std::vector<float> observed;
  std::vector<float> ray_norm;
  std::vector<float> mask;
  double pixel_weight = 0;  // 1 / (number of counted pixels)

  size_t size() const { return observed.size(); }
};

// Builds the view of `box` (clipped to the image; must be non-empty) at out_w x out_h.
RoiView make_roi_view(const DepthImage& depth, const Camera& camera, const Box& box, int out_w, int out_h);
// The largest out_w x out_h <= max_side on the long side with the box's aspect ratio, never above
// the box's own resolution.
void roi_resolution(const Box& box, int max_side, int& out_w, int& out_h);

// d: the mean pixel cost (metres) of `rendered` (view.size() depths) against the view.
double roi_cost(const RoiView& view, const float* rendered, const LikelihoodParams& params);

}  // namespace srp
