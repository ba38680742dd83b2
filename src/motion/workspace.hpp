// Where on the table the arm can work: a grid over a table region whose cells are reachable when a
// top-down TCP pose `grasp_height` above the table top and the pre-grasp `approach` above it both
// have collision-free IK (against the table and the robot itself) for at least one of four yaws.
// The benchmark and demo worlds draw their cluttered starts inside it, as a user sets the table in
// front of a robot that stands still; the planners never use it.
#pragma once

#include "core/pose.hpp"
#include "motion/robot_model.hpp"

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace srp::motion {

struct TableReachOptions {
  double spacing = 0.04;        // grid step, metres
  double grasp_height = 0.06;   // TCP height above the table top at the grasp
  double approach = 0.10;       // pre-grasp above it
  double table_size_x = 1.2, table_size_y = 0.8;
  int erode_cells = 1;          // a reachable point's neighbours within this many cells must be too
};

class TableReach {
 public:
  TableReach(const RobotModel& robot, const Pose& table_from_base, const Eigen::AlignedBox2d& region,
             const TableReachOptions& options = {});
  // True when (x, y) lies in the region and the grid cells around it are reachable.
  bool reachable(const Eigen::Vector2d& table_xy) const;
  // Fraction of the region's cells that are reachable (after erosion).
  double fraction() const;
  const Eigen::AlignedBox2d& region() const { return region_; }

 private:
  Eigen::AlignedBox2d region_;
  double spacing_ = 0.04;
  int nx_ = 0, ny_ = 0;
  std::vector<uint8_t> cells_;  // row-major ny x nx, after erosion
};

}  // namespace srp::motion
