// Scene graph construction (rules in scene_graph.hpp).
#include "scene/scene_graph.hpp"

#include "core/error.hpp"
#include "scene/contact.hpp"
#include "scene/proximity.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace srp::scene {

const char* relation_name(Relation r) {
  switch (r) {
    case Relation::On: return "on";
    case Relation::In: return "in";
    case Relation::Has: return "has";
    case Relation::InRegion: return "in";
  }
  return "?";
}

int SceneGraph::supporter_of(int n) const {
  for (const auto& e : edges)
    if ((e.relation == Relation::On || e.relation == Relation::In) && e.from == n) return e.to;
  return -1;
}

std::vector<std::string> SceneGraph::relation_strings() const {
  std::vector<std::string> out;
  for (const auto& n : nodes)
    if (n.kind == GraphNode::Kind::Object) out.push_back("exist(" + n.name + ")");
  for (const auto& n : nodes)
    if (n.kind == GraphNode::Kind::Object && n.clear) out.push_back("clear(" + n.name + ")");
  for (const auto& e : edges)
    out.push_back(std::string(relation_name(e.relation)) + "(" + nodes[size_t(e.from)].name + "," +
                  nodes[size_t(e.to)].name + ")");
  return out;
}

void validate_scene(const Catalog& catalog, const Scene& scene, const std::string& what) {
  std::set<int> ids;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const std::string at = what + ".objects[" + std::to_string(i) + "]";
    if (!catalog.find(o.object_id))
      fail(SRP_E_NOT_FOUND, at + ": object id " + std::to_string(o.object_id) + " is not in the catalog");
    if (!ids.insert(o.object_id).second)
      fail(SRP_E_INVALID_ARG, at + ": object id " + std::to_string(o.object_id) +
                                  " appears twice (each catalog object at most once per scene)");
    if (!o.camera_from_object.matrix().allFinite()) fail(SRP_E_INVALID_ARG, at + ".pose is not finite");
  }
  if (scene.camera_from_table && !scene.camera_from_table->matrix().allFinite())
    fail(SRP_E_INVALID_ARG, what + ".camera_from_table is not finite");
}

namespace {

void check_options(const SceneGraphOptions& o) {
  auto positive = [](double v, const char* name, bool allow_zero) {
    if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
      fail(SRP_E_INVALID_ARG, std::string("scene graph options: ") + name + " must be " +
                                  (allow_zero ? ">= 0" : "> 0") + " (got " + std::to_string(v) + ")");
  };
  positive(o.contact_tolerance, "contact_tolerance", true);
  positive(o.table_tolerance, "table_tolerance", true);
  positive(o.footprint_band, "footprint_band", false);
  positive(o.near.distance_factor, "near.distance_factor", true);
  if (!(o.axis_tolerance_deg >= 0 && o.axis_tolerance_deg <= 90))
    fail(SRP_E_INVALID_ARG, "scene graph options: axis_tolerance_deg must be in [0, 90] (got " +
                                std::to_string(o.axis_tolerance_deg) + ")");
  if (o.lod < 0) fail(SRP_E_INVALID_ARG, "scene graph options: lod must be >= 0");
}

// Fallback table frame (no camera_from_table): up = sum of object z axes, origin on the lowest vertex.
Pose estimate_table(const Catalog& catalog, const Scene& scene, int lod) {
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  for (const auto& o : scene.objects) up += o.camera_from_object.linear().col(2);
  if (up.norm() < 1e-6) up = Eigen::Vector3d(0, -1, 0);  // OpenCV camera: y points down
  up.normalize();
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (const auto& o : scene.objects)
    for (const auto& v : catalog.find(o.object_id)->mesh_at_lod(lod).vertices) {
      const Eigen::Vector3d p = o.camera_from_object * v.cast<double>();
      if (p.dot(up) < lowest) {
        lowest = p.dot(up);
        origin = p;
      }
    }
  Eigen::Vector3d x = up.unitOrthogonal();
  Pose t = Pose::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = up.cross(x);
  t.linear().col(2) = up;
  t.translation() = scene.objects.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(origin);
  return t;
}

}  // namespace

SceneGraph build_scene_graph(const Catalog& catalog, const Scene& scene, const SceneGraphOptions& options) {
  check_options(options);
  validate_scene(catalog, scene, "scene");
  SceneGraph g;
  if (scene.camera_from_table) {
    g.camera_from_table = *scene.camera_from_table;
  } else {
    g.camera_from_table = estimate_table(catalog, scene, options.lod);
    g.table_estimated = true;
    g.notes.push_back("camera_from_table absent: gravity from the objects' z axes, table plane through the "
                      "lowest object vertex");
  }
  const Pose table_from_camera = g.camera_from_table.inverse();
  const int n = int(scene.objects.size());
  const double alignment_cos = std::cos(options.axis_tolerance_deg * M_PI / 180.0);
  g.nodes.push_back({GraphNode::Kind::Table, -1, 0, "table"});
  for (int i = 0; i < n; ++i) {
    const SceneObject& o = scene.objects[size_t(i)];
    const ObjectModel& m = *catalog.find(o.object_id);
    g.geometry.push_back(compute_object_geometry(m, table_from_camera * o.camera_from_object, options.lod,
                                                 options.footprint_band, alignment_cos));
    GraphNode node;
    node.kind = GraphNode::Kind::Object;
    node.instance = i;
    node.object_id = o.object_id;
    node.name = m.name;
    g.nodes.push_back(node);
  }

  // Rule 2: which objects rest on something other than the table.
  std::vector<int> candidates, resolved;
  for (int i = 0; i < n; ++i) {
    const ObjectGeometry& og = g.geometry[size_t(i)];
    const double zc = 0.5 * (og.z_min + og.z_max);
    const bool raised = zc > 0.5 * og.height() + options.table_tolerance;
    (og.axis_aligned && !raised ? resolved : candidates).push_back(i);
  }
  std::vector<int> support(size_t(n), -1);  // instance index, -2 = table, -1 = unsupported
  for (int i : resolved) support[size_t(i)] = -2;
  std::stable_sort(candidates.begin(), candidates.end(), [&](int a, int b) {
    return g.geometry[size_t(a)].z_min + g.geometry[size_t(a)].z_max <
           g.geometry[size_t(b)].z_min + g.geometry[size_t(b)].z_max;
  });
  ContactChecker contact;
  std::vector<double> contact_distance(size_t(n), 0.0);
  // Rule 3: the touching supporter with the largest overlap of bottom and top regions.
  for (int i : candidates) {
    const ObjectGeometry& child = g.geometry[size_t(i)];
    int best = -1;
    double best_overlap = 0, best_distance = 0;
    for (int j : resolved) {
      const ObjectGeometry& sup = g.geometry[size_t(j)];
      if (sup.model->support == Support::None) continue;
      if (sup.z_min >= child.z_min) continue;  // a supporter stands lower than what it carries
      const double overlap = intersection_area(child.bottom, sup.top);
      if (overlap <= 0) continue;
      const bool better = best < 0 || overlap > best_overlap * 1.02 ||
                          (overlap >= best_overlap * 0.98 && sup.z_min > g.geometry[size_t(best)].z_min);
      if (!better) continue;
      const double d = contact.distance(*child.model, child.table_from_object, *sup.model, sup.table_from_object,
                                        options.lod);
      if (d > options.contact_tolerance) continue;
      best = j;
      best_overlap = std::max(overlap, best_overlap);
      best_distance = d;
    }
    if (best >= 0) {
      support[size_t(i)] = best;
      contact_distance[size_t(i)] = best_distance;
    } else if (std::abs(child.z_min) <= options.contact_tolerance) {
      support[size_t(i)] = -2;  // rule 4: resting on the table
    } else {
      g.nodes[size_t(i) + 1].supported = false;
      g.notes.push_back(g.nodes[size_t(i) + 1].name + " (object " + std::to_string(i) + ") is unsupported: its bottom is " +
                        std::to_string(child.z_min) + " m above the table and it touches no supporter");
    }
    resolved.push_back(i);
  }
  for (int i = 0; i < n; ++i) {
    const int s = support[size_t(i)];
    if (s == -1) continue;
    GraphEdge e;
    e.from = i + 1;
    e.to = s == -2 ? 0 : s + 1;
    e.relation = s >= 0 && g.geometry[size_t(s)].model->support == Support::In ? Relation::In : Relation::On;
    e.distance = s >= 0 ? contact_distance[size_t(i)] : 0.0;
    g.edges.push_back(e);
    if (s >= 0) g.nodes[size_t(s) + 1].clear = false;
  }
  // Proximity through virtual nodes.
  std::vector<std::vector<int>> ancestors(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int s = support[size_t(i)], guard = 0; s >= 0 && guard < n; s = support[size_t(s)], ++guard)
      ancestors[size_t(i)].push_back(s);
  for (const auto& [p, c] : near_pairs(scene, g.geometry, ancestors, options.near)) {
    GraphNode v;
    v.kind = GraphNode::Kind::Virtual;
    v.object_id = scene.objects[size_t(p)].object_id;
    v.parent = p + 1;
    v.child = c + 1;
    v.name = "v_" + g.nodes[size_t(p) + 1].name + "_" + g.nodes[size_t(c) + 1].name;
    const int vid = int(g.nodes.size());
    g.nodes.push_back(v);
    g.edges.push_back({Relation::Has, p + 1, vid, 0});
    g.edges.push_back({Relation::InRegion, vid, c + 1, 0});
  }
  return g;
}

}  // namespace srp::scene
