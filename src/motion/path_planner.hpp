// Joint-space paths: collision-free motion between two arm configurations with OMPL's RRTConnect
// (a direct segment is tried first), random shortcutting, and the discretised segment check both
// use. Deterministic for a given seed: OMPL's sampler is seeded per call and its nearest-neighbour
// structure is the linear one (OMPL's default GNAT draws from a process-wide generator).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace srp::motion {

using JointPath = std::vector<Eigen::VectorXd>;
using StateValidity = std::function<bool(const Eigen::VectorXd&)>;

struct PathPlannerOptions {
  double time_limit = 10.0;       // seconds for RRTConnect: a safety net on slow machines
  int max_iterations = 4000;      // RRTConnect iterations: the limit that decides (deterministic)
  double check_resolution = 0.02; // largest joint step (rad or m) between checked states
  int shortcut_attempts = 80;
  uint64_t seed = 1;
};

// True when every state on the straight segment a -> b (steps <= resolution per joint) is valid.
bool segment_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double resolution);
bool path_valid(const JointPath& path, const StateValidity& valid, double resolution);

// A path from start to goal, both included. Throws srp::Error: SRP_E_NO_SOLUTION when the start or
// the goal is invalid (saying which) or no path is found within the time limit.
JointPath plan_path(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& start,
                    const Eigen::VectorXd& goal, const StateValidity& valid, const PathPlannerOptions& options);

// Random shortcutting: joins two random points on the path by a straight segment when it is valid.
JointPath shortcut_path(const JointPath& path, const StateValidity& valid, double resolution, int attempts, uint64_t seed);

// Inserts states so that no joint moves more than max_step between consecutive states.
JointPath densify_path(const JointPath& path, double max_step);

// Sum of Euclidean segment lengths in joint space.
double path_length(const JointPath& path);

}  // namespace srp::motion
