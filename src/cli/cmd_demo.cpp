// srp demo: the main job until perception and planning land — write the built-in tableware catalog,
// render the bundled tray scene (demo_scene.json of cli/data_dir.hpp's data folder), write depth/label/overlay PNGs.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/data_dir.hpp"
#include "cli/render_scene.hpp"
#include "io/scene_json.hpp"
#include "model/tableware.hpp"

#include <cstdio>
#include <filesystem>

namespace srp::cli {

int cmd_demo(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "demo");
  if (!args.positional().empty()) usage_fail("srp demo takes no arguments, only options");
  const std::filesystem::path out = args.get("out", "srp-demo");
  const std::string scene_path = args.has("scene") ? args.get("scene") : data_file("demo_scene.json", "--scene");
  const std::string catalog_path = write_tableware((out / "catalog").string());
  const SceneFile file = read_scene_json(scene_path);
  RenderSceneOptions options;
  options.backend = parse_backend(args.get("backend", "cpu"));
  const RenderSummary summary = render_scene_to_files(file.scene, load_catalog(catalog_path), options, out.string());
  std::printf("catalog: %s\nscene: %s\n", catalog_path.c_str(), scene_path.c_str());
  print_summary(summary);
  for (size_t i = 0; i < summary.pixels_per_object.size(); ++i)
    if (summary.pixels_per_object[i] == 0)
      fail(SRP_E_INTERNAL, "object " + std::to_string(i) + " of the demo scene is not visible in the render");
  return 0;
}

}  // namespace srp::cli
