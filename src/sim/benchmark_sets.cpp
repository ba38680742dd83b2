// The named benchmark sets (see benchmark_sets.hpp).
#include "sim/benchmark_sets.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>

namespace srp::sim {

std::vector<std::string> benchmark_set_names() { return {"household-3dof", "clutter-6dof", "tray"}; }

DatasetSpec benchmark_set(const std::string& name) {
  DatasetSpec s;
  s.name = name;
  if (name == "household-3dof") {
    s.scenes = 22, s.total_objects = 80, s.min_objects = 2, s.max_objects = 6;
    s.scene.mode = PoseMode::Upright;
    s.scene.spread = 0.08;  // tight packing: objects hide each other from most views
    s.scene.gap = 0.003;
  } else if (name == "clutter-6dof") {
    s.scenes = 16, s.total_objects = 72, s.min_objects = 3, s.max_objects = 7;
    s.scene.mode = PoseMode::Arbitrary;
    s.scene.stack_probability = 0.5;
    s.scene.spread = 0.14;
  } else if (name == "tray") {
    s.scenes = 10, s.total_objects = 0, s.min_objects = 4, s.max_objects = 6;  // the tray + 3-5
    s.scene.mode = PoseMode::Arbitrary;
    s.scene.tray_scene = true;
    s.scene.standing_probability = 0.7;
    s.scene.spread = 0.12;
  } else {
    std::string known;
    for (const auto& n : benchmark_set_names()) known += (known.empty() ? "" : ", ") + n;
    fail(SRP_E_INVALID_ARG, "unknown benchmark set '" + name + "' (known: " + known + ")");
  }
  return s;
}

DatasetSpec with_scene_count(DatasetSpec spec, int scenes) {
  if (scenes < 1) fail(SRP_E_INVALID_ARG, "--scenes must be at least 1 (got " + std::to_string(scenes) + ")");
  if (spec.total_objects > 0) {
    const int scaled = int(std::lround(double(spec.total_objects) * scenes / spec.scenes));
    spec.total_objects = std::clamp(scaled, scenes * spec.min_objects, scenes * spec.max_objects);
  }
  spec.scenes = scenes;
  return spec;
}

}  // namespace srp::sim
