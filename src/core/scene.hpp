// A scene: which catalog objects are where, seen by which camera. The common currency between the
// renderer, the dataset readers, perception (its output) and the scene graph (its input).
#pragma once

#include "core/camera.hpp"
#include "core/pose.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srp {

struct SceneObject {
  int object_id = 0;                 // catalog id
  Pose camera_from_object = Pose::Identity();
  double score = 1.0;                // confidence / likelihood; 1 for ground truth
};

struct Scene {
  Camera camera;
  std::optional<Pose> camera_from_table;  // table frame: z up (against gravity), origin on the top
  std::vector<SceneObject> objects;
};

}  // namespace srp
