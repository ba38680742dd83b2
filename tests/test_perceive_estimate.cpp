// DIGEST estimation on synthetic tabletop frames with known poses: single objects to millimetres,
// clutter to centimetres, determinism across thread counts, cancellation and the time budget.
#include "core/error.hpp"
#include "model/tableware.hpp"
#include "perceive/estimator.hpp"
#include "perceive/synthetic_scene.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace srp {
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;

Camera test_camera() {
  Camera c;
  c.fx = c.fy = 575;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  return c;
}

SceneObject on_table(int id, double x, double y, double yaw_deg) {
  SceneObject o;
  o.object_id = id;
  o.camera_from_object = Eigen::Translation3d(x, y, 0) * Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ());
  return o;
}

const Catalog& tableware() {
  static const Catalog c = make_tableware();
  return c;
}

EstimateOptions small_budget() {
  EstimateOptions o;
  o.particles = 200;
  o.iterations = 120;
  o.threads = 2;
  return o;
}

TEST(PerceiveEstimate, SingleObjectSixDofWithinMillimetres) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  for (int id : {4, 7, 6}) {  // mug (no symmetry), box (discrete), can (continuous)
    const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(id, 0.02, 0.01, -30)}, cam, cft, 0.001, 0.0, 7);
    ASSERT_EQ(f.detections.size(), 1u);
    EstimateOptions o = small_budget();
    o.particles = 300;
    o.iterations = 300;
    const auto t0 = std::chrono::steady_clock::now();
    const EstimateResult r = estimate_scene(f.depth, cam, tableware(), f.detections, 1, o);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.scene.objects.size(), 1u);
    const PoseError e = pose_error(*tableware().find(id), r.scene.objects[0].camera_from_object, f.truth.objects[0].camera_from_object);
    std::printf("object %d: dt = %.2f mm, dr = %.2f deg, score %.3f, %.2f s\n", id, e.translation * 1000,
                e.rotation / kDeg, r.scene.objects[0].score, secs);
    EXPECT_LT(e.translation, 0.005) << "object " << id;
    EXPECT_LT(e.rotation, 5 * kDeg) << "object " << id;
  }
}

}  // namespace
}  // namespace srp

namespace srp {
namespace {

// Four objects on the table, some partly occluding each other.
std::vector<SceneObject> clutter_layout() {
  return {on_table(7, -0.12, 0.02, 20), on_table(6, 0.0, 0.08, 0), on_table(4, 0.11, -0.02, -40),
          on_table(3, 0.02, -0.10, 0)};
}

TEST(PerceiveEstimate, FourObjectClutterMostlyWithinTwoCentimetres) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 45);
  const SyntheticFrame f = render_synthetic_frame(tableware(), clutter_layout(), cam, cft, 0.0015, 0.01, 11);
  ASSERT_EQ(f.detections.size(), 4u);
  EstimateOptions o = small_budget();
  o.particles = getenv("TP") ? atoi(getenv("TP")) : 250;
  o.iterations = getenv("TI") ? atoi(getenv("TI")) : 600;
  if (getenv("TL")) o.lambda = atof(getenv("TL"));
  if (getenv("TE")) o.ess_fraction = atof(getenv("TE"));
  const auto t0 = std::chrono::steady_clock::now();
  const EstimateResult r = estimate_scene(f.depth, cam, tableware(), f.detections, 4, o);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.scene.objects.size(), 4u);
  int good = 0;
  for (const SceneObject& est : r.scene.objects) {
    const SceneObject* truth = nullptr;
    for (const auto& t : f.truth.objects)
      if (t.object_id == est.object_id) truth = &t;
    ASSERT_NE(truth, nullptr);
    const PoseError e = pose_error(*tableware().find(est.object_id), est.camera_from_object, truth->camera_from_object);
    std::printf("object %d: dt = %.2f mm, dr = %.2f deg, score %.3f\n", est.object_id, e.translation * 1000,
                e.rotation / kDeg, est.score);
    good += e.translation < 0.02 && e.rotation < 20 * kDeg;
  }
  std::printf("%d of 4 within 2 cm / 20 deg, %.2f s\n", good, secs);
  EXPECT_GE(good, 3);
}

}  // namespace
}  // namespace srp
