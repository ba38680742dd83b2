// srp gen SET OUT_DIR: writes a named synthetic benchmark set as a BOP dataset.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"
#include "sim/benchmark_sets.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace srp::cli {

int cmd_gen(int argc, char** argv) {
  if (argc > 2 && std::string(argv[2]) == "tasks") return cmd_gen_tasks(argc, argv);
  const Args args = parse_args(argc, argv, "gen");
  if (args.positional().size() != 2) usage_fail("expected two arguments: srp gen SET OUT_DIR [options]");
  for (const char* tasks_only : {"count", "robot"})
    if (args.has(tasks_only)) usage_fail(std::string("--") + tasks_only + " is for srp gen tasks only");
  sim::DatasetSpec spec = sim::benchmark_set(args.positional()[0]);
  if (args.has("scenes")) spec = sim::with_scene_count(spec, args.get_int("scenes", spec.scenes));
  spec.images_per_scene = args.get_int("images", 1);
  auto get_double = [&](const char* name, double fallback) {
    const double d = args.get_double(name, fallback);
    if (!(d >= 0)) usage_fail(std::string("--") + name + " expects a number >= 0, got '" + args.get(name) + "'");
    return d;
  };
  spec.detections.jitter = get_double("det-jitter", 0.0);
  spec.detections.confusion = get_double("det-confusion", 0.0);
  spec.detections.false_positives = args.get_int("det-false-positives", 0);
  const std::string seed_text = args.get("seed", "1");
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(seed_text.c_str(), &end, 10);
  if (seed_text.empty() || *end || seed_text[0] == '-') usage_fail("--seed expects a non-negative integer, got '" + seed_text + "'");
  const std::string catalog_path = args.get("catalog", "tableware");
  const Catalog catalog = catalog_path == "tableware" ? make_tableware() : load_catalog(catalog_path);
  const sim::DatasetSummary s = sim::write_dataset(catalog, spec, uint64_t(seed), args.positional()[1]);
  std::printf("%s: %d scenes, %d images, %d instances in %.2f s (%d draws, %d physics steps, max penetration %.3f mm)\n",
              spec.name.c_str(), s.scenes, s.images, s.instances, s.seconds, s.attempts, s.physics_steps,
              s.max_penetration * 1000);
  return 0;
}

}  // namespace srp::cli
