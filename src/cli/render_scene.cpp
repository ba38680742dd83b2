#include "cli/render_scene.hpp"

#include "cli/args.hpp"

#include "core/error.hpp"
#include "io/image_io.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace srp::cli {

RenderBackend parse_backend(const std::string& name, const std::string& flag) {
  if (name == "cpu") return RenderBackend::Cpu;
  if (name == "osmesa") return RenderBackend::OSMesa;
  usage_fail(flag + " must be cpu or osmesa, got '" + name + "'");
}

RenderSummary render_scene_to_files(const Scene& scene, const Catalog& catalog, const RenderSceneOptions& options,
                                    const std::string& out_dir) {
  const Camera& camera = scene.camera;
  if (camera.width <= 0 || camera.height <= 0) fail(SRP_E_INVALID_ARG, "the scene's camera has no image size");
  std::vector<RenderItem> items;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectModel* object = catalog.find(scene.objects[i].object_id);
    if (!object)
      fail(SRP_E_NOT_FOUND, "objects[" + std::to_string(i) + "].id " + std::to_string(scene.objects[i].object_id) +
                                " is not in the catalog");
    RenderItem item;
    item.mesh = &object->mesh_at_lod(options.lod);
    item.camera_from_object = scene.objects[i].camera_from_object.cast<float>();
    item.label = int32_t(i);
    items.push_back(item);
  }
  DepthImage depth(camera.width, camera.height, 0.f);
  LabelImage labels(camera.width, camera.height, -1);
  auto renderer = make_renderer(options.backend);
  const auto t0 = std::chrono::steady_clock::now();
  renderer->render(camera, items.data(), items.size(), depth.data(), labels.data());
  const auto t1 = std::chrono::steady_clock::now();

  RenderSummary s;
  s.out_dir = out_dir;
  s.width = camera.width;
  s.height = camera.height;
  s.milliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
  s.pixels_per_object.assign(items.size(), 0);
  s.min_depth = 1e9;
  for (size_t i = 0; i < depth.size(); ++i) {
    if (labels.pixels[i] >= 0 && size_t(labels.pixels[i]) < items.size()) ++s.pixels_per_object[size_t(labels.pixels[i])];
    if (depth.pixels[i] > 0) {
      s.min_depth = std::min<double>(s.min_depth, depth.pixels[i]);
      s.max_depth = std::max<double>(s.max_depth, depth.pixels[i]);
    }
  }
  if (s.max_depth == 0) s.min_depth = 0;

  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  write_depth_png(depth, (dir / "depth.png").string(), 1.0);
  write_rgb_png(colorize_labels(labels), (dir / "labels.png").string());
  RgbImage color;
  if (!options.color_path.empty()) color = read_rgb_png(options.color_path);
  if (!color.empty() && (color.width != camera.width || color.height != camera.height))
    fail(SRP_E_INVALID_ARG, "--color " + options.color_path + " is " + std::to_string(color.width) + "x" +
                                std::to_string(color.height) + ", the scene's camera " + std::to_string(camera.width) +
                                "x" + std::to_string(camera.height));
  write_rgb_png(make_overlay(depth, labels, color.empty() ? nullptr : &color), (dir / "overlay.png").string());
  return s;
}

void print_summary(const RenderSummary& s) {
  std::printf("{\"out\": \"%s\", \"width\": %d, \"height\": %d, \"render_ms\": %.3f, \"depth_range_m\": [%.4f, %.4f], "
              "\"pixels_per_object\": [",
              s.out_dir.c_str(), s.width, s.height, s.milliseconds, s.min_depth, s.max_depth);
  for (size_t i = 0; i < s.pixels_per_object.size(); ++i) std::printf("%s%zu", i ? ", " : "", s.pixels_per_object[i]);
  std::printf("], \"files\": [\"depth.png\", \"labels.png\", \"overlay.png\"]}\n");
}

}  // namespace srp::cli
