#include "core/pose.hpp"

#include "core/error.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace srp {

Pose pose_from_c(const srp_pose& p, const std::string& what) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(p.p[i])) fail(SRP_E_INVALID_ARG, what + ".p[" + std::to_string(i) + "] is not finite");
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(p.q[i])) fail(SRP_E_INVALID_ARG, what + ".q[" + std::to_string(i) + "] is not finite");
  Eigen::Quaterniond q(p.q[0], p.q[1], p.q[2], p.q[3]);
  // stableNorm: components near DBL_MAX must not overflow to inf (which would "normalise" to zero).
  const double n = q.coeffs().stableNorm();
  if (!(n >= 1e-6) || !std::isfinite(n))
    fail(SRP_E_INVALID_ARG, what + ".q has norm " + std::to_string(n) + " (outside 1e-6..DBL_MAX)");
  q.coeffs() /= n;
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p.p[0], p.p[1], p.p[2]);
  return pose;
}

srp_pose pose_to_c(const Pose& pose) {
  srp_pose out;
  Eigen::Quaterniond q(pose.rotation());
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // canonical hemisphere
  out.p[0] = pose.translation().x();
  out.p[1] = pose.translation().y();
  out.p[2] = pose.translation().z();
  out.q[0] = q.w();
  out.q[1] = q.x();
  out.q[2] = q.y();
  out.q[3] = q.z();
  return out;
}

Pose pose_from_rt(const double r[9], const double t[3]) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d rot = svd.matrixU() * svd.matrixV().transpose();
  if (rot.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) = -u.col(2);
    rot = u * svd.matrixV().transpose();
  }
  Pose pose = Pose::Identity();
  pose.linear() = rot;
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return pose;
}

}  // namespace srp
