// PNG (and anything OpenCV's imgcodecs reads) in and out for depth, colour and label images.
#pragma once

#include <cstdint>  // before core/image.hpp, which uses int32_t

#include "core/image.hpp"

#include <array>
#include <string>

namespace srp {

using RgbImage = Image<std::array<uint8_t, 3>>;  // R, G, B

// A 16-bit depth PNG to metres: value * depth_scale_mm / 1000 (BOP's depth_scale is millimetres per
// unit). Throws SRP_E_NOT_FOUND / SRP_E_FORMAT (not 16-bit single channel).
DepthImage read_depth_png(const std::string& path, double depth_scale_mm = 1.0);
// Metres to a 16-bit PNG of value = round(metres * 1000 / depth_scale_mm); 0 stays 0; values beyond
// 65535 are clamped. Throws SRP_E_IO.
void write_depth_png(const DepthImage& depth, const std::string& path, double depth_scale_mm = 1.0);
RgbImage read_rgb_png(const std::string& path);
void write_rgb_png(const RgbImage& rgb, const std::string& path);

// Visualisations: labels as distinct colours (black = -1), and depth shaded over colour (or grey)
// with each object's silhouette outlined in its label colour.
std::array<uint8_t, 3> label_color(int32_t label);
RgbImage colorize_labels(const LabelImage& labels);
RgbImage make_overlay(const DepthImage& depth, const LabelImage& labels, const RgbImage* background);

}  // namespace srp
