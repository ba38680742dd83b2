#include "motion/grasps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace srp::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

std::vector<GraspCandidate> grasp_candidates(const ObjectModel& object, double max_opening, const Pose& table_from_object) {
  std::vector<GraspCandidate> out;
  for (size_t k = 0; k < object.grasps.size(); ++k) out.push_back({object.grasps[k], int(k)});
  // A shape that is round about its axis can be grasped at any angle about it: each catalog grasp
  // also turned about the axis in 30 degree steps (a plate's four rim pinches become 48), so that
  // a rim point within reach exists wherever the object stands.
  if (object.symmetry == Symmetry::Continuous) {
    const size_t catalog_count = out.size();
    for (int step = 1; step < 12; ++step) {
      Pose turn = Pose::Identity();
      turn.linear() = Eigen::AngleAxisd(kPi / 6 * step, object.symmetry_axis.normalized()).toRotationMatrix();
      turn.translation() = object.symmetry_axis_point - turn.linear() * object.symmetry_axis_point;
      for (size_t k = 0; k < catalog_count; ++k) out.push_back({turn * object.grasps[k], -1});
    }
  }
  const Eigen::Vector3d lo = object.bbox.min(), hi = object.bbox.max(), size = hi - lo, c = object.bbox.center();
  const double margin = 0.01;  // the fingers need room on both sides
  if (object.support == Support::In) {
    if (!out.empty()) return out;
    // Rim pinches at the four side midpoints, approaching from above, 1 cm below the rim.
    for (int k = 0; k < 4; ++k) {
      const double a = kPi / 2 * k;
      const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
      const Eigen::Vector3d rim(c.x() + radial.x() * size.x() / 2, c.y() + radial.y() * size.y() / 2, hi.z() - 0.01);
      out.push_back({grasp_frame(rim, {0, 0, -1}, radial), -1});
    }
    return out;
  }
  // The box axis that points up now, with its sign, and the two horizontal ones.
  const Eigen::Vector3d table_up_in_object = table_from_object.linear().transpose() * Eigen::Vector3d::UnitZ();
  int up = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(table_up_in_object[k]) > std::abs(table_up_in_object[up])) up = k;
  const double sign = table_up_in_object[up] >= 0 ? 1.0 : -1.0;
  const int h1 = (up + 1) % 3, h2 = (up + 2) % 3;
  const Eigen::Vector3d e_up = sign * Eigen::Vector3d::Unit(up);
  const double height = size[up];
  const double top = (sign > 0 ? hi[up] : -lo[up]) - std::min(0.02, height / 3);  // along e_up
  const double mid = (sign > 0 ? lo[up] : -hi[up]) + height / 2;
  auto at = [&](double along_up, int axis, double offset) {
    Eigen::Vector3d p = c;
    p[up] = sign * along_up;
    p[axis] += offset;
    return p;
  };
  // Top grasps: fingers across a horizontal axis that fits, at the middle and, along a long
  // object, a quarter of its length either side.
  for (int across : {h1, h2}) {
    if (size[across] + margin > max_opening) continue;
    const int along = across == h1 ? h2 : h1;
    for (double f : {0.0, 0.25, -0.25}) {
      if (f != 0.0 && size[along] < 0.12) continue;
      out.push_back({grasp_frame(at(top, along, f * size[along]), -e_up, Eigen::Vector3d::Unit(across)), -1});
    }
  }
  // Side grasps at mid height from the four sides, fingers horizontal.
  for (int approach : {h1, h2}) {
    const int across = approach == h1 ? h2 : h1;
    if (size[across] + margin > max_opening) continue;
    for (double s : {1.0, -1.0}) out.push_back({grasp_frame(at(mid, approach, 0.0), s * Eigen::Vector3d::Unit(approach), Eigen::Vector3d::Unit(across)), -1});
  }
  return out;
}

std::vector<size_t> order_grasps(const std::vector<GraspCandidate>& candidates, const Pose& table_from_object) {
  std::vector<size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::vector<double> down(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k)
    down[k] = -(table_from_object.linear() * candidates[k].object_from_tcp.linear().col(2)).z();
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return down[a] > down[b] + 1e-6; });
  return order;
}

}  // namespace srp::motion
