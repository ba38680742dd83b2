// Task and motion together: plan the task, then the motion of each step in order; when a step has
// no feasible motion (no reachable grasp, no feasible place), roll back to the last state with an
// empty hand, forbid the pick that started the failing pick-and-place as the first action from
// there, and plan the task again from that state ("try another order"), at most max_replans times,
// before failing with SRP_E_NO_SOLUTION and the motion planner's reason.
#pragma once

#include "motion/manipulation.hpp"

#include <functional>

namespace srp::motion {

// Plans the task from `from` (a scene in the initial scene's camera and table frame) with the
// given ground actions forbidden as the first action (GroundTask::action_name text).
using TaskPlanner = std::function<scene::RearrangePlan(const Scene& from, const std::vector<std::string>& forbidden_first)>;

struct TaskMotionPlan {
  scene::RearrangePlan first_task;         // the first task plan (problem, graphs, statistics)
  std::vector<scene::PlanStep> steps;      // the steps that were given motion, in order
  ManipulationPlan motion;                 // one ActionMotion per step
  int replans = 0;
  std::vector<std::string> notes;          // why each replan happened
};

TaskMotionPlan plan_task_and_motion(const RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene* goal,
                                    const TaskPlanner& task_planner, const ManipulationOptions& options, int max_replans = 3);

// "(pick-from-table mug n0)": the text GroundTask::action_name gives for a step.
std::string step_text(const scene::PlanStep& step);

}  // namespace srp::motion
