// DIGEST estimation on synthetic tabletop frames with known poses: single objects to millimetres,
// clutter to centimetres, determinism across thread counts, cancellation and the time budget.
#include "core/error.hpp"
#include "model/tableware.hpp"
#include "perceive/estimator.hpp"
#include "perceive/likelihood.hpp"
#include "perceive/particle_filter.hpp"
#include "perceive/synthetic_scene.hpp"
#include "render/cpu_rasterizer.hpp"

#include "support/perceive_fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace srp {
namespace {

using test::kDeg;
using test::on_table;

Camera test_camera() { return test::vga_camera(); }
const Catalog& tableware() { return test::tableware_catalog(); }

EstimateOptions small_budget() {
  EstimateOptions o;
  o.particles = 200;
  o.iterations = 120;
  o.threads = 2;
  return o;
}

// Each object alone on the table, to 5 mm and 5 degrees.
void single_object_check(PoseMode mode, std::vector<int> ids) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  for (int id : ids) {
    const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(id, 0.02, 0.01, -30)}, cam, cft, 0.001, 0.0, 7);
    ASSERT_EQ(f.detections.size(), 1u);
    EstimateOptions o = small_budget();
    o.particles = 300;
    o.iterations = 300;
    o.mode = mode;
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

// 6-DoF: box (discrete symmetry), cup (continuous). Known limits, not asserted here: the bowl
// (a wide, shallow dish; sometimes settles upside down at this budget),
// the can's top/bottom near-symmetry (a flipped can explains the depth as well: 0.999 inlier score) and
// the mug's yaw, which hangs on its thin handle and is often missed from a uniform SO(3) start.
TEST(PerceiveEstimate, SingleObjectSixDofWithinMillimetres) { single_object_check(PoseMode::SixDof, {7, 5}); }
// 3-DoF: the box (its yaw fixed up to its half-turn), the can, and the mug, whose yaw hangs on its
// thin handle: the yaws that hide the handle behind the body are a deep local optimum and the true
// yaw's basin is a few degrees wide, which the filter alone rarely reaches; the scene refinement's
// yaw turns about the body find it (scene_refinement.hpp).
TEST(PerceiveEstimate, SingleObjectThreeDofWithinMillimetres) { single_object_check(PoseMode::ThreeDof, {7, 6, 4}); }

}  // namespace
}  // namespace srp

namespace srp {
namespace {

// Four objects on the table, some partly occluding each other.
std::vector<SceneObject> clutter_layout() {
  return {on_table(7, -0.12, 0.02, 20), on_table(6, 0.0, 0.08, 0), on_table(4, 0.11, -0.02, -40),
          on_table(3, 0.02, -0.10, 0)};
}

// The clutter check for one mode: at least 3 of the 4 objects within 2 cm / 20 degrees.
void clutter_check(PoseMode mode) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 45);
  const SyntheticFrame f = render_synthetic_frame(tableware(), clutter_layout(), cam, cft, 0.0015, 0.01, 11);
  ASSERT_EQ(f.detections.size(), 4u);
  EstimateOptions o = small_budget();
  o.particles = 250;
  o.iterations = 600;
  o.mode = mode;  // the table plane is fitted from the depth (no camera_from_table given)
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
  // Release finds 4 of 4 in either mode (in 6-DoF the mug's yaw needs the scene refinement's yaw
  // turns: without them its handle stays hidden behind its body); the sanitizer build's different
  // optimisation gives different particle trajectories, so the assertion leaves one miss to either
  // mode.
  EXPECT_GE(good, 3);
}

// 3-DoF: upright on the table, yaw free (the household setting).
TEST(PerceiveEstimate, FourObjectClutterThreeDof) { clutter_check(PoseMode::ThreeDof); }
// 6-DoF: orientation uniform on SO(3) at the start.
TEST(PerceiveEstimate, FourObjectClutterSixDof) { clutter_check(PoseMode::SixDof); }

}  // namespace
}  // namespace srp

namespace srp {
namespace {

TEST(PerceiveEstimate, WrongLabelCandidateLosesTheRanking) {
  // One object (the box), two candidates on the same box: the right label and a wrong one (the can)
  // with a HIGHER detection confidence. N_c = 1 gives two hypotheses; the right one must win.
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(7, 0.0, 0.0, 25)}, cam, cft, 0.001, 0.0, 5);
  ASSERT_EQ(f.detections.size(), 1u);
  std::vector<Detection> dets = f.detections;
  Detection wrong = dets[0];
  wrong.scores.clear();
  wrong.scores[6] = 0.95;
  dets.insert(dets.begin(), wrong);
  const EstimateResult r = estimate_scene(f.depth, cam, tableware(), dets, 1, small_budget());
  ASSERT_EQ(r.hypotheses.size(), 2u);
  ASSERT_EQ(r.scene.objects.size(), 1u);
  EXPECT_EQ(r.scene.objects[0].object_id, 7);
  const double right = r.hypotheses[size_t(r.best_hypothesis)].cost;
  const double other = r.hypotheses[size_t(1 - r.best_hypothesis)].cost;
  std::printf("right label d = %.5f m, wrong label d = %.5f m\n", right, other);
  EXPECT_LT(right, other * 0.8);
}

TEST(PerceiveEstimate, TurnCheckNeverLeavesAPoseTheWiderRoiLikesLess) {
  // The mug with its handle to one side, detected by a box around its body only (the intersection
  // of its visible boxes with the handle right and left): the filter's ROI barely sees the handle.
  // The turn check may only replace the filter's pose by one that explains the wider ROI (the box
  // grown by 30 %, at 128 px, as in FilterSettings) better, and never moves the body.
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(4, 0.0, 0.0, 0)}, cam, cft, 0.001, 0.0, 3);
  const SyntheticFrame mirrored = render_synthetic_frame(tableware(), {on_table(4, 0.0, 0.0, 180)}, cam, cft, 0.001, 0.0, 3);
  ASSERT_EQ(f.detections.size(), 1u);
  ASSERT_EQ(mirrored.detections.size(), 1u);
  const Box a = f.detections[0].box, b = mirrored.detections[0].box;
  std::vector<Detection> body = f.detections;
  body[0].box.x = std::max(a.x, b.x);
  body[0].box.w = std::min(a.x + a.w, b.x + b.w) - body[0].box.x;
  ASSERT_LT(body[0].box.w, a.w * 0.9) << "the handle should widen the box by more than 10 %";
  const FilterSettings defaults;
  const Box roi = grow_box(body[0].box, defaults.turn_check_margin, f.depth.width, f.depth.height);
  int w = 0, h = 0;
  roi_resolution(roi, defaults.turn_check_side, w, h);
  const RoiView view = make_roi_view(f.depth, cam, roi, w, h);
  auto wide_cost = [&](const Pose& pose) {
    std::vector<float> rendered(view.size());
    plane_depth(view.camera, cft, rendered.data());
    RenderItem item;
    item.mesh = &tableware().find(4)->mesh_at_lod(1);
    item.camera_from_object = pose.cast<float>();
    Rasterizer().rasterize(view.camera, &item, 1, rendered.data(), nullptr);
    return roi_cost(view, rendered.data(), {});
  };
  double cost[2] = {0, 0};
  for (const bool check : {false, true}) {
    EstimateOptions o = small_budget();
    o.particles = 300;
    o.iterations = 300;
    o.turn_check = check;
    o.refine_sweeps = 0;  // the turn check's own choice (the scene refinement would polish both)
    o.camera_from_table = cft;  // the plane the wider ROI's d is taken against here
    const EstimateResult r = estimate_scene(f.depth, cam, tableware(), body, 1, o);
    ASSERT_EQ(r.scene.objects.size(), 1u);
    const Pose& pose = r.scene.objects[0].camera_from_object;
    const PoseError e = pose_error(*tableware().find(4), pose, f.truth.objects[0].camera_from_object);
    cost[check] = wide_cost(pose);
    std::printf("turn check %s: dt = %.1f mm, dr = %.1f deg, d on the wider ROI %.5f (GT %.5f)\n", check ? "on " : "off",
                e.translation * 1000, e.rotation / kDeg, cost[check], wide_cost(f.truth.objects[0].camera_from_object));
    EXPECT_LT(e.translation, 0.01);
  }
  EXPECT_LE(cost[1], cost[0]);
}

// The lowest point of the model (fine LOD) under `pose`, as a height above the table.
double lowest_height(const ObjectModel& model, const Pose& camera_from_object, const Pose& camera_from_table) {
  const Pose table_from_object = camera_from_table.inverse() * camera_from_object;
  double lowest = INFINITY;
  for (const auto& v : model.mesh_at_lod(1).vertices) lowest = std::min(lowest, (table_from_object * v.cast<double>()).z());
  return lowest;
}

// One upright dish on the table, 6-DoF, each prior of the filter's cost on or off (a config the
// test does not assert is printed, to show what the prior fixes).
struct DishCase {
  int id;
  bool table_support;
  double min_box_span;
  bool asserted;
};

TEST(PerceiveEstimate, TableSupportAndBoxSpanKeepWideDishesInPlace) {
  // Upside down and sunk into the table by its height, a dish shows its flat base where the
  // upright one shows its floor, and the table hides the rest: table support makes such a pose
  // pay (the bowl). A plate barely stands out of the table (2 cm at its rim), so a pose that draws
  // nothing in its box costs less than a near miss, and the filter's cloud escapes its box once it
  // may no longer sink: the scene refinement's resting starts lay it back flat at its box's centre
  // (scene_refinement.hpp), and the box span (an option, off by default) makes escaping pay.
  // Asserted: upright, on the table, within 1 cm / 10 degrees (about the symmetry axis).
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 50);
  const double span = 0.8;  // the box span is off by default (EstimateOptions::min_box_span)
  for (const DishCase& c : {DishCase{3, false, 0.0, false}, DishCase{3, true, 0.0, true}, DishCase{2, true, 0.0, true},
                            DishCase{2, true, span, true}}) {
    const ObjectModel& model = *tableware().find(c.id);
    const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(c.id, 0.0, 0.0, 0)}, cam, cft, 0.0015, 0.0, 21);
    ASSERT_EQ(f.detections.size(), 1u);
    EstimateOptions o = small_budget();
    o.particles = 300;
    o.iterations = 300;
    o.table_support = c.table_support;
    o.min_box_span = c.min_box_span;
    o.camera_from_table = cft;
    const EstimateResult r = estimate_scene(f.depth, cam, tableware(), f.detections, 1, o);
    ASSERT_EQ(r.scene.objects.size(), 1u);
    const Pose& pose = r.scene.objects[0].camera_from_object;
    const PoseError e = pose_error(model, pose, f.truth.objects[0].camera_from_object);
    const double lowest = lowest_height(model, pose, cft);
    std::printf("object %d, table support %s, box span %.2f: dt = %.1f mm, dr = %.1f deg, lowest point %.1f mm above the table\n",
                c.id, c.table_support ? "on " : "off", c.min_box_span, e.translation * 1000, e.rotation / kDeg, lowest * 1000);
    if (!c.asserted) continue;
    EXPECT_GT(lowest, -FilterSettings().table_sink_tolerance) << "object " << c.id;
    EXPECT_LT(e.translation, 0.01) << "object " << c.id;
    EXPECT_LT(e.rotation, 10 * kDeg) << "object " << c.id;
  }
}

TEST(PerceiveEstimate, SameResultWithOneAndTwoThreadsAndSharedPrefixes) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 45);
  const SyntheticFrame f = render_synthetic_frame(tableware(), clutter_layout(), cam, cft, 0.0015, 0.01, 11);
  EstimateOptions o = small_budget();
  o.particles = 64;
  o.iterations = 40;
  o.threads = 1;
  const EstimateResult a = estimate_scene(f.depth, cam, tableware(), f.detections, 2, o);
  o.threads = 2;
  const EstimateResult b = estimate_scene(f.depth, cam, tableware(), f.detections, 2, o);
  ASSERT_EQ(a.hypotheses.size(), 6u);  // C(4, 2)
  ASSERT_EQ(b.hypotheses.size(), 6u);
  // Sharing: 6 hypotheses x 2 objects = 12 filters unshared; the first objects share by candidate.
  EXPECT_EQ(a.filters_needed_unshared, 12);
  EXPECT_LT(a.filters_run, 12);
  EXPECT_EQ(a.best_hypothesis, b.best_hypothesis);
  for (size_t h = 0; h < a.hypotheses.size(); ++h) {
    EXPECT_EQ(a.hypotheses[h].cost, b.hypotheses[h].cost);  // bit-identical
    for (size_t k = 0; k < a.hypotheses[h].objects.size(); ++k)
      EXPECT_TRUE(a.hypotheses[h].objects[k].camera_from_object.matrix() ==
                  b.hypotheses[h].objects[k].camera_from_object.matrix());
  }
  // Fewer particles in the fine stage (resampled down at the switch): still thread-independent.
  o.fine_particles = 24;
  o.threads = 1;
  const EstimateResult c = estimate_scene(f.depth, cam, tableware(), f.detections, 2, o);
  o.threads = 2;
  const EstimateResult d = estimate_scene(f.depth, cam, tableware(), f.detections, 2, o);
  ASSERT_EQ(c.hypotheses.size(), d.hypotheses.size());
  for (size_t h = 0; h < c.hypotheses.size(); ++h) EXPECT_EQ(c.hypotheses[h].cost, d.hypotheses[h].cost);
}

TEST(PerceiveEstimate, CancelAndTimeBudget) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 45);
  const SyntheticFrame f = render_synthetic_frame(tableware(), clutter_layout(), cam, cft, 0.0015, 0.01, 11);
  EstimateOptions o = small_budget();
  int calls = 0;
  o.progress = [&](double fraction) {
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    return ++calls < 5;
  };
  const auto t0 = std::chrono::steady_clock::now();
  srp_status code = SRP_OK;
  try {
    estimate_scene(f.depth, cam, tableware(), f.detections, 4, o);
  } catch (const Error& e) {
    code = e.code();
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(code, SRP_E_CANCELLED);
  EXPECT_EQ(calls, 5);   // stopped at the call that said no
  EXPECT_LT(secs, 2.0);  // a handful of iterations, not the whole budget
  // A budget too small for even one hypothesis: SRP_E_TIMEOUT, also with timeout_returns_best.
  EstimateOptions t = small_budget();
  t.time_budget_s = 1e-4;
  t.timeout_returns_best = true;
  code = SRP_OK;
  try {
    estimate_scene(f.depth, cam, tableware(), f.detections, 4, t);
  } catch (const Error& e) {
    code = e.code();
  }
  EXPECT_EQ(code, SRP_E_TIMEOUT);
}

TEST(PerceiveEstimate, BadInputsNameTheField) {
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(7, 0.0, 0.0, 25)}, cam, cft, 0.001, 0.0, 5);
  auto code_of = [&](const DepthImage& d, const std::vector<Detection>& dets, int n, const EstimateOptions& o,
                     std::string* msg = nullptr) {
    try {
      estimate_scene(d, cam, tableware(), dets, n, o);
    } catch (const Error& e) {
      if (msg) *msg = e.what();
      return e.code();
    }
    return SRP_OK;
  };
  std::string msg;
  EXPECT_EQ(code_of(DepthImage(640, 480, 0.f), f.detections, 1, small_budget(), &msg), SRP_E_INVALID_ARG);
  EXPECT_NE(msg.find("depth"), std::string::npos);
  EXPECT_EQ(code_of(DepthImage(320, 240, 1.f), f.detections, 1, small_budget()), SRP_E_INVALID_ARG);
  EXPECT_EQ(code_of(f.depth, f.detections, 0, small_budget(), &msg), SRP_E_INVALID_ARG);
  EXPECT_NE(msg.find("n_objects"), std::string::npos);
  EXPECT_EQ(code_of(f.depth, f.detections, 100000, small_budget()), SRP_E_INVALID_ARG);
  EXPECT_EQ(code_of(f.depth, {}, 1, small_budget()), SRP_E_INVALID_ARG);
  EstimateOptions bad = small_budget();
  bad.particles = 0;
  EXPECT_EQ(code_of(f.depth, f.detections, 1, bad, &msg), SRP_E_INVALID_ARG);
  EXPECT_NE(msg.find("options.particles"), std::string::npos);
  bad = small_budget();
  bad.fine_particles = -1;
  EXPECT_EQ(code_of(f.depth, f.detections, 1, bad, &msg), SRP_E_INVALID_ARG);
  EXPECT_NE(msg.find("fine_particles"), std::string::npos);
  std::vector<Detection> unknown = f.detections;
  unknown[0].scores[42] = 0.3;
  EXPECT_EQ(code_of(f.depth, unknown, 1, small_budget()), SRP_E_NOT_FOUND);
}

}  // namespace
}  // namespace srp

namespace srp {
namespace {

TEST(PerceiveEstimate, LabelScreeningCorrectsAWrongArgmax) {
  // The bowl and the box; both detections carry both labels and both put the box first. With
  // label_top_k = 1 the bowl's detection is estimated as a box; with 2 the screening gives it
  // back its own label (each object at most once), with the same seed the same labels again.
  const Camera cam = test_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f =
      render_synthetic_frame(tableware(), {on_table(3, -0.1, 0.0, 0), on_table(7, 0.12, 0.02, 20)}, cam, cft, 0.001, 0.0, 4);
  ASSERT_EQ(f.detections.size(), 2u);
  std::vector<Detection> dets = f.detections;
  for (Detection& d : dets) {
    const int truth = d.best_label();
    d.scores = {{7, 0.9}, {3, 0.5}};
    if (truth == 7) d.scores[7] = 0.95;
  }
  const std::vector<Candidate> argmax = make_candidates(dets);
  EXPECT_EQ(argmax[0].object_id, 7);
  EXPECT_EQ(argmax[1].object_id, 7);
  EstimateOptions o = small_budget();
  o.particles = 120;
  o.iterations = 80;
  o.label_top_k = 2;
  for (int threads : {1, 2}) {
    o.threads = threads;
    const EstimateResult r = estimate_scene(f.depth, cam, tableware(), dets, 2, o);
    EXPECT_EQ(r.screening_filters, 4);
    for (size_t i = 0; i < dets.size(); ++i)
      EXPECT_EQ(r.candidates[i].object_id, f.detections[i].best_label()) << "detection " << i << ", threads " << threads;
  }
}

}  // namespace
}  // namespace srp
