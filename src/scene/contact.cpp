// FCL BVH construction and distance queries.
#include "scene/contact.hpp"

#include "model/mesh_bvh.hpp"

#include <fcl/fcl.h>

namespace srp::scene {

struct ContactChecker::Impl {
  std::map<std::pair<const ObjectModel*, int>, std::shared_ptr<MeshBvh>> models;

  std::shared_ptr<MeshBvh> model(const ObjectModel& m, int lod) {
    auto& slot = models[{&m, lod}];
    if (!slot) slot = build_mesh_bvh(m.mesh_at_lod(lod));
    return slot;
  }
};

ContactChecker::ContactChecker() : impl_(std::make_unique<Impl>()) {}
ContactChecker::~ContactChecker() = default;

double ContactChecker::distance(const ObjectModel& a, const Pose& frame_from_a, const ObjectModel& b,
                                const Pose& frame_from_b, int lod) {
  fcl::CollisionObjectd oa(impl_->model(a, lod), fcl::Transform3d(frame_from_a.matrix()));
  fcl::CollisionObjectd ob(impl_->model(b, lod), fcl::Transform3d(frame_from_b.matrix()));
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace srp::scene
