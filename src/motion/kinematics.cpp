#include "motion/kinematics.hpp"

#include "core/random.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace srp::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;

double joint_value(const RobotModel& model, size_t j, const Eigen::VectorXd& q, double opening) {
  for (size_t i = 0; i < model.arm.size(); ++i)
    if (size_t(model.arm[i]) == j) return q[Eigen::Index(i)];
  for (int g : model.gripper_joints)
    if (size_t(g) == j) return opening / double(model.gripper_joints.size());
  return model.joint_values[j];
}

Pose joint_motion(const RobotJoint& joint, double value) {
  Pose m = Pose::Identity();
  if (joint.type == JointType::Revolute || joint.type == JointType::Continuous)
    m.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  else if (joint.type == JointType::Prismatic)
    m.translation() = joint.axis * value;
  return m;
}

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

}  // namespace

void link_poses(const RobotModel& model, const Eigen::VectorXd& q, double opening, std::vector<Pose>& out) {
  out.resize(model.links.size());
  out[0] = Pose::Identity();
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const RobotJoint& joint = model.joints[j];
    out[size_t(joint.child_link)] =
        out[size_t(joint.parent_link)] * joint.parent_from_origin * joint_motion(joint, joint_value(model, j, q, opening));
  }
}

Pose tcp_pose(const RobotModel& model, const Eigen::VectorXd& q) {
  // Only the chain from the root to the end effector is needed: walk it top-down.
  Pose ee = Pose::Identity();
  int chain[64];
  int n = 0;
  for (int link = model.end_effector_link; model.links[size_t(link)].parent_joint >= 0 && n < 64;) {
    chain[n++] = model.links[size_t(link)].parent_joint;
    link = model.joints[size_t(chain[n - 1])].parent_link;
  }
  for (int k = n - 1; k >= 0; --k) {
    const RobotJoint& joint = model.joints[size_t(chain[k])];
    ee = ee * joint.parent_from_origin * joint_motion(joint, joint_value(model, size_t(chain[k]), q, model.max_opening));
  }
  return ee * model.ee_from_tcp;
}

Eigen::MatrixXd tcp_jacobian(const RobotModel& model, const Eigen::VectorXd& q) {
  std::vector<Pose> poses;
  link_poses(model, q, model.max_opening, poses);
  const Eigen::Vector3d tcp = (poses[size_t(model.end_effector_link)] * model.ee_from_tcp).translation();
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(6, model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const RobotJoint& joint = model.joints[size_t(model.arm[size_t(i)])];
    const Pose origin = poses[size_t(joint.parent_link)] * joint.parent_from_origin;
    const Eigen::Vector3d axis = origin.linear() * joint.axis;
    if (joint.type == JointType::Prismatic) {
      jac.block<3, 1>(0, i) = axis;
    } else {
      jac.block<3, 1>(0, i) = axis.cross(tcp - origin.translation());
      jac.block<3, 1>(3, i) = axis;
    }
  }
  return jac;
}

PoseError pose_error(const Pose& a, const Pose& b) {
  PoseError e;
  e.position = (a.translation() - b.translation()).norm();
  e.rotation = Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
  return e;
}

std::optional<Eigen::VectorXd> solve_ik(const RobotModel& model, const Pose& target, const Eigen::VectorXd& seed,
                                        const IkOptions& options, const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const int n = model.dof();
  const Eigen::VectorXd lo = model.lower(), hi = model.upper();
  auto clamp_into_limits = [&](Eigen::VectorXd& q) {
    for (int i = 0; i < n; ++i) {
      if (model.joints[size_t(model.arm[size_t(i)])].type == JointType::Continuous) q[i] = wrap_angle(q[i]);
      q[i] = std::clamp(q[i], lo[i], hi[i]);
    }
  };
  const double lambda2 = options.damping * options.damping;
  for (int attempt = 0; attempt < std::max(1, options.seeds); ++attempt) {
    Eigen::VectorXd q(n);
    if (attempt == 0 && seed.size() == n) {
      q = seed;
    } else if (attempt <= 1 && model.home.size() == n) {
      q = model.home;
    } else {
      Rng rng(mix_seed(options.random_seed, uint64_t(attempt)));
      for (int i = 0; i < n; ++i) q[i] = rng.uniform(lo[i], hi[i]);
    }
    clamp_into_limits(q);
    for (int it = 0; it < options.max_iterations; ++it) {
      const Pose current = tcp_pose(model, q);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = target.translation() - current.translation();
      const Eigen::AngleAxisd rot(target.linear() * current.linear().transpose());
      e.tail<3>() = rot.axis() * rot.angle();
      if (e.head<3>().norm() < options.position_tolerance && std::abs(rot.angle()) < options.rotation_tolerance) {
        if (!accept || accept(q)) return q;
        break;
      }
      const Eigen::MatrixXd jac = tcp_jacobian(model, q);
      const Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::VectorXd dq = jac.transpose() * jjt.ldlt().solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > options.max_step) dq *= options.max_step / largest;
      q += dq;
      clamp_into_limits(q);
    }
  }
  return std::nullopt;
}

}  // namespace srp::motion
