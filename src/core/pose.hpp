// Rigid transforms. Internally Eigen::Isometry3d; at the C boundary srp_pose (p, q = w,x,y,z).
#pragma once

#include <srp/srp.h>

#include <Eigen/Geometry>
#include <string>

namespace srp {

using Pose = Eigen::Isometry3d;

// Converts and validates: finite numbers, |q| >= 1e-6 (renormalised). `what` names the argument in
// the error message.
Pose pose_from_c(const srp_pose& p, const std::string& what);
srp_pose pose_to_c(const Pose& pose);

// A pose from a row-major 3x3 rotation and a translation (BOP's cam_R_m2c / cam_t_m2c); the
// rotation is re-orthonormalised (SVD) so that rounded JSON values give a proper rotation.
Pose pose_from_rt(const double r_rowmajor[9], const double t[3]);

}  // namespace srp
