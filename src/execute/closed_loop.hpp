// srp_execute: runs a task-and-motion plan through a Controller, closing the loop.
//
// Per step: the segments' trajectories are sent in order, the gripper closes after an approach and
// opens after a descent. After each place (hand empty), when the controller can observe, the scene
// is re-perceived (perceive_expected, or the options' scene observer) and its scene graph compared
// with the expected one: every object's supporter, and the near pairs that the goal asks for. A
// failed controller call or a deviation leads to replanning (task and motion) from the observed
// scene when there is one, else from the expected state before the failed step (a failure while
// carrying cannot be recovered without an observation), at most max_replans times; when no
// replan is left, the hand lets go of what it holds. The result is a report: per step the action,
// success, the observed relations and time.
#pragma once

#include "execute/controller.hpp"
#include "motion/task_and_motion.hpp"
#include "perceive/estimator.hpp"

#include <functional>
#include <optional>

namespace srp::execute {

struct ExecuteOptions {
  int max_replans = 3;
  bool perceive = true;                 // re-perceive after each place when the controller observes
  EstimateOptions estimate;             // particles/iterations for re-perception (see defaults below)
  double confirm_distance = 0.03;       // metres: see perceive_expected
  motion::ManipulationOptions motion;   // for replanning
  // When set (and perceive is on), what the world looks like after each place comes from here
  // instead of DIGEST on the controller's observation: an external tracker, or a simulator's true
  // scene. Called with the expected scene; returns the scene in the expected scene's frames, or
  // nullopt when it cannot tell.
  std::function<std::optional<Scene>(const Scene& expected)> scene_observer;
  ExecuteOptions() {
    estimate.particles = 200;
    estimate.iterations = 120;
    estimate.threads = 1;
  }
};

struct ExecutionReport {
  std::vector<StepReport> steps;
  bool success = false;     // every step ran and (when observed) the goal relations hold
  bool cancelled = false;
  int replans = 0;
  Scene final_scene;        // observed when perceived, else expected
  bool final_observed = false;
  std::string message;      // why it stopped, when not successful
  double seconds = 0;
};

ExecutionReport execute_plan(const motion::RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene& goal,
                             const motion::TaskPlanner& task_planner, const motion::TaskMotionPlan& plan, Controller& controller,
                             const ExecuteOptions& options);

// DIGEST re-perception seeded with the expected scene (objects in its camera and table frame):
// returns the observed scene in the observation's camera. The estimate is 3-DoF (upright on the
// table plane, x, y, yaw), so it checks where objects stand on the table; detections are the
// expected objects' projected boxes, and an object that the others hide in the expected scene
// (fewer than 40 visible pixels, or under 15 % of its box: a bowl under a plate) gets none and
// keeps its expected pose. An object whose estimate lies within confirm_distance (metres,
// horizontally) of its expected position keeps the expected pose (confirmed; perception noise
// must not flip an on/in relation); one further away takes the estimate (it is not where it was
// expected). A change of height alone (an object fallen off a stack onto the same spot) is not
// seen.
Scene perceive_expected(const Catalog& catalog, const Observation& observation, const Scene& expected, const EstimateOptions& options,
                        double confirm_distance);

// Every object's supporter id (0 = table) and near parents, as text, for comparing graphs:
// "mug on plate", "mug near tray". Sorted.
std::vector<std::string> relation_summary(const Catalog& catalog, const Scene& scene);

// The relations of `want` that `got` lacks (relation_summary text), in `want`'s order.
std::vector<std::string> missing_relations(const std::vector<std::string>& want, const std::vector<std::string>& got);

}  // namespace srp::execute
