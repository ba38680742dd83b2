// Scene graphs through the C ABI: options, build, node/edge getters, JSON and DOT out.
#include "capi/capi_graph.hpp"

#include "capi/guard.hpp"
#include "capi/handles.hpp"
#include "scene/graph_output.hpp"

#include <cmath>
#include <memory>

using srp::capi::guarded;
using srp::capi::require_not_null;

namespace srp::capi {

namespace {

int32_t flag(int32_t v, const char* name) {
  if (v != 0 && v != 1) fail(SRP_E_INVALID_ARG, std::string(name) + " is " + std::to_string(v) + " (expected 0 or 1)");
  return v;
}

const srp_scene_graph& graph_ref(const srp_scene_graph* graph) {
  require_not_null(graph, "graph");
  return *graph;
}

srp_relation relation_to_c(scene::Relation r) {
  switch (r) {
    case scene::Relation::On: return SRP_REL_ON;
    case scene::Relation::In: return SRP_REL_IN;
    case scene::Relation::Has: return SRP_REL_HAS;
    case scene::Relation::InRegion: return SRP_REL_IN_REGION;
  }
  return SRP_REL_NONE;
}

}  // namespace

std::vector<std::pair<int, int>> id_pairs_from_c(const int32_t* pairs, int32_t count, const std::string& name) {
  if (count < 0 || count > 100000)
    fail(SRP_E_INVALID_ARG, name + ": num pairs is " + std::to_string(count) + " (expected 0..100000)");
  if (count > 0 && !pairs) fail(SRP_E_INVALID_ARG, name + " is NULL but its count is " + std::to_string(count));
  std::vector<std::pair<int, int>> out;
  for (int32_t k = 0; k < count; ++k) {
    const int parent = pairs[2 * k], child = pairs[2 * k + 1];
    if (parent == child)
      fail(SRP_E_INVALID_ARG, name + "[" + std::to_string(2 * k) + "]: parent and child are both object " +
                                  std::to_string(parent));
    out.emplace_back(parent, child);
  }
  return out;
}

scene::SceneGraphOptions graph_options_from_c(const srp_scene_graph_options* in, const std::string& name) {
  srp_scene_graph_options defaults;
  srp_scene_graph_options_init(&defaults);
  const srp_scene_graph_options o = read_versioned(in, defaults, name.c_str());
  scene::SceneGraphOptions out;
  // The library checks ranges again (scene_graph.cpp); here the names match the C fields.
  auto non_negative = [&](double v, const char* field) {
    if (!std::isfinite(v) || v < 0)
      fail(SRP_E_INVALID_ARG, name + "->" + field + " is " + std::to_string(v) + " (expected a finite value >= 0)");
    return v;
  };
  out.contact_tolerance = non_negative(o.contact_tolerance, "contact_tolerance");
  out.table_tolerance = non_negative(o.table_tolerance, "table_tolerance");
  if (!(o.axis_tolerance >= 0 && o.axis_tolerance <= M_PI / 2))
    fail(SRP_E_INVALID_ARG, name + "->axis_tolerance is " + std::to_string(o.axis_tolerance) +
                                " (expected radians in [0, pi/2])");
  out.axis_tolerance_deg = o.axis_tolerance * 180.0 / M_PI;
  if (!(std::isfinite(o.footprint_band) && o.footprint_band > 0))
    fail(SRP_E_INVALID_ARG, name + "->footprint_band is " + std::to_string(o.footprint_band) + " (expected > 0)");
  out.footprint_band = o.footprint_band;
  if (o.lod < 0 || o.lod > 16)
    fail(SRP_E_INVALID_ARG, name + "->lod is " + std::to_string(o.lod) + " (expected 0..16)");
  out.lod = o.lod;
  out.near.enabled = flag(o.near_enabled, (name + "->near_enabled").c_str()) != 0;
  out.near.use_regions = flag(o.near_use_regions, (name + "->near_use_regions").c_str()) != 0;
  out.near.distance_factor = non_negative(o.near_factor, "near_factor");
  out.near.declared = id_pairs_from_c(o.near_pairs, o.num_near_pairs, name + "->near_pairs");
  return out;
}

}  // namespace srp::capi

extern "C" {

SRP_API void srp_scene_graph_options_init(srp_scene_graph_options* options) {
  if (!options) return;
  const srp::scene::SceneGraphOptions d;
  *options = srp_scene_graph_options{};
  options->struct_size = sizeof(srp_scene_graph_options);
  options->contact_tolerance = d.contact_tolerance;
  options->table_tolerance = d.table_tolerance;
  options->axis_tolerance = d.axis_tolerance_deg * M_PI / 180.0;
  options->footprint_band = d.footprint_band;
  options->lod = d.lod;
  options->near_enabled = d.near.enabled ? 1 : 0;
  options->near_use_regions = d.near.use_regions ? 1 : 0;
  options->near_factor = d.near.distance_factor;
  options->near_pairs = nullptr;
  options->num_near_pairs = 0;
}

SRP_API srp_status srp_scene_graph_build(const srp_catalog* catalog, const srp_scene* scene,
                                         const srp_scene_graph_options* options, srp_scene_graph** out) {
  if (out) *out = nullptr;
  return guarded("srp_scene_graph_build", [&] {
    require_not_null(out, "out");
    require_not_null(catalog, "catalog");
    require_not_null(scene, "scene");
    const srp::scene::SceneGraphOptions o = srp::capi::graph_options_from_c(options, "options");
    auto handle = std::make_unique<srp_scene_graph>();
    handle->graph = srp::scene::build_scene_graph(catalog->catalog, scene->scene, o);
    *out = handle.release();
  });
}

SRP_API void srp_scene_graph_destroy(srp_scene_graph* graph) { delete graph; }

SRP_API srp_status srp_scene_graph_node_count(const srp_scene_graph* graph, int32_t* out_count) {
  return guarded("srp_scene_graph_node_count", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    require_not_null(out_count, "out_count");
    *out_count = int32_t(g.graph.nodes.size());
  });
}

SRP_API srp_status srp_scene_graph_node(const srp_scene_graph* graph, int32_t index, srp_graph_node* out) {
  return guarded("srp_scene_graph_node", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    require_not_null(out, "out");
    const auto n = int32_t(g.graph.nodes.size());
    if (index < 0 || index >= n)
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    const srp::scene::GraphNode& node = g.graph.nodes[size_t(index)];
    srp_graph_node c{};
    c.struct_size = sizeof(srp_graph_node);
    c.kind = node.kind == srp::scene::GraphNode::Kind::Table    ? SRP_NODE_TABLE
             : node.kind == srp::scene::GraphNode::Kind::Object ? SRP_NODE_OBJECT
                                                                : SRP_NODE_VIRTUAL;
    c.scene_index = node.instance;
    c.object_id = node.kind == srp::scene::GraphNode::Kind::Table ? 0 : node.object_id;
    c.name = node.name.c_str();
    c.parent = node.parent;
    c.child = node.child;
    c.clear = node.clear ? 1 : 0;
    c.supported = node.supported ? 1 : 0;
    if (node.kind == srp::scene::GraphNode::Kind::Object && node.instance >= 0 &&
        size_t(node.instance) < g.graph.geometry.size()) {
      const Eigen::Vector3d& p = g.graph.geometry[size_t(node.instance)].centroid;
      for (int k = 0; k < 3; ++k) c.centroid[k] = p[k];
    }
    srp::capi::write_versioned(out, c, "out");
  });
}

SRP_API srp_status srp_scene_graph_edge_count(const srp_scene_graph* graph, int32_t* out_count) {
  return guarded("srp_scene_graph_edge_count", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    require_not_null(out_count, "out_count");
    *out_count = int32_t(g.graph.edges.size());
  });
}

SRP_API srp_status srp_scene_graph_edge(const srp_scene_graph* graph, int32_t index, srp_graph_edge* out) {
  return guarded("srp_scene_graph_edge", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    require_not_null(out, "out");
    const auto n = int32_t(g.graph.edges.size());
    if (index < 0 || index >= n)
      srp::fail(SRP_E_INVALID_ARG, "index " + std::to_string(index) + " is outside 0.." + std::to_string(n - 1));
    const srp::scene::GraphEdge& e = g.graph.edges[size_t(index)];
    out->relation = srp::capi::relation_to_c(e.relation);
    out->from = e.from;
    out->to = e.to;
    out->contact_distance = e.distance;
  });
}

SRP_API srp_status srp_scene_graph_to_json(const srp_scene_graph* graph, char* buf, size_t capacity, size_t* needed) {
  return guarded("srp_scene_graph_to_json", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    srp::capi::copy_out_string(srp::scene::graph_to_json(g.graph).dump(2), buf, capacity, needed, "scene graph JSON");
  });
}

SRP_API srp_status srp_scene_graph_to_dot(const srp_scene_graph* graph, char* buf, size_t capacity, size_t* needed) {
  return guarded("srp_scene_graph_to_dot", [&] {
    const srp_scene_graph& g = srp::capi::graph_ref(graph);
    srp::capi::copy_out_string(srp::scene::graph_to_dot(g.graph), buf, capacity, needed, "scene graph DOT");
  });
}

}  // extern "C"
