// d of one object's pose over a background (see pose_scorer.hpp).
#include "perceive/pose_scorer.hpp"

#include "perceive/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace srp {
namespace {

// The first sample index in [0, n) whose centre begin + (i + 0.5) * step is >= x.
int first_sample_at(double x, int begin, double step, int n) {
  return std::clamp(int(std::ceil((x - begin) / step - 0.5)), 0, n);
}

}  // namespace

PoseScorer::PoseScorer(const DepthImage& depth, const Camera& camera, const std::vector<RenderItem>& fixed,
                       const FilterSettings& settings, const TableSupport& support, std::vector<FilterScratch>& scratch)
    : depth_(depth), camera_(camera), fixed_(fixed), s_(settings), support_(support), scratch_(scratch) {
  if (s_.full_frame) {
    frame_background_.assign(size_t(camera.width) * size_t(camera.height), 0.f);
    if (s_.table_background) plane_depth(camera, s_.camera_from_table, frame_background_.data());
    for (auto& sc : scratch_) {
      sc.frame.resize(frame_background_.size());
      sc.frame_labels.resize(std::max(sc.frame_labels.size(), frame_background_.size()));
      sc.items.reserve(fixed.size() + 1);
    }
  }
  if (s_.backend == RenderBackend::OSMesa)
    for (auto& sc : scratch_)
      if (!sc.renderer) sc.renderer = make_renderer(RenderBackend::OSMesa);  // SRP_E_BACKEND without a context
}

ScoringLevel PoseScorer::make_level(const Box& roi, const Box& detection, int max_side, const Mesh& mesh) {
  ScoringLevel lv;
  int w = 0, h = 0;
  roi_resolution(roi, s_.full_frame ? std::max(roi.w, roi.h) : max_side, w, h);
  lv.view = make_roi_view(depth_, camera_, roi, w, h);
  lv.background.assign(lv.view.size(), 0.f);
  if (s_.table_background) plane_depth(lv.view.camera, s_.camera_from_table, lv.background.data());
  if (!s_.full_frame && !fixed_.empty())  // full frame: drawn with every pose instead
    scratch_[0].rasterizer.rasterize(lv.view.camera, fixed_.data(), fixed_.size(), lv.background.data(), nullptr);
  lv.mesh = &mesh;
  const Box& r = lv.view.box;
  const double sx = double(r.w) / w, sy = double(r.h) / h;
  lv.box_i0 = first_sample_at(detection.x, r.x, sx, w);
  lv.box_i1 = first_sample_at(detection.x + detection.w, r.x, sx, w);
  lv.box_j0 = first_sample_at(detection.y, r.y, sy, h);
  lv.box_j1 = first_sample_at(detection.y + detection.h, r.y, sy, h);
  for (auto& sc : scratch_) {
    sc.depth.resize(std::max(sc.depth.size(), lv.view.size()));
    sc.columns.resize(std::max(sc.columns.size(), size_t(w)));
    if (s_.backend == RenderBackend::OSMesa) sc.frame_labels.resize(std::max(sc.frame_labels.size(), lv.view.size()));  // OSMesa writes labels too
  }
  return lv;
}

double PoseScorer::cost(const ScoringLevel& lv, const PoseParticle& p, FilterScratch& sc) const {
  auto draw = [&](const Camera& cam, const RenderItem* items, size_t count, float* buffer, int32_t* labels) {
    if (s_.backend == RenderBackend::OSMesa) sc.renderer->render(cam, items, count, buffer, labels);
    else sc.rasterizer.rasterize(cam, items, count, buffer, labels);
  };
  RenderItem item;
  item.mesh = lv.mesh;
  item.camera_from_object = to_pose(p).cast<float>();
  item.label = int32_t(fixed_.size());
  // Where this object is the nearest surface (it changed the composited depth; full frame: it
  // left its label), for the detection box's rows and columns that it reaches.
  const bool span_check = s_.min_box_span > 0 && lv.box_samples() > 0;
  if (!s_.full_frame) {
    std::memcpy(sc.depth.data(), lv.background.data(), lv.view.size() * sizeof(float));
    draw(lv.view.camera, &item, 1, sc.depth.data(), s_.backend == RenderBackend::OSMesa ? sc.frame_labels.data() : nullptr);
  } else {
    // The whole scene drawn over the table plane, then the ROI's rows copied out.
    std::memcpy(sc.frame.data(), frame_background_.data(), frame_background_.size() * sizeof(float));
    if (span_check) std::fill(sc.frame_labels.begin(), sc.frame_labels.end(), -1);
    sc.items.assign(fixed_.begin(), fixed_.end());
    sc.items.push_back(item);
    draw(camera_, sc.items.data(), sc.items.size(), sc.frame.data(),
         span_check || s_.backend == RenderBackend::OSMesa ? sc.frame_labels.data() : nullptr);
    const Box& b = lv.view.box;
    for (int y = 0; y < b.h; ++y)
      std::memcpy(sc.depth.data() + size_t(y) * size_t(b.w), sc.frame.data() + size_t(b.y + y) * size_t(camera_.width) + size_t(b.x),
                  size_t(b.w) * sizeof(float));
  }
  double cost = roi_cost(lv.view, sc.depth.data(), s_.likelihood) + support_.cost(p);
  if (span_check) {
    const int vw = lv.view.camera.width;
    const Box& b = lv.view.box;
    auto drawn = [&](int i, int j) {
      if (!s_.full_frame) {
        const size_t k = size_t(j) * size_t(vw) + size_t(i);
        return sc.depth[k] != lv.background[k];
      }
      return sc.frame_labels[size_t(b.y + j) * size_t(camera_.width) + size_t(b.x + i)] == item.label;
    };
    std::fill(sc.columns.begin() + lv.box_i0, sc.columns.begin() + lv.box_i1, uint8_t(0));
    int rows = 0;
    for (int j = lv.box_j0; j < lv.box_j1; ++j) {
      bool any = false;
      for (int i = lv.box_i0; i < lv.box_i1; ++i)
        if (drawn(i, j)) any = true, sc.columns[size_t(i)] = 1;
      rows += any;
    }
    int cols = 0;
    for (int i = lv.box_i0; i < lv.box_i1; ++i) cols += sc.columns[size_t(i)];
    const double span = std::min(double(rows) / double(lv.box_j1 - lv.box_j0), double(cols) / double(lv.box_i1 - lv.box_i0));
    if (span < s_.min_box_span) cost += s_.likelihood.truncation * (1.0 - span / s_.min_box_span);
  }
  return cost;
}

TableSupport table_support_for(const FilterSettings& s, const Mesh& mesh) {
  const bool support = s.table_support && s.table_background && (!s.three_dof || s.free_height);
  return support ? TableSupport(mesh, s.camera_from_table, s.table_sink_tolerance, s.table_sink_weight) : TableSupport();
}

PoseMoves pose_moves_for(const FilterSettings& s, const Eigen::Vector3d& pivot) {
  PoseMoves moves;
  moves.three_dof = s.three_dof;
  moves.free_height = s.free_height;
  moves.camera_from_table = s.camera_from_table;
  moves.pivot = pivot;
  return moves;
}

}  // namespace srp
