// Grasp candidates for an object: the catalog's precomputed grasps first, then grasps generated
// from its mesh for the way it rests now, so that an object lying on its side, or standing in a
// tray, still has grasps from above:
//  - containers (support "in") without catalog grasps: rim pinches at the four side midpoints;
//  - every other object: for the object axis that points up (of its three box axes, the one
//    closest to the table's up), top grasps approaching down along it with the fingers across
//    each horizontal box axis whose width fits the gripper's opening (at the middle and, for a
//    long object, a quarter of the way to each end), and side grasps at mid height approaching
//    along each horizontal axis, fingers across the other.
// Object frame, TCP convention of the catalog: z = approach, x = across the fingers, origin
// between the pads.
#pragma once

#include "model/catalog.hpp"

#include <vector>

namespace srp::motion {

struct GraspCandidate {
  Pose object_from_tcp = Pose::Identity();
  int catalog_index = -1;  // index into the catalog's grasps, -1 for a generated grasp
};

// `table_from_object`: how the object rests now (default: upright, its +z up).
std::vector<GraspCandidate> grasp_candidates(const ObjectModel& object, double max_opening,
                                             const Pose& table_from_object = Pose::Identity());

// Orders candidates for an object at table_from_object: approaches from above first (the approach
// direction's downward component), then the catalog order. Returns indices into `candidates`.
std::vector<size_t> order_grasps(const std::vector<GraspCandidate>& candidates, const Pose& table_from_object);

}  // namespace srp::motion
