// FCL checks of settled scenes (see contact_check.hpp). One BVH per model, built on first use.
#include "sim/contact_check.hpp"

#include "model/mesh_bvh.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

namespace srp::sim {

double lowest_point(const ObjectModel& model, const Pose& table_from_object) {
  double z = std::numeric_limits<double>::infinity();
  const Eigen::Matrix3d r = table_from_object.linear();
  const double tz = table_from_object.translation().z();
  for (const auto& v : model.mesh.vertices) z = std::min(z, r.row(2).dot(v.cast<double>()) + tz);
  return z;
}

struct ContactChecker::Impl {
  std::map<const ObjectModel*, std::shared_ptr<MeshBvh>> models;

  std::shared_ptr<MeshBvh> bvh(const ObjectModel& m) {
    auto& slot = models[&m];
    if (!slot) slot = build_mesh_bvh(m.mesh);
    return slot;
  }
};

ContactChecker::ContactChecker() : impl_(std::make_unique<Impl>()) {}
ContactChecker::~ContactChecker() = default;

PenetrationReport ContactChecker::max_penetration(const std::vector<const ObjectModel*>& models,
                                                  const std::vector<Pose>& poses) {
  PenetrationReport report;
  const size_t n = models.size();
  for (size_t i = 0; i < n; ++i) {
    const double depth = -lowest_point(*models[i], poses[i]);
    if (depth > report.max_depth) report = {depth, int(i), -1};
  }
  for (size_t i = 0; i < n; ++i) {
    fcl::CollisionObjectd a(impl_->bvh(*models[i]), to_fcl(poses[i]));
    for (size_t j = i + 1; j < n; ++j) {
      fcl::CollisionObjectd b(impl_->bvh(*models[j]), to_fcl(poses[j]));
      fcl::CollisionRequestd request(100000, true);
      fcl::CollisionResultd result;
      fcl::collide(&a, &b, request, result);
      for (size_t c = 0; c < result.numContacts(); ++c) {
        const double depth = result.getContact(c).penetration_depth;
        if (depth > report.max_depth) report = {depth, int(i), int(j)};
      }
    }
  }
  return report;
}

double ContactChecker::distance(const ObjectModel& a, const Pose& pa, const ObjectModel& b, const Pose& pb) {
  fcl::CollisionObjectd oa(impl_->bvh(a), to_fcl(pa));
  fcl::CollisionObjectd ob(impl_->bvh(b), to_fcl(pb));
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(0.0, result.min_distance);
}

std::vector<bool> ContactChecker::supported(const std::vector<const ObjectModel*>& models,
                                            const std::vector<Pose>& poses, double tolerance) {
  const size_t n = models.size();
  std::vector<double> low(n);
  for (size_t i = 0; i < n; ++i) low[i] = lowest_point(*models[i], poses[i]);
  std::vector<bool> ok(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (low[i] <= tolerance) {
      ok[i] = true;
      continue;
    }
    for (size_t j = 0; j < n && !ok[i]; ++j)
      if (j != i && low[j] < low[i] && distance(*models[i], poses[i], *models[j], poses[j]) <= tolerance)
        ok[i] = true;
  }
  return ok;
}

}  // namespace srp::sim
