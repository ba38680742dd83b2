#include "execute/sim_robot.hpp"

#include "core/error.hpp"
#include "motion/collision_world.hpp"
#include "motion/kinematics.hpp"
#include "motion/path_planner.hpp"
#include "render/cpu_rasterizer.hpp"
#include "sim/table_mesh.hpp"
#include "sim/contact_check.hpp"
#include "sim/physics.hpp"
#include "sim/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srp::execute {

Pose head_camera_from_table(const motion::RobotModel& robot, const Pose& table_from_base) {
  if (robot.camera_link < 0) fail(SRP_E_NOT_FOUND, "robot '" + robot.name + "': no head camera in its config");
  std::vector<Pose> links;
  motion::link_poses(robot, robot.home, robot.max_opening, links);
  return (table_from_base * links[size_t(robot.camera_link)]).inverse();
}

namespace {

// The surface area of `mesh` (placed by tcp_from_object) inside the closing region between the
// pads: |x| <= half_opening across the fingers, |y| <= half_width, |z| <= half_depth along the
// approach. Each triangle whose bounds meet the region is sampled on a barycentric grid of about
// 4 mm; a tall wall triangle of a lathed can spans the whole region with no vertex inside it, so
// counting vertices would miss a side grasp of it.
double area_between_pads(const Mesh& mesh, const Pose& tcp_from_object, const Eigen::Vector3d& half_extent) {
  const Eigen::AlignedBox3d region(-half_extent, half_extent);
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = tcp_from_object * mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = tcp_from_object * mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = tcp_from_object * mesh.vertices[t[2]].cast<double>();
    Eigen::AlignedBox3d bounds(a);
    bounds.extend(b).extend(c);
    if (!bounds.intersects(region)) continue;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::clamp(int(std::ceil(longest / 0.004)), 1, 200);
    const Eigen::Vector3d step_b = (b - a) / n, step_c = (c - a) / n;
    int inside = 0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n - i; ++j)
        if (region.contains(a + step_b * i + step_c * j)) ++inside;
    const double samples = 0.5 * (n + 1) * (n + 2);
    area += 0.5 * (b - a).cross(c - a).norm() * inside / samples;
  }
  return area;
}

}  // namespace

struct SimulatedRobot::Impl {
  const motion::RobotModel& robot;
  const Catalog& catalog;
  SimOptions options;
  Scene truth;  // camera = head camera; objects in the camera frame
  Pose table_from_base;
  motion::CollisionWorld world;
  Eigen::VectorXd q;
  int held = -1;
  Pose tcp_from_held = Pose::Identity();
  int trajectories = 0, observations = 0;
  Mesh table_mesh;

  Impl(const motion::RobotModel& r, const Catalog& c, const Scene& s, const SimOptions& o)
      : robot(r), catalog(c), options(o), world(r, 0.0), q(r.home) {
    if (!s.camera_from_table) fail(SRP_E_INVALID_ARG, "simulated robot: the true scene needs camera_from_table");
    table_from_base = o.table_from_base.value_or(r.table_from_base);
    world.set_base_pose(table_from_base);
    world.set_table(o.table_size_x, o.table_size_y);
    table_mesh = sim::make_table_mesh(o.table_size_x / 2, o.table_size_y / 2);
    truth.camera = o.camera;
    truth.camera_from_table = head_camera_from_table(r, table_from_base);
    const Pose table_from_camera = s.camera_from_table->inverse();
    for (const auto& obj : s.objects) {
      const ObjectModel* m = c.find(obj.object_id);
      if (!m) fail(SRP_E_NOT_FOUND, "simulated robot: object id " + std::to_string(obj.object_id) + " not in the catalog");
      const Pose table_from_object = table_from_camera * obj.camera_from_object;
      world.add_object(*m, table_from_object);
      truth.objects.push_back({obj.object_id, *truth.camera_from_table * table_from_object, 1.0});
    }
  }

  // Settles the given objects and every object that touches nothing below it (Bullet), the
  // others frozen.
  void settle(std::vector<int> moving) {
    std::vector<const ObjectModel*> models;
    std::vector<Pose> poses;
    for (int i = 0; i < world.object_count(); ++i) models.push_back(&world.object_model(i)), poses.push_back(world.object_pose(i));
    sim::ContactChecker contact;
    const std::vector<bool> supported = contact.supported(models, poses, 0.002);
    for (int i = 0; i < world.object_count(); ++i)
      if (!supported[size_t(i)] && i != held && std::find(moving.begin(), moving.end(), i) == moving.end()) moving.push_back(i);
    std::vector<sim::PhysicsBody> bodies;
    for (int i = 0; i < world.object_count(); ++i) {
      const bool dynamic = i != held && std::find(moving.begin(), moving.end(), i) != moving.end();
      bodies.push_back({models[size_t(i)], poses[size_t(i)], dynamic, false});
    }
    sim::PhysicsOptions po;
    po.table_half_extents = Eigen::Vector2d(options.table_size_x / 2, options.table_size_y / 2);
    po.polyhedral_contacts = true;
    const sim::SettleResult settled = sim::settle(bodies, po);
    for (int i : moving) world.set_object_pose(i, settled.table_from_object[size_t(i)]);
    sync_truth();
  }

  void sync_truth() {
    for (int i = 0; i < world.object_count(); ++i)
      truth.objects[size_t(i)].camera_from_object = *truth.camera_from_table * world.object_pose(i);
  }
};

SimulatedRobot::SimulatedRobot(const motion::RobotModel& robot, const Catalog& catalog, const Scene& truth, const SimOptions& options)
    : impl_(std::make_unique<Impl>(robot, catalog, truth, options)) {}
SimulatedRobot::~SimulatedRobot() = default;

bool SimulatedRobot::execute_trajectory(const motion::Trajectory& trajectory, std::string& why) {
  Impl& w = *impl_;
  const int call = w.trajectories++;
  if (call == w.options.fail_trajectory) {
    why = "simulated failure injected at trajectory " + std::to_string(call);
    return false;
  }
  if (trajectory.size() == 0) return true;
  if ((trajectory.positions.front() - w.q).cwiseAbs().maxCoeff() > 1e-3) {
    why = "the trajectory does not start at the arm's current configuration";
    return false;
  }
  // The arm moves through the trajectory; with something held, the gripper and the held object
  // may touch what they grasp or rest on (the planner's touch allowance), so only the rest of the
  // arm is checked then: an arm link hitting anything stops the motion.
  const motion::JointPath path = motion::densify_path(trajectory.positions, w.options.check_resolution);
  std::vector<int> touch{motion::CollisionWorld::kTable};
  for (int i = 0; i < w.world.object_count(); ++i) touch.push_back(i);
  w.world.set_allowed_touch(touch);
  for (const auto& state : path) {
    motion::CollisionWorld::Contact c;
    if (w.world.in_collision(state, w.robot.max_opening, &c) && c.first.rfind("held:", 0) != 0) {
      why = "the arm collided: " + c.first + " with " + c.second;
      w.world.set_allowed_touch({});
      return false;
    }
    w.q = state;
  }
  w.world.set_allowed_touch({});
  if (w.held >= 0) w.world.set_object_pose(w.held, w.world.carried_pose(w.q));
  w.sync_truth();
  return true;
}

bool SimulatedRobot::set_gripper(double opening, bool close, std::string& why) {
  Impl& w = *impl_;
  const Pose table_from_tcp = w.table_from_base * motion::tcp_pose(w.robot, w.q);
  if (close) {
    if (w.held >= 0) return true;
    // The object with the most surface between the pads.
    const Eigen::Vector3d half_extent(w.robot.max_opening / 2, 0.02, 0.03);
    int best = -1;
    double best_area = 0.0;
    for (int i = 0; i < w.world.object_count(); ++i) {
      const double area = area_between_pads(w.world.object_model(i).mesh_at_lod(1), table_from_tcp.inverse() * w.world.object_pose(i), half_extent);
      if (area > best_area) best = i, best_area = area;
    }
    if (best < 0) {
      why = "nothing between the fingers";
      return false;
    }
    w.held = best;
    w.tcp_from_held = table_from_tcp.inverse() * w.world.object_pose(best);
    w.world.attach(best, w.tcp_from_held);
    return true;
  }
  (void)opening;
  if (w.held < 0) return true;
  // Release: the object drops and settles on whatever is below it, and so does anything left
  // without support (what stood on it, or what an earlier failure left in the air); the others
  // stay frozen, so that a container keeps its exact shape in the simulation (a moving body is
  // its convex hull).
  const int released = w.held;
  w.world.detach();
  w.held = -1;
  w.settle({released});
  return true;
}

std::optional<Eigen::VectorXd> SimulatedRobot::joint_state() { return impl_->q; }

std::optional<Observation> SimulatedRobot::observe() {
  Impl& w = *impl_;
  const Camera& K = w.truth.camera;
  std::vector<RenderItem> items;
  for (size_t i = 0; i < w.truth.objects.size(); ++i)
    items.push_back({&w.world.object_model(int(i)).mesh, w.truth.objects[i].camera_from_object.cast<float>(), int32_t(i)});
  items.push_back({&w.table_mesh, w.truth.camera_from_table->cast<float>(), int32_t(items.size())});
  const size_t npx = size_t(K.width) * size_t(K.height);
  std::vector<float> depth(npx, 0.0f);
  std::vector<int32_t> labels(npx, -1);
  CpuRenderer renderer(1);
  renderer.render(K, items.data(), items.size(), depth.data(), labels.data());
  Observation o;
  o.camera = K;
  o.camera_from_table = w.truth.camera_from_table;
  o.depth = DepthImage(K.width, K.height);
  o.depth.pixels = depth;
  o.labels = LabelImage(K.width, K.height);
  const int32_t table_label = int32_t(w.truth.objects.size());
  for (auto& l : labels)
    if (l == table_label) l = -1;
  o.labels->pixels = labels;
  if (w.options.sensor_noise) {
    sim::Rng rng(sim::Rng::derive(w.options.seed, uint64_t(++w.observations)));
    o.depth = sim::simulate_depth(o.depth, K, sim::SensorOptions{}, rng);
  }
  return o;
}

Scene SimulatedRobot::scene() const { return impl_->truth; }
int SimulatedRobot::held() const { return impl_->held; }
int SimulatedRobot::trajectories_run() const { return impl_->trajectories; }

}  // namespace srp::execute
