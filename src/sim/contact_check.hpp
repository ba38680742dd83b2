// Independent checks of a settled scene with FCL on the real meshes (not Bullet's hulls):
// interpenetration depth between objects and into the table, and whether each object is supported
// (touches the table or an object below it).
#pragma once

#include "core/pose.hpp"
#include "model/catalog.hpp"

#include <map>
#include <memory>
#include <vector>

namespace srp::sim {

struct PenetrationReport {
  double max_depth = 0;     // metres; 0 when nothing overlaps
  int first = -1, second = -1;  // the worst pair; second = -1 means the table
};

class ContactChecker {
 public:
  ContactChecker();
  ~ContactChecker();
  ContactChecker(const ContactChecker&) = delete;
  ContactChecker& operator=(const ContactChecker&) = delete;

  // Deepest interpenetration among the objects and between each object and the table top z = 0.
  PenetrationReport max_penetration(const std::vector<const ObjectModel*>& models,
                                    const std::vector<Pose>& table_from_object);
  // Smallest distance between two placed objects (0 when they touch or overlap).
  double distance(const ObjectModel& a, const Pose& pose_a, const ObjectModel& b, const Pose& pose_b);
  // True when object i's lowest point is within `tolerance` of the table, or it is within
  // `tolerance` of an object whose lowest point is lower than its own.
  std::vector<bool> supported(const std::vector<const ObjectModel*>& models,
                              const std::vector<Pose>& table_from_object, double tolerance);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Lowest z of a model's vertices placed at `table_from_object`.
double lowest_point(const ObjectModel& model, const Pose& table_from_object);

}  // namespace srp::sim
