// Per-object geometry in the table frame (z up, origin on the table top) that the scene graph's
// support and proximity rules need: the transformed mesh's height range, centroid, and the convex
// hulls of its lowest and highest vertices projected on the table (bottom/top regions).
#pragma once

#include "core/pose.hpp"
#include "model/catalog.hpp"
#include "scene/footprint.hpp"

namespace srp::scene {

struct ObjectGeometry {
  const ObjectModel* model = nullptr;
  int lod = 1;
  Pose table_from_object = Pose::Identity();
  double z_min = 0, z_max = 0;  // heights above the table plane
  Eigen::Vector3d centroid{0, 0, 0};  // centre of the transformed vertices' box
  Polygon bottom, top;          // projected regions (convex hulls)
  double radius = 0;            // footprint radius about the centroid (whole object)
  bool axis_aligned = true;     // one object axis within the alignment tolerance of gravity
  double height() const { return z_max - z_min; }
};

// `band`: vertices within this height of the lowest (highest) point form the bottom (top) region;
// capped at a quarter of the object's height. `alignment_cos`: cos of the axis tolerance.
ObjectGeometry compute_object_geometry(const ObjectModel& model, const Pose& table_from_object, int lod,
                                       double band, double alignment_cos);

}  // namespace srp::scene
