// DIGEST scene estimation (see estimator.hpp): validation, hypothesis loop with prefix sharing,
// ranking and scoring.
#include "perceive/estimator.hpp"

#include "core/error.hpp"
#include "core/thread_pool.hpp"
#include "model/catalog.hpp"
#include "perceive/label_screening.hpp"
#include "perceive/likelihood.hpp"
#include "perceive/particle_filter.hpp"
#include "perceive/scene_refinement.hpp"
#include "core/random.hpp"
#include "perceive/table_plane.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace srp {
namespace {

struct TimeoutSignal {};

void check_options(const EstimateOptions& o) {
  auto bad = [](const std::string& field, const std::string& why) { fail(SRP_E_INVALID_ARG, "options." + field + ": " + why); };
  if (o.particles < 1 || o.particles > 1000000) bad("particles", "must be in [1, 1000000] (got " + std::to_string(o.particles) + ")");
  if (o.iterations < 1 || o.iterations > 1000000) bad("iterations", "must be in [1, 1000000] (got " + std::to_string(o.iterations) + ")");
  if (!(std::isfinite(o.lambda) && o.lambda > 0)) bad("lambda", "must be finite and > 0");
  if (!(o.ess_fraction >= 0 && o.ess_fraction < 1)) bad("ess_fraction", "must be in [0, 1)");
  if (!(std::isfinite(o.truncation) && o.truncation > 0 && o.truncation < 10)) bad("truncation", "must be in (0, 10) metres");
  if (o.threads < 0 || o.threads > 256) bad("threads", "must be in [0, 256]");
  if (!std::isfinite(o.time_budget_s)) bad("time_budget_s", "must be finite");
  if (o.max_hypotheses < 1) bad("max_hypotheses", "must be >= 1");
  if (o.roi_side < 4 || o.roi_side > 4096) bad("roi_side", "must be in [4, 4096]");
  if (o.coarse_roi_side < 4 || o.coarse_roi_side > 4096) bad("coarse_roi_side", "must be in [4, 4096]");
  if (!(o.coarse_fraction >= 0 && o.coarse_fraction < 1)) bad("coarse_fraction", "must be in [0, 1)");
  if (o.rank_side < 4 || o.rank_side > 4096) bad("rank_side", "must be in [4, 4096]");
  if (o.coarse_lod < 0 || o.coarse_lod > 16) bad("coarse_lod", "must be in [0, 16]");
  if (o.fine_particles < 0 || o.fine_particles > 1000000)
    bad("fine_particles", "must be in [0, 1000000] (0 = particles; above particles means particles)");
  if (o.fine_lod < 0 || o.fine_lod > 16) bad("fine_lod", "must be in [0, 16]");
  if (!(o.min_box_span >= 0 && o.min_box_span <= 1)) bad("min_box_span", "must be in [0, 1] (0 = off)");
  if (o.label_top_k < 1 || o.label_top_k > 64) bad("label_top_k", "must be in [1, 64]");
  if (o.refine_sweeps < 0 || o.refine_sweeps > 100) bad("refine_sweeps", "must be in [0, 100] (0 = off)");
  if (o.render_backend != RenderBackend::Cpu && o.render_backend != RenderBackend::OSMesa)
    bad("render_backend", "must be the CPU rasterizer or OSMesa");
}

// The union of the candidate boxes as a ranking view: its bounding rectangle at <= rank_side
// pixels, the mask marking samples inside any box.
RoiView make_rank_view(const DepthImage& depth, const Camera& camera, const std::vector<Candidate>& cands, int side) {
  int x0 = depth.width, y0 = depth.height, x1 = 0, y1 = 0;
  for (const auto& c : cands) {
    x0 = std::min(x0, c.box.x);
    y0 = std::min(y0, c.box.y);
    x1 = std::max(x1, c.box.x + c.box.w);
    y1 = std::max(y1, c.box.y + c.box.h);
  }
  const Box rect{x0, y0, x1 - x0, y1 - y0};
  int w = 0, h = 0;
  roi_resolution(rect, side, w, h);
  RoiView v = make_roi_view(depth, camera, rect, w, h);
  v.mask.assign(v.size(), 0.f);
  const double sx = double(rect.w) / w, sy = double(rect.h) / h;
  size_t counted = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double u = rect.x + (i + 0.5) * sx, vv = rect.y + (j + 0.5) * sy;  // continuous coordinates
      bool inside = false;
      for (const auto& c : cands)
        inside = inside || (u >= c.box.x && u < c.box.x + c.box.w && vv >= c.box.y && vv < c.box.y + c.box.h);
      if (inside) {
        v.mask[size_t(j) * size_t(w) + size_t(i)] = 1.f;
        ++counted;
      }
    }
  v.pixel_weight = counted ? 1.0 / double(counted) : 0.0;
  return v;
}

uint64_t prefix_key(uint64_t seed, const Hypothesis& h, size_t len) {
  uint64_t k = mix_seed(seed, 0xD16E57ull);
  for (size_t i = 0; i < len; ++i) k = mix_seed(k, uint64_t(h[i]) + 1);
  return k;
}

// The frame, detections and object count, before anything is computed.
void check_inputs(const DepthImage& depth, const Camera& camera, const Catalog& catalog, std::vector<Detection>& detections,
                  int n_objects) {
  if (!(camera.fx > 0 && camera.fy > 0 && std::isfinite(camera.fx) && std::isfinite(camera.fy) &&
        std::isfinite(camera.cx) && std::isfinite(camera.cy) && camera.width > 0 && camera.height > 0))
    fail(SRP_E_INVALID_ARG, "camera: intrinsics must be finite with fx, fy > 0 and a positive size");
  if (depth.width != camera.width || depth.height != camera.height || depth.size() != size_t(depth.width) * size_t(depth.height))
    fail(SRP_E_INVALID_ARG, "depth: " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                " does not match the camera's " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (n_objects < 1 || n_objects > 64) fail(SRP_E_INVALID_ARG, "n_objects: must be in [1, 64] (got " + std::to_string(n_objects) + ")");
  bool any_depth = false;
  for (float z : depth.pixels) any_depth = any_depth || (z > 0 && std::isfinite(z));
  if (!any_depth) fail(SRP_E_INVALID_ARG, "depth: the image has no valid depth pixel (all zero or not finite)");
  if (detections.empty()) fail(SRP_E_INVALID_ARG, "detections: empty (nothing to estimate)");
  validate_detections(detections, depth.width, depth.height, catalog);
}

// The table: given, else fitted to the depth when 3-DoF or the table background needs it. In
// 6-DoF a frame without a plane is estimated without the table.
std::optional<Pose> table_for(const DepthImage& depth, const Camera& camera, const EstimateOptions& options) {
  std::optional<Pose> table = options.camera_from_table;
  if (!table && (options.mode == PoseMode::ThreeDof || options.table_background)) {
    TablePlaneOptions tpo;
    tpo.seed = options.seed;
    try {
      table = fit_table_plane(depth, camera, tpo).camera_from_table;
    } catch (const Error& e) {
      if (options.mode == PoseMode::ThreeDof || e.code() != SRP_E_NO_SOLUTION) throw;
    }
  }
  return table;
}

// Each object filter's settings: the options' fields, the hypothesis's iterations split over its
// k_obj objects, and the table.
FilterSettings filter_settings_for(const EstimateOptions& options, int k_obj, const std::optional<Pose>& table) {
  FilterSettings fs;
  fs.particles = options.particles;
  fs.lambda = options.lambda;
  fs.ess_fraction = options.ess_fraction;
  fs.likelihood.truncation = float(options.truncation);
  fs.roi_side = options.roi_side;
  fs.coarse_roi_side = options.coarse_roi_side;
  fs.coarse_fraction = options.coarse_fraction;
  fs.coarse_lod = options.coarse_lod;
  fs.fine_particles = options.fine_particles;
  fs.fine_lod = options.fine_lod;
  fs.backend = options.render_backend;
  fs.full_frame = options.full_frame;
  fs.turn_check = options.turn_check;
  fs.table_support = options.table_support;
  fs.min_box_span = options.min_box_span;
  fs.iterations = std::max(1, options.iterations / k_obj);
  if (table) fs.camera_from_table = *table;
  fs.three_dof = options.mode == PoseMode::ThreeDof;
  fs.free_height = fs.three_dof && options.free_height;
  fs.table_background = table.has_value() && options.table_background;
  return fs;
}

// The progress fraction's denominator: one unit per iteration of each distinct filter (ordered
// prefix; shared between hypotheses) and per refinement round bound.
double progress_total(const std::vector<Hypothesis>& hyps, const FilterSettings& fs, const RefinementSettings& refinement) {
  std::set<std::vector<int>> prefixes;
  for (const auto& h : hyps)
    for (size_t k = 1; k <= h.size(); ++k) prefixes.insert(std::vector<int>(h.begin(), h.begin() + long(k)));
  const double k_obj = double(hyps.front().size());
  return double(prefixes.size()) * fs.iterations +
         double(hyps.size()) * k_obj * refinement.sweeps * refinement_round_bound(refinement, fs.three_dof);
}

// The objects of hypothesis h in sequence, each filtered with the ones before it fixed; a prefix
// already filtered for another hypothesis is taken from the cache. Fills objects and fixed (the
// objects as render items, labelled by their index in h).
void estimate_objects(const DepthImage& depth, const Camera& camera, const Catalog& catalog, EstimateResult& res,
                      const Hypothesis& h, const FilterSettings& fs, const EstimateOptions& options, ThreadPool& pool,
                      std::vector<FilterScratch>& scratch, const IterationHook& hook,
                      std::map<std::vector<int>, ObjectEstimate>& cache, std::vector<SceneObject>& objects,
                      std::vector<RenderItem>& fixed) {
  for (size_t k = 0; k < h.size(); ++k) {
    const Candidate& c = res.candidates[size_t(h[k])];
    const std::vector<int> key(h.begin(), h.begin() + long(k + 1));
    auto it = cache.find(key);
    if (it == cache.end()) {
      const ObjectEstimate est = filter_object(depth, camera, *catalog.find(c.object_id), c, fixed,
                                               prefix_key(options.seed, h, k + 1), fs, pool, scratch, hook);
      it = cache.emplace(key, est).first;
      ++res.filters_run;
    }
    SceneObject so;
    so.object_id = c.object_id;
    so.camera_from_object = it->second.camera_from_object;
    objects.push_back(so);
    RenderItem item;
    item.mesh = &catalog.find(c.object_id)->mesh_at_lod(options.fine_lod);
    item.camera_from_object = so.camera_from_object.cast<float>();
    item.label = int32_t(k);
    fixed.push_back(item);
  }
}

// Ranking: the whole hypothesis drawn over the union of all boxes gives its cost and
// log-likelihood; each object is scored by the fraction of its visible rendered samples that land
// within tau / 2 of an observed point.
class HypothesisRanker {
 public:
  HypothesisRanker(const DepthImage& depth, const Camera& camera, const std::vector<Candidate>& candidates,
                   const EstimateOptions& options, const FilterSettings& fs)
      : options_(options), fs_(fs), rank_(make_rank_view(depth, camera, candidates, options.rank_side)),
        depth_(rank_.size()), labels_(rank_.size()) {
    lp_.truncation = float(options.truncation);
  }

  void rank(const std::vector<RenderItem>& fixed, HypothesisResult& hr) {
    if (fs_.table_background)
      plane_depth(rank_.camera, fs_.camera_from_table, depth_.data());
    else
      std::fill(depth_.begin(), depth_.end(), 0.f);
    std::fill(labels_.begin(), labels_.end(), -1);
    raster_.rasterize(rank_.camera, fixed.data(), fixed.size(), depth_.data(), labels_.data());
    hr.cost = roi_cost(rank_, depth_.data(), lp_);
    hr.log_likelihood = -options_.lambda * hr.cost;
    const size_t n = hr.objects.size();
    std::vector<double> seen(n, 0), good(n, 0);
    for (size_t p = 0; p < rank_.size(); ++p) {
      const int32_t l = labels_[p];
      if (l < 0) continue;
      seen[size_t(l)] += 1;
      const float o = rank_.observed[p];
      if (o > 0 && std::fabs(depth_[p] - o) * rank_.ray_norm[p] < 0.5f * lp_.truncation) good[size_t(l)] += 1;
    }
    for (size_t k = 0; k < n; ++k) hr.objects[k].score = seen[k] > 0 ? good[k] / seen[k] : 0.0;
  }

 private:
  const EstimateOptions& options_;
  const FilterSettings& fs_;
  const RoiView rank_;
  Rasterizer raster_;
  std::vector<float> depth_;
  std::vector<int32_t> labels_;
  LikelihoodParams lp_;
};

}  // namespace

EstimateOptions reference_estimate_options() {
  EstimateOptions o;
  o.particles = 625;
  o.iterations = 400;
  o.fine_particles = 0;  // all 625 throughout
  o.coarse_fraction = 0;
  o.full_frame = true;
  o.render_backend = RenderBackend::OSMesa;
  return o;
}

EstimateResult estimate_scene(const DepthImage& depth, const Camera& camera, const Catalog& catalog,
                              std::vector<Detection> detections, int n_objects, const EstimateOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t_start = clock::now();
  check_options(options);
  check_inputs(depth, camera, catalog, detections, n_objects);

  EstimateResult res;
  res.candidates = make_candidates(detections);
  const std::vector<Hypothesis> hyps = enumerate_hypotheses(res.candidates, n_objects, options.max_hypotheses);
  const int k_obj = int(hyps.front().size());
  const std::optional<Pose> table = table_for(depth, camera, options);
  const FilterSettings fs = filter_settings_for(options, k_obj, table);
  res.scene.camera = camera;
  res.scene.camera_from_table = table;

  RefinementSettings refinement;
  refinement.sweeps = options.refine_sweeps;
  res.filters_needed_unshared = int(hyps.size()) * k_obj;
  const double total_iters = progress_total(hyps, fs, refinement) +
                             (options.label_top_k > 1 ? double(res.candidates.size()) * fs.iterations : 0.0);
  ThreadPool pool(options.threads);
  std::vector<FilterScratch> scratch(size_t(pool.size()));
  double iters_done = 0;
  const IterationHook hook = [&]() {
    if (options.progress && !options.progress(std::min(1.0, iters_done / total_iters)))
      fail(SRP_E_CANCELLED, "estimate: cancelled by the progress callback");
    if (options.time_budget_s > 0 && std::chrono::duration<double>(clock::now() - t_start).count() > options.time_budget_s)
      throw TimeoutSignal{};
    iters_done += 1;
  };

  if (options.label_top_k > 1) {
    try {
      const LabelScreeningResult sr = screen_labels(depth, camera, catalog, detections, res.candidates,
                                                    options.label_top_k, fs, options.seed, pool, scratch, hook);
      for (size_t i = 0; i < res.candidates.size(); ++i) res.candidates[i].object_id = sr.labels[i];
      res.screening_filters = sr.filters_run;
    } catch (const TimeoutSignal&) {
      fail(SRP_E_TIMEOUT, "estimate: the time budget of " + std::to_string(options.time_budget_s) +
                              " s ran out while screening labels");
    }
  }
  std::map<std::vector<int>, ObjectEstimate> cache;
  HypothesisRanker ranker(depth, camera, res.candidates, options, fs);
  for (const Hypothesis& h : hyps) {
    HypothesisResult hr;
    hr.candidates = h;
    std::vector<RenderItem> fixed;
    try {
      estimate_objects(depth, camera, catalog, res, h, fs, options, pool, scratch, hook, cache, hr.objects, fixed);
      if (refine_scene(depth, camera, catalog, res.candidates, h, hr.objects, fs, refinement, pool, scratch, hook) > 0)
        for (size_t k = 0; k < h.size(); ++k) fixed[k].camera_from_object = hr.objects[k].camera_from_object.cast<float>();
    } catch (const TimeoutSignal&) {
      res.timed_out = true;
      break;
    }
    ranker.rank(fixed, hr);
    hr.complete = true;
    res.hypotheses.push_back(std::move(hr));
  }
  if (res.hypotheses.empty() || (res.timed_out && !options.timeout_returns_best))
    fail(SRP_E_TIMEOUT, "estimate: the time budget of " + std::to_string(options.time_budget_s) + " s ran out after " +
                            std::to_string(res.hypotheses.size()) + " of " + std::to_string(hyps.size()) + " hypotheses");
  for (size_t i = 0; i < res.hypotheses.size(); ++i)
    if (res.best_hypothesis < 0 || res.hypotheses[i].cost < res.hypotheses[size_t(res.best_hypothesis)].cost)
      res.best_hypothesis = int(i);
  res.scene.objects = res.hypotheses[size_t(res.best_hypothesis)].objects;
  if (options.progress && !options.progress(1.0)) fail(SRP_E_CANCELLED, "estimate: cancelled by the progress callback");
  return res;
}

}  // namespace srp
