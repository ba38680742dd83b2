// Distances from points to a mesh's surface, for the geometric symmetry search: area-uniform
// surface samples, the nearest of a dense sample (fast, for ICP correspondences) and the exact
// distance to the triangles (for the deviation a symmetry is judged by). Both look only at the
// uniform grid cells around the query, so they answer "far" past a fixed reach instead of
// searching the whole mesh.
#pragma once

#include "model/mesh.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace srp {

// `count` points spread over the surface in proportion to area (stratified; the same points for
// the same seed). SRP_E_INVALID_ARG when the triangles have no area.
std::vector<Eigen::Vector3d> surface_samples(const Mesh& mesh, int count, uint64_t seed);

// One thread at a time: distance() marks the triangles it has tested with a per-query stamp.
class SurfaceDistance {
 public:
  // `cell`: the grid's cell size (metres), the distance up to which distance() is exact (raised to
  // 1/160 of the mesh's longest side when smaller).
  SurfaceDistance(const Mesh& mesh, double cell, int dense_samples);

  // The nearest point of the dense sample within two cells (on_surface; p itself when none) and
  // its distance (two cells when none).
  double nearest_sample(const Eigen::Vector3d& p, Eigen::Vector3d& on_surface) const;
  // The exact distance to the surface when it is at most one cell; otherwise at least about one
  // cell (the dense sample's estimate, at most two cells).
  double distance(const Eigen::Vector3d& p) const;

 private:
  struct Grid {  // items binned by cell, compressed rows: cell k holds items[start[k] .. start[k + 1])
    std::vector<uint32_t> start, items;
  };
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;
  bool inside(const Eigen::Vector3i& c) const;
  size_t index(const Eigen::Vector3i& c) const;

  const Mesh& mesh_;
  double cell_;
  Eigen::Vector3d lo_;
  int dims_[3] = {1, 1, 1};
  std::vector<Eigen::Vector3d> points_;
  Grid point_grid_, triangle_grid_;
  mutable std::vector<uint32_t> seen_;  // per triangle: the query that last tested it
  mutable uint32_t query_ = 0;
};

}  // namespace srp
