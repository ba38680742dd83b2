// The depth likelihood of DIGEST: w = exp(-lambda * d), d a robust, truncated distance between the
// 3D points back-projected from the observed depth and from a rendered depth, pixel by pixel over a
// region of interest (ROI) sampled at some resolution.
//
// Per pixel, with o the observed and r the rendered depth (0 = none) and ||ray|| the length of the
// pixel's ray at unit depth, |r - o| * ||ray|| is exactly the Euclidean distance between the two
// back-projected points (they lie on the same ray). The cost of a pixel:
//   o > 0, r > 0:  min(|r - o| * ||ray||, tau)   (truncated: sensor outliers and unmodelled
//                                                   clutter cost a bounded amount);
//   o > 0, r = 0:  tau    (an observed point nothing explains: as bad as a wrong surface, so that
//                          no hypothesis gains by hiding its object outside the view);
//   o = 0, r > 0:  tau/4  (rendered where the sensor has no depth: missing depth is common at edges
//                          and on dark or shiny surfaces; a small cost keeps objects out of holes);
//   o = 0, r = 0:  0.
// The rendered depth is the object over a background: the objects already fixed and, when known,
// the table plane (plane_depth). With the table in the background, an object covering table pixels
// with a floating surface loses up to tau per pixel and one explaining its own pixels gains up to
// tau: silhouette and depth both count. Truncation tau defaults to 2 cm. d is the MEAN of the pixel
// costs over the ROI (metres), so lambda depends neither on the ROI's size nor on its sampling
// resolution (coarse-to-fine changes it).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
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

// Depth of the plane z = 0 of camera_from_plane along each pixel ray of `camera` (0 where the ray
// does not hit it in front of the camera within 20 m), width * height values.
void plane_depth(const Camera& camera, const Pose& camera_from_plane, float* out);

// d: the mean pixel cost (metres) of `rendered` (view.size() depths) against the view.
double roi_cost(const RoiView& view, const float* rendered, const LikelihoodParams& params);

}  // namespace srp
