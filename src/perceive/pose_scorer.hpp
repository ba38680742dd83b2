// d of one object's pose, the quantity every stage of DIGEST's search minimises (the particle
// filter, its flip test and turn check, the scene refinement): the object rendered over a
// background and compared with the observed depth in a region of interest (likelihood.hpp), plus
// the priors of FilterSettings (table support, detection span).
//
// A ScoringLevel is one ROI at one sampling resolution with one mesh. Fast path: the background
// (the table plane and the fixed objects) is rendered into the ROI once, and each pose draws only
// its object over a copy. Reference path (FilterSettings::full_frame): each pose renders the whole
// frame, the table plane, every fixed object and itself, and d is taken over the ROI's pixels at
// the image's own resolution; FilterSettings::backend picks the CPU rasterizer or OSMesa.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "perceive/likelihood.hpp"
#include "perceive/pose_moves.hpp"
#include "render/cpu_rasterizer.hpp"
#include "render/renderer.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace srp {

struct FilterSettings;

// Per-thread scratch: a rasterizer and a depth buffer (grown once, reused); for the reference
// configuration also its OSMesa renderer (made on first use), a full-frame depth and label buffer
// and the list of items drawn per pose.
struct FilterScratch {
  Rasterizer rasterizer;
  std::vector<float> depth;
  std::unique_ptr<DepthRenderer> renderer;
  std::vector<float> frame;
  std::vector<int32_t> frame_labels;
  std::vector<RenderItem> items;
  std::vector<uint8_t> columns;  // per sample column of a view: reached by the silhouette
};

struct ScoringLevel {
  RoiView view;
  std::vector<float> background;  // fast path: the table plane and the fixed objects in the ROI
  const Mesh* mesh = nullptr;
  // The samples whose centres lie inside the detection box: columns [box_i0, box_i1), rows
  // [box_j0, box_j1) of the view.
  int box_i0 = 0, box_i1 = 0, box_j0 = 0, box_j1 = 0;
  size_t box_samples() const { return size_t(box_i1 - box_i0) * size_t(box_j1 - box_j0); }
};

class PoseScorer {
 public:
  // `fixed`: the other objects, drawn behind (in depth order with) the scored one; `settings` and
  // every argument must outlive the scorer.
  PoseScorer(const DepthImage& depth, const Camera& camera, const std::vector<RenderItem>& fixed,
             const FilterSettings& settings, const TableSupport& support, std::vector<FilterScratch>& scratch);

  // The level of `roi` sampled at most max_side pixels on its long side (full frame: 1:1), its
  // background drawn, every scratch grown to hold it.
  ScoringLevel make_level(const Box& roi, const Box& detection, int max_side, const Mesh& mesh);

  // d of pose p at the level, drawn in sc's buffers.
  double cost(const ScoringLevel& lv, const PoseParticle& p, FilterScratch& sc) const;

 private:
  const DepthImage& depth_;
  const Camera& camera_;
  const std::vector<RenderItem>& fixed_;
  const FilterSettings& s_;
  const TableSupport& support_;
  std::vector<FilterScratch>& scratch_;
  std::vector<float> frame_background_;  // full frame: the table plane (or nothing), whole image
};

// The prior and the moves of FilterSettings for one object: table support for its mesh when the
// table is known and the pose can sink (3-DoF: only with the height free), else disabled; moves
// in its mode about `pivot`.
TableSupport table_support_for(const FilterSettings& settings, const Mesh& mesh);
PoseMoves pose_moves_for(const FilterSettings& settings, const Eigen::Vector3d& pivot);

}  // namespace srp
