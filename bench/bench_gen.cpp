// Time to write a 20-scene synthetic benchmark set (srp gen's work), per named set. JSON out.
//   bench_gen [SET ...]   (default: clutter-6dof household-3dof)
#include "model/tableware.hpp"
#include "sim/benchmark_sets.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> sets;
  for (int i = 1; i < argc; ++i) sets.push_back(argv[i]);
  if (sets.empty()) sets = {"clutter-6dof", "household-3dof"};
  const srp::Catalog catalog = srp::make_tableware();
  const std::string out = (std::filesystem::temp_directory_path() / "srp-bench-gen").string();
  std::printf("{\n  \"bench\": \"gen\",\n  \"scenes\": 20,\n  \"results\": [");
  for (size_t k = 0; k < sets.size(); ++k) {
    std::filesystem::remove_all(out);
    const auto spec = srp::sim::with_scene_count(srp::sim::benchmark_set(sets[k]), 20);
    const auto s = srp::sim::write_dataset(catalog, spec, 1, out);
    std::printf("%s\n    {\"set\": \"%s\", \"seconds\": %.3f, \"scenes\": %d, \"instances\": %d, \"draws\": %d, "
                "\"physics_steps\": %d, \"max_penetration_mm\": %.4f}",
                k ? "," : "", sets[k].c_str(), s.seconds, s.scenes, s.instances, s.attempts, s.physics_steps,
                s.max_penetration * 1000);
    std::fflush(stdout);
  }
  std::printf("\n  ]\n}\n");
  std::filesystem::remove_all(out);
  return 0;
}
