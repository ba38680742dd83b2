// srp tray-demo: the end-to-end tray-setting demonstration (execute/tray_tasks.hpp) — per task a
// picture strip and a JSON report entry (cli/task_report.hpp); prints one line per task and the
// success counts (estimated final scene; simulator's true scene, execute/task_verdict.hpp).
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/data_dir.hpp"
#include "cli/help.hpp"
#include "cli/task_report.hpp"
#include "execute/tray_tasks.hpp"
#include "model/tableware.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::cli {

int cmd_tray_demo(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "tray-demo");
  if (!args.positional().empty()) usage_fail("srp tray-demo takes no arguments, only options");
  const std::filesystem::path out = args.get("out", "srp-tray-demo");
  std::filesystem::create_directories(out);
  const motion::RobotModel robot = motion::load_robot(args.has("robot") ? args.get("robot") : data_file("robots/fetch_like.robot.json", "--robot"));
  const Catalog catalog = make_tableware();
  std::vector<execute::TrayTask> tasks = execute::builtin_tray_tasks(catalog, robot, uint64_t(args.get_int("seed", 1)));
  const int limit = args.get_int("tasks", int(tasks.size()));
  if (limit < int(tasks.size())) tasks.resize(size_t(std::max(0, limit)));
  nlohmann::json report = nlohmann::json::array();
  int succeeded = 0, truly = 0;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const execute::TrayTaskResult r = execute::run_tray_task(robot, catalog, tasks[i], {});
    succeeded += r.success;
    truly += r.true_success;
    report.push_back(report_task(r, out.string(), "task-" + std::to_string(i + 1)));
  }
  std::ofstream(out / "report.json") << report.dump(2) << "\n";
  std::printf("tray setting: %d/%zu tasks reached their goal relations (estimated final scene); %d/%zu in the simulator's true scene\n",
              succeeded, tasks.size(), truly, tasks.size());
  std::printf("pictures and report: %s\n", out.string().c_str());
  return 0;
}

}  // namespace srp::cli
