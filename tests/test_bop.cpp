// BOP scene files and results CSV: round trips, the real YCB-V dev scene, malformed inputs.
#include "io/bop.hpp"

#include "core/error.hpp"
#include "io/image_io.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

using namespace srp;

namespace {

using test::expect_error;

Pose random_pose(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  Pose p = Pose::Identity();
  p.linear() = q.toRotationMatrix();
  p.translation() = Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng));
  return p;
}

// Within 1e-9 relative (of the larger magnitude, floored at 1 for rotation entries near 0).
void expect_pose_near(const Pose& a, const Pose& b) {
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 4; ++k) {
      const double x = a.matrix()(i, k), y = b.matrix()(i, k);
      EXPECT_LE(std::abs(x - y), 1e-9 * std::max({1.0, std::abs(x), std::abs(y)})) << i << "," << k;
    }
}

void expect_rotation(const Pose& p, double tol) {
  const Eigen::Matrix3d r = p.linear();
  EXPECT_LE((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), tol);
  EXPECT_NEAR(r.determinant(), 1.0, tol);
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

std::string ycbv_scene() {
  const std::string d = test::shared_data_dir();
  return d.empty() ? d : d + "/ycbv-dev/test/000000";
}

}  // namespace

TEST(Bop, SceneCameraRoundTrip) {
  const std::string dir = test::scratch_dir("bop_camera");
  std::mt19937 rng(7);
  std::map<int, BopCamera> cams;
  for (int id : {0, 2, 10, 1234}) {
    BopCamera c;
    c.camera = {1066.778 + id, 1067.487, 312.9869, 241.3109 + 1.0 / 3.0, id == 2 ? 0 : 640, id == 2 ? 0 : 480};
    c.depth_scale = id == 10 ? 1.0 : 0.1;
    if (id != 0) c.camera_from_world = random_pose(rng);
    cams[id] = c;
  }
  write_scene_camera(cams, dir + "/scene_camera.json");
  const auto back = read_scene_camera(dir + "/scene_camera.json");
  ASSERT_EQ(back.size(), cams.size());
  for (const auto& [id, c] : cams) {
    const BopCamera& r = back.at(id);
    EXPECT_EQ(r.camera.fx, c.camera.fx);
    EXPECT_EQ(r.camera.fy, c.camera.fy);
    EXPECT_EQ(r.camera.cx, c.camera.cx);
    EXPECT_EQ(r.camera.cy, c.camera.cy);
    EXPECT_EQ(r.camera.width, c.camera.width);
    EXPECT_EQ(r.camera.height, c.camera.height);
    EXPECT_EQ(r.depth_scale, c.depth_scale);
    ASSERT_EQ(r.camera_from_world.has_value(), c.camera_from_world.has_value());
    if (c.camera_from_world) expect_pose_near(*r.camera_from_world, *c.camera_from_world);
  }
  // Image ids in numeric order ("2" before "10"), and deterministic bytes. (Re-writing what was
  // read back may differ in a rotation's last bit: reading re-orthonormalises it.)
  const std::string text = slurp(dir + "/scene_camera.json");
  EXPECT_LT(text.find("\"2\""), text.find("\"10\""));
  EXPECT_LT(text.find("\"10\""), text.find("\"1234\""));
  write_scene_camera(cams, dir + "/again.json");
  EXPECT_EQ(slurp(dir + "/again.json"), text);
}

TEST(Bop, SceneGtRoundTrip) {
  const std::string dir = test::scratch_dir("bop_gt");
  std::mt19937 rng(11);
  std::map<int, std::vector<BopGt>> gt;
  for (int id = 1; id <= 12; ++id)
    for (int k = 0; k < id % 4; ++k) gt[id].push_back({id * 10 + k, random_pose(rng)});
  gt[99] = {};  // an image without objects
  write_scene_gt(gt, dir + "/scene_gt.json");
  const auto back = read_scene_gt(dir + "/scene_gt.json");
  ASSERT_EQ(back.size(), gt.size());
  for (const auto& [id, list] : gt) {
    ASSERT_EQ(back.at(id).size(), list.size()) << "image " << id;
    for (size_t k = 0; k < list.size(); ++k) {
      EXPECT_EQ(back.at(id)[k].obj_id, list[k].obj_id);
      expect_pose_near(back.at(id)[k].camera_from_model, list[k].camera_from_model);
    }
  }
  write_scene_gt(gt, dir + "/again.json");
  EXPECT_EQ(slurp(dir + "/again.json"), slurp(dir + "/scene_gt.json"));

  // Millimetres on disk.
  std::map<int, std::vector<BopGt>> one;
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(0.25, 0, 1.5);
  one[3] = {{7, p}};
  write_scene_gt(one, dir + "/mm.json");
  EXPECT_NE(slurp(dir + "/mm.json").find("[250.0,0.0,1500.0]"), std::string::npos) << slurp(dir + "/mm.json");
}

TEST(Bop, SceneGtInfoRoundTripAndOptionalFields) {
  const std::string dir = test::scratch_dir("bop_gt_info");
  std::map<int, std::vector<BopGtInfo>> info;
  BopGtInfo a;
  a.bbox_obj = {10, 20, 30, 40};
  a.bbox_visib = {12, 22, 25, 35};
  a.px_count_all = 1200;
  a.px_count_valid = 1100;
  a.px_count_visib = 900;
  a.visib_fract = 0.75;
  BopGtInfo b;  // defaults: an invisible object
  info[1] = {a, b};
  info[5] = {a};
  write_scene_gt_info(info, dir + "/scene_gt_info.json");
  const auto back = read_scene_gt_info(dir + "/scene_gt_info.json");
  ASSERT_EQ(back.size(), 2u);
  ASSERT_EQ(back.at(1).size(), 2u);
  const BopGtInfo& r = back.at(1)[0];
  EXPECT_EQ(r.bbox_obj, a.bbox_obj);
  EXPECT_EQ(r.bbox_visib, a.bbox_visib);
  EXPECT_EQ(r.px_count_all, 1200);
  EXPECT_EQ(r.px_count_valid, 1100);
  EXPECT_EQ(r.px_count_visib, 900);
  EXPECT_EQ(r.visib_fract, 0.75);
  EXPECT_EQ(back.at(1)[1].bbox_obj, b.bbox_obj);
  EXPECT_EQ(back.at(1)[1].visib_fract, 0.0);
  write_scene_gt_info(back, dir + "/again.json");
  EXPECT_EQ(slurp(dir + "/again.json"), slurp(dir + "/scene_gt_info.json"));

  // Missing fields keep their defaults; visib_fract is derived from the counts when it can be.
  write_file(dir + "/partial.json", R"({"4": [{"bbox_visib": [1, 2, 3, 4], "px_count_visib": 50},
                                             {"px_count_all": 200, "px_count_visib": 50.0}]})");
  const auto part = read_scene_gt_info(dir + "/partial.json");
  const BopGtInfo& p0 = part.at(4)[0];
  EXPECT_EQ(p0.bbox_visib, (std::array<int, 4>{1, 2, 3, 4}));
  EXPECT_EQ(p0.bbox_obj, (std::array<int, 4>{-1, -1, -1, -1}));
  EXPECT_EQ(p0.px_count_visib, 50);
  EXPECT_EQ(p0.px_count_all, 0);
  EXPECT_EQ(p0.visib_fract, 0.0);
  EXPECT_DOUBLE_EQ(part.at(4)[1].visib_fract, 0.25);
}

TEST(Bop, ResultsCsvRoundTrip) {
  const std::string dir = test::scratch_dir("bop_csv");
  std::mt19937 rng(3);
  std::vector<BopResult> res;
  for (int i = 0; i < 25; ++i) {
    BopResult r;
    r.scene_id = 48 + i % 3;
    r.im_id = i * 7;
    r.obj_id = 1 + i % 21;
    r.score = 1.0 / (1 + i);
    r.camera_from_model = random_pose(rng);
    r.time = i % 5 == 0 ? -1 : 0.001 * i + 1e-7;
    res.push_back(r);
  }
  write_results_csv(res, dir + "/res.csv");
  const std::string text = slurp(dir + "/res.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "scene_id,im_id,obj_id,score,R,t,time");
  const auto back = read_results_csv(dir + "/res.csv");
  ASSERT_EQ(back.size(), res.size());
  for (size_t i = 0; i < res.size(); ++i) {
    EXPECT_EQ(back[i].scene_id, res[i].scene_id);
    EXPECT_EQ(back[i].im_id, res[i].im_id);
    EXPECT_EQ(back[i].obj_id, res[i].obj_id);
    EXPECT_EQ(back[i].score, res[i].score);
    EXPECT_EQ(back[i].time, res[i].time);
    expect_pose_near(back[i].camera_from_model, res[i].camera_from_model);
  }
  write_results_csv(res, dir + "/again.csv");
  EXPECT_EQ(slurp(dir + "/again.csv"), text);

  // A hand-written file in the BOP toolkit's style: CRLF, spaces, millimetres, rounded rotation.
  write_file(dir + "/toolkit.csv",
             "scene_id,im_id,obj_id,score,R,t,time\r\n"
             "48,1,2,0.9,1 0 0 0 1 0 0 0 1,10.5 -20 800,0.25\r\n"
             "\r\n"
             " 48 , 2 , 5 , 0.5 , 0.0 -1.0 0.0  1.0 0.0 0.0  0 0 1.0001 , 0 0 1000 , -1\r\n");
  const auto tk = read_results_csv(dir + "/toolkit.csv");
  ASSERT_EQ(tk.size(), 2u);
  EXPECT_EQ(tk[0].obj_id, 2);
  EXPECT_NEAR(tk[0].camera_from_model.translation().x(), 0.0105, 1e-15);
  EXPECT_NEAR(tk[0].camera_from_model.translation().z(), 0.8, 1e-15);
  EXPECT_EQ(tk[1].im_id, 2);
  EXPECT_EQ(tk[1].time, -1.0);
  expect_rotation(tk[1].camera_from_model, 1e-12);  // re-orthonormalised
  EXPECT_NEAR(tk[1].camera_from_model.linear()(1, 0), 1.0, 1e-12);
}

TEST(Bop, ResultsCsvErrorsNameLineAndField) {
  const std::string dir = test::scratch_dir("bop_csv_errors");
  const std::string header = "scene_id,im_id,obj_id,score,R,t,time\n";
  const std::string good = "1,1,1,0.5,1 0 0 0 1 0 0 0 1,0 0 500,0.1\n";

  write_file(dir + "/short_r.csv", header + good + "1,2,1,0.5,1 0 0 0 1 0 0 0,0 0 500,0.1\n");
  expect_error([&] { read_results_csv(dir + "/short_r.csv"); }, SRP_E_FORMAT,
               {"short_r.csv:3:11", "field R", "expected 9"});
  write_file(dir + "/bad_score.csv", header + "1,2,1,high,1 0 0 0 1 0 0 0 1,0 0 500,0.1\n");
  expect_error([&] { read_results_csv(dir + "/bad_score.csv"); }, SRP_E_FORMAT, {"bad_score.csv:2:7", "field score", "high"});
  write_file(dir + "/bad_t.csv", header + "1,2,1,0.5,1 0 0 0 1 0 0 0 1,0 0x 500,0.1\n");
  expect_error([&] { read_results_csv(dir + "/bad_t.csv"); }, SRP_E_FORMAT, {"bad_t.csv:2:", "field t", "0x"});
  write_file(dir + "/fields.csv", header + "1,2,1,0.5,1 0 0 0 1 0 0 0 1,0 0 500\n");
  expect_error([&] { read_results_csv(dir + "/fields.csv"); }, SRP_E_FORMAT, {"fields.csv:2:", "7 comma-separated"});
  write_file(dir + "/float_id.csv", header + "1,2.5,1,0.5,1 0 0 0 1 0 0 0 1,0 0 500,0.1\n");
  expect_error([&] { read_results_csv(dir + "/float_id.csv"); }, SRP_E_FORMAT, {"float_id.csv:2:3", "field im_id"});
  write_file(dir + "/nan.csv", header + "1,2,1,nan,1 0 0 0 1 0 0 0 1,0 0 500,0.1\n");
  expect_error([&] { read_results_csv(dir + "/nan.csv"); }, SRP_E_FORMAT, {"nan.csv:2:", "score", "not finite"});
  write_file(dir + "/noheader.csv", good);
  expect_error([&] { read_results_csv(dir + "/noheader.csv"); }, SRP_E_FORMAT, {"noheader.csv:1:", "header"});
  write_file(dir + "/empty.csv", "");
  expect_error([&] { read_results_csv(dir + "/empty.csv"); }, SRP_E_FORMAT, {"empty.csv", "header"});
  expect_error([&] { read_results_csv(dir + "/absent.csv"); }, SRP_E_NOT_FOUND, "absent.csv");

  BopResult r;
  r.score = std::nan("");
  expect_error([&] { write_results_csv({BopResult(), r}, dir + "/w.csv"); }, SRP_E_INVALID_ARG, "results[1].score");
  expect_error([&] { write_results_csv({}, dir + "/no/such/w.csv"); }, SRP_E_IO, "w.csv");
}

TEST(Bop, MalformedJsonNamesFileImageAndField) {
  const std::string dir = test::scratch_dir("bop_malformed");
  const std::string k9 = "[1066.778, 0, 312.9869, 0, 1067.487, 241.3109, 0, 0, 1]";

  write_file(dir + "/truncated_camera.json", R"({"1": {"cam_K": [1066.778, 0, 312.98)");
  expect_error([&] { read_scene_camera(dir + "/truncated_camera.json"); }, SRP_E_FORMAT,
               {"truncated_camera.json", "parse error", "line 1, column"});
  write_file(dir + "/k8.json", R"({"1": {"cam_K": )" + k9 + R"(}, "3": {"cam_K": [1, 0, 2, 0, 1, 2, 0, 0]}})");
  expect_error([&] { read_scene_camera(dir + "/k8.json"); }, SRP_E_FORMAT,
               {"k8.json: image 3", "cam_K", "expected 9 numbers, found 8"});
  write_file(dir + "/kstr.json", R"({"1": {"cam_K": [1, 0, 2, 0, "1", 2, 0, 0, 1]}})");
  expect_error([&] { read_scene_camera(dir + "/kstr.json"); }, SRP_E_FORMAT, {"kstr.json: image 1", "cam_K[4]"});
  write_file(dir + "/key.json", R"({"1a": {"cam_K": )" + k9 + "}}");
  expect_error([&] { read_scene_camera(dir + "/key.json"); }, SRP_E_FORMAT, {"key.json", "\"1a\"", "image id"});
  write_file(dir + "/scale.json", R"({"2": {"cam_K": )" + k9 + R"(, "depth_scale": "0.1"}})");
  expect_error([&] { read_scene_camera(dir + "/scale.json"); }, SRP_E_FORMAT, {"scale.json: image 2", "depth_scale"});
  write_file(dir + "/w2c.json", R"({"2": {"cam_K": )" + k9 + R"(, "cam_R_w2c": [1, 0, 0, 0, 1, 0, 0, 0, 1]}})");
  expect_error([&] { read_scene_camera(dir + "/w2c.json"); }, SRP_E_FORMAT, {"w2c.json: image 2", "cam_t_w2c"});
  write_file(dir + "/array.json", "[1, 2]");
  expect_error([&] { read_scene_camera(dir + "/array.json"); }, SRP_E_FORMAT, {"array.json", "keyed by image id"});

  const std::string r9 = "[1, 0, 0, 0, 1, 0, 0, 0, 1]";
  write_file(dir + "/gt_t.json", R"({"5": [{"obj_id": 1, "cam_R_m2c": )" + r9 + R"(, "cam_t_m2c": [0, 0, 500]},
                                           {"obj_id": 2, "cam_R_m2c": )" + r9 + R"(, "cam_t_m2c": "far"}]})");
  expect_error([&] { read_scene_gt(dir + "/gt_t.json"); }, SRP_E_FORMAT, {"gt_t.json: image 5[1]", "cam_t_m2c"});
  write_file(dir + "/gt_obj.json", R"({"5": [{"obj_id": 1.5, "cam_R_m2c": )" + r9 + R"(, "cam_t_m2c": [0, 0, 500]}]})");
  expect_error([&] { read_scene_gt(dir + "/gt_obj.json"); }, SRP_E_FORMAT, {"gt_obj.json: image 5[0]", "obj_id"});
  write_file(dir + "/gt_noR.json", R"({"5": [{"obj_id": 1, "cam_t_m2c": [0, 0, 500]}]})");
  expect_error([&] { read_scene_gt(dir + "/gt_noR.json"); }, SRP_E_FORMAT, {"gt_noR.json: image 5[0]", "cam_R_m2c"});
  write_file(dir + "/gt_inf.json", R"({"5": [{"obj_id": 1, "cam_R_m2c": )" + r9 + R"(, "cam_t_m2c": [0, 0, 1e999]}]})");
  expect_error([&] { read_scene_gt(dir + "/gt_inf.json"); }, SRP_E_FORMAT, "gt_inf.json");
  write_file(dir + "/gt_obj2.json", R"({"5": {"obj_id": 1}})");
  expect_error([&] { read_scene_gt(dir + "/gt_obj2.json"); }, SRP_E_FORMAT, {"gt_obj2.json: image 5", "array"});

  write_file(dir + "/info.json", R"({"7": [{"bbox_visib": [1, 2, 3], "px_count_visib": 5}]})");
  expect_error([&] { read_scene_gt_info(dir + "/info.json"); }, SRP_E_FORMAT,
               {"info.json: image 7[0]", "bbox_visib", "expected 4 integers, found 3"});
  write_file(dir + "/info2.json", R"({"7": [{"px_count_visib": "many"}]})");
  expect_error([&] { read_scene_gt_info(dir + "/info2.json"); }, SRP_E_FORMAT, {"info2.json: image 7[0]", "px_count_visib"});

  expect_error([&] { read_scene_camera(dir + "/absent_camera.json"); }, SRP_E_NOT_FOUND, "absent_camera.json");
  expect_error([&] { read_scene_gt(dir + "/absent_gt.json"); }, SRP_E_NOT_FOUND, "absent_gt.json");
  expect_error([&] { read_scene_gt_info(dir + "/absent_info.json"); }, SRP_E_NOT_FOUND, "absent_info.json");
  expect_error([&] { write_scene_gt({}, dir + "/no/such/gt.json"); }, SRP_E_IO, "gt.json");
}

TEST(Bop, ReadsYcbvDevScene) {
  const std::string scene = ycbv_scene();
  if (scene.empty()) GTEST_SKIP() << "shared data absent";

  const auto cams = read_scene_camera(scene + "/scene_camera.json");
  ASSERT_EQ(cams.size(), 20u);
  EXPECT_EQ(cams.begin()->first, 1);
  EXPECT_EQ(cams.rbegin()->first, 20);
  const BopCamera& c1 = cams.at(1);
  EXPECT_DOUBLE_EQ(c1.camera.fx, 1066.778);
  EXPECT_DOUBLE_EQ(c1.camera.fy, 1067.487);
  EXPECT_DOUBLE_EQ(c1.camera.cx, 312.9869);
  EXPECT_DOUBLE_EQ(c1.camera.cy, 241.3109);
  EXPECT_DOUBLE_EQ(c1.depth_scale, 0.1);
  EXPECT_FALSE(c1.camera_from_world.has_value());

  const auto gt = read_scene_gt(scene + "/scene_gt.json");
  ASSERT_EQ(gt.size(), 20u);
  ASSERT_EQ(gt.at(1).size(), 3u);
  EXPECT_EQ(gt.at(1)[0].obj_id, 8);
  EXPECT_EQ(gt.at(1)[1].obj_id, 14);
  EXPECT_EQ(gt.at(1)[2].obj_id, 21);
  // Frame 1's gelatin box: t = (-30.63, -8.03, 592.64) mm.
  EXPECT_NEAR(gt.at(1)[0].camera_from_model.translation().z(), 0.5926409962060181, 1e-12);
  EXPECT_NEAR(gt.at(1)[0].camera_from_model.linear()(0, 1), -0.6309259097300829, 1e-6);
  for (const auto& [id, list] : gt)
    for (const BopGt& g : list) {
      expect_rotation(g.camera_from_model, 1e-12);
      const double z = g.camera_from_model.translation().z();
      EXPECT_GT(z, 0.3) << "image " << id;
      EXPECT_LT(z, 2.5) << "image " << id;
      // The object's origin projects into the image.
      const Eigen::Vector2d uv = c1.camera.project(g.camera_from_model.translation());
      EXPECT_GT(uv.x(), 0);
      EXPECT_LT(uv.x(), 640);
      EXPECT_GT(uv.y(), 0);
      EXPECT_LT(uv.y(), 480);
    }

  const auto info = read_scene_gt_info(scene + "/scene_gt_info.json");
  ASSERT_EQ(info.at(1).size(), 3u);
  EXPECT_EQ(info.at(1)[0].bbox_visib, (std::array<int, 4>{186, 132, 139, 191}));
  EXPECT_EQ(info.at(1)[0].px_count_visib, 18265);
  EXPECT_EQ(info.at(1)[0].visib_fract, 0.0);  // absent in this data

  // The depth at each object's visible box centre is near the object's GT distance.
  const DepthImage depth = read_depth_png(scene + "/depth/000001.png", c1.depth_scale);
  for (size_t k = 0; k < 3; ++k) {
    const auto& b = info.at(1)[k].bbox_visib;
    const float z = depth.at(b[0] + b[2] / 2, b[1] + b[3] / 2);
    EXPECT_GT(z, 0.3f);
    EXPECT_LT(z, 2.5f);
    EXPECT_NEAR(z, gt.at(1)[k].camera_from_model.translation().z(), 0.15) << "object " << k;
  }

  // Round trip of the real files through our writers.
  const std::string dir = test::scratch_dir("bop_ycbv_roundtrip");
  write_scene_gt(gt, dir + "/scene_gt.json");
  const auto gt2 = read_scene_gt(dir + "/scene_gt.json");
  for (const auto& [id, list] : gt)
    for (size_t k = 0; k < list.size(); ++k) expect_pose_near(gt2.at(id)[k].camera_from_model, list[k].camera_from_model);
}
