// Renders a scene and writes depth.png (uint16, millimetres), labels.png (colour per object) and
// overlay.png into a folder: shared by `srp render` and `srp demo`.
#pragma once

#include "core/scene.hpp"
#include "model/catalog.hpp"
#include "render/renderer.hpp"

#include <string>
#include <vector>

namespace srp::cli {

struct RenderSceneOptions {
  RenderBackend backend = RenderBackend::Cpu;
  int lod = 0;
  std::string color_path;  // optional RGB image under the overlay
};

struct RenderSummary {
  std::string out_dir;
  int width = 0, height = 0;
  double milliseconds = 0;
  std::vector<size_t> pixels_per_object;  // visible pixels of each scene object
  double min_depth = 0, max_depth = 0;    // metres over covered pixels
};

// "cpu" or "osmesa"; anything else is SRP_E_INVALID_ARG naming `flag`.
RenderBackend parse_backend(const std::string& name, const std::string& flag = "--backend");
RenderSummary render_scene_to_files(const Scene& scene, const Catalog& catalog, const RenderSceneOptions& options,
                                    const std::string& out_dir);
void print_summary(const RenderSummary& summary);

}  // namespace srp::cli
