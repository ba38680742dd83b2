// Near pairs from catalog proximity regions or the centroid-distance rule (see proximity.hpp).
#include "scene/proximity.hpp"

#include <algorithm>
#include <cmath>

namespace srp::scene {
namespace {

bool inside_region(const ObjectGeometry& parent, const Eigen::Vector3d& point_table) {
  const ProximityRegion& r = *parent.model->proximity;
  const Eigen::Vector3d q = (parent.table_from_object * r.object_from_region).inverse() * point_table;
  if (r.shape == ProximityRegion::Shape::Box)
    return std::abs(q.x()) <= 0.5 * r.size.x() && std::abs(q.y()) <= 0.5 * r.size.y() &&
           std::abs(q.z()) <= 0.5 * r.size.z();
  return std::hypot(q.x(), q.y()) <= r.size.x() && std::abs(q.z()) <= 0.5 * r.size.z();
}

bool linked(const std::vector<std::vector<int>>& ancestors, int a, int b) {
  const auto& aa = ancestors[size_t(a)];
  const auto& bb = ancestors[size_t(b)];
  return std::find(aa.begin(), aa.end(), b) != aa.end() || std::find(bb.begin(), bb.end(), a) != bb.end();
}

}  // namespace

bool near_by_geometry(const std::vector<ObjectGeometry>& g, int parent, int child, const NearRule& rule) {
  const ObjectGeometry& p = g[size_t(parent)];
  const ObjectGeometry& c = g[size_t(child)];
  if (rule.use_regions && p.model->proximity) return inside_region(p, c.centroid);
  const double d = (p.centroid.head<2>() - c.centroid.head<2>()).norm();
  return d < rule.distance_factor * (p.radius + c.radius);
}

std::vector<std::pair<int, int>> near_pairs(const Scene& scene, const std::vector<ObjectGeometry>& g,
                                            const std::vector<std::vector<int>>& ancestors, const NearRule& rule) {
  std::vector<std::pair<int, int>> out;
  const int n = int(scene.objects.size());
  auto has_pair = [&](int a, int b) {
    for (const auto& pr : out)
      if ((pr.first == a && pr.second == b) || (pr.first == b && pr.second == a)) return true;
    return false;
  };
  for (const auto& [pid, cid] : rule.declared) {
    int p = -1, c = -1;
    for (int i = 0; i < n; ++i) {
      if (scene.objects[size_t(i)].object_id == pid) p = i;
      if (scene.objects[size_t(i)].object_id == cid) c = i;
    }
    if (p >= 0 && c >= 0 && p != c && !linked(ancestors, p, c) && !has_pair(p, c)) out.emplace_back(p, c);
  }
  const size_t n_declared = out.size();
  if (!rule.enabled) return out;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (linked(ancestors, a, b) || has_pair(a, b)) continue;
      const bool a_region = rule.use_regions && g[size_t(a)].model->proximity.has_value();
      const bool b_region = rule.use_regions && g[size_t(b)].model->proximity.has_value();
      const bool ab = near_by_geometry(g, a, b, rule), ba = near_by_geometry(g, b, a, rule);
      if (!ab && !ba) continue;
      // One direction per pair: a region-based parent first, else the larger footprint.
      int parent = a, child = b;
      if (ab && ba) {
        if (a_region != b_region) {
          parent = a_region ? a : b;
        } else if (g[size_t(b)].radius > g[size_t(a)].radius) {
          parent = b;
        }
        child = parent == a ? b : a;
      } else if (ba) {
        parent = b;
        child = a;
      }
      out.emplace_back(parent, child);
    }
  // One parent per child (an item lies in one region at a time, see default_domain.hpp): declared
  // pairs win; otherwise a parent that carries another candidate (the plate under the bowl) yields
  // to it, and the nearest remaining centroid wins.
  std::vector<std::pair<int, int>> kept(out.begin(), out.begin() + long(n_declared));
  for (size_t i = n_declared; i < out.size(); ++i) {
    const auto [p, c] = out[i];
    bool drop = false;
    for (size_t k = 0; k < n_declared; ++k) drop = drop || out[k].second == c;
    for (size_t j = n_declared; j < out.size() && !drop; ++j) {
      if (j == i || out[j].second != c) continue;
      const int q = out[j].first;
      const auto& aq = ancestors[size_t(q)];
      const bool q_on_p = std::find(aq.begin(), aq.end(), p) != aq.end();
      const double dp = (g[size_t(p)].centroid - g[size_t(c)].centroid).head<2>().norm();
      const double dq = (g[size_t(q)].centroid - g[size_t(c)].centroid).head<2>().norm();
      const auto& ap = ancestors[size_t(p)];
      const bool p_on_q = std::find(ap.begin(), ap.end(), q) != ap.end();
      if (q_on_p) drop = true;
      else if (!p_on_q && (dq < dp || (dq == dp && j < i))) drop = true;
    }
    if (!drop) kept.emplace_back(p, c);
  }
  return kept;
}

}  // namespace srp::scene
