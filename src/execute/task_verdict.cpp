// The true-scene verdict of a tray task (see task_verdict.hpp).
#include "execute/task_verdict.hpp"

#include "core/error.hpp"
#include "execute/closed_loop.hpp"
#include "scene/scene_graph.hpp"
#include "sim/contact_check.hpp"
#include "sim/physics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace srp::execute {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Pose> table_poses(const Scene& s) {
  if (!s.camera_from_table) fail(SRP_E_INVALID_ARG, "task verdict: the scene needs camera_from_table");
  const Pose table_from_camera = s.camera_from_table->inverse();
  std::vector<Pose> out;
  for (const auto& o : s.objects) out.push_back(table_from_camera * o.camera_from_object);
  return out;
}

std::string degrees(double radians) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", radians * 180 / kPi);
  return buf;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }

}  // namespace

TaskVerdict judge_task(const Catalog& catalog, const Scene& goal, const Scene& final_scene, const VerdictOptions& options) {
  TaskVerdict v;
  v.missing = missing_relations(relation_summary(catalog, goal), relation_summary(catalog, final_scene));
  v.relations_hold = v.missing.empty();
  for (const auto& r : v.missing) v.problems.push_back("missing (" + r + ")");

  const std::vector<Pose> goal_poses = table_poses(goal), final_poses = table_poses(final_scene);
  v.rest_as_goal = true;
  for (size_t i = 0; i < final_scene.objects.size(); ++i) {
    const ObjectModel* m = catalog.find(final_scene.objects[i].object_id);
    if (!m) fail(SRP_E_NOT_FOUND, "task verdict: object id " + std::to_string(final_scene.objects[i].object_id) + " not in the catalog");
    for (size_t g = 0; g < goal.objects.size(); ++g) {
      if (goal.objects[g].object_id != final_scene.objects[i].object_id) continue;
      const double tilt = angle_between(goal_poses[g].linear().col(2), final_poses[i].linear().col(2));
      if (tilt > options.tilt_tolerance_deg * kPi / 180) {
        v.rest_as_goal = false;
        v.problems.push_back(m->name + " rests " + degrees(tilt) + " deg from the goal's up axis");
      }
    }
  }
  const scene::SceneGraph graph = scene::build_scene_graph(catalog, final_scene);
  v.supported = true;
  for (const auto& n : graph.nodes)
    if (n.kind == scene::GraphNode::Kind::Object && !n.supported) {
      v.supported = false;
      v.problems.push_back(n.name + " unsupported");
    }

  std::vector<const ObjectModel*> models;
  for (const auto& o : final_scene.objects) models.push_back(catalog.find(o.object_id));
  sim::ContactChecker contact;
  const sim::PenetrationReport pen = contact.max_penetration(models, final_poses);
  v.penetration_free = pen.max_depth <= options.max_penetration;
  if (!v.penetration_free)
    v.problems.push_back(models[size_t(pen.first)]->name + " interpenetrates " +
                         (pen.second < 0 ? std::string("the table") : models[size_t(pen.second)]->name) + " by " +
                         std::to_string(int(std::lround(pen.max_depth * 1000))) + " mm");

  // Static stability, one object at a time: it alone moves under gravity, everything else frozen
  // where it is (so that a container keeps its exact shape: a moving body is its convex hull).
  // Only objects that carry nothing are moved (a tray's hull would swallow its contents); a
  // supporter's own support shows in the relations and the penetration check.
  v.stable = true;
  for (size_t i = 0; i < models.size(); ++i) {
    if (!graph.nodes[size_t(graph.node_of_instance(int(i)))].clear) continue;
    std::vector<sim::PhysicsBody> bodies;
    for (size_t j = 0; j < models.size(); ++j) bodies.push_back({models[j], final_poses[j], j == i, false});
    sim::PhysicsOptions physics;
    physics.polyhedral_contacts = true;  // as the simulated robot settles what it releases
    const sim::SettleResult settled = sim::settle(bodies, physics);
    const double moved = (settled.table_from_object[i].translation() - final_poses[i].translation()).norm();
    // Turning about the vertical in place is no instability (a round bowl spins freely in Bullet).
    const double turned = angle_between(final_poses[i].linear().col(2), settled.table_from_object[i].linear().col(2));
    if (moved > options.stable_distance || turned > options.stable_angle_deg * kPi / 180) {
      v.stable = false;
      v.problems.push_back(models[i]->name + " is not at rest (settles " + std::to_string(int(std::lround(moved * 1000))) +
                           " mm, tilts " + degrees(turned) + " deg further)");
    }
  }
  v.success = v.relations_hold && v.rest_as_goal && v.supported && v.penetration_free && v.stable;
  return v;
}

}  // namespace srp::execute
