// Scene drawing and two-stage settling (see scene_gen.hpp).
#include "sim/scene_gen.hpp"

#include "core/error.hpp"
#include "sim/contact_check.hpp"

#include <algorithm>
#include <cmath>

namespace srp::sim {

Eigen::Matrix3d random_rotation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t1 = 2 * M_PI * u2, t2 = 2 * M_PI * u3;
  Eigen::Quaterniond q(b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2));
  return q.normalized().toRotationMatrix();
}

namespace {

Eigen::Matrix3d yaw(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// The footprint of a model turned by `rotation`: centre of its xy extent (relative to the origin)
// and the radius of the circle around that centre that holds every vertex; plus its z range.
struct Footprint {
  Eigen::Vector2d centre{0, 0};
  double radius = 0, z_min = 0, z_max = 0;
};

Footprint footprint(const ObjectModel& m, const Eigen::Matrix3d& rotation) {
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  Footprint f;
  f.z_min = 1e9;
  f.z_max = -1e9;
  for (const auto& v : m.mesh.vertices) {
    const Eigen::Vector3d p = rotation * v.cast<double>();
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    f.z_min = std::min(f.z_min, p.z());
    f.z_max = std::max(f.z_max, p.z());
  }
  f.centre = (lo + hi) / 2;
  for (const auto& v : m.mesh.vertices)
    f.radius = std::max(f.radius, ((rotation * v.cast<double>()).head<2>() - f.centre).norm());
  return f;
}

// The half extents (x, y) of the area a supporter offers its children, in its own frame: the
// inside of a container's walls, or the middle of a convex supporter's top.
Eigen::Vector2d support_half_extents(const ObjectModel& m) {
  const Eigen::Vector3d size = m.bbox.sizes();
  if (m.support == Support::In) return (size.head<2>() / 2 - Eigen::Vector2d(0.015, 0.015)).cwiseMax(0.005);
  return size.head<2>() * 0.3;
}

struct Draft {
  const ObjectModel* model = nullptr;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Footprint fp;
  int parent = -1;  // intended supporter (index), -1 = the table
  bool upright = false;
};

struct Disc {
  Eigen::Vector2d centre;
  double radius;
};

bool clear_of(const std::vector<Disc>& discs, const Eigen::Vector2d& c, double r, double gap) {
  for (const auto& d : discs)
    if ((d.centre - c).norm() < d.radius + r + gap) return false;
  return true;
}

// Where a supporter's children come to rest, from the final contacts of their stage.
void record_relations(const SettleResult& settled, const std::vector<int>& body_to_object,
                      const std::vector<bool>& dynamic, std::vector<PlacedObject>& objects) {
  for (size_t b = 0; b < body_to_object.size(); ++b) {
    if (!dynamic[b]) continue;
    const RestingContact* best = nullptr;
    for (const auto& c : settled.contacts)
      if (c.upper == int(b) && (!best || c.up_weight > best->up_weight)) best = &c;
    PlacedObject& o = objects[size_t(body_to_object[b])];
    o.parent = best && best->lower >= 0 ? body_to_object[size_t(best->lower)] : -1;
    o.relation = "on";  // "in" is decided once the parent is known (generate_scene)
  }
}

// The largest container of the catalog (by footprint area), the tray of a tray scene.
int find_tray(const Catalog& catalog) {
  int tray_index = -1;
  double best = 0;
  for (int i = 0; i < int(catalog.objects.size()); ++i) {
    const ObjectModel& m = catalog.objects[size_t(i)];
    const double area = m.bbox.sizes().x() * m.bbox.sizes().y();
    if (m.support == Support::In && area > best) best = area, tray_index = i;
  }
  if (tray_index < 0) fail(SRP_E_INVALID_ARG, "a tray scene needs a catalog object with support \"in\"; the catalog has none");
  return tray_index;
}

// n distinct objects in random order, the tray (when tray_index >= 0) first.
std::vector<Draft> choose_objects(const Catalog& catalog, int tray_index, int n, Rng& rng) {
  const int available = int(catalog.objects.size());
  std::vector<int> pool;
  for (int i = 0; i < available; ++i)
    if (i != tray_index) pool.push_back(i);
  for (int i = int(pool.size()) - 1; i > 0; --i) std::swap(pool[size_t(i)], pool[size_t(rng.uniform_int(0, i))]);
  std::vector<Draft> drafts;
  if (tray_index >= 0) {
    drafts.emplace_back();
    drafts.back().model = &catalog.objects[size_t(tray_index)];
  }
  for (int i = 0; int(drafts.size()) < n; ++i) {
    drafts.emplace_back();
    drafts.back().model = &catalog.objects[size_t(pool[size_t(i)])];
  }
  return drafts;
}

// Intended supporters (Arbitrary and tray scenes only): some objects get a table-level supporter
// with room for their footprint, and their orientation. Returns which drafts support another.
std::vector<bool> choose_supporters(std::vector<Draft>& drafts, const SceneSpec& spec, bool upright_mode, Rng& rng) {
  std::vector<double> used_area(drafts.size(), 0);
  std::vector<bool> is_parent(drafts.size(), false);
  for (size_t i = 0; i < drafts.size(); ++i) {
    Draft& d = drafts[i];
    const bool tray_child = spec.tray_scene && i > 0;
    if (upright_mode || (i == 0 && spec.tray_scene)) continue;
    if (is_parent[i] || !(tray_child ? rng.chance(0.65) : rng.chance(spec.stack_probability))) continue;
    // Candidate supporters: table-level objects that hold things; in a tray scene, the tray.
    std::vector<size_t> candidates;
    for (size_t j = 0; j < drafts.size(); ++j) {
      if (j == i || drafts[j].parent >= 0 || drafts[j].model->support == Support::None) continue;
      if (spec.tray_scene && j != 0) continue;
      candidates.push_back(j);
    }
    if (candidates.empty()) continue;
    const size_t p = candidates[size_t(rng.uniform_int(0, int(candidates.size()) - 1))];
    const ObjectModel& parent = *drafts[p].model;
    const Eigen::Vector2d half = support_half_extents(parent);
    // Children of containers fall in any way; on a convex top they are mostly set down upright.
    const bool child_upright = parent.support == Support::On ? rng.chance(0.7) : rng.chance(0.4);
    const Eigen::Matrix3d rot = child_upright ? yaw(rng.uniform(0, 2 * M_PI)) : random_rotation(rng);
    const Footprint fp = footprint(*d.model, rot);
    const double capacity = 4 * half.x() * half.y();
    const double limit = parent.support == Support::In ? std::min(half.x(), half.y()) : 1.3 * std::min(half.x(), half.y()) + 0.03;
    if (fp.radius > limit || used_area[p] + M_PI * fp.radius * fp.radius > 0.9 * capacity) continue;
    used_area[p] += M_PI * fp.radius * fp.radius;
    d.parent = int(p);
    d.rotation = rot;
    d.fp = fp;
    d.upright = child_upright;
    is_parent[p] = true;
  }
  return is_parent;
}

// Table-level orientations: supporters stand (a bowl upside down holds nothing), others stand or
// start in a random orientation and fall into a resting pose.
void orient_table_level(std::vector<Draft>& drafts, const std::vector<bool>& is_parent, const SceneSpec& spec,
                        bool upright_mode, Rng& rng) {
  for (size_t i = 0; i < drafts.size(); ++i) {
    Draft& d = drafts[i];
    if (d.parent >= 0) continue;
    d.upright = upright_mode || is_parent[i] || (spec.tray_scene && i == 0) || rng.chance(spec.standing_probability);
    d.rotation = d.upright ? yaw(rng.uniform(0, 2 * M_PI)) : random_rotation(rng);
    d.fp = footprint(*d.model, d.rotation);
  }
}

// Stage 1's drop poses: table-level objects packed without overlap around the table centre (in a
// tray scene, the tray at the centre and the others from its edge outwards). False when one finds
// no room.
bool place_table_level(const std::vector<Draft>& drafts, const SceneSpec& spec, const PhysicsOptions& physics, Rng& rng,
                       std::vector<Pose>& drop) {
  std::vector<Disc> discs;
  for (size_t i = 0; i < drafts.size(); ++i) {
    const Draft& d = drafts[i];
    if (d.parent >= 0) continue;
    double radius = spec.spread;
    bool placed = false;
    for (int tries = 0; tries < 400 && !placed; ++tries) {
      if (tries > 0 && tries % 50 == 0) radius *= 1.2;
      Eigen::Vector2d c(0, 0);
      if (!(spec.tray_scene && i == 0)) {
        const double r = radius * std::sqrt(rng.uniform()), a = rng.uniform(0, 2 * M_PI);
        c = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
        if (spec.tray_scene) c += c.normalized() * (discs.empty() ? 0.0 : discs[0].radius * 0.75);
      }
      const double limit_x = physics.table_half_extents.x() - d.fp.radius - 0.02;
      const double limit_y = physics.table_half_extents.y() - d.fp.radius - 0.02;
      if (std::abs(c.x()) > limit_x || std::abs(c.y()) > limit_y) continue;
      if (!clear_of(discs, c, d.fp.radius, spec.gap)) continue;
      discs.push_back({c, d.fp.radius});
      drop[i].linear() = d.rotation;
      drop[i].translation() = Eigen::Vector3d(c.x() - d.fp.centre.x(), c.y() - d.fp.centre.y(),
                                              -d.fp.z_min + (d.upright ? 0.002 : 0.01));
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

// Stage 2's drop poses: each child above a free spot of its frozen supporter's support area.
// False when a supporter tipped over in stage 1 (it holds nothing) or a child finds no room;
// any_child says whether there is a stage 2.
bool place_children(const std::vector<Draft>& drafts, const std::vector<PlacedObject>& objects, const SceneSpec& spec,
                    Rng& rng, std::vector<Pose>& drop, bool& any_child) {
  std::vector<std::vector<Disc>> child_discs(drafts.size());
  for (size_t i = 0; i < drafts.size(); ++i) {
    const Draft& d = drafts[i];
    if (d.parent < 0) continue;
    const size_t p = size_t(d.parent);
    const Pose& parent_pose = objects[p].table_from_object;
    if ((parent_pose.linear().col(2)).z() < 0.95) return false;
    const Footprint pfp = footprint(*drafts[p].model, parent_pose.linear());
    const Eigen::Vector2d half = support_half_extents(*drafts[p].model);
    const Eigen::Vector2d room = (half - Eigen::Vector2d::Constant(drafts[p].model->support == Support::In ? d.fp.radius : 0.0)).cwiseMax(0.0);
    bool placed = false;
    for (int tries = 0; tries < 200 && !placed; ++tries) {
      const Eigen::Vector3d local(rng.uniform(-room.x(), room.x()), rng.uniform(-room.y(), room.y()), 0);
      const Eigen::Vector3d bc = drafts[p].model->bbox.center();
      const Eigen::Vector3d at = parent_pose * Eigen::Vector3d(bc.x() + local.x(), bc.y() + local.y(), 0);
      const Eigen::Vector2d c = at.head<2>();
      if (!clear_of(child_discs[p], c, d.fp.radius, spec.gap)) continue;
      child_discs[p].push_back({c, d.fp.radius});
      const double top = parent_pose.translation().z() + pfp.z_max;
      drop[i].linear() = d.rotation;
      drop[i].translation() = Eigen::Vector3d(c.x() - d.fp.centre.x(), c.y() - d.fp.centre.y(), top - d.fp.z_min + 0.005);
      placed = true;
    }
    if (!placed) return false;
    any_child = true;
  }
  return true;
}

// Settles one stage: the table-level objects (stage 1, all dynamic) or every object with the
// children dynamic over their frozen supporters (stage 2). Writes the dynamic objects' resting
// poses and relations; false when the bodies did not come to rest.
bool settle_stage(const std::vector<Draft>& drafts, const std::vector<Pose>& drop, bool children, bool upright_mode,
                  const PhysicsOptions& physics, std::vector<PlacedObject>& objects, GeneratedScene& scene) {
  std::vector<PhysicsBody> bodies;
  std::vector<int> body_to_object;
  std::vector<bool> dynamic;
  for (size_t i = 0; i < drafts.size(); ++i) {
    const bool child = drafts[i].parent >= 0;
    if (!children && child) continue;
    if (children)
      bodies.push_back({drafts[i].model, child ? drop[i] : objects[i].table_from_object, child, false});
    else
      bodies.push_back({drafts[i].model, drop[i], true, upright_mode});
    body_to_object.push_back(int(i));
    dynamic.push_back(!children || child);
  }
  SettleResult settled = settle(bodies, physics);
  scene.physics_steps += settled.steps;
  for (size_t b = 0; b < bodies.size(); ++b)
    if (dynamic[b]) objects[size_t(body_to_object[b])].table_from_object = settled.table_from_object[b];
  record_relations(settled, body_to_object, dynamic, objects);
  return settled.at_rest;
}

// Acceptance: every object on the table, no interpenetration beyond spec.max_penetration,
// everything supported. Sets the scene's penetration on success.
bool accept(const std::vector<Draft>& drafts, const std::vector<PlacedObject>& objects, const SceneSpec& spec,
            const PhysicsOptions& physics, ContactChecker& checker, double& max_penetration) {
  std::vector<const ObjectModel*> models;
  std::vector<Pose> poses;
  bool ok = true;
  for (size_t i = 0; i < drafts.size(); ++i) {
    models.push_back(drafts[i].model);
    poses.push_back(objects[i].table_from_object);
    const Eigen::Vector3d t = poses.back().translation();
    if (std::abs(t.x()) > physics.table_half_extents.x() - 0.01 || std::abs(t.y()) > physics.table_half_extents.y() - 0.01)
      ok = false;
  }
  if (!ok) return false;
  const PenetrationReport pen = checker.max_penetration(models, poses);
  if (pen.max_depth > spec.max_penetration) return false;
  const std::vector<bool> supported = checker.supported(models, poses, spec.support_tolerance);
  if (std::find(supported.begin(), supported.end(), false) != supported.end()) return false;
  max_penetration = pen.max_depth;
  return true;
}

}  // namespace

GeneratedScene generate_scene(const Catalog& catalog, const SceneSpec& spec, Rng& rng,
                              const PhysicsOptions& physics) {
  const int n = spec.object_count;
  const int available = int(catalog.objects.size());
  if (n < 1) fail(SRP_E_INVALID_ARG, "scene object count must be at least 1 (got " + std::to_string(n) + ")");
  if (n > available)
    fail(SRP_E_INVALID_ARG, "the catalog has " + std::to_string(available) + " objects, too few for a scene of " +
                                std::to_string(n) + " distinct objects");
  const int tray_index = spec.tray_scene ? find_tray(catalog) : -1;
  const bool upright_mode = spec.mode == PoseMode::Upright;
  ContactChecker checker;

  for (int attempt = 1; attempt <= spec.max_attempts; ++attempt) {
    std::vector<Draft> drafts = choose_objects(catalog, tray_index, n, rng);
    const std::vector<bool> is_parent = choose_supporters(drafts, spec, upright_mode, rng);
    orient_table_level(drafts, is_parent, spec, upright_mode, rng);
    std::vector<Pose> drop(drafts.size(), Pose::Identity());
    if (!place_table_level(drafts, spec, physics, rng, drop)) continue;

    std::vector<PlacedObject> objects(drafts.size());
    for (size_t i = 0; i < drafts.size(); ++i) objects[i].object_id = drafts[i].model->id;
    GeneratedScene scene;
    bool ok = settle_stage(drafts, drop, false, upright_mode, physics, objects, scene);
    bool any_child = false;
    if (ok) ok = place_children(drafts, objects, spec, rng, drop, any_child);
    if (ok && any_child) ok = settle_stage(drafts, drop, true, upright_mode, physics, objects, scene);
    if (!ok) continue;
    double max_penetration = 0;
    if (!accept(drafts, objects, spec, physics, checker, max_penetration)) continue;
    for (auto& o : objects)
      o.relation = o.parent >= 0 && catalog.find(objects[size_t(o.parent)].object_id)->support == Support::In ? "in" : "on";
    scene.objects = std::move(objects);
    scene.attempts = attempt;
    scene.max_penetration = max_penetration;
    return scene;
  }
  fail(SRP_E_NO_SOLUTION, "no physically valid scene of " + std::to_string(n) + " objects after " +
                              std::to_string(spec.max_attempts) + " attempts");
}

}  // namespace srp::sim
