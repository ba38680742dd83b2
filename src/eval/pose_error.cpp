// Symmetry-aware pose errors (see pose_error.hpp).
#include "eval/pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srp::eval {

double rotation_angle(const Eigen::Matrix3d& r) {
  const double c = std::clamp((r.trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c);
}

std::vector<Pose> symmetry_transforms(const ObjectModel& model, int continuous_steps) {
  std::vector<Pose> discrete{Pose::Identity()};
  for (const Pose& s : model.symmetries) discrete.push_back(s);
  if (model.symmetry != Symmetry::Continuous) return discrete;
  std::vector<Pose> out;
  const Eigen::Vector3d axis = model.symmetry_axis.normalized();
  const int steps = std::max(1, continuous_steps);
  for (const Pose& d : discrete)
    for (int k = 0; k < steps; ++k) {
      Pose r = Pose::Identity();
      r.linear() = Eigen::AngleAxisd(2 * M_PI * k / steps, axis).toRotationMatrix();
      r.translation() = model.symmetry_axis_point - r.linear() * model.symmetry_axis_point;  // about the axis line
      out.push_back(r * d);
    }
  return out;
}

RotationTranslationError rt_error(const ObjectModel& model, const Pose& estimate, const Pose& truth) {
  RotationTranslationError best{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  std::vector<Pose> discrete{Pose::Identity()};
  for (const Pose& s : model.symmetries) discrete.push_back(s);
  for (const Pose& d : discrete) {
    const Pose g = truth * d;  // an equivalent ground truth
    double rot;
    // The translation error of a point on the continuous axis (which turns about the axis leave in
    // place): the model origin's when the axis passes through it, as always without one.
    const Eigen::Vector3d ref = model.symmetry == Symmetry::Continuous ? model.symmetry_axis_point : Eigen::Vector3d::Zero();
    if (model.symmetry == Symmetry::Continuous) {
      // Rotation about the axis is unobservable: compare the axis directions only.
      const Eigen::Vector3d a = model.symmetry_axis.normalized();
      const double c = std::clamp((estimate.linear() * a).dot(g.linear() * a), -1.0, 1.0);
      rot = std::acos(c);
    } else {
      rot = rotation_angle(estimate.linear().transpose() * g.linear());
    }
    const Eigen::Vector3d e_ref = estimate.linear() * ref + estimate.translation(), g_ref = g.linear() * ref + g.translation();
    const double trans = (e_ref - g_ref).norm();
    if (rot < best.rotation - 1e-12 || (std::abs(rot - best.rotation) <= 1e-12 && trans < best.translation))
      best = {trans, rot};
  }
  return best;
}

std::vector<Eigen::Vector3d> model_points(const ObjectModel& model, size_t max_points) {
  const auto& v = model.mesh.vertices;
  const size_t stride = std::max<size_t>(1, (v.size() + max_points - 1) / std::max<size_t>(1, max_points));
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < v.size(); i += stride) out.push_back(v[i].cast<double>());
  return out;
}

double mssd(const std::vector<Eigen::Vector3d>& points, const std::vector<Pose>& symmetries, const Pose& estimate,
            const Pose& truth) {
  double best = std::numeric_limits<double>::infinity();
  for (const Pose& s : symmetries) {
    const Pose g = truth * s;
    double worst = 0;
    for (const auto& p : points) {
      worst = std::max(worst, (estimate * p - g * p).squaredNorm());
      if (worst >= best * best) break;  // cannot beat the best symmetry any more
    }
    best = std::min(best, std::sqrt(worst));
  }
  return best;
}

double mspd(const std::vector<Eigen::Vector3d>& points, const std::vector<Pose>& symmetries, const Pose& estimate,
            const Pose& truth, const Camera& camera) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> est(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d q = estimate * points[i];
    // A point behind the camera has no projection: count it as infinitely far.
    est[i] = q.z() > 1e-9 ? camera.project(q) : Eigen::Vector2d(1e12, 1e12);
  }
  for (const Pose& s : symmetries) {
    const Pose g = truth * s;
    double worst = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3d q = g * points[i];
      const Eigen::Vector2d pg = q.z() > 1e-9 ? camera.project(q) : Eigen::Vector2d(-1e12, -1e12);
      worst = std::max(worst, (est[i] - pg).squaredNorm());
      if (worst >= best * best) break;
    }
    best = std::min(best, std::sqrt(worst));
  }
  return best;
}

}  // namespace srp::eval
