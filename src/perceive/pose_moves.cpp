// The pose search's moves (see pose_moves.hpp).
#include "perceive/pose_moves.hpp"

#include "model/mesh.hpp"

#include <algorithm>

namespace srp {

Pose to_pose(const PoseParticle& p) {
  Pose pose = Pose::Identity();
  pose.linear() = p.q.toRotationMatrix();
  pose.translation() = p.t;
  return pose;
}

PoseParticle to_particle(const Pose& pose) {
  PoseParticle p;
  p.q = Eigen::Quaterniond(pose.linear()).normalized();
  p.t = pose.translation();
  return p;
}

TableSupport::TableSupport(const Mesh& mesh, const Pose& camera_from_table, double tolerance, double weight)
    : tolerance_(tolerance), weight_(weight) {
  const Pose table_from_camera = camera_from_table.inverse();
  height_row_ = table_from_camera.linear().row(2).transpose();
  height_offset_ = table_from_camera.translation().z();
  vx_.reserve(mesh.vertices.size());
  vy_.reserve(mesh.vertices.size());
  vz_.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) vx_.push_back(v.x()), vy_.push_back(v.y()), vz_.push_back(v.z());
}

}  // namespace srp
