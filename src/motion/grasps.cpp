#include "motion/grasps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace srp::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

std::vector<GraspCandidate> grasp_candidates(const ObjectModel& object, double max_opening) {
  std::vector<GraspCandidate> out;
  for (size_t k = 0; k < object.grasps.size(); ++k) out.push_back({object.grasps[k], int(k)});
  if (!out.empty()) return out;
  const Eigen::Vector3d lo = object.bbox.min(), hi = object.bbox.max(), size = hi - lo, c = object.bbox.center();
  const double margin = 0.01;  // the fingers need room on both sides
  if (object.support == Support::In) {
    // Rim pinches at the four side midpoints, approaching from above, 1 cm below the rim.
    for (int k = 0; k < 4; ++k) {
      const double a = kPi / 2 * k;
      const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
      const Eigen::Vector3d rim(c.x() + radial.x() * size.x() / 2, c.y() + radial.y() * size.y() / 2, hi.z() - 0.01);
      out.push_back({grasp_frame(rim, {0, 0, -1}, radial), -1});
    }
    return out;
  }
  // Top grasps: fingers across whichever horizontal side fits (both yaws when both fit).
  const double top = hi.z() - std::min(0.02, size.z() / 3);
  if (size.x() + margin <= max_opening) out.push_back({grasp_frame({c.x(), c.y(), top}, {0, 0, -1}, {1, 0, 0}), -1});
  if (size.y() + margin <= max_opening) out.push_back({grasp_frame({c.x(), c.y(), top}, {0, 0, -1}, {0, 1, 0}), -1});
  // Side grasps at mid height from the four sides, fingers horizontal.
  const Eigen::Vector3d mid(c.x(), c.y(), lo.z() + size.z() / 2);
  if (size.y() + margin <= max_opening) {
    out.push_back({grasp_frame(mid, {1, 0, 0}, {0, 1, 0}), -1});
    out.push_back({grasp_frame(mid, {-1, 0, 0}, {0, 1, 0}), -1});
  }
  if (size.x() + margin <= max_opening) {
    out.push_back({grasp_frame(mid, {0, 1, 0}, {1, 0, 0}), -1});
    out.push_back({grasp_frame(mid, {0, -1, 0}, {1, 0, 0}), -1});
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
