#include "capi/frame.hpp"

#include "capi/guard.hpp"

#include <cstring>

namespace srp::capi {

Camera camera_from_c(const srp_intrinsics& k, const std::string& what) {
  require_finite(k.fx, what + ".fx");
  require_finite(k.fy, what + ".fy");
  require_finite(k.cx, what + ".cx");
  require_finite(k.cy, what + ".cy");
  if (k.fx <= 0 || k.fy <= 0)
    fail(SRP_E_INVALID_ARG, what + ": focal lengths must be > 0 (fx " + std::to_string(k.fx) + ", fy " +
                                std::to_string(k.fy) + ")");
  if (k.width <= 0 || k.height <= 0 || k.width > kMaxImageSide || k.height > kMaxImageSide)
    fail(SRP_E_INVALID_ARG, what + ": size " + std::to_string(k.width) + "x" + std::to_string(k.height) +
                                " is outside 1.." + std::to_string(kMaxImageSide));
  Camera c;
  c.fx = k.fx;
  c.fy = k.fy;
  c.cx = k.cx;
  c.cy = k.cy;
  c.width = k.width;
  c.height = k.height;
  return c;
}

static void validate_size(int32_t w, int32_t h, int32_t stride, int bytes_per_pixel, const std::string& what) {
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
    fail(SRP_E_INVALID_ARG, what + ": size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
                                std::to_string(kMaxImageSide));
  const int64_t row = int64_t(w) * bytes_per_pixel;
  if (stride < row)
    fail(SRP_E_INVALID_ARG, what + ": stride_bytes " + std::to_string(stride) + " < width*" +
                                std::to_string(bytes_per_pixel) + " (" + std::to_string(row) + ")");
}

void validate_depth_view(const srp_depth_view& v, const std::string& what) {
  if (!v.data) fail(SRP_E_INVALID_ARG, what + ".data is NULL");
  int bpp = 0;
  if (v.format == SRP_DEPTH_U16) {
    bpp = 2;
    if (!std::isfinite(v.depth_scale) || v.depth_scale <= 0)
      fail(SRP_E_INVALID_ARG, what + ".depth_scale must be finite and > 0 (got " + std::to_string(v.depth_scale) + ")");
  } else if (v.format == SRP_DEPTH_F32) {
    bpp = 4;
  } else {
    fail(SRP_E_INVALID_ARG, what + ".format " + std::to_string(v.format) + " is not SRP_DEPTH_U16 or SRP_DEPTH_F32");
  }
  validate_size(v.width, v.height, v.stride_bytes, bpp, what);
}

void validate_image_view(const srp_image_view& v, const std::string& what) {
  if (!v.data) fail(SRP_E_INVALID_ARG, what + ".data is NULL");
  if (v.format != SRP_PIXEL_RGB8 && v.format != SRP_PIXEL_BGR8)
    fail(SRP_E_INVALID_ARG, what + ".format " + std::to_string(v.format) + " is not SRP_PIXEL_RGB8 or SRP_PIXEL_BGR8");
  validate_size(v.width, v.height, v.stride_bytes, 3, what);
}

static void validate_frame(const srp_frame& f, const std::string& what) {
  if (f.struct_size != sizeof(srp_frame))
    fail(SRP_E_INVALID_ARG, what + "->struct_size is " + std::to_string(f.struct_size) + ", expected " +
                                std::to_string(sizeof(srp_frame)) + " (use srp_frame_init())");
  camera_from_c(f.intrinsics, what + "->intrinsics");
  validate_depth_view(f.depth, what + "->depth");
  if (f.depth.width != f.intrinsics.width || f.depth.height != f.intrinsics.height)
    fail(SRP_E_INVALID_ARG, what + "->depth is " + std::to_string(f.depth.width) + "x" + std::to_string(f.depth.height) +
                                " but intrinsics say " + std::to_string(f.intrinsics.width) + "x" +
                                std::to_string(f.intrinsics.height));
  if (f.color.data) {
    validate_image_view(f.color, what + "->color");
    if (f.color.width != f.depth.width || f.color.height != f.depth.height)
      fail(SRP_E_INVALID_ARG, what + "->color is " + std::to_string(f.color.width) + "x" +
                                  std::to_string(f.color.height) + ", depth " + std::to_string(f.depth.width) + "x" +
                                  std::to_string(f.depth.height));
  }
  if (f.has_camera_from_table != 0 && f.has_camera_from_table != 1)
    fail(SRP_E_INVALID_ARG, what + "->has_camera_from_table must be 0 or 1");
  if (f.has_camera_from_table) pose_from_c(f.camera_from_table, what + "->camera_from_table");
}

FrameInput frame_from_c(const srp_frame* frame, const std::string& what) {
  require_not_null(frame, what.c_str());
  validate_frame(*frame, what);
  FrameInput in;
  in.camera = camera_from_c(frame->intrinsics, what + "->intrinsics");
  const srp_depth_view& v = frame->depth;
  in.depth = DepthImage(v.width, v.height, 0.f);
  const auto* base = static_cast<const uint8_t*>(v.data);
  for (int y = 0; y < v.height; ++y) {
    const uint8_t* row = base + size_t(y) * size_t(v.stride_bytes);
    float* out = in.depth.data() + size_t(y) * size_t(v.width);
    if (v.format == SRP_DEPTH_U16) {
      for (int x = 0; x < v.width; ++x) {
        uint16_t d;
        std::memcpy(&d, row + 2 * size_t(x), 2);
        out[x] = float(d * v.depth_scale);
      }
    } else {
      for (int x = 0; x < v.width; ++x) {
        float d;
        std::memcpy(&d, row + 4 * size_t(x), 4);
        out[x] = (std::isfinite(d) && d > 0) ? d : 0.f;
      }
    }
  }
  if (frame->has_camera_from_table) in.camera_from_table = pose_from_c(frame->camera_from_table, what + "->camera_from_table");
  return in;
}

RgbImage color_from_c(const srp_image_view& v) {
  RgbImage out(v.width, v.height);
  for (int y = 0; y < v.height; ++y) {
    const uint8_t* row = v.data + size_t(y) * size_t(v.stride_bytes);
    for (int x = 0; x < v.width; ++x) {
      const uint8_t* p = row + 3 * size_t(x);
      out.at(x, y) = v.format == SRP_PIXEL_BGR8 ? std::array<uint8_t, 3>{p[2], p[1], p[0]}
                                                 : std::array<uint8_t, 3>{p[0], p[1], p[2]};
    }
  }
  return out;
}

}  // namespace srp::capi

extern "C" {

SRP_API void srp_frame_init(srp_frame* frame) {
  if (!frame) return;
  std::memset(static_cast<void*>(frame), 0, sizeof(*frame));
  frame->struct_size = sizeof(srp_frame);
  frame->depth.format = SRP_DEPTH_U16;
  frame->depth.depth_scale = 0.001;
  frame->camera_from_table.q[0] = 1.0;
}

SRP_API srp_status srp_frame_validate(const srp_frame* frame) {
  return srp::capi::guarded("srp_frame_validate", [&] {
    srp::capi::require_not_null(frame, "frame");
    srp::capi::validate_frame(*frame, "frame");
  });
}

}  // extern "C"
