// The supporting table plane from a depth image, for when the caller gives no camera_from_table:
// RANSAC on back-projected points (deterministic seed) followed by a least-squares refit on the
// inliers. The largest plane wins — in a tabletop view that is the table.
#pragma once

#include "core/camera.hpp"
#include "core/image.hpp"
#include "core/pose.hpp"

#include <cstdint>

namespace srp {

struct TablePlaneOptions {
  int stride = 4;                  // use every stride-th pixel in x and y
  int iterations = 300;            // RANSAC samples
  double inlier_distance = 0.01;   // metres
  uint64_t seed = 1;
  double min_inlier_fraction = 0.1;  // of all sampled pixels (valid or not); below: SRP_E_NO_SOLUTION
};

struct TablePlane {
  Pose camera_from_table = Pose::Identity();  // z = plane normal towards the camera, origin on the plane
  double inlier_fraction = 0;
};

// Throws SRP_E_INVALID_ARG (depth and camera sizes differ), SRP_E_NO_SOLUTION (fewer than 3 valid
// points, or no plane holds min_inlier_fraction of them).
TablePlane fit_table_plane(const DepthImage& depth, const Camera& camera, const TablePlaneOptions& options = {});

}  // namespace srp
