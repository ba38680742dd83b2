// Segment detector benchmark (perceive/segment_detector.hpp): on every frame of a BOP dataset
// (default ../shared/data/ycbv-dev) the proposals against the GT visible boxes — coverage (a
// proposal with IoU >= 0.5), the right label top-scored or among the proposal's top-k, proposals
// per frame and seconds per frame, in total and per scene (video). Prints one JSON document.
// --overlays DIR writes each frame's proposals (JSON) and overlay picture there.
//   bench_segment [DATASET] [--top-k K] [--min-pixels P] [--concave-angle DEG] [--depth-jump J]
//                 [--normal-step S] [--overlays DIR]
#include "core/error.hpp"
#include "model/catalog.hpp"
#include "perceive/segment_detector.hpp"
#include "sim/bench_frames.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

using namespace srp;

namespace {

struct Tally {
  int targets = 0, covered = 0, top = 0, any = 0, proposals = 0, frames = 0;
  std::vector<double> seconds;
  void add(const std::vector<Detection>& found, const std::vector<Detection>& gt) {
    ++frames;
    proposals += int(found.size());
    for (const Detection& g : gt) {
      ++targets;
      bool cov = false, is_top = false, is_any = false;
      for (const Detection& d : found) {
        if (box_iou(d.box, g.box) < 0.5) continue;
        cov = true;
        is_top = is_top || d.best_label() == g.best_label();
        is_any = is_any || d.scores.count(g.best_label());
      }
      covered += cov, top += is_top, any += is_any;
    }
  }
  nlohmann::json to_json() const {
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    auto frac = [&](int n) { return targets ? double(n) / targets : 0.0; };
    return {{"frames", frames},
            {"targets", targets},
            {"coverage", frac(covered)},
            {"label_top1", frac(top)},
            {"label_in_top_k", frac(any)},
            {"proposals_per_frame", frames ? double(proposals) / frames : 0.0},
            {"median_seconds", s.empty() ? 0.0 : s[s.size() / 2]}};
  }
};

void write_overlay(const std::string& dir, const sim::BenchFrame& f, const SegmentResult& r) {
  std::filesystem::create_directories(dir);
  const std::string stem = dir + "/" + std::to_string(f.scene_id) + "_" + std::to_string(f.im_id);
  const RgbImage rgb = std::filesystem::exists(f.rgb_path) ? read_rgb_png(f.rgb_path) : RgbImage();
  write_rgb_png(proposals_overlay(r, f.depth, rgb.empty() ? nullptr : &rgb), stem + ".png");
  std::ofstream(stem + ".json") << proposals_to_json(r);
}

}  // namespace

int main(int argc, char** argv) {
  std::string dataset = std::string(SRP_SHARED_DATA) + "/ycbv-dev";
  SegmentOptions o;
  std::string overlays;
  for (int i = 1; i < argc; ++i) {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--top-k") && more) o.top_k = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--min-pixels") && more) o.min_pixels = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--concave-angle") && more) o.concave_angle_deg = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--depth-jump") && more) o.depth_jump = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--normal-step") && more) o.normal_step = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--overlays") && more) overlays = argv[++i];
    else if (argv[i][0] != '-') dataset = argv[i];
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  try {
    const Catalog catalog = load_catalog(dataset + "/models");
    const SegmentDetector detector(catalog, o);
    Tally all;
    std::map<int, Tally> per_scene;
    sim::for_each_bench_frame(dataset, {}, [&](const sim::BenchFrame& f) {
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<Detection> found;
      try {
        const SegmentResult r = detector.segment(f.depth, f.camera, f.camera_from_table);
        found = SegmentDetector::to_detections(r);
        if (!overlays.empty()) write_overlay(overlays, f, r);
      } catch (const Error& e) {
        std::fprintf(stderr, "scene %d image %d: %s\n", f.scene_id, f.im_id, e.what());
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      for (Tally* t : {&all, &per_scene[f.scene_id]}) {
        t->add(found, f.gt_boxes);
        t->seconds.push_back(s);
      }
    });
    nlohmann::json scenes = nlohmann::json::object();
    for (const auto& [id, t] : per_scene) scenes[std::to_string(id)] = t.to_json();
    const nlohmann::json out = {{"dataset", dataset}, {"top_k", o.top_k}, {"all", all.to_json()}, {"scenes", scenes}};
    std::printf("%s\n", out.dump(2).c_str());
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_segment: %s\n", e.what());
    return 1;
  }
  return 0;
}
