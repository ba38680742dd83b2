// srp eval DATASET RESULTS.csv [--json] [--scenes N] [--images K]: pose-estimation scores of a BOP
// results CSV (over the first N scenes and K images per scene: what `srp bench` estimated).
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "eval/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace srp::cli {

int cmd_eval(int argc, char** argv) {
  Args args(argc, argv, 2, {"json"});
  args.allow_only({"json", "scenes", "images"});
  if (args.positional().size() != 2)
    fail(SRP_E_INVALID_ARG, "usage: srp eval DATASET RESULTS.csv [--json] [--scenes N] [--images K]");
  eval::EvalOptions options;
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
