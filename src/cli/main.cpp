// srp — the command-line tool over libsrp. Thin: parses flags, calls the library, writes files.
#include "cli/commands.hpp"
#include "core/error.hpp"

#include <cstdio>
#include <cstring>
#include <exception>

namespace {

const char* kUsage =
    "usage: srp <command> [options]\n"
    "\n"
    "commands:\n"
    "  demo [--out DIR]                      write the tableware catalog, render the bundled scene,\n"
    "                                        write depth/label/overlay PNGs (default DIR: srp-demo)\n"
    "  tableware DIR                         write the built-in tableware set (PLY + catalog.json)\n"
    "  catalog PATH                          list a catalog (catalog JSON or BOP models folder)\n"
    "  render SCENE.json [--catalog PATH] [--out DIR] [--backend cpu|osmesa] [--lod K]\n"
    "                    [--color RGB.png]   render a scene file to depth.png (mm), labels.png,\n"
    "                                        overlay.png\n"
    "  gen SET OUT_DIR [--seed S] [--catalog PATH|tableware] [--scenes N] [--images K]\n"
    "      [--det-jitter F] [--det-confusion P] [--det-false-positives K]\n"
    "                                        write a synthetic BOP benchmark set: household-3dof,\n"
    "                                        clutter-6dof or tray (physically settled, Kinect noise)\n"
    "  gen tasks OUT_DIR [--seed S] [--count N]\n"
    "                                        write generated tray tasks (goal.json + start.json each)\n"
    "  estimate --catalog PATH|tableware --depth D.png --camera CAMERA.json --count N\n"
    "           (--detections DET.json | --detector linemod [--detector-cache FILE]\n"
    "            [--detector-views V] [--detector-rolls R] [--detector-distances MIN:MAX:N]\n"
    "            [--match-threshold T])\n"
    "           [--rgb R.png] [--out SCENE.json] [--overlay OUT.png] [--detections-out DET.json]\n"
    "           [--mode 6dof|3dof] [--particles P] [--iterations I] [--seed S] [--threads T]\n"
    "           [--budget SECONDS] [--fine-particles P] [--roi-side PX] [--coarse-roi-side PX]\n"
    "           [--coarse-lod K] [--coarse-fraction F] [--fine-lod K]\n"
    "           [--config default|reference] [--renderer cpu|osmesa] [--full-frame] [--no-turn-check]\n"
    "           [--no-table-support] [--min-box-span F] [--refine-sweeps N]\n"
    "                                        DIGEST on one frame: poses printed, scene JSON, overlay\n"
    "  bench DATASET [--out RESULTS.csv] [--detections FILE | --detector linemod [detector opts]\n"
    "        [--extra-detections E]] [--scenes N] [--images K] [estimate opts]\n"
    "                                        DIGEST over a BOP dataset; writes a BOP results CSV\n"
    "  eval DATASET RESULTS.csv [--json] [--scenes N] [--images K] [--symmetries FILE|geometric]\n"
    "                                        pose errors of a BOP results CSV: the (dt, dtheta) grid,\n"
    "                                        BOP AR (VSD, MSSD, MSPD) and run time; symmetries from\n"
    "                                        FILE or found in the meshes instead of models_info's\n"
    "  symmetries PATH [--tolerance MM] [--out FILE] [--tests]\n"
    "                                        the geometric symmetries of a catalog's meshes; FILE in\n"
    "                                        models_info format, for eval --symmetries\n"
    "  graph SCENE.json [--catalog PATH|tableware] [--dot OUT.dot] [--json OUT.json] [--svg OUT.svg]\n"
    "        [--no-near] [--near-factor F]   the scene graph: relations printed, JSON, DOT, SVG\n"
    "                                        (SVG through Graphviz's dot when it is on PATH)\n"
    "  plan --init A.json --goal B.json [--catalog PATH|tableware] [--pddl DIR]\n"
    "       [--planner bfs|astar|gbfs] [--domain D.pddl] [--max-nodes N] [--time-limit S]\n"
    "       [--near PARENT_ID:CHILD_ID,...] [--no-near] [--near-factor F]\n"
    "                                        the pick/place plan that makes B's relations true, each\n"
    "                                        step with the relation it establishes; DIR gets the PDDL\n"
    "  tray-demo [--out DIR] [--tasks N] [--robot CONFIG.json] [--seed S]\n"
    "                                        the end-to-end demo: 5 tray goals x 2 starts perceived,\n"
    "                                        planned and executed on the simulated robot\n"
    "  run --goal GOAL.json --start START.json [--out DIR] [--true-poses] [--robot CONFIG.json]\n"
    "      [--catalog PATH|tableware] [--replans N]\n"
    "                                        one custom task: set up in the simulator, perceived,\n"
    "                                        planned, executed and judged in the true final scene\n"
    "  version                               print the library version\n";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const char* cmd = argv[1];
  // `srp COMMAND --help` (or -h) anywhere after the command: the usage, not a parse error.
  for (int i = 2; i < argc; ++i)
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  try {
    if (!std::strcmp(cmd, "version")) {
      std::printf("srp %d.%d.%d\n", SRP_VERSION_MAJOR, SRP_VERSION_MINOR, SRP_VERSION_PATCH);
      return 0;
    }
    if (!std::strcmp(cmd, "demo")) return srp::cli::cmd_demo(argc, argv);
    if (!std::strcmp(cmd, "tableware")) return srp::cli::cmd_tableware(argc, argv);
    if (!std::strcmp(cmd, "catalog")) return srp::cli::cmd_catalog(argc, argv);
    if (!std::strcmp(cmd, "render")) return srp::cli::cmd_render(argc, argv);
    if (!std::strcmp(cmd, "gen")) return srp::cli::cmd_gen(argc, argv);
    if (!std::strcmp(cmd, "eval")) return srp::cli::cmd_eval(argc, argv);
    if (!std::strcmp(cmd, "graph")) return srp::cli::cmd_graph(argc, argv);
    if (!std::strcmp(cmd, "plan")) return srp::cli::cmd_plan(argc, argv);
    if (!std::strcmp(cmd, "tray-demo")) return srp::cli::cmd_tray_demo(argc, argv);
    if (!std::strcmp(cmd, "run")) return srp::cli::cmd_run(argc, argv);
    if (!std::strcmp(cmd, "estimate")) return srp::cli::cmd_estimate(argc, argv);
    if (!std::strcmp(cmd, "bench")) return srp::cli::cmd_bench(argc, argv);
    if (!std::strcmp(cmd, "symmetries")) return srp::cli::cmd_symmetries(argc, argv);
    std::fprintf(stderr, "srp: unknown command '%s'\n\n%s", cmd, kUsage);
    return 2;
  } catch (const srp::Error& e) {
    std::fprintf(stderr, "srp %s: error: %s\n", cmd, e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srp %s: internal error: %s\n", cmd, e.what());
    return 1;
  }
}
