// srp eval DATASET RESULTS.csv [--json] [--scenes N] [--images K] [--symmetries FILE|geometric
// [--symmetry-tolerance MM]]: pose-estimation scores of a BOP results CSV (over the first N scenes
// and K images per scene: what `srp bench` estimated), with the symmetries of models_info.json, of
// FILE (models_info format, e.g. from `srp symmetries`) or found in the meshes.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "eval/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace srp::cli {

int cmd_eval(int argc, char** argv) {
  Args args(argc, argv, 2, {"json"});
  args.allow_only({"json", "scenes", "images", "symmetries", "symmetry-tolerance"});
  if (args.positional().size() != 2)
    fail(SRP_E_INVALID_ARG,
         "usage: srp eval DATASET RESULTS.csv [--json] [--scenes N] [--images K] [--symmetries FILE|geometric [--symmetry-tolerance MM]]");
  eval::EvalOptions options;
  if (args.has("symmetries")) {
    const std::string what = args.get("symmetries");
    options.symmetries = what == "geometric" ? eval::EvalOptions::Symmetries::Geometric : eval::EvalOptions::Symmetries::File;
    options.symmetry_file = what;
  }
  options.symmetry_tolerance = args.get_double("symmetry-tolerance", options.symmetry_tolerance * 1000) / 1000;
  if (!(options.symmetry_tolerance > 0)) fail(SRP_E_INVALID_ARG, "--symmetry-tolerance: must be > 0 (millimetres)");
  options.max_scenes = args.get_int("scenes", options.max_scenes);
  options.max_images = args.get_int("images", options.max_images);
  const eval::EvalReport report = eval::evaluate(args.positional()[0], args.positional()[1], options);
  if (args.has("json")) {
    std::printf("%s\n", eval::report_to_json(report).dump(2).c_str());
  } else {
    std::fputs(eval::format_report(report).c_str(), stdout);
  }
  return 0;
}

}  // namespace srp::cli
