// Robot model (URDF + companion config), forward/inverse kinematics and the FCL collision world.
#include "core/error.hpp"
#include "core/random.hpp"
#include "model/tableware.hpp"
#include "motion/collision_world.hpp"
#include "motion/kinematics.hpp"
#include "motion/workspace.hpp"
#include "sim/scatter.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

using namespace srp;
using namespace srp::motion;

namespace {

const std::string kRobotDir = std::string(SRP_SOURCE_DIR) + "/data/robots";
const std::string kConfig = kRobotDir + "/fetch_like.robot.json";

const RobotModel& fetch() {
  static const RobotModel model = load_robot(kConfig);
  return model;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes a variant of the bundled robot (URDF text edited by `edit_urdf`, config JSON by
// `edit_config`) into a scratch folder and returns the config path.
std::string variant(const std::string& name, const std::function<std::string(std::string)>& edit_urdf,
                    const std::function<std::string(std::string)>& edit_config) {
  const std::string dir = test::scratch_dir(name);
  std::ofstream(dir + "/fetch_like.urdf") << edit_urdf(read(kRobotDir + "/fetch_like.urdf"));
  std::ofstream(dir + "/fetch_like.robot.json") << edit_config(read(kConfig));
  return dir + "/fetch_like.robot.json";
}

std::string same(std::string s) { return s; }

}  // namespace

TEST(RobotModel, LoadsTheBundledFetchLikeRobot) {
  const RobotModel& m = fetch();
  EXPECT_EQ(m.name, "fetch_like");
  ASSERT_EQ(m.dof(), 7);
  EXPECT_EQ(m.joints[size_t(m.arm[0])].name, "shoulder_pan_joint");
  EXPECT_EQ(m.joints[size_t(m.arm[6])].name, "wrist_roll_joint");
  EXPECT_EQ(m.links[size_t(m.end_effector_link)].name, "gripper_link");
  EXPECT_GE(m.camera_link, 0);
  EXPECT_DOUBLE_EQ(m.max_opening, 0.10);
  EXPECT_EQ(m.gripper_joints.size(), 2u);
  EXPECT_NEAR(m.lower()[0], -1.6056, 1e-12);
  EXPECT_NEAR(m.upper()[2], 3.14159265358979, 1e-9);  // continuous -> [-pi, pi]
  EXPECT_NEAR(m.velocity_limits()[0], 1.256, 1e-12);
  const std::vector<int> gripper = m.gripper_links();
  EXPECT_EQ(gripper.size(), 3u);  // palm + two fingers
  // Parent/child pairs are never checked, non-adjacent arm links are.
  EXPECT_TRUE(m.pair_disabled(m.link_index("shoulder_lift_link"), m.link_index("upperarm_roll_link")));
  EXPECT_FALSE(m.pair_disabled(m.link_index("shoulder_lift_link"), m.link_index("wrist_flex_link")));
  EXPECT_TRUE(m.pair_disabled(m.link_index("l_gripper_finger_link"), m.link_index("r_gripper_finger_link")));
}

TEST(Kinematics, ForwardKinematicsMatchesTheUrdfGeometryAtZero) {
  const RobotModel& m = fetch();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  // Arm straight out along base x: shoulder pan at torso + (0.119525, 0, 0.34858), torso at
  // (-0.086875, 0, 0.37743 + 0.35); then 0.117 + 0.219 + 0.133 + 0.197 + 0.1245 + 0.1385 + 0.16645
  // along x and 0.06 up to the gripper link (whose origin is the TCP).
  const Pose tcp = tcp_pose(m, zero);
  EXPECT_NEAR(tcp.translation().x(), -0.086875 + 0.119525 + 0.117 + 0.219 + 0.133 + 0.197 + 0.1245 + 0.1385 + 0.16645, 1e-9);
  EXPECT_NEAR(tcp.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(tcp.translation().z(), 0.37743 + 0.35 + 0.34858 + 0.06, 1e-9);
  // TCP z (approach) along base x, TCP x (across the fingers) along base y.
  EXPECT_NEAR((tcp.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-9);
  EXPECT_NEAR((tcp.linear().col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-9);
  // tcp_pose agrees with the full link_poses.
  std::vector<Pose> links;
  link_poses(m, m.home, 0.08, links);
  EXPECT_LT(pose_error(links[size_t(m.end_effector_link)] * m.ee_from_tcp, tcp_pose(m, m.home)).position, 1e-12);
  // The fingers open symmetrically: 0.04 each for an opening of 0.08.
  const Pose l = links[size_t(m.link_index("l_gripper_finger_link"))], r = links[size_t(m.link_index("r_gripper_finger_link"))];
  EXPECT_NEAR((l.translation() - r.translation()).norm(), 0.08, 1e-9);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const RobotModel& m = fetch();
  Eigen::VectorXd q(7);
  q << 0.3, -0.4, 0.5, 1.1, -0.7, 0.9, 0.2;
  const Eigen::MatrixXd jac = tcp_jacobian(m, q);
  const double h = 1e-6;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd a = q, b = q;
    a[i] += h;
    b[i] -= h;
    const Eigen::Vector3d dp = (tcp_pose(m, a).translation() - tcp_pose(m, b).translation()) / (2 * h);
    EXPECT_LT((dp - jac.block<3, 1>(0, i)).norm(), 1e-6) << "joint " << i;
  }
}

TEST(Kinematics, InverseKinematicsRoundTripsReachablePoses) {
  const RobotModel& m = fetch();
  Rng rng(42);
  int solved = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.uniform(m.lower()[i] * 0.8, m.upper()[i] * 0.8);
    const Pose target = tcp_pose(m, q);
    IkOptions options;
    options.random_seed = uint64_t(t);
    const auto solution = solve_ik(m, target, m.home, options);
    if (!solution) continue;
    ++solved;
    const PoseError e = pose_error(tcp_pose(m, *solution), target);
    EXPECT_LT(e.position, 1e-3);
    EXPECT_LT(e.rotation, 5e-3);
    EXPECT_NO_THROW(m.check_configuration(*solution, "ik"));
  }
  EXPECT_GE(solved, trials * 9 / 10) << "IK should solve nearly every pose that FK produced";
}

TEST(Kinematics, UnreachablePoseHasNoSolution) {
  const RobotModel& m = fetch();
  Pose far = Pose::Identity();
  far.translation() = Eigen::Vector3d(3.0, 0, 1.0);
  IkOptions options;
  options.seeds = 3;
  EXPECT_FALSE(solve_ik(m, far, m.home, options).has_value());
}

TEST(RobotModel, BadRobotsFailWithTheirReason) {
  // Inverted limits.
  test::expect_error([&] { load_robot(variant("inverted", [](std::string s) {
                       return std::regex_replace(s, std::regex("lower=\"-2.251\" upper=\"2.251\""), "lower=\"2.251\" upper=\"-2.251\"");
                     }, same)); }, SRP_E_FORMAT, {"elbow_flex_joint", "inverted"});
  // Missing end-effector link.
  test::expect_error([&] { load_robot(variant("no_ee", same, [](std::string s) {
                       return std::regex_replace(s, std::regex("\"end_effector_link\": \"gripper_link\""), "\"end_effector_link\": \"hand\"");
                     })); }, SRP_E_NOT_FOUND, {"end_effector_link", "hand"});
  // A broken chain: the arm list skips back up the tree.
  test::expect_error([&] { load_robot(variant("chain", same, [](std::string s) {
                       return std::regex_replace(s, std::regex("\"forearm_roll_joint\",\\s*\"wrist_flex_joint\""), "\"wrist_flex_joint\", \"forearm_roll_joint\"");
                     })); }, SRP_E_FORMAT, {"broken chain", "forearm_roll_joint"});
  // A joint whose child link does not exist: urdfdom cannot build the tree.
  test::expect_error([&] { load_robot(variant("tree", [](std::string s) {
                       return std::regex_replace(s, std::regex("<child link=\"wrist_roll_link\"/>"), "<child link=\"nowhere\"/>");
                     }, same)); }, SRP_E_FORMAT, {"fetch_like.urdf", "not a valid URDF"});
  // A home outside the limits, an unknown key, a missing file.
  test::expect_error([&] { load_robot(variant("home", same, [](std::string s) {
                       return std::regex_replace(s, std::regex("\"home\": \\[1.32"), "\"home\": [2.5");
                     })); }, SRP_E_FORMAT, {"home[0]", "outside the limits"});
  test::expect_error([&] { load_robot(variant("key", same, [](std::string s) {
                       return std::regex_replace(s, std::regex("\"urdf\":"), "\"urdf_file\": 1, \"urdf\":");
                     })); }, SRP_E_FORMAT, "unknown field 'urdf_file'");
  test::expect_error([&] { load_robot("/nonexistent/robot.json"); }, SRP_E_IO, "/nonexistent/robot.json");
}

TEST(Workspace, TableReachIsTheAreaInFrontOfTheArmAndScatterStaysInIt) {
  const RobotModel& robot = fetch();
  const Eigen::AlignedBox2d region(Eigen::Vector2d(-0.5, -0.38), Eigen::Vector2d(0.5, 0.22));
  const TableReach reach(robot, robot.table_from_base, region);
  // The robot stands at table (0, -0.65) facing +y: 0.5 m ahead and a little aside is comfortable,
  // the far corners (1.0 m and more away) are not, nor is anything outside the region.
  EXPECT_TRUE(reach.reachable({0.15, -0.15}));
  EXPECT_FALSE(reach.reachable({0.5, 0.22}));
  EXPECT_FALSE(reach.reachable({-0.48, 0.2}));
  EXPECT_FALSE(reach.reachable({0.0, 0.4}));
  EXPECT_GT(reach.fraction(), 0.2);
  EXPECT_LT(reach.fraction(), 0.8);
  // What the grid calls reachable is: a top-down pose 6 cm above the table has collision-free IK.
  CollisionWorld world(robot);
  world.set_base_pose(robot.table_from_base);
  world.set_table(1.2, 0.8);
  Pose tcp = Pose::Identity();
  tcp.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // z (approach) down
  tcp.translation() = Eigen::Vector3d(0.15, -0.15, 0.06);
  const auto q = solve_ik(robot, robot.table_from_base.inverse() * tcp, robot.home, {},
                          [&](const Eigen::VectorXd& c) { return !world.in_collision(c, robot.max_opening); });
  ASSERT_TRUE(q.has_value());
  EXPECT_LT(std::abs((robot.table_from_base * tcp_pose(robot, *q)).translation().x() - 0.15), 2e-3);

  // scatter_upright puts every centre where `allowed` says, and keeps clear of the tray's box
  // footprint (not its bounding circle).
  const Catalog catalog = make_tableware();
  sim::PlacedObject tray;
  tray.object_id = 1;
  tray.table_from_object.translation() = Eigen::Vector3d(0, 0.05, 0);
  sim::Rng rng(3);
  const auto placed = sim::scatter_upright(catalog, {3, 4, 5, 6}, region, rng, 0.02, {tray},
                                           [&](const Eigen::Vector2d& xy, double) { return reach.reachable(xy); });
  ASSERT_EQ(placed.size(), 4u);
  for (const auto& p : placed) {
    const ObjectModel& m = *catalog.find(p.object_id);
    const Eigen::Vector2d c = (p.table_from_object * m.bbox.center()).head<2>();
    EXPECT_TRUE(reach.reachable(c)) << m.name;
    const Eigen::Vector2d outside = (c - Eigen::Vector2d(0, 0.05)).cwiseAbs() - Eigen::Vector2d(0.2, 0.15);
    EXPECT_GT(outside.cwiseMax(0.0).norm(), 0.02) << m.name;  // clear of the 0.40 x 0.30 tray
  }
}

TEST(CollisionWorld, HandBuiltCases) {
  const RobotModel& m = fetch();
  const Catalog catalog = make_tableware();
  CollisionWorld world(m);
  world.set_table(1.2, 0.8);
  // Home is collision-free with the table.
  CollisionWorld::Contact contact;
  EXPECT_FALSE(world.in_collision(m.home, m.max_opening, &contact)) << contact.first << " vs " << contact.second;
  // The elbow folded fully back into the upper arm collides with itself.
  Eigen::VectorXd folded = Eigen::VectorXd::Zero(7);
  folded[3] = 2.25;
  folded[5] = 2.15;
  EXPECT_TRUE(world.in_collision(folded, m.max_opening, &contact));
  // An object placed at the TCP of some configuration collides with the gripper ...
  Eigen::VectorXd reach = m.home;
  const Pose table_from_tcp = world.base_pose() * tcp_pose(m, reach);
  const ObjectModel& can = *catalog.find(6);
  Pose can_pose = Pose::Identity();
  can_pose.translation() = table_from_tcp.translation() - Eigen::Vector3d(0, 0, 0.05);
  const int k = world.add_object(can, can_pose);
  EXPECT_TRUE(world.in_collision(reach, m.max_opening, &contact));
  EXPECT_EQ(contact.second, "can#0");
  // ... unless the gripper may touch it ...
  world.set_allowed_touch({k});
  const bool arm_hits = world.in_collision(reach, m.max_opening, &contact);
  if (arm_hits) EXPECT_TRUE(contact.first.find("finger") == std::string::npos && contact.first != "gripper_link");
  world.set_allowed_touch({});
  // ... and is not an obstacle once held; then the held can is checked against the table.
  world.attach(k, table_from_tcp.inverse() * can_pose);
  EXPECT_EQ(world.attached(), k);
  EXPECT_LT(pose_error(world.carried_pose(reach), can_pose).position, 1e-9);
  // Far from everything the object itself is free; sunk into the table it is not.
  Pose free_pose = Pose::Identity();
  free_pose.translation() = Eigen::Vector3d(0.3, 0.3, 0.001);
  EXPECT_FALSE(world.object_in_collision(can, free_pose, {}));
  free_pose.translation().z() = -0.02;
  EXPECT_TRUE(world.object_in_collision(can, free_pose, {}));
  EXPECT_FALSE(world.object_in_collision(can, free_pose, {CollisionWorld::kTable}));
}

// ---- paths: OMPL + shortcut, CHOLMOD smoothing, time parameterisation --------------------------

#include "motion/path_planner.hpp"
#include "motion/path_smoothing.hpp"
#include "motion/trajectory.hpp"

namespace {

// A world with a tall box between the arm's home and a goal on the other side.
struct WallWorld {
  const RobotModel& m = fetch();
  Catalog catalog = make_tableware();
  CollisionWorld world{m};
  Eigen::VectorXd start, goal;
  WallWorld() {
    world.set_table(1.2, 0.8);
    for (int k = 0; k < 3; ++k) {  // three stacked boxes standing upright: a 0.48 m tall post
      Pose p = Pose::Identity();
      p.linear() = Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitY()).toRotationMatrix();
      p.translation() = Eigen::Vector3d(0.0, -0.15, 0.08 + 0.16 * k);
      world.add_object(*catalog.find(7), p);
    }
    start = m.home;
    // Goal: a top-down TCP pose to the right of the post, solved collision-free.
    Pose table_from_tcp = Pose::Identity();
    table_from_tcp.linear() = Eigen::AngleAxisd(3.14159265, Eigen::Vector3d::UnitX()).toRotationMatrix();
    table_from_tcp.translation() = Eigen::Vector3d(0.25, -0.1, 0.2);
    const auto q = solve_ik(m, world.base_pose().inverse() * table_from_tcp, m.home, {},
                            [&](const Eigen::VectorXd& c) { return !world.in_collision(c, m.max_opening); });
    EXPECT_TRUE(q.has_value());
    goal = q.value_or(m.home);
  }
  StateValidity validity() {
    return [this](const Eigen::VectorXd& q) { return !world.in_collision(q, m.max_opening); };
  }
};

}  // namespace

TEST(PathPlanner, FindsACollisionFreePathAroundAnObstacleDeterministically) {
  WallWorld w;
  PathPlannerOptions options;
  options.seed = 3;
  // The straight joint-space segment hits the post, so this exercises RRTConnect.
  EXPECT_FALSE(segment_valid(w.start, w.goal, w.validity(), 0.02));
  const JointPath a = plan_path(w.m.lower(), w.m.upper(), w.start, w.goal, w.validity(), options);
  ASSERT_GE(a.size(), 3u);
  EXPECT_LT((a.front() - w.start).norm(), 1e-12);
  EXPECT_LT((a.back() - w.goal).norm(), 1e-12);
  // Collision-free at a resolution 4x finer than the planner's.
  EXPECT_TRUE(path_valid(a, w.validity(), 0.005));
  const JointPath b = plan_path(w.m.lower(), w.m.upper(), w.start, w.goal, w.validity(), options);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]);
  // A goal in collision is reported as such.
  Eigen::VectorXd folded = Eigen::VectorXd::Zero(7);
  folded[3] = 2.25;
  folded[5] = 2.15;
  test::expect_error([&] { plan_path(w.m.lower(), w.m.upper(), w.start, folded, w.validity(), options); },
                     SRP_E_NO_SOLUTION, "goal configuration is in collision");
}

TEST(PathSmoothing, LowersAccelerationsAndStaysCollisionFree) {
  WallWorld w;
  const JointPath raw = plan_path(w.m.lower(), w.m.upper(), w.start, w.goal, w.validity(), {});
  const JointPath dense = densify_path(raw, 0.04);
  const SmoothingResult s = smooth_path(raw, w.validity());
  ASSERT_GE(s.path.size(), 2u);
  EXPECT_LT((s.path.front() - w.start).norm(), 1e-12);
  EXPECT_LT((s.path.back() - w.goal).norm(), 1e-12);
  EXPECT_TRUE(path_valid(s.path, w.validity(), 0.005));
  if (s.smoothed) {
    EXPECT_LT(squared_acceleration(s.path), squared_acceleration(dense));
  }
  // A straight dense line is already optimal: smoothing keeps it.
  JointPath line{w.m.home, w.m.home + Eigen::VectorXd::Constant(7, 0.2)};
  const SmoothingResult l = smooth_path(line, [](const Eigen::VectorXd&) { return true; });
  ASSERT_TRUE(l.smoothed);
  EXPECT_LT(squared_acceleration(l.path), 1e-18);
}

TEST(Trajectory, RespectsVelocityAndAccelerationLimitsRestToRest) {
  WallWorld w;
  const SmoothingResult s = smooth_path(plan_path(w.m.lower(), w.m.upper(), w.start, w.goal, w.validity(), {}), w.validity());
  const Trajectory tr = time_parameterize(s.path, w.m.velocity_limits(), w.m.acceleration_limits);
  ASSERT_GE(tr.size(), 2u);
  EXPECT_EQ(tr.times.front(), 0.0);
  for (size_t i = 1; i < tr.size(); ++i) EXPECT_GT(tr.times[i], tr.times[i - 1]);
  EXPECT_EQ(tr.velocities.front().norm(), 0.0);
  EXPECT_EQ(tr.velocities.back().norm(), 0.0);
  const LimitUsage u = limit_usage(tr, w.m.velocity_limits(), w.m.acceleration_limits);
  EXPECT_LE(u.velocity, 1.0 + 1e-6);
  EXPECT_LE(u.acceleration, 1.05);
  EXPECT_GT(u.velocity, 0.3) << "the profile should use a good part of the speed limit";
  // A single joint moving 1 rad from rest to rest with v = 1, a = 2 takes the bang-bang time 2*sqrt(1/2).
  JointPath one{Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1)};
  const Trajectory t1 = time_parameterize(densify_path(one, 0.01), Eigen::VectorXd::Ones(1) * 10, Eigen::VectorXd::Ones(1) * 2);
  EXPECT_NEAR(t1.duration(), 2 * std::sqrt(0.5), 0.02);
  EXPECT_NEAR(t1.position_at(t1.duration() / 2)[0], 0.5, 0.02);
}

// ---- pick and place on the bundled tray scenes ---------------------------------------------------

#include "io/scene_json.hpp"
#include "motion/manipulation.hpp"
#include "motion/task_and_motion.hpp"
#include "scene/rearrange.hpp"

TEST(Manipulation, PlansTheTrayTaskWithCollisionFreeTrajectoriesAndRelationsThatHold) {
  const RobotModel& m = fetch();
  const Catalog catalog = make_tableware();
  const Scene init = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_init.json").scene;
  const Scene goal = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_goal.json").scene;
  const TaskPlanner task_planner = [&](const Scene& from, const motion::PlanConstraints& constraints) {
    scene::RearrangeOptions o;
    motion::apply_constraints(constraints, o.search);
    return scene::plan_rearrangement(catalog, from, &goal, nullptr, o);
  };
  ManipulationOptions options;
  const TaskMotionPlan tmp = plan_task_and_motion(m, catalog, init, &goal, task_planner, options);
  ASSERT_FALSE(tmp.steps.empty());
  EXPECT_EQ(tmp.replans, 0);
  const ManipulationPlan& plan = tmp.motion;
  ASSERT_EQ(plan.actions.size(), tmp.steps.size());
  // Every goal relation holds in the final scene's graph.
  const scene::SceneGraph final_graph = scene::build_scene_graph(catalog, plan.final_scene);
  const scene::SceneGraph goal_graph = scene::build_scene_graph(catalog, goal);
  for (size_t i = 0; i < goal.objects.size(); ++i) {
    const int id = goal.objects[i].object_id;
    int fi = -1;
    for (size_t k = 0; k < plan.final_scene.objects.size(); ++k)
      if (plan.final_scene.objects[k].object_id == id) fi = int(k);
    ASSERT_GE(fi, 0);
    const int want = goal_graph.supporter_of(goal_graph.node_of_instance(int(i)));
    const int got = final_graph.supporter_of(final_graph.node_of_instance(fi));
    const int want_id = want <= 0 ? 0 : goal_graph.nodes[size_t(want)].object_id;
    const int got_id = got <= 0 ? 0 : final_graph.nodes[size_t(got)].object_id;
    EXPECT_EQ(got_id, want_id) << "object " << id;
  }
  // Re-check every trajectory against a fresh world replaying the plan at 5 mm / 0.005 rad.
  ManipulationPlanner replay(m, catalog, init, options);
  CollisionWorld& world = replay.world();
  size_t checked = 0;
  for (const ActionMotion& a : plan.actions) {
    for (const MotionSegment& s : a.segments) {
      if (s.kind == MotionSegment::Kind::Transit || s.kind == MotionSegment::Kind::Home) EXPECT_TRUE(s.touch.empty());
      world.set_allowed_touch(s.touch);
      for (size_t i = 1; i < s.trajectory.size(); ++i) {
        const JointPath seg = densify_path({s.trajectory.positions[i - 1], s.trajectory.positions[i]}, 0.005);
        for (const auto& q : seg) {
          CollisionWorld::Contact c;
          ASSERT_FALSE(world.in_collision(q, m.max_opening, &c)) << segment_kind_name(s.kind) << ": " << c.first << " vs " << c.second;
          ++checked;
        }
      }
      const LimitUsage u = limit_usage(s.trajectory, m.velocity_limits(), m.acceleration_limits);
      EXPECT_LE(u.velocity, 1.0 + 1e-6);
      EXPECT_LE(u.acceleration, 1.05);
      // The gripper closes on the object after the approach and opens after the descent.
      if (s.gripper_after == MotionSegment::Gripper::Close) world.attach(a.instance, a.object_from_tcp.inverse());
      if (s.gripper_after == MotionSegment::Gripper::Open) {
        world.detach();
        world.set_object_pose(a.instance, a.table_from_object);
      }
    }
    // Segments join: each starts where the previous ended.
    for (size_t k = 1; k < a.segments.size(); ++k)
      EXPECT_LT((a.segments[k].trajectory.positions.front() - a.segments[k - 1].trajectory.positions.back()).norm(), 1e-9);
  }
  EXPECT_GT(checked, 100u);
  ASSERT_TRUE(plan.home.has_value());
}

TEST(TaskReplanning, AForbiddenFirstActionGivesAnotherOrder) {
  const Catalog catalog = make_tableware();
  const Scene init = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_init.json").scene;
  const Scene goal = read_scene_json(std::string(SRP_SOURCE_DIR) + "/data/tray_goal.json").scene;
  const scene::RearrangePlan a = scene::plan_rearrangement(catalog, init, &goal, nullptr, {});
  ASSERT_GE(a.steps.size(), 2u);
  scene::RearrangeOptions o;
  o.search.forbidden_first = {step_text(a.steps[0])};
  const scene::RearrangePlan b = scene::plan_rearrangement(catalog, init, &goal, nullptr, o);
  ASSERT_FALSE(b.steps.empty());
  EXPECT_NE(step_text(b.steps[0]), step_text(a.steps[0]));
  // The forbidden action may still come later: only the first position is excluded.
  EXPECT_GE(b.steps.size(), a.steps.size());
}
