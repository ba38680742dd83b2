// The segment detector: object proposals from the RGB-D frame alone, with no training and no
// templates (a detector kind beside LINEMOD, linemod_detector.hpp).
//
// 1. The table: the frame's camera_from_table when given, else fit_table_plane on the depth
//    (SRP_E_NO_SOLUTION when no plane fills enough of the view: no table in view).
// 2. Foreground: pixels with depth whose point lies between min_height and the tallest catalog
//    object (x max_size_factor) above the table; the floor beyond the table is below the plane.
// 3. Over-segmentation: 4-connected regions of foreground pixels. Two neighbours are never joined
//    across a depth jump (|dz| > depth_jump * z^2, at least min_depth_jump); a pixel where the
//    surface folds inwards (the normals normal_step pixels either side meet concavely at more than
//    concave_angle_deg: (n_q - n_p) . (p_q - p_p) < 0, the convexity test of LCCP, Stein et al.
//    2014) is a barrier, so an object standing on or against another comes apart at the crease.
//    Barrier pixels then join the region next to them (never across a jump).
// 4. Merge: a region smaller than min_pixels joins the neighbour it shares most border with
//    (without a jump): handles, rims and fragments around missing depth.
// 5. Each region's 3-D extent in the table frame: height (top above the region's own base, or the
//    table when the base is near it) and the footprint's two principal lengths (robust percentiles).
//    Regions no catalog object could be are dropped with the reason kept: too small, too flat,
//    too large, no catalog object fits the extent, or beyond max_proposals.
// 6. Labels (segment_labels.hpp): the top_k catalog objects by extent score.
// Deterministic; the work is linear in the pixels (a 640x480 frame takes tens of milliseconds).
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"
#include "io/image_io.hpp"
#include "perceive/detections.hpp"
#include "perceive/segment_labels.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace srp {

class Catalog;

struct SegmentOptions {
  double min_height = 0.012;        // metres above the table; below is the table (and its noise)
  double depth_jump = 0.015;        // per metre of depth squared: |dz| > depth_jump * z^2 cuts
  double min_depth_jump = 0.006;    // metres; the cut threshold never goes below this
  double concave_angle_deg = 25;    // (0, 180)
  int normal_step = 5;              // pixels between the points a normal is taken from; 1..16
  int min_pixels = 500;             // per 640x480 pixels (scaled with the image's area); >= 1
  double max_size_factor = 1.3;     // extents above the largest catalog object's times this: too large
  int top_k = 3;                    // labels kept per proposal; 1..64
  double min_label_score = 1e-3;    // below for every catalog object: dropped (0, 1)
  int max_proposals = 32;           // kept proposals at most (the largest first); 1..1000
  uint64_t seed = 1;                // the table fit's RANSAC
};

// Throws SRP_E_INVALID_ARG naming prefix + the field.
void check_segment_options(const SegmentOptions& options, const std::string& prefix = "");

struct Proposal {
  Box box;
  int pixels = 0;
  Eigen::Vector3d extent{0, 0, 0};  // metres: height, footprint length, footprint width
  Eigen::Vector3d centre{0, 0, 0};  // table frame, metres: the footprint's centre, z the top
  std::map<int, double> scores;     // top_k catalog ids -> extent score in (0, 1]
  std::string dropped;              // empty when kept, else why it was dropped
};

struct SegmentResult {
  std::vector<Proposal> kept;       // by decreasing best label score, ties by more pixels
  std::vector<Proposal> dropped;
  LabelImage segments;              // per pixel: index into kept, -2 - index into dropped, -1 none
  Pose camera_from_table = Pose::Identity();
  bool table_fitted = false;        // true when fitted to the depth, false when given
};

class SegmentDetector {
 public:
  // Throws SRP_E_INVALID_ARG for out-of-range options or an empty catalog.
  SegmentDetector(const Catalog& catalog, const SegmentOptions& options);

  // depth: metres (0 = none) of the camera's size; color (may be null) the same size (unused by
  // the geometry; kept for the overlay). Throws SRP_E_INVALID_ARG (sizes), SRP_E_NO_SOLUTION (no
  // table given and none found).
  SegmentResult segment(const DepthImage& depth, const Camera& camera,
                        const std::optional<Pose>& camera_from_table) const;
  // The kept proposals as detections (box, top-k scores), in the same order.
  static std::vector<Detection> to_detections(const SegmentResult& result);

  const SegmentOptions& options() const { return options_; }
  const std::string& catalog_fingerprint() const { return catalog_fingerprint_; }
  int num_classes() const { return int(labeller_.size()); }

 private:
  SegmentOptions options_;
  ExtentLabeller labeller_;
  std::string catalog_fingerprint_;
  double max_object_size_ = 0;  // the largest catalog dimension, metres
  double min_object_side_ = 0;  // the smallest catalog object's smallest side, metres
};

// The proposals as JSON (kept and dropped, each with box, pixels, extent in millimetres, labels
// and the drop reason) and an overlay picture: each kept proposal's pixels tinted in its own
// colour with its box, dropped ones grey, over the colour image (or the depth).
std::string proposals_to_json(const SegmentResult& result);
RgbImage proposals_overlay(const SegmentResult& result, const DepthImage& depth, const RgbImage* color);

}  // namespace srp
