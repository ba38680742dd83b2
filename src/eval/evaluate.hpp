// Scores a BOP results CSV against a BOP dataset (srp gen's output or any BOP dataset with depth):
//  - targets: every GT instance with visib_fract >= min_visib_fract (io/bop.hpp counts_as_visible:
//    at least 100 visible pixels where the dataset gives no visib_fract);
//  - matching: per image and object id, estimates in decreasing score order (at most as many as
//    there are GT instances of that id) each take the unmatched GT instance with the smallest
//    MSSD; unmatched targets count as failures for every threshold. (The BOP toolkit re-matches
//    per threshold; for one estimate per object, the usual case here, the two agree.)
//  - the paper's grid: fraction of targets with translation error <= Δt and symmetry-aware
//    rotation error <= Δθ, Δt in {1, 2, 3, 4} cm, Δθ in {10, 20, 30, 45}°;
//  - BOP19's recalls: MSSD < τ·diameter, τ = 0.05 … 0.50; MSPD < τ·(width/640) px, τ = 5 … 50;
//    VSD (δ = 15 mm, τ = 0.05 … 0.50 of the diameter) < θ, θ = 0.05 … 0.50; each averaged over its
//    thresholds (AR_VSD, AR_MSSD, AR_MSPD), AR = their mean;
//  - run time: the CSV's time per image (BOP: the same for all rows of an image), summed per scene.
#pragma once

#include "core/pose.hpp"

#include <nlohmann/json_fwd.hpp>
#include <map>
#include <string>
#include <vector>

namespace srp::eval {

struct EvalOptions {
  double min_visib_fract = 0.1;
  // Score only the first max_scenes scene folders (by id) and their first max_images images (by
  // id): the subset `srp bench --scenes N --images K` estimated. Rows outside it are errors.
  int max_scenes = 1 << 30, max_images = 1 << 30;
  double vsd_delta = 0.015;  // metres
  // Where the symmetries come from: the dataset's models_info.json (default); a file in the same
  // format whose entries replace those objects' annotation (model/bop_symmetries.hpp); or the
  // meshes' own geometric symmetries (model/geometric_symmetry.hpp, at this tolerance).
  enum class Symmetries { Annotated, File, Geometric } symmetries = Symmetries::Annotated;
  std::string symmetry_file;
  double symmetry_tolerance = 0.005;  // metres
  int render_threads = 0;    // 0 = all cores
  // A BOP targets file (test_targets_bop19.json; io/bop.hpp BopTarget), or empty for none: only its
  // images are scored, in each only the listed objects' visible instances are targets, and at most
  // inst_count estimates of each object are matched. Images outside it may have CSV rows (ignored).
  std::string targets_file;
};

struct InstanceEval {
  int scene_id = 0, im_id = 0, obj_id = 0, gt_index = 0;
  double visib_fract = -1;  // -1 (JSON null) when the dataset gives neither it nor the pixel counts
  bool matched = false;
  double score = 0;
  double te = -1, re_deg = -1;  // -1 when unmatched
  double mssd = -1, mspd = -1;  // metres, pixels
  std::vector<double> vsd;      // one per VSD τ, empty when unmatched
  double diameter = 0;
};

struct EvalReport {
  std::vector<double> grid_dt{0.01, 0.02, 0.03, 0.04};
  std::vector<double> grid_dtheta_deg{10, 20, 30, 45};
  std::vector<std::vector<double>> grid;  // [dt][dtheta] recall
  double ar_vsd = 0, ar_mssd = 0, ar_mspd = 0, ar = 0;
  int targets = 0, matched = 0, estimates = 0;
  int images = 0, images_timed = 0;
  double time_per_image_median = -1, time_per_image_mean = -1;  // seconds; -1 = no times
  double time_per_scene_median = -1;
  std::vector<InstanceEval> instances;
  std::string targets_source = "visible instances";  // or "file PATH" (EvalOptions::targets_file)
  std::string symmetries = "annotated";  // "annotated" (models_info), "file PATH", "geometric (T mm)"
  std::map<int, std::string> object_symmetry;  // per object id: "none", "continuous", "discrete (N)"
};

// Throws srp::Error naming the file, line and field: a missing dataset file (SRP_E_NOT_FOUND),
// malformed rows (SRP_E_FORMAT, from the CSV reader), a row naming an unknown scene, image or
// object id (SRP_E_INVALID_ARG, with its CSV line).
EvalReport evaluate(const std::string& dataset_dir, const std::string& results_csv, const EvalOptions& options = {});

std::string format_report(const EvalReport& report);  // a table for people
nlohmann::json report_to_json(const EvalReport& report, bool per_instance = true);

}  // namespace srp::eval
