// Triangle meshes in metres, object frame. Loaded through assimp (PLY, OBJ, STL, glTF, ...), written
// as binary PLY, simplified with meshoptimizer for fast rendering.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace srp {

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;            // metres, object frame
  std::vector<std::array<uint8_t, 3>> colors;       // per-vertex RGB; empty or one per vertex
  std::vector<std::array<uint32_t, 3>> triangles;   // counter-clockwise seen from outside

  size_t num_vertices() const { return vertices.size(); }
  size_t num_triangles() const { return triangles.size(); }
  Eigen::AlignedBox3d bounds() const;
  double diameter() const;  // largest distance between two vertices (exact for < 20k vertices,
                            // else over the convex-hull-ish extreme points; within 1 %)
  // The area-weighted centroid of the surface (object frame): a point on a curved object's body,
  // where its bounding box's centre may lie outside it (a banana's), and near a mug's body axis
  // (the handle's area is small). The bounds' centre for a mesh without area.
  Eigen::Vector3d surface_centroid() const;
};

// Loads `path` with assimp, merging every sub-mesh, applying node transforms, scaling by
// `unit_scale` (metres per file unit). Throws srp::Error: SRP_E_NOT_FOUND (no such file),
// SRP_E_FORMAT (assimp failed to parse, no triangles, a NaN/inf vertex, an index out of range),
// each message naming the file.
Mesh load_mesh(const std::string& path, double unit_scale);

// Writes binary little-endian PLY with per-vertex colour when present (millimetre or metre units as
// given by `unit_scale`: file value = metres / unit_scale). Throws SRP_E_IO.
void write_ply(const Mesh& mesh, const std::string& path, double unit_scale = 1.0);

// A simplified copy of about `target_triangles` triangles (meshoptimizer's edge-collapse
// simplifier with a fallback to its sloppy simplifier when topology blocks the target). Returns a
// copy when the mesh is already small enough.
Mesh simplify_mesh(const Mesh& mesh, size_t target_triangles);

// Checks that every vertex is finite and every index in range; `what` names the source in errors.
void validate_mesh(const Mesh& mesh, const std::string& what);

}  // namespace srp
