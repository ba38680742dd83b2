// The scene refinement (perceive/scene_refinement.hpp): an object estimated before the one that
// occludes it, re-fitted with the occluder known, on synthetic frames with known poses.
#include "core/thread_pool.hpp"
#include "perceive/estimator.hpp"
#include "perceive/pose_moves.hpp"
#include "perceive/scene_refinement.hpp"
#include "perceive/synthetic_scene.hpp"

#include "support/perceive_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace srp {
namespace {

using test::kDeg;
using test::on_table;

const Catalog& tableware() { return test::tableware_catalog(); }

// The box (7) lying behind the cup (5), seen from a low camera: the cup hides the middle of the
// box's front. The box is listed first, so its detection is the more confident (0.9 against 0.85)
// and DIGEST estimates it first, with the cup not yet known; in 6-DoF the sequence then tilts the
// box onto the cup's pixels (44 mm / 63 degrees off with this budget and seed).
struct OccludedBox {
  Camera camera = test::vga_camera();
  Pose camera_from_table = camera_from_table_looking_down(0.75, 30);
  SyntheticFrame frame = render_synthetic_frame(tableware(), {on_table(7, 0.0, 0.05, 0), on_table(5, 0.0, -0.05, 30)}, camera,
                                                camera_from_table, 0.001, 0.0, 21);
};

// The candidates of a frame's detections and the hypothesis that estimates them in order.
std::vector<Candidate> candidates_of(const SyntheticFrame& f) { return make_candidates(f.detections); }

FilterSettings filter_settings_for(const Pose& camera_from_table) {
  FilterSettings fs;
  fs.camera_from_table = camera_from_table;
  fs.table_background = true;
  return fs;
}
FilterSettings filter_settings_for(const OccludedBox& s) { return filter_settings_for(s.camera_from_table); }

// The lone object of frame f refined from `start` with settings rs; its error against the truth.
PoseError refine_alone(const SyntheticFrame& f, const Camera& cam, const Pose& camera_from_table, const Pose& start,
                       const RefinementSettings& rs) {
  std::vector<SceneObject> objects = f.truth.objects;
  objects[0].camera_from_object = start;
  ThreadPool pool(2);
  std::vector<FilterScratch> scratch(size_t(pool.size()));
  refine_scene(f.depth, cam, tableware(), candidates_of(f), {0}, objects, filter_settings_for(camera_from_table), rs, pool, scratch,
               nullptr);
  return pose_error(*tableware().find(objects[0].object_id), objects[0].camera_from_object, f.truth.objects[0].camera_from_object);
}

// The compass steps: 3-DoF ones keep the object upright at its height, turns keep the pivot put.
TEST(SceneRefinement, CompassStepsStayInTheirDegreesOfFreedom) {
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  PoseMoves moves;
  moves.pivot = Eigen::Vector3d(0.01, 0.02, 0.05);
  const PoseParticle upright = to_particle(cft * Pose(Eigen::Translation3d(0.1, -0.05, 0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  auto pivot_at = [&](const PoseParticle& p) { return Eigen::Vector3d(p.t + p.q * moves.pivot); };
  for (const bool three_dof : {true, false}) {
    moves.three_dof = three_dof;
    moves.camera_from_table = cft;
    for (int i = 0; i < moves.step_count(); ++i)
      for (const double amount : {0.01, -0.2}) {
        const PoseParticle p = moves.step(upright, i, amount);
        const Pose table_from_object = cft.inverse() * to_pose(p);
        if (three_dof) {
          EXPECT_NEAR(table_from_object.linear().col(2).z(), 1.0, 1e-12) << "step " << i;
          EXPECT_NEAR(table_from_object.translation().z(), 0.0, 1e-12) << "step " << i;
        }
        const double moved = (pivot_at(p) - pivot_at(upright)).norm();
        if (moves.step_turns(i)) EXPECT_NEAR(moved, 0.0, 1e-12) << "step " << i;
        else EXPECT_NEAR(moved, std::fabs(amount), 1e-12) << "step " << i;
        const double turned = p.q.angularDistance(upright.q);
        EXPECT_NEAR(turned, moves.step_turns(i) ? std::fabs(amount) : 0.0, 1e-9) << "step " << i;
      }
  }
}

TEST(SceneRefinement, MovesAnOffsetObjectBackWithItsOccluderInTheBackground) {
  const OccludedBox s;
  ASSERT_EQ(s.frame.detections.size(), 2u);
  const std::vector<Candidate> cands = candidates_of(s.frame);
  const SceneObject& box_truth = s.frame.truth.objects[0];
  ASSERT_EQ(box_truth.object_id, 7);
  // The box 2 cm off along the table's x and turned 6 degrees; the cup where it is.
  std::vector<SceneObject> objects = s.frame.truth.objects;
  const Pose offset = Eigen::Translation3d(s.camera_from_table.linear() * Eigen::Vector3d(0.02, 0, 0)) *
                      Pose(Eigen::AngleAxisd(6 * kDeg, s.camera_from_table.linear().col(2)));
  objects[0].camera_from_object = Eigen::Translation3d(box_truth.camera_from_object.translation()) * offset *
                                  Eigen::Translation3d(-box_truth.camera_from_object.translation()) * box_truth.camera_from_object;
  const PoseError before = pose_error(*tableware().find(7), objects[0].camera_from_object, box_truth.camera_from_object);
  ThreadPool pool(2);
  std::vector<FilterScratch> scratch(size_t(pool.size()));
  const int improved = refine_scene(s.frame.depth, s.camera, tableware(), cands, {0, 1}, objects, filter_settings_for(s), {}, pool, scratch,
                                 nullptr);
  const PoseError after = pose_error(*tableware().find(7), objects[0].camera_from_object, box_truth.camera_from_object);
  const PoseError cup = pose_error(*tableware().find(5), objects[1].camera_from_object, s.frame.truth.objects[1].camera_from_object);
  std::printf("box: %.1f mm / %.1f deg before, %.1f mm / %.1f deg after (%d improved); cup %.1f mm\n", before.translation * 1000,
              before.rotation / kDeg, after.translation * 1000, after.rotation / kDeg, improved, cup.translation * 1000);
  EXPECT_GT(improved, 0);
  EXPECT_LT(after.translation, 0.005);
  EXPECT_LT(after.rotation, 2 * kDeg);
  EXPECT_LT(cup.translation, 0.005);
}

TEST(SceneRefinement, SameResultWithOneAndTwoThreads) {
  const OccludedBox s;
  const std::vector<Candidate> cands = candidates_of(s.frame);
  std::vector<SceneObject> start = s.frame.truth.objects;
  start[0].camera_from_object = Eigen::Translation3d(0.01, -0.01, 0.005) * start[0].camera_from_object;
  std::vector<SceneObject> result[2] = {start, start};
  for (int threads : {1, 2}) {
    ThreadPool pool(threads);
    std::vector<FilterScratch> scratch(size_t(pool.size()));
    refine_scene(s.frame.depth, s.camera, tableware(), cands, {0, 1}, result[threads - 1], filter_settings_for(s), {}, pool, scratch, nullptr);
  }
  for (size_t k = 0; k < start.size(); ++k)
    EXPECT_TRUE(result[0][k].camera_from_object.matrix() == result[1][k].camera_from_object.matrix()) << "object " << k;
}

TEST(SceneRefinement, OffMeansThePosesOfTheSequence) {
  const OccludedBox s;
  std::vector<SceneObject> objects = s.frame.truth.objects;
  const std::vector<SceneObject> given = objects;
  ThreadPool pool(1);
  std::vector<FilterScratch> scratch(1);
  RefinementSettings off;
  off.sweeps = 0;
  EXPECT_EQ(refine_scene(s.frame.depth, s.camera, tableware(), candidates_of(s.frame), {0, 1}, objects, filter_settings_for(s), off, pool,
                         scratch, nullptr),
            0);
  for (size_t k = 0; k < given.size(); ++k) EXPECT_TRUE(objects[k].camera_from_object.matrix() == given[k].camera_from_object.matrix());
}

// The tray (1) alone, its estimate tilted 35 degrees and 9 cm off: seen from above it is 5 mm of
// floor and thin walls over the table, so no local search from there lines its walls up. The
// resting starts (the tray on each face of its box, at the detection box's centre, in yaw steps)
// put it flat, and one of them is within the compass search's reach.
TEST(SceneRefinement, RestingStartsLayAFlatTrayBackOnTheTable) {
  const Camera cam = test::vga_camera();
  const Pose cft = camera_from_table_looking_down(0.9, 55);
  const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(1, 0.02, -0.03, 20)}, cam, cft, 0.001, 0.0, 21);
  ASSERT_EQ(f.detections.size(), 1u);
  const ObjectModel& tray = *tableware().find(1);
  const Pose& truth = f.truth.objects[0].camera_from_object;
  const Pose off = Eigen::Translation3d(cft.linear() * Eigen::Vector3d(0.09, 0.02, 0.01)) * Eigen::Translation3d(truth.translation()) *
                   Pose(Eigen::AngleAxisd(35 * kDeg, cft.linear().col(0))) * Eigen::Translation3d(-truth.translation()) * truth;
  PoseError error[2];
  for (const int kept : {0, 4}) {
    RefinementSettings rs;
    rs.resting_kept = kept;
    PoseError& e = error[kept ? 1 : 0];
    e = refine_alone(f, cam, cft, off, rs);
    std::printf("resting starts kept %d: tray %.1f mm / %.1f deg\n", kept, e.translation * 1000, e.rotation / kDeg);
  }
  const PoseError before = pose_error(tray, off, truth);
  std::printf("before: %.1f mm / %.1f deg\n", before.translation * 1000, before.rotation / kDeg);
  EXPECT_LT(error[1].translation, 0.005);
  EXPECT_LT(error[1].rotation, 2 * kDeg);
}

// The mug (4) alone in 6-DoF, its estimate upright but turned 130 degrees about its body, the
// handle hidden behind it: the 6-DoF yaw turns about the table normal start one search in the true
// yaw's narrow basin (the resting starts, which could land there too, are off in both arms).
TEST(SceneRefinement, SixDofYawTurnsFindTheMugsHandle) {
  const Camera cam = test::vga_camera();
  const Pose cft = camera_from_table_looking_down(0.8, 50);
  const SyntheticFrame f = render_synthetic_frame(tableware(), {on_table(4, 0.0, 0.0, 37)}, cam, cft, 0.001, 0.0, 21);
  ASSERT_EQ(f.detections.size(), 1u);
  const ObjectModel& mug = *tableware().find(4);
  const Pose& truth = f.truth.objects[0].camera_from_object;
  const Eigen::Vector3d body = truth * mug.mesh.surface_centroid();
  const Pose turned = Eigen::Translation3d(body) * Pose(Eigen::AngleAxisd(130 * kDeg, cft.linear().col(2))) *
                      Eigen::Translation3d(-body) * truth;
  PoseError error[2];
  for (const double ratio : {0.0, RefinementSettings().six_dof_yaw_ratio}) {
    RefinementSettings rs;
    rs.six_dof_yaw_ratio = ratio;
    rs.resting_kept = 0;
    PoseError& e = error[ratio > 0 ? 1 : 0];
    e = refine_alone(f, cam, cft, turned, rs);
    std::printf("6-DoF yaw turns %s: mug %.1f mm / %.1f deg\n", ratio > 0 ? "on " : "off", e.translation * 1000, e.rotation / kDeg);
  }
  EXPECT_LT(error[1].translation, 0.005);
  EXPECT_LT(error[1].rotation, 5 * kDeg);
}

// The whole estimator on the occluded box, 6-DoF: the refinement, with the cup known, must bring
// the box back to its pose and lower the scene's d.
TEST(SceneRefinement, EstimateRecoversTheBoxEstimatedBeforeItsOccluder) {
  const OccludedBox s;
  ASSERT_EQ(s.frame.detections.size(), 2u);
  PoseError error[2];
  double cost[2] = {0, 0};
  for (int sweeps : {0, 1}) {
    EstimateOptions o;
    o.particles = 250;
    o.iterations = 300;
    o.threads = 2;
    o.refine_sweeps = sweeps;
    o.camera_from_table = s.camera_from_table;
    const EstimateResult r = estimate_scene(s.frame.depth, s.camera, tableware(), s.frame.detections, 2, o);
    ASSERT_EQ(r.scene.objects.size(), 2u);
    ASSERT_EQ(r.scene.objects[0].object_id, 7);
    error[sweeps] = pose_error(*tableware().find(7), r.scene.objects[0].camera_from_object, s.frame.truth.objects[0].camera_from_object);
    cost[sweeps] = r.hypotheses[size_t(r.best_hypothesis)].cost;
    std::printf("refine_sweeps %d: box %.1f mm / %.1f deg, scene d %.5f\n", sweeps, error[sweeps].translation * 1000,
                error[sweeps].rotation / kDeg, cost[sweeps]);
  }
  EXPECT_LT(error[1].translation, 0.01);
  EXPECT_LT(error[1].rotation, 5 * kDeg);
  EXPECT_LT(cost[1], cost[0]);
}

}  // namespace
}  // namespace srp
