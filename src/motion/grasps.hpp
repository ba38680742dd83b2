// Grasp candidates for an object: the catalog's precomputed grasps, or, when it has none, grasps
// generated from its shape class (bounding box of the mesh): rim pinches for containers (support
// "in"), top grasps across the narrower horizontal side and side grasps at mid height for the rest,
// kept only where the width between the fingers fits the gripper's opening. Object frame, TCP
// convention of the catalog: z = approach, x = across the fingers, origin between the pads.
#pragma once

#include "model/catalog.hpp"

#include <vector>

namespace srp::motion {

struct GraspCandidate {
  Pose object_from_tcp = Pose::Identity();
  int catalog_index = -1;  // index into the catalog's grasps, -1 for a generated grasp
};

std::vector<GraspCandidate> grasp_candidates(const ObjectModel& object, double max_opening);

// Orders candidates for an object at table_from_object: approaches from above first (the approach
// direction's downward component), then the catalog order. Returns indices into `candidates`.
std::vector<size_t> order_grasps(const std::vector<GraspCandidate>& candidates, const Pose& table_from_object);

}  // namespace srp::motion
