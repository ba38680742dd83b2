// The segment detector's proposals for debugging: JSON and an overlay picture (segment_detector.hpp).
#include "core/error.hpp"
#include "perceive/segment_detector.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace srp {
namespace {

nlohmann::json proposal_json(const Proposal& p) {
  nlohmann::json labels = nlohmann::json::object();
  for (const auto& [id, s] : p.scores) labels[std::to_string(id)] = s;
  auto mm = [](double m) { return std::round(m * 10000) / 10; };
  nlohmann::json j = {{"bbox", {p.box.x, p.box.y, p.box.w, p.box.h}},
                      {"pixels", p.pixels},
                      {"extent_mm", {mm(p.extent[0]), mm(p.extent[1]), mm(p.extent[2])}},
                      {"centre_table_mm", {mm(p.centre[0]), mm(p.centre[1]), mm(p.centre[2])}},
                      {"labels", labels}};
  if (!p.dropped.empty()) j["dropped"] = p.dropped;
  return j;
}

void draw_box(RgbImage& img, const Box& b, const std::array<uint8_t, 3>& colour) {
  for (int t = 0; t < 2; ++t) {
    const int x0 = b.x + t, y0 = b.y + t, x1 = b.x + b.w - 1 - t, y1 = b.y + b.h - 1 - t;
    for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x)
      for (int y : {y0, y1})
        if (y >= 0 && y < img.height) img.pixels[size_t(y) * size_t(img.width) + size_t(x)] = colour;
    for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y)
      for (int x : {x0, x1})
        if (x >= 0 && x < img.width) img.pixels[size_t(y) * size_t(img.width) + size_t(x)] = colour;
  }
}

}  // namespace

std::string proposals_to_json(const SegmentResult& result) {
  nlohmann::json kept = nlohmann::json::array(), dropped = nlohmann::json::array();
  for (const Proposal& p : result.kept) kept.push_back(proposal_json(p));
  for (const Proposal& p : result.dropped) dropped.push_back(proposal_json(p));
  const Eigen::Vector3d n = result.camera_from_table.linear().col(2);
  const Eigen::Vector3d o = result.camera_from_table.translation();
  return nlohmann::json{{"table", {{"source", result.table_fitted ? "fitted to the depth" : "given"},
                                   {"normal_camera", {n.x(), n.y(), n.z()}},
                                   {"origin_camera_m", {o.x(), o.y(), o.z()}}}},
                        {"proposals", kept},
                        {"dropped", dropped}}
             .dump(2) +
         "\n";
}

RgbImage proposals_overlay(const SegmentResult& result, const DepthImage& depth, const RgbImage* color) {
  const LabelImage& seg = result.segments;
  if (seg.width != depth.width || seg.height != depth.height)
    fail(SRP_E_INVALID_ARG, "proposals overlay: the segments are not the depth image's size");
  LabelImage kept(seg.width, seg.height, -1);
  for (size_t i = 0; i < seg.pixels.size(); ++i) kept.pixels[i] = std::max(-1, seg.pixels[i]);
  RgbImage out = make_overlay(depth, kept, color);
  for (size_t i = 0; i < seg.pixels.size(); ++i) {
    auto& px = out.pixels[i];
    if (seg.pixels[i] >= 0) {
      const auto c = label_color(seg.pixels[i]);
      for (int k = 0; k < 3; ++k) px[size_t(k)] = uint8_t((int(px[size_t(k)]) + int(c[size_t(k)])) / 2);
    } else if (seg.pixels[i] <= -2) {
      for (int k = 0; k < 3; ++k) px[size_t(k)] = uint8_t((int(px[size_t(k)]) + 128) / 2);
    }
  }
  for (size_t k = 0; k < result.kept.size(); ++k) draw_box(out, result.kept[k].box, label_color(int32_t(k)));
  return out;
}

}  // namespace srp
