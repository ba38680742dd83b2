// The synthetic BOP dataset writer (see dataset_writer.hpp).
#include "sim/dataset_writer.hpp"

#include "model/bop_symmetries.hpp"

#include "core/error.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "render/cpu_rasterizer.hpp"
#include "render/color_render.hpp"
#include "sim/table_mesh.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::sim {
namespace fs = std::filesystem;
using nlohmann::json;

CameraSampling::CameraSampling() {
  intrinsics.fx = intrinsics.fy = 525.0;
  intrinsics.cx = 319.5;
  intrinsics.cy = 239.5;
  intrinsics.width = 640;
  intrinsics.height = 480;
}

Pose sample_camera_from_table(const CameraSampling& s, Rng& rng) {
  const double d = rng.uniform(s.min_distance, s.max_distance);
  const double e = rng.uniform(s.min_elevation_deg, s.max_elevation_deg) * M_PI / 180;
  const double a = rng.uniform(0, 2 * M_PI);
  const Eigen::Vector3d centre(d * std::cos(e) * std::cos(a), d * std::cos(e) * std::sin(a), d * std::sin(e));
  // OpenCV camera axes: z towards the table centre, x right, y down (table up is image up).
  const Eigen::Vector3d z = (-centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Pose table_from_camera = Pose::Identity();
  table_from_camera.linear().col(0) = x;
  table_from_camera.linear().col(1) = y;
  table_from_camera.linear().col(2) = z;
  table_from_camera.translation() = centre;
  return table_from_camera.inverse();
}

std::vector<int> allocate_counts(int scenes, int total, int lo, int hi, Rng& rng) {
  if (scenes < 1) fail(SRP_E_INVALID_ARG, "scene count must be at least 1 (got " + std::to_string(scenes) + ")");
  if (lo < 1) fail(SRP_E_INVALID_ARG, "objects per scene must be at least 1 (got a minimum of " + std::to_string(lo) + ")");
  if (hi < lo) fail(SRP_E_INVALID_ARG, "objects per scene: maximum " + std::to_string(hi) + " < minimum " + std::to_string(lo));
  std::vector<int> counts(size_t(scenes), lo);
  if (total <= 0) {
    for (int& c : counts) c = rng.uniform_int(lo, hi);
    return counts;
  }
  if (total < scenes * lo || total > scenes * hi)
    fail(SRP_E_INVALID_ARG, std::to_string(total) + " objects cannot be split over " + std::to_string(scenes) +
                                " scenes of " + std::to_string(lo) + "-" + std::to_string(hi) + " objects");
  for (int left = total - scenes * lo; left > 0; --left) {
    int s;
    do s = rng.uniform_int(0, scenes - 1); while (counts[size_t(s)] >= hi);
    ++counts[size_t(s)];
  }
  return counts;
}

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be opened for writing");
  out.write(text.data(), std::streamsize(text.size()));
  out.close();
  if (!out) fail(SRP_E_IO, "'" + path + "' could not be written");
}

void make_dirs(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) fail(SRP_E_IO, "'" + p.string() + "' could not be created: " + ec.message());
}

std::string six(int v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%06d", v);
  return buf;
}

double mm(double metres) { return std::round(metres * 1e9) / 1e6; }  // mm, rounded to 1 nm

// Visibility statistics of instance `i` from the full render's labels and its solo render.
BopGtInfo gt_info(const LabelImage& all, const std::vector<int32_t>& solo, const DepthImage& measured, int32_t i) {
  BopGtInfo info;
  const int w = all.width, h = all.height;
  int ox0 = w, oy0 = h, ox1 = -1, oy1 = -1, vx0 = w, vy0 = h, vx1 = -1, vy1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t k = size_t(y) * size_t(w) + size_t(x);
      if (solo[k] != i) continue;
      ++info.px_count_all;
      ox0 = std::min(ox0, x), oy0 = std::min(oy0, y), ox1 = std::max(ox1, x), oy1 = std::max(oy1, y);
      if (all.pixels[k] != i) continue;
      ++info.px_count_visib;
      if (measured.pixels[k] > 0) ++info.px_count_valid;
      vx0 = std::min(vx0, x), vy0 = std::min(vy0, y), vx1 = std::max(vx1, x), vy1 = std::max(vy1, y);
    }
  if (ox1 >= 0) info.bbox_obj = {ox0, oy0, ox1 - ox0 + 1, oy1 - oy0 + 1};
  if (vx1 >= 0) info.bbox_visib = {vx0, vy0, vx1 - vx0 + 1, vy1 - vy0 + 1};
  info.visib_fract = info.px_count_all > 0 ? double(info.px_count_visib) / info.px_count_all : 0.0;
  return info;
}

// The GT scene graph of one image (the same for every image of a scene): each instance's supporter
// (an instance index, or "table") and relation.
json scene_graph_json(const GeneratedScene& scene) {
  json graph = json::array();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const PlacedObject& o = scene.objects[i];
    json e = {{"inst", i}, {"obj_id", o.object_id}, {"relation", o.relation}};
    if (o.parent < 0) {
      e["parent"] = "table";
    } else {
      e["parent"] = o.parent;
      e["parent_obj_id"] = scene.objects[size_t(o.parent)].object_id;
    }
    graph.push_back(e);
  }
  return graph;
}

}  // namespace

void write_bop_models(const Catalog& catalog, const std::string& models_dir) {
  make_dirs(models_dir);
  std::vector<const ObjectModel*> sorted;
  for (const auto& o : catalog.objects) sorted.push_back(&o);
  std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->id < b->id; });
  std::string text = "{";
  for (size_t k = 0; k < sorted.size(); ++k) {
    const ObjectModel& o = *sorted[k];
    write_ply(o.mesh, (fs::path(models_dir) / ("obj_" + six(o.id) + ".ply")).string(), 0.001);
    json info = json::object();
    const Eigen::AlignedBox3d& b = o.bbox;
    info["diameter"] = mm(o.diameter);
    info["min_x"] = mm(b.min().x()), info["min_y"] = mm(b.min().y()), info["min_z"] = mm(b.min().z());
    info["size_x"] = mm(b.sizes().x()), info["size_y"] = mm(b.sizes().y()), info["size_z"] = mm(b.sizes().z());
    info["name"] = o.name;
    info.update(bop_symmetry_fields(o));
    text += std::string(k ? ",\n  " : "\n  ") + "\"" + std::to_string(o.id) + "\": " + info.dump();
  }
  text += "\n}\n";
  write_text((fs::path(models_dir) / "models_info.json").string(), text);
}

DatasetSummary write_dataset(const Catalog& catalog, const DatasetSpec& spec, uint64_t seed, const std::string& out_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  if (spec.max_objects > int(catalog.objects.size()))
    fail(SRP_E_INVALID_ARG, "set '" + spec.name + "' needs up to " + std::to_string(spec.max_objects) +
                                " distinct objects per scene but the catalog has " + std::to_string(catalog.objects.size()));
  if (spec.images_per_scene < 1) fail(SRP_E_INVALID_ARG, "images per scene must be at least 1");
  Rng count_rng(Rng::derive(seed, 0xC0047));
  const std::vector<int> counts = allocate_counts(spec.scenes, spec.total_objects, spec.min_objects, spec.max_objects, count_rng);

  const fs::path root(out_dir);
  make_dirs(root / "test");
  write_bop_models(catalog, (root / "models").string());
  const Camera& K = spec.camera.intrinsics;
  const json cam = {{"cx", K.cx}, {"cy", K.cy}, {"fx", K.fx}, {"fy", K.fy}, {"width", K.width}, {"height", K.height}, {"depth_scale", 1.0}};
  write_text((root / "camera.json").string(), cam.dump(2) + "\n");

  std::vector<int> catalog_ids;
  for (const auto& o : catalog.objects) catalog_ids.push_back(o.id);
  std::sort(catalog_ids.begin(), catalog_ids.end());
  const Mesh table = make_table_mesh(0.6, 0.4);
  CpuRenderer renderer(0);
  const size_t npx = size_t(K.width) * size_t(K.height);
  std::vector<float> depth(npx), solo_depth(npx);
  std::vector<int32_t> labels(npx), solo(npx);

  DatasetSummary summary;
  for (int s = 0; s < spec.scenes; ++s) {
    Rng rng(Rng::derive(seed, uint64_t(s)));
    SceneSpec scene_spec = spec.scene;
    scene_spec.object_count = counts[size_t(s)];
    const GeneratedScene scene = generate_scene(catalog, scene_spec, rng);
    summary.attempts += scene.attempts;
    summary.physics_steps += scene.physics_steps;
    summary.max_penetration = std::max(summary.max_penetration, scene.max_penetration);
    const fs::path dir = root / "test" / six(s);
    make_dirs(dir / "rgb");
    make_dirs(dir / "depth");
    std::map<int, BopCamera> cameras;
    std::map<int, std::vector<BopGt>> gts;
    std::map<int, std::vector<BopGtInfo>> infos;
    std::map<int, std::vector<Detection>> detections;
    std::string graph_text = "{";
    const int32_t table_label = int32_t(scene.objects.size());
    for (int im = 0; im < spec.images_per_scene; ++im) {
      const Pose camera_from_table = sample_camera_from_table(spec.camera, rng);
      std::vector<RenderItem> items;
      std::vector<ColorItem> color_items;
      std::vector<BopGt>& gt = gts[im];
      for (size_t i = 0; i < scene.objects.size(); ++i) {
        const ObjectModel& m = *catalog.find(scene.objects[i].object_id);
        const Pose camera_from_object = camera_from_table * scene.objects[i].table_from_object;
        items.push_back({&m.mesh, camera_from_object.cast<float>(), int32_t(i)});
        color_items.push_back({&m.mesh, camera_from_object, label_color(int32_t(m.id))});
        gt.push_back({m.id, camera_from_object});
      }
      items.push_back({&table, camera_from_table.cast<float>(), table_label});
      color_items.push_back({&table, camera_from_table, {180, 160, 130}});
      std::fill(depth.begin(), depth.end(), 0.0f);
      std::fill(labels.begin(), labels.end(), -1);
      renderer.render(K, items.data(), items.size(), depth.data(), labels.data());
      DepthImage clean(K.width, K.height);
      clean.pixels = depth;
      LabelImage all(K.width, K.height);
      all.pixels = labels;
      const DepthImage measured = simulate_depth(clean, K, spec.sensor, rng);
      write_depth_png(measured, (dir / "depth" / (six(im) + ".png")).string(), 1.0);
      write_rgb_png(render_color(K, color_items), (dir / "rgb" / (six(im) + ".png")).string());

      std::vector<BopGtInfo>& info = infos[im];
      for (size_t i = 0; i < scene.objects.size(); ++i) {
        std::fill(solo_depth.begin(), solo_depth.end(), 0.0f);
        std::fill(solo.begin(), solo.end(), -1);
        renderer.render(K, &items[i], 1, solo_depth.data(), solo.data());
        info.push_back(gt_info(all, solo, measured, int32_t(i)));
      }
      detections[im] = detections_from_gt(gt, info, catalog_ids, K.width, K.height, spec.detections, rng);

      BopCamera cam;
      cam.camera = K;
      cam.depth_scale = 1.0;
      cam.camera_from_world = camera_from_table;
      cameras[im] = cam;

      graph_text += std::string(im ? ",\n  " : "\n  ") + "\"" + std::to_string(im) + "\": " + scene_graph_json(scene).dump();
      ++summary.images;
      summary.instances += int(scene.objects.size());
    }
    write_scene_camera(cameras, (dir / "scene_camera.json").string());
    write_scene_gt(gts, (dir / "scene_gt.json").string());
    write_scene_gt_info(infos, (dir / "scene_gt_info.json").string());
    write_text((dir / "scene_graph_gt.json").string(), graph_text + "\n}\n");
    write_detections_json(detections, (dir / "detections_gt.json").string());
    ++summary.scenes;
  }
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json info = {{"name", spec.name},
               {"seed", seed},
               {"scenes", summary.scenes},
               {"images", summary.images},
               {"instances", summary.instances},
               {"objects_per_scene", counts},
               {"pose_mode", spec.scene.mode == PoseMode::Upright ? "upright" : "arbitrary"},
               {"tray_scenes", spec.scene.tray_scene},
               {"catalog_ids", catalog_ids},
               {"max_penetration_mm", mm(summary.max_penetration)}};
  write_text((root / "dataset_info.json").string(), info.dump(2) + "\n");
  return summary;
}

}  // namespace srp::sim
