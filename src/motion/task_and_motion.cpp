#include "motion/task_and_motion.hpp"

#include "core/error.hpp"

#include <cstdlib>

namespace srp::motion {

std::string step_text(const scene::PlanStep& step) {
  std::string s = "(" + step.action;
  for (const auto& a : step.args) s += " " + a;
  return s + ")";
}

void apply_constraints(const PlanConstraints& c, task::SearchOptions& search) {
  search.forbidden_first = c.forbidden_first;
  search.forbidden = c.forbidden;
}

std::vector<std::string> learned_constraint(const scene::PlanStep& s) {
  const auto& a = s.args;
  std::vector<std::string> out;
  // Levels at and above the container's load when the place failed: "n2" -> n2, n3, ...
  auto from_level = [&](size_t k, const std::string& head, const std::string& tail) {
    if (a.size() <= k || a[k].size() < 2 || a[k][0] != 'n') return;
    const int m = std::atoi(a[k].c_str() + 1);
    for (int j = m; j <= m + 64; ++j) out.push_back(head + " n" + std::to_string(j) + tail);
  };
  if (s.action == "place-in" && a.size() >= 2) {
    from_level(2, "(place-in " + a[0] + " " + a[1], " ");
    from_level(2, "(place-near-in " + a[0] + " " + a[1], " ");
  } else if (s.action == "place-near-in" && a.size() >= 5) {
    // n is the level after m: "(place-near-in x c m n v" with n = m + 1.
    if (a[2].size() >= 2 && a[2][0] == 'n')
      for (int j = std::atoi(a[2].c_str() + 1); j <= std::atoi(a[2].c_str() + 1) + 64; ++j)
        out.push_back("(place-near-in " + a[0] + " " + a[1] + " n" + std::to_string(j) + " n" + std::to_string(j + 1) + " " + a[4] + " ");
  } else if (s.action == "place-on" && a.size() >= 2) {
    out.push_back("(place-on " + a[0] + " " + a[1] + ")");
    out.push_back("(place-near-on " + a[0] + " " + a[1] + " ");
  } else if (s.action == "place-near-on" && a.size() >= 3) {
    out.push_back("(place-near-on " + a[0] + " " + a[1] + " " + a[2] + " ");
  }
  return out;
}

namespace {

std::string history_of(const std::vector<std::string>& notes) {
  std::string h;
  for (const auto& n : notes) h += "; " + n;
  return h;
}

}  // namespace

TaskMotionPlan plan_task_and_motion(const RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene* goal,
                                    const TaskPlanner& task_planner, const ManipulationOptions& options, int max_replans) {
  TaskMotionPlan out;
  ManipulationPlanner planner(robot, catalog, initial, options);
  const ManipulationPlanner::State start = planner.state();
  PlanConstraints constraints;
  Scene from = initial;
  for (;;) {
    scene::RearrangePlan task;
    try {
      task = task_planner(from, constraints);
    } catch (const Error& e) {
      if (out.replans == 0 || e.code() != SRP_E_NO_SOLUTION) throw;
      fail(SRP_E_NO_SOLUTION, std::string(e.what()) + " (after " + std::to_string(out.replans) +
                                  " task-level replans that learned from motion failures" + history_of(out.notes) + ")");
    }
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
        out.motion.actions.resize(out.steps.size());
        if (out.replans >= max_replans)
          fail(SRP_E_NO_SOLUTION, "step " + std::to_string(out.steps.size() + 1) + " " + step_text(step) + ": " + e.what() +
                                      (out.replans ? " (after " + std::to_string(out.replans) + " task-level replans" + history_of(out.notes) + ")" : ""));
        const std::vector<std::string> learned = pick ? std::vector<std::string>{} : learned_constraint(step);
        if (!learned.empty()) {
          // Geometry refused the place: never again in this situation; plan the whole task anew.
          out.notes.push_back(step_text(step) + ": " + e.what() + " -> replanning from the start without it");
          constraints.forbidden.insert(constraints.forbidden.end(), learned.begin(), learned.end());
          constraints.forbidden_first.clear();
          planner.restore(start);
          out.steps.clear();
          out.motion.actions.clear();
        } else {
          out.notes.push_back(step_text(step) + ": " + e.what() + " -> replanning without " + last_pick + " first");
          planner.restore(checkpoint);
          out.steps.resize(checkpoint_steps);
          out.motion.actions.resize(checkpoint_steps);
          constraints.forbidden_first = {last_pick};
        }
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
