// The moves of DIGEST's pose search, shared by the particle filter and the scene refinement: a
// pose as a particle (camera_from_object translation and rotation), its diffusion by zero-mean
// Gaussian noise in 6-DoF or in the table's 3 (or 4) degrees of freedom, and the table-support
// prior that joins d wherever a pose is scored.
#pragma once

#include "core/pose.hpp"
#include "core/random.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace srp {

struct Mesh;

struct PoseParticle {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  // camera_from_object translation
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

Pose to_pose(const PoseParticle& p);
PoseParticle to_particle(const Pose& pose);

// The moves of a particle in the pose space of the search. 6-DoF: any rotation about the
// object's `pivot` (object frame) and any translation. 3-DoF: x, y in the table plane and a yaw
// about the table normal, the pivot staying at its height (free_height: the height moves too).
struct PoseMoves {
  bool three_dof = false;
  bool free_height = false;
  Pose camera_from_table = Pose::Identity();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();

  // Diffusion by zero-mean Gaussian noise: 6-DoF, a random axis-angle rotation (sigma_r per axis)
  // and a translation of sigma_t per camera axis; 3-DoF, sigma_t per table axis (the height half
  // of it) and sigma_r of yaw.
  PoseParticle diffuse(const PoseParticle& parent, Rng& rng, double sigma_t, double sigma_r) const;

  // The number of coordinate steps: 6-DoF 6 (along and about the object's x, y, z), 3-DoF 3
  // (table x, y, yaw) or 4 with the height free.
  int step_count() const { return three_dof ? (free_height ? 4 : 3) : 6; }
  bool step_turns(int index) const { return three_dof ? index == 2 : index >= 3; }  // else it shifts
  // Coordinate step `index` in [0, step_count()) by `amount` (metres, or radians for a turn).
  PoseParticle step(const PoseParticle& parent, int index, double amount) const;
  // The half-turn about the object's own axis `axis` (0, 1, 2: x, y, z) through the pivot.
  PoseParticle half_turn(const PoseParticle& parent, int axis) const;
};

// Table support: with the table known, a pose whose lowest vertex (of `mesh`) lies more than
// `tolerance` below the plane pays `weight` per metre of the excess, added to d
// (particle_filter.hpp, FilterSettings::table_support says why). Disabled: cost 0.
class TableSupport {
 public:
  TableSupport() = default;
  TableSupport(const Mesh& mesh, const Pose& camera_from_table, double tolerance, double weight);
  double cost(const PoseParticle& p) const;

 private:
  std::vector<float> vx_, vy_, vz_;  // the mesh's vertices, object frame (structure of arrays)
  Eigen::Vector3d height_row_ = Eigen::Vector3d::Zero();  // table z of a camera point: row . x + offset
  double height_offset_ = 0, tolerance_ = 0, weight_ = 0;
};

// Inline: these run per particle inside the filter's loop.

// A rotation vector's quaternion (exact for any angle).
inline Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a));
}

inline PoseParticle PoseMoves::diffuse(const PoseParticle& parent, Rng& rng, double sig_t, double sig_r) const {
  PoseParticle p = parent;
  const Eigen::Vector3d c_before = parent.t + parent.q * pivot;
  if (!three_dof) {
    const Eigen::Vector3d w(rng.normal() * sig_r, rng.normal() * sig_r, rng.normal() * sig_r);
    const Eigen::Vector3d dt(rng.normal() * sig_t, rng.normal() * sig_t, rng.normal() * sig_t);
    p.q = (exp_rotation(w) * parent.q).normalized();
    p.t = c_before + dt - p.q * pivot;
  } else {
    const double dx = rng.normal() * sig_t, dy = rng.normal() * sig_t, dyaw = rng.normal() * sig_r;
    const Eigen::Quaterniond rq(Eigen::AngleAxisd(dyaw, camera_from_table.linear().col(2)));
    p.q = (rq * parent.q).normalized();
    const double dz = free_height ? rng.normal() * sig_t * 0.5 : 0.0;
    const Eigen::Vector3d shift = camera_from_table.linear() * Eigen::Vector3d(dx, dy, dz);
    p.t = c_before + shift - p.q * pivot;
  }
  return p;
}

inline PoseParticle PoseMoves::half_turn(const PoseParticle& parent, int axis) const {
  const Eigen::Vector3d c = parent.t + parent.q * pivot;
  PoseParticle f;
  f.q = (parent.q * Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979323846, Eigen::Vector3d::Unit(axis)))).normalized();
  f.t = c - f.q * pivot;
  return f;
}

inline PoseParticle PoseMoves::step(const PoseParticle& parent, int index, double amount) const {
  PoseParticle p = parent;
  const Eigen::Vector3d c_before = parent.t + parent.q * pivot;
  Eigen::Vector3d axis;  // camera frame
  if (!three_dof) {
    axis = parent.q * Eigen::Vector3d::Unit(index % 3);
  } else {
    const int table_axis[4] = {0, 1, 2, 2};  // x, y, yaw about z, height along z
    axis = camera_from_table.linear().col(table_axis[index]);
  }
  if (step_turns(index)) {
    p.q = (Eigen::Quaterniond(Eigen::AngleAxisd(amount, axis)) * parent.q).normalized();
    p.t = c_before - p.q * pivot;
  } else {
    p.t += amount * axis;
  }
  return p;
}

inline double TableSupport::cost(const PoseParticle& p) const {
  if (vx_.empty()) return 0.0;
  // Height above the table of object point v: (R^T h) . v + h . t + offset.
  const Eigen::Vector3f a = (p.q.conjugate() * height_row_).cast<float>();
  float lowest = INFINITY;
  for (size_t k = 0; k < vx_.size(); ++k) lowest = std::min(lowest, a.x() * vx_[k] + a.y() * vy_[k] + a.z() * vz_[k]);
  const double sunk = -(double(lowest) + height_row_.dot(p.t) + height_offset_);
  return sunk > tolerance_ ? weight_ * (sunk - tolerance_) : 0.0;
}

}  // namespace srp
