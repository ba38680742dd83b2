// The Kinect-like sensor model: noise level against the formula, quantisation, missing depth at
// discontinuities, dropouts, determinism.
#include "sim/sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace srp {
namespace {

Camera kinect() {
  Camera c;
  c.fx = c.fy = 525;
  c.cx = 319.5, c.cy = 239.5;
  c.width = 640, c.height = 480;
  return c;
}

TEST(SimSensor, PlaneNoiseMatchesAxialModelPlusQuantisation) {
  const Camera cam = kinect();
  const double z = 1.5;
  DepthImage clean(cam.width, cam.height, float(z));
  sim::SensorOptions o;
  sim::Rng rng(1);
  const DepthImage noisy = sim::simulate_depth(clean, cam, o, rng);
  double sum = 0, sq = 0;
  int n = 0, missing = 0;
  std::set<float> levels;
  for (int y = 2; y < cam.height - 2; ++y)
    for (int x = 2; x < cam.width - 2; ++x) {
      const float v = noisy.at(x, y);
      if (v == 0) {
        ++missing;
        continue;
      }
      sum += v - z, sq += (v - z) * (v - z), ++n;
      levels.insert(v);
    }
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  const double sigma = sim::axial_sigma(o, z);  // 3.5 mm at 1.5 m
  const double step = z * z / (cam.fx * o.baseline) * o.disparity_step;  // 7.1 mm
  const double expected = std::sqrt(sigma * sigma + step * step / 12);
  EXPECT_NEAR(sigma, 0.0012 + 0.0019 * 1.1 * 1.1, 1e-12);
  EXPECT_NEAR(sd, expected, 0.15 * expected);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_LT(levels.size(), 30u);  // quantised: a few disparity levels, not a continuum
  EXPECT_NEAR(double(missing) / (n + missing), o.dropout, 0.002);
}

TEST(SimSensor, DepthStepLosesItsEdgeAndBackgroundStaysValid) {
  const Camera cam = kinect();
  DepthImage clean(cam.width, cam.height, 1.2f);
  for (int y = 0; y < cam.height; ++y)
    for (int x = 320; x < cam.width; ++x) clean.at(x, y) = 1.0f;
  sim::SensorOptions o;
  o.dropout = 0;
  o.lateral_sigma_px = 0;
  sim::Rng rng(2);
  const DepthImage noisy = sim::simulate_depth(clean, cam, o, rng);
  for (int y = 1; y < cam.height - 1; ++y) {
    EXPECT_EQ(noisy.at(319, y), 0.0f);
    EXPECT_EQ(noisy.at(320, y), 0.0f);
    EXPECT_GT(noisy.at(300, y), 1.1f);
    EXPECT_LT(noisy.at(340, y), 1.1f);
  }
}

TEST(SimSensor, GrazingSurfaceIsMissing) {
  const Camera cam = kinect();
  // Strips of a surface seen at more than 85 degrees: 8 cm deeper per row, where a row spans
  // at most 6 mm sideways.
  DepthImage clean(cam.width, cam.height);
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) clean.at(x, y) = float(1.0 + 0.08 * (y % 30));
  sim::SensorOptions o;
  o.discontinuity = 10.0;  // only the angle test
  sim::Rng rng(3);
  const DepthImage noisy = sim::simulate_depth(clean, cam, o, rng);
  int valid = 0;
  for (float v : noisy.pixels) valid += v > 0;
  EXPECT_LT(valid, int(noisy.size() / 10));
}

TEST(SimSensor, SameSeedSameNoise) {
  const Camera cam = kinect();
  DepthImage clean(cam.width, cam.height, 1.3f);
  sim::Rng a(5), b(5), c(6);
  const auto na = sim::simulate_depth(clean, cam, {}, a);
  const auto nb = sim::simulate_depth(clean, cam, {}, b);
  const auto nc = sim::simulate_depth(clean, cam, {}, c);
  EXPECT_EQ(na.pixels, nb.pixels);
  EXPECT_NE(na.pixels, nc.pixels);
}

}  // namespace
}  // namespace srp
