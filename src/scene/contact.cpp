// FCL BVH construction and distance queries.
#include "scene/contact.hpp"

#include <fcl/fcl.h>

namespace srp::scene {

struct ContactChecker::Impl {
  std::map<std::pair<const ObjectModel*, int>, std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>> models;

  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model(const ObjectModel& m, int lod) {
    auto& slot = models[{&m, lod}];
    if (slot) return slot;
    const Mesh& mesh = m.mesh_at_lod(lod);
    std::vector<fcl::Vector3d> v;
    v.reserve(mesh.vertices.size());
    for (const auto& p : mesh.vertices) v.push_back(p.cast<double>());
    std::vector<fcl::Triangle> t;
    t.reserve(mesh.triangles.size());
    for (const auto& tri : mesh.triangles) t.emplace_back(tri[0], tri[1], tri[2]);
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    bvh->beginModel(int(t.size()), int(v.size()));
    bvh->addSubModel(v, t);
    bvh->endModel();
    slot = bvh;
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
