// Task and motion together: plan the task, then the motion of each step in order. When a step has
// no feasible motion:
//  - a place that geometry refuses (no collision-free, reachable resting pose that makes the
//    relation hold) becomes a constraint that the task planner keeps from then on: that object
//    may not be put into that container while it holds as many objects as it did (or more), or on
//    that supporter at all (learned_constraint; the table and its near regions are never ruled
//    out, a place there that fails is treated like a failed pick); the task is planned again from the
//    initial state, so the new plan may order the places differently (supports and large objects
//    first) or clear the container before it is needed;
//  - a pick that has no reachable grasp rolls back to the last state with an empty hand, and the
//    pick that started the failing pick-and-place is forbidden as the first action from there
//    ("try another order").
// At most max_replans such replans, then SRP_E_NO_SOLUTION with the motion planner's reasons.
#pragma once

#include "motion/manipulation.hpp"

#include <functional>

namespace srp::motion {

// What the task planner must respect, as ground-action names (GroundTask::action_name text).
struct PlanConstraints {
  std::vector<std::string> forbidden_first;  // may not be the plan's first action
  std::vector<std::string> forbidden;        // prefixes: may not occur at all (task/search.hpp)
};

// Plans the task from `from` (a scene in the initial scene's camera and table frame).
using TaskPlanner = std::function<scene::RearrangePlan(const Scene& from, const PlanConstraints& constraints)>;

// Copies the constraints into search options.
void apply_constraints(const PlanConstraints& constraints, task::SearchOptions& search);

// The forbidden-action prefixes learned from a place step whose motion failed (empty for picks).
std::vector<std::string> learned_constraint(const scene::PlanStep& failed_place);

struct TaskMotionPlan {
  scene::RearrangePlan first_task;         // the first task plan (problem, graphs, statistics)
  std::vector<scene::PlanStep> steps;      // the steps that were given motion, in order
  ManipulationPlan motion;                 // one ActionMotion per step
  int replans = 0;
  std::vector<std::string> notes;          // why each replan happened
};

TaskMotionPlan plan_task_and_motion(const RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene* goal,
                                    const TaskPlanner& task_planner, const ManipulationOptions& options, int max_replans = 8);

// "(pick-from-table mug n0)": the text GroundTask::action_name gives for a step.
std::string step_text(const scene::PlanStep& step);

}  // namespace srp::motion
