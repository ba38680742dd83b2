// BOP datasets (https://bop.felk.cvut.cz, "BOP toolkit" conventions): scene_camera.json,
// scene_gt.json, scene_gt_info.json per scene folder, and the results CSV of the BOP challenge.
// Units: files are in millimetres, everything in memory is in metres.
#pragma once

#include "core/camera.hpp"
#include "core/pose.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace srp {

struct BopCamera {
  Camera camera;              // cam_K; width/height from "width"/"height" when present, else 0
  double depth_scale = 1.0;   // depth PNG value * depth_scale = millimetres
  std::optional<Pose> camera_from_world;  // cam_R_w2c / cam_t_w2c when present (world = table)
};

struct BopGt {
  int obj_id = 0;
  Pose camera_from_model = Pose::Identity();  // metres
};

struct BopGtInfo {
  std::array<int, 4> bbox_obj{-1, -1, -1, -1};    // x, y, w, h
  std::array<int, 4> bbox_visib{-1, -1, -1, -1};
  int px_count_all = 0, px_count_valid = 0, px_count_visib = 0;
  double visib_fract = 0;
  bool visib_fract_known = false;  // given, or derived from px_count_all (YCB-V dev has neither)
};

// Whether a GT instance is a target: visib_fract >= min_visib_fract, or, where the file gives no
// visib_fract (nor px_count_all to derive it), at least 100 visible pixels.
bool counts_as_visible(const BopGtInfo& info, double min_visib_fract);

// Keyed by image id. Each throws srp::Error naming the file and key on malformed input.
std::map<int, BopCamera> read_scene_camera(const std::string& path);
std::map<int, std::vector<BopGt>> read_scene_gt(const std::string& path);
std::map<int, std::vector<BopGtInfo>> read_scene_gt_info(const std::string& path);
void write_scene_camera(const std::map<int, BopCamera>& cameras, const std::string& path);
void write_scene_gt(const std::map<int, std::vector<BopGt>>& gt, const std::string& path);
void write_scene_gt_info(const std::map<int, std::vector<BopGtInfo>>& info, const std::string& path);

// One row of a BOP results CSV: scene_id,im_id,obj_id,score,R,t,time with R row-major
// space-separated, t in millimetres space-separated, time in seconds (-1 when unknown).
struct BopResult {
  int scene_id = 0, im_id = 0, obj_id = 0;
  double score = 0;
  Pose camera_from_model = Pose::Identity();  // metres
  double time = -1;
};

std::vector<BopResult> read_results_csv(const std::string& path);
void write_results_csv(const std::vector<BopResult>& results, const std::string& path);

// One entry of a BOP targets file (test_targets_bop19.json: a JSON array of these objects): an
// image and an object id in it with its number of target instances, which is also how many of
// that object's estimates in the image are scored.
struct BopTarget {
  int scene_id = 0, im_id = 0, obj_id = 0, inst_count = 0;
};
std::vector<BopTarget> read_bop_targets(const std::string& path);
void write_bop_targets(const std::vector<BopTarget>& targets, const std::string& path);

}  // namespace srp
