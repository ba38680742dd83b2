// srp run --goal GOAL.json --start START.json: one custom tray task end to end on the simulated
// robot — the goal and the start (scene JSON, any frame with camera_from_table) are set up in the
// simulator, perceived from its head camera with DIGEST (or taken as they are with --true-poses),
// planned, executed closed loop and judged in the simulator's true final scene; writes the same
// picture strip and report as `srp tray-demo`, plus the perceived goal, start and end scenes and
// the true end scene as scene JSON. Exit code 0 when the task succeeded in the true
// scene, 1 otherwise (or on an error).
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/data_dir.hpp"
#include "cli/help.hpp"
#include "cli/task_report.hpp"
#include "execute/tray_tasks.hpp"
#include "io/scene_json.hpp"
#include "model/tableware.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::cli {

int cmd_run(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "run");
  if (!args.has("goal") || !args.has("start")) usage_fail("--goal and --start are required");
  if (!args.positional().empty()) usage_fail("srp run takes no arguments, only options");
  const SceneFile goal = read_scene_json(args.get("goal"));
  const SceneFile start = read_scene_json(args.get("start"));
  const std::string catalog_path = args.get("catalog", "tableware");
  const Catalog catalog = catalog_path == "tableware" ? make_tableware() : load_catalog(catalog_path);
  const motion::RobotModel robot = motion::load_robot(args.has("robot") ? args.get("robot") : data_file("robots/fetch_like.robot.json", "--robot"));
  const std::filesystem::path out = args.get("out", "srp-run");
  std::filesystem::create_directories(out);
  const std::string name = std::filesystem::path(args.get("goal")).stem().string() + " from " +
                           std::filesystem::path(args.get("start")).stem().string();
  execute::TrayTaskOptions options;
  options.true_poses = args.has("true-poses");
  options.execute.max_replans = args.get_int("replans", options.execute.max_replans);
  if (options.execute.max_replans < 0) usage_fail("--replans must be >= 0");
  const execute::TrayTaskResult r =
      execute::run_tray_task(robot, catalog, execute::tray_task_from_scenes(name, goal.scene, start.scene), options);
  const nlohmann::json report = report_task(r, out.string(), "task");
  std::ofstream(out / "report.json") << report.dump(2) << "\n";
  // The scenes as the robot saw them, and the true end (scene JSON, for srp graph / srp render).
  write_scene_json(r.goal_scene, (out / "goal-perceived.json").string());
  write_scene_json(r.start_scene, (out / "start-perceived.json").string());
  write_scene_json(r.final_scene, (out / "final-perceived.json").string());
  write_scene_json(r.true_final_scene, (out / "final-true.json").string());
  std::printf("%s in the simulator's true scene; picture and report: %s\n", r.true_success ? "goal reached" : "goal NOT reached",
              out.string().c_str());
  return r.true_success ? 0 : 1;
}

}  // namespace srp::cli
