// The verdict on a finished tray task, judged in the simulator's true final scene: the goal's
// relations hold (every object's supporter, on / in, and the goal's near pairs), every object rests
// as in the goal (its up axis within `tilt_tolerance_deg` of the goal's: a cup on its side on the
// box is not "a cup on the box"), nothing is unsupported, nothing interpenetrates, and the scene is
// statically stable (each object settled once more with Bullet, alone dynamic among the others
// frozen, moves no more than `stable_distance` and tilts no more than `stable_angle_deg`; an object
// that carries others is not moved).
#pragma once

#include "core/scene.hpp"
#include "model/catalog.hpp"

#include <string>
#include <vector>

namespace srp::execute {

struct VerdictOptions {
  double tilt_tolerance_deg = 20;
  double stable_distance = 0.01;   // metres
  double stable_angle_deg = 5;
  double max_penetration = 0.003;  // metres
};

struct TaskVerdict {
  bool relations_hold = false;
  bool rest_as_goal = false;   // up axes within the tolerance of the goal's
  bool supported = false;      // nothing unsupported (floating)
  bool penetration_free = false;
  bool stable = false;
  bool success = false;        // all of the above
  std::vector<std::string> missing;   // goal relations that do not hold
  std::vector<std::string> problems;  // "cup tilted 84 deg from the goal's up axis", ...
};

// Both scenes need camera_from_table and the same objects (by id); extra objects in `final_scene`
// are judged for support, penetration and stability only.
TaskVerdict judge_task(const Catalog& catalog, const Scene& goal, const Scene& final_scene, const VerdictOptions& options = {});

}  // namespace srp::execute
