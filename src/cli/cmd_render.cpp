// srp render SCENE.json: depth (16-bit PNG, millimetres), labels and an overlay PNG.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/render_scene.hpp"
#include "io/scene_json.hpp"

#include <cstdio>

namespace srp::cli {

int cmd_render(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "render");
  if (args.positional().size() != 1) usage_fail("expected one argument: srp render SCENE.json [options]");
  RenderSceneOptions options;  // the options first: a malformed one is a usage error before any work
  options.backend = parse_backend(args.get("backend", "cpu"));
  options.lod = args.get_int("lod", 0);
  options.color_path = args.get("color");
  const SceneFile file = read_scene_json(args.positional()[0]);
  const std::string catalog_path = args.get("catalog", file.catalog_path);
  if (catalog_path.empty())
    fail(SRP_E_INVALID_ARG, args.positional()[0] + " names no catalog: pass --catalog PATH");
  const RenderSummary summary =
      render_scene_to_files(file.scene, load_catalog(catalog_path), options, args.get("out", "."));
  print_summary(summary);
  return 0;
}

}  // namespace srp::cli
