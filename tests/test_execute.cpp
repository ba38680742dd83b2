// Execution: the simulated robot runs the tray plan; an injected controller failure triggers
// replanning; a controller that cancels stops cleanly; closed-loop re-perception on the head camera.
#include "execute/closed_loop.hpp"
#include "execute/sim_robot.hpp"
#include "execute/tray_tasks.hpp"
#include "io/scene_json.hpp"
#include "model/tableware.hpp"
#include "motion/task_and_motion.hpp"
#include "scene/rearrange.hpp"

#include <gtest/gtest.h>

using namespace srp;

namespace {

struct TrayTask {
  motion::RobotModel robot = motion::load_robot(std::string(SRP_SOURCE_DIR) + "/data/robots/fetch_like.robot.json");
  Catalog catalog = make_tableware();
  Scene init = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_init.json").scene;
  Scene goal = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_goal.json").scene;
  motion::TaskPlanner planner = [this](const Scene& from, const motion::PlanConstraints& constraints) {
    scene::RearrangeOptions o;
    motion::apply_constraints(constraints, o.search);
    return scene::plan_rearrangement(catalog, from, &goal, nullptr, o);
  };
  motion::TaskMotionPlan plan() { return motion::plan_task_and_motion(robot, catalog, init, &goal, planner, {}); }
};

class CancellingSim : public execute::SimulatedRobot {
 public:
  using SimulatedRobot::SimulatedRobot;
  bool report(const execute::StepReport& s) override { return s.index < 1; }
};

}  // namespace

TEST(Execute, SimulatedRobotSetsTheTrayOpenLoop) {
  TrayTask t;
  const motion::TaskMotionPlan plan = t.plan();
  execute::SimOptions so;
  execute::SimulatedRobot sim(t.robot, t.catalog, t.init, so);
  execute::ExecuteOptions eo;
  eo.perceive = false;
  const execute::ExecutionReport r = execute::execute_plan(t.robot, t.catalog, t.init, t.goal, t.planner, plan, sim, eo);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.replans, 0);
  ASSERT_EQ(r.steps.size(), plan.steps.size());
  for (const auto& s : r.steps) EXPECT_TRUE(s.success) << s.action << ": " << s.message;
  // The true (simulated, settled) scene satisfies the goal's relations.
  const auto want = execute::relation_summary(t.catalog, t.goal), got = execute::relation_summary(t.catalog, sim.scene());
  std::string all;
  for (const auto& rel : got) all += rel + "; ";
  for (const auto& rel : want) EXPECT_NE(std::find(got.begin(), got.end(), rel), got.end()) << rel << " not in " << all;
  EXPECT_EQ(sim.held(), -1);
}

TEST(Execute, AFailedTrajectoryTriggersReplanning) {
  TrayTask t;
  const motion::TaskMotionPlan plan = t.plan();
  execute::SimOptions so;
  so.fail_trajectory = 0;  // the very first transit fails
  execute::SimulatedRobot sim(t.robot, t.catalog, t.init, so);
  execute::ExecuteOptions eo;
  eo.perceive = false;
  const execute::ExecutionReport r = execute::execute_plan(t.robot, t.catalog, t.init, t.goal, t.planner, plan, sim, eo);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.replans, 1);
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_FALSE(r.steps[0].success);
  EXPECT_NE(r.steps[0].message.find("simulated failure"), std::string::npos);
}

TEST(Execute, ACancellingControllerStopsCleanly) {
  TrayTask t;
  const motion::TaskMotionPlan plan = t.plan();
  CancellingSim sim(t.robot, t.catalog, t.init, execute::SimOptions{});
  execute::ExecuteOptions eo;
  eo.perceive = false;
  const execute::ExecutionReport r = execute::execute_plan(t.robot, t.catalog, t.init, t.goal, t.planner, plan, sim, eo);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps.size(), 2u);
  EXPECT_NE(r.message.find("cancelled"), std::string::npos);
}

TEST(Execute, ClosedLoopReperceptionMatchesTheExpectedGraph) {
  TrayTask t;
  const motion::TaskMotionPlan plan = t.plan();
  execute::SimulatedRobot sim(t.robot, t.catalog, t.init, execute::SimOptions{});
  execute::ExecuteOptions eo;
  eo.estimate.threads = 2;
  const execute::ExecutionReport r = execute::execute_plan(t.robot, t.catalog, t.init, t.goal, t.planner, plan, sim, eo);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_TRUE(r.final_observed);
  int perceived = 0;
  for (const auto& s : r.steps) perceived += !s.observed_relations.empty();
  EXPECT_GE(perceived, 1);
  for (const auto& s : r.steps) {
    std::string rels;
    for (const auto& x : s.observed_relations) rels += x + "; ";
    std::cout << s.action << " " << (s.success ? "ok" : "FAILED " + s.message) << " " << s.seconds << " s  " << rels << "\n";
  }
}

TEST(Execute, EndToEndTrayTaskPerceivesTheGoalAndReportsConsistently) {
  // One of the README demo's tasks: goal and start perceived with DIGEST from the head camera,
  // planned, executed closed loop, the final scene perceived again and checked. Whether the task
  // succeeds is the demo's figure (it depends on the compiler's floating point through perception);
  // what must hold is that the goal was perceived with the demonstrated relations and that the
  // verdict agrees with the relations reported.
  const motion::RobotModel robot = motion::load_robot(std::string(SRP_SOURCE_DIR) + "/data/robots/fetch_like.robot.json");
  const Catalog catalog = make_tableware();
  const std::vector<execute::TrayTask> tasks = execute::builtin_tray_tasks(catalog, robot, 1);
  ASSERT_EQ(tasks.size(), 10u);
  const execute::TrayTaskResult r = execute::run_tray_task(robot, catalog, tasks[1], {});
  for (const char* rel : {"bowl on plate", "plate in tray", "mug in tray", "tray on table"})
    EXPECT_NE(std::find(r.goal_relations.begin(), r.goal_relations.end(), rel), r.goal_relations.end()) << rel;
  EXPECT_GE(r.steps, 1);
  EXPECT_EQ(r.success, r.missing.empty());
  for (const auto& m : r.missing)
    EXPECT_EQ(std::find(r.final_relations.begin(), r.final_relations.end(), m), r.final_relations.end());
  for (const auto& g : r.goal_relations)  // what is not missing is in the final graph
    if (std::find(r.missing.begin(), r.missing.end(), g) == r.missing.end())
      EXPECT_NE(std::find(r.final_relations.begin(), r.final_relations.end(), g), r.final_relations.end()) << g;
}
