// DIGEST estimation benchmark: seconds per scene and accuracy (Δt ≤ 2 cm, Δθ ≤ 20°, symmetry-aware)
// on synthetic 4-object tabletop scenes and, when ../shared/data/ycbv-dev exists, on real YCB-Video
// frames with ground-truth visible boxes as detections; the default configuration against the
// reference (reference_estimate_options: the paper's 625 particles x 400 iterations, OSMesa, the
// whole frame rendered per particle) on the first --reference-scenes scenes; how the cost grows
// with the objects N_c (2, 4, 6, 8) and with the candidates m at N_c = 2; the time budget.
// Prints one JSON document. (The dataset-level grid with baselines and LINEMOD is
// bench/run_digest_bench.py.)
//   bench_estimate [--scenes N] [--ycbv-frames N] [--reference-scenes N] [--growth-scenes N] [--threads T]
#include "core/error.hpp"
#include "io/bop.hpp"
#include "io/image_io.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"
#include "perceive/estimator.hpp"
#include "core/random.hpp"
#include "perceive/synthetic_scene.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>
#include <optional>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace srp;
using nlohmann::json;

namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;

struct Tally {
  std::vector<double> seconds;
  int good = 0, total = 0;
  std::vector<double> dt_mm, dr_deg;
  json summary(const std::string& name) const {
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    std::vector<double> t = dt_mm, r = dr_deg;
    std::sort(t.begin(), t.end());
    std::sort(r.begin(), r.end());
    auto med = [](const std::vector<double>& v) { return v.empty() ? 0.0 : v[v.size() / 2]; };
    return {{"config", name}, {"scenes", s.size()}, {"median_seconds", med(s)},
            {"mean_seconds", s.empty() ? 0.0 : std::accumulate(s.begin(), s.end(), 0.0) / double(s.size())},
            {"instances", total}, {"within_2cm_20deg", total ? double(good) / total : 0.0},
            {"median_dt_mm", med(t)}, {"median_dr_deg", med(r)}};
  }
};

void score(const Catalog& cat, const std::vector<SceneObject>& truth, const std::vector<SceneObject>& est, Tally& t) {
  std::vector<bool> used(est.size(), false);
  for (const auto& gt : truth) {
    ++t.total;
    const ObjectModel* m = cat.find(gt.object_id);
    double best_dt = 1e9, best_dr = 1e9;
    int best = -1;
    for (size_t i = 0; i < est.size(); ++i) {
      if (used[i] || est[i].object_id != gt.object_id) continue;
      const PoseError e = pose_error(*m, est[i].camera_from_object, gt.camera_from_object);
      if (e.translation < best_dt) best_dt = e.translation, best_dr = e.rotation, best = int(i);
    }
    if (best < 0) continue;
    used[size_t(best)] = true;
    t.dt_mm.push_back(best_dt * 1000);
    t.dr_deg.push_back(best_dr / kDeg);
    t.good += best_dt <= 0.02 && best_dr <= 20 * kDeg;
  }
}

// k objects on a grid over the table (ids cycling through bowl, mug, cup, can, box; yaw and
// position jittered), seen from a random height and elevation: the frame, its truth and one
// detection per visible object.
SyntheticFrame grid_scene(const Catalog& cat, const Camera& cam, int k, uint64_t seed) {
  Rng rng(mix_seed(2024, seed));
  const int ids[5] = {3, 4, 5, 6, 7};
  const int cols = k <= 4 ? 2 : (k <= 6 ? 3 : 4);
  const double step_x = 0.18, step_y = 0.15;
  std::vector<SceneObject> objs;
  const size_t first = rng.below(5);
  for (int i = 0; i < k; ++i) {
    SceneObject o;
    o.object_id = ids[(first + size_t(i)) % 5];
    const double gx = (i % cols - 0.5 * (cols - 1)) * step_x, gy = (i / cols - 0.5 * ((k + cols - 1) / cols - 1)) * step_y;
    o.camera_from_object = Eigen::Translation3d(gx + rng.uniform(-0.015, 0.015), gy + rng.uniform(-0.015, 0.015), 0) *
                           Eigen::AngleAxisd(rng.uniform(0, 6.283), Eigen::Vector3d::UnitZ());
    objs.push_back(o);
  }
  const Pose cft = camera_from_table_looking_down(rng.uniform(0.9, 1.1), rng.uniform(45, 60));
  return render_synthetic_frame(cat, objs, cam, cft, 0.0015, 0.01, seed);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  int n_scenes = 5, n_ycbv = 3, n_ref = 1, n_growth = 3, threads = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenes")) n_scenes = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--ycbv-frames")) n_ycbv = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reference-scenes")) n_ref = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--growth-scenes")) n_growth = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
  }
  json out;
  try {
    // ---- Synthetic 4-object scenes: the default and (on the first n_ref) the reference. ----------
    const Catalog cat = make_tableware();
    Camera cam;
    cam.fx = cam.fy = 575;
    cam.cx = 319.5;
    cam.cy = 239.5;
    cam.width = 640;
    cam.height = 480;
    Tally fast, reference, fast_on_subset;
    std::optional<SyntheticFrame> first_frame;
    for (int s = 0; s < n_scenes; ++s) {
      const SyntheticFrame f = grid_scene(cat, cam, 4, uint64_t(s));
      if (s == 0) first_frame = f;
      for (int config = 0; config < 2; ++config) {
        if (config == 1 && s >= n_ref) break;
        EstimateOptions o = config == 0 ? EstimateOptions{} : reference_estimate_options();
        o.mode = PoseMode::SixDof;
        o.threads = threads;
        const auto t0 = std::chrono::steady_clock::now();
        const EstimateResult r = estimate_scene(f.depth, cam, cat, f.detections, int(f.detections.size()), o);
        const double secs = seconds_since(t0);
        Tally& t = config == 0 ? fast : reference;
        t.seconds.push_back(secs);
        score(cat, f.truth.objects, r.scene.objects, t);
        if (config == 0 && s < n_ref) {
          fast_on_subset.seconds.push_back(secs);
          score(cat, f.truth.objects, r.scene.objects, fast_on_subset);
        }
      }
    }
    json synth = json::array({fast.summary("default")});
    if (n_ref > 0) {
      synth.push_back(fast_on_subset.summary("default_on_reference_subset"));
      synth.push_back(reference.summary("reference (625 x 400, OSMesa, full frame)"));
      const double ref_med = reference.summary("").at("median_seconds"), fast_med = fast_on_subset.summary("").at("median_seconds");
      synth.push_back({{"speedup_default_over_reference", fast_med > 0 ? ref_med / fast_med : 0.0}});
    }
    out["synthetic_4_objects_6dof"] = synth;

    // ---- How the cost grows: objects N_c (one candidate each) and candidates m at N_c = 2. ------
    if (n_growth > 0) {
      json by_objects = json::array(), by_candidates = json::array();
      for (int k : {2, 4, 6, 8}) {
        Tally t;
        for (int s = 0; s < n_growth; ++s) {
          const SyntheticFrame f = grid_scene(cat, cam, k, uint64_t(100 + s));
          EstimateOptions o;
          o.threads = threads;
          const auto t0 = std::chrono::steady_clock::now();
          const EstimateResult r = estimate_scene(f.depth, cam, cat, f.detections, int(f.detections.size()), o);
          t.seconds.push_back(seconds_since(t0));
          score(cat, f.truth.objects, r.scene.objects, t);
        }
        json j = t.summary("default");
        j["objects"] = k;
        by_objects.push_back(j);
      }
      // m candidates (the m objects of a scene) for N_c = 2: C(m, 2) hypotheses, shared prefixes.
      for (int m : {2, 3, 4, 6}) {
        std::vector<double> secs;
        int hyps = 0, filters = 0, unshared = 0;
        for (int s = 0; s < n_growth; ++s) {
          const SyntheticFrame f = grid_scene(cat, cam, m, uint64_t(200 + s));
          EstimateOptions o;
          o.threads = threads;
          const auto t0 = std::chrono::steady_clock::now();
          const EstimateResult r = estimate_scene(f.depth, cam, cat, f.detections, 2, o);
          secs.push_back(seconds_since(t0));
          hyps = int(r.hypotheses.size());
          filters = r.filters_run;
          unshared = r.filters_needed_unshared;
        }
        std::sort(secs.begin(), secs.end());
        by_candidates.push_back({{"candidates_m", m}, {"objects_n_c", 2}, {"hypotheses", hyps},
                                 {"object_filters_run", filters}, {"object_filters_unshared", unshared},
                                 {"median_seconds", secs[secs.size() / 2]}});
      }
      out["cost_growth"] = {{"by_objects", by_objects}, {"by_candidates", by_candidates},
                            {"note", "default configuration; iterations are per hypothesis (split over its objects), "
                                     "so the cost is about flat in N_c and linear in the distinct object filters"}};
    }

    // ---- Time budget: the paper's budget (several seconds here) cut at 0.5, 1 and 2 s. -------------
    if (first_frame) {
      json budgets = json::array();
      double worst_overrun = 0;
      for (double budget : {0.5, 1.0, 2.0}) {
        EstimateOptions o;  // the paper's budget with the fast rendering: several seconds here
        o.threads = threads;
        o.fine_particles = 0;
        o.coarse_fraction = 0;
        o.roi_side = 128;
        o.time_budget_s = budget;
        o.timeout_returns_best = true;
        std::string outcome = "finished";
        const auto t0 = std::chrono::steady_clock::now();
        try {
          const EstimateResult r = estimate_scene(first_frame->depth, cam, cat, first_frame->detections,
                                                  int(first_frame->detections.size()), o);
          if (r.timed_out) outcome = "best finished hypothesis";
        } catch (const Error& e) {
          if (e.code() != SRP_E_TIMEOUT) throw;
          outcome = "SRP_E_TIMEOUT";
        }
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        worst_overrun = std::max(worst_overrun, secs / budget - 1);
        budgets.push_back({{"budget_s", budget}, {"seconds", secs}, {"outcome", outcome}});
      }
      out["time_budget"] = {{"runs", budgets}, {"worst_overrun_fraction", worst_overrun},
                            {"within_10_percent", worst_overrun <= 0.10}};
    }

    // ---- Real YCB-Video frames. ------------------------------------------------------------------
    const std::string root = std::string(SRP_SHARED_DATA) + "/ycbv-dev";
    if (n_ycbv > 0 && std::filesystem::is_directory(root)) {
      const Catalog ycb = load_catalog(root + "/models");
      Tally yt;
      json per_frame = json::array();
      for (const char* scene : {"000000", "000001", "000002"}) {
        const std::string dir = root + "/test/" + scene;
        const auto cams = read_scene_camera(dir + "/scene_camera.json");
        const auto gts = read_scene_gt(dir + "/scene_gt.json");
        const auto infos = read_scene_gt_info(dir + "/scene_gt_info.json");
        int done = 0;
        for (const auto& [im, bc] : cams) {
          if (done++ >= n_ycbv) break;
          char name[32];
          std::snprintf(name, sizeof name, "/depth/%06d.png", im);
          const DepthImage depth = read_depth_png(dir + name, bc.depth_scale);
          Camera c = bc.camera;
          c.width = depth.width;
          c.height = depth.height;
          std::vector<Detection> dets;
          std::vector<SceneObject> truth;
          const auto& gt = gts.at(im);
          const auto& info = infos.at(im);
          for (size_t k = 0; k < gt.size(); ++k) {
            if (info[k].bbox_visib[2] <= 0) continue;
            Detection d;
            d.box = {info[k].bbox_visib[0], info[k].bbox_visib[1], info[k].bbox_visib[2], info[k].bbox_visib[3]};
            d.scores[gt[k].obj_id] = 0.5 + 0.4 * std::min(1.0, info[k].px_count_visib / 20000.0);
            dets.push_back(d);
            SceneObject so;
            so.object_id = gt[k].obj_id;
            so.camera_from_object = gt[k].camera_from_model;
            truth.push_back(so);
          }
          EstimateOptions o;
          o.threads = threads;
          const auto t0 = std::chrono::steady_clock::now();
          const EstimateResult r = estimate_scene(depth, c, ycb, dets, int(dets.size()), o);
          const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          yt.seconds.push_back(secs);
          Tally one;
          score(ycb, truth, r.scene.objects, one);
          score(ycb, truth, r.scene.objects, yt);
          per_frame.push_back({{"scene", scene}, {"im", im}, {"seconds", secs}, {"dt_mm", one.dt_mm}, {"dr_deg", one.dr_deg}});
        }
      }
      out["ycbv_dev"] = {{"default", yt.summary("default")}, {"frames", per_frame},
                         {"note", "rotation error ignores the symmetries models_info does not annotate (can, marker, block, brick)"}};
    } else {
      out["ycbv_dev"] = n_ycbv > 0 ? "skipped (no ../shared/data/ycbv-dev)" : "skipped (--ycbv-frames 0)";
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_estimate: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
