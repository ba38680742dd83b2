// The built-in LINEMOD detector: srp_detector_create_linemod, srp_detect and the detections handle.
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>

using srp::capi::guarded;
using srp::capi::require_finite;
using srp::capi::require_not_null;

namespace {

srp::LinemodOptions detector_options_from_c(const srp_detector_options* in, std::function<bool(double)>& progress) {
  srp_detector_options defaults;
  srp_detector_options_init(&defaults);
  const srp_detector_options o = srp::capi::read_versioned(in, defaults, "options");
  require_finite(o.min_distance, "options->min_distance");
  require_finite(o.max_distance, "options->max_distance");
  require_finite(o.match_threshold, "options->match_threshold");
  require_finite(o.nms_iou, "options->nms_iou");
  srp::LinemodOptions out;
  out.views.view_points = o.view_points;
  out.views.in_plane_steps = o.in_plane_steps;
  out.views.min_distance = o.min_distance;
  out.views.max_distance = o.max_distance;
  out.views.num_distances = o.num_distances;
  out.match_threshold = o.match_threshold;
  out.nms_iou = o.nms_iou;
  out.max_detections = o.max_detections;
  out.threads = o.threads;
  srp::check_linemod_options(out, "options->");
  progress = srp::capi::progress_from_c(o.progress, o.progress_user);
  return out;
}

}  // namespace

extern "C" {

SRP_API void srp_detector_options_init(srp_detector_options* options) {
  if (!options) return;
  const srp::LinemodOptions d;
  *options = srp_detector_options{};
  options->struct_size = sizeof(srp_detector_options);
  options->view_points = d.views.view_points;
  options->in_plane_steps = d.views.in_plane_steps;
  options->min_distance = d.views.min_distance;
  options->max_distance = d.views.max_distance;
  options->num_distances = d.views.num_distances;
  options->match_threshold = d.match_threshold;
  options->nms_iou = d.nms_iou;
  options->max_detections = d.max_detections;
  options->threads = d.threads;
}

SRP_API srp_status srp_detector_create_linemod(const srp_catalog* catalog, const srp_intrinsics* intrinsics,
                                               const srp_detector_options* options, const char* cache_path,
                                               srp_detector** out) {
  if (out) *out = nullptr;
  return guarded("srp_detector_create_linemod", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(intrinsics, "intrinsics");
    const srp::Camera camera = srp::capi::camera_from_c(*intrinsics, "intrinsics");
    std::function<bool(double)> progress;
    const srp::LinemodOptions opts = detector_options_from_c(options, progress);
    const auto t0 = std::chrono::steady_clock::now();
    bool from_cache = false;
    srp::LinemodDetector detector = srp::LinemodDetector::load_or_build(cache_path ? cache_path : "", catalog->catalog,
                                                                        camera, opts, progress, &from_cache);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto handle = std::make_unique<srp_detector>(srp_detector{std::move(detector), from_cache, seconds});
    *out = handle.release();
  });
}

SRP_API void srp_detector_destroy(srp_detector* detector) { delete detector; }

SRP_API srp_status srp_detector_get_info(const srp_detector* detector, srp_detector_info* out) {
  return guarded("srp_detector_get_info", [&] {
    require_not_null(detector, "detector");
    srp_detector_info info{};
    info.struct_size = sizeof(srp_detector_info);
    info.num_classes = detector->detector.num_classes();
    info.num_templates = detector->detector.num_templates();
    info.from_cache = detector->from_cache ? 1 : 0;
    info.build_seconds = detector->build_seconds;
    srp::capi::write_versioned(out, info, "out");
  });
}

SRP_API srp_status srp_detect(const srp_detector* detector, const srp_catalog* catalog, const srp_frame* frame,
                              srp_detections** out) {
  if (out) *out = nullptr;
  return guarded("srp_detect", [&] {
    require_not_null(out, "out");
    require_not_null(detector, "detector");
    require_not_null(catalog, "catalog");
    const srp::LinemodDetector& det = detector->detector;
    if (srp::catalog_fingerprint(catalog->catalog) != det.catalog_fingerprint())
      srp::fail(SRP_E_INVALID_ARG, "catalog: the detector was built for another catalog (its objects or meshes differ); "
                                   "make a detector for this catalog");
    const srp::capi::FrameInput input = srp::capi::frame_from_c(frame, "frame");
    const srp::Camera& k = det.camera();
    const srp::Camera& f = input.camera;
    if (f.width != k.width || f.height != k.height || std::fabs(f.fx - k.fx) > 1e-6 * k.fx ||
        std::fabs(f.fy - k.fy) > 1e-6 * k.fy || std::fabs(f.cx - k.cx) > 1e-6 * k.fx || std::fabs(f.cy - k.cy) > 1e-6 * k.fy)
      srp::fail(SRP_E_INVALID_ARG, "frame->intrinsics (" + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                       ", fx " + std::to_string(f.fx) + ") are not the detector's (" +
                                       std::to_string(k.width) + "x" + std::to_string(k.height) + ", fx " +
                                       std::to_string(k.fx) + ")");
    srp::RgbImage color;
    if (frame->color.data) color = srp::capi::color_from_c(frame->color);
    const std::vector<srp::Detection> found = det.detect(input.depth, frame->color.data ? &color : nullptr);

    auto handle = std::make_unique<srp_detections>();
    size_t total = 0;
    for (const srp::Detection& d : found) total += d.scores.size();
    handle->class_ids.reserve(total);
    handle->class_scores.reserve(total);
    for (const srp::Detection& d : found) {
      srp_detection c{};
      c.x = d.box.x;
      c.y = d.box.y;
      c.width = d.box.w;
      c.height = d.box.h;
      c.label = d.best_label();
      c.score = d.best_score();
      c.num_scores = int32_t(d.scores.size());
      c.class_ids = handle->class_ids.data() + handle->class_ids.size();
      c.class_scores = handle->class_scores.data() + handle->class_scores.size();
      for (const auto& [id, score] : d.scores) {
        handle->class_ids.push_back(id);
        handle->class_scores.push_back(score);
      }
      handle->array.push_back(c);
    }
    *out = handle.release();
  });
}

SRP_API srp_status srp_detections_get(const srp_detections* detections, const srp_detection** out_array,
                                      size_t* out_count) {
  if (out_array) *out_array = nullptr;
  if (out_count) *out_count = 0;
  return guarded("srp_detections_get", [&] {
    require_not_null(detections, "detections");
    require_not_null(out_array, "out_array");
    require_not_null(out_count, "out_count");
    *out_array = detections->array.empty() ? nullptr : detections->array.data();
    *out_count = detections->array.size();
  });
}

SRP_API void srp_detections_destroy(srp_detections* detections) { delete detections; }

}  // extern "C"
