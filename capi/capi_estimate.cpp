// srp_estimate: DIGEST scene estimation from one RGB-D frame and a detector's boxes.
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "perceive/estimator.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

using srp::capi::guarded;
using srp::capi::require_finite;
using srp::capi::require_not_null;

namespace {

std::vector<srp::Detection> detections_from_c(const srp_detection* in, size_t count) {
  if (count > 0) require_not_null(in, "detections");
  if (count > 100000) srp::fail(SRP_E_INVALID_ARG, "num_detections " + std::to_string(count) + " is over 100000");
  std::vector<srp::Detection> out(count);
  for (size_t i = 0; i < count; ++i) {
    const srp_detection& d = in[i];
    const std::string what = "detections[" + std::to_string(i) + "]";
    require_finite(d.x, what + ".x");
    require_finite(d.y, what + ".y");
    require_finite(d.width, what + ".width");
    require_finite(d.height, what + ".height");
    if (d.width <= 0 || d.height <= 0 || d.width > 1e5 || d.height > 1e5 || std::fabs(d.x) > 1e5 || std::fabs(d.y) > 1e5)
      srp::fail(SRP_E_INVALID_ARG, what + ": box " + std::to_string(d.width) + "x" + std::to_string(d.height) +
                                       " at (" + std::to_string(d.x) + ", " + std::to_string(d.y) +
                                       ") is empty or absurd");
    // Round outwards to whole pixels.
    const int x0 = int(std::floor(d.x)), y0 = int(std::floor(d.y));
    out[i].box = {x0, y0, int(std::ceil(d.x + d.width)) - x0, int(std::ceil(d.y + d.height)) - y0};
    if (d.num_scores < 0 || d.num_scores > 100000)
      srp::fail(SRP_E_INVALID_ARG, what + ".num_scores " + std::to_string(d.num_scores) + " is outside 0..100000");
    if (d.num_scores == 0) {
      require_finite(d.score, what + ".score");
      out[i].scores[d.label] = d.score;
    } else {
      require_not_null(d.class_ids, (what + ".class_ids").c_str());
      require_not_null(d.class_scores, (what + ".class_scores").c_str());
      for (int32_t k = 0; k < d.num_scores; ++k) {
        require_finite(d.class_scores[k], what + ".class_scores[" + std::to_string(k) + "]");
        out[i].scores[d.class_ids[k]] = d.class_scores[k];
      }
    }
  }
  return out;
}

srp::EstimateOptions estimate_options_from_c(const srp_estimate_options* in) {
  srp_estimate_options defaults;
  srp_estimate_options_init(&defaults);
  const srp_estimate_options o = srp::capi::read_versioned(in, defaults, "options");
  srp::EstimateOptions out;
  if (o.mode != SRP_MODE_6DOF && o.mode != SRP_MODE_3DOF && o.mode != SRP_MODE_UPRIGHT)
    srp::fail(SRP_E_INVALID_ARG, "options->mode " + std::to_string(o.mode) +
                                     " is not SRP_MODE_6DOF, SRP_MODE_3DOF or SRP_MODE_UPRIGHT");
  out.mode = o.mode == SRP_MODE_6DOF ? srp::PoseMode::SixDof : srp::PoseMode::ThreeDof;
  out.free_height = o.mode == SRP_MODE_UPRIGHT;
  if (o.particles < 1 || o.particles > 1000000)
    srp::fail(SRP_E_INVALID_ARG, "options->particles " + std::to_string(o.particles) + " is outside 1..1000000");
  if (o.iterations < 1 || o.iterations > 1000000)
    srp::fail(SRP_E_INVALID_ARG, "options->iterations " + std::to_string(o.iterations) + " is outside 1..1000000");
  require_finite(o.lambda, "options->lambda");
  require_finite(o.truncation, "options->truncation");
  require_finite(o.time_budget_s, "options->time_budget_s");
  if (o.lambda <= 0) srp::fail(SRP_E_INVALID_ARG, "options->lambda must be > 0");
  if (o.truncation <= 0) srp::fail(SRP_E_INVALID_ARG, "options->truncation must be > 0 (metres)");
  if (o.threads < 0 || o.threads > 1024)
    srp::fail(SRP_E_INVALID_ARG, "options->threads " + std::to_string(o.threads) + " is outside 0..1024");
  if (o.max_hypotheses < 1) srp::fail(SRP_E_INVALID_ARG, "options->max_hypotheses must be >= 1");
  if (o.timeout_returns_best != 0 && o.timeout_returns_best != 1)
    srp::fail(SRP_E_INVALID_ARG, "options->timeout_returns_best must be 0 or 1");
  out.particles = o.particles;
  out.iterations = o.iterations;
  out.lambda = o.lambda;
  out.truncation = o.truncation;
  out.seed = o.seed;
  out.threads = o.threads;
  out.time_budget_s = o.time_budget_s;
  out.timeout_returns_best = o.timeout_returns_best == 1;
  out.max_hypotheses = uint64_t(o.max_hypotheses);
  out.progress = srp::capi::progress_from_c(o.progress, o.progress_user);
  if (o.renderer != SRP_RENDER_CPU && o.renderer != SRP_RENDER_OSMESA)
    srp::fail(SRP_E_INVALID_ARG, "options->renderer " + std::to_string(o.renderer) + " is not SRP_RENDER_CPU or SRP_RENDER_OSMESA");
  if (o.full_frame != 0 && o.full_frame != 1) srp::fail(SRP_E_INVALID_ARG, "options->full_frame must be 0 or 1");
  out.render_backend = o.renderer == SRP_RENDER_OSMESA ? srp::RenderBackend::OSMesa : srp::RenderBackend::Cpu;
  out.full_frame = o.full_frame == 1;
  if (o.turn_check != 0 && o.turn_check != 1) srp::fail(SRP_E_INVALID_ARG, "options->turn_check must be 0 or 1");
  if (o.table_support != 0 && o.table_support != 1) srp::fail(SRP_E_INVALID_ARG, "options->table_support must be 0 or 1");
  require_finite(o.min_box_span, "options->min_box_span");
  if (o.min_box_span < 0 || o.min_box_span > 1) srp::fail(SRP_E_INVALID_ARG, "options->min_box_span must be in [0, 1] (0 = off)");
  out.turn_check = o.turn_check == 1;
  out.table_support = o.table_support == 1;
  out.min_box_span = o.min_box_span;
  if (o.refine_sweeps < 0 || o.refine_sweeps > 100)
    srp::fail(SRP_E_INVALID_ARG, "options->refine_sweeps " + std::to_string(o.refine_sweeps) + " is outside 0..100 (0 = off)");
  out.refine_sweeps = o.refine_sweeps;
  if (o.label_top_k < 1 || o.label_top_k > 64)
    srp::fail(SRP_E_INVALID_ARG, "options->label_top_k " + std::to_string(o.label_top_k) + " is outside 1..64");
  out.label_top_k = o.label_top_k;
  return out;
}

}  // namespace

extern "C" {

SRP_API void srp_estimate_options_init(srp_estimate_options* options) {
  if (!options) return;
  const srp::EstimateOptions d;
  *options = srp_estimate_options{};
  options->struct_size = sizeof(srp_estimate_options);
  options->mode = SRP_MODE_6DOF;
  options->particles = d.particles;
  options->iterations = d.iterations;
  options->lambda = d.lambda;
  options->truncation = d.truncation;
  options->seed = d.seed;
  options->threads = d.threads;
  options->time_budget_s = 0;
  options->timeout_returns_best = 0;
  options->max_hypotheses = int32_t(d.max_hypotheses);
  options->turn_check = d.turn_check ? 1 : 0;
  options->table_support = d.table_support ? 1 : 0;
  options->min_box_span = d.min_box_span;
  options->refine_sweeps = d.refine_sweeps;
  options->label_top_k = d.label_top_k;
}

SRP_API srp_status srp_estimate(const srp_catalog* catalog, const srp_frame* frame, const srp_detection* detections,
                                size_t num_detections, int32_t num_objects, const srp_estimate_options* options,
                                srp_scene** out) {
  if (out) *out = nullptr;
  return guarded("srp_estimate", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    const srp::capi::FrameInput input = srp::capi::frame_from_c(frame, "frame");
    std::vector<srp::Detection> dets = detections_from_c(detections, num_detections);
    srp::EstimateOptions opts = estimate_options_from_c(options);
    opts.camera_from_table = input.camera_from_table;
    if (num_objects < 1 || num_objects > 64)
      srp::fail(SRP_E_INVALID_ARG, "num_objects " + std::to_string(num_objects) + " is outside 1..64");
    if (dets.empty()) srp::fail(SRP_E_NO_SOLUTION, "no detections: there is nothing to estimate");
    const auto t0 = std::chrono::steady_clock::now();
    srp::EstimateResult result =
        srp::estimate_scene(input.depth, input.camera, catalog->catalog, std::move(dets), num_objects, opts);
    const auto t1 = std::chrono::steady_clock::now();

    auto handle = std::make_unique<srp_scene>();
    handle->scene = std::move(result.scene);
    srp_scene::EstimateInfo info;
    for (const srp::HypothesisResult& h : result.hypotheses)
      info.hypothesis_log_likelihoods.push_back(h.complete ? h.log_likelihood
                                                           : -std::numeric_limits<double>::infinity());
    info.best_hypothesis = result.best_hypothesis;
    info.num_candidates = int(result.candidates.size());
    info.filters_run = result.filters_run;
    info.timed_out = result.timed_out;
    info.seconds = std::chrono::duration<double>(t1 - t0).count();
    handle->estimate = std::move(info);
    *out = handle.release();
  });
}

SRP_API srp_status srp_scene_estimate_info(const srp_scene* scene, srp_estimate_info* out) {
  return guarded("srp_scene_estimate_info", [&] {
    require_not_null(scene, "scene");
    if (!scene->estimate) srp::fail(SRP_E_NOT_FOUND, "the scene was not made by srp_estimate");
    const srp_scene::EstimateInfo& e = *scene->estimate;
    srp_estimate_info info{};
    info.struct_size = sizeof(srp_estimate_info);
    info.num_hypotheses = int32_t(e.hypothesis_log_likelihoods.size());
    info.best_hypothesis = e.best_hypothesis;
    info.num_candidates = e.num_candidates;
    info.filters_run = e.filters_run;
    info.timed_out = e.timed_out ? 1 : 0;
    info.seconds = e.seconds;
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_scene_hypothesis_log_likelihood(const srp_scene* scene, int32_t index, double* out) {
  return guarded("srp_scene_hypothesis_log_likelihood", [&] {
    require_not_null(scene, "scene");
    require_not_null(out, "out");
    if (!scene->estimate) srp::fail(SRP_E_NOT_FOUND, "the scene was not made by srp_estimate");
    const auto& ll = scene->estimate->hypothesis_log_likelihoods;
    const auto n = int32_t(ll.size());
    if (index < 0 || index >= n)
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    *out = ll[size_t(index)];
  });
}

}  // extern "C"
