#include "execute/tray_tasks.hpp"

#include "motion/workspace.hpp"

#include "core/error.hpp"
#include "perceive/scene_consistency.hpp"
#include "scene/rearrange.hpp"
#include "sim/scatter.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace srp::execute {

namespace {

enum Id { kTray = 1, kPlate = 2, kBowl = 3, kMug = 4, kCup = 5, kCan = 6, kBox = 7 };

sim::PlacedObject at(int id, double x, double y, double z, double yaw = 0) {
  sim::PlacedObject p;
  p.object_id = id;
  p.table_from_object.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.table_from_object.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// The simulator replaces the camera by the head camera.
Scene scene_of(const std::vector<sim::PlacedObject>& objects) { return scene_of_placed(objects, SimOptions{}.camera, Pose::Identity()); }

std::vector<sim::PlacedObject> placed_of(const Scene& s, const std::string& what) {
  if (!s.camera_from_table) fail(SRP_E_INVALID_ARG, what + ": the scene needs camera_from_table (the table frame)");
  const Pose table_from_camera = s.camera_from_table->inverse();
  std::vector<sim::PlacedObject> out;
  for (const auto& o : s.objects) {
    sim::PlacedObject p;
    p.object_id = o.object_id;
    p.table_from_object = table_from_camera * o.camera_from_object;
    out.push_back(p);
  }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Scene scene_of_placed(const std::vector<sim::PlacedObject>& objects, const Camera& camera, const Pose& camera_from_table) {
  Scene s;
  s.camera = camera;
  s.camera_from_table = camera_from_table;
  for (const auto& o : objects) s.objects.push_back({o.object_id, camera_from_table * o.table_from_object, 1.0});
  return s;
}

TrayTask tray_task_from_scenes(const std::string& name, const Scene& goal, const Scene& start) {
  TrayTask t;
  t.name = name;
  t.goal = placed_of(goal, "goal");
  t.start = placed_of(start, "start");
  for (const auto& g : t.goal) {
    bool found = false;
    for (const auto& s : t.start) found = found || s.object_id == g.object_id;
    if (!found) fail(SRP_E_INVALID_ARG, "goal: object id " + std::to_string(g.object_id) + " is not in the start scene");
  }
  return t;
}

Eigen::AlignedBox2d start_region() { return Eigen::AlignedBox2d(Eigen::Vector2d(-0.5, -0.38), Eigen::Vector2d(0.5, 0.22)); }

bool in_view(const Camera& camera, const Pose& camera_from_table, const Eigen::Vector2d& xy, double radius, double height,
             double margin_px) {
  for (double z : {0.0, height})
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(radius, 0), Eigen::Vector2d(-radius, 0), Eigen::Vector2d(0, radius),
                                     Eigen::Vector2d(0, -radius)}) {
      const Eigen::Vector3d p = camera_from_table * Eigen::Vector3d(xy.x() + d.x(), xy.y() + d.y(), z);
      if (p.z() <= 0.05) return false;
      const double u = camera.fx * p.x() / p.z() + camera.cx, v = camera.fy * p.y() / p.z() + camera.cy;
      if (u < margin_px || v < margin_px || u > camera.width - margin_px || v > camera.height - margin_px) return false;
    }
  return true;
}

std::vector<TrayTask> builtin_tray_tasks(const Catalog& catalog, const motion::RobotModel& robot, uint64_t seed) {
  // A start puts each object where the arm reaches its centre from above and the head camera sees
  // its middle (half its footprint radius, up to 12 cm high): the table area that is both is about
  // 0.7 m x 0.3 m in front of the robot, and the tray takes much of it.
  const motion::TableReach reach(robot, robot.table_from_base, start_region());
  const Camera camera = SimOptions{}.camera;
  const Pose camera_from_table = head_camera_from_table(robot, robot.table_from_base);
  const auto allowed = [&](const Eigen::Vector2d& xy, double radius) {
    if (!in_view(camera, camera_from_table, xy, 0.5 * radius, 0.12, 4)) return false;
    if (reach.reachable(xy)) return true;
    // Wide objects are grasped at their rims: some point 0.8 of the way out must be reachable.
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)})
      if (radius > 0.06 && reach.reachable(xy + 0.8 * radius * d)) return true;
    return false;
  };
  const double floor = 0.005, well = 0.005, pi = 3.14159265358979;
  // The tray stands at (0, 0.05); heights: its floor is 5 mm thick, the plate's well 5 mm deep.
  const std::vector<std::pair<std::string, std::vector<sim::PlacedObject>>> goals = {
      {"bowl-on-plate-mug-near",
       {at(kTray, 0, 0.05, 0), at(kPlate, -0.06, 0.05, floor), at(kBowl, -0.06, 0.05, floor + well), at(kMug, 0.11, 0.05, floor, pi)}},
      {"cup-on-plate-can-near",
       {at(kTray, 0, 0.05, 0), at(kPlate, -0.06, 0.05, floor), at(kCup, -0.06, 0.05, floor + well), at(kCan, 0.12, 0.05, floor)}},
      {"mug-on-box-cup-near",
       {at(kTray, 0, 0.05, 0), at(kBox, -0.07, 0.05, floor, pi / 2), at(kMug, -0.07, 0.05, floor + 0.06), at(kCup, 0.12, 0.05, floor)}},
      {"bowl-and-cup-in-tray-can-aside",
       {at(kTray, 0, 0.05, 0), at(kBowl, -0.07, 0.05, floor), at(kCup, 0.10, 0.05, floor), at(kCan, 0.33, -0.05, 0)}},
      {"mug-on-plate-box-aside",
       {at(kTray, 0, 0.05, 0), at(kPlate, 0.0, 0.05, floor), at(kMug, 0.0, 0.05, floor + well, pi / 2), at(kBox, -0.34, -0.1, 0)}},
  };
  std::vector<TrayTask> tasks;
  for (size_t g = 0; g < goals.size(); ++g)
    for (int s = 0; s < 2; ++s) {
      TrayTask t;
      t.name = goals[g].first + "/start-" + std::to_string(s + 1);
      t.goal = goals[g].second;
      std::vector<int> ids;
      for (const auto& o : t.goal)
        if (o.object_id != kTray) ids.push_back(o.object_id);
      sim::Rng rng(sim::Rng::derive(seed, uint64_t(g * 2 + size_t(s))));
      const std::vector<sim::PlacedObject> tray{t.goal.front()};
      const auto scattered = sim::scatter_upright(catalog, ids, start_region(), rng, 0.02, tray, allowed);
      t.start = tray;
      t.start.insert(t.start.end(), scattered.begin(), scattered.end());
      tasks.push_back(std::move(t));
    }
  return tasks;
}

Scene estimate_observation(const Catalog& catalog, const Observation& view, const std::vector<int>& ids,
                           const EstimateOptions& options) {
  if (!view.labels) fail(SRP_E_INVALID_ARG, "estimate_observation: the view has no label image (simulation only)");
  const LabelImage& labels = *view.labels;
  std::vector<Detection> detections;
  for (size_t i = 0; i < ids.size(); ++i) {
    int x0 = labels.width, y0 = labels.height, x1 = -1, y1 = -1, count = 0;
    for (int y = 0; y < labels.height; ++y)
      for (int x = 0; x < labels.width; ++x)
        if (labels.pixels[size_t(y) * size_t(labels.width) + size_t(x)] == int32_t(i)) {
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y), ++count;
        }
    if (count < 40) continue;
    Detection d;
    d.box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    // Larger objects first: supporters are estimated before what stands on them.
    d.scores[ids[i]] = 0.5 + 0.5 * double(count) / double(labels.width * labels.height);
    detections.push_back(d);
  }
  EstimateOptions o = options;
  o.camera_from_table = view.camera_from_table;
  const EstimateResult r = estimate_scene(view.depth, view.camera, catalog, detections, int(detections.size()), o);
  Scene s;
  s.camera = view.camera;
  s.camera_from_table = view.camera_from_table;
  if (r.best_hypothesis >= 0) s.objects = r.hypotheses[size_t(r.best_hypothesis)].objects;
  // The task knows its objects: one that no box shows may be hidden under another (which is then
  // what holds that one up); and nothing floats.
  return rest_on_supports(catalog, explain_hidden_objects(catalog, s, ids));
}

TrayTaskResult run_tray_task(const motion::RobotModel& robot, const Catalog& catalog, const TrayTask& task,
                             const TrayTaskOptions& options) {
  TrayTaskResult out;
  out.name = task.name;
  // The label images number the objects in each world's own order.
  std::vector<int> goal_ids, ids;
  for (const auto& o : task.goal) goal_ids.push_back(o.object_id);
  for (const auto& o : task.start) ids.push_back(o.object_id);
  auto t0 = std::chrono::steady_clock::now();
  // The goal: shown to the robot, perceived; then the start.
  SimulatedRobot goal_world(robot, catalog, scene_of(task.goal), SimOptions{});
  SimulatedRobot world(robot, catalog, scene_of(task.start), SimOptions{});
  out.goal_view = *goal_world.observe();
  out.start_view = *world.observe();
  const Scene goal = options.true_poses ? goal_world.scene() : estimate_observation(catalog, out.goal_view, goal_ids, options.estimate);
  const Scene start = options.true_poses ? world.scene() : estimate_observation(catalog, out.start_view, ids, options.estimate);
  out.perception_s = seconds_since(t0);
  out.goal_relations = relation_summary(catalog, goal);
  out.start_relations = relation_summary(catalog, start);
  try {
    t0 = std::chrono::steady_clock::now();
    const motion::TaskPlanner planner = [&](const Scene& from, const motion::PlanConstraints& constraints) {
      scene::RearrangeOptions o;
      motion::apply_constraints(constraints, o.search);
      return scene::plan_rearrangement(catalog, from, &goal, nullptr, o);
    };
    const motion::TaskMotionPlan plan = motion::plan_task_and_motion(robot, catalog, start, &goal, planner, options.execute.motion);
    out.planning_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    ExecuteOptions eo = options.execute;
    if (options.true_poses) eo.scene_observer = [&](const Scene&) { return std::optional<Scene>(world.scene()); };
    const ExecutionReport r = execute_plan(robot, catalog, start, goal, planner, plan, world, eo);
    out.execution_s = seconds_since(t0);
    out.steps = int(r.steps.size());
    out.executed = r.steps;
    out.planning_notes = plan.notes;
    out.replans = plan.replans + r.replans;
    out.message = r.message;
  } catch (const Error& e) {
    out.message = e.what();
  }
  // The end: perceived from scratch and judged against the goal's relations; and judged in the
  // simulator's true scene.
  t0 = std::chrono::steady_clock::now();
  out.final_view = *world.observe();
  const Scene final_scene =
      options.true_poses ? world.scene() : estimate_observation(catalog, out.final_view, ids, options.estimate);
  out.perception_s += seconds_since(t0);
  out.final_relations = relation_summary(catalog, final_scene);
  out.missing = missing_relations(out.goal_relations, out.final_relations);
  out.success = out.missing.empty();
  out.verdict = judge_task(catalog, goal_world.scene(), world.scene(), options.verdict);
  out.goal_scene = goal;
  out.start_scene = start;
  out.final_scene = final_scene;
  out.true_final_scene = world.scene();
  out.true_success = out.verdict.success;
  return out;
}

}  // namespace srp::execute
