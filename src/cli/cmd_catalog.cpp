// srp tableware DIR, srp catalog PATH
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "model/catalog.hpp"
#include "model/tableware.hpp"

#include <cstdio>

namespace srp::cli {

int cmd_tableware(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "tableware");
  if (args.positional().size() != 1) usage_fail("expected one argument: srp tableware DIR");
  const std::string path = write_tableware(args.positional()[0]);
  std::printf("%s\n", path.c_str());
  return 0;
}

static const char* support_name(Support s) {
  return s == Support::On ? "on" : s == Support::In ? "in" : "none";
}
static const char* symmetry_name(Symmetry s) {
  return s == Symmetry::Continuous ? "continuous" : s == Symmetry::Discrete ? "discrete" : "none";
}

int cmd_catalog(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "catalog");
  if (args.positional().size() != 1) usage_fail("expected one argument: srp catalog PATH");
  const Catalog catalog = load_catalog(args.positional()[0]);
  std::printf("%-4s %-16s %9s %8s  %-10s %-7s %6s  %s\n", "id", "name", "triangles", "diam_mm", "symmetry",
              "support", "grasps", "lods");
  for (const ObjectModel& o : catalog.objects) {
    std::string lods;
    for (const Mesh& m : o.lods) lods += (lods.empty() ? "" : ",") + std::to_string(m.num_triangles());
    std::printf("%-4d %-16s %9zu %8.1f  %-10s %-7s %6zu  %s\n", o.id, o.name.c_str(), o.mesh.num_triangles(),
                o.diameter * 1000, symmetry_name(o.symmetry), support_name(o.support), o.grasps.size(), lods.c_str());
  }
  return 0;
}

}  // namespace srp::cli
