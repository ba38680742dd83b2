// The frames of a BOP dataset with their detections (see bench_frames.hpp).
#include "sim/bench_frames.hpp"

#include "core/error.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "sim/gt_detections.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace srp::sim {

namespace fs = std::filesystem;

namespace {

srp::Detection to_detection(const std::array<double, 4>& bbox, int obj_id, double score) {
  srp::Detection d;
  const int x0 = int(std::floor(bbox[0])), y0 = int(std::floor(bbox[1]));
  d.box = {x0, y0, std::max(1, int(std::ceil(bbox[0] + bbox[2])) - x0), std::max(1, int(std::ceil(bbox[1] + bbox[3])) - y0)};
  d.scores[obj_id] = std::max(0.0, score);
  return d;
}

// The GT visible boxes that `srp eval` counts as targets; files without visib_fract (YCB-V dev)
// score by pixel count.
std::vector<srp::Detection> gt_box_detections(const std::vector<BopGt>& gt, const std::vector<BopGtInfo>& info) {
  std::vector<srp::Detection> out;
  for (size_t k = 0; k < gt.size() && k < info.size(); ++k) {
    if (!counts_as_visible(info[k], 0.1) || info[k].bbox_visib[2] <= 0) continue;
    const double score = info[k].visib_fract_known ? info[k].visib_fract
                                                   : 0.5 + 0.4 * std::min(1.0, info[k].px_count_visib / 20000.0);
    const auto& b = info[k].bbox_visib;
    out.push_back(to_detection({double(b[0]), double(b[1]), double(b[2]), double(b[3])}, gt[k].obj_id, score));
  }
  return out;
}

// DATASET/test's scene folders in name order, the first max_scenes.
std::vector<fs::path> scene_dirs(const std::string& dataset, const BenchFrameOptions& options) {
  const fs::path test = fs::path(dataset) / "test";
  if (!fs::is_directory(test)) fail(SRP_E_NOT_FOUND, test.string() + ": no such folder (a BOP dataset)");
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(test))
    if (e.is_directory()) scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  if (int(scenes.size()) > options.max_scenes) scenes.resize(size_t(std::max(0, options.max_scenes)));
  return scenes;
}

}  // namespace

int count_bench_frames(const std::string& dataset, const BenchFrameOptions& options) {
  int n = 0;
  for (const fs::path& dir : scene_dirs(dataset, options))
    n += int(std::min<size_t>(read_scene_camera((dir / "scene_camera.json").string()).size(), size_t(std::max(0, options.max_images))));
  return n;
}

bool dataset_is_upright(const std::string& dataset) {
  std::ifstream in(fs::path(dataset) / "dataset_info.json");
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() && j.value("pose_mode", "") == "upright";
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

void for_each_bench_frame(const std::string& dataset, const BenchFrameOptions& options,
                          const std::function<void(const BenchFrame&)>& visit) {
  for (const fs::path& dir : scene_dirs(dataset, options)) {
    int scene_id = 0;
    try {
      scene_id = std::stoi(dir.filename().string());
    } catch (const std::exception&) {
      fail(SRP_E_FORMAT, dir.string() + ": a scene folder's name must be its number");
    }
    const auto cameras = read_scene_camera((dir / "scene_camera.json").string());
    std::map<int, std::vector<BopGt>> gt;
    std::map<int, std::vector<BopGtInfo>> info;
    if (fs::exists(dir / "scene_gt.json")) gt = read_scene_gt((dir / "scene_gt.json").string());
    const fs::path det_path = dir / options.detections_file;
    const bool have_dets = fs::exists(det_path);
    std::map<int, std::vector<Detection>> dets;
    if (fs::exists(dir / "scene_gt_info.json")) info = read_scene_gt_info((dir / "scene_gt_info.json").string());
    if (have_dets) dets = read_detections_json(det_path.string());
    else if (info.empty()) fail(SRP_E_NOT_FOUND, det_path.string() + ": no detections (nor scene_gt_info.json for GT boxes)");
    int done = 0;
    for (const auto& [im, cam] : cameras) {
      if (done++ >= options.max_images) break;
      char name[32];
      std::snprintf(name, sizeof name, "%06d.png", im);
      BenchFrame frame;
      frame.scene_id = scene_id;
      frame.im_id = im;
      frame.depth = read_depth_png((dir / "depth" / name).string(), cam.depth_scale);
      frame.camera = cam.camera;
      frame.camera.width = frame.depth.width;
      frame.camera.height = frame.depth.height;
      frame.camera_from_table = cam.camera_from_world;
      frame.gt_boxes = gt_box_detections(gt[im], info[im]);
      frame.rgb_path = (dir / "rgb" / name).string();
      if (have_dets) {
        for (const auto& d : dets[im]) frame.detections.push_back(to_detection(d.bbox, d.obj_id, d.score));
      } else {
        frame.detections = frame.gt_boxes;
      }
      frame.target_count_from_gt = gt.count(im) > 0;
      frame.target_count = frame.target_count_from_gt ? int(gt[im].size()) : int(frame.detections.size());
      visit(frame);
    }
  }
}

}  // namespace srp::sim
