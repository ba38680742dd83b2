// The generated tray-task suite (see task_suite.hpp).
#include "execute/task_suite.hpp"

#include "execute/task_verdict.hpp"

#include "core/error.hpp"
#include "motion/manipulation.hpp"
#include "motion/workspace.hpp"
#include "scene/scene_graph.hpp"
#include "sim/contact_check.hpp"
#include "sim/physics.hpp"
#include "sim/scatter.hpp"

#include <algorithm>
#include <cmath>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>
#include <optional>

namespace srp::execute {

namespace {

enum Id { kTray = 1, kPlate = 2, kBowl = 3, kMug = 4, kCup = 5, kCan = 6, kBox = 7 };
constexpr double kPi = 3.14159265358979323846;

// One object of an arrangement and what it rests on: parent = index of another slot, -1 = table.
// Slot 0 is always the tray; parents come before their children.
struct Slot {
  int id = 0;
  int parent = -1;
};
using Layout = std::vector<Slot>;

// Where the tray stands (as in the built-in tasks) and its inner half extents (walls and corner
// rounding taken off).
const Eigen::Vector2d kTrayCentre(0.0, 0.05);
const Eigen::Vector2d kTrayInner(0.188, 0.138);

struct Draw {
  const Catalog& catalog;
  const motion::RobotModel& robot;
  sim::Rng& rng;
  const std::function<bool(const Eigen::Vector2d&, double)>& allowed;

  const ObjectModel& model(int id) const { return *catalog.find(id); }
  int pick(const std::vector<int>& from) { return from[size_t(rng.uniform_int(0, int(from.size()) - 1))]; }
  std::vector<int> shuffled(std::vector<int> v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[size_t(rng.uniform_int(0, int(i) - 1))]);
    return v;
  }
};

int slot_of(const Layout& l, int id) {
  for (size_t i = 0; i < l.size(); ++i)
    if (l[i].id == id) return int(i);
  return -1;
}

// Which children each supporter may carry (catalog support decides on/in; the sizes decide which).
bool can_carry(int parent, int child) {
  switch (parent) {
    case kTray: return child != kTray;
    case kPlate: return child == kBowl || child == kMug || child == kCup || child == kCan || child == kBox;
    case kBowl: return child == kCup || child == kCan || child == kPlate;
    case kBox: return child == kMug || child == kCup || child == kCan;
    default: return false;
  }
}

// ---- goals ----------------------------------------------------------------------------------

// `base` in the tray with one of `tops` on it; of the other small objects, maybe one more in the
// tray and maybe one on the table.
void stack_in_tray(Layout& l, Draw& d, int base, const std::vector<int>& tops) {
  l.push_back({base, 0});
  const int top = d.pick(tops);
  l.push_back({top, int(l.size()) - 1});
  std::vector<int> rest;
  for (int id : {kMug, kCup, kCan})
    if (id != top) rest.push_back(id);
  rest = d.shuffled(rest);
  if (d.rng.chance(0.5)) l.push_back({rest[0], 0});
  if (d.rng.chance(0.5)) l.push_back({rest[1], -1});
}

Layout goal_layout(int family, Draw& d) {
  Layout l{{kTray, -1}};
  auto add = [&](int id, int parent) { l.push_back({id, parent}); };
  std::vector<int> rest;
  switch (family) {
    case 0: {  // pack
      const int k = d.rng.uniform_int(2, 3);
      std::vector<int> pool = d.shuffled({kBowl, kMug, kCup, kCan, kBox, kPlate});
      for (int id : pool) {
        if (int(l.size()) - 1 == k) break;
        if (id == kPlate && k > 2) continue;  // the plate and two more do not fit
        add(id, 0);
      }
      for (int id : pool)
        if (slot_of(l, id) < 0 && id != kPlate) rest.push_back(id);
      if (d.rng.chance(0.5)) add(d.pick(rest), -1);
      break;
    }
    case 1:  // plate-stack
      stack_in_tray(l, d, kPlate, {kBowl, kMug, kCup, kCan});
      break;
    case 2: {  // bowl-fill
      add(kBowl, d.rng.chance(0.7) ? 0 : -1);
      const int inside = d.pick({kCup, kCan});
      add(inside, 1);
      rest = d.shuffled({inside == kCup ? kCan : kCup, kMug, kBox});
      if (d.rng.chance(0.5)) add(rest[0], l[1].parent == 0 ? -1 : 0);
      if (d.rng.chance(0.4)) add(rest[1], -1);
      break;
    }
    case 3:  // box-stack
      stack_in_tray(l, d, kBox, {kMug, kCup, kCan});
      break;
    case 4: {  // unpack
      std::vector<int> pool = d.shuffled({kBowl, kMug, kCup, kCan, kBox});
      const int on_table = d.rng.uniform_int(2, 3);
      if (d.rng.chance(0.5)) add(pool[size_t(on_table)], 0);
      for (int i = 0; i < on_table; ++i) add(pool[size_t(i)], -1);
      break;
    }
    default: {  // table-set
      add(kPlate, -1);
      const int top = d.pick({kBowl, kMug, kCup, kCan});
      add(top, 1);
      for (int id : {kMug, kCup, kCan, kBox})
        if (id != top) rest.push_back(id);
      rest = d.shuffled(rest);
      if (d.rng.chance(0.6)) add(rest[0], 0);
      if (d.rng.chance(0.5)) add(rest[1], -1);
      break;
    }
  }
  return l;
}

// ---- starts ---------------------------------------------------------------------------------

// The same objects, the tray where the goal has it; which rest where depends on the family.
// nullopt when the goal's objects cannot make the family's start (no stack the goal lacks).
std::optional<Layout> start_layout(int family, const Layout& goal, Draw& d) {
  std::vector<int> objects;
  for (size_t i = 1; i < goal.size(); ++i) objects.push_back(goal[i].id);
  objects = d.shuffled(objects);
  Layout l{{kTray, -1}};
  auto in_goal_tray = [&](int id) {
    const int s = slot_of(goal, id);
    return s >= 0 && goal[size_t(s)].parent == 0;
  };
  std::vector<int> placed;
  auto put = [&](int id, int parent) {
    l.push_back({id, parent});
    placed.push_back(id);
  };
  if (family == 1) {  // in-tray: one or two objects already in the tray
    const int k = d.rng.uniform_int(1, std::min(2, int(objects.size())));
    for (int id : objects)
      if (int(placed.size()) < k && !(id == kPlate && k > 1)) put(id, 0);
  } else if (family == 2) {  // stacked: a stack the goal does not have
    std::vector<std::pair<int, int>> stacks;  // (supporter, child)
    for (int s : objects)
      for (int c : objects) {
        if (s == c || !can_carry(s, c)) continue;
        const int gs = slot_of(goal, c);
        if (goal[size_t(gs)].parent >= 0 && goal[size_t(goal[size_t(gs)].parent)].id == s) continue;
        stacks.push_back({s, c});
      }
    if (stacks.empty()) return std::nullopt;
    const auto [s, c] = stacks[size_t(d.rng.uniform_int(0, int(stacks.size()) - 1))];
    put(s, -1);
    put(c, int(l.size()) - 1);
  } else if (family == 3) {  // tray-full: what the goal does not want in the tray, in it
    for (int id : objects)
      if (!in_goal_tray(id) && id != kPlate && placed.size() < 3) put(id, 0);
    if (placed.empty())
      for (int id : {kBox, kBowl, kMug, kCan, kCup})
        if (placed.size() < 2 && std::find(objects.begin(), objects.end(), id) != objects.end()) put(id, 0);
  }
  for (int id : objects)
    if (std::find(placed.begin(), placed.end(), id) == placed.end()) l.push_back({id, -1});
  return l;
}

// ---- placing, settling, checking ------------------------------------------------------------

Pose upright(double x, double y, double z, double yaw) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// The object's box centre at (x, y) (upright, turned by yaw), its bottom at z.
Pose centred(const ObjectModel& m, const Eigen::Vector2d& xy, double yaw, double z) {
  Pose p = upright(0, 0, 0, yaw);
  const Eigen::Vector3d c = p.linear() * m.bbox.center();
  p.translation() = Eigen::Vector3d(xy.x() - c.x(), xy.y() - c.y(), z - m.bbox.min().z());
  return p;
}

// Lowered onto the parent: the lowest height (to 0.5 mm) where it does not touch the parent.
std::optional<Pose> lowered(sim::ContactChecker& contact, const ObjectModel& m, Pose p, const ObjectModel& parent,
                            const Pose& parent_pose) {
  double top = -1e9;
  for (const auto& v : parent.mesh_at_lod(1).vertices) top = std::max(top, (parent_pose * v.cast<double>()).z());
  const double base = p.translation().z();  // bottom at the table
  double hi = top + 0.002 + base, lo = base;
  auto at = [&](double z) {
    Pose q = p;
    q.translation().z() = z;
    return q;
  };
  if (contact.distance(m, at(hi), parent, parent_pose) <= 0) return std::nullopt;
  if (contact.distance(m, at(lo), parent, parent_pose) > 0) return std::nullopt;  // misses the parent
  while (hi - lo > 0.0005) {
    const double mid = 0.5 * (lo + hi);
    (contact.distance(m, at(mid), parent, parent_pose) <= 0 ? lo : hi) = mid;
  }
  return at(hi + 0.001);
}

// Horizontal positions for a layout: table-level objects scattered (keeping clear of the tray),
// children on or in their parents. nullopt when something does not fit.
std::optional<std::vector<sim::PlacedObject>> place_layout(const Layout& l, Draw& d, const Pose& tray_pose) {
  std::vector<sim::PlacedObject> out(l.size());
  out[0].object_id = kTray;
  out[0].table_from_object = tray_pose;
  std::vector<int> table_ids;
  for (size_t i = 1; i < l.size(); ++i)
    if (l[i].parent < 0) table_ids.push_back(l[i].id);
  std::vector<sim::PlacedObject> scattered;
  try {
    scattered = sim::scatter_upright(d.catalog, table_ids, start_region(), d.rng, 0.02, {out[0]}, d.allowed);
  } catch (const Error&) {
    return std::nullopt;
  }
  sim::ContactChecker contact;
  std::vector<std::pair<Eigen::Vector2d, double>> in_tray;  // centre, radius
  for (size_t i = 1; i < l.size(); ++i) {
    const ObjectModel& m = d.model(l[i].id);
    out[i].object_id = l[i].id;
    if (l[i].parent < 0) {
      for (const auto& s : scattered)
        if (s.object_id == l[i].id) out[i].table_from_object = s.table_from_object;
      continue;
    }
    const int parent = l[i].parent;
    out[i].parent = parent;
    out[i].relation = d.model(l[size_t(parent)].id).support == Support::In ? "in" : "on";
    const ObjectModel& pm = d.model(l[size_t(parent)].id);
    const Pose& pp = out[size_t(parent)].table_from_object;
    const Eigen::Vector2d pc = (pp * pm.bbox.center()).head<2>();
    const double r = sim::upright_footprint_radius(m);
    Eigen::Vector2d xy = pc;
    if (l[size_t(parent)].id == kTray) {
      const Eigen::Vector2d room = kTrayInner - Eigen::Vector2d(r + 0.008, r + 0.008);
      if (room.x() < 0 || room.y() < 0) return std::nullopt;
      bool found = false;
      for (int attempt = 0; attempt < 200 && !found; ++attempt) {
        xy = pc + Eigen::Vector2d(d.rng.uniform(-room.x(), room.x()), d.rng.uniform(-room.y(), room.y()));
        found = true;
        for (const auto& [c, cr] : in_tray) found = found && (xy - c).norm() >= r + cr + 0.012;
      }
      if (!found) return std::nullopt;
      in_tray.emplace_back(xy, r);
    } else {
      xy += Eigen::Vector2d(d.rng.uniform(-0.004, 0.004), d.rng.uniform(-0.004, 0.004));
    }
    const auto p = lowered(contact, m, centred(m, xy, d.rng.uniform(-kPi, kPi), 0.0), pm, pp);
    if (!p) return std::nullopt;
    out[i].table_from_object = *p;
  }
  return out;
}

sim::PhysicsOptions physics_options() {
  sim::PhysicsOptions o;
  o.polyhedral_contacts = true;  // as the simulated robot settles what it releases
  return o;
}

int depth_of(const Layout& l, size_t i) {
  int depth = 0;
  for (int p = l[i].parent; p >= 0; p = l[size_t(p)].parent) ++depth;
  return depth;
}

// Settles the arrangement level by level (lower levels frozen); false when anything moved away
// from where it was put (more than 1.5 cm, or tilted more than 8 degrees) or interpenetrates.
bool settle_layout(const Layout& l, std::vector<sim::PlacedObject>& objects, const Catalog& catalog, bool freeze_tray) {
  int max_depth = 0;
  for (size_t i = 0; i < l.size(); ++i) max_depth = std::max(max_depth, depth_of(l, i));
  for (int level = 0; level <= max_depth; ++level) {
    std::vector<sim::PhysicsBody> bodies;
    std::vector<size_t> index;
    for (size_t i = 0; i < l.size(); ++i) {
      const int depth = depth_of(l, i);
      if (depth > level) continue;
      const bool dynamic = depth == level && !(i == 0 && freeze_tray);
      bodies.push_back({catalog.find(l[i].id), objects[i].table_from_object, dynamic, false});
      index.push_back(i);
    }
    const sim::SettleResult r = sim::settle(bodies, physics_options());
    if (!r.at_rest) return false;
    for (size_t k = 0; k < index.size(); ++k) {
      const Pose& before = objects[index[k]].table_from_object;
      const Pose& after = r.table_from_object[k];
      if ((after.translation() - before.translation()).head<2>().norm() > 0.015) return false;
      if (after.linear().col(2).dot(Eigen::Vector3d::UnitZ()) < std::cos(8 * kPi / 180)) return false;
      objects[index[k]].table_from_object = after;
    }
  }
  std::vector<const ObjectModel*> models;
  std::vector<Pose> poses;
  for (const auto& o : objects) models.push_back(catalog.find(o.object_id)), poses.push_back(o.table_from_object);
  sim::ContactChecker contact;
  // The verdict's tolerance: a moving body is a reduced hull (sim/physics.hpp), which can sink a
  // millimetre or two into a curved neighbour.
  const double tolerance = VerdictOptions{}.max_penetration;
  return contact.max_penetration(models, poses).max_depth <= tolerance;
}

Scene table_scene(const std::vector<sim::PlacedObject>& objects) {
  Scene s;
  s.camera_from_table = Pose::Identity();
  for (const auto& o : objects) s.objects.push_back({o.object_id, o.table_from_object, 1.0});
  return s;
}

// The scene graph reads exactly the layout's support relations.
bool graph_matches(const Layout& l, const std::vector<sim::PlacedObject>& objects, const Catalog& catalog) {
  const scene::SceneGraph g = scene::build_scene_graph(catalog, table_scene(objects));
  for (size_t i = 0; i < l.size(); ++i) {
    const int want = l[i].parent < 0 ? 0 : g.node_of_instance(l[i].parent);
    if (g.supporter_of(g.node_of_instance(int(i))) != want) return false;
  }
  return true;
}

// True when the planner finds a pick (a grasp with collision-free IK, approach, lift and a
// transit from home) for every listed instance of the scene, each from the same start.
bool all_pickable(const motion::RobotModel& robot, const Catalog& catalog, const std::vector<sim::PlacedObject>& objects,
                  const std::vector<int>& instances) {
  motion::ManipulationPlanner planner(robot, catalog, table_scene(objects), motion::ManipulationOptions{});
  const motion::ManipulationPlanner::State home = planner.state();
  for (int i : instances) {
    try {
      planner.plan_pick(i);
    } catch (const Error& e) {
      if (e.code() != SRP_E_NO_SOLUTION) throw;
      return false;
    }
    planner.restore(home);
  }
  return true;
}

// A task is reachable when every object the robot may have to move can be picked where it stands:
// each raised object that carries nothing, in the arrangement as it is, and each table-level
// object other than the tray once what rests on it is gone (a box with a cup on it, say), since
// the plan clears it first. A random table spot can be within the arm's reach and still leave no
// grasp of a long object at its drawn yaw.
bool pickable(const motion::RobotModel& robot, const Catalog& catalog, const Layout& l,
              const std::vector<sim::PlacedObject>& objects) {
  const scene::SceneGraph g = scene::build_scene_graph(catalog, table_scene(objects));
  std::vector<int> raised;
  for (size_t i = 0; i < objects.size(); ++i)
    if (g.nodes[size_t(g.node_of_instance(int(i)))].clear && l[i].parent >= 0) raised.push_back(int(i));
  if (!all_pickable(robot, catalog, objects, raised)) return false;
  std::vector<sim::PlacedObject> table_level;
  std::vector<int> movable;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (l[i].parent >= 0) continue;
    if (objects[i].object_id != kTray) movable.push_back(int(table_level.size()));
    table_level.push_back(objects[i]);
  }
  return all_pickable(robot, catalog, table_level, movable);
}

std::optional<std::vector<sim::PlacedObject>> arrange(const Layout& l, Draw& d, const Pose& tray_pose, bool freeze_tray) {
  auto objects = place_layout(l, d, tray_pose);
  if (!objects) return std::nullopt;
  if (!settle_layout(l, *objects, d.catalog, freeze_tray)) return std::nullopt;
  if (!graph_matches(l, *objects, d.catalog)) return std::nullopt;
  // As the end of a task would be judged: every object at rest where it is, nothing penetrating.
  const Scene scene = table_scene(*objects);
  if (!judge_task(d.catalog, scene, scene).success) return std::nullopt;
  if (!pickable(d.robot, d.catalog, l, *objects)) return std::nullopt;
  return objects;
}

struct Context {
  const Catalog& catalog;
  const motion::RobotModel& robot;
  const std::function<bool(const Eigen::Vector2d&, double)>& allowed;
};
// Task t of the suite: draws until an arrangement pair passes every check (nullopt after max_draws).
std::optional<TrayTask> draw_task(int t, const TaskSuiteOptions& options, const Context& c) {
  const auto& goals = goal_family_names();
  const auto& starts = start_family_names();
  const int gf = t % int(goals.size()), sf = (t / int(goals.size())) % int(starts.size());
  sim::Rng rng(sim::Rng::derive(options.seed, uint64_t(t)));
  Draw d{c.catalog, c.robot, rng, c.allowed};
  for (int draw = 0; draw < options.max_draws; ++draw) {
    const Pose tray_pose = centred(*c.catalog.find(kTray), kTrayCentre + Eigen::Vector2d(rng.uniform(-0.03, 0.03), 0.0),
                                   rng.chance(0.5) ? 0.0 : kPi, 0.0);
    const Layout gl = goal_layout(gf, d);
    if (sf == 2 && !start_layout(sf, gl, d)) continue;  // cheap: no stack possible, draw again
    const auto goal = arrange(gl, d, tray_pose, false);
    if (!goal) continue;
    const auto sl = start_layout(sf, gl, d);
    if (!sl) continue;
    const auto start = arrange(*sl, d, (*goal)[0].table_from_object, true);
    if (!start) continue;
    // The start must not already satisfy the goal.
    const auto want = relation_summary(c.catalog, table_scene(*goal)), have = relation_summary(c.catalog, table_scene(*start));
    bool differs = false;
    for (const auto& r : want) differs = differs || std::find(have.begin(), have.end(), r) == have.end();
    if (!differs) continue;
    TrayTask task;
    task.name = goals[size_t(gf)] + "/" + starts[size_t(sf)] + "-" + std::to_string(t + 1);
    task.goal_family = goals[size_t(gf)];
    task.start_family = starts[size_t(sf)];
    task.goal = *goal;
    task.start = *start;
    return task;
  }
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& goal_family_names() {
  static const std::vector<std::string> names{"pack", "plate-stack", "bowl-fill", "box-stack", "unpack", "table-set"};
  return names;
}

const std::vector<std::string>& start_family_names() {
  static const std::vector<std::string> names{"scattered", "in-tray", "stacked", "tray-full"};
  return names;
}

std::vector<TrayTask> generate_tray_tasks(const Catalog& catalog, const motion::RobotModel& robot,
                                          const TaskSuiteOptions& options) {
  if (options.count < 1) fail(SRP_E_INVALID_ARG, "task suite: count must be >= 1 (got " + std::to_string(options.count) + ")");
  for (int id = kTray; id <= kBox; ++id)
    if (!catalog.find(id)) fail(SRP_E_NO_SOLUTION, "task suite: the catalog lacks tableware id " + std::to_string(id) + " (use make_tableware)");
  const motion::TableReach reach(robot, robot.table_from_base, start_region());
  const Camera camera = SimOptions{}.camera;
  const Pose camera_from_table = head_camera_from_table(robot, robot.table_from_base);
  const std::function<bool(const Eigen::Vector2d&, double)> allowed = [&](const Eigen::Vector2d& xy, double radius) {
    if (!in_view(camera, camera_from_table, xy, 0.5 * radius, 0.12, 4)) return false;
    if (reach.reachable(xy)) return true;
    for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)})
      if (radius > 0.06 && reach.reachable(xy + 0.8 * radius * dir)) return true;
    return false;
  };
  // Task t draws from its own stream, so tasks are drawn in parallel and kept in order; the first
  // error (in task order) is thrown after every worker has stopped.
  const Context context{catalog, robot, allowed};
  std::vector<std::optional<TrayTask>> drawn(size_t(options.count));
  std::vector<std::exception_ptr> errors(size_t(options.count));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int t; (t = next++) < options.count;) try {
        drawn[size_t(t)] = draw_task(t, options, context);
      } catch (...) {
        errors[size_t(t)] = std::current_exception();
      }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::min(std::max(1, options.threads), options.count); ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<TrayTask> tasks;
  for (auto& t : drawn)
    if (t) tasks.push_back(std::move(*t));
  return tasks;
}

}  // namespace srp::execute
