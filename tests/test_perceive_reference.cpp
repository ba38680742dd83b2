// The reference configuration of DIGEST (EstimateOptions::full_frame, render_backend): rendering
// the whole frame with every fixed object per particle computes the same likelihood as the fast
// path's ROI over a composited background, so with the CPU rasterizer at the image's resolution
// both give the same poses; with OSMesa (the paper's kind of renderer) the reference still
// recovers a known pose.
#include "core/error.hpp"
#include "perceive/estimator.hpp"
#include "perceive/synthetic_scene.hpp"

#include "support/perceive_fixtures.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace srp {
namespace {

using test::kDeg;
using test::on_table;

// Two objects, so that the second is filtered over the first one fixed (composited once in the
// fast path, drawn with every particle in the full frame).
SyntheticFrame two_object_frame() {
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  return render_synthetic_frame(test::tableware_catalog(), {on_table(7, -0.06, 0.0, 25), on_table(5, 0.07, 0.03, 0)},
                                test::vga_camera(), cft, 0.001, 0.0, 3);
}

EstimateOptions full_resolution_budget() {
  EstimateOptions o;
  o.mode = PoseMode::ThreeDof;
  o.particles = 60;
  o.iterations = 60;
  o.coarse_fraction = 0;
  o.roi_side = 4096;  // never below the box's own resolution: the ROI is sampled 1:1
  o.threads = 2;
  return o;
}

// The two paths with the defaults, and with the box span on (the ROI path finds the silhouette in
// the changed depth, the full frame in the label buffer: the same pixels).
void expect_full_frame_matches_roi(double min_box_span) {
  const SyntheticFrame f = two_object_frame();
  ASSERT_EQ(f.detections.size(), 2u);
  EstimateOptions roi = full_resolution_budget();
  roi.min_box_span = min_box_span;
  EstimateOptions full = roi;
  full.full_frame = true;
  const EstimateResult a = estimate_scene(f.depth, test::vga_camera(), test::tableware_catalog(), f.detections, 2, roi);
  const EstimateResult b = estimate_scene(f.depth, test::vga_camera(), test::tableware_catalog(), f.detections, 2, full);
  ASSERT_EQ(a.scene.objects.size(), 2u);
  ASSERT_EQ(b.scene.objects.size(), 2u);
  std::printf("box span %.2f\n", min_box_span);
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.scene.objects[k].object_id, b.scene.objects[k].object_id);
    const Pose& pa = a.scene.objects[k].camera_from_object;
    const Pose& pb = b.scene.objects[k].camera_from_object;
    const double dt = (pa.translation() - pb.translation()).norm();
    const double dr = Eigen::AngleAxisd(pa.linear().transpose() * pb.linear()).angle();
    std::printf("object %d: ROI vs full frame dt = %.3g m, dr = %.3g rad\n", a.scene.objects[k].object_id, dt, dr);
    EXPECT_LT(dt, 1e-6);
    EXPECT_LT(dr, 1e-6);
  }
  EXPECT_NEAR(a.hypotheses[0].cost, b.hypotheses[0].cost, 1e-9);
}

TEST(PerceiveReference, CpuFullFrameGivesTheRoiPathsPoses) {
  expect_full_frame_matches_roi(0.0);
  expect_full_frame_matches_roi(0.8);
}

TEST(PerceiveReference, OsmesaFullFrameRecoversAKnownPose) {
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f =
      render_synthetic_frame(test::tableware_catalog(), {on_table(7, 0.02, 0.01, -30)}, test::vga_camera(), cft, 0.001, 0.0, 7);
  ASSERT_EQ(f.detections.size(), 1u);
  EstimateOptions o = reference_estimate_options();
  EXPECT_EQ(o.particles, 625);
  EXPECT_EQ(o.iterations, 400);
  EXPECT_TRUE(o.full_frame);
  EXPECT_EQ(o.fine_particles, 0);  // 625 particles throughout
  EXPECT_EQ(o.render_backend, RenderBackend::OSMesa);
  o.mode = PoseMode::ThreeDof;
  o.particles = 80;  // the paper's budget takes minutes with OSMesa; bench_estimate runs it
  o.iterations = 60;
  EstimateResult r;
  try {
    r = estimate_scene(f.depth, test::vga_camera(), test::tableware_catalog(), f.detections, 1, o);
  } catch (const Error& e) {
    if (e.code() == SRP_E_BACKEND) GTEST_SKIP() << "no OSMesa context: " << e.what();
    throw;
  }
  ASSERT_EQ(r.scene.objects.size(), 1u);
  const PoseError e = pose_error(*test::tableware_catalog().find(7), r.scene.objects[0].camera_from_object,
                                 f.truth.objects[0].camera_from_object);
  std::printf("OSMesa reference: dt = %.2f mm, dr = %.2f deg\n", e.translation * 1000, e.rotation / kDeg);
  EXPECT_LT(e.translation, 0.005);
  EXPECT_LT(e.rotation, 5 * kDeg);
}

}  // namespace
}  // namespace srp
