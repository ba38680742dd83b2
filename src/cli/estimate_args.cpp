#include "cli/estimate_args.hpp"

#include "perceive/segment_detector.hpp"

#include "cli/help.hpp"
#include "cli/render_scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace srp::cli {

namespace {

bool stderr_is_terminal() { return ::isatty(2) == 1; }

}  // namespace

EstimateOptions estimate_options_from_args(const Args& args, PoseMode fallback_mode) {
  EstimateOptions o;
  if (args.has("config")) {
    const std::string c = args.get("config");
    if (c == "reference") o = reference_estimate_options();
    else if (c != "default") usage_fail("--config must be default or reference, got '" + c + "'");
  }
  o.mode = fallback_mode;
  if (args.has("mode")) {
    const std::string m = args.get("mode");
    if (m == "6dof") o.mode = PoseMode::SixDof;
    else if (m == "3dof" || m == "upright") o.mode = PoseMode::ThreeDof;
    else usage_fail("--mode must be 6dof or 3dof, got '" + m + "'");
  }
  o.particles = args.get_int("particles", o.particles);
  o.iterations = args.get_int("iterations", o.iterations);
  o.seed = uint64_t(args.get_int("seed", int(o.seed)));
  o.threads = args.get_int("threads", o.threads);
  o.time_budget_s = args.get_double("budget", o.time_budget_s);
  // Search tuning (estimator.hpp documents each).
  o.fine_particles = args.get_int("fine-particles", o.fine_particles);
  o.roi_side = args.get_int("roi-side", o.roi_side);
  o.coarse_roi_side = args.get_int("coarse-roi-side", o.coarse_roi_side);
  o.coarse_lod = args.get_int("coarse-lod", o.coarse_lod);
  o.coarse_fraction = args.get_double("coarse-fraction", o.coarse_fraction);
  o.fine_lod = args.get_int("fine-lod", o.fine_lod);
  o.min_box_span = args.get_double("min-box-span", o.min_box_span);
  o.refine_sweeps = args.get_int("refine-sweeps", o.refine_sweeps);
  // --label-top-k (cli/detector_args.hpp): the labels the detector keeps are the ones screened.
  o.label_top_k = args.get_int("label-top-k", args.get("detector") == "segment" ? SegmentOptions().top_k : o.label_top_k);
  if (args.has("renderer")) o.render_backend = parse_backend(args.get("renderer"), "--renderer");
  if (args.has("full-frame")) o.full_frame = true;
  if (args.has("no-turn-check")) o.turn_check = false;
  if (args.has("no-table-support")) o.table_support = false;
  o.timeout_returns_best = o.time_budget_s > 0;
  return o;
}

std::vector<OptionDoc> estimate_option_docs(const std::string& mode_default) {
  const EstimateOptions o;
  auto n = [](double v) { return num(v); };
  return {
      {"mode", "6dof|3dof", mode_default, "pose space: full 6-DoF, or upright on the table (3-DoF: x, y, yaw)"},
      {"particles", "P", n(o.particles), "particles per object filter"},
      {"iterations", "I", n(o.iterations), "filter iterations per hypothesis, split over its objects"},
      {"seed", "S", n(double(o.seed)), "random seed"},
      {"threads", "T", n(o.threads) + " (all cores)", "worker threads"},
      {"budget", "SECONDS", n(o.time_budget_s) + " s (no limit)", "time budget per frame; the best estimate so far when reached"},
      {"config", "default|reference", "default", "start from this configuration (reference: the paper's), then the options"},
      {"fine-particles", "P", n(o.fine_particles), "particles of the fine stage"},
      {"roi-side", "PX", n(o.roi_side) + " px", "fine region-of-interest sampling (long side)"},
      {"coarse-roi-side", "PX", n(o.coarse_roi_side) + " px", "coarse region-of-interest sampling (long side)"},
      {"coarse-lod", "K", n(o.coarse_lod), "mesh level of detail of the coarse stage (0: full mesh)"},
      {"coarse-fraction", "F", n(o.coarse_fraction), "fraction (0..1) of each object's iterations at the coarse level"},
      {"fine-lod", "K", n(o.fine_lod), "mesh level of detail of the fine stage and of the fixed objects"},
      {"renderer", "cpu|osmesa", "cpu", "renderer of the likelihood"},
      {"full-frame", "", "off", "render the whole frame with every fixed object per particle (slow)"},
      {"no-turn-check", "", "off", "skip the half-turn check of each pose"},
      {"no-table-support", "", "off", "no table-support prior in the filter's cost"},
      {"min-box-span", "F", n(o.min_box_span) + " (off)", "least fraction (0..1) of the detection box a pose's silhouette must reach"},
      {"refine-sweeps", "N", n(o.refine_sweeps), "scene refinement sweeps over the objects (0: off)"}};
}

std::function<bool(double)> terminal_progress(const std::string& label) {
  if (!stderr_is_terminal()) return nullptr;
  return [label, last = -1](double fraction) mutable {
    const int percent = int(fraction * 100 + 0.5);
    if (percent == last) return true;
    last = percent;
    char bar[31];
    for (int i = 0; i < 30; ++i) bar[i] = i < percent * 30 / 100 ? '#' : '.';
    bar[30] = '\0';
    std::fprintf(stderr, "\r[%s] %3d %%  %s", bar, percent, label.c_str());
    std::fflush(stderr);
    return true;
  };
}

void end_terminal_progress() {
  if (stderr_is_terminal()) std::fprintf(stderr, "\r%60s\r", "");
}

}  // namespace srp::cli
