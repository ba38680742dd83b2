// Mesh-to-mesh distance through FCL, for the geometric check behind the support heuristics: a child
// is only `on`/`in` its chosen supporter when the meshes come within the contact tolerance.
#pragma once

#include "core/pose.hpp"
#include "model/catalog.hpp"

#include <map>
#include <memory>
#include <utility>

namespace srp::scene {

// Builds one FCL BVH (OBBRSS) per (object, lod) on first use and keeps it for the cache's lifetime.
class ContactChecker {
 public:
  ContactChecker();
  ~ContactChecker();
  ContactChecker(const ContactChecker&) = delete;
  ContactChecker& operator=(const ContactChecker&) = delete;

  // Smallest distance between the two meshes in metres (0 when they intersect).
  double distance(const ObjectModel& a, const Pose& frame_from_a, const ObjectModel& b, const Pose& frame_from_b,
                  int lod);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srp::scene
