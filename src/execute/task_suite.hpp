// A generated suite of tray-setting tasks over the built-in tableware: random goal arrangements
// and cluttered starts, drawn by family, deterministic per seed, each physically settled and
// checked before it is kept (so every task is reachable and its relations are what it says).
//
// Goal families (the tray stands where the built-in tasks have it):
//   pack        two or three objects in the tray, maybe one aside on the table
//   plate-stack the plate in the tray with something on it, maybe one more in the tray
//   bowl-fill   the bowl in the tray (or on the table) with the cup or the can in it
//   box-stack   the box in the tray with the mug, cup or can on it
//   unpack      nothing or one object in the tray, the others on the table
//   table-set   the plate on the table with something on it, the rest near it or in the tray
// Start families:
//   scattered   every object upright on the table
//   in-tray     one or two of the objects already in the tray (the goal's or not)
//   stacked     a stack that the goal does not have (plate on the bowl, cup or can in the bowl,
//               bowl or mug on the plate, can or cup on the box), the rest scattered
//   tray-full   the tray filled with what the goal does not want there
// A draw is kept when every object settles (Bullet) where it was put, the scene graph reads the
// intended relations, the table-level objects stand where the arm reaches and the head camera
// sees, every object that carries nothing can be picked where it stands (in the goal and in the
// start), and the start differs from the goal in at least one goal relation.
#pragma once

#include "execute/tray_tasks.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace srp::execute {

struct TaskSuiteOptions {
  int count = 100;
  uint64_t seed = 1;
  int max_draws = 60;  // per task: arrangements drawn before the task is skipped (fewer tasks)
  int threads = 1;     // tasks drawn in parallel (the result does not depend on it)
};

// `count` tasks; task i draws from its own sub-stream of `seed` (Rng::derive), so a suite of 50
// is the first 50 of a suite of 100. Families cycle over the tasks (goal family i % 6, start
// family (i / 6) % 4), so every pair occurs. Throws SRP_E_INVALID_ARG for count < 1, and
// SRP_E_NO_SOLUTION when the catalog lacks the tableware ids.
std::vector<TrayTask> generate_tray_tasks(const Catalog& catalog, const motion::RobotModel& robot,
                                          const TaskSuiteOptions& options);

const std::vector<std::string>& goal_family_names();
const std::vector<std::string>& start_family_names();

}  // namespace srp::execute
