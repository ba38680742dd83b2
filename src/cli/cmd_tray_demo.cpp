// srp tray-demo: the end-to-end tray-setting demonstration (execute/tray_tasks.hpp) — per task a
// picture strip (goal | start | end, depth overlays from the head camera) and a JSON report with
// the estimated graphs; prints one line per task and the success count.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/data_dir.hpp"
#include "execute/tray_tasks.hpp"
#include "io/image_io.hpp"
#include "model/tableware.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::cli {

namespace {

RgbImage strip(const std::vector<const execute::Observation*>& views) {
  const int w = views.front()->camera.width, h = views.front()->camera.height, gap = 8;
  RgbImage out(int(views.size()) * w + (int(views.size()) - 1) * gap, h, {255, 255, 255});
  for (size_t k = 0; k < views.size(); ++k) {
    const RgbImage o = make_overlay(views[k]->depth, *views[k]->labels, nullptr);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) out.at(int(k) * (w + gap) + x, y) = o.at(x, y);
  }
  return out;
}

}  // namespace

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
    const std::string stem = "task-" + std::to_string(i + 1);
    write_rgb_png(strip({&r.goal_view, &r.start_view, &r.final_view}), (out / (stem + ".png")).string());
    report.push_back({{"task", r.name}, {"success", r.success}, {"true_success", r.true_success},
                      {"goal_relations", r.goal_relations}, {"start_relations", r.start_relations},
                      {"final_relations", r.final_relations}, {"missing", r.missing}, {"steps", r.steps},
                      {"replans", r.replans}, {"message", r.message}, {"perception_s", r.perception_s},
                      {"planning_s", r.planning_s}, {"execution_s", r.execution_s}, {"strip", stem + ".png"}});
    std::printf("%-40s %s  steps %2d  replans %d  perception %.1f s  planning %.2f s  execution %.1f s%s%s\n", r.name.c_str(),
                r.success ? "ok  " : "FAIL", r.steps, r.replans, r.perception_s, r.planning_s, r.execution_s,
                r.message.empty() ? "" : "  ", r.message.c_str());
    std::fflush(stdout);
  }
  std::ofstream(out / "report.json") << report.dump(2) << "\n";
  std::printf("tray setting: %d/%zu tasks reached their goal relations (estimated final scene); %d/%zu in the simulator's true scene\n",
              succeeded, tasks.size(), truly, tasks.size());
  std::printf("pictures and report: %s\n", out.string().c_str());
  return 0;
}

}  // namespace srp::cli
