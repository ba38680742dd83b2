// Catalog JSON and BOP models loading: every field, every error naming file and JSON path, LODs,
// and the real LM-O / YCB-Video model folders when the shared data is present.
#include "core/error.hpp"
#include "model/catalog.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace srp;
namespace fs = std::filesystem;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

using test::expect_error;

// A folder with a 10 cm cube in millimetres (cube.ply), ready for catalogs.
std::string cube_folder(const std::string& name) {
  const std::string dir = test::scratch_dir(name);
  Mesh cube = test::make_cube(100.0f);
  cube.colors.assign(cube.vertices.size(), {10, 20, 30});
  write_ply(cube, dir + "/cube.ply");
  return dir;
}

const char* kGoodObject = R"({
  "id": 3, "name": "cube", "mesh": "cube.ply", "unit_scale": 0.001,
  "symmetry": {"discrete": [[1,0,0,0, 0,-1,0,0, 0,0,-1,100, 0,0,0,1], [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]]},
  "support": "on",
  "grasps": [{"p": [0, 0, 0.05], "q": [0, 2, 0, 0]}, {"p": [0.01, 0, 0], "q": [1, 0, 0, 0]}],
  "proximity": {"shape": "box", "size": [0.2, 0.2, 0.1], "pose": {"p": [0, 0, 0.05], "q": [1, 0, 0, 0]}},
  "comment": "a test cube"
})";

std::string catalog_with(const std::string& object_json, const std::string& second = "") {
  return "{\"objects\": [" + object_json + (second.empty() ? "" : ", " + second) + "]}";
}

// The good object with one field replaced (or removed when value is empty).
std::string with_field(const std::string& key, const std::string& value) {
  nlohmann::json j = nlohmann::json::parse(kGoodObject);
  if (value.empty()) j.erase(key);
  else j[key] = nlohmann::json::parse(value);
  return j.dump();
}

}  // namespace

TEST(Catalog, LoadsEveryFieldOfTheJsonFormat) {
  const std::string dir = cube_folder("catalog_good");
  write_text(dir + "/catalog.json", catalog_with(kGoodObject, R"({"id": 9, "mesh": "cube.ply"})"));
  const Catalog c = load_catalog(dir + "/catalog.json");
  ASSERT_EQ(c.objects.size(), 2u);
  EXPECT_EQ(c.index_of(9), 1);
  EXPECT_EQ(c.index_of(4), -1);
  const ObjectModel& o = *c.find(3);
  EXPECT_EQ(o.name, "cube");
  EXPECT_EQ(o.mesh_path, (fs::path(dir) / "cube.ply").lexically_normal().string());
  EXPECT_EQ(o.unit_scale, 0.001);
  EXPECT_NEAR(o.bbox.max().x(), 0.05, 1e-7);
  EXPECT_NEAR(o.diameter, 0.1 * std::sqrt(3.0), 1e-6);
  EXPECT_EQ(o.mesh.colors.size(), 8u);
  EXPECT_EQ(o.support, Support::On);
  // The identity entry is dropped; the 100 mm translation becomes 0.1 m.
  EXPECT_EQ(o.symmetry, Symmetry::Discrete);
  ASSERT_EQ(o.symmetries.size(), 1u);
  EXPECT_NEAR(o.symmetries[0].translation().z(), 0.1, 1e-12);
  EXPECT_NEAR(o.symmetries[0].linear()(1, 1), -1, 1e-12);
  // q = [0, 2, 0, 0] renormalised: a half turn about x (gripper pointing down).
  ASSERT_EQ(o.grasps.size(), 2u);
  EXPECT_TRUE(o.grasps[0].linear().isApprox(Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal()), 1e-12));
  EXPECT_NEAR(o.grasps[0].translation().z(), 0.05, 1e-15);
  ASSERT_TRUE(o.proximity.has_value());
  EXPECT_EQ(o.proximity->shape, ProximityRegion::Shape::Box);
  EXPECT_NEAR(o.proximity->size.x(), 0.2, 1e-15);
  EXPECT_NEAR(o.proximity->object_from_region.translation().z(), 0.05, 1e-15);
  // Defaults.
  const ObjectModel& d = c.objects[1];
  EXPECT_EQ(d.name, "obj_000009");
  EXPECT_EQ(d.unit_scale, 1.0);
  EXPECT_NEAR(d.bbox.max().x(), 50, 1e-5);
  EXPECT_EQ(d.symmetry, Symmetry::None);
  EXPECT_EQ(d.support, Support::None);
  EXPECT_TRUE(d.grasps.empty());
  EXPECT_FALSE(d.proximity.has_value());

  // A continuous axis is normalised; the folder itself dispatches to its catalog.json.
  write_text(dir + "/catalog.json", catalog_with(with_field("symmetry", R"({"continuous_axis": [0, 0, 3]})")));
  const Catalog c2 = load_catalog(dir);
  EXPECT_EQ(c2.objects[0].symmetry, Symmetry::Continuous);
  EXPECT_TRUE(c2.objects[0].symmetry_axis.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(Catalog, JsonErrorsNameFileAndField) {
  const std::string dir = cube_folder("catalog_errors");
  const std::string path = dir + "/catalog.json";
  const auto load_text = [&](const std::string& text) {
    write_text(path, text);
    return [&] { load_catalog(path); };
  };
  struct Case {
    std::string text;
    srp_status code;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {catalog_with(with_field("unit_scale", "-1")), SRP_E_FORMAT, {path + ": objects[0].unit_scale: must be > 0 (got -1)"}},
      {catalog_with(with_field("unit_scale", "0")), SRP_E_FORMAT, {"objects[0].unit_scale: must be > 0 (got 0)"}},
      {catalog_with(with_field("unit_scale", "\"mm\"")), SRP_E_FORMAT, {"objects[0].unit_scale: expected a number (got string)"}},
      {catalog_with(with_field("mesh", "\"nope.ply\"")), SRP_E_NOT_FOUND, {path, "objects[0].mesh", dir + "/nope.ply"}},
      {catalog_with(with_field("mesh", "")), SRP_E_FORMAT, {"objects[0]: missing field 'mesh'"}},
      {"{\"objects\": [ {\"id\": 3,, } ]}", SRP_E_FORMAT, {path, "malformed JSON at byte 24"}},
      {catalog_with(kGoodObject, kGoodObject), SRP_E_FORMAT, {"objects[1].id: duplicate id 3 (also objects[0])"}},
      {catalog_with(with_field("id", "\"3\"")), SRP_E_FORMAT, {"objects[0].id: expected an integer (got string)"}},
      {catalog_with(with_field("id", "2.5")), SRP_E_FORMAT, {"objects[0].id: expected an integer"}},
      {catalog_with(with_field("id", "0")), SRP_E_FORMAT, {"objects[0].id: must be in 1.."}},
      {catalog_with(with_field("symmetry", "\"spherical\"")), SRP_E_FORMAT, {"objects[0].symmetry: unknown symmetry 'spherical'"}},
      {catalog_with(with_field("symmetry", R"({"discrete": [[1,0,0]]})")), SRP_E_FORMAT, {"objects[0].symmetry.discrete[0]: expected 16 numbers"}},
      {catalog_with(with_field("symmetry", R"({"discrete": [[2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]]})")), SRP_E_FORMAT, {"symmetry.discrete[0]: the 3x3 part is not a rotation"}},
      {catalog_with(with_field("symmetry", R"({"continuous_axis": [0, 0, 0]})")), SRP_E_FORMAT, {"symmetry.continuous_axis: axis has zero length"}},
      {catalog_with(with_field("support", "\"under\"")), SRP_E_FORMAT, {"objects[0].support: unknown support 'under'"}},
      {catalog_with(with_field("grasps", R"([{"p": [0,0,0], "q": [0,0,0,0]}])")), SRP_E_FORMAT, {"objects[0].grasps[0].q: quaternion norm 0"}},
      {catalog_with(with_field("grasps", R"([{"p": [0,0], "q": [1,0,0,0]}])")), SRP_E_FORMAT, {"objects[0].grasps[0].p: expected 3 numbers (got 2)"}},
      {catalog_with(with_field("grasps", R"([{"p": [0,0,"x"], "q": [1,0,0,0]}])")), SRP_E_FORMAT, {"objects[0].grasps[0].p[2]: expected a number"}},
      {catalog_with(with_field("proximity", R"({"shape": "sphere", "size": [1,1,1]})")), SRP_E_FORMAT, {"objects[0].proximity.shape: unknown shape 'sphere'"}},
      {catalog_with(with_field("proximity", R"({"shape": "box", "size": [1,-1,1]})")), SRP_E_FORMAT, {"objects[0].proximity.size[1]: must be > 0 (got -1)"}},
      {catalog_with(with_field("unitscale", "1")), SRP_E_FORMAT, {"objects[0]: unknown field 'unitscale'"}},
      {"{\"things\": []}", SRP_E_FORMAT, {"(root): unknown field 'things'"}},
      {"[1, 2]", SRP_E_FORMAT, {"(root): expected an object (got array)"}},
      {"{\"objects\": {}}", SRP_E_FORMAT, {"objects: expected an array (got object)"}},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i) + ": " + cases[i].text);
    expect_error(load_text(cases[i].text), cases[i].code, cases[i].needles);
  }

  // Mesh problems: no triangles, a NaN vertex; both name the catalog field and the mesh file.
  write_text(dir + "/empty.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n");
  expect_error(load_text(catalog_with(with_field("mesh", "\"empty.ply\""))), SRP_E_FORMAT,
               {path + ": objects[0].mesh: ", "empty.ply"});
  {
    Mesh tri;
    tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri.triangles = {{0, 1, 2}};
    write_ply(tri, dir + "/nan.ply");
    std::fstream f(dir + "/nan.ply", std::ios::in | std::ios::out | std::ios::binary);
    std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const float nan = std::nanf("");
    f.seekp(std::streamoff(all.find("end_header\n") + 11 + 12));
    f.write(reinterpret_cast<const char*>(&nan), 4);
  }
  expect_error(load_text(catalog_with(with_field("mesh", "\"nan.ply\""))), SRP_E_FORMAT,
               {"objects[0].mesh: ", "nan.ply: vertex 1 is not finite"});

  expect_error([&] { load_catalog(dir + "/missing.json"); }, SRP_E_NOT_FOUND, "missing.json");
  expect_error([&] { load_catalog(test::scratch_dir("catalog_empty_dir")); }, SRP_E_NOT_FOUND, "neither models_info.json");
}

TEST(Catalog, LodsAreDeterministicFinestFirst) {
  ObjectModel o;
  o.id = 1;
  o.mesh = test::make_sphere(0.05f, 40, 80);  // 6320 triangles
  CatalogOptions options;
  options.lod_triangles = {300, 0, 1000, 20000};
  finish_object(o, options);
  ASSERT_EQ(o.lods.size(), 3u);  // one per non-zero target, sorted 20000, 1000, 300
  EXPECT_EQ(o.lods[0].num_triangles(), o.mesh.num_triangles());  // target above the mesh: a copy
  EXPECT_LE(o.lods[1].num_triangles(), 1000u);
  EXPECT_GE(o.lods[1].num_triangles(), 500u);
  EXPECT_LE(o.lods[2].num_triangles(), 300u);
  EXPECT_GE(o.lods[2].num_triangles(), 150u);
  EXPECT_EQ(&o.mesh_at_lod(0), &o.mesh);
  EXPECT_EQ(&o.mesh_at_lod(3), &o.lods[2]);
  EXPECT_EQ(&o.mesh_at_lod(9), &o.lods[2]);

  // A small mesh keeps the same number of levels: copies of itself.
  ObjectModel cube;
  cube.mesh = test::make_cube(0.1f);
  finish_object(cube, CatalogOptions{});
  ASSERT_EQ(cube.lods.size(), 2u);
  EXPECT_EQ(cube.lods[1].num_triangles(), 12u);

  // Same input, same output.
  ObjectModel again;
  again.mesh = o.mesh;
  finish_object(again, options);
  EXPECT_TRUE(again.lods[2].vertices == o.lods[2].vertices);
  EXPECT_TRUE(again.lods[2].triangles == o.lods[2].triangles);
}

TEST(Catalog, BopFolderErrors) {
  const std::string dir = cube_folder("catalog_bop_errors");
  fs::copy_file(dir + "/cube.ply", dir + "/obj_000004.ply");
  write_text(dir + "/models_info.json", R"({"4": {"diameter": 173.2, "symmetries_continuous": [{"axis": [0, 0, 2], "offset": [0, 0, 0]}]}})");
  const Catalog c = load_catalog(dir + "/models_info.json");
  ASSERT_EQ(c.objects.size(), 1u);
  EXPECT_EQ(c.objects[0].name, "obj_000004");
  EXPECT_EQ(c.objects[0].unit_scale, 0.001);
  EXPECT_EQ(c.objects[0].symmetry, Symmetry::Continuous);
  EXPECT_TRUE(c.objects[0].symmetry_axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(c.objects[0].diameter, 0.1732, 1e-4);

  write_text(dir + "/models_info.json", R"({"4": {}, "7": {}})");
  expect_error([&] { load_catalog(dir); }, SRP_E_NOT_FOUND, {"models_info.json", "[\"7\"]", "obj_000007.ply"});
  write_text(dir + "/models_info.json", R"({"abc": {}})");
  expect_error([&] { load_catalog(dir); }, SRP_E_FORMAT, "models_info.json: key 'abc'");
  write_text(dir + "/models_info.json", R"({"4": {"symmetries_discrete": [[1, 0]]}})");
  expect_error([&] { load_catalog(dir); }, SRP_E_FORMAT, "[\"4\"].symmetries_discrete[0]: expected an array of 16");
  // A continuous axis off the origin: the offset (mm) is a point on it.
  write_text(dir + "/models_info.json", R"({"4": {"symmetries_continuous": [{"axis": [0, 0, 1], "offset": [5, 0, 0]}]}})");
  EXPECT_TRUE(load_catalog(dir).objects[0].symmetry_axis_point.isApprox(Eigen::Vector3d(0.005, 0, 0)));
  write_text(dir + "/models_info.json", R"({"4": {"symmetries_continuous": [{"axis": [0, 0, 1], "offset": [5, 0]}]}})");
  expect_error([&] { load_catalog(dir); }, SRP_E_FORMAT, "symmetries_continuous[0].offset: expected an array of 3");
  write_text(dir + "/models_info.json", R"({"4": )");
  expect_error([&] { load_catalog(dir); }, SRP_E_FORMAT, "models_info.json: malformed JSON at byte");
}

TEST(Catalog, LoadsLmoModels) {
  const std::string data = test::shared_data_dir();
  if (data.empty() || !fs::exists(data + "/lmo-models/models/models_info.json")) GTEST_SKIP() << "no LM-O models";
  std::ifstream f(data + "/lmo-models/models/models_info.json");
  const nlohmann::json info = nlohmann::json::parse(f);
  const Catalog c = load_catalog(data + "/lmo-models/models");
  const std::vector<int> ids = {1, 5, 6, 8, 9, 10, 11, 12};
  ASSERT_EQ(c.objects.size(), ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    const ObjectModel& o = c.objects[i];
    SCOPED_TRACE(o.name);
    EXPECT_EQ(o.id, ids[i]);
    char name[16];
    std::snprintf(name, sizeof name, "obj_%06d", ids[i]);
    EXPECT_EQ(o.name, name);
    const nlohmann::json& e = info[std::to_string(ids[i])];
    EXPECT_NEAR(o.diameter, e["diameter"].get<double>() * 1e-3, 1e-3 * e["diameter"].get<double>() * 1e-3);
    EXPECT_NEAR(o.bbox.min().x(), e["min_x"].get<double>() * 1e-3, 1e-5);
    EXPECT_NEAR(o.bbox.sizes().z(), e["size_z"].get<double>() * 1e-3, 1e-5);
    EXPECT_EQ(o.mesh.colors.size(), o.mesh.num_vertices());  // the full models carry colour
    EXPECT_GT(o.mesh.num_triangles(), 5000u);
    ASSERT_EQ(o.lods.size(), 2u);
    EXPECT_LE(o.lods[0].num_triangles(), 2000u);
    EXPECT_LE(o.lods[1].num_triangles(), 600u);
    EXPECT_GE(o.lods[1].num_triangles(), 100u);
    EXPECT_EQ(o.lods[1].colors.size(), o.lods[1].num_vertices());
    const bool symmetric = ids[i] == 10 || ids[i] == 11;
    EXPECT_EQ(o.symmetry, symmetric ? Symmetry::Discrete : Symmetry::None);
    EXPECT_EQ(o.symmetries.size(), symmetric ? 1u : 0u);
  }
  // The eggbox's flip: about z by pi, translation 0.232611 mm -> metres, rotation orthonormal.
  const Pose& s = c.find(10)->symmetries[0];
  EXPECT_NEAR(s.translation().x(), 0.232611e-3, 1e-9);
  EXPECT_NEAR(s.linear()(0, 0), -1, 1e-3);
  EXPECT_LT((s.linear().transpose() * s.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);

  // models_eval through its models_info.json path: same ids, decimated meshes.
  const Catalog ev = load_catalog(data + "/lmo-models/models_eval/models_info.json");
  ASSERT_EQ(ev.objects.size(), ids.size());
  EXPECT_TRUE(ev.objects[0].mesh.colors.empty());
  EXPECT_NEAR(ev.objects[0].diameter, c.objects[0].diameter, 0.01 * c.objects[0].diameter);
}

TEST(Catalog, LoadsYcbvModelsWithNames) {
  const std::string data = test::shared_data_dir();
  if (data.empty() || !fs::exists(data + "/ycbv-dev/models/models_info.json")) GTEST_SKIP() << "no YCB-V models";
  const Catalog c = load_catalog(data + "/ycbv-dev/models");
  ASSERT_EQ(c.objects.size(), 12u);
  EXPECT_EQ(c.objects[0].id, 1);
  EXPECT_EQ(c.objects[0].name, "002_master_chef_can");
  EXPECT_EQ(c.objects.back().id, 21);
  EXPECT_NEAR(c.objects[0].diameter, 0.171955, 0.002);
  for (const ObjectModel& o : c.objects) {
    EXPECT_EQ(o.symmetry, Symmetry::None);
    EXPECT_EQ(o.support, Support::None);
    EXPECT_LE(o.bbox.sizes().maxCoeff(), 0.3);  // millimetres became metres
  }
}
