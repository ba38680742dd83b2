#include "motion/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srp::motion {

namespace {

// Largest path speed for unit direction u under joint velocity limits.
double speed_limit(const Eigen::VectorXd& u, const Eigen::VectorXd& vmax) {
  double s = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < u.size(); ++j)
    if (std::abs(u[j]) > 1e-12) s = std::min(s, vmax[j] / std::abs(u[j]));
  return s;
}

}  // namespace

Eigen::VectorXd Trajectory::position_at(double t) const {
  if (times.empty()) return {};
  if (t <= 0) return positions.front();
  if (t >= times.back()) return positions.back();
  const size_t k = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double f = (t - times[k - 1]) / std::max(1e-12, times[k] - times[k - 1]);
  return positions[k - 1] + (positions[k] - positions[k - 1]) * f;
}

Trajectory time_parameterize(const JointPath& input, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  // Drop repeated states: a zero-length segment has no direction.
  JointPath path;
  for (const auto& q : input)
    if (path.empty() || (q - path.back()).norm() > 1e-10) path.push_back(q);
  Trajectory traj;
  if (path.size() < 2) {
    if (!input.empty()) {
      traj.times = {0.0};
      traj.positions = {input.front()};
      traj.velocities = {Eigen::VectorXd::Zero(input.front().size())};
    }
    return traj;
  }
  const size_t K = path.size(), S = K - 1;
  std::vector<double> length(S);
  std::vector<Eigen::VectorXd> dir(S);
  for (size_t i = 0; i < S; ++i) {
    const Eigen::VectorXd d = path[i + 1] - path[i];
    length[i] = d.norm();
    dir[i] = d / length[i];
  }
  // Path acceleration bound per segment.
  std::vector<double> accel(S);
  for (size_t i = 0; i < S; ++i) accel[i] = speed_limit(dir[i], amax);
  // Speed bound per state: rest at the ends; inside, the slower of the adjacent segments' velocity
  // bounds and the corner bound (direction change du at speed v over the neighbouring segments:
  // acceleration ~ v^2 |du_j| / L with L the mean of the two lengths).
  std::vector<double> vcap(K, 0.0);
  for (size_t i = 1; i + 1 < K; ++i) {
    double v = std::min(speed_limit(dir[i - 1], vmax), speed_limit(dir[i], vmax));
    const Eigen::VectorXd du = dir[i] - dir[i - 1];
    const double l = 0.5 * (length[i - 1] + length[i]);
    for (Eigen::Index j = 0; j < du.size(); ++j)
      if (std::abs(du[j]) > 1e-12) v = std::min(v, std::sqrt(amax[j] * l / std::abs(du[j])));
    vcap[i] = v;
  }
  std::vector<double> v = vcap;
  std::vector<double> t(K, 0.0);
  for (int pass = 0; pass < 20; ++pass) {
    // Forward and backward passes: v_{i+1}^2 <= v_i^2 + 2 a L.
    for (size_t i = 0; i < S; ++i) v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * accel[i] * length[i]));
    for (size_t i = S; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * accel[i] * length[i]));
    // Times: constant acceleration on each segment between its end speeds.
    for (size_t i = 0; i < S; ++i) t[i + 1] = t[i] + 2 * length[i] / std::max(1e-12, v[i] + v[i + 1]);
    // Finite-difference accelerations at the inner states; slow down where a limit is exceeded.
    bool ok = true;
    for (size_t i = 1; i + 1 < K; ++i) {
      const Eigen::VectorXd before = (path[i] - path[i - 1]) / (t[i] - t[i - 1]);
      const Eigen::VectorXd after = (path[i + 1] - path[i]) / (t[i + 1] - t[i]);
      const Eigen::VectorXd a = (after - before) / (0.5 * (t[i + 1] - t[i - 1]));
      double worst = 0;
      for (Eigen::Index j = 0; j < a.size(); ++j) worst = std::max(worst, std::abs(a[j]) / amax[j]);
      if (worst > 1.0 + 1e-6) {
        v[i] /= std::sqrt(worst) * 1.05;
        v[i - 1] = std::min(v[i - 1], v[i] * 1.5 + 1e-9);
        v[i + 1] = std::min(v[i + 1], v[i] * 1.5 + 1e-9);
        ok = false;
      }
    }
    if (ok) break;
  }
  traj.times = t;
  traj.positions = path;
  traj.velocities.assign(K, Eigen::VectorXd::Zero(path.front().size()));
  for (size_t i = 1; i + 1 < K; ++i) {
    const Eigen::VectorXd u = (dir[i - 1] + dir[i]).normalized();
    traj.velocities[i] = u * v[i];
  }
  return traj;
}

LimitUsage limit_usage(const Trajectory& tr, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  LimitUsage u;
  const size_t K = tr.size();
  std::vector<Eigen::VectorXd> seg_v;
  for (size_t i = 0; i + 1 < K; ++i) {
    const Eigen::VectorXd vel = (tr.positions[i + 1] - tr.positions[i]) / (tr.times[i + 1] - tr.times[i]);
    // Mean segment velocity is at most the peak; the peak along a constant-acceleration segment is
    // the larger end speed, which the path speed bound covers. Report the mean (conservative lower
    // bound) and the end-state velocities.
    for (Eigen::Index j = 0; j < vel.size(); ++j) u.velocity = std::max(u.velocity, std::abs(vel[j]) / vmax[j]);
    seg_v.push_back(vel);
  }
  for (size_t i = 0; i < K; ++i)
    for (Eigen::Index j = 0; j < tr.velocities[i].size(); ++j)
      u.velocity = std::max(u.velocity, std::abs(tr.velocities[i][j]) / vmax[j]);
  for (size_t i = 1; i + 1 < K; ++i) {
    const Eigen::VectorXd a = (seg_v[i] - seg_v[i - 1]) / (0.5 * (tr.times[i + 1] - tr.times[i - 1]));
    for (Eigen::Index j = 0; j < a.size(); ++j) u.acceleration = std::max(u.acceleration, std::abs(a[j]) / amax[j]);
  }
  return u;
}

}  // namespace srp::motion
