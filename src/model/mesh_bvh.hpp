// FCL geometry from our meshes: one bounding-volume hierarchy (OBBRSS) per mesh, shared by the
// scene graph's contact checks, the benchmark world's penetration checks and the motion planner's
// collision world.
#pragma once

#include "core/pose.hpp"
#include "model/mesh.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <memory>

namespace srp {

using MeshBvh = fcl::BVHModel<fcl::OBBRSSd>;

// Builds the hierarchy over the mesh's triangles (vertices in metres, as stored).
std::shared_ptr<MeshBvh> build_mesh_bvh(const Mesh& mesh);

inline fcl::Transform3d to_fcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}

}  // namespace srp
