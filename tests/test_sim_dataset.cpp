// The dataset writer: byte-identical output for the same seed, BOP files that round-trip through
// the readers, visib_fract that agrees with a direct render, and bad input.
#include "core/error.hpp"
#include "io/bop.hpp"
#include "model/tableware.hpp"
#include "render/cpu_rasterizer.hpp"
#include "sim/benchmark_sets.hpp"
#include "sim/table_mesh.hpp"
#include "sim/gt_detections.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace srp {
namespace {
namespace fs = std::filesystem;

std::map<std::string, std::string> read_tree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    files[fs::relative(e.path(), dir).string()] = ss.str();
  }
  return files;
}

sim::DatasetSpec small_clutter() {
  sim::DatasetSpec spec = sim::with_scene_count(sim::benchmark_set("clutter-6dof"), 1);
  spec.images_per_scene = 2;
  return spec;
}

TEST(SimDataset, SameSeedGivesIdenticalBytes) {
  const Catalog catalog = make_tableware();
  const std::string a = test::scratch_dir("sim_dataset_a"), b = test::scratch_dir("sim_dataset_b");
  const std::string c = test::scratch_dir("sim_dataset_c");
  sim::write_dataset(catalog, small_clutter(), 5, a);
  sim::write_dataset(catalog, small_clutter(), 5, b);
  sim::write_dataset(catalog, small_clutter(), 43, c);
  const auto fa = read_tree(a), fb = read_tree(b), fc = read_tree(c);
  ASSERT_GT(fa.size(), 10u);
  ASSERT_EQ(fa.size(), fb.size());
  for (const auto& [name, bytes] : fa) EXPECT_TRUE(bytes == fb.at(name)) << name << " differs";
  EXPECT_NE(fa.at("test/000000/scene_gt.json"), fc.at("test/000000/scene_gt.json"));
}

TEST(SimDataset, FilesRoundTripAndVisibilityMatchesADirectRender) {
  const Catalog catalog = make_tableware();
  const std::string dir = test::scratch_dir("sim_dataset_rt");
  const sim::DatasetSummary summary = sim::write_dataset(catalog, small_clutter(), 5, dir);
  EXPECT_EQ(summary.scenes, 1);
  EXPECT_EQ(summary.images, 2);
  EXPECT_LE(summary.max_penetration, 0.001);
  const std::string scene = dir + "/test/000000/";
  const auto cams = read_scene_camera(scene + "scene_camera.json");
  const auto gts = read_scene_gt(scene + "scene_gt.json");
  const auto infos = read_scene_gt_info(scene + "scene_gt_info.json");
  ASSERT_EQ(cams.size(), 2u);
  ASSERT_EQ(gts.size(), 2u);
  // The models folder reads back as a catalog with the same ids, sizes and symmetries.
  const Catalog models = load_bop_models(dir + "/models");
  ASSERT_EQ(models.objects.size(), catalog.objects.size());
  for (const auto& o : catalog.objects) {
    const ObjectModel* m = models.find(o.id);
    ASSERT_NE(m, nullptr);
    EXPECT_NEAR(m->diameter, o.diameter, 1e-5);
    EXPECT_EQ(m->symmetry, o.symmetry) << o.name;
    EXPECT_EQ(m->symmetries.size(), o.symmetries.size()) << o.name;
  }
  const Mesh table = sim::make_table_mesh(0.6, 0.4);
  CpuRenderer renderer(1);
  for (const auto& [im, gt] : gts) {
    const BopCamera& cam = cams.at(im);
    EXPECT_EQ(cam.camera.width, 640);
    EXPECT_DOUBLE_EQ(cam.camera.fx, 525.0);
    ASSERT_TRUE(cam.camera_from_world.has_value());
    // The camera looks down at the table from 1.0-1.6 m at 30-70 degrees elevation.
    const Pose table_from_camera = cam.camera_from_world->inverse();
    const Eigen::Vector3d c = table_from_camera.translation();
    EXPECT_GE(c.norm(), 1.0 - 1e-6);
    EXPECT_LE(c.norm(), 1.6 + 1e-6);
    const double elevation = std::asin(c.z() / c.norm()) * 180 / M_PI;
    EXPECT_GE(elevation, 30 - 1e-6);
    EXPECT_LE(elevation, 70 + 1e-6);
    // Direct render from the files' poses: everything together, then each object alone.
    std::vector<RenderItem> items;
    for (size_t i = 0; i < gt.size(); ++i)
      items.push_back({&models.find(gt[i].obj_id)->mesh, gt[i].camera_from_model.cast<float>(), int32_t(i)});
    items.push_back({&table, cam.camera_from_world->cast<float>(), int32_t(gt.size())});
    const size_t npx = 640 * 480;
    std::vector<float> depth(npx, 0), solo_depth(npx, 0);
    std::vector<int32_t> labels(npx, -1), solo(npx, -1);
    renderer.render(cam.camera, items.data(), items.size(), depth.data(), labels.data());
    const auto& info = infos.at(im);
    ASSERT_EQ(info.size(), gt.size());
    for (size_t i = 0; i < gt.size(); ++i) {
      std::fill(solo_depth.begin(), solo_depth.end(), 0.0f);
      std::fill(solo.begin(), solo.end(), -1);
      renderer.render(cam.camera, &items[i], 1, solo_depth.data(), solo.data());
      int all = 0, visible = 0;
      for (size_t k = 0; k < npx; ++k) {
        all += solo[k] == int32_t(i);
        visible += solo[k] == int32_t(i) && labels[k] == int32_t(i);
      }
      ASSERT_GT(all, 0);
      // Meshes went through PLY in millimetres and poses through JSON: a pixel or two may flip.
      EXPECT_NEAR(info[i].visib_fract, double(visible) / all, 0.01) << "image " << im << " object " << i;
      EXPECT_NEAR(info[i].px_count_all, all, 0.01 * all + 2);
    }
  }
  // The scene graph names every instance once, with a relation to the table or another instance.
  std::ifstream in(scene + "scene_graph_gt.json");
  const nlohmann::json graph = nlohmann::json::parse(in);
  ASSERT_TRUE(graph.contains("0"));
  EXPECT_EQ(graph["0"].size(), gts.at(0).size());
  for (const auto& e : graph["0"]) {
    EXPECT_TRUE(e["relation"] == "on" || e["relation"] == "in");
    EXPECT_TRUE(e["parent"] == "table" || e["parent"].is_number_integer());
  }
  // GT detections: one box per sufficiently visible instance, equal to bbox_visib without jitter.
  const auto dets = sim::read_detections_json(scene + "detections_gt.json");
  int expected = 0;
  for (const auto& i : infos.at(0)) expected += i.visib_fract >= 0.1;
  EXPECT_EQ(int(dets.at(0).size()), expected);
}

TEST(SimDataset, BadInput) {
  const Catalog catalog = make_tableware();
  sim::DatasetSpec spec = small_clutter();
  spec.max_objects = 9;
  try {
    sim::write_dataset(catalog, spec, 1, test::scratch_dir("sim_dataset_bad"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("catalog has 7"), std::string::npos) << e.what();
  }
  sim::Rng rng(1);
  EXPECT_THROW(sim::allocate_counts(3, 100, 2, 6, rng), Error);
  EXPECT_THROW(sim::allocate_counts(3, 0, 0, 6, rng), Error);
  EXPECT_THROW(sim::benchmark_set("nope"), Error);
  EXPECT_THROW(sim::with_scene_count(sim::benchmark_set("tray"), 0), Error);
  const auto counts = sim::allocate_counts(22, 80, 2, 6, rng);
  int sum = 0;
  for (int c : counts) {
    sum += c;
    EXPECT_GE(c, 2);
    EXPECT_LE(c, 6);
  }
  EXPECT_EQ(sum, 80);
}

}  // namespace
}  // namespace srp
