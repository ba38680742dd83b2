// srp estimate: DIGEST on one RGB-D frame from files.
//   srp estimate --catalog PATH|tableware --depth D.png --camera CAMERA.json
//                (--detections DET.json | --detector linemod|segment [detector options, cli/detector_args.hpp])
//                --count N [--rgb R.png] [--out SCENE.json] [--overlay OUT.png] [--detections-out DET.json]
//                [--proposals-out DIR]
//                [--mode 6dof|3dof] [--particles P] [--iterations I] [--seed S] [--threads T] [--budget S]
// CAMERA.json is a BOP camera file ({"fx", "fy", "cx", "cy", "width", "height", "depth_scale"}:
// depth_scale millimetres per PNG unit, 1 when absent). DET.json is a detections JSON file
// (perceive/detections.hpp); --detector linemod detects with templates rendered from the catalog
// (matched on colour + depth with --rgb, else on depth alone), --detector segment proposes objects
// from the depth above the table (--proposals-out DIR: proposals.json with the dropped ones and their
// reasons, proposals.png), --detections-out writes what either found.
// Prints each estimated object and how the estimate was found; the
// overlay draws each object's silhouette and label colour over the colour image (or the depth).
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/detector_args.hpp"
#include "cli/estimate_args.hpp"
#include "io/image_io.hpp"
#include "io/scene_json.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::cli {

namespace {

struct CameraFile {
  Camera camera;
  double depth_scale_mm = 1.0;
};

CameraFile read_camera_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(SRP_E_NOT_FOUND, path + ": no such camera file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    fail(SRP_E_FORMAT, path + ": not JSON (" + e.what() + ")");
  }
  auto number = [&](const char* key, bool required, double fallback) {
    if (!j.is_object() || !j.contains(key)) {
      if (required) fail(SRP_E_FORMAT, path + ": " + key + " is missing (a BOP camera file has fx, fy, cx, cy, width, height)");
      return fallback;
    }
    if (!j[key].is_number() || !std::isfinite(j[key].get<double>()))
      fail(SRP_E_FORMAT, path + ": " + key + " must be a finite number");
    return j[key].get<double>();
  };
  CameraFile c;
  c.camera.fx = number("fx", true, 0);
  c.camera.fy = number("fy", true, 0);
  c.camera.cx = number("cx", true, 0);
  c.camera.cy = number("cy", true, 0);
  c.camera.width = int(number("width", true, 0));
  c.camera.height = int(number("height", true, 0));
  c.depth_scale_mm = number("depth_scale", false, 1.0);
  if (!(c.camera.fx > 0) || !(c.camera.fy > 0) || c.camera.width <= 0 || c.camera.height <= 0 || !(c.depth_scale_mm > 0))
    fail(SRP_E_FORMAT, path + ": fx, fy, width, height and depth_scale must be > 0");
  return c;
}

// The segment detector's proposals for this frame; with --proposals-out, written there.
std::vector<Detection> segment_proposals(const Args& args, const Catalog& catalog, const CameraFile& cam,
                                         const DepthImage& depth, const RgbImage& rgb) {
  const SegmentDetector detector(catalog, segment_options_from_args(args));
  const auto t0 = std::chrono::steady_clock::now();
  const SegmentResult r = detector.segment(depth, cam.camera, std::nullopt);
  std::printf("segment: %zu proposals, %zu regions dropped, in %.2f s (table %s)\n", r.kept.size(), r.dropped.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              r.table_fitted ? "fitted to the depth" : "given");
  if (args.has("proposals-out")) {
    const std::filesystem::path dir = args.get("proposals-out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) fail(SRP_E_IO, "--proposals-out " + dir.string() + ": " + ec.message());
    std::ofstream out(dir / "proposals.json", std::ios::binary | std::ios::trunc);
    out << proposals_to_json(r);
    if (!out) fail(SRP_E_IO, (dir / "proposals.json").string() + " could not be written");
    write_rgb_png(proposals_overlay(r, depth, rgb.empty() ? nullptr : &rgb), (dir / "proposals.png").string());
    std::printf("proposals: %s, %s\n", (dir / "proposals.json").string().c_str(), (dir / "proposals.png").string().c_str());
  }
  if (r.kept.empty()) fail(SRP_E_NO_SOLUTION, "segment: no object proposals in the frame (--proposals-out shows why)");
  return SegmentDetector::to_detections(r);
}

}  // namespace

int cmd_estimate(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "estimate");
  for (const char* required : {"catalog", "depth", "camera", "count"})
    if (!args.has(required)) usage_fail(std::string("--") + required + " is required (srp estimate --help)");
  if (!args.positional().empty()) usage_fail("srp estimate takes options only, not '" + args.positional()[0] + "'");
  const DetectorKind kind = detector_kind(args);
  if ((kind != DetectorKind::None) == args.has("detections")) usage_fail("give exactly one of --detections and --detector");
  if (args.has("proposals-out") && kind != DetectorKind::Segment) usage_fail("--proposals-out needs --detector segment");
  const std::string catalog_path = args.get("catalog");
  const Catalog catalog = catalog_path == "tableware" ? make_tableware() : load_catalog(catalog_path);
  const CameraFile cam = read_camera_json(args.get("camera"));
  const DepthImage depth = read_depth_png(args.get("depth"), cam.depth_scale_mm);
  if (depth.width != cam.camera.width || depth.height != cam.camera.height)
    fail(SRP_E_INVALID_ARG, args.get("depth") + " is " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                ", the camera " + std::to_string(cam.camera.width) + "x" + std::to_string(cam.camera.height));
  RgbImage rgb;
  if (args.has("rgb")) {
    rgb = read_rgb_png(args.get("rgb"));
    if (rgb.width != depth.width || rgb.height != depth.height)
      fail(SRP_E_INVALID_ARG, "--rgb " + args.get("rgb") + " is not the depth image's size");
  }
  std::vector<Detection> detections;
  if (kind == DetectorKind::Segment) {
    detections = segment_proposals(args, catalog, cam, depth, rgb);
  } else if (kind == DetectorKind::Linemod) {
    const LinemodDetector detector = make_linemod_detector(args, catalog, cam.camera);
    const auto t0 = std::chrono::steady_clock::now();
    detections = detector.detect(depth, rgb.empty() ? nullptr : &rgb);
    std::printf("linemod: %zu detections in %.2f s (%s)\n", detections.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                rgb.empty() ? "depth normals only" : "colour gradients + depth normals");
  } else {
    detections = read_detections(args.get("detections"));
  }
  if (args.has("detections-out")) write_detections(detections, args.get("detections-out"));
  EstimateOptions options = estimate_options_from_args(args);
  options.progress = terminal_progress("estimating");
  const auto t0 = std::chrono::steady_clock::now();
  const EstimateResult r = estimate_scene(depth, cam.camera, catalog, detections, args.get_int("count", 1), options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  end_terminal_progress();

  for (const SceneObject& o : r.scene.objects) {
    const ObjectModel* m = catalog.find(o.object_id);
    const Eigen::Vector3d t = o.camera_from_object.translation();
    const Eigen::Quaterniond q(o.camera_from_object.linear());
    std::printf("%-10s id %3d  t = (%8.4f, %8.4f, %8.4f) m  q = (%.4f, %.4f, %.4f, %.4f)  score %.3f\n",
                m ? m->name.c_str() : "?", o.object_id, t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z(), o.score);
  }
  std::printf("%zu objects from %zu candidates; hypothesis %d of %zu won; %d object filters; %.2f s%s\n",
              r.scene.objects.size(), r.candidates.size(), r.best_hypothesis + 1, r.hypotheses.size(), r.filters_run,
              seconds, r.timed_out ? " (time budget reached)" : "");
  if (args.has("out")) {
    write_scene_json(r.scene, args.get("out"), catalog_path == "tableware" ? "" : catalog_path);
    std::printf("scene: %s\n", args.get("out").c_str());
  }
  if (args.has("overlay")) {
    std::vector<RenderItem> items;
    for (size_t i = 0; i < r.scene.objects.size(); ++i) {
      RenderItem item;
      item.mesh = &catalog.find(r.scene.objects[i].object_id)->mesh_at_lod(0);
      item.camera_from_object = r.scene.objects[i].camera_from_object.cast<float>();
      item.label = int32_t(i);
      items.push_back(item);
    }
    DepthImage rendered(depth.width, depth.height, 0.f);
    LabelImage labels(depth.width, depth.height, -1);
    make_renderer(RenderBackend::Cpu)->render(cam.camera, items.data(), items.size(), rendered.pixels.data(),
                                              labels.pixels.data());
    write_rgb_png(make_overlay(depth, labels, rgb.empty() ? nullptr : &rgb), args.get("overlay"));
    std::printf("overlay: %s\n", args.get("overlay").c_str());
  }
  return 0;
}

}  // namespace srp::cli
