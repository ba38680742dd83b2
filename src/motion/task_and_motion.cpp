#include "motion/task_and_motion.hpp"

#include "core/error.hpp"

namespace srp::motion {

std::string step_text(const scene::PlanStep& step) {
  std::string s = "(" + step.action;
  for (const auto& a : step.args) s += " " + a;
  return s + ")";
}

TaskMotionPlan plan_task_and_motion(const RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene* goal,
                                    const TaskPlanner& task_planner, const ManipulationOptions& options, int max_replans) {
  TaskMotionPlan out;
  ManipulationPlanner planner(robot, catalog, initial, options);
  std::vector<std::string> forbidden;
  Scene from = initial;
  for (;;) {
    scene::RearrangePlan task = task_planner(from, forbidden);
    if (out.replans == 0) out.first_task = task;
    // The last state with an empty hand, and how many steps/motions it had.
    ManipulationPlanner::State checkpoint = planner.state();
    size_t checkpoint_steps = out.steps.size();
    std::string last_pick;
    bool failed = false;
    for (const scene::PlanStep& step : task.steps) {
      const bool pick = step.action.rfind("pick", 0) == 0;
      if (pick) last_pick = step_text(step);
      try {
        out.motion.actions.push_back(planner.plan_step(step, goal));
        out.steps.push_back(step);
      } catch (const Error& e) {
        if (e.code() != SRP_E_NO_SOLUTION) throw;
        if (out.replans >= max_replans) {
          std::string history;
          for (const auto& n : out.notes) history += "; " + n;
          fail(SRP_E_NO_SOLUTION, "step " + std::to_string(out.steps.size() + 1) + " " + step_text(step) + ": " + e.what() +
                                      (out.replans ? " (after " + std::to_string(out.replans) + " task-level replans" + history + ")" : ""));
        }
        out.notes.push_back(step_text(step) + ": " + e.what() + " -> replanning without " + last_pick + " first");
        planner.restore(checkpoint);
        out.steps.resize(checkpoint_steps);
        out.motion.actions.resize(checkpoint_steps);
        forbidden = {last_pick};
        from = planner.current_scene();
        ++out.replans;
        failed = true;
        break;
      }
      if (planner.held() < 0) {
        checkpoint = planner.state();
        checkpoint_steps = out.steps.size();
      }
    }
    if (!failed) break;
  }
  if (options.return_home) out.motion.home = planner.plan_home();
  out.motion.final_scene = planner.current_scene();
  return out;
}

}  // namespace srp::motion
