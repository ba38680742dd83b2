// Synthetic tabletop frames for perception tests and benchmarks: catalog objects at known poses on
// a table, rendered with the CPU rasterizer, with seeded Gaussian depth noise, and the ground-truth
// visible boxes as detections. (The full Kinect-like sensor model lives in sim/; this is the small,
// dependency-free version perception's own tests need.)
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/scene.hpp"
#include "perceive/detections.hpp"

#include <cstdint>
#include <vector>

namespace srp {

class Catalog;

struct SyntheticFrame {
  DepthImage depth;
  Scene truth;                       // camera, camera_from_table, objects (score 1)
  std::vector<Detection> detections;  // one per visible object: visible box, its label, score
                                      // 0.9 - 0.05 * index (distinct, so the order is fixed)
};

// A camera at `distance` metres from the table origin looking down at `elevation_deg` above the
// table plane (table frame: z up, origin on the top).
Pose camera_from_table_looking_down(double distance, double elevation_deg);

// Renders the table (a 1.2 x 0.8 m top, when with_table) and `table_from_objects` (objects given
// in the TABLE frame) into `camera`, adds N(0, noise_sigma) depth noise (seeded), drops
// `dropout` of the pixels. Objects with fewer than 30 visible pixels get no detection.
SyntheticFrame render_synthetic_frame(const Catalog& catalog, const std::vector<SceneObject>& table_from_objects,
                                      const Camera& camera, const Pose& camera_from_table, double noise_sigma,
                                      double dropout, uint64_t seed, bool with_table = true);

// Pose errors with symmetry: translation error (metres) and the smallest rotation angle (radians)
// over the model's symmetries; for a continuous symmetry, the angle between the symmetry axes.
struct PoseError {
  double translation = 0, rotation = 0;
};
struct ObjectModel;
PoseError pose_error(const ObjectModel& model, const Pose& estimate, const Pose& truth);

}  // namespace srp
