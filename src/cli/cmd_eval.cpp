// srp eval DATASET RESULTS.csv [options] (cli/help.cpp): pose-estimation scores of a BOP results CSV
// (over the first N scenes and K images per scene: what `srp bench` estimated; with a BOP targets
// file, over its images and objects), with the symmetries of models_info.json, of FILE (models_info
// format, e.g. from `srp symmetries`) or found in the meshes.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "eval/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace srp::cli {

int cmd_eval(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "eval");
  if (args.positional().size() != 2) usage_fail("expected two arguments: srp eval DATASET RESULTS.csv [options]");
  eval::EvalOptions options;
  if (args.has("symmetries")) {
    const std::string what = args.get("symmetries");
    options.symmetries = what == "geometric" ? eval::EvalOptions::Symmetries::Geometric : eval::EvalOptions::Symmetries::File;
    options.symmetry_file = what;
  }
  options.symmetry_tolerance = args.get_double("symmetry-tolerance", options.symmetry_tolerance * 1000) / 1000;
  if (!(options.symmetry_tolerance > 0)) usage_fail("--symmetry-tolerance: must be > 0 (millimetres)");
  options.max_scenes = args.get_int("scenes", options.max_scenes);
  options.max_images = args.get_int("images", options.max_images);
  // BOP's targets file: --targets, else the dataset's own test_targets_bop19.json when it has one.
  const std::filesystem::path bop_targets = std::filesystem::path(args.positional()[0]) / "test_targets_bop19.json";
  options.targets_file = args.get("targets", std::filesystem::exists(bop_targets) ? bop_targets.string() : "");
  const eval::EvalReport report = eval::evaluate(args.positional()[0], args.positional()[1], options);
  if (args.has("json")) {
    std::printf("%s\n", eval::report_to_json(report).dump(2).c_str());
  } else {
    std::fputs(eval::format_report(report).c_str(), stdout);
  }
  return 0;
}

}  // namespace srp::cli
