#include "execute/closed_loop.hpp"

#include "core/error.hpp"
#include "render/cpu_rasterizer.hpp"
#include "scene/scene_graph.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace srp::execute {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The scene with object `instance` moved to table_from_object (frames of `scene`).
void move_object(Scene& scene, int instance, const Pose& table_from_object) {
  scene.objects[size_t(instance)].camera_from_object = *scene.camera_from_table * table_from_object;
}

}  // namespace

std::vector<std::string> relation_summary(const Catalog& catalog, const Scene& scene) {
  const scene::SceneGraph g = scene::build_scene_graph(catalog, scene);
  std::vector<std::string> out;
  for (size_t n = 0; n < g.nodes.size(); ++n) {
    if (g.nodes[n].kind != scene::GraphNode::Kind::Object) continue;
    const int s = g.supporter_of(int(n));
    const std::string support = s < 0 ? "unsupported" : s == 0 ? "on table" : std::string(scene::relation_name(
        std::find_if(g.edges.begin(), g.edges.end(), [&](const scene::GraphEdge& e) {
          return e.from == int(n) && e.to == s && (e.relation == scene::Relation::On || e.relation == scene::Relation::In);
        })->relation)) + " " + g.nodes[size_t(s)].name;
    out.push_back(g.nodes[n].name + " " + support);
  }
  for (const auto& e : g.edges)
    if (e.relation == scene::Relation::InRegion)
      out.push_back(g.nodes[size_t(e.to)].name + " near " + g.nodes[size_t(g.nodes[size_t(e.from)].parent)].name);
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// Pixels of each object that the others do not hide, for the expected scene in camera K (the
// coarse LOD; the table is not drawn, it hides nothing from above).
std::vector<int> visible_pixels(const Catalog& catalog, const Camera& K, const std::vector<Pose>& camera_from_object,
                                const Scene& expected) {
  std::vector<RenderItem> items;
  for (size_t i = 0; i < expected.objects.size(); ++i)
    items.push_back({&catalog.find(expected.objects[i].object_id)->mesh_at_lod(2), camera_from_object[i].cast<float>(), int32_t(i)});
  const size_t npx = size_t(K.width) * size_t(K.height);
  std::vector<float> depth(npx, 0.0f);
  std::vector<int32_t> labels(npx, -1);
  CpuRenderer(1).render(K, items.data(), items.size(), depth.data(), labels.data());
  std::vector<int> count(expected.objects.size(), 0);
  for (int32_t l : labels)
    if (l >= 0) ++count[size_t(l)];
  return count;
}

}  // namespace

Scene perceive_expected(const Catalog& catalog, const Observation& obs, const Scene& expected, const EstimateOptions& options,
                        double confirm_distance) {
  if (!obs.camera_from_table || !expected.camera_from_table)
    fail(SRP_E_INVALID_ARG, "re-perception needs the observation's and the expected scene's table frames");
  const Camera& K = obs.camera;
  const Pose expected_table_from_camera = expected.camera_from_table->inverse();
  Scene observed = expected;
  observed.camera = K;
  observed.camera_from_table = obs.camera_from_table;
  std::vector<Pose> cam_from_obj;
  for (size_t i = 0; i < expected.objects.size(); ++i) {
    if (!catalog.find(expected.objects[i].object_id))
      fail(SRP_E_NOT_FOUND, "re-perception: object id " + std::to_string(expected.objects[i].object_id) + " not in the catalog");
    cam_from_obj.push_back(*obs.camera_from_table * expected_table_from_camera * expected.objects[i].camera_from_object);
    observed.objects[i].camera_from_object = cam_from_obj.back();
  }
  const std::vector<int> visible = visible_pixels(catalog, K, cam_from_obj, expected);
  // Detections: the expected objects' projected mesh boxes, in the order of the scene, scores
  // decreasing so that DIGEST estimates them in that order. An object that the others hide (a bowl
  // under a plate) gets none and keeps its expected pose: a box over pixels of other objects would
  // draw it onto them.
  std::vector<Detection> detections;
  std::vector<int> instance_of;
  for (size_t i = 0; i < expected.objects.size(); ++i) {
    const ObjectModel* m = catalog.find(expected.objects[i].object_id);
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& v : m->mesh_at_lod(2).vertices) {
      const Eigen::Vector3d p = cam_from_obj[i] * v.cast<double>();
      if (p.z() <= 0.05) continue;
      const double u = K.fx * p.x() / p.z() + K.cx, w = K.fy * p.y() / p.z() + K.cy;
      x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, w), y1 = std::max(y1, w);
    }
    x0 = std::max(0.0, x0 - 4), y0 = std::max(0.0, y0 - 4), x1 = std::min(double(K.width), x1 + 4), y1 = std::min(double(K.height), y1 + 4);
    if (!(x1 - x0 >= 4 && y1 - y0 >= 4)) continue;  // out of view: keeps its expected pose
    if (visible[i] < 40 || double(visible[i]) < 0.15 * (x1 - x0) * (y1 - y0)) continue;  // hidden
    Detection d;
    d.box = {int(x0), int(y0), int(x1 - x0), int(y1 - y0)};
    d.scores[m->id] = 0.9 - 0.01 * double(detections.size());
    detections.push_back(d);
    instance_of.push_back(int(i));
  }
  if (detections.empty()) return observed;
  EstimateOptions o = options;
  o.mode = PoseMode::ThreeDof;  // upright on the table plane: confirms positions on the table
  o.camera_from_table = obs.camera_from_table;
  const EstimateResult r = estimate_scene(obs.depth, K, catalog, detections, int(detections.size()), o);
  if (r.best_hypothesis < 0) return observed;
  const HypothesisResult& best = r.hypotheses[size_t(r.best_hypothesis)];
  const Pose table_from_camera = obs.camera_from_table->inverse();
  for (size_t k = 0; k < best.objects.size(); ++k) {
    // Candidates keep the detections' order (one hypothesis with all of them).
    const int instance = instance_of[std::min(k, instance_of.size() - 1)];
    if (best.objects[k].object_id != observed.objects[size_t(instance)].object_id) continue;
    // An estimate close to the expected pose confirms it (and perception noise must not flip a
    // resting relation); one far from it says the object is elsewhere.
    const Eigen::Vector3d moved = table_from_camera * best.objects[k].camera_from_object.translation() -
                                  table_from_camera * observed.objects[size_t(instance)].camera_from_object.translation();
    observed.objects[size_t(instance)].score = best.objects[k].score;
    if (moved.head<2>().norm() <= confirm_distance) continue;
    observed.objects[size_t(instance)].camera_from_object = best.objects[k].camera_from_object;
  }
  return observed;
}

namespace {

// The trajectory run backwards: the same path from its end to its start.
motion::Trajectory reversed(const motion::Trajectory& t) {
  motion::Trajectory r;
  for (size_t i = t.size(); i-- > 0;) {
    r.times.push_back(t.duration() - t.times[i]);
    r.positions.push_back(t.positions[i]);
    if (i < t.velocities.size()) r.velocities.push_back(-t.velocities[i]);
  }
  return r;
}

// One step's motions through the controller; the step report says whether they all ran. A grasp
// that closes on nothing leaves the fingers about the object: they open and the arm backs out
// along its approach, so that whatever is planned next starts clear of it.
StepReport run_step_motions(const motion::RobotModel& robot, const scene::PlanStep& step, const motion::ActionMotion& a,
                            Controller& controller, int index) {
  StepReport s;
  s.index = index;
  s.action = motion::step_text(step);
  s.success = true;
  for (const motion::MotionSegment& seg : a.segments) {
    std::string why;
    if (!controller.execute_trajectory(seg.trajectory, why)) {
      s.success = false, s.message = std::string(motion::segment_kind_name(seg.kind)) + ": " + why;
      break;
    }
    if (seg.gripper_after == motion::MotionSegment::Gripper::Close && !controller.set_gripper(robot.min_opening, true, why)) {
      s.success = false, s.message = "grasp: " + why;
      std::string ignored;
      controller.set_gripper(robot.max_opening, false, ignored);
      controller.execute_trajectory(reversed(seg.trajectory), ignored);
      break;
    }
    if (seg.gripper_after == motion::MotionSegment::Gripper::Open && !controller.set_gripper(robot.max_opening, false, why)) {
      s.success = false, s.message = "release: " + why;
      break;
    }
  }
  return s;
}

// What the world looks like now: the scene observer's answer when there is one, else DIGEST on the
// controller's observation seeded with `expected`; nullopt when neither can tell.
std::optional<Scene> observe_scene(const Catalog& catalog, Controller& controller, const Scene& expected,
                                   const ExecuteOptions& options) {
  if (!options.perceive) return std::nullopt;
  if (options.scene_observer) return options.scene_observer(expected);
  if (auto obs = controller.observe()) return perceive_expected(catalog, *obs, expected, options.estimate, options.confirm_distance);
  return std::nullopt;
}

// The relations the plan depends on: every object's support, and the near pairs the goal asks
// for (a "near" that no goal relation names, gained or lost by a few millimetres at a region's
// edge, changes nothing the plan does).
std::vector<std::string> relations_that_matter(const std::vector<std::string>& relations, const std::vector<std::string>& goal) {
  std::vector<std::string> out;
  for (const auto& r : relations)
    if (r.find(" near ") == std::string::npos || std::find(goal.begin(), goal.end(), r) != goal.end()) out.push_back(r);
  return out;
}

}  // namespace

std::vector<std::string> missing_relations(const std::vector<std::string>& want, const std::vector<std::string>& got) {
  std::vector<std::string> missing;
  for (const auto& r : want)
    if (std::find(got.begin(), got.end(), r) == got.end()) missing.push_back(r);
  return missing;
}

ExecutionReport execute_plan(const motion::RobotModel& robot, const Catalog& catalog, const Scene& initial, const Scene& goal,
                             const motion::TaskPlanner& task_planner, const motion::TaskMotionPlan& first_plan,
                             Controller& controller, const ExecuteOptions& options) {
  const auto t_start = Clock::now();
  ExecutionReport report;
  const std::vector<std::string> goal_relations = relation_summary(catalog, goal);
  motion::TaskMotionPlan plan = first_plan;
  Scene expected = initial;  // what the world should look like before plan.steps[k]
  Scene checkpoint = initial;  // the expected scene at the last empty hand
  size_t k = 0;
  int counter = 0;
  std::optional<Scene> observed_scene;
  // Giving up: whatever the hand holds is let go (it settles where it falls), and the scene is the
  // last one known.
  auto give_up = [&](const std::string& why, const Scene& last) {
    std::string ignored;
    controller.set_gripper(robot.max_opening, false, ignored);
    report.message = why;
    report.final_scene = last;
  };
  for (;;) {
    if (k == plan.steps.size()) {
      // Return home, then judge the goal on the final scene.
      if (plan.motion.home) {
        std::string why;
        if (!controller.execute_trajectory(plan.motion.home->trajectory, why)) report.message = "return home: " + why;
      }
      report.final_scene = observed_scene.value_or(expected);
      report.final_observed = observed_scene.has_value();
      break;
    }
    const auto t0 = Clock::now();
    const scene::PlanStep& step = plan.steps[k];
    const motion::ActionMotion& a = plan.motion.actions[k];
    StepReport s = run_step_motions(robot, step, a, controller, counter++);
    observed_scene.reset();
    if (s.success && !a.pick) {
      move_object(expected, a.instance, a.table_from_object);
      checkpoint = expected;
      observed_scene = observe_scene(catalog, controller, expected, options);
      if (observed_scene) {
        s.observed_relations = relation_summary(catalog, *observed_scene);
        if (relations_that_matter(s.observed_relations, goal_relations) !=
            relations_that_matter(relation_summary(catalog, expected), goal_relations)) {
          s.success = false;
          s.message = "the observed scene graph deviates from the expected one";
        }
      }
    }
    s.seconds = seconds_since(t0);
    report.steps.push_back(s);
    if (!controller.report(s)) {
      report.cancelled = true;
      report.message = "cancelled by the controller after step " + std::to_string(s.index);
      report.final_scene = observed_scene.value_or(expected);
      break;
    }
    if (s.success) {
      ++k;
      continue;
    }
    // Failure: replan from what is known.
    if (report.replans >= options.max_replans) {
      give_up(s.action + ": " + s.message + " (no replans left)", observed_scene.value_or(expected));
      break;
    }
    std::string why;
    const bool was_holding = a.pick ? s.message.rfind("transit", 0) != 0 : true;
    controller.set_gripper(robot.max_opening, false, why);
    Scene from = checkpoint;
    if (!observed_scene) {
      if (auto seen = observe_scene(catalog, controller, checkpoint, options)) {
        from = *seen;
      } else if (was_holding) {
        give_up(s.action + ": " + s.message + " while carrying, and the controller cannot observe where the object went", expected);
        break;
      }
    } else {
      from = *observed_scene;
    }
    motion::ManipulationOptions mo = options.motion;
    if (auto q = controller.joint_state()) mo.start = *q;
    ++report.replans;
    try {
      plan = motion::plan_task_and_motion(robot, catalog, from, &goal, task_planner, mo, options.max_replans);
    } catch (const Error& e) {
      give_up("replanning after " + s.action + " failed: " + e.what(), from);
      break;
    }
    expected = from;
    checkpoint = from;
    k = 0;
  }
  // Success: every step done and the goal's relations hold in the final scene.
  if (report.message.empty() && !report.cancelled) {
    const std::vector<std::string> missing = missing_relations(goal_relations, relation_summary(catalog, report.final_scene));
    report.success = missing.empty();
    if (!missing.empty()) {
      report.message = "goal relations that do not hold:";
      for (const auto& m : missing) report.message += " (" + m + ")";
    }
  }
  report.seconds = seconds_since(t_start);
  return report;
}

}  // namespace srp::execute
