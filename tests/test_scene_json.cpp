// Scene JSON: write -> read round trips, the table frame, catalog paths, and the error messages.
#include "io/scene_json.hpp"

#include "core/error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

using namespace srp;
using nlohmann::json;

namespace {

using test::expect_error;

Pose make_pose(double ax, double ay, double az, double angle, double x, double y, double z) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d(ax, ay, az).normalized()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

void expect_pose_near(const Pose& a, const Pose& b, double tol) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tol) << a.matrix() << "\nvs\n" << b.matrix();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

Scene sample_scene() {
  Scene s;
  s.camera = {1066.778, 1067.487, 312.9869, 241.3109, 640, 480};
  s.camera_from_table = make_pose(1, 0.2, 0, 2.3, 0.01, -0.12, 0.9);
  s.objects.push_back({3, make_pose(0, 0, 1, 0.7, 0.1, 0.05, 0.8), 0.9});
  s.objects.push_back({14, make_pose(1, 1, 1, 3.1, -0.2, 0.03, 1.1), 1.0});
  s.objects.push_back({21, make_pose(0.3, -1, 0.2, 1e-3, 0.0, 0.0, 0.6), 0.123456789012345});
  return s;
}

}  // namespace

TEST(SceneJson, PoseRoundTripAndCanonicalQuaternion) {
  const Pose p = make_pose(0.1, 0.9, -0.3, 2.9, 0.5, -0.25, 1.75);
  const json j = pose_to_json(p);
  ASSERT_EQ(j["q"].size(), 4u);
  EXPECT_GE(j["q"][0].get<double>(), 0.0);  // w >= 0
  expect_pose_near(pose_from_json(j, "pose"), p, 1e-14);
  // Text round trip too (nlohmann prints shortest round-trip doubles).
  expect_pose_near(pose_from_json(json::parse(j.dump()), "pose"), p, 1e-14);

  // Non-unit quaternions are renormalised: [2, 0, 0, 0] is the identity.
  const Pose id = pose_from_json(json{{"p", {1, 2, 3}}, {"q", {2, 0, 0, 0}}}, "pose");
  expect_pose_near(id, Pose(Eigen::Translation3d(1, 2, 3)), 1e-15);
  // 90 degrees about z from an unnormalised quaternion.
  const Pose rz = pose_from_json(json{{"p", {0, 0, 0}}, {"q", {3, 0, 0, 3}}}, "pose");
  EXPECT_NEAR(rz.linear()(1, 0), 1.0, 1e-15);

  expect_error([] { pose_from_json(json{{"p", {0, 0, 0}}, {"q", {0, 0, 0, 1e-9}}}, "obj.pose"); }, SRP_E_FORMAT,
               {"obj.pose.q", "norm"});
  expect_error([] { pose_from_json(json{{"p", {0, 0}}, {"q", {1, 0, 0, 0}}}, "obj.pose"); }, SRP_E_FORMAT,
               {"obj.pose.p", "expected 3 numbers, found 2"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { pose_from_json(json{{"p", {0, nan, 0}}, {"q", {1, 0, 0, 0}}}, "obj.pose"); }, SRP_E_FORMAT,
               {"obj.pose.p[1]", "not finite"});
  expect_error([] { pose_from_json(json{{"p", {0, 0, 0}}, {"q", {1, "x", 0, 0}}}, "obj.pose"); }, SRP_E_FORMAT,
               {"obj.pose.q[1]", "expected a number"});
  expect_error([] { pose_from_json(json{{"p", {0, 0, 0}}}, "obj.pose"); }, SRP_E_FORMAT, {"obj.pose", "\"q\""});
  expect_error([] { pose_from_json(json::array(), "obj.pose"); }, SRP_E_FORMAT, {"obj.pose", "expected an object"});
  Pose bad = Pose::Identity();
  bad.translation().x() = std::numeric_limits<double>::infinity();
  expect_error([&] { pose_to_json(bad); }, SRP_E_INVALID_ARG, {"not finite"});
}

TEST(SceneJson, FileRoundTrip) {
  const std::string dir = test::scratch_dir("scene_json_roundtrip");
  const Scene s = sample_scene();
  write_scene_json(s, dir + "/scene.json", "models/catalog.json");
  const SceneFile f = read_scene_json(dir + "/scene.json");
  EXPECT_EQ(f.catalog_path, (std::filesystem::path(dir) / "models/catalog.json").lexically_normal().string());
  const Scene& r = f.scene;
  EXPECT_EQ(r.camera.fx, s.camera.fx);
  EXPECT_EQ(r.camera.fy, s.camera.fy);
  EXPECT_EQ(r.camera.cx, s.camera.cx);
  EXPECT_EQ(r.camera.cy, s.camera.cy);
  EXPECT_EQ(r.camera.width, 640);
  EXPECT_EQ(r.camera.height, 480);
  ASSERT_TRUE(r.camera_from_table.has_value());
  expect_pose_near(*r.camera_from_table, *s.camera_from_table, 1e-14);
  ASSERT_EQ(r.objects.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.objects[i].object_id, s.objects[i].object_id);
    EXPECT_EQ(r.objects[i].score, s.objects[i].score);
    expect_pose_near(r.objects[i].camera_from_object, s.objects[i].camera_from_object, 1e-14);
  }
  // Deterministic bytes: the same scene written again gives the same file. (Writing the read-back
  // scene may differ in the last bit of a quaternion: matrix -> quaternion is not bit-exact.)
  write_scene_json(s, dir + "/again.json", "models/catalog.json");
  std::ifstream a(dir + "/scene.json"), b(dir + "/again.json");
  const std::string ta((std::istreambuf_iterator<char>(a)), {}), tb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(ta, tb);

  // An absolute catalog path is stored relative to the scene file.
  write_scene_json(s, dir + "/abs.json", dir + "/cat/catalog.json");
  EXPECT_EQ(json::parse(std::ifstream(dir + "/abs.json"))["catalog"], "cat/catalog.json");
  EXPECT_EQ(read_scene_json(dir + "/abs.json").catalog_path,
            (std::filesystem::path(dir) / "cat/catalog.json").lexically_normal().string());
  // No catalog: empty.
  write_scene_json(s, dir + "/nocat.json");
  EXPECT_EQ(read_scene_json(dir + "/nocat.json").catalog_path, "");
}

TEST(SceneJson, TableFramePosesAreConverted) {
  const Pose cft = make_pose(1, 0, 0, 2.5, 0.0, 0.1, 0.95);
  const Pose tfo = make_pose(0, 0, 1, 0.4, 0.2, -0.1, 0.05);
  json j;
  j["camera"] = {{"fx", 500.0}, {"fy", 500.0}, {"cx", 320.0}, {"cy", 240.0}, {"width", 640}, {"height", 480}};
  j["camera_from_table"] = pose_to_json(cft);
  j["frame"] = "table";
  j["objects"] = json::array({json{{"id", 5}, {"pose", pose_to_json(tfo)}}});
  const Scene s = scene_from_json(j, "t.json");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].score, 1.0);  // default
  expect_pose_near(s.objects[0].camera_from_object, cft * tfo, 1e-14);
  // The object at the table origin sits where camera_from_table puts it.
  j["objects"][0]["pose"] = pose_to_json(Pose::Identity());
  expect_pose_near(scene_from_json(j, "t.json").objects[0].camera_from_object, cft, 1e-14);
  // Writing always uses the camera frame.
  const json out = scene_to_json(s);
  EXPECT_EQ(out["frame"], "camera");
  expect_pose_near(pose_from_json(out["objects"][0]["pose"], "p"), cft * tfo, 1e-14);
}

TEST(SceneJson, ErrorsNameFileAndPath) {
  const std::string dir = test::scratch_dir("scene_json_errors");
  const std::string cam = R"("camera": {"fx": 500, "fy": 500, "cx": 320, "cy": 240, "width": 640, "height": 480})";
  const std::string pose = R"({"p": [0, 0, 1], "q": [1, 0, 0, 0]})";

  write_file(dir + "/scene.json", "{" + cam + R"(, "objects": [{"id": 1, "pose": )" + pose +
                                      R"(}, {"id": 2, "pose": {"p": [0, 0, 1], "q": [1, 0, 0]}}]})");
  expect_error([&] { read_scene_json(dir + "/scene.json"); }, SRP_E_FORMAT,
               {"scene.json: objects[1].pose.q: expected 4 numbers, found 3"});

  write_file(dir + "/truncated.json", "{" + cam + R"(, "objects": [{"id": 1, "pose": )");
  expect_error([&] { read_scene_json(dir + "/truncated.json"); }, SRP_E_FORMAT, {"truncated.json", "parse error"});

  write_file(dir + "/badid.json", "{" + cam + R"(, "objects": [{"id": "mug", "pose": )" + pose + "}]}");
  expect_error([&] { read_scene_json(dir + "/badid.json"); }, SRP_E_FORMAT, {"badid.json: objects[0].id", "integer"});

  write_file(dir + "/noframe.json", "{" + cam + R"(, "frame": "table", "objects": []})");
  expect_error([&] { read_scene_json(dir + "/noframe.json"); }, SRP_E_FORMAT, {"noframe.json: frame", "camera_from_table"});

  write_file(dir + "/badframe.json", "{" + cam + R"(, "frame": "world"})");
  expect_error([&] { read_scene_json(dir + "/badframe.json"); }, SRP_E_FORMAT, {"badframe.json: frame", "world"});

  write_file(dir + "/nocam.json", R"({"objects": []})");
  expect_error([&] { read_scene_json(dir + "/nocam.json"); }, SRP_E_FORMAT, {"nocam.json", "camera"});

  write_file(dir + "/badfx.json", R"({"camera": {"fx": -1, "fy": 500, "cx": 320, "cy": 240}})");
  expect_error([&] { read_scene_json(dir + "/badfx.json"); }, SRP_E_FORMAT, {"badfx.json: camera.fx"});

  write_file(dir + "/badscore.json", "{" + cam + R"(, "objects": [{"id": 1, "pose": )" + pose + R"(, "score": "high"}]})");
  expect_error([&] { read_scene_json(dir + "/badscore.json"); }, SRP_E_FORMAT, {"badscore.json: objects[0].score"});

  write_file(dir + "/badtable.json", "{" + cam + R"(, "camera_from_table": {"p": [0, 0, 1], "q": [0, 0, 0, 0]}})");
  expect_error([&] { read_scene_json(dir + "/badtable.json"); }, SRP_E_FORMAT, {"badtable.json: camera_from_table.q"});

  write_file(dir + "/badcat.json", "{" + cam + R"(, "catalog": 7})");
  expect_error([&] { read_scene_json(dir + "/badcat.json"); }, SRP_E_FORMAT, {"badcat.json: catalog"});

  expect_error([&] { read_scene_json(dir + "/absent.json"); }, SRP_E_NOT_FOUND, {"absent.json"});
  expect_error([&] { write_scene_json(sample_scene(), dir + "/no/dir/s.json"); }, SRP_E_IO, {"s.json"});

  Scene nan_scene = sample_scene();
  nan_scene.objects[1].camera_from_object.translation().y() = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { scene_to_json(nan_scene); }, SRP_E_INVALID_ARG, {"not finite"});
}
