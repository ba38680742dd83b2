// srp_render: depth + label rendering of placed catalog objects for users (debugging, overlays).
#include "capi/frame.hpp"
#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "render/cpu_rasterizer.hpp"

#include <algorithm>
#include <vector>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace {

struct RenderJob {
  srp::Camera camera;  // of the output image (ROI and resampling applied)
  std::vector<srp::RenderItem> items;
};

RenderJob make_job(const srp_catalog* catalog, const srp_intrinsics* intrinsics, const srp_placement* placements,
                   size_t count, const srp_render_options& o) {
  RenderJob job;
  const srp::Camera full = srp::capi::camera_from_c(*intrinsics, "intrinsics");
  int rx = o.roi_x, ry = o.roi_y, rw = o.roi_width, rh = o.roi_height;
  if (rw == 0 && rh == 0 && rx == 0 && ry == 0) {
    rw = full.width;
    rh = full.height;
  }
  if (rw <= 0 || rh <= 0 || rx < 0 || ry < 0 || int64_t(rx) + rw > full.width || int64_t(ry) + rh > full.height)
    srp::fail(SRP_E_INVALID_ARG, "options->roi (" + std::to_string(rx) + ", " + std::to_string(ry) + ", " +
                                     std::to_string(rw) + "x" + std::to_string(rh) + ") is not inside the " +
                                     std::to_string(full.width) + "x" + std::to_string(full.height) + " image");
  const int ow = o.out_width == 0 ? rw : o.out_width;
  const int oh = o.out_height == 0 ? rh : o.out_height;
  if (ow <= 0 || oh <= 0 || ow > srp::capi::kMaxImageSide || oh > srp::capi::kMaxImageSide)
    srp::fail(SRP_E_INVALID_ARG, "options->out_width/out_height " + std::to_string(ow) + "x" + std::to_string(oh) +
                                     " is outside 1.." + std::to_string(srp::capi::kMaxImageSide));
  job.camera = full.crop(rx, ry, rw, rh, ow, oh);
  if (count > 0) require_not_null(placements, "placements");
  if (count > 100000) srp::fail(SRP_E_INVALID_ARG, "count " + std::to_string(count) + " is over 100000");
  job.items.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const std::string what = "placements[" + std::to_string(i) + "]";
    const srp::ObjectModel* object = catalog->catalog.find(placements[i].object_id);
    if (!object)
      srp::fail(SRP_E_NOT_FOUND, what + ".object_id " + std::to_string(placements[i].object_id) + " is not in the catalog");
    const srp::Pose pose = srp::pose_from_c(placements[i].camera_from_object, what + ".camera_from_object");
    srp::RenderItem item;
    item.mesh = &object->mesh_at_lod(o.lod);
    item.camera_from_object = pose.cast<float>();
    item.label = int32_t(i);
    job.items.push_back(item);
  }
  return job;
}

}  // namespace

extern "C" {

SRP_API void srp_render_options_init(srp_render_options* options) {
  if (!options) return;
  *options = srp_render_options{};
  options->struct_size = sizeof(srp_render_options);
  options->backend = SRP_RENDER_CPU;
  options->threads = 0;
}

SRP_API srp_status srp_render(const srp_catalog* catalog, const srp_intrinsics* intrinsics,
                              const srp_placement* placements, size_t count, const srp_render_options* options,
                              const srp_render_output* output) {
  return guarded("srp_render", [&] {
    require_not_null(catalog, "catalog");
    require_not_null(intrinsics, "intrinsics");
    require_not_null(output, "output");
    srp_render_options defaults;
    srp_render_options_init(&defaults);
    const srp_render_options o = srp::capi::read_versioned(options, defaults, "options");
    if (o.backend != SRP_RENDER_CPU && o.backend != SRP_RENDER_OSMESA)
      srp::fail(SRP_E_INVALID_ARG, "options->backend " + std::to_string(o.backend) +
                                       " is not SRP_RENDER_CPU or SRP_RENDER_OSMESA");
    if (o.lod < 0) srp::fail(SRP_E_INVALID_ARG, "options->lod " + std::to_string(o.lod) + " is negative");
    if (o.threads < 0 || o.threads > 1024)
      srp::fail(SRP_E_INVALID_ARG, "options->threads " + std::to_string(o.threads) + " is outside 0..1024");
    if (!output->depth && !output->labels)
      srp::fail(SRP_E_INVALID_ARG, "output->depth and output->labels are both NULL");
    RenderJob job = make_job(catalog, intrinsics, placements, count, o);
    const size_t n = size_t(job.camera.width) * size_t(job.camera.height);
    if (output->depth && output->depth_capacity < n)
      srp::fail(SRP_E_BUFFER_TOO_SMALL, "output->depth_capacity " + std::to_string(output->depth_capacity) + " < " +
                                            std::to_string(n) + " (out_width*out_height)");
    if (output->labels && output->labels_capacity < n)
      srp::fail(SRP_E_BUFFER_TOO_SMALL, "output->labels_capacity " + std::to_string(output->labels_capacity) +
                                            " < " + std::to_string(n) + " (out_width*out_height)");

    // Render into our own buffers (both are needed for the nearer-wins test), then copy out.
    std::vector<float> depth(n, 0.f);
    std::vector<int32_t> labels(n, -1);
    if (output->background_depth) {
      for (size_t i = 0; i < n; ++i) {
        const float d = output->background_depth[i];
        depth[i] = (std::isfinite(d) && d > 0) ? d : 0.f;
      }
      if (output->background_labels) std::copy_n(output->background_labels, n, labels.begin());
    }
    if (o.backend == SRP_RENDER_OSMESA) {
      auto* cat = const_cast<srp_catalog*>(catalog);  // the lazily made renderer is mutable state
      std::lock_guard<std::mutex> lock(cat->osmesa_mutex);
      if (!cat->osmesa) cat->osmesa = srp::make_renderer(srp::RenderBackend::OSMesa);
      cat->osmesa->render(job.camera, job.items.data(), job.items.size(), depth.data(), labels.data());
    } else if (o.threads == 1) {
      srp::Rasterizer rasterizer;
      rasterizer.rasterize(job.camera, job.items.data(), job.items.size(), depth.data(), labels.data());
    } else {
      srp::CpuRenderer renderer(o.threads);
      renderer.render(job.camera, job.items.data(), job.items.size(), depth.data(), labels.data());
    }
    if (output->depth) std::copy(depth.begin(), depth.end(), output->depth);
    if (output->labels) std::copy(labels.begin(), labels.end(), output->labels);
  });
}

}  // extern "C"
