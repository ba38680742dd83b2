// Where to put a held object so that the action's relation holds: candidate resting poses on the
// table, on a supporter's top or inside a container, optionally inside a near-parent's proximity
// region. Preference order (documented): (1) the pose the goal scene shows relative to the target
// (the user's demonstration), also turned by multiples of 45 degrees and nudged by 2 cm (40
// candidates on top of max_candidates), (2) positions on rings over the target region (at 0, 1/4,
// 1/2, 3/4 and all of its radius, about 2.5 cm apart along each; on the table, rings every 5 cm
// out to 45 cm from where the object is, 5 cm apart along each, and three times the candidate
// budget, so that free table is found beyond a full tray), nearest to the demonstrated
// position first when there is a demonstration (so that an object whose own spot is out of reach
// does not take the middle of a tray that others still need), else from the centre outwards; every
// position first with one of four yaws (0, 90, -90, 180 degrees from the object's current yaw, in
// turn), then with the others. Ring candidates keep the tilt the object has now (resting on the
// same face). Heights come from dropping the object onto its support (bisection against the
// supporter's mesh with FCL); callers then check collisions, the relation (scene graph) and
// reachability, and the first feasible candidate wins.
#pragma once

#include "motion/collision_world.hpp"

#include <optional>
#include <vector>

namespace srp::motion {

struct PlaceTarget {
  int supporter = -1;    // world object index; -1 = the table
  bool inside = false;   // "in" a container (else "on")
  int near_parent = -1;  // world object index whose "near" region must hold the object; -1 = none
};

// Candidate poses (x, y, yaw applied to the object's current orientation; z not yet resolved).
std::vector<Pose> place_candidates(CollisionWorld& world, int object, const PlaceTarget& target,
                                   const std::optional<Pose>& preferred, int max_candidates);

// The candidate lowered onto its support: the lowest height (to 0.5 mm) at which it does not
// overlap the supporter (or the table). nullopt when it overlaps the supporter even from above.
std::optional<Pose> drop_onto_support(CollisionWorld& world, const ObjectModel& model, const Pose& candidate,
                                      int supporter);

// Highest / lowest vertex of the object's LOD-1 mesh at a pose, table z (metres).
double highest_point(const ObjectModel& model, const Pose& pose);
double lowest_point(const ObjectModel& model, const Pose& pose);

}  // namespace srp::motion
