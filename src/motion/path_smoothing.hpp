// Path smoothing by sparse least squares (CHOLMOD): over the interior states x_1..x_{K-2} of a dense
// path (endpoints fixed), minimise  sum_i |x_{i-1} - 2 x_i + x_{i+1}|^2  +  alpha sum_i |x_i - x0_i|^2,
// squared accelerations plus a pull towards the collision-free input. The normal equations are one
// banded SPD system shared by every joint (one factorisation, dof right-hand sides). The result is
// re-checked for collisions at fine resolution; from the smoothest weight to the stiffest, the first
// valid result wins, else the input comes back unchanged.
#pragma once

#include "motion/path_planner.hpp"

namespace srp::motion {

struct SmoothingOptions {
  double max_step = 0.04;                       // densify the input first (rad or m per state)
  std::vector<double> alphas{0.02, 0.2, 2.0};   // pull weights tried in order
  double check_resolution = 0.01;
};

struct SmoothingResult {
  JointPath path;
  bool smoothed = false;  // false: every try collided (or the path was too short); `path` = input
  double alpha = 0;       // the weight that was used
};

SmoothingResult smooth_path(const JointPath& path, const StateValidity& valid, const SmoothingOptions& options = {});

// Sum of squared second differences (the objective's first term), for tests and benchmarks.
double squared_acceleration(const JointPath& path);

}  // namespace srp::motion
