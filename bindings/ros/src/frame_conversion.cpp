#include "frame_conversion.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace srp_ros {

namespace {

std::string size_of(const sensor_msgs::Image& m) { return std::to_string(m.width) + "x" + std::to_string(m.height); }

// The row stride must hold a row and the data every row.
void check_layout(const sensor_msgs::Image& m, size_t bytes_per_pixel, const char* what) {
  if (m.width == 0 || m.height == 0) throw FrameError(std::string(what) + " image is empty (" + size_of(m) + ")");
  if (m.step < m.width * bytes_per_pixel)
    throw FrameError(std::string(what) + " image: step " + std::to_string(m.step) + " < width * " +
                     std::to_string(bytes_per_pixel));
  if (m.data.size() < size_t(m.step) * m.height)
    throw FrameError(std::string(what) + " image: " + std::to_string(m.data.size()) + " data bytes, step * height is " +
                     std::to_string(size_t(m.step) * m.height));
  if (m.is_bigendian && bytes_per_pixel > 1 && bytes_per_pixel != 3)
    throw FrameError(std::string(what) + " image is big-endian; only little-endian data is read");
}

}  // namespace

srp_intrinsics intrinsics_of(const sensor_msgs::CameraInfo& info) {
  srp_intrinsics k{};
  k.fx = info.K[0];
  k.fy = info.K[4];
  k.cx = info.K[2];
  k.cy = info.K[5];
  k.width = int32_t(info.width);
  k.height = int32_t(info.height);
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) ||
      !std::isfinite(k.cy))
    throw FrameError("CameraInfo has no intrinsics (K: fx " + std::to_string(k.fx) + ", fy " + std::to_string(k.fy) +
                     "): an uncalibrated camera");
  if (k.width <= 0 || k.height <= 0) throw FrameError("CameraInfo has no image size (width/height 0)");
  return k;
}

srp_frame frame_of(const sensor_msgs::Image* rgb, const sensor_msgs::Image& depth, const sensor_msgs::CameraInfo& info,
                   double depth_unit_mm) {
  srp_frame f;
  srp_frame_init(&f);
  f.intrinsics = intrinsics_of(info);
  if (depth.width != info.width || depth.height != info.height)
    throw FrameError("depth image is " + size_of(depth) + ", CameraInfo says " + std::to_string(info.width) + "x" +
                     std::to_string(info.height));
  if (depth.encoding == "16UC1" || depth.encoding == "mono16") {
    check_layout(depth, 2, "depth");
    f.depth.format = SRP_DEPTH_U16;
    f.depth.depth_scale = depth_unit_mm / 1000.0;
  } else if (depth.encoding == "32FC1") {
    check_layout(depth, 4, "depth");
    f.depth.format = SRP_DEPTH_F32;
    f.depth.depth_scale = 1.0;
  } else {
    throw FrameError("depth image encoding '" + depth.encoding + "' is not 16UC1 (millimetres) or 32FC1 (metres)");
  }
  f.depth.data = depth.data.data();
  f.depth.width = int32_t(depth.width);
  f.depth.height = int32_t(depth.height);
  f.depth.stride_bytes = int32_t(depth.step);
  if (rgb) {
    if (rgb->encoding == "rgb8") f.color.format = SRP_PIXEL_RGB8;
    else if (rgb->encoding == "bgr8") f.color.format = SRP_PIXEL_BGR8;
    else throw FrameError("colour image encoding '" + rgb->encoding + "' is not rgb8 or bgr8");
    check_layout(*rgb, 3, "colour");
    if (rgb->width != depth.width || rgb->height != depth.height)
      throw FrameError("colour image is " + size_of(*rgb) + ", depth " + size_of(depth) +
                       " (register the depth to the colour camera)");
    f.color.data = rgb->data.data();
    f.color.width = int32_t(rgb->width);
    f.color.height = int32_t(rgb->height);
    f.color.stride_bytes = int32_t(rgb->step);
  }
  if (srp_frame_validate(&f) != SRP_OK) throw FrameError(std::string("frame: ") + srp_last_error());
  return f;
}

sensor_msgs::CameraInfo camera_info_of(const srp_intrinsics& k, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = uint32_t(k.width);
  info.height = uint32_t(k.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return info;
}

sensor_msgs::Image depth_image_of(const srp_depth_view& depth, const std_msgs::Header& header) {
  sensor_msgs::Image m;
  m.header = header;
  m.width = uint32_t(depth.width);
  m.height = uint32_t(depth.height);
  m.encoding = "32FC1";
  m.is_bigendian = 0;
  m.step = m.width * 4;
  m.data.resize(size_t(m.step) * m.height);
  const auto* src = static_cast<const uint8_t*>(depth.data);
  for (uint32_t y = 0; y < m.height; ++y) {
    uint8_t* row = m.data.data() + size_t(y) * m.step;
    if (depth.format == SRP_DEPTH_F32) {
      std::memcpy(row, src + size_t(y) * size_t(depth.stride_bytes), m.step);
      continue;
    }
    for (uint32_t x = 0; x < m.width; ++x) {
      uint16_t u;
      std::memcpy(&u, src + size_t(y) * size_t(depth.stride_bytes) + 2 * x, 2);
      const float z = float(u * depth.depth_scale);
      std::memcpy(row + 4 * x, &z, 4);
    }
  }
  return m;
}

}  // namespace srp_ros
