// The scene graph for people and tools: JSON (nodes, edges, relation strings, notes) and Graphviz
// DOT (table as a box, objects as ellipses, virtual regions dashed; render with `dot -Tsvg`).
#pragma once

#include "scene/scene_graph.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace srp::scene {

nlohmann::json graph_to_json(const SceneGraph& graph);
std::string graph_to_dot(const SceneGraph& graph);

}  // namespace srp::scene
