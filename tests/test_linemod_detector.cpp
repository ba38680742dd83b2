// The built-in LINEMOD detector on a synthetic tabletop (depth from the CPU rasterizer, colour from
// render/color_render over the checkerboard table): boxes and labels against the ground truth,
// colour + depth and depth alone, the cache round trip and its rejections, bad inputs.
#include "core/error.hpp"
#include "model/tableware.hpp"
#include "perceive/linemod_detector.hpp"
#include "perceive/synthetic_scene.hpp"
#include "render/color_render.hpp"
#include "sim/table_mesh.hpp"
#include "support/test_support.hpp"

#include "support/perceive_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>

namespace srp {
namespace {

using test::kDeg;

Camera test_camera() { return test::vga_camera(); }
const Catalog& tableware() { return test::tableware_catalog(); }

// A small view set for tests: the objects stand upright and the camera looks down at about 50
// degrees from 0.8 m, which an 80-point sphere with no rolls covers to about 13 degrees.
LinemodOptions test_options() {
  LinemodOptions o;
  o.views.view_points = 80;
  o.views.in_plane_steps = 1;
  o.views.num_distances = 1;
  o.views.min_distance = o.views.max_distance = 0.8;
  o.threads = 2;
  return o;
}

struct Frame {
  SyntheticFrame synthetic;
  RgbImage color;
};

const Frame& scene() {
  static const Frame f = [] {
    const Camera cam = test_camera();
    const Pose cft = camera_from_table_looking_down(0.8, 50);
    std::vector<SceneObject> objects;
    const int ids[4] = {3, 4, 6, 7};  // bowl, mug, can, box
    const double xy[4][2] = {{-0.2, 0.06}, {-0.06, -0.05}, {0.07, 0.06}, {0.2, -0.04}};
    for (int i = 0; i < 4; ++i) {
      SceneObject o;
      o.object_id = ids[i];
      o.camera_from_object = Eigen::Translation3d(xy[i][0], xy[i][1], 0) *
                             Eigen::AngleAxisd((20 + 35 * i) * kDeg, Eigen::Vector3d::UnitZ());
      objects.push_back(o);
    }
    Frame out;
    out.synthetic = render_synthetic_frame(tableware(), objects, cam, cft, 0.001, 0.0, 3);
    const Mesh table = sim::make_table_mesh(0.6, 0.4);
    std::vector<ColorItem> items{{&table, cft}};
    for (const SceneObject& o : out.synthetic.truth.objects)
      items.push_back({&tableware().find(o.object_id)->mesh, o.camera_from_object});
    out.color = render_color(cam, items);
    return out;
  }();
  return f;
}

const LinemodDetector& detector() {
  static const LinemodDetector d = [] {
    const auto t0 = std::chrono::steady_clock::now();
    LinemodDetector det = LinemodDetector::build(tableware(), test_camera(), test_options());
    std::printf("built %d templates of %d objects in %.2f s\n", det.num_templates(), det.num_classes(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return det;
  }();
  return d;
}

struct Score {
  int found = 0, top = 0;
};

// For each ground-truth visible box: a detection with IoU >= 0.5 (found) whose top label is right.
Score score(const std::vector<Detection>& dets) {
  Score s;
  for (const Detection& truth : scene().synthetic.detections) {
    const int id = truth.best_label();
    bool found = false, top = false;
    for (const Detection& d : dets) {
      if (box_iou(d.box, truth.box) < 0.5) continue;
      found = true;
      top = top || d.best_label() == id;
    }
    std::printf("object %d: %s%s\n", id, found ? "found" : "missed", top ? ", label right" : "");
    s.found += found;
    s.top += top;
  }
  return s;
}

TEST(LinemodDetector, FindsEachObjectWithColourAndDepth) {
  ASSERT_EQ(scene().synthetic.detections.size(), 4u);
  detector();  // built before the clock starts
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Detection> dets = detector().detect(scene().synthetic.depth, &scene().color);
  std::printf("%zu detections in %.3f s\n", dets.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const Score s = score(dets);
  // Measured: bowl, mug and can found and labelled; the box (a large, turned cuboid the 80-view
  // sphere covers coarsely) is matched off its true box.
  EXPECT_GE(s.found, 3);
  EXPECT_GE(s.top, 3);
  for (const Detection& d : dets)
    for (const auto& [id, c] : d.scores) {
      EXPECT_GE(c, test_options().match_threshold / 100);
      EXPECT_LE(c, 1.0);
    }
  EXPECT_LE(int(dets.size()), test_options().max_detections);
}

TEST(LinemodDetector, FindsEachObjectFromDepthAlone) {
  const std::vector<Detection> dets = detector().detect(scene().synthetic.depth, nullptr);
  const Score s = score(dets);
  EXPECT_EQ(s.found, 4);  // measured: all four, each labelled right
  EXPECT_GE(s.top, 3);
}

// OpenCV 4.6's linemod crashed (SIGSEGV in orUnaligned8u) on frames whose pyramid levels are not a
// multiple of 16 pixels wide; the detector pads them. 720 x 540 is such a frame (level 1: 360 px).
TEST(LinemodDetector, FramesOfAnySizeAreMatchedWithoutCrashing) {
  Camera cam = test_camera();
  cam.width = 720;
  cam.height = 540;
  cam.cx = 359.5;
  cam.cy = 269.5;
  LinemodOptions o = test_options();
  o.views.view_points = 30;
  const LinemodDetector det = LinemodDetector::build(tableware(), cam, o);
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  SceneObject can;
  can.object_id = 6;
  can.camera_from_object = Pose::Identity();  // table frame: at the table's centre
  const SyntheticFrame f = render_synthetic_frame(tableware(), {can}, cam, cft, 0.001, 0.0, 3);
  const Mesh table = sim::make_table_mesh(0.6, 0.4);
  const RgbImage color =
      render_color(cam, {{&table, cft}, {&tableware().find(6)->mesh, f.truth.objects[0].camera_from_object}});
  for (const RgbImage* c : {&color, static_cast<const RgbImage*>(nullptr)}) {
    const std::vector<Detection> dets = det.detect(f.depth, c);
    bool found = false;
    for (const Detection& d : dets) found = found || box_iou(d.box, f.detections[0].box) >= 0.5;
    EXPECT_TRUE(found) << (c ? "colour + depth" : "depth alone");
  }
}

TEST(LinemodDetector, IsDeterministic) {
  const auto a = detector().detect(scene().synthetic.depth, &scene().color);
  const auto b = detector().detect(scene().synthetic.depth, &scene().color);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box.x, b[i].box.x);
    EXPECT_EQ(a[i].box.y, b[i].box.y);
    EXPECT_EQ(a[i].scores, b[i].scores);
  }
}

TEST(LinemodDetector, CacheRoundTripGivesIdenticalDetections) {
  const std::string path = test::scratch_dir("cache") + "/templates.yml.gz";
  detector().save(path);
  const LinemodDetector loaded = LinemodDetector::load(path, tableware(), test_camera(), test_options());
  EXPECT_EQ(loaded.num_templates(), detector().num_templates());
  EXPECT_EQ(loaded.num_classes(), detector().num_classes());
  for (const RgbImage* color : {&scene().color, static_cast<const RgbImage*>(nullptr)}) {
    const auto a = detector().detect(scene().synthetic.depth, color);
    const auto b = loaded.detect(scene().synthetic.depth, color);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].box.x, b[i].box.x);
      EXPECT_EQ(a[i].box.y, b[i].box.y);
      EXPECT_EQ(a[i].box.w, b[i].box.w);
      EXPECT_EQ(a[i].box.h, b[i].box.h);
      EXPECT_EQ(a[i].scores, b[i].scores);
    }
  }
  // load_or_build takes the file, and building again is not needed.
  bool from_cache = false;
  LinemodDetector::load_or_build(path, tableware(), test_camera(), test_options(), {}, &from_cache);
  EXPECT_TRUE(from_cache);
}

TEST(LinemodDetector, CacheForAnotherCatalogOrCameraIsRejected) {
  const std::string dir = test::scratch_dir("reject");
  const std::string path = dir + "/templates.yml.gz";
  detector().save(path);
  Catalog fewer = tableware();
  fewer.objects.pop_back();
  test::expect_error([&] { LinemodDetector::load(path, fewer, test_camera(), test_options()); }, SRP_E_INVALID_ARG,
                     {"another catalog", "templates.yml.gz"});
  Catalog moved = tableware();
  moved.objects[0].mesh.vertices[0].x() += 0.001f;  // one vertex differs
  test::expect_error([&] { LinemodDetector::load(path, moved, test_camera(), test_options()); }, SRP_E_INVALID_ARG,
                     "another catalog");
  Camera other = test_camera();
  other.fx = 600;
  test::expect_error([&] { LinemodDetector::load(path, tableware(), other, test_options()); }, SRP_E_INVALID_ARG,
                     "another camera");
  LinemodOptions more = test_options();
  more.views.view_points = 81;
  test::expect_error([&] { LinemodDetector::load(path, tableware(), test_camera(), more); }, SRP_E_INVALID_ARG,
                     "view sampling");
  // Matching settings may change freely.
  LinemodOptions stricter = test_options();
  stricter.match_threshold = 90;
  EXPECT_NO_THROW(LinemodDetector::load(path, tableware(), test_camera(), stricter));
  const std::string junk = dir + "/junk.yml";
  std::ofstream(junk) << "%YAML:1.0\n---\nsrp_linemod_version: 1\n";
  test::expect_error([&] { LinemodDetector::load(junk, tableware(), test_camera(), test_options()); }, SRP_E_FORMAT,
                     "fingerprint");
  std::ofstream(junk) << "not yaml at all: [\n";
  test::expect_error([&] { LinemodDetector::load(junk, tableware(), test_camera(), test_options()); }, SRP_E_FORMAT,
                     "not a LINEMOD template cache");
}

TEST(LinemodDetector, BadInputIsAnError) {
  DepthImage small(320, 240, 0.f);
  test::expect_error([&] { detector().detect(small, nullptr); }, SRP_E_INVALID_ARG, "640x480");
  RgbImage color(320, 240);
  test::expect_error([&] { detector().detect(scene().synthetic.depth, &color); }, SRP_E_INVALID_ARG, "color");
  LinemodOptions o = test_options();
  o.views.view_points = 0;
  test::expect_error([&] { LinemodDetector::build(tableware(), test_camera(), o); }, SRP_E_INVALID_ARG, "view_points");
  o = test_options();
  o.views.max_distance = 0.5;  // below min_distance
  test::expect_error([&] { LinemodDetector::build(tableware(), test_camera(), o); }, SRP_E_INVALID_ARG, "min_distance");
  test::expect_error([&] { LinemodDetector::build(Catalog{}, test_camera(), test_options()); }, SRP_E_INVALID_ARG,
                     "no objects");
  int calls = 0;
  test::expect_error(
      [&] { LinemodDetector::build(tableware(), test_camera(), test_options(), [&](double) { return ++calls < 3; }); },
      SRP_E_CANCELLED, "cancelled");
}

}  // namespace
}  // namespace srp
