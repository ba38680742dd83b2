// Convex hull and convex clipping in the table plane.
#include "scene/footprint.hpp"

#include <algorithm>

namespace srp::scene {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Polygon convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  Polygon hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygon_area(const Polygon& p) {
  double a = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * std::abs(a);
}

double intersection_area(const Polygon& a, const Polygon& b) {
  if (a.size() < 3 || b.size() < 3) return 0;
  Polygon out = a, in;
  for (size_t i = 0, n = b.size(); i < n && !out.empty(); ++i) {
    const Eigen::Vector2d& p = b[i];
    const Eigen::Vector2d& q = b[(i + 1) % n];
    in.swap(out);
    out.clear();
    for (size_t j = 0, m = in.size(); j < m; ++j) {
      const Eigen::Vector2d& s = in[j];
      const Eigen::Vector2d& e = in[(j + 1) % m];
      const double cs = cross(p, q, s), ce = cross(p, q, e);
      if (cs >= 0) out.push_back(s);
      if ((cs >= 0) != (ce >= 0)) out.push_back(s + (e - s) * (cs / (cs - ce)));
    }
  }
  return out.size() < 3 ? 0 : polygon_area(out);
}

double polygon_radius(const Polygon& p, const Eigen::Vector2d& centre) {
  double r = 0;
  for (const auto& v : p) r = std::max(r, (v - centre).norm());
  return r;
}

}  // namespace srp::scene
