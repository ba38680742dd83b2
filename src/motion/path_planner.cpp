#include "motion/path_planner.hpp"

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/random.hpp"

#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>

namespace srp::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL prints to the console by default; while any plan runs its messages go to our log, and the
// host's handler is restored when the last one finishes (OMPL's handler is process-wide).
class OmplLogRedirect {
 public:
  OmplLogRedirect() {
    std::lock_guard<std::mutex> lock(mutex());
    if (users()++ == 0) ompl::msg::useOutputHandler(&handler());
  }
  ~OmplLogRedirect() {
    std::lock_guard<std::mutex> lock(mutex());
    if (--users() == 0) ompl::msg::restorePreviousOutputHandler();
  }

 private:
  class Handler : public ompl::msg::OutputHandler {
    void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
      srp::log(level >= ompl::msg::LOG_WARN ? SRP_LOG_WARN : SRP_LOG_DEBUG, "ompl: " + text);
    }
  };
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& users() {
    static int n = 0;
    return n;
  }
  static Handler& handler() {
    static Handler h;
    return h;
  }
};

// A uniform sampler with its own seed, so that a plan does not depend on what ran before it.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint64_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(std::uint_fast32_t(seed & 0xFFFFFFFFu));
  }
};

}  // namespace

bool segment_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double resolution) {
  const double largest = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, int(std::ceil(largest / resolution)));
  Eigen::VectorXd q(a.size());
  for (int k = 1; k <= steps; ++k) {
    q = a + (b - a) * (double(k) / steps);
    if (!valid(q)) return false;
  }
  return true;
}

bool path_valid(const JointPath& path, const StateValidity& valid, double resolution) {
  if (path.empty() || !valid(path.front())) return false;
  for (size_t i = 1; i < path.size(); ++i)
    if (!segment_valid(path[i - 1], path[i], valid, resolution)) return false;
  return true;
}

JointPath plan_path(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& start,
                    const Eigen::VectorXd& goal, const StateValidity& valid, const PathPlannerOptions& options) {
  const int n = int(start.size());
  if (!valid(start)) fail(SRP_E_NO_SOLUTION, "motion planning: the start configuration is in collision");
  if (!valid(goal)) fail(SRP_E_NO_SOLUTION, "motion planning: the goal configuration is in collision");
  if (segment_valid(start, goal, valid, options.check_resolution)) return {start, goal};

  OmplLogRedirect redirect;
  auto space = std::make_shared<ob::RealVectorStateSpace>(unsigned(n));
  ob::RealVectorBounds bounds{unsigned(n)};
  for (int i = 0; i < n; ++i) {
    bounds.setLow(unsigned(i), lower[i]);
    bounds.setHigh(unsigned(i), std::max(upper[i], lower[i] + 1e-9));
  }
  space->setBounds(bounds);
  const uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  Eigen::VectorXd scratch(n);
  si->setStateValidityChecker([&](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n; ++i) scratch[i] = v[i];
    return valid(scratch);
  });
  si->setStateValidityCheckingResolution(std::min(1.0, options.check_resolution / space->getMaximumExtent()));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> s0(space), s1(space);
  for (int i = 0; i < n; ++i) {
    s0[unsigned(i)] = start[i];
    s1[unsigned(i)] = goal[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(s0, s1);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(problem);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setup();
  // Stop after max_iterations checks of the condition (RRTConnect checks it once per iteration), so
  // that the result does not depend on the machine's speed; the time limit only guards against a
  // pathologically slow validity check.
  int iterations = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(options.time_limit);
  const ob::PlannerTerminationCondition stop([&] {
    return ++iterations > options.max_iterations || std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = planner->solve(stop);
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    fail(SRP_E_NO_SOLUTION, "motion planning: RRTConnect found no path in " + std::to_string(options.max_iterations) +
                                " iterations (" + std::to_string(options.time_limit) + " s at most)");
  const auto& geometric = *problem->getSolutionPath()->as<og::PathGeometric>();
  JointPath path;
  for (size_t k = 0; k < geometric.getStateCount(); ++k) {
    const double* v = geometric.getState(unsigned(k))->as<ob::RealVectorStateSpace::StateType>()->values;
    path.emplace_back(Eigen::Map<const Eigen::VectorXd>(v, n));
  }
  path.front() = start;
  path.back() = goal;
  return shortcut_path(path, valid, options.check_resolution, options.shortcut_attempts, options.seed);
}

JointPath shortcut_path(const JointPath& input, const StateValidity& valid, double resolution, int attempts, uint64_t seed) {
  JointPath path = input;
  Rng rng(mix_seed(seed, 0x5C0A7CC7ull));
  for (int k = 0; k < attempts && path.size() > 2; ++k) {
    // Two points on the path: segment index + fraction.
    const double total = double(path.size() - 1);
    double u = rng.uniform(0, total), v = rng.uniform(0, total);
    if (u > v) std::swap(u, v);
    const size_t i = size_t(u), j = size_t(v);
    if (j == i) continue;  // both on one segment: nothing to gain
    auto at = [&](double s) {
      const size_t a = std::min(size_t(s), path.size() - 2);
      return Eigen::VectorXd(path[a] + (path[a + 1] - path[a]) * (s - double(a)));
    };
    const Eigen::VectorXd pu = at(u), pv = at(v);
    if (!segment_valid(pu, pv, valid, resolution)) continue;
    JointPath next(path.begin(), path.begin() + long(i) + 1);
    next.push_back(pu);
    next.push_back(pv);
    next.insert(next.end(), path.begin() + long(j) + 1, path.end());
    // Drop states that coincide with their predecessor (u or v on a vertex).
    JointPath clean{next.front()};
    for (size_t s = 1; s < next.size(); ++s)
      if ((next[s] - clean.back()).norm() > 1e-9) clean.push_back(next[s]);
    if (path_length(clean) < path_length(path) - 1e-9) path = std::move(clean);
  }
  return path;
}

JointPath densify_path(const JointPath& path, double max_step) {
  if (path.size() < 2) return path;
  JointPath out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd d = path[i] - path[i - 1];
    const int steps = std::max(1, int(std::ceil(d.cwiseAbs().maxCoeff() / max_step)));
    for (int k = 1; k <= steps; ++k) out.push_back(path[i - 1] + d * (double(k) / steps));
  }
  return out;
}

double path_length(const JointPath& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace srp::motion
