#include "motion/place_poses.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srp::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

double lowest_z(const ObjectModel& model, const Eigen::Matrix3d& rotation) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& v : model.mesh_at_lod(1).vertices) z = std::min(z, rotation.row(2).dot(v.cast<double>()));
  return z;
}

Pose at_height(Pose p, double z) {
  p.translation().z() = z;
  return p;
}

}  // namespace

double highest_point(const ObjectModel& model, const Pose& pose) {
  double z = -std::numeric_limits<double>::infinity();
  for (const auto& v : model.mesh_at_lod(1).vertices) z = std::max(z, (pose * v.cast<double>()).z());
  return z;
}

double lowest_point(const ObjectModel& model, const Pose& pose) { return pose.translation().z() + lowest_z(model, pose.linear()); }

std::vector<Pose> place_candidates(CollisionWorld& world, int object, const PlaceTarget& target,
                                   const std::optional<Pose>& preferred, int max_candidates) {
  const ObjectModel& model = world.object_model(object);
  const Pose current = world.object_pose(object);
  const bool on_table = target.supporter < 0 && target.near_parent < 0;
  const Eigen::Vector3d size = model.bbox.sizes();
  const double child_radius = 0.5 * std::max(size.x(), size.y());
  // The target region: a centre and the radii of the rings sampled around it.
  Eigen::Vector2d centre = current.translation().head<2>();
  std::vector<double> radii;
  auto rings = [&](double radius) {
    radius = std::max(0.0, radius);
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0})
      if (f == 0.0 || radius > 1e-3) radii.push_back(f * radius);
  };
  if (target.near_parent >= 0) {
    const ObjectModel& parent = world.object_model(target.near_parent);
    const Pose tp = world.object_pose(target.near_parent);
    if (parent.proximity) {
      centre = (tp * parent.proximity->object_from_region).translation().head<2>();
      const Eigen::Vector3d& s = parent.proximity->size;
      rings(parent.proximity->shape == ProximityRegion::Shape::Cylinder ? s.x() * 0.8 : 0.4 * std::min(s.x(), s.y()));
    } else {
      // "near" by distance: a ring just outside the parent's footprint.
      centre = (tp * parent.bbox.center()).head<2>();
      const double r = 0.5 * std::max(parent.bbox.sizes().x(), parent.bbox.sizes().y()) + child_radius + 0.02;
      radii = {r, 1.1 * r};
    }
  } else if (target.supporter >= 0) {
    const ObjectModel& s = world.object_model(target.supporter);
    const Pose ts = world.object_pose(target.supporter);
    centre = (ts * s.bbox.center()).head<2>();
    rings(0.5 * std::min(s.bbox.sizes().x(), s.bbox.sizes().y()) - child_radius);
  } else {
    // The table: rings out to 45 cm, 5 cm apart, so that an object taken out of a full tray finds
    // free table beyond the tray's rim (the candidates nearest to where it is come first).
    for (double r = 0; r <= 0.45 + 1e-9; r += 0.05) radii.push_back(r);
  }
  std::vector<Pose> out;
  // Turned by `yaw` about the table's z axis through the object's box centre, moved by (dx, dy).
  auto turned = [&](const Pose& p, double yaw, double dx, double dy) {
    const Eigen::Vector3d c = p * model.bbox.center();
    Pose q = p;
    q.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * p.linear();
    q.translation() += c - q * model.bbox.center() + Eigen::Vector3d(dx, dy, 0);
    return q;
  };
  if (preferred) {
    // The demonstrated pose, then turned (the relation does not fix the yaw, and another yaw may
    // make the grasp reachable), then nudged by 2 cm.
    const double d = 0.02;
    const double nudges[5][2] = {{0, 0}, {d, 0}, {-d, 0}, {0, d}, {0, -d}};
    for (const auto& n : nudges)
      for (double yaw : {0.0, kPi / 2, -kPi / 2, kPi, kPi / 4, -kPi / 4, 3 * kPi / 4, -3 * kPi / 4})
        out.push_back(turned(*preferred, yaw, n[0], n[1]));
  }
  // Positions ring by ring, about 2.5 cm apart along each ring (at least 8 per ring). Every
  // position is tried with one yaw (cycling through the four) before any is tried with the others,
  // so that the budget covers the whole region rather than four yaws of its middle.
  std::vector<Eigen::Vector2d> positions;
  for (double r : radii) {
    const double spacing = on_table ? 0.05 : 0.025;
    const int directions = r < 1e-9 ? 1 : std::max(8, int(std::ceil(2 * kPi * r / spacing)));
    for (int d = 0; d < directions; ++d) {
      const double a = 2 * kPi * (d + 0.5 * (positions.size() % 2)) / directions;
      positions.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  // With a demonstration, the positions nearest to where it has the object come first: in a
  // container that will hold several objects, the demonstrated spot (when it cannot be used as it
  // is) is the one that leaves the others' spots free, where the centre would block them all.
  if (preferred) {
    const Eigen::Vector2d want = (*preferred * model.bbox.center()).head<2>();
    std::stable_sort(positions.begin(), positions.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - want).squaredNorm() < (b - want).squaredNorm();
    });
  }
  const double yaws[4] = {0.0, kPi / 2, -kPi / 2, kPi};
  const size_t limit = size_t(max_candidates) * (on_table ? 3 : 1) + (preferred ? 40 : 0);
  for (int pass = 0; pass < 4 && out.size() < limit; ++pass)
    for (size_t i = 0; i < positions.size() && out.size() < limit; ++i) {
      const double yaw = yaws[(i + size_t(pass)) % 4];
      Pose p = Pose::Identity();
      p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * current.linear();
      // positions[i] is where the object's box centre goes.
      const Eigen::Vector3d offset = p.linear() * model.bbox.center();
      p.translation() = Eigen::Vector3d(positions[i].x() - offset.x(), positions[i].y() - offset.y(),
                                        current.translation().z());
      out.push_back(p);
    }
  return out;
}

std::optional<Pose> drop_onto_support(CollisionWorld& world, const ObjectModel& model, const Pose& candidate, int supporter) {
  const double on_table = -lowest_z(model, candidate.linear()) + 0.0005;
  if (supporter < 0) return at_height(candidate, on_table);
  const ObjectModel& s = world.object_model(supporter);
  double hi = highest_point(s, world.object_pose(supporter)) + on_table + 0.002;
  if (world.object_hits(model, at_height(candidate, hi), supporter)) return std::nullopt;
  double lo = on_table;
  if (!world.object_hits(model, at_height(candidate, lo), supporter)) return std::nullopt;  // misses the supporter
  while (hi - lo > 0.0005) {
    const double mid = 0.5 * (lo + hi);
    (world.object_hits(model, at_height(candidate, mid), supporter) ? lo : hi) = mid;
  }
  return at_height(candidate, hi);
}

}  // namespace srp::motion
