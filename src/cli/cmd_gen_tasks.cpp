// srp gen tasks OUT_DIR [--seed S] [--count N]: the generated tray-task suite
// (execute/task_suite.hpp) as files — OUT_DIR/task-NNN/{goal,start}.json (scene JSON seen from the
// simulated robot's head camera, with camera_from_table) and OUT_DIR/tasks.json listing each
// task's name, families and relations. Each pair runs with `srp run --goal ... --start ...`.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/data_dir.hpp"
#include "cli/help.hpp"
#include "execute/closed_loop.hpp"
#include "execute/task_suite.hpp"
#include "io/scene_json.hpp"
#include "model/tableware.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace srp::cli {

int cmd_gen_tasks(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "gen");
  if (args.positional().size() != 2) usage_fail("expected one argument: srp gen tasks OUT_DIR [--seed S] [--count N]");
  for (const char* other : {"catalog", "scenes", "images", "det-jitter", "det-confusion", "det-false-positives"})
    if (args.has(other)) usage_fail(std::string("--") + other + " is not an option of srp gen tasks");
  execute::TaskSuiteOptions o;
  o.count = args.get_int("count", o.count);
  const int seed = args.get_int("seed", 1);
  if (seed < 0) usage_fail("--seed expects a non-negative integer");
  o.seed = uint64_t(seed);
  o.threads = 2;
  const motion::RobotModel robot = motion::load_robot(args.has("robot") ? args.get("robot") : data_file("robots/fetch_like.robot.json", "--robot"));
  const Catalog catalog = make_tableware();
  const std::vector<execute::TrayTask> tasks = execute::generate_tray_tasks(catalog, robot, o);
  const std::filesystem::path out = args.positional()[1];
  const Camera camera = execute::SimOptions{}.camera;
  const Pose camera_from_table = execute::head_camera_from_table(robot, robot.table_from_base);
  nlohmann::json index = nlohmann::json::array();
  for (size_t i = 0; i < tasks.size(); ++i) {
    char dir[32];
    std::snprintf(dir, sizeof dir, "task-%03zu", i + 1);
    std::filesystem::create_directories(out / dir);
    const Scene goal = execute::scene_of_placed(tasks[i].goal, camera, camera_from_table);
    const Scene start = execute::scene_of_placed(tasks[i].start, camera, camera_from_table);
    write_scene_json(goal, (out / dir / "goal.json").string());
    write_scene_json(start, (out / dir / "start.json").string());
    index.push_back({{"name", tasks[i].name},
                     {"goal_family", tasks[i].goal_family},
                     {"start_family", tasks[i].start_family},
                     {"goal", std::string(dir) + "/goal.json"},
                     {"start", std::string(dir) + "/start.json"},
                     {"goal_relations", execute::relation_summary(catalog, goal)},
                     {"start_relations", execute::relation_summary(catalog, start)}});
  }
  std::ofstream(out / "tasks.json") << index.dump(2) << "\n";
  std::printf("tasks: %zu of %d generated (seed %d) in %s\n", tasks.size(), o.count, seed, out.string().c_str());
  return 0;
}

}  // namespace srp::cli
