// The named benchmark sets (generated on demand by `srp gen`, never committed):
//   household-3dof  22 scenes, 80 objects, 2-6 per scene, upright (3-DoF), packed tightly for
//                   heavy occlusion (after the paper's household occlusion dataset)
//   clutter-6dof    16 scenes, 72 objects, 3-7 per scene, arbitrary resting poses, stacks and
//                   containers (after the paper's own cluttered dataset)
//   tray            10 scenes: a tray and 3-5 objects in/on it or near it
#pragma once

#include "sim/dataset_writer.hpp"

#include <string>
#include <vector>

namespace srp::sim {

std::vector<std::string> benchmark_set_names();
// Throws SRP_E_INVALID_ARG naming the known sets for an unknown name.
DatasetSpec benchmark_set(const std::string& name);
// The same set with `scenes` scenes; a fixed object total is scaled in proportion (and kept
// within what the per-scene range allows).
DatasetSpec with_scene_count(DatasetSpec spec, int scenes);

}  // namespace srp::sim
