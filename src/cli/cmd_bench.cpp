// srp bench: DIGEST over a whole BOP dataset, writing the BOP results CSV that `srp eval` scores.
//   srp bench DATASET [--out RESULTS.csv (default srp_results.csv here)] [--detections FILE] [--scenes N] [--images K]
//             [--mode 6dof|3dof] [--particles P] [--iterations I] [--seed S] [--threads T] [--budget S]
// Per image of DATASET/test/<scene>/: the depth PNG, the camera (scene_camera.json; its cam_R_w2c /
// cam_t_w2c, when present, is the table pose), detections from FILE in the scene folder (default
// detections_gt.json, as `srp gen` writes it, keyed by image id; without it the GT visible boxes of
// scene_gt_info.json with visib_fract >= 0.1, or 100 visible pixels where the file has no
// visib_fract), and N_c = the image's GT instance count (the number
// of detections without scene_gt.json). The mode defaults to 3dof for sets whose dataset_info.json
// says "pose_mode": "upright", else 6dof. Each result row's time is its image's seconds.
// --detector linemod (cli/detector_args.hpp) detects instead, on rgb/ + depth (depth alone where an
// image has no rgb/ file), with one template set for the dataset's models and the first image's
// camera (every image must share it); DIGEST gets the N_c + E most confident boxes
// (--extra-detections E, default 0), and the detection recall against the GT visible boxes
// (IoU >= 0.5; the right label top-scored, or among the box's scores) is printed.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/detector_args.hpp"
#include "cli/estimate_args.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "model/catalog.hpp"
#include "sim/gt_detections.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

namespace srp::cli {

namespace fs = std::filesystem;

namespace {

PoseMode dataset_mode(const fs::path& dataset) {
  std::ifstream in(dataset / "dataset_info.json");
  if (!in) return PoseMode::SixDof;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.is_object() && j.value("pose_mode", "") == "upright") return PoseMode::ThreeDof;
  } catch (const nlohmann::json::exception&) {
  }
  return PoseMode::SixDof;
}

Detection to_detection(const std::array<double, 4>& bbox, int obj_id, double score) {
  Detection d;
  const int x0 = int(std::floor(bbox[0])), y0 = int(std::floor(bbox[1]));
  d.box = {x0, y0, std::max(1, int(std::ceil(bbox[0] + bbox[2])) - x0), std::max(1, int(std::ceil(bbox[1] + bbox[3])) - y0)};
  d.scores[obj_id] = std::max(0.0, score);
  return d;
}

// Detection recall against the GT visible boxes that `srp eval` counts as targets.
struct LinemodRecall {
  int targets = 0, top = 0, any = 0;
  void add(const std::vector<Detection>& found, const std::vector<BopGt>& gt, const std::vector<BopGtInfo>& info) {
    for (size_t k = 0; k < gt.size() && k < info.size(); ++k) {
      if (!counts_as_visible(info[k], 0.1) || info[k].bbox_visib[2] <= 0) continue;
      ++targets;
      const Box g{info[k].bbox_visib[0], info[k].bbox_visib[1], info[k].bbox_visib[2], info[k].bbox_visib[3]};
      bool is_top = false, is_any = false;
      for (const Detection& d : found) {
        if (box_iou(d.box, g) < 0.5) continue;
        is_top = is_top || d.best_label() == gt[k].obj_id;
        is_any = is_any || d.scores.count(gt[k].obj_id);
      }
      top += is_top, any += is_any;
    }
  }
};

}  // namespace

int cmd_bench(int argc, char** argv) {
  Args args(argc, argv, 2);
  std::set<std::string> known = estimate_option_names();
  known.insert({"out", "detections", "scenes", "images", "extra-detections"});
  const std::set<std::string> detector_flags = detector_option_names();
  known.insert(detector_flags.begin(), detector_flags.end());
  args.allow_only(known);
  const bool linemod = wants_linemod(args);
  const int extra_detections = args.get_int("extra-detections", 0);
  if (extra_detections < 0) fail(SRP_E_INVALID_ARG, "--extra-detections must be >= 0");
  std::optional<LinemodDetector> detector;
  LinemodRecall recall;
  std::vector<double> detect_seconds;
  if (args.positional().size() != 1)
    fail(SRP_E_INVALID_ARG, "usage: srp bench DATASET [--out RESULTS.csv] [--detections FILE] [--scenes N] [--images K]");
  const fs::path dataset = args.positional()[0];
  const fs::path out = args.get("out", "srp_results.csv");  // the dataset may be read-only
  const std::string det_file = args.get("detections", "detections_gt.json");
  const int max_scenes = args.get_int("scenes", 1 << 30), max_images = args.get_int("images", 1 << 30);
  if (!fs::is_directory(dataset / "test")) fail(SRP_E_NOT_FOUND, (dataset / "test").string() + ": no such folder (a BOP dataset)");
  const Catalog catalog = load_catalog((dataset / "models").string());
  const EstimateOptions base = estimate_options_from_args(args, dataset_mode(dataset));

  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(dataset / "test"))
    if (e.is_directory()) scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  if (int(scenes.size()) > max_scenes) scenes.resize(size_t(std::max(0, max_scenes)));

  std::vector<BopResult> results;
  std::vector<double> seconds;
  int images = 0, failures = 0;
  for (const fs::path& dir : scenes) {
    const int scene_id = std::stoi(dir.filename().string());
    const auto cameras = read_scene_camera((dir / "scene_camera.json").string());
    std::map<int, std::vector<BopGt>> gt;
    std::map<int, std::vector<BopGtInfo>> info;
    if (fs::exists(dir / "scene_gt.json")) gt = read_scene_gt((dir / "scene_gt.json").string());
    const bool have_dets = !linemod && fs::exists(dir / det_file);
    std::map<int, std::vector<sim::Detection>> dets;
    if (have_dets) dets = sim::read_detections_json((dir / det_file).string());
    else if (fs::exists(dir / "scene_gt_info.json")) info = read_scene_gt_info((dir / "scene_gt_info.json").string());
    else if (!linemod) fail(SRP_E_NOT_FOUND, (dir / det_file).string() + ": no detections (nor scene_gt_info.json for GT boxes)");
    int done = 0;
    for (const auto& [im, cam] : cameras) {
      if (done++ >= max_images) break;
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", im);
      const DepthImage depth = read_depth_png((dir / "depth" / name).string(), cam.depth_scale);
      Camera camera = cam.camera;
      camera.width = depth.width;
      camera.height = depth.height;
      std::vector<Detection> detections;
      const int gt_count = gt.count(im) ? int(gt[im].size()) : 0;  // 0: unknown (no scene_gt.json)
      if (linemod) {
        if (!detector) detector = make_linemod_detector(args, catalog, camera);
        const Camera& k = detector->camera();
        if (k.fx != camera.fx || k.fy != camera.fy || k.cx != camera.cx || k.cy != camera.cy || k.width != camera.width ||
            k.height != camera.height)
          fail(SRP_E_INVALID_ARG, "scene " + std::to_string(scene_id) + " image " + std::to_string(im) +
                                      ": its camera differs from the first image's, which the LINEMOD templates were made for");
        const fs::path rgb_path = dir / "rgb" / name;
        const RgbImage rgb = fs::exists(rgb_path) ? read_rgb_png(rgb_path.string()) : RgbImage();
        const auto t0 = std::chrono::steady_clock::now();
        detections = detector->detect(depth, rgb.empty() ? nullptr : &rgb);
        detect_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        recall.add(detections, gt[im], info[im]);
        std::stable_sort(detections.begin(), detections.end(),
                         [](const Detection& a, const Detection& b) { return a.best_score() > b.best_score(); });
        if (gt_count > 0 && detections.size() > size_t(gt_count + extra_detections))
          detections.resize(size_t(gt_count + extra_detections));
      } else if (have_dets) {
        for (const auto& d : dets[im]) detections.push_back(to_detection(d.bbox, d.obj_id, d.score));
      } else {
        const auto& g = gt[im];
        const auto& inf = info[im];
        for (size_t k = 0; k < g.size() && k < inf.size(); ++k) {
          // The targets `srp eval` counts; files without visib_fract (YCB-V dev) score by pixel count.
          if (!counts_as_visible(inf[k], 0.1) || inf[k].bbox_visib[2] <= 0) continue;
          const double score = inf[k].visib_fract_known ? inf[k].visib_fract
                                                        : 0.5 + 0.4 * std::min(1.0, inf[k].px_count_visib / 20000.0);
          detections.push_back(to_detection({double(inf[k].bbox_visib[0]), double(inf[k].bbox_visib[1]),
                                             double(inf[k].bbox_visib[2]), double(inf[k].bbox_visib[3])},
                                            g[k].obj_id, score));
        }
      }
      const int count = gt_count > 0 ? gt_count : int(detections.size());
      EstimateOptions o = base;
      if (cam.camera_from_world) o.camera_from_table = cam.camera_from_world;
      o.progress = terminal_progress("scene " + std::to_string(scene_id) + " image " + std::to_string(im));
      const auto t0 = std::chrono::steady_clock::now();
      try {
        if (detections.empty() || count < 1) fail(SRP_E_NO_SOLUTION, "no detections");
        const EstimateResult r = estimate_scene(depth, camera, catalog, detections, std::min(count, 64), o);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        seconds.push_back(s);
        for (const SceneObject& obj : r.scene.objects)
          results.push_back({scene_id, im, obj.object_id, obj.score, obj.camera_from_object, s});
      } catch (const Error& e) {
        if (e.code() == SRP_E_INVALID_ARG || e.code() == SRP_E_NOT_FOUND) throw;
        end_terminal_progress();
        std::fprintf(stderr, "scene %d image %d: %s\n", scene_id, im, e.what());
        ++failures;
      }
      end_terminal_progress();
      ++images;
    }
  }
  write_results_csv(results, out.string());
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  std::printf("%d images (%d without a result), %zu objects estimated, median %.2f s per image -> %s\n", images, failures,
              results.size(), sorted.empty() ? 0.0 : sorted[sorted.size() / 2], out.string().c_str());
  if (linemod) {
    std::sort(detect_seconds.begin(), detect_seconds.end());
    std::printf("linemod: median %.2f s per detection; recall %d/%d with the right label top-scored, %d/%d with it "
                "among the box's scores (GT visible boxes, IoU >= 0.5)\n",
                detect_seconds.empty() ? 0.0 : detect_seconds[detect_seconds.size() / 2], recall.top, recall.targets,
                recall.any, recall.targets);
  }
  std::string subset;
  if (args.has("scenes")) subset += " --scenes " + args.get("scenes");
  if (args.has("images")) subset += " --images " + args.get("images");
  std::printf("score it: srp eval %s %s%s\n", dataset.string().c_str(), out.string().c_str(), subset.c_str());
  return 0;
}

}  // namespace srp::cli
