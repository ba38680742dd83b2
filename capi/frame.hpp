// Validation and conversion of the C view structs (intrinsics, depth/colour views, frames).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "io/image_io.hpp"

#include <srp/srp.h>

#include <optional>
#include <string>

namespace srp::capi {

constexpr int32_t kMaxImageSide = 16384;

// Throws SRP_E_INVALID_ARG naming `what` and the field.
Camera camera_from_c(const srp_intrinsics& k, const std::string& what);
void validate_depth_view(const srp_depth_view& v, const std::string& what);
void validate_image_view(const srp_image_view& v, const std::string& what);

struct FrameInput {
  Camera camera;
  DepthImage depth;  // metres, 0 = no reading (NaN/inf/0 in the input)
  std::optional<Pose> camera_from_table;
};
FrameInput frame_from_c(const srp_frame* frame, const std::string& what);
// The frame's colour image as RGB (a validated view; BGR is swapped).
RgbImage color_from_c(const srp_image_view& view);

}  // namespace srp::capi
