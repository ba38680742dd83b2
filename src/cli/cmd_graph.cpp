// srp graph SCENE.json: the scene graph of a scene file as relations, JSON, DOT and (with Graphviz's
// `dot` on PATH) SVG.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/scene_args.hpp"
#include "io/scene_json.hpp"
#include "model/tableware.hpp"
#include "scene/graph_output.hpp"
#include "task/pddl_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace srp::cli {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool graphviz_available() { return std::system("command -v dot >/dev/null 2>&1") == 0; }

}  // namespace

Catalog catalog_for_scene(const Args& args, const SceneFile& file) {
  // --catalog wins, then the scene file's own "catalog", then the built-in tableware (in memory).
  const std::string path = args.get("catalog", file.catalog_path.empty() ? "tableware" : file.catalog_path);
  return path == "tableware" ? make_tableware() : load_catalog(path);
}

scene::SceneGraphOptions graph_options_from_args(const Args& args) {
  scene::SceneGraphOptions o;
  if (args.has("no-near")) o.near.enabled = false;
  if (args.has("near-factor")) {
    try {
      o.near.distance_factor = std::stod(args.get("near-factor"));
    } catch (...) {
      usage_fail("--near-factor expects a number, got '" + args.get("near-factor") + "'");
    }
  }
  return o;
}

int cmd_graph(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "graph");
  if (args.positional().size() != 1) usage_fail("expected one argument: srp graph SCENE.json [options]");
  const SceneFile file = read_scene_json(args.positional()[0]);
  const Catalog catalog = catalog_for_scene(args, file);
  const scene::SceneGraph g = scene::build_scene_graph(catalog, file.scene, graph_options_from_args(args));
  std::printf("%s: %zu objects, %zu nodes, %zu edges%s\n", args.positional()[0].c_str(), file.scene.objects.size(),
              g.nodes.size(), g.edges.size(), g.table_estimated ? " (table estimated from the objects)" : "");
  for (const auto& r : g.relation_strings()) std::printf("  %s\n", r.c_str());
  for (const auto& n : g.notes) std::printf("note: %s\n", n.c_str());

  if (args.has("json")) {
    task::write_text_file(args.get("json"), scene::graph_to_json(g).dump(2) + "\n");
    std::printf("wrote %s\n", args.get("json").c_str());
  }
  std::string dot_path = args.get("dot");
  const std::string dot_text = scene::graph_to_dot(g);
  if (!dot_path.empty()) {
    task::write_text_file(dot_path, dot_text);
    std::printf("wrote %s\n", dot_path.c_str());
  }
  if (dot_path.empty() && !args.has("svg")) return 0;
  // SVG: the --svg path, else next to the DOT file.
  std::string svg_path = args.get("svg");
  if (svg_path.empty()) svg_path = std::filesystem::path(dot_path).replace_extension(".svg").string();
  if (!graphviz_available()) {
    if (args.has("svg")) fail(SRP_E_BACKEND, "--svg needs Graphviz's `dot` on PATH (apt install graphviz)");
    std::printf("(no `dot` on PATH: SVG not rendered)\n");
    return 0;
  }
  bool temp_dot = false;
  if (dot_path.empty()) {  // --svg alone: render through a temporary DOT file beside the SVG
    dot_path = svg_path + ".tmp.dot";
    task::write_text_file(dot_path, dot_text);
    temp_dot = true;
  }
  const int rc = std::system(("dot -Tsvg " + shell_quote(dot_path) + " -o " + shell_quote(svg_path)).c_str());
  if (temp_dot) std::filesystem::remove(dot_path);
  if (rc != 0) fail(SRP_E_BACKEND, "dot -Tsvg failed (exit status " + std::to_string(rc) + ") writing " + svg_path);
  std::printf("wrote %s\n", svg_path.c_str());
  return 0;
}

}  // namespace srp::cli
