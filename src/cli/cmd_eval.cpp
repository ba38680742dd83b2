// srp eval DATASET RESULTS.csv [--json]: pose-estimation scores of a BOP results CSV.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "eval/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace srp::cli {

int cmd_eval(int argc, char** argv) {
  Args args(argc, argv, 2, {"json"});
  args.allow_only({"json"});
  if (args.positional().size() != 2) fail(SRP_E_INVALID_ARG, "usage: srp eval DATASET RESULTS.csv [--json]");
  const eval::EvalReport report = eval::evaluate(args.positional()[0], args.positional()[1]);
  if (args.has("json")) {
    std::printf("%s\n", eval::report_to_json(report).dump(2).c_str());
  } else {
    std::fputs(eval::format_report(report).c_str(), stdout);
  }
  return 0;
}

}  // namespace srp::cli
