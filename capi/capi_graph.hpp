// Conversions shared by the scene-graph and planning entry points (capi_graph.cpp, capi_plan.cpp).
#pragma once

#include "scene/scene_graph.hpp"

#include <srp/srp.h>

#include <string>
#include <utility>
#include <vector>

namespace srp::capi {

// srp_scene_graph_options (NULL = defaults) -> the library's options; errors name `name`->field.
scene::SceneGraphOptions graph_options_from_c(const srp_scene_graph_options* in, const std::string& name);

// (parent id, child id) pairs from a flat int32 array of 2 * count ids; `name` names the field.
std::vector<std::pair<int, int>> id_pairs_from_c(const int32_t* pairs, int32_t count, const std::string& name);

}  // namespace srp::capi
