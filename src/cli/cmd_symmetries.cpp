// srp symmetries PATH [--tolerance MM] [--out FILE] [--tests]: the geometric symmetries of each
// object of a catalog (model/geometric_symmetry.hpp), printed, and written as BOP models_info
// symmetry fields (millimetres) for `srp eval --symmetries FILE`.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "model/bop_symmetries.hpp"
#include "model/catalog.hpp"
#include "model/geometric_symmetry.hpp"

#include <cstdio>

namespace srp::cli {

int cmd_symmetries(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "symmetries");
  if (args.positional().size() != 1) usage_fail("expected one argument: srp symmetries PATH [options]");
  SymmetrySearchOptions options;
  options.tolerance = args.get_double("tolerance", options.tolerance * 1000) / 1000;
  if (!(options.tolerance > 0)) usage_fail("--tolerance: must be > 0 (millimetres)");
  Catalog catalog = load_catalog(args.positional()[0]);
  std::printf("tolerance %.1f mm (largest surface deviation of a symmetry)\n", options.tolerance * 1000);
  for (ObjectModel& o : catalog.objects) {
    const GeometricSymmetries found = find_geometric_symmetries(o.mesh, options);
    apply_symmetries(found, o);
    char what[80] = "no continuous axis";
    if (found.continuous)
      std::snprintf(what, sizeof what, "continuous axis (%.3f, %.3f, %.3f)", found.axis.x(), found.axis.y(), found.axis.z());
    std::printf("%4d %-24s %s, %zu discrete turn(s)\n", o.id, o.name.c_str(), what, found.discrete.size());
    if (args.has("tests"))
      for (const SymmetryTest& t : found.tests)
        std::printf("       %-52s deviation %6.2f mm %s\n", t.name.c_str(), t.deviation * 1000, t.accepted ? "yes" : "");
  }
  if (args.has("out")) {
    write_symmetry_file(catalog, args.get("out"));
    std::printf("-> %s\n", args.get("out").c_str());
  }
  return 0;
}

}  // namespace srp::cli
