// A Kinect-like depth sensor applied to a clean rendered depth image (metres, 0 = nothing):
//  - missing depth at depth discontinuities (the structured-light pattern breaks up at edges),
//  - missing depth at grazing angles (surface normal nearly perpendicular to the ray), ramping
//    from certain to none between two angles,
//  - random dropouts,
//  - lateral noise: each pixel reads the clean depth of a neighbour displaced by a rounded
//    Gaussian offset (silhouettes fray by about a pixel),
//  - axial noise σ_z = a + b·(z − z0)² (Nguyen, Izadi, Lovell 2012: 1.2 mm + 1.9 mm·(z − 0.4 m)²),
//  - disparity quantisation: depth is measured as disparity d = f·B/z in steps of 1/8 pixel, so
//    the depth step grows with z² (about 7 mm at 1.5 m for B = 7.5 cm, f = 525 px),
//  - the working range (0.4-4.5 m).
// Deterministic for a given Rng state; the Rng is advanced in raster order.
#pragma once

#include <cstdint>

#include "core/camera.hpp"
#include "core/image.hpp"
#include "sim/rng.hpp"

namespace srp::sim {

struct SensorOptions {
  double sigma_z_base = 0.0012;    // metres
  double sigma_z_quadratic = 0.0019;  // metres per metre² of (z − sigma_z_reference)
  double sigma_z_reference = 0.4;  // metres
  double lateral_sigma_px = 0.4;
  double baseline = 0.075;         // metres (projector-camera)
  double disparity_step = 0.125;   // pixels
  double discontinuity = 0.02;     // metres: a larger jump to a 4-neighbour drops the pixel
  double grazing_start_deg = 72;   // dropout probability 0 here ...
  double grazing_end_deg = 85;     // ... and 1 from here
  double dropout = 0.003;          // per pixel
  double min_range = 0.4, max_range = 4.5;  // metres
};

// The noisy measurement of `clean` seen by `camera`. Throws SRP_E_INVALID_ARG when the sizes differ.
DepthImage simulate_depth(const DepthImage& clean, const Camera& camera, const SensorOptions& options, Rng& rng);

// σ_z at depth z (metres).
inline double axial_sigma(const SensorOptions& o, double z) {
  const double d = z - o.sigma_z_reference;
  return o.sigma_z_base + o.sigma_z_quadratic * d * d;
}

}  // namespace srp::sim
