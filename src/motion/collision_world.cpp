#include "motion/collision_world.hpp"

#include "core/error.hpp"
#include "model/mesh_bvh.hpp"
#include "motion/kinematics.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <limits>
#include <map>

namespace srp::motion {

namespace {

using Object = fcl::CollisionObjectd;

std::shared_ptr<fcl::CollisionGeometryd> padded_geometry(const CollisionShape& s, double pad) {
  switch (s.type) {
    case CollisionShape::Type::Box:
      return std::make_shared<fcl::Boxd>(s.size.x() + 2 * pad, s.size.y() + 2 * pad, s.size.z() + 2 * pad);
    case CollisionShape::Type::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x() + pad, s.size.z() + 2 * pad);
    case CollisionShape::Type::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x() + pad);
    case CollisionShape::Type::Mesh: {
      // Meshes are scaled per axis; padding is not applied to them (no offset surface for meshes).
      Mesh mesh = load_mesh(s.mesh_path, 1.0);
      for (auto& v : mesh.vertices) v = v.cwiseProduct(s.size.cast<float>());
      return build_mesh_bvh(mesh);
    }
  }
  return nullptr;
}

bool collide(const Object& a, const Object& b) {
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::CollisionRequestd request;  // one contact, no contact details
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

}  // namespace

struct CollisionWorld::Impl {
  const RobotModel& robot;
  Pose table_from_base = Pose::Identity();
  struct LinkShape {
    int link;
    Pose link_from_shape;
    std::unique_ptr<Object> object;
  };
  std::vector<LinkShape> shapes;
  std::vector<std::pair<int, int>> self_pairs;  // shape indices to check against each other
  std::vector<char> is_gripper_link;            // per link
  std::unique_ptr<Object> table;
  struct SceneObject {
    const ObjectModel* model;
    Pose pose;
    std::unique_ptr<Object> object;
  };
  std::vector<SceneObject> objects;
  std::map<std::pair<const ObjectModel*, int>, std::shared_ptr<MeshBvh>> bvh_cache;
  int held = -1;
  Pose tcp_from_held = Pose::Identity();
  std::vector<int> touch;
  std::vector<Pose> link_pose_scratch;

  explicit Impl(const RobotModel& r) : robot(r) {}

  std::shared_ptr<MeshBvh> bvh(const ObjectModel& m, int lod) {
    auto& slot = bvh_cache[{&m, lod}];
    if (!slot) slot = build_mesh_bvh(m.mesh_at_lod(lod));
    return slot;
  }
  bool touch_allowed(int index) const { return std::find(touch.begin(), touch.end(), index) != touch.end(); }
  static void place(Object& o, const Pose& p) {
    o.setTransform(to_fcl(p));
    o.computeAABB();
  }
  std::string object_name(int index) const {
    return index == kTable ? "table" : objects[size_t(index)].model->name + "#" + std::to_string(index);
  }
};

CollisionWorld::CollisionWorld(const RobotModel& robot, double padding) : impl_(std::make_unique<Impl>(robot)) {
  Impl& w = *impl_;
  for (size_t l = 0; l < robot.links.size(); ++l)
    for (const CollisionShape& s : robot.links[l].shapes)
      w.shapes.push_back({int(l), s.link_from_shape, std::make_unique<Object>(padded_geometry(s, padding))});
  for (size_t a = 0; a < w.shapes.size(); ++a)
    for (size_t b = a + 1; b < w.shapes.size(); ++b) {
      const int la = w.shapes[a].link, lb = w.shapes[b].link;
      if (la != lb && !robot.pair_disabled(la, lb)) w.self_pairs.emplace_back(int(a), int(b));
    }
  w.is_gripper_link.assign(robot.links.size(), 0);
  for (int l : robot.gripper_links()) w.is_gripper_link[size_t(l)] = 1;
  set_base_pose(robot.table_from_base);
}

CollisionWorld::~CollisionWorld() = default;

const RobotModel& CollisionWorld::robot() const { return impl_->robot; }
void CollisionWorld::set_base_pose(const Pose& table_from_base) { impl_->table_from_base = table_from_base; }
const Pose& CollisionWorld::base_pose() const { return impl_->table_from_base; }

void CollisionWorld::set_table(double size_x, double size_y, double thickness, const Eigen::Vector2d& centre) {
  if (!(size_x > 0 && size_y > 0 && thickness > 0)) fail(SRP_E_INVALID_ARG, "table: sizes must be > 0");
  impl_->table = std::make_unique<Object>(std::make_shared<fcl::Boxd>(size_x, size_y, thickness));
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(centre.x(), centre.y(), -thickness / 2);
  Impl::place(*impl_->table, p);
}

int CollisionWorld::add_object(const ObjectModel& model, const Pose& table_from_object, int lod) {
  Impl::SceneObject o{&model, table_from_object, std::make_unique<Object>(impl_->bvh(model, lod))};
  Impl::place(*o.object, table_from_object);
  impl_->objects.push_back(std::move(o));
  return int(impl_->objects.size()) - 1;
}

int CollisionWorld::object_count() const { return int(impl_->objects.size()); }
const ObjectModel& CollisionWorld::object_model(int index) const { return *impl_->objects.at(size_t(index)).model; }
const Pose& CollisionWorld::object_pose(int index) const { return impl_->objects.at(size_t(index)).pose; }

void CollisionWorld::set_object_pose(int index, const Pose& table_from_object) {
  auto& o = impl_->objects.at(size_t(index));
  o.pose = table_from_object;
  Impl::place(*o.object, table_from_object);
}

void CollisionWorld::attach(int index, const Pose& tcp_from_object) {
  impl_->objects.at(size_t(index));  // range check
  impl_->held = index;
  impl_->tcp_from_held = tcp_from_object;
}

void CollisionWorld::detach() { impl_->held = -1; }
int CollisionWorld::attached() const { return impl_->held; }

Pose CollisionWorld::carried_pose(const Eigen::VectorXd& q) const {
  return impl_->table_from_base * tcp_pose(impl_->robot, q) * impl_->tcp_from_held;
}

void CollisionWorld::set_allowed_touch(std::vector<int> indices) { impl_->touch = std::move(indices); }

bool CollisionWorld::in_collision(const Eigen::VectorXd& q, double opening, Contact* contact) {
  Impl& w = *impl_;
  auto report = [&](const std::string& a, const std::string& b) {
    if (contact) *contact = {a, b};
    return true;
  };
  link_poses(w.robot, q, opening, w.link_pose_scratch);
  for (auto& s : w.shapes) Impl::place(*s.object, w.table_from_base * w.link_pose_scratch[size_t(s.link)] * s.link_from_shape);
  const auto link_name = [&](const Impl::LinkShape& s) { return w.robot.links[size_t(s.link)].name; };

  for (const auto& [a, b] : w.self_pairs)
    if (collide(*w.shapes[size_t(a)].object, *w.shapes[size_t(b)].object))
      return report(link_name(w.shapes[size_t(a)]), link_name(w.shapes[size_t(b)]));

  for (const auto& s : w.shapes) {
    const bool gripper = w.is_gripper_link[size_t(s.link)] != 0;
    if (w.table && !(gripper && w.touch_allowed(kTable)) && collide(*s.object, *w.table)) return report(link_name(s), "table");
    for (size_t k = 0; k < w.objects.size(); ++k) {
      if (int(k) == w.held || (gripper && w.touch_allowed(int(k)))) continue;
      if (collide(*s.object, *w.objects[k].object)) return report(link_name(s), w.object_name(int(k)));
    }
  }
  if (w.held >= 0) {
    Impl::SceneObject& h = w.objects[size_t(w.held)];
    const Pose carried = w.table_from_base * w.link_pose_scratch[size_t(w.robot.end_effector_link)] * w.robot.ee_from_tcp * w.tcp_from_held;
    Impl::place(*h.object, carried);
    // -2: the table, >= 0: an object, else a link shape as -(3 + shape index); INT_MIN: nothing
    int hit = std::numeric_limits<int>::min();
    if (w.table && !w.touch_allowed(kTable) && collide(*h.object, *w.table)) hit = -2;
    for (size_t k = 0; hit == std::numeric_limits<int>::min() && k < w.objects.size(); ++k)
      if (int(k) != w.held && !w.touch_allowed(int(k)) && collide(*h.object, *w.objects[k].object)) hit = int(k);
    for (size_t s = 0; hit == std::numeric_limits<int>::min() && s < w.shapes.size(); ++s)
      if (!w.is_gripper_link[size_t(w.shapes[s].link)] && collide(*h.object, *w.shapes[s].object)) hit = -3 - int(s);
    Impl::place(*h.object, h.pose);  // the stored pose stays the last placed one until set_object_pose
    if (hit != std::numeric_limits<int>::min())
      return report("held:" + h.model->name,
                    hit == -2 ? "table" : hit >= 0 ? w.object_name(hit) : link_name(w.shapes[size_t(-3 - hit)]));
  }
  return false;
}

bool CollisionWorld::object_in_collision(const ObjectModel& model, const Pose& table_from_object, const std::vector<int>& ignore,
                                         int lod) {
  Impl& w = *impl_;
  Object probe(w.bvh(model, lod));
  Impl::place(probe, table_from_object);
  auto ignored = [&](int k) { return std::find(ignore.begin(), ignore.end(), k) != ignore.end(); };
  if (w.table && !ignored(kTable) && collide(probe, *w.table)) return true;
  for (size_t k = 0; k < w.objects.size(); ++k)
    if (int(k) != w.held && !ignored(int(k)) && collide(probe, *w.objects[k].object)) return true;
  return false;
}

bool CollisionWorld::object_hits(const ObjectModel& model, const Pose& table_from_object, int other, int lod) {
  Impl& w = *impl_;
  Object probe(w.bvh(model, lod));
  Impl::place(probe, table_from_object);
  if (other == kTable) return w.table && collide(probe, *w.table);
  return collide(probe, *w.objects.at(size_t(other)).object);
}

}  // namespace srp::motion
