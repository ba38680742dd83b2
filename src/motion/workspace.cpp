// The arm's reachable table area (see workspace.hpp).
#include "motion/workspace.hpp"

#include "core/error.hpp"
#include "motion/collision_world.hpp"
#include "motion/kinematics.hpp"

#include <cmath>

namespace srp::motion {

namespace {

// TCP convention (grasps.hpp): z = approach, x = across the fingers. Top-down: z points down.
Pose top_down(const Eigen::Vector3d& at, double yaw) {
  Pose p = Pose::Identity();
  const Eigen::Vector3d z(0, 0, -1), x(std::cos(yaw), std::sin(yaw), 0);
  p.linear().col(0) = x;
  p.linear().col(1) = z.cross(x);
  p.linear().col(2) = z;
  p.translation() = at;
  return p;
}

}  // namespace

TableReach::TableReach(const RobotModel& robot, const Pose& table_from_base, const Eigen::AlignedBox2d& region,
                       const TableReachOptions& options)
    : region_(region), spacing_(options.spacing) {
  if (region.isEmpty() || !(options.spacing > 0))
    fail(SRP_E_INVALID_ARG, "table reach: the region must not be empty and the spacing must be > 0");
  nx_ = std::max(1, int(std::floor(region.sizes().x() / spacing_)) + 1);
  ny_ = std::max(1, int(std::floor(region.sizes().y() / spacing_)) + 1);
  CollisionWorld world(robot);
  world.set_base_pose(table_from_base);
  world.set_table(options.table_size_x, options.table_size_y);
  const Pose base_from_table = table_from_base.inverse();
  const auto collision_free = [&](const Eigen::VectorXd& q) { return !world.in_collision(q, robot.max_opening); };
  IkOptions ik;
  ik.seeds = 6;
  std::vector<uint8_t> raw(size_t(nx_) * size_t(ny_), 0);
  Eigen::VectorXd seed = robot.home;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d xy = region.min() + spacing_ * Eigen::Vector2d(i, j);
      for (int k = 0; k < 4 && !raw[size_t(j * nx_ + i)]; ++k) {
        const double yaw = k * 3.14159265358979323846 / 4;
        ik.random_seed = uint64_t(j * nx_ + i) * 4 + uint64_t(k) + 1;
        const auto pre = solve_ik(robot, base_from_table * top_down({xy.x(), xy.y(), options.grasp_height + options.approach}, yaw),
                                  seed, ik, collision_free);
        if (!pre) continue;
        const auto at = solve_ik(robot, base_from_table * top_down({xy.x(), xy.y(), options.grasp_height}, yaw), *pre, ik,
                                 collision_free);
        if (!at) continue;
        raw[size_t(j * nx_ + i)] = 1;
        seed = *pre;  // neighbouring cells start from here
      }
    }
  cells_.assign(raw.size(), 0);
  const int e = std::max(0, options.erode_cells);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      bool all = true;
      for (int dj = -e; dj <= e && all; ++dj)
        for (int di = -e; di <= e && all; ++di) {
          const int a = i + di, b = j + dj;
          all = a >= 0 && b >= 0 && a < nx_ && b < ny_ && raw[size_t(b * nx_ + a)];
        }
      cells_[size_t(j * nx_ + i)] = all;
    }
}

bool TableReach::reachable(const Eigen::Vector2d& xy) const {
  if (!region_.contains(xy)) return false;
  const Eigen::Vector2d g = (xy - region_.min()) / spacing_;
  const int i = std::min(nx_ - 1, int(std::lround(g.x()))), j = std::min(ny_ - 1, int(std::lround(g.y())));
  return cells_[size_t(j * nx_ + i)] != 0;
}

double TableReach::fraction() const {
  size_t n = 0;
  for (uint8_t c : cells_) n += c;
  return cells_.empty() ? 0.0 : double(n) / double(cells_.size());
}

}  // namespace srp::motion
