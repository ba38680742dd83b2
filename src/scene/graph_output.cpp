// JSON and DOT writers for SceneGraph.
#include "scene/graph_output.hpp"

#include "io/scene_json.hpp"

#include <cstdio>

namespace srp::scene {
namespace {

const char* kind_name(GraphNode::Kind k) {
  switch (k) {
    case GraphNode::Kind::Table: return "table";
    case GraphNode::Kind::Object: return "object";
    case GraphNode::Kind::Virtual: return "virtual";
  }
  return "?";
}

std::string dot_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

nlohmann::json graph_to_json(const SceneGraph& g) {
  nlohmann::json j;
  j["table"] = {{"estimated", g.table_estimated}, {"camera_from_table", pose_to_json(g.camera_from_table)}};
  nlohmann::json nodes = nlohmann::json::array();
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const GraphNode& n = g.nodes[i];
    nlohmann::json o{{"id", i}, {"kind", kind_name(n.kind)}, {"name", n.name}};
    if (n.kind == GraphNode::Kind::Object) {
      const ObjectGeometry& geo = g.geometry[size_t(n.instance)];
      o["instance"] = n.instance;
      o["object_id"] = n.object_id;
      o["clear"] = n.clear;
      o["supported"] = n.supported;
      o["centroid"] = {geo.centroid.x(), geo.centroid.y(), geo.centroid.z()};
      o["bottom_height"] = geo.z_min;
    } else if (n.kind == GraphNode::Kind::Virtual) {
      o["parent"] = n.parent;
      o["child"] = n.child;
    }
    nodes.push_back(o);
  }
  j["nodes"] = nodes;
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& e : g.edges) {
    nlohmann::json o{{"relation", e.relation == Relation::InRegion ? "in_region" : relation_name(e.relation)},
                     {"from", e.from},
                     {"to", e.to}};
    if (e.relation == Relation::On || e.relation == Relation::In) o["contact_distance"] = e.distance;
    edges.push_back(o);
  }
  j["edges"] = edges;
  j["relations"] = g.relation_strings();
  j["notes"] = g.notes;
  return j;
}

std::string graph_to_dot(const SceneGraph& g) {
  std::string s = "digraph scene {\n  rankdir=BT;\n  node [fontname=\"Helvetica\"];\n";
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const GraphNode& n = g.nodes[i];
    const char* style = n.kind == GraphNode::Kind::Table     ? "shape=box, style=filled, fillcolor=\"#d9c8a9\""
                        : n.kind == GraphNode::Kind::Virtual ? "shape=ellipse, style=dashed"
                        : n.clear                            ? "shape=ellipse, style=filled, fillcolor=\"#cfe3f7\""
                                                             : "shape=ellipse, style=filled, fillcolor=\"#9cc3ea\"";
    s += "  n" + std::to_string(i) + " [label=\"" + dot_escape(n.name) + "\", " + style + "];\n";
  }
  for (const auto& e : g.edges) {
    const char* label = e.relation == Relation::On ? "on" : e.relation == Relation::In ? "in" :
                        e.relation == Relation::Has ? "has" : "in (region)";
    const char* style = (e.relation == Relation::Has || e.relation == Relation::InRegion) ? ", style=dashed" : "";
    s += "  n" + std::to_string(e.from) + " -> n" + std::to_string(e.to) + " [label=\"" + label + "\"" + style + "];\n";
  }
  return s + "}\n";
}

}  // namespace srp::scene
