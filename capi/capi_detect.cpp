// The built-in detectors (LINEMOD, segment): srp_detector_create_*, srp_detect and the detections handle.
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"

#include <chrono>
#include <cstddef>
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

srp::SegmentOptions segment_options_from_c(const srp_segment_options* in) {
  srp_segment_options defaults;
  srp_segment_options_init(&defaults);
  const srp_segment_options o = srp::capi::read_versioned(in, defaults, "options");
  srp::SegmentOptions out;
  out.min_height = o.min_height;
  out.depth_jump = o.depth_jump;
  out.min_depth_jump = o.min_depth_jump;
  out.concave_angle_deg = o.concave_angle_deg;
  out.normal_step = o.normal_step;
  out.min_pixels = o.min_pixels;
  out.max_size_factor = o.max_size_factor;
  out.top_k = o.top_k;
  out.min_label_score = o.min_label_score;
  out.max_proposals = o.max_proposals;
  out.seed = o.seed;
  srp::check_segment_options(out, "options->");
  return out;
}

// LINEMOD's frames must have the intrinsics its templates were rendered for.
void require_linemod_camera(const srp::LinemodDetector& det, const srp::Camera& f) {
  const srp::Camera& k = det.camera();
  if (f.width != k.width || f.height != k.height || std::fabs(f.fx - k.fx) > 1e-6 * k.fx ||
      std::fabs(f.fy - k.fy) > 1e-6 * k.fy || std::fabs(f.cx - k.cx) > 1e-6 * k.fx || std::fabs(f.cy - k.cy) > 1e-6 * k.fy)
    srp::fail(SRP_E_INVALID_ARG, "frame->intrinsics (" + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                     ", fx " + std::to_string(f.fx) + ") are not the detector's (" +
                                     std::to_string(k.width) + "x" + std::to_string(k.height) + ", fx " +
                                     std::to_string(k.fx) + ")");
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
    auto handle = std::make_unique<srp_detector>();
    handle->linemod.emplace(std::move(detector));
    handle->from_cache = from_cache;
    handle->build_seconds = seconds;
    *out = handle.release();
  });
}

SRP_API void srp_segment_options_init(srp_segment_options* options) {
  if (!options) return;
  const srp::SegmentOptions d;
  *options = srp_segment_options{};
  options->struct_size = sizeof(srp_segment_options);
  options->min_height = d.min_height;
  options->depth_jump = d.depth_jump;
  options->min_depth_jump = d.min_depth_jump;
  options->concave_angle_deg = d.concave_angle_deg;
  options->normal_step = d.normal_step;
  options->min_pixels = d.min_pixels;
  options->max_size_factor = d.max_size_factor;
  options->top_k = d.top_k;
  options->min_label_score = d.min_label_score;
  options->max_proposals = d.max_proposals;
  options->seed = d.seed;
}

SRP_API srp_status srp_detector_create_segment(const srp_catalog* catalog, const srp_segment_options* options,
                                               srp_detector** out) {
  if (out) *out = nullptr;
  return guarded("srp_detector_create_segment", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    const srp::SegmentOptions opts = segment_options_from_c(options);
    const auto t0 = std::chrono::steady_clock::now();
    auto handle = std::make_unique<srp_detector>();
    handle->segment.emplace(catalog->catalog, opts);
    handle->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    *out = handle.release();
  });
}

SRP_API void srp_detector_destroy(srp_detector* detector) { delete detector; }

SRP_API srp_status srp_detector_get_info(const srp_detector* detector, srp_detector_info* out) {
  return guarded("srp_detector_get_info", [&] {
    require_not_null(detector, "detector");
    srp_detector_info info{};
    info.struct_size = sizeof(srp_detector_info);
    info.num_classes = detector->linemod ? detector->linemod->num_classes() : detector->segment->num_classes();
    info.num_templates = detector->linemod ? detector->linemod->num_templates() : 0;
    info.kind = detector->linemod ? SRP_DETECTOR_LINEMOD : SRP_DETECTOR_SEGMENT;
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
    const std::string& fingerprint =
        detector->linemod ? detector->linemod->catalog_fingerprint() : detector->segment->catalog_fingerprint();
    if (srp::catalog_fingerprint(catalog->catalog) != fingerprint)
      srp::fail(SRP_E_INVALID_ARG, "catalog: the detector was built for another catalog (its objects or meshes differ); "
                                   "make a detector for this catalog");
    const srp::capi::FrameInput input = srp::capi::frame_from_c(frame, "frame");
    auto handle = std::make_unique<srp_detections>();
    std::vector<srp::Detection> found;
    if (detector->linemod) {
      require_linemod_camera(*detector->linemod, input.camera);
      srp::RgbImage color;
      if (frame->color.data) color = srp::capi::color_from_c(frame->color);
      found = detector->linemod->detect(input.depth, frame->color.data ? &color : nullptr);
    } else {
      srp::SegmentResult r = detector->segment->segment(input.depth, input.camera, input.camera_from_table);
      found = srp::SegmentDetector::to_detections(r);
      handle->dropped = std::move(r.dropped);
    }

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

SRP_API srp_status srp_detections_dropped_count(const srp_detections* detections, size_t* out_count) {
  if (out_count) *out_count = 0;
  return guarded("srp_detections_dropped_count", [&] {
    require_not_null(detections, "detections");
    require_not_null(out_count, "out_count");
    *out_count = detections->dropped.size();
  });
}

SRP_API srp_status srp_detections_get_dropped(const srp_detections* detections, size_t index,
                                              srp_dropped_proposal* out) {
  return guarded("srp_detections_get_dropped", [&] {
    require_not_null(detections, "detections");
    if (index >= detections->dropped.size())
      srp::fail(SRP_E_INVALID_ARG, "index: " + std::to_string(index) + " is not below the dropped count " +
                                       std::to_string(detections->dropped.size()));
    const srp::Proposal& p = detections->dropped[index];
    srp_dropped_proposal d{};
    d.struct_size = sizeof(srp_dropped_proposal);
    d.x = p.box.x, d.y = p.box.y, d.width = p.box.w, d.height = p.box.h;
    d.reason = p.dropped.c_str();
    srp::capi::write_versioned(out, d, "out");
  });
}

SRP_API void srp_detections_destroy(srp_detections* detections) { delete detections; }

}  // extern "C"
