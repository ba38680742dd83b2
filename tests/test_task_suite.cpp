// Tray tasks beyond the built-in ten: the generated suite, the true-scene verdict, the simulator's
// settling, task-and-motion planning around full containers, grasps where objects lie, and the
// consistency of perceived scenes (nothing floats, a hidden object is under what hides it).
#include "core/error.hpp"
#include "execute/closed_loop.hpp"
#include "execute/task_suite.hpp"
#include "execute/task_verdict.hpp"
#include "execute/tray_tasks.hpp"
#include "model/tableware.hpp"
#include "motion/grasps.hpp"
#include "motion/task_and_motion.hpp"
#include "perceive/scene_consistency.hpp"
#include "scene/rearrange.hpp"
#include "sim/physics.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace srp;

namespace {

enum Id { kTray = 1, kPlate = 2, kBowl = 3, kMug = 4, kCup = 5, kCan = 6, kBox = 7 };
constexpr double kPi = 3.14159265358979323846;

const motion::RobotModel& robot() {
  static const motion::RobotModel r = motion::load_robot(std::string(SRP_SOURCE_DIR) + "/data/robots/fetch_like.robot.json");
  return r;
}

const Catalog& tableware() {
  static const Catalog c = make_tableware();
  return c;
}

Pose at(double x, double y, double z, double yaw = 0) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

sim::PlacedObject placed(int id, const Pose& pose) {
  sim::PlacedObject p;
  p.object_id = id;
  p.table_from_object = pose;
  return p;
}

// Objects in the table frame as a scene seen from the robot's head camera.
Scene scene_of(const std::vector<sim::PlacedObject>& objects) {
  return execute::scene_of_placed(objects, execute::SimOptions{}.camera,
                                  execute::head_camera_from_table(robot(), robot().table_from_base));
}

bool has(const std::vector<std::string>& relations, const std::string& r) {
  return std::find(relations.begin(), relations.end(), r) != relations.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "; ";
  return s;
}

motion::TaskPlanner planner_to(const Scene& goal) {
  return [&goal](const Scene& from, const motion::PlanConstraints& constraints) {
    scene::RearrangeOptions o;
    motion::apply_constraints(constraints, o.search);
    return scene::plan_rearrangement(tableware(), from, &goal, nullptr, o);
  };
}

}  // namespace

TEST(Physics, ACanReleasedAboveAPlateOrABoxRestsUprightOnIt) {
  // A flat-bottomed can released a few millimetres above a flat support stands on it; with plain
  // GJK contacts on its 64-sided hull it rocks and falls off (the reason for polyhedral_contacts).
  sim::PhysicsOptions physics;
  physics.polyhedral_contacts = true;
  for (const auto& [support, top] : {std::pair<int, double>{kPlate, 0.005}, {kBox, 0.06}})
    for (double gap : {0.0005, 0.002, 0.005}) {
      const std::vector<sim::PhysicsBody> bodies{{tableware().find(support), at(0, 0, 0), false, false},
                                                 {tableware().find(kCan), at(0.004, -0.003, top + gap), true, false}};
      const sim::SettleResult r = sim::settle(bodies, physics);
      EXPECT_TRUE(r.at_rest) << "support " << support << ", gap " << gap;
      EXPECT_GT(r.table_from_object[1].linear()(2, 2), 0.999) << "support " << support << ", gap " << gap;
      EXPECT_NEAR(r.table_from_object[1].translation().z(), top, 0.001) << "support " << support << ", gap " << gap;
    }
}

TEST(TaskSuite, TheSameSeedGivesTheSameSettledTasksWithOneOrTwoThreads) {
  execute::TaskSuiteOptions o;
  o.count = 2;
  o.seed = 7;
  o.threads = 2;
  const auto a = execute::generate_tray_tasks(tableware(), robot(), o);
  o.count = 1;  // task 0 draws from its own stream: the same as the first of two
  o.threads = 1;
  const auto b = execute::generate_tray_tasks(tableware(), robot(), o);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(a[0].goal.size(), b[0].goal.size());
  ASSERT_EQ(a[0].start.size(), b[0].start.size());
  for (size_t i = 0; i < a[0].goal.size(); ++i) EXPECT_TRUE(a[0].goal[i].table_from_object.isApprox(b[0].goal[i].table_from_object, 0.0));
  for (size_t i = 0; i < a[0].start.size(); ++i) EXPECT_TRUE(a[0].start[i].table_from_object.isApprox(b[0].start[i].table_from_object, 0.0));
  for (size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].goal_family, execute::goal_family_names()[t]);
    EXPECT_EQ(a[t].start_family, "scattered");
    // Settled, supported, at rest as a finished task would be judged, and not already the goal.
    const auto goal = execute::relation_summary(tableware(), scene_of(a[t].goal));
    const auto start = execute::relation_summary(tableware(), scene_of(a[t].start));
    for (const auto& r : goal) EXPECT_EQ(r.find("unsupported"), std::string::npos) << a[t].name << ": " << r;
    EXPECT_TRUE(std::any_of(goal.begin(), goal.end(), [&](const std::string& r) { return !has(start, r); })) << a[t].name;
    const execute::TaskVerdict v = execute::judge_task(tableware(), scene_of(a[t].goal), scene_of(a[t].goal));
    EXPECT_TRUE(v.success) << a[t].name << ": " << joined(v.problems);
  }
  o.count = 0;
  EXPECT_THROW(execute::generate_tray_tasks(tableware(), robot(), o), Error);
}

TEST(TaskVerdict, ACupOnItsSideOrAFloatingPlateIsNotTheGoal) {
  const std::vector<sim::PlacedObject> goal{placed(kTray, at(0, 0.05, 0)), placed(kBox, at(-0.2, -0.2, 0)),
                                            placed(kCup, at(-0.2, -0.2, 0.06)), placed(kPlate, at(0.32, -0.25, 0))};
  const execute::TaskVerdict same = execute::judge_task(tableware(), scene_of(goal), scene_of(goal));
  EXPECT_TRUE(same.success) << joined(same.problems);
  // The cup lying on the box: still "on" it, but not as the goal has it.
  std::vector<sim::PlacedObject> lying = goal;
  lying[2].table_from_object.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  lying[2].table_from_object.translation() = Eigen::Vector3d(-0.2, -0.2 + 0.045, 0.06 + 0.035);
  const execute::TaskVerdict v = execute::judge_task(tableware(), scene_of(goal), scene_of(lying));
  EXPECT_FALSE(v.rest_as_goal) << joined(v.problems);
  EXPECT_FALSE(v.success);
  // The plate 7 cm above the table: unsupported.
  std::vector<sim::PlacedObject> floating = goal;
  floating[3].table_from_object.translation().z() = 0.07;
  const execute::TaskVerdict f = execute::judge_task(tableware(), scene_of(goal), scene_of(floating));
  EXPECT_FALSE(f.supported) << joined(f.problems);
  EXPECT_FALSE(f.success);
}

TEST(TaskAndMotion, AFullTrayIsClearedOntoTheTableBeforeThePlateGoesIn) {
  // The box and the bowl fill the tray; the goal wants the plate in it and them on the table.
  const std::vector<sim::PlacedObject> start{placed(kTray, at(0, 0.05, 0)), placed(kBox, at(-0.09, 0.05, 0.005, kPi / 2)),
                                             placed(kBowl, at(0.1, 0.05, 0.005)), placed(kPlate, at(0.36, -0.12, 0))};
  const std::vector<sim::PlacedObject> goal{placed(kTray, at(0, 0.05, 0)), placed(kPlate, at(0, 0.05, 0.005)),
                                            placed(kBox, at(-0.3, -0.22, 0)), placed(kBowl, at(0.12, -0.28, 0))};
  const Scene init = scene_of(start), target = scene_of(goal);
  const motion::TaskMotionPlan plan =
      motion::plan_task_and_motion(robot(), tableware(), init, &target, planner_to(target), motion::ManipulationOptions{});
  const auto want = execute::relation_summary(tableware(), target), got = execute::relation_summary(tableware(), plan.motion.final_scene);
  for (const auto& r : want) EXPECT_TRUE(has(got, r)) << r << " not in the planned end: " << joined(got);
  // The plate goes in only after both have left the tray.
  size_t plate_in = plan.steps.size(), cleared = 0;
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    if (plan.steps[k].action.rfind("place-in", 0) == 0 && plan.steps[k].args[0] == "plate") plate_in = std::min(plate_in, k);
    if (plan.steps[k].action.rfind("pick-from-in", 0) == 0 && k < plate_in) ++cleared;
  }
  EXPECT_LT(plate_in, plan.steps.size());
  EXPECT_EQ(cleared, 2u) << "replans: " << joined(plan.notes);
}

TEST(TaskAndMotion, AGoalNoPlaceCanSatisfyIsNoSolutionBeforeAnyMotion) {
  // The plate, the bowl and the box all in the tray: they cannot fit.
  const std::vector<sim::PlacedObject> start{placed(kTray, at(0, 0.05, 0)), placed(kPlate, at(0.3, -0.22, 0)),
                                             placed(kBowl, at(-0.3, -0.2, 0)), placed(kBox, at(0.05, -0.28, 0))};
  const std::vector<sim::PlacedObject> goal{placed(kTray, at(0, 0.05, 0)), placed(kPlate, at(0, 0.05, 0.005)),
                                            placed(kBowl, at(0.1, 0.05, 0.005)), placed(kBox, at(-0.1, 0.05, 0.005))};
  const Scene init = scene_of(start), target = scene_of(goal);
  try {
    motion::plan_task_and_motion(robot(), tableware(), init, &target, planner_to(target), motion::ManipulationOptions{});
    FAIL() << "planned an impossible tray";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_NO_SOLUTION);
    EXPECT_NE(std::string(e.what()).find("no feasible place"), std::string::npos) << e.what();
  }
  // A goal naming an object the start lacks is a clear error.
  EXPECT_THROW(execute::tray_task_from_scenes("t", target, scene_of({start[0], start[1]})), Error);
}

TEST(Grasps, ABoxLyingInTheTrayIsPickedFromAbove) {
  // The box on its long side in the tray: its catalog grasps approach horizontally now.
  Pose lying = Pose::Identity();
  lying.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  lying.translation() = Eigen::Vector3d(0.0, 0.05 + 0.03, 0.005 + 0.05);
  const std::vector<sim::PlacedObject> objects{placed(kTray, at(0, 0.05, 0)), placed(kBox, lying)};
  const auto grasps = motion::grasp_candidates(*tableware().find(kBox), robot().max_opening, lying);
  int from_above = 0;
  for (const auto& g : grasps) from_above += (lying.linear() * g.object_from_tcp.linear().col(2)).z() < -0.99;
  EXPECT_GE(from_above, 2);
  motion::ManipulationPlanner planner(robot(), tableware(), scene_of(objects), motion::ManipulationOptions{});
  const motion::ActionMotion pick = planner.plan_pick(1);
  EXPECT_LT((lying.linear() * pick.object_from_tcp.linear().col(2)).z(), -0.99);
}

TEST(SceneConsistency, APlateOnAHiddenBowlAndAFloatingCan) {
  // Perceived: the plate raised on a bowl that nothing shows, a can estimated 2 cm above the table.
  const std::vector<sim::PlacedObject> seen{placed(kTray, at(0, 0.05, 0)), placed(kPlate, at(0.32, -0.22, 0.07 - 0.0005)),
                                            placed(kCan, at(-0.25, -0.2, 0.02))};
  std::vector<std::string> notes;
  const Scene explained = explain_hidden_objects(tableware(), scene_of(seen), {kTray, kPlate, kBowl, kCan}, &notes);
  const Scene rested = rest_on_supports(tableware(), explained, &notes);
  const auto r = execute::relation_summary(tableware(), rested);
  EXPECT_TRUE(has(r, "can on table")) << joined(r) << " | " << joined(notes);
  EXPECT_TRUE(has(r, "bowl on table")) << joined(r) << " | " << joined(notes);
  EXPECT_TRUE(has(r, "plate in bowl")) << joined(r) << " | " << joined(notes);
}

TEST(Execute, AnObjectDroppedWhenExecutionGivesUpRestsOnTheTable) {
  const std::vector<sim::PlacedObject> start{placed(kTray, at(0, 0.05, 0)), placed(kCan, at(0.25, -0.22, 0))};
  const std::vector<sim::PlacedObject> goal{placed(kTray, at(0, 0.05, 0)), placed(kCan, at(0.05, 0.05, 0.005))};
  const Scene init = scene_of(start), target = scene_of(goal);
  const motion::TaskPlanner planner = planner_to(target);
  const motion::TaskMotionPlan plan = motion::plan_task_and_motion(robot(), tableware(), init, &target, planner, {});
  execute::SimOptions so;
  so.fail_trajectory = 3;  // the carrying transit, after the lift: the can is 10 cm up
  execute::SimulatedRobot sim(robot(), tableware(), init, so);
  execute::ExecuteOptions eo;
  eo.perceive = false;
  eo.max_replans = 0;
  const execute::ExecutionReport r = execute::execute_plan(robot(), tableware(), init, target, planner, plan, sim, eo);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(sim.held(), -1);
  const execute::TaskVerdict v = execute::judge_task(tableware(), target, sim.scene());
  EXPECT_TRUE(v.supported) << joined(v.problems);
  EXPECT_TRUE(v.stable) << joined(v.problems);
  EXPECT_TRUE(has(execute::relation_summary(tableware(), sim.scene()), "can on table"));
}

TEST(Execute, ACupPutIntoTheBowlEndsInsideItInTheTrueScene) {
  execute::TrayTask task;
  task.name = "cup-into-bowl";
  task.start = {placed(kTray, at(0, 0.05, 0)), placed(kBowl, at(-0.25, -0.2, 0)), placed(kCup, at(0.25, -0.22, 0))};
  task.goal = {placed(kTray, at(0, 0.05, 0)), placed(kBowl, at(-0.25, -0.2, 0)), placed(kCup, at(-0.25, -0.2, 0.006))};
  execute::TrayTaskOptions o;
  o.true_poses = true;
  const execute::TrayTaskResult r = execute::run_tray_task(robot(), tableware(), task, o);
  EXPECT_TRUE(r.true_success) << r.message << " | " << joined(r.verdict.problems);
  EXPECT_TRUE(has(execute::relation_summary(tableware(), r.true_final_scene), "cup in bowl"));
}
