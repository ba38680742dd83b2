// Time parameterisation of a joint path under per-joint velocity and acceleration limits, rest to
// rest. The path is followed exactly (piecewise linear between its states); the path speed s' at
// each state is bounded by the velocity limits along the segment directions and by the change of
// direction at the state (so the implied joint accelerations stay within limits), then a forward
// and a backward pass bound s'' (the classic bang-bang profile along a fixed path). Accelerations
// are checked by finite differences afterwards and the offending states slowed until they hold.
#pragma once

#include "motion/path_planner.hpp"

namespace srp::motion {

struct Trajectory {
  std::vector<double> times;           // seconds from the start, times[0] = 0
  std::vector<Eigen::VectorXd> positions, velocities;
  double duration() const { return times.empty() ? 0.0 : times.back(); }
  size_t size() const { return times.size(); }
  // Linear interpolation of the positions at time t (clamped to [0, duration]).
  Eigen::VectorXd position_at(double t) const;
};

Trajectory time_parameterize(const JointPath& path, const Eigen::VectorXd& max_velocity,
                             const Eigen::VectorXd& max_acceleration);

// Largest |velocity| / limit and |finite-difference acceleration| / limit over the trajectory
// (<= 1 when the limits hold), for tests and checks.
struct LimitUsage {
  double velocity = 0, acceleration = 0;
};
LimitUsage limit_usage(const Trajectory& trajectory, const Eigen::VectorXd& max_velocity,
                       const Eigen::VectorXd& max_acceleration);

}  // namespace srp::motion
