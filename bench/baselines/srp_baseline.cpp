// srp_baseline: the paper's pose-estimation baselines over a BOP dataset, given the same
// detections as `srp bench` (detections_gt.json, else the GT visible boxes), writing the BOP
// results CSV that `srp eval` scores.
//   srp_baseline DATASET --method fpfh|ppf|bficp [--out CSV] [--scenes N] [--images K] [--seed S]
// fpfh: FPFH + RANSAC + ICP (PCL); ppf: PPF + ICP (OpenCV surface_matching); bficp: brute-force
// ICP. Prints one JSON line: images, detections, poses, median seconds per image, the CSV.
#include "baseline_common.hpp"
#include "cli/args.hpp"

#include <nlohmann/json.hpp>
#include <pcl/console/print.h>

#include <algorithm>
#include <cstdio>
#include <exception>

namespace {

constexpr const char* kUsage =
    "usage: srp_baseline DATASET --method fpfh|ppf|bficp [--out CSV] [--scenes N] [--images K] [--seed S]\n";

int run(int argc, char** argv) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // ICP reports too few correspondences as an error
  srp::cli::Args args(argc, argv, 1);
  args.allow_only({"method", "out", "scenes", "images", "seed"});
  if (args.positional().size() != 1 || !args.has("method")) srp::fail(SRP_E_INVALID_ARG, kUsage);
  srp::baselines::RunOptions options;
  options.method = args.get("method");
  options.max_scenes = args.get_int("scenes", options.max_scenes);
  options.max_images = args.get_int("images", options.max_images);
  const int seed = args.get_int("seed", 1);
  if (seed < 0) srp::fail(SRP_E_INVALID_ARG, "--seed must be >= 0");
  options.seed = uint64_t(seed);
  const std::string out = args.get("out", "baseline_" + options.method + ".csv");

  std::vector<srp::BopResult> results;
  const srp::baselines::RunSummary s = srp::baselines::run_baseline(args.positional()[0], options, results);
  srp::write_results_csv(results, out);
  std::vector<double> sorted = s.seconds;
  std::sort(sorted.begin(), sorted.end());
  const nlohmann::json summary = {{"method", options.method},
                                  {"images", s.images},
                                  {"detections", s.detections},
                                  {"poses", s.estimated},
                                  {"median_seconds_per_image", sorted.empty() ? 0.0 : sorted[sorted.size() / 2]},
                                  {"csv", out}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const srp::Error& e) {
    std::fprintf(stderr, "srp_baseline: error: %s\n", e.what());
    return e.code() == SRP_E_INVALID_ARG ? 2 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srp_baseline: internal error: %s\n", e.what());
    return 1;
  }
}
