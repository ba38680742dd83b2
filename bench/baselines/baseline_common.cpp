// The shared dataset loop of the baselines (see baseline_common.hpp).
#include "baseline_common.hpp"

#include "core/error.hpp"
#include "perceive/table_plane.hpp"
#include "sim/bench_frames.hpp"
#include "sim/rng.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace srp::baselines {

namespace {

ModelCloud make_model_cloud(const ObjectModel& object, int points, uint64_t seed) {
  ModelCloud m;
  m.obj_id = object.id;
  m.surface = sample_surface(object.mesh, points, sim::Rng::derive(seed, uint64_t(object.id)));
  m.points = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : m.surface->points) m.points->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  m.tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  m.tree->setInputCloud(m.points);
  m.diameter = object.diameter;
  m.bottom_z = object.bbox.min().z();
  return m;
}

std::unique_ptr<PoseMethod> make_method(const std::string& name) {
  if (name == "fpfh") return make_fpfh_ransac_icp();
  if (name == "ppf") return make_ppf_icp();
  if (name == "bficp") return make_bf_icp();
  fail(SRP_E_INVALID_ARG, "--method: unknown method '" + name + "' (known: fpfh, ppf, bficp)");
}

}  // namespace

RunSummary run_baseline(const std::string& dataset, const RunOptions& options, std::vector<BopResult>& results) {
  std::unique_ptr<PoseMethod> method = make_method(options.method);
  if (!std::filesystem::is_directory(std::filesystem::path(dataset) / "test"))
    fail(SRP_E_NOT_FOUND, (std::filesystem::path(dataset) / "test").string() + ": no such folder (a BOP dataset)");
  const Catalog catalog = load_catalog((std::filesystem::path(dataset) / "models").string());
  const bool upright = sim::dataset_is_upright(dataset);
  std::map<int, ModelCloud> models;
  sim::BenchFrameOptions frames;
  frames.max_scenes = options.max_scenes;
  frames.max_images = options.max_images;
  RunSummary summary;
  sim::for_each_bench_frame(dataset, frames, [&](const sim::BenchFrame& f) {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<Pose> camera_from_table = f.camera_from_table;
    if (!camera_from_table) {
      try {
        camera_from_table = fit_table_plane(f.depth, f.camera).camera_from_table;
      } catch (const Error& e) {
        if (e.code() != SRP_E_NO_SOLUTION) throw;
      }
    }
    std::vector<BopResult> rows;
    for (size_t k = 0; k < f.detections.size(); ++k) {
      const Detection& d = f.detections[k];
      ++summary.detections;
      const ObjectModel* object = catalog.find(d.best_label());
      if (!object) fail(SRP_E_NOT_FOUND, "scene " + std::to_string(f.scene_id) + " image " + std::to_string(f.im_id) +
                                             ": detection " + std::to_string(k) + " has obj_id " +
                                             std::to_string(d.best_label()) + ", not in the models");
      auto it = models.find(object->id);
      if (it == models.end()) it = models.emplace(object->id, make_model_cloud(*object, options.model_points, options.seed)).first;
      auto points = box_cloud(f.depth, f.camera, d.box, camera_from_table);
      NormalCloud::ConstPtr scene = points->size() < 10 ? pcl::make_shared<NormalCloud>()
                                                        : with_normals(voxel_downsample(points, options.scene_voxel), 0.01);
      if (scene->size() < 10 || (upright && !camera_from_table)) continue;
      const uint64_t stream = (uint64_t(f.scene_id) << 32) ^ (uint64_t(f.im_id) << 12) ^ uint64_t(k);
      const DetectionInput input{*object, it->second, scene, camera_from_table, upright, sim::Rng::derive(options.seed, stream)};
      if (const auto estimate = method->estimate(input)) {
        rows.push_back({f.scene_id, f.im_id, object->id, estimate->score, estimate->camera_from_model, 0});
        ++summary.estimated;
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (BopResult& r : rows) r.time = s;
    results.insert(results.end(), rows.begin(), rows.end());
    summary.seconds.push_back(s);
    ++summary.images;
    std::fprintf(stderr, "\rscene %d image %d: %zu poses, %.2f s   ", f.scene_id, f.im_id, rows.size(), s);
  });
  std::fprintf(stderr, "\n");
  return summary;
}

}  // namespace srp::baselines
