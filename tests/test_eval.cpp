// Pose metrics against hand-computed cases, VSD on synthetic depth, and srp eval's evaluate() on
// a generated one-scene dataset: perfect results score 1, shifted ones score what the shift
// implies, and bad results files are errors naming the file, line and field.
#include "core/error.hpp"
#include "eval/evaluate.hpp"
#include "eval/pose_error.hpp"
#include "eval/vsd.hpp"
#include "io/bop.hpp"
#include "model/tableware.hpp"
#include "sim/benchmark_sets.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace srp {
namespace {

const double kDeg = M_PI / 180;

Pose pose(const Eigen::Vector3d& axis, double angle, const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

TEST(EvalPoseError, ContinuousSymmetryIgnoresRotationAboutTheAxis) {
  const Catalog c = make_tableware();
  const ObjectModel& can = *c.find(6);
  ASSERT_EQ(can.symmetry, Symmetry::Continuous);
  const Pose gt = pose({1, 2, 3}, 0.7, {0.1, -0.05, 1.2});
  const Pose est = gt * pose({0, 0, 1}, 73 * kDeg, {0, 0, 0});
  const auto e = eval::rt_error(can, est, gt);
  EXPECT_NEAR(e.rotation, 0.0, 1e-6);
  EXPECT_NEAR(e.translation, 0.0, 1e-9);
  // MSSD over the discretised axis: within BOP's 1 %-of-diameter step.
  const auto pts = eval::model_points(can);
  EXPECT_LT(eval::mssd(pts, eval::symmetry_transforms(can), est, gt), 0.01 * can.diameter);
  // A tilt of the axis is not ignored: 20 degrees about x.
  const Pose tilted = gt * pose({1, 0, 0}, 20 * kDeg, {0, 0, 0});
  EXPECT_NEAR(eval::rt_error(can, tilted, gt).rotation, 20 * kDeg, 1e-6);
}

TEST(EvalPoseError, DiscreteFlipScoresZero) {
  // An eggbox-like object: a cube with a 180-degree flip about x as its symmetry.
  ObjectModel egg;
  egg.id = 1;
  egg.mesh = test::make_cube(0.1f);
  egg.symmetry = Symmetry::Discrete;
  egg.symmetries.push_back(pose({1, 0, 0}, M_PI, {0, 0, 0}));
  egg.diameter = 0.1 * std::sqrt(3.0);
  const Pose gt = pose({0, 1, 1}, 0.4, {0, 0, 1});
  const Pose flipped = gt * pose({1, 0, 0}, M_PI, {0, 0, 0});
  const auto e = eval::rt_error(egg, flipped, gt);
  EXPECT_NEAR(e.rotation, 0.0, 1e-6);
  const auto pts = eval::model_points(egg);
  EXPECT_NEAR(eval::mssd(pts, eval::symmetry_transforms(egg), flipped, gt), 0.0, 1e-9);
  // Without the symmetry the same flip is 180 degrees and the MSSD the cube's diagonal in y-z.
  ObjectModel plain = egg;
  plain.symmetries.clear();
  plain.symmetry = Symmetry::None;
  EXPECT_NEAR(eval::rt_error(plain, flipped, gt).rotation, M_PI, 1e-6);
  EXPECT_NEAR(eval::mssd(pts, eval::symmetry_transforms(plain), flipped, gt), 0.1 * std::sqrt(2.0), 1e-6);
  // The box of the tableware set: 180 degrees about its vertical axis is one of its symmetries.
  const Catalog c = make_tableware();
  const ObjectModel& box = *c.find(7);
  EXPECT_NEAR(eval::rt_error(box, gt * box.symmetries[2], gt).rotation, 0.0, 1e-6);
}

TEST(EvalPoseError, AsymmetricRotationAndTranslationAreExact) {
  const Catalog c = make_tableware();
  const ObjectModel& mug = *c.find(4);
  const Pose gt = pose({0, 0, 1}, 0.2, {0, 0, 1});
  const Pose est = pose({0, 0, 1}, 0.2 + 30 * kDeg, {0.03, 0.04, 1});
  const auto e = eval::rt_error(mug, est, gt);
  EXPECT_NEAR(e.rotation, 30 * kDeg, 1e-9);
  EXPECT_NEAR(e.translation, 0.05, 1e-12);
  // Pure translation: MSSD is the shift; MSPD at 1 m with f = 500 is f·shift px for a lateral shift.
  Camera cam;
  cam.fx = cam.fy = 500, cam.cx = 320, cam.cy = 240, cam.width = 640, cam.height = 480;
  const Pose shifted = gt * pose({0, 0, 1}, 0, {0.01, 0, 0});
  const auto pts = eval::model_points(mug);
  const auto sym = eval::symmetry_transforms(mug);
  EXPECT_NEAR(eval::mssd(pts, sym, shifted, gt), 0.01, 1e-9);
  const double m = eval::mspd(pts, sym, shifted, gt, cam);
  EXPECT_GT(m, 500 * 0.01 / 1.1);  // nearest points at ~0.9 m, farthest ~1.1 m
  EXPECT_LT(m, 500 * 0.01 / 0.85);
}

TEST(EvalVsd, HandCases) {
  Camera cam;
  cam.fx = cam.fy = 100, cam.cx = 9.5, cam.cy = 9.5, cam.width = 20, cam.height = 20;
  DepthImage test(20, 20, 1.0f), gt(20, 20, 0.0f), est(20, 20, 0.0f);
  for (int y = 5; y < 15; ++y)
    for (int x = 5; x < 15; ++x) gt.at(x, y) = 1.0f;
  // Identical: no error at any tau.
  for (double e : eval::vsd(test, gt, gt, cam, 0.015, {0.01, 0.05})) EXPECT_NEAR(e, 0.0, 1e-12);
  // The estimate covers the left half only: union 100 px, agreement on 50 -> 0.5.
  for (int y = 5; y < 15; ++y)
    for (int x = 5; x < 10; ++x) est.at(x, y) = 1.0f;
  for (double e : eval::vsd(test, est, gt, cam, 0.015, {0.01})) EXPECT_NEAR(e, 0.5, 1e-12);
  // Same footprint 3 cm too far: hidden behind the test surface (beyond delta) except where the
  // GT is visible (the estimate counts as visible there), so the union is the GT's 100 px and
  // the 3 cm discrepancy fails tau = 2 cm but passes tau = 5 cm (within along the ray).
  DepthImage far = gt;
  for (auto& v : far.pixels)
    if (v > 0) v += 0.03f;
  const auto errs = eval::vsd(test, far, gt, cam, 0.015, {0.02, 0.05});
  EXPECT_NEAR(errs[0], 1.0, 1e-12);
  EXPECT_NEAR(errs[1], 0.0, 1e-12);
}

class EvalDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::scratch_dir("eval_dataset");
    sim::write_dataset(make_tableware(), sim::with_scene_count(sim::benchmark_set("household-3dof"), 1), 3, dir_);
  }
  static std::string write_csv(const std::string& name, const std::vector<BopResult>& rows) {
    const std::string path = dir_ + "/" + name;
    write_results_csv(rows, path);
    return path;
  }
  static std::vector<BopResult> gt_results(const Eigen::Vector3d& shift) {
    std::vector<BopResult> rows;
    for (const auto& [im, list] : read_scene_gt(dir_ + "/test/000000/scene_gt.json"))
      for (const auto& g : list) {
        BopResult r;
        r.scene_id = 0, r.im_id = im, r.obj_id = g.obj_id, r.score = 0.9, r.time = 1.5;
        r.camera_from_model = g.camera_from_model;
        r.camera_from_model.translation() += shift;
        rows.push_back(r);
      }
    return rows;
  }
  static std::string dir_;
};
std::string EvalDataset::dir_;

TEST_F(EvalDataset, PerfectResultsScoreOne) {
  const auto report = eval::evaluate(dir_, write_csv("perfect.csv", gt_results({0, 0, 0})));
  ASSERT_GT(report.targets, 0);
  EXPECT_EQ(report.matched, report.targets);
  for (const auto& row : report.grid)
    for (double v : row) EXPECT_NEAR(v, 1.0, 1e-12);
  EXPECT_NEAR(report.ar_mssd, 1.0, 1e-9);
  EXPECT_NEAR(report.ar_mspd, 1.0, 1e-9);
  EXPECT_NEAR(report.ar_vsd, 1.0, 1e-9);
  EXPECT_NEAR(report.time_per_image_median, 1.5, 1e-12);
}

TEST_F(EvalDataset, ShiftedResultsFailTheTightCellsOnly) {
  // 15 mm sideways: fails dt = 1 cm, passes dt >= 2 cm at any angle.
  const auto report = eval::evaluate(dir_, write_csv("shifted.csv", gt_results({0.015, 0, 0})));
  for (size_t b = 0; b < report.grid_dtheta_deg.size(); ++b) {
    EXPECT_NEAR(report.grid[0][b], 0.0, 1e-12);
    EXPECT_NEAR(report.grid[1][b], 1.0, 1e-12);
  }
  EXPECT_LT(report.ar_mssd, 0.95);
  EXPECT_GT(report.ar_mssd, 0.3);
  // Missing estimates: no result rows at all gives zero recall.
  const auto none = eval::evaluate(dir_, write_csv("none.csv", {}));
  EXPECT_EQ(none.matched, 0);
  EXPECT_NEAR(none.ar, 0.0, 1e-12);
}

TEST_F(EvalDataset, SymmetrySourcesDecideWhatAFlipScores) {
  // Every estimate turned end over end (half a turn about its x axis through its box centre). Of
  // the objects here (mug, plate, cup, can) only the closed can keeps its shape that way: its
  // mesh says so, its annotation (continuous about z) does not.
  const Catalog tw = make_tableware();
  auto rows = gt_results({0, 0, 0});
  std::map<int, Pose> flip;
  for (const ObjectModel& o : tw.objects) {
    Pose f = pose({1, 0, 0}, M_PI, {0, 0, 0});
    f.translation() = o.bbox.center() - f.linear() * o.bbox.center();
    flip[o.id] = f;
  }
  for (auto& r : rows) r.camera_from_model = r.camera_from_model * flip[r.obj_id];
  const std::string csv = write_csv("flipped.csv", rows);
  auto worst = [](const eval::EvalReport& rep, int obj, double eval::InstanceEval::*field) {
    double w = -1;
    for (const auto& e : rep.instances)
      if (e.obj_id == obj) w = std::max(w, e.*field);
    return w;
  };
  const auto annotated = eval::evaluate(dir_, csv);
  EXPECT_EQ(annotated.symmetries, "annotated");
  ASSERT_GT(worst(annotated, 6, &eval::InstanceEval::re_deg), 179.0);
  EXPECT_GT(worst(annotated, 4, &eval::InstanceEval::re_deg), 179.0);

  eval::EvalOptions geometric;
  geometric.symmetries = eval::EvalOptions::Symmetries::Geometric;
  const auto found = eval::evaluate(dir_, csv, geometric);
  EXPECT_EQ(found.symmetries, "geometric (5.0 mm)");
  EXPECT_EQ(found.object_symmetry.at(6), "continuous + discrete (1)");
  EXPECT_LT(worst(found, 6, &eval::InstanceEval::re_deg), 1e-3);
  EXPECT_LT(worst(found, 6, &eval::InstanceEval::te), 1e-5);
  EXPECT_GT(worst(found, 4, &eval::InstanceEval::re_deg), 179.0);  // the mug's handle
  EXPECT_GT(found.ar_mssd, annotated.ar_mssd);

  // A file naming the mug's flip as a symmetry: the mug scores as exact, the rest as annotated.
  const Eigen::Matrix4d m = flip[4].matrix();
  std::ofstream(dir_ + "/mug_flip.json") << "{\"4\": {\"symmetries_discrete\": [[" << m(0, 0) << "," << m(0, 1) << "," << m(0, 2)
                                         << "," << m(0, 3) * 1000 << "," << m(1, 0) << "," << m(1, 1) << "," << m(1, 2) << ","
                                         << m(1, 3) * 1000 << "," << m(2, 0) << "," << m(2, 1) << "," << m(2, 2) << ","
                                         << m(2, 3) * 1000 << ",0,0,0,1]]}}";
  eval::EvalOptions file;
  file.symmetries = eval::EvalOptions::Symmetries::File;
  file.symmetry_file = dir_ + "/mug_flip.json";
  const auto from_file = eval::evaluate(dir_, csv, file);
  EXPECT_LT(worst(from_file, 4, &eval::InstanceEval::re_deg), 1e-3);
  EXPECT_LT(worst(from_file, 4, &eval::InstanceEval::te), 1e-5);
  EXPECT_GT(worst(from_file, 6, &eval::InstanceEval::re_deg), 179.0);
  file.symmetry_file = dir_ + "/no_such_file.json";
  test::expect_error([&] { eval::evaluate(dir_, csv, file); }, SRP_E_NOT_FOUND, "no_such_file.json");
}

TEST_F(EvalDataset, BadResultsAndDatasetsNameFileLineAndField) {
  auto rows = gt_results({0, 0, 0});
  rows[0].obj_id = 99;
  const std::string unknown = write_csv("unknown.csv", rows);
  try {
    eval::evaluate(dir_, unknown);
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown.csv:2: obj_id: 99"), std::string::npos) << m;
  }
  rows = gt_results({0, 0, 0});
  rows.back().scene_id = 7;
  try {
    eval::evaluate(dir_, write_csv("scene.csv", rows));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":" + std::to_string(rows.size() + 1) + ": scene_id"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(dir_ + "/malformed.csv");
    out << "scene_id,im_id,obj_id,score,R,t,time\n0,0,1,0.5,1 0 0 0 1 0 0 0 1,0 0 1000,x\n";
  }
  try {
    eval::evaluate(dir_, dir_ + "/malformed.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_FORMAT);
    EXPECT_NE(std::string(e.what()).find("malformed.csv:2"), std::string::npos) << e.what();
  }
  // A dataset folder missing a file.
  const std::string broken = test::scratch_dir("eval_broken");
  std::filesystem::copy(dir_, broken, std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(broken + "/test/000000/scene_gt_info.json");
  try {
    eval::evaluate(broken, unknown);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scene_gt_info.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(eval::evaluate(dir_ + "/nope", unknown), Error);
}

}  // namespace
}  // namespace srp
