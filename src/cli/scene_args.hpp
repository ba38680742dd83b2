// Flags shared by `srp graph` and `srp plan` (defined in cmd_graph.cpp).
#pragma once

#include "cli/args.hpp"
#include "io/scene_json.hpp"
#include "model/catalog.hpp"
#include "scene/scene_graph.hpp"

namespace srp::cli {

// --catalog PATH|tableware, else the scene file's "catalog", else the built-in tableware.
Catalog catalog_for_scene(const Args& args, const SceneFile& file);
// --no-near, --near-factor F.
scene::SceneGraphOptions graph_options_from_args(const Args& args);

}  // namespace srp::cli
