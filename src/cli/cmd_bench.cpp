// srp bench: DIGEST over a whole BOP dataset, writing the BOP results CSV that `srp eval` scores and
// beside it test_targets_bop19.json (BOP's targets file for the images estimated, which the BOP
// toolkit needs); `srp bench --help` (cli/help.cpp) lists the options. --method NAME names the CSV
// the BOP way, NAME_DATASET-test.csv.
// The frames, their detections (FILE in each scene folder, default detections_gt.json, else the GT
// visible boxes) and N_c (the image's GT instance count) as sim/bench_frames.hpp reads them. The
// mode defaults to 3dof for sets whose dataset_info.json says "pose_mode": "upright", else 6dof.
// Each result row's time is its image's seconds.
// --detector linemod (cli/detector_args.hpp) detects instead, on rgb/ + depth (depth alone where an
// image has no rgb/ file), with one template set for the dataset's models and the first image's
// camera (every image must share it); DIGEST gets the N_c + E most confident boxes
// (--extra-detections E, default 0), and the detection recall against the GT visible boxes
// (IoU >= 0.5; the right label top-scored, or among the box's scores) is printed.
// --detector segment proposes objects instead (perceive/segment_detector.hpp; rgb/ is not needed),
// the frame's table pose when scene_camera.json gives one; its box coverage (a proposal with
// IoU >= 0.5, any label) and label recall are printed the same way. --score SYMMETRIES scores the
// CSV at the end (`srp eval`, symmetries "annotated" or "geometric") and prints the recall within
// 2 cm / 20 degrees next to the detection recall.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/detector_args.hpp"
#include "cli/estimate_args.hpp"
#include "eval/evaluate.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "model/catalog.hpp"
#include "sim/bench_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

namespace srp::cli {

namespace fs = std::filesystem;

namespace {

// Detection recall against the GT visible boxes that `srp eval` counts as targets.
struct DetectionRecall {
  int targets = 0, covered = 0, top = 0, any = 0;
  void add(const std::vector<Detection>& found, const std::vector<Detection>& gt_boxes) {
    for (const Detection& g : gt_boxes) {
      ++targets;
      const int id = g.best_label();
      bool cov = false, is_top = false, is_any = false;
      for (const Detection& d : found) {
        if (box_iou(d.box, g.box) < 0.5) continue;
        cov = true;
        is_top = is_top || d.best_label() == id;
        is_any = is_any || d.scores.count(id);
      }
      covered += cov, top += is_top, any += is_any;
    }
  }
};

// The built-in detector --detector names, made on the first frame (LINEMOD's templates need its
// camera, which every later frame must share).
struct BenchDetector {
  DetectorKind kind = DetectorKind::None;
  std::optional<LinemodDetector> linemod;
  std::optional<SegmentDetector> segment;

  std::vector<Detection> detect(const Args& args, const Catalog& catalog, const sim::BenchFrame& f) {
    if (kind == DetectorKind::Segment) {
      if (!segment) segment.emplace(catalog, segment_options_from_args(args));
      try {
        return SegmentDetector::to_detections(segment->segment(f.depth, f.camera, f.camera_from_table));
      } catch (const Error& e) {
        if (e.code() != SRP_E_NO_SOLUTION) throw;
        std::fprintf(stderr, "scene %d image %d: %s\n", f.scene_id, f.im_id, e.what());
        return {};
      }
    }
    if (!linemod) linemod = make_linemod_detector(args, catalog, f.camera);
    const Camera& k = linemod->camera();
    if (k.fx != f.camera.fx || k.fy != f.camera.fy || k.cx != f.camera.cx || k.cy != f.camera.cy ||
        k.width != f.camera.width || k.height != f.camera.height)
      fail(SRP_E_INVALID_ARG, "scene " + std::to_string(f.scene_id) + " image " + std::to_string(f.im_id) +
                                  ": its camera differs from the first image's, which the LINEMOD templates were made for");
    const RgbImage rgb = fs::exists(f.rgb_path) ? read_rgb_png(f.rgb_path) : RgbImage();
    return linemod->detect(f.depth, rgb.empty() ? nullptr : &rgb);
  }
};

// --score: the CSV scored as `srp eval` would, and the recall within 2 cm / 20 degrees printed.
void print_pose_recall(const Args& args, const fs::path& dataset, const fs::path& csv, const fs::path& targets) {
  eval::EvalOptions o;
  const std::string what = args.get("score");
  if (what == "geometric") o.symmetries = eval::EvalOptions::Symmetries::Geometric;
  else if (what != "annotated") usage_fail("--score must be annotated or geometric, got '" + what + "'");
  o.max_scenes = args.get_int("scenes", o.max_scenes);
  o.max_images = args.get_int("images", o.max_images);
  o.targets_file = targets.string();
  const eval::EvalReport r = eval::evaluate(dataset.string(), csv.string(), o);
  std::printf("pose recall within 2 cm / 20 deg (%s symmetries): %.3f of %d targets; AR %.3f (MSSD %.3f)\n",
              what.c_str(), r.grid[1][1], r.targets, r.ar, r.ar_mssd);
}

// --out, or with --method the BOP name METHOD_DATASET-test.csv inside --out (a folder, default .).
fs::path results_path(const Args& args, const fs::path& dataset) {
  if (!args.has("method")) return args.get("out", "srp_results.csv");  // the dataset may be read-only
  const std::string method = args.get("method");
  if (method.empty() || method.find_first_of("_/ ") != std::string::npos)
    usage_fail("--method: a BOP method name has no '_', '/' or space, got '" + method + "'");
  std::string name = fs::absolute(dataset).lexically_normal().filename().string();
  if (name.empty()) name = fs::absolute(dataset).lexically_normal().parent_path().filename().string();
  const fs::path dir = args.get("out", ".");
  fs::create_directories(dir);
  return dir / (method + "_" + name + "-test.csv");
}

// "m:ss" (or "h:mm:ss").
std::string clock_text(double seconds) {
  const long s = long(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

// One stderr line per image: "image i of N (scene S, image M): T elapsed, ETA E" (ETA from the mean
// time of the images done); the image's search progress bar beneath it on a terminal.
struct BenchProgress {
  int total = 0, done = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  void begin_image(int scene_id, int im_id) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string eta = done == 0 ? "--" : clock_text(elapsed / done * (total - done));
    std::fprintf(stderr, "image %d of %d (scene %d, image %d): %s elapsed, ETA %s\n", done + 1, total, scene_id, im_id,
                 clock_text(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
  }
  void end_image() { ++done; }
};

// test_targets_bop19.json: per image estimated, each object's GT instances that `srp eval` counts as
// targets (the GT visible boxes); images without scene_gt_info.json have none.
void add_targets(const sim::BenchFrame& f, std::vector<BopTarget>& targets) {
  std::map<int, int> per_object;
  for (const Detection& g : f.gt_boxes) ++per_object[g.best_label()];
  for (const auto& [obj_id, n] : per_object) targets.push_back({f.scene_id, f.im_id, obj_id, n});
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "bench");
  BenchDetector detector;
  detector.kind = detector_kind(args);
  const int extra_detections = args.get_int("extra-detections", 0);
  if (extra_detections < 0) usage_fail("--extra-detections must be >= 0");
  DetectionRecall recall;
  std::vector<double> detect_seconds;
  if (args.positional().size() != 1) usage_fail("expected one argument: srp bench DATASET [options]");
  const fs::path dataset = args.positional()[0];
  const fs::path out = results_path(args, dataset);
  if (!fs::is_directory(dataset / "test")) fail(SRP_E_NOT_FOUND, (dataset / "test").string() + ": no such folder (a BOP dataset)");
  const Catalog catalog = load_catalog((dataset / "models").string());
  const EstimateOptions base =
      estimate_options_from_args(args, sim::dataset_is_upright(dataset.string()) ? PoseMode::ThreeDof : PoseMode::SixDof);
  sim::BenchFrameOptions frames;
  frames.detections_file = args.get("detections", "detections_gt.json");
  frames.max_scenes = args.get_int("scenes", frames.max_scenes);
  frames.max_images = args.get_int("images", frames.max_images);

  std::vector<BopResult> results;
  std::vector<BopTarget> targets;
  std::vector<double> seconds;
  int images = 0, failures = 0;
  BenchProgress progress;
  progress.total = sim::count_bench_frames(dataset.string(), frames);
  sim::for_each_bench_frame(dataset.string(), frames, [&](const sim::BenchFrame& f) {
    progress.begin_image(f.scene_id, f.im_id);
    add_targets(f, targets);
    std::vector<Detection> detections = f.detections;
    int count = f.target_count;
    if (detector.kind != DetectorKind::None) {
      const auto t0 = std::chrono::steady_clock::now();
      detections = detector.detect(args, catalog, f);
      detect_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      recall.add(detections, f.gt_boxes);
      std::stable_sort(detections.begin(), detections.end(),
                       [](const Detection& a, const Detection& b) { return a.best_score() > b.best_score(); });
      if (f.target_count_from_gt && detections.size() > size_t(count + extra_detections))
        detections.resize(size_t(count + extra_detections));
      if (!f.target_count_from_gt) count = int(detections.size());  // N_c from the detector's own boxes
    }
    EstimateOptions o = base;
    if (f.camera_from_table) o.camera_from_table = f.camera_from_table;
    o.progress = terminal_progress("  scene " + std::to_string(f.scene_id) + " image " + std::to_string(f.im_id));
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (detections.empty() || count < 1) fail(SRP_E_NO_SOLUTION, "no detections");
      const EstimateResult r = estimate_scene(f.depth, f.camera, catalog, detections, std::min(count, 64), o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      seconds.push_back(s);
      for (const SceneObject& obj : r.scene.objects)
        results.push_back({f.scene_id, f.im_id, obj.object_id, obj.score, obj.camera_from_object, s});
    } catch (const Error& e) {
      if (e.code() == SRP_E_INVALID_ARG || e.code() == SRP_E_NOT_FOUND) throw;
      end_terminal_progress();
      std::fprintf(stderr, "scene %d image %d: %s\n", f.scene_id, f.im_id, e.what());
      ++failures;
    }
    end_terminal_progress();
    progress.end_image();
    ++images;
  });
  write_results_csv(results, out.string());
  const fs::path targets_path = out.parent_path() / "test_targets_bop19.json";
  write_bop_targets(targets, targets_path.string());
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  std::printf("%d images (%d without a result), %zu objects estimated, median %.2f s per image -> %s\n", images, failures,
              results.size(), sorted.empty() ? 0.0 : sorted[sorted.size() / 2], out.string().c_str());
  if (detector.kind != DetectorKind::None) {
    std::sort(detect_seconds.begin(), detect_seconds.end());
    std::printf("%s: median %.2f s per detection; detection recall (GT visible boxes, IoU >= 0.5): %d/%d boxes, "
                "%d/%d with the right label top-scored, %d/%d with it among the box's scores\n",
                detector.kind == DetectorKind::Segment ? "segment" : "linemod",
                detect_seconds.empty() ? 0.0 : detect_seconds[detect_seconds.size() / 2], recall.covered,
                recall.targets, recall.top, recall.targets, recall.any, recall.targets);
  }
  std::string subset;
  if (args.has("scenes")) subset += " --scenes " + args.get("scenes");
  if (args.has("images")) subset += " --images " + args.get("images");
  if (args.has("score")) print_pose_recall(args, dataset, out, targets_path);
  std::printf("BOP targets of these images: %s\n", targets_path.string().c_str());
  std::printf("score it: srp eval %s %s%s --targets %s\n", dataset.string().c_str(), out.string().c_str(), subset.c_str(),
              targets_path.string().c_str());
  return 0;
}

}  // namespace srp::cli
