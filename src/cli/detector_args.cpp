#include "cli/detector_args.hpp"

#include "cli/estimate_args.hpp"
#include "cli/help.hpp"

#include <chrono>
#include <cstdio>

namespace srp::cli {

std::vector<OptionDoc> detector_option_docs() {
  const LinemodOptions o;
  const std::string distances = num(o.views.min_distance) + ":" + num(o.views.max_distance) + ":" + num(o.views.num_distances);
  const SegmentOptions so;
  return {{"detector", "linemod|segment", "none (--detections)",
           "linemod: LINEMOD templates rendered from the catalog's meshes; segment: object proposals from the "
           "frame's geometry above the table, labelled by extent"},
          {"label-top-k", "K", num(so.top_k) + " with --detector segment, else 1",
           "catalog labels kept per proposal and screened by DIGEST (1 = the argmax label; 1..64)"},
          {"detector-cache", "FILE", "none (built each run)", "load the templates from FILE, or build them and write FILE"},
          {"detector-views", "V", num(o.views.view_points), "template viewpoints on the sphere"},
          {"detector-rolls", "R", num(o.views.in_plane_steps), "in-plane rolls per viewpoint"},
          {"detector-distances", "MIN:MAX:N", distances + " (metres, count)", "template camera distances"},
          {"match-threshold", "P", num(o.match_threshold) + " %", "LINEMOD similarity threshold, percent (0..100]"},
          {"max-detections", "K", num(o.max_detections), "detections kept per image"}};
}

DetectorKind detector_kind(const Args& args) {
  if (!args.has("detector")) return DetectorKind::None;
  const std::string v = args.get("detector");
  if (v == "linemod") return DetectorKind::Linemod;
  if (v == "segment") return DetectorKind::Segment;
  usage_fail("--detector must be linemod or segment (the built-in detectors), got '" + v + "'");
  return DetectorKind::None;
}

SegmentOptions segment_options_from_args(const Args& args) {
  SegmentOptions o;
  o.top_k = args.get_int("label-top-k", o.top_k);
  o.seed = uint64_t(args.get_int("seed", int(o.seed)));
  check_segment_options(o, "--detector segment: ");
  return o;
}

LinemodOptions linemod_options_from_args(const Args& args) {
  LinemodOptions o;
  o.views.view_points = args.get_int("detector-views", o.views.view_points);
  o.views.in_plane_steps = args.get_int("detector-rolls", o.views.in_plane_steps);
  if (args.has("detector-distances")) {
    const std::string v = args.get("detector-distances");
    double lo = 0, hi = 0;
    int n = 0;
    char tail = 0;
    if (std::sscanf(v.c_str(), "%lf:%lf:%d%c", &lo, &hi, &n, &tail) != 3)
      usage_fail("--detector-distances expects MIN:MAX:N (metres, count), got '" + v + "'");
    o.views.min_distance = lo, o.views.max_distance = hi, o.views.num_distances = n;
  }
  o.match_threshold = args.get_double("match-threshold", o.match_threshold);
  o.max_detections = args.get_int("max-detections", o.max_detections);
  o.threads = args.get_int("threads", o.threads);
  check_linemod_options(o, "--detector options: ");
  return o;
}

LinemodDetector make_linemod_detector(const Args& args, const Catalog& catalog, const Camera& camera) {
  const LinemodOptions options = linemod_options_from_args(args);
  const std::string cache = args.get("detector-cache");
  bool from_cache = false;
  const auto t0 = std::chrono::steady_clock::now();
  LinemodDetector d =
      LinemodDetector::load_or_build(cache, catalog, camera, options, terminal_progress("LINEMOD templates"), &from_cache);
  end_terminal_progress();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("linemod: %d templates of %d objects %s in %.1f s%s%s\n", d.num_templates(), d.num_classes(),
              from_cache ? "loaded" : "built", s, cache.empty() ? "" : from_cache ? " from " : " -> ", cache.c_str());
  return d;
}

}  // namespace srp::cli
