#include "motion/manipulation.hpp"

#include "core/error.hpp"
#include "core/random.hpp"
#include "motion/grasps.hpp"
#include "scene/scene_graph.hpp"

#include <chrono>
#include <cmath>

namespace srp::motion {

const char* segment_kind_name(MotionSegment::Kind kind) {
  switch (kind) {
    case MotionSegment::Kind::Transit: return "transit";
    case MotionSegment::Kind::Approach: return "approach";
    case MotionSegment::Kind::Lift: return "lift";
    case MotionSegment::Kind::Descend: return "descend";
    case MotionSegment::Kind::Retreat: return "retreat";
    case MotionSegment::Kind::Home: return "home";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

Pose translated(Pose p, const Eigen::Vector3d& d) {
  p.translation() += d;
  return p;
}

}  // namespace

struct ManipulationPlanner::Impl {
  const RobotModel& robot;
  const Catalog& catalog;
  ManipulationOptions options;
  Scene initial;
  CollisionWorld world;
  Eigen::VectorXd q;
  Eigen::VectorXd vmax;
  uint64_t plan_counter = 0;

  Impl(const RobotModel& r, const Catalog& c, const Scene& s, const ManipulationOptions& o)
      : robot(r), catalog(c), options(o), initial(s), world(r, o.padding), q(o.start.value_or(r.home)) {
    r.check_configuration(q, "start configuration");
    if (!s.camera_from_table) fail(SRP_E_INVALID_ARG, "initial scene: a table frame (camera_from_table) is needed for motion planning");
    world.set_base_pose(o.table_from_base.value_or(r.table_from_base));
    world.set_table(o.table_size_x, o.table_size_y);
    const Pose table_from_camera = s.camera_from_table->inverse();
    for (size_t i = 0; i < s.objects.size(); ++i) {
      const ObjectModel* m = c.find(s.objects[i].object_id);
      if (!m) fail(SRP_E_NOT_FOUND, "initial scene: objects[" + std::to_string(i) + "]: id " + std::to_string(s.objects[i].object_id) + " not in the catalog");
      world.add_object(*m, table_from_camera * s.objects[i].camera_from_object);
    }
    vmax = r.velocity_limits() * o.velocity_scale;
  }

  bool valid(const Eigen::VectorXd& c) {
    const Eigen::VectorXd lo = robot.lower(), hi = robot.upper();
    for (Eigen::Index i = 0; i < c.size(); ++i)
      if (c[i] < lo[i] - 1e-9 || c[i] > hi[i] + 1e-9) return false;
    return !world.in_collision(c, robot.max_opening);
  }
  StateValidity validity() {
    return [this](const Eigen::VectorXd& c) { return valid(c); };
  }
  Pose base_from(const Pose& table_from_tcp) const { return world.base_pose().inverse() * table_from_tcp; }
  Pose table_tcp(const Eigen::VectorXd& c) const { return world.base_pose() * tcp_pose(robot, c); }

  std::optional<Eigen::VectorXd> ik(const Pose& table_from_tcp, const Eigen::VectorXd& seed) {
    IkOptions o = options.ik;
    o.random_seed = mix_seed(options.planner.seed, ++plan_counter);
    return solve_ik(robot, base_from(table_from_tcp), seed, o, [this](const Eigen::VectorXd& c) { return valid(c); });
  }

  // IK along the straight TCP line from configuration `from` to `target` (10 steps), each step a
  // small joint move from the previous one; nullopt when any step fails.
  std::optional<JointPath> straight_line(const Eigen::VectorXd& from, const Pose& target) {
    const Pose start = table_tcp(from);
    const Eigen::Quaterniond q0(start.linear()), q1(target.linear());
    JointPath path{from};
    IkOptions o = options.ik;
    o.seeds = 1;
    const int steps = 10;
    for (int k = 1; k <= steps; ++k) {
      const double f = double(k) / steps;
      Pose p = Pose::Identity();
      p.linear() = q0.slerp(f, q1).toRotationMatrix();
      p.translation() = start.translation() + f * (target.translation() - start.translation());
      const auto next = solve_ik(robot, base_from(p), path.back(), o, [this](const Eigen::VectorXd& c) { return valid(c); });
      if (!next || (*next - path.back()).cwiseAbs().maxCoeff() > 0.25) return std::nullopt;
      path.push_back(*next);
    }
    if (!path_valid(path, validity(), options.smoothing.check_resolution)) return std::nullopt;
    return path;
  }

  MotionSegment timed(MotionSegment::Kind kind, const JointPath& path, MotionSegment::Gripper after,
                      std::vector<int> touch = {}) {
    MotionSegment s;
    s.kind = kind;
    s.touch = std::move(touch);
    s.trajectory = time_parameterize(path, vmax, robot.acceleration_limits);
    s.gripper_after = after;
    return s;
  }

  // A transit from the current configuration to `goal`: OMPL, shortcut, smoothing, timing.
  std::optional<MotionSegment> transit(const Eigen::VectorXd& goal, MotionSegment::Kind kind) {
    PathPlannerOptions po = options.planner;
    po.seed = mix_seed(options.planner.seed, ++plan_counter);
    JointPath path;
    try {
      path = plan_path(robot.lower(), robot.upper(), q, goal, validity(), po);
    } catch (const Error& e) {
      if (e.code() != SRP_E_NO_SOLUTION) throw;
      return std::nullopt;
    }
    const SmoothingResult smooth = smooth_path(path, validity(), options.smoothing);
    MotionSegment s = timed(kind, smooth.path, MotionSegment::Gripper::Keep);
    s.smoothed = smooth.smoothed;
    return s;
  }

  // No object but `self` within `clearance` of the pose horizontally (the pose shifted that far
  // along the table's axes and diagonals collides with nothing but the table).
  bool clear_around(const ObjectModel& model, const Pose& pose, int self, double clearance) {
    if (clearance <= 0) return true;
    const double d = clearance / std::sqrt(2.0);
    const Eigen::Vector2d shifts[8] = {{clearance, 0}, {-clearance, 0}, {0, clearance}, {0, -clearance}, {d, d}, {d, -d}, {-d, d}, {-d, -d}};
    for (const auto& s : shifts)
      if (world.object_in_collision(model, translated(pose, Eigen::Vector3d(s.x(), s.y(), 0)), {self, CollisionWorld::kTable})) return false;
    return true;
  }

  Scene scene_now() const {
    Scene s = initial;
    for (size_t i = 0; i < s.objects.size(); ++i)
      s.objects[i].camera_from_object = *initial.camera_from_table * world.object_pose(int(i));
    return s;
  }

  // The object that `instance` rests on in the current scene: a world index, or kTable.
  int supporter_of(int instance) const {
    const scene::SceneGraph g = scene::build_scene_graph(catalog, scene_now());
    const int node = g.supporter_of(g.node_of_instance(instance));
    return node <= 0 ? CollisionWorld::kTable : g.nodes[size_t(node)].instance;
  }

  bool relation_holds(int instance, const PlaceTarget& t) const {
    const scene::SceneGraph g = scene::build_scene_graph(catalog, scene_now());
    const int node = g.node_of_instance(instance);
    const int want = t.supporter < 0 ? 0 : g.node_of_instance(t.supporter);
    if (g.supporter_of(node) != want) return false;
    if (t.supporter >= 0) {
      const scene::Relation rel = t.inside ? scene::Relation::In : scene::Relation::On;
      bool found = false;
      for (const auto& e : g.edges) found |= e.relation == rel && e.from == node && e.to == want;
      if (!found) return false;
    }
    if (t.near_parent >= 0) {
      const int parent = g.node_of_instance(t.near_parent);
      bool near = false;
      for (const auto& e : g.edges)
        near |= e.relation == scene::Relation::InRegion && e.to == node && g.nodes[size_t(e.from)].parent == parent;
      if (!near) return false;
    }
    return true;
  }
};

ManipulationPlanner::ManipulationPlanner(const RobotModel& robot, const Catalog& catalog, const Scene& initial,
                                         const ManipulationOptions& options)
    : impl_(std::make_unique<Impl>(robot, catalog, initial, options)) {
  if (!impl_->valid(impl_->q)) {
    CollisionWorld::Contact c;
    impl_->world.in_collision(impl_->q, robot.max_opening, &c);
    fail(SRP_E_NO_SOLUTION, "motion planning: the robot's start configuration collides (" + c.first + " with " + c.second + ")");
  }
}

ManipulationPlanner::~ManipulationPlanner() = default;

ManipulationPlanner::State ManipulationPlanner::state() const {
  State s;
  s.q = impl_->q;
  s.held = impl_->world.attached();
  if (s.held >= 0) s.tcp_from_held = impl_->table_tcp(impl_->q).inverse() * impl_->world.object_pose(s.held);
  for (int i = 0; i < impl_->world.object_count(); ++i) s.poses.push_back(impl_->world.object_pose(i));
  return s;
}

void ManipulationPlanner::restore(const State& s) {
  impl_->q = s.q;
  impl_->world.detach();
  for (size_t i = 0; i < s.poses.size(); ++i) impl_->world.set_object_pose(int(i), s.poses[i]);
  if (s.held >= 0) impl_->world.attach(s.held, s.tcp_from_held);
  impl_->world.set_allowed_touch({});
}

const Eigen::VectorXd& ManipulationPlanner::configuration() const { return impl_->q; }
int ManipulationPlanner::held() const { return impl_->world.attached(); }
Scene ManipulationPlanner::current_scene() const { return impl_->scene_now(); }
CollisionWorld& ManipulationPlanner::world() { return impl_->world; }

ActionMotion ManipulationPlanner::plan_pick(int instance) {
  Impl& w = *impl_;
  const auto t0 = Clock::now();
  if (instance < 0 || instance >= w.world.object_count()) fail(SRP_E_INVALID_ARG, "pick: no scene object " + std::to_string(instance));
  if (w.world.attached() >= 0) fail(SRP_E_NO_SOLUTION, "pick: the hand already holds " + w.world.object_model(w.world.attached()).name);
  const ObjectModel& model = w.world.object_model(instance);
  const Pose object = w.world.object_pose(instance);
  const int support = w.supporter_of(instance);
  // What the object touches now (its supporter, and neighbours it overlaps in an estimated scene)
  // may be touched while it is grasped and lifted away.
  std::vector<int> contacts{support};
  for (int o = CollisionWorld::kTable; o < w.world.object_count(); ++o)
    if (o != instance && o != support && w.world.object_hits(model, object, o)) contacts.push_back(o);
  std::vector<int> grasp_touch = contacts;
  grasp_touch.push_back(instance);
  const std::vector<GraspCandidate> grasps = grasp_candidates(model, w.robot.max_opening, object);
  if (grasps.empty()) fail(SRP_E_NO_SOLUTION, "pick " + model.name + ": no grasp fits the gripper's opening");
  int tried = 0, reached = 0, approached = 0, lifted = 0;
  for (size_t k : order_grasps(grasps, object)) {
    const GraspCandidate& g = grasps[k];
    const Pose tcp = object * g.object_from_tcp;
    const Eigen::Vector3d approach = tcp.linear().col(2);
    if (approach.z() > 0.5) continue;  // from below the object
    ++tried;
    w.world.set_allowed_touch({});
    const auto q_pre = w.ik(translated(tcp, -w.options.approach_distance * approach), w.q);
    if (!q_pre) continue;
    ++reached;
    w.world.set_allowed_touch(grasp_touch);
    const auto approach_path = w.straight_line(*q_pre, tcp);
    if (!approach_path) continue;
    ++approached;
    w.world.attach(instance, g.object_from_tcp.inverse());
    w.world.set_allowed_touch(contacts);
    const auto lift_path = w.straight_line(approach_path->back(), translated(tcp, Eigen::Vector3d(0, 0, w.options.lift_distance)));
    w.world.detach();
    if (!lift_path) continue;
    ++lifted;
    w.world.set_allowed_touch({});
    auto to_pre = w.transit(*q_pre, MotionSegment::Kind::Transit);
    if (!to_pre) continue;
    // Feasible: commit.
    ActionMotion a;
    a.pick = true;
    a.instance = instance;
    a.object_from_tcp = g.object_from_tcp;
    a.grasp_index = g.catalog_index;
    a.table_from_object = object;
    a.segments.push_back(std::move(*to_pre));
    a.segments.push_back(w.timed(MotionSegment::Kind::Approach, *approach_path, MotionSegment::Gripper::Close, grasp_touch));
    a.segments.push_back(w.timed(MotionSegment::Kind::Lift, *lift_path, MotionSegment::Gripper::Keep, contacts));
    w.world.attach(instance, g.object_from_tcp.inverse());
    w.q = lift_path->back();
    w.world.set_object_pose(instance, w.world.carried_pose(w.q));
    a.planning_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return a;
  }
  w.world.set_allowed_touch({});
  fail(SRP_E_NO_SOLUTION, "pick " + model.name + ": none of its " + std::to_string(grasps.size()) + " grasps (" +
                              std::to_string(tried) + " not from below; " + std::to_string(reached) + " with a pre-grasp IK, " + std::to_string(approached) +
                              " an approach, " + std::to_string(lifted) + " a lift; no transit found)");
}

ActionMotion ManipulationPlanner::plan_place(int instance, const PlaceTarget& target, const std::optional<Pose>& preferred) {
  Impl& w = *impl_;
  const auto t0 = Clock::now();
  if (w.world.attached() != instance) fail(SRP_E_NO_SOLUTION, "place: the hand does not hold scene object " + std::to_string(instance));
  const ObjectModel& model = w.world.object_model(instance);
  const Pose held_pose = w.world.object_pose(instance);
  const Pose object_from_tcp = held_pose.inverse() * w.table_tcp(w.q);
  const int support = target.supporter < 0 ? CollisionWorld::kTable : target.supporter;
  const std::vector<Pose> candidates = place_candidates(w.world, instance, target, preferred, w.options.place_candidates);
  int resting = 0, free = 0, related = 0, reached = 0, descended = 0, retreated = 0;
  for (const Pose& c : candidates) {
    const auto rest = drop_onto_support(w.world, model, c, target.supporter);
    if (!rest) continue;
    ++resting;
    // Into a container means below its rim: resting across a tray's wall is not "in" it (and
    // the simulated release would push it through the wall).
    if (target.inside && lowest_point(model, *rest) > 0.5 * (lowest_point(w.world.object_model(support), w.world.object_pose(support)) +
                                                            highest_point(w.world.object_model(support), w.world.object_pose(support))))
      continue;
    // Both the release pose and the resting pose below it must be free: an object released just
    // above a tray's floor at table height would drop onto the floor, into the tray.
    const Pose release = translated(*rest, Eigen::Vector3d(0, 0, w.options.release_clearance));
    if (w.world.object_in_collision(model, release, {instance})) continue;
    if (w.world.object_in_collision(model, *rest, {instance, support})) continue;
    // On the table, a hand's breadth is not needed but a finger's is: an object set down snug
    // against another (a bowl under a plate's rim) can keep that one from being lifted later.
    if (support == CollisionWorld::kTable && !w.clear_around(model, *rest, instance, w.options.table_place_clearance)) continue;
    ++free;
    // The relation, judged by the scene graph with the object at rest.
    w.world.detach();
    w.world.set_object_pose(instance, *rest);
    const bool holds = w.relation_holds(instance, target);
    w.world.set_object_pose(instance, held_pose);
    w.world.attach(instance, object_from_tcp.inverse());
    if (!holds) continue;
    ++related;
    const Pose tcp = release * object_from_tcp;
    const Eigen::Vector3d approach = tcp.linear().col(2);
    w.world.set_allowed_touch({});
    const auto q_pre = w.ik(translated(tcp, Eigen::Vector3d(0, 0, w.options.lift_distance)), w.q);
    if (!q_pre) continue;
    ++reached;
    w.world.set_allowed_touch({support});
    const auto descend = w.straight_line(*q_pre, tcp);
    if (!descend) continue;
    ++descended;
    // Released: the object rests; the gripper backs off along its approach axis.
    w.world.detach();
    w.world.set_object_pose(instance, *rest);
    w.world.set_allowed_touch({instance, support});
    auto retreat = w.straight_line(descend->back(), translated(tcp, -w.options.approach_distance * approach));
    if (retreat) {
      // The next transit starts where the retreat ends, with nothing allowed to touch: when the
      // gripper is still within the padding of the support there (a tray's rim), it backs off
      // straight up by up to lift_distance more.
      w.world.set_allowed_touch({});
      if (!w.valid(retreat->back())) {
        w.world.set_allowed_touch({instance, support});
        const Pose end = w.table_tcp(retreat->back());
        const auto up = w.straight_line(retreat->back(), translated(end, Eigen::Vector3d(0, 0, w.options.lift_distance)));
        w.world.set_allowed_touch({});
        if (up && w.valid(up->back()))
          retreat->insert(retreat->end(), up->begin() + 1, up->end());
        else
          retreat.reset();
      }
    }
    w.world.set_object_pose(instance, held_pose);
    w.world.attach(instance, object_from_tcp.inverse());
    if (!retreat) continue;
    ++retreated;
    w.world.set_allowed_touch({});
    auto to_pre = w.transit(*q_pre, MotionSegment::Kind::Transit);
    if (!to_pre) continue;
    ActionMotion a;
    a.pick = false;
    a.instance = instance;
    a.object_from_tcp = object_from_tcp;
    a.table_from_object = *rest;
    a.segments.push_back(std::move(*to_pre));
    a.segments.push_back(w.timed(MotionSegment::Kind::Descend, *descend, MotionSegment::Gripper::Open, {support}));
    a.segments.push_back(w.timed(MotionSegment::Kind::Retreat, *retreat, MotionSegment::Gripper::Keep, {instance, support}));
    w.world.detach();
    w.world.set_object_pose(instance, *rest);
    w.q = retreat->back();
    a.planning_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return a;
  }
  w.world.set_allowed_touch({});
  fail(SRP_E_NO_SOLUTION, "place " + model.name + ": no feasible place among " + std::to_string(candidates.size()) +
                              " candidates (" + std::to_string(resting) + " rest on the support, " + std::to_string(free) +
                              " collision-free, " + std::to_string(related) + " satisfy the relation, " + std::to_string(reached) +
                              " have a pre-place IK, " + std::to_string(descended) + " a descent, " + std::to_string(retreated) +
                              " a retreat; no transit found)");
}

ActionMotion ManipulationPlanner::plan_step(const scene::PlanStep& step, const Scene* goal) {
  Impl& w = *impl_;
  auto instance_of = [&](int id) {
    for (size_t i = 0; i < w.initial.objects.size(); ++i)
      if (w.initial.objects[i].object_id == id) return int(i);
    fail(SRP_E_NOT_FOUND, "plan step " + step.action + ": object id " + std::to_string(id) + " not in the scene");
  };
  if (step.arg_object_ids.empty() || step.arg_object_ids[0] < 0) fail(SRP_E_INVALID_ARG, "plan step " + step.action + ": no object argument");
  const int x = instance_of(step.arg_object_ids[0]);
  if (step.action.rfind("pick", 0) == 0) return plan_pick(x);
  if (step.action.rfind("place", 0) != 0) fail(SRP_E_INVALID_ARG, "plan step '" + step.action + "': not a pick or place action");
  PlaceTarget t;
  const bool near = step.action.find("near") != std::string::npos;
  const bool on_table = step.action.find("on-table") != std::string::npos;
  if (!on_table && step.arg_object_ids.size() > 1 && step.arg_object_ids[1] >= 0) {
    t.supporter = instance_of(step.arg_object_ids[1]);
    t.inside = step.action.find("-in") != std::string::npos;
  }
  if (near)
    for (size_t k = step.arg_object_ids.size(); k-- > 1;)
      if (step.arg_object_ids[k] >= 0) {
        t.near_parent = instance_of(step.arg_object_ids[k]);
        break;
      }
  // Preferred pose: where the goal scene has x relative to its target (supporter, else near parent).
  std::optional<Pose> preferred;
  const int anchor = t.supporter >= 0 ? t.supporter : t.near_parent;
  if (goal && goal->camera_from_table && anchor >= 0) {
    const int anchor_id = w.initial.objects[size_t(anchor)].object_id, x_id = step.arg_object_ids[0];
    const SceneObject *ga = nullptr, *gx = nullptr;
    for (const auto& o : goal->objects) {
      if (o.object_id == anchor_id) ga = &o;
      if (o.object_id == x_id) gx = &o;
    }
    if (ga && gx) preferred = w.world.object_pose(anchor) * ga->camera_from_object.inverse() * gx->camera_from_object;
  } else if (goal && goal->camera_from_table && on_table && !near) {
    // On the table: where the goal has it on the table, when it does (its demonstrated spot).
    for (const auto& o : goal->objects)
      if (o.object_id == step.arg_object_ids[0]) {
        const Pose table_from_object = goal->camera_from_table->inverse() * o.camera_from_object;
        if (table_from_object.translation().z() < 0.02) preferred = table_from_object;
      }
  }
  return plan_place(x, t, preferred);
}

MotionSegment ManipulationPlanner::plan_home() {
  Impl& w = *impl_;
  auto s = w.transit(w.robot.home, MotionSegment::Kind::Home);
  if (!s) fail(SRP_E_NO_SOLUTION, "motion planning: no path back to the home configuration");
  w.q = w.robot.home;
  return std::move(*s);
}

}  // namespace srp::motion
