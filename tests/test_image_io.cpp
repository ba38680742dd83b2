// Depth / colour PNG round trips, format checks, label colours and overlays; the real YCB-V frames.
#include "io/image_io.hpp"

#include "core/error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>

using namespace srp;

namespace {

using test::expect_error;

std::string ycbv_scene() {
  const std::string d = test::shared_data_dir();
  return d.empty() ? d : d + "/ycbv-dev/test/000000";
}

}  // namespace

TEST(ImageIo, RgbRoundTripKeepsChannelOrder) {
  const std::string dir = test::scratch_dir("image_io_rgb");
  RgbImage img(4, 3, {10, 20, 30});
  img.at(0, 0) = {255, 0, 0};
  img.at(1, 0) = {0, 255, 0};
  img.at(2, 0) = {0, 0, 255};
  img.at(3, 2) = {1, 128, 254};
  write_rgb_png(img, dir + "/c.png");
  const RgbImage back = read_rgb_png(dir + "/c.png");
  ASSERT_EQ(back.width, 4);
  ASSERT_EQ(back.height, 3);
  const std::array<uint8_t, 3> red{255, 0, 0}, blue{0, 0, 255}, odd{1, 128, 254}, fill{10, 20, 30};
  EXPECT_EQ(back.at(0, 0), red);
  EXPECT_EQ(back.at(2, 0), blue);
  EXPECT_EQ(back.at(3, 2), odd);
  EXPECT_EQ(back.at(1, 1), fill);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST(ImageIo, DepthRoundTripQuantisesToOneMillimetre) {
  const std::string dir = test::scratch_dir("image_io_depth");
  DepthImage d(6, 2, 0.0f);
  const float values[6] = {0.5f, 1.2344f, 1.2346f, 2.0004f, 0.0f, 70.0f};
  for (int x = 0; x < 6; ++x) d.at(x, 0) = values[x];
  d.at(0, 1) = std::numeric_limits<float>::quiet_NaN();
  d.at(1, 1) = -0.5f;
  d.at(2, 1) = 0.0004f;  // rounds to 0 units: no reading
  d.at(3, 1) = 0.0006f;  // one unit
  write_depth_png(d, dir + "/d.png");
  const DepthImage back = read_depth_png(dir + "/d.png");
  ASSERT_EQ(back.width, 6);
  ASSERT_EQ(back.height, 2);
  EXPECT_NEAR(back.at(0, 0), 0.500, 1e-6);
  EXPECT_NEAR(back.at(1, 0), 1.234, 1e-6);
  EXPECT_NEAR(back.at(2, 0), 1.235, 1e-6);
  EXPECT_NEAR(back.at(3, 0), 2.000, 1e-6);
  EXPECT_EQ(back.at(4, 0), 0.0f);
  EXPECT_NEAR(back.at(5, 0), 65.535, 1e-5);  // clamped at 65535 units
  EXPECT_EQ(back.at(0, 1), 0.0f);
  EXPECT_EQ(back.at(1, 1), 0.0f);
  EXPECT_EQ(back.at(2, 1), 0.0f);
  EXPECT_NEAR(back.at(3, 1), 0.001, 1e-7);
  for (int x = 0; x < 4; ++x) EXPECT_LE(std::abs(back.at(x, 0) - values[x]), 0.0005f + 1e-6f);
}

TEST(ImageIo, DepthScaleIsMillimetresPerUnit) {
  const std::string dir = test::scratch_dir("image_io_depth_scale");
  DepthImage d(2, 1, 0.0f);
  d.at(0, 0) = 1.23456f;
  d.at(1, 0) = 6.0f;  // 60000 units at 0.1 mm
  write_depth_png(d, dir + "/d.png", 0.1);
  const DepthImage back = read_depth_png(dir + "/d.png", 0.1);
  EXPECT_NEAR(back.at(0, 0), 1.2346, 1e-6);
  EXPECT_NEAR(back.at(1, 0), 6.0, 1e-6);
  // The same file read at 1 mm per unit is ten times further.
  EXPECT_NEAR(read_depth_png(dir + "/d.png", 1.0).at(0, 0), 12.346, 1e-5);
  expect_error([&] { read_depth_png(dir + "/d.png", 0.0); }, SRP_E_INVALID_ARG, "depth_scale_mm");
}

TEST(ImageIo, Errors) {
  const std::string dir = test::scratch_dir("image_io_errors");
  expect_error([&] { read_depth_png(dir + "/missing_depth.png"); }, SRP_E_NOT_FOUND, "missing_depth.png");
  expect_error([&] { read_rgb_png(dir + "/missing_rgb.png"); }, SRP_E_NOT_FOUND, "missing_rgb.png");

  // A colour PNG is not a depth image: the message says what was found.
  write_rgb_png(RgbImage(3, 3, {1, 2, 3}), dir + "/colour.png");
  expect_error([&] { read_depth_png(dir + "/colour.png"); }, SRP_E_FORMAT, {"colour.png", "8-bit 3-channel", "16-bit"});
  // A 16-bit depth PNG is not a colour image.
  write_depth_png(DepthImage(3, 3, 1.0f), dir + "/depth.png");
  expect_error([&] { read_rgb_png(dir + "/depth.png"); }, SRP_E_FORMAT, {"depth.png", "16-bit 1-channel"});

  {
    std::ofstream f(dir + "/garbage.png");
    f << "this is not a png";
  }
  expect_error([&] { read_depth_png(dir + "/garbage.png"); }, SRP_E_FORMAT, "garbage.png");
  expect_error([&] { write_rgb_png(RgbImage(2, 2), dir + "/no/such/dir/x.png"); }, SRP_E_IO, "x.png");
  expect_error([&] { write_depth_png(DepthImage(2, 2), dir + "/noext"); }, SRP_E_IO, "noext");
  expect_error([&] { write_depth_png(DepthImage(), dir + "/empty.png"); }, SRP_E_INVALID_ARG, "depth image");
}

TEST(ImageIo, LabelColoursAreDistinctAndDeterministic) {
  const std::array<uint8_t, 3> black{0, 0, 0};
  EXPECT_EQ(label_color(-1), black);
  EXPECT_EQ(label_color(-7), black);
  int min_dist = 1 << 30;
  for (int a = 0; a < 32; ++a) {
    const auto ca = label_color(a);
    EXPECT_EQ(ca, label_color(a));
    EXPECT_GT(int(ca[0]) + ca[1] + ca[2], 150) << "label " << a << " is too dark to see";
    for (int b = a + 1; b < 32; ++b) {
      const auto cb = label_color(b);
      const int d = std::abs(ca[0] - cb[0]) + std::abs(ca[1] - cb[1]) + std::abs(ca[2] - cb[2]);
      min_dist = std::min(min_dist, d);
    }
  }
  EXPECT_GE(min_dist, 24) << "two of the first 32 label colours are nearly equal";
  // Consecutive labels (the common case: a handful of objects) are far apart.
  for (int a = 0; a < 8; ++a) {
    const auto ca = label_color(a), cb = label_color(a + 1);
    EXPECT_GT(std::abs(ca[0] - cb[0]) + std::abs(ca[1] - cb[1]) + std::abs(ca[2] - cb[2]), 100);
  }
}

TEST(ImageIo, ColorizeAndOverlay) {
  const int w = 20, h = 16;
  DepthImage depth(w, h, 1.0f);
  LabelImage labels(w, h, -1);
  for (int y = 4; y < 12; ++y)
    for (int x = 5; x < 15; ++x) {
      labels.at(x, y) = 2;
      depth.at(x, y) = 0.5f;  // the object is nearer than the background
    }
  depth.at(0, 0) = 0.0f;  // no reading

  const RgbImage col = colorize_labels(labels);
  EXPECT_EQ(col.at(6, 6), label_color(2));
  EXPECT_EQ(col.at(0, 5), label_color(-1));

  const RgbImage ov = make_overlay(depth, labels, nullptr);
  ASSERT_EQ(ov.width, w);
  ASSERT_EQ(ov.height, h);
  EXPECT_EQ(ov.at(5, 4), label_color(2));    // silhouette corner
  EXPECT_EQ(ov.at(14, 8), label_color(2));   // right edge
  EXPECT_NE(ov.at(9, 8), label_color(2));    // interior only tinted
  const auto far = ov.at(1, 1), none = ov.at(0, 0);
  EXPECT_EQ(far[0], far[1]);  // grey
  EXPECT_EQ(far[1], far[2]);
  EXPECT_LT(none[0], far[0]);  // no reading is darker than the farthest reading
  // Near is brighter than far: compare the interior's mean brightness after removing its tint.
  const auto in = ov.at(9, 8), tint = label_color(2);
  for (int c = 0; c < 3; ++c) EXPECT_GT((in[size_t(c)] - 0.25 * tint[size_t(c)]) / 0.75, far[size_t(c)] + 100);

  RgbImage bg(w, h, {200, 10, 10});
  const RgbImage ob = make_overlay(depth, labels, &bg);
  const std::array<uint8_t, 3> bg_px{200, 10, 10};
  EXPECT_EQ(ob.at(0, 0), bg_px);  // no depth: the colour image shows through
  EXPECT_GT(ob.at(1, 1)[0], ob.at(1, 1)[1]);  // blended: still reddish
  EXPECT_EQ(ob.at(5, 4), label_color(2));
  // Same input, same output.
  EXPECT_EQ(make_overlay(depth, labels, &bg).pixels, ob.pixels);
  // Labels may be empty (depth only).
  EXPECT_EQ(make_overlay(depth, LabelImage(), nullptr).at(1, 1), far);
  expect_error([&] { make_overlay(depth, LabelImage(3, 3, 0), nullptr); }, SRP_E_INVALID_ARG, "labels");
  expect_error([&] { RgbImage small(2, 2); make_overlay(depth, labels, &small); }, SRP_E_INVALID_ARG, "background");
}

TEST(ImageIo, YcbvFramesLoad) {
  const std::string scene = ycbv_scene();
  if (scene.empty()) GTEST_SKIP() << "shared data absent";
  const RgbImage rgb = read_rgb_png(scene + "/rgb/000001.png");
  EXPECT_EQ(rgb.width, 640);
  EXPECT_EQ(rgb.height, 480);
  // A real photograph: not one flat colour.
  long sum = 0;
  int distinct_rows = 0;
  for (int y = 1; y < rgb.height; ++y) distinct_rows += rgb.at(320, y) != rgb.at(320, y - 1);
  for (const auto& p : rgb.pixels) sum += p[0] + p[1] + p[2];
  EXPECT_GT(distinct_rows, 100);
  EXPECT_GT(sum / long(rgb.size()), 30);

  const DepthImage depth = read_depth_png(scene + "/depth/000001.png", 0.1);
  ASSERT_EQ(depth.width, 640);
  ASSERT_EQ(depth.height, 480);
  std::vector<float> valid;
  for (float z : depth.pixels)
    if (z > 0) valid.push_back(z);
  EXPECT_GT(valid.size(), depth.size() / 2);
  size_t plausible = 0;
  for (float z : valid) plausible += z >= 0.3f && z <= 2.5f;
  EXPECT_GT(double(plausible) / double(valid.size()), 0.99);
  std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
  const float median = valid[valid.size() / 2];
  EXPECT_GT(median, 0.4f);
  EXPECT_LT(median, 1.5f);
  // 0.1 mm units: values are multiples of 1e-4 m.
  EXPECT_NEAR(std::round(median * 1e4) / 1e4, median, 1e-6);
}
