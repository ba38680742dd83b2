// Task-suite benchmark (JSON on stdout): generated tray tasks (execute/task_suite.hpp) and the ten
// built-in ones, each run closed loop on the simulated robot — with perception (DIGEST perceives
// the goal, the start, every place and the end) and with true poses (planning and re-observation
// from the simulator's true scenes) — and judged in the simulator's TRUE final scene
// (execute/task_verdict.hpp: goal relations, resting as in the goal, support, penetration,
// stability). Prints success rates per mode, failure classes, per-family success, and the median
// and p95 seconds per task.
//
// Usage: bench_tasks [--count N=100] [--seed S=1] [--mode both|true|perceived] [--builtin 0|1]
//                    [--jobs J=2] [--first K] [--verbose]
// --first K runs tasks K.. of the suite only (the suite stays the same for a seed).
#include "core/error.hpp"
#include "execute/task_suite.hpp"
#include "execute/tray_tasks.hpp"
#include "model/tableware.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <thread>

using namespace srp;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
  return v[i];
}

// One failure class per failed task: the first thing that went wrong.
std::string failure_class(const execute::TrayTaskResult& r) {
  const std::string& m = r.message;
  if (!m.empty()) {
    if (m.find("grasps (") != std::string::npos) return "no reachable grasp";
    if (m.find("no feasible place") != std::string::npos) return "no feasible place";
    if (m.find("not in the initial scene") != std::string::npos) return "object not perceived";
    if (m.find("deviates") != std::string::npos) return "observed scene deviates (no replans left)";
    if (m.find("motion planning") != std::string::npos || m.find("no transit") != std::string::npos) return "no transit path";
    if (m.find("collided") != std::string::npos) return "arm collided in execution";
    if (m.find("grasp: ") != std::string::npos) return "grasp closed on nothing";
    if (m.find("goal relations that do not hold") == std::string::npos) return "task planning: " + m.substr(0, m.find(':'));
  }
  const execute::TaskVerdict& v = r.verdict;
  if (!v.supported) return "object left floating";
  if (!v.penetration_free) return "objects interpenetrate";
  if (!v.relations_hold) return "goal relations missing in the true scene";
  if (!v.rest_as_goal) return "object not resting as in the goal";
  if (!v.stable) return "unstable final scene";
  return "other";
}

struct Mode {
  std::string name;
  bool true_poses;
};

struct Settings {
  int count = 100, jobs = 2, first = 0;
  uint64_t seed = 1;
  bool builtin = true, verbose = false;
  std::string mode = "both";
};

// Exits with status 2 on a bad argument.
Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    auto value = [&](const char* name) -> const char* {
      if (std::strcmp(argv[i], name) != 0) return nullptr;
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_tasks: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (const char* v = value("--count")) s.count = std::atoi(v);
    else if (const char* v = value("--seed")) s.seed = std::strtoull(v, nullptr, 10);
    else if (const char* v = value("--mode")) s.mode = v;
    else if (const char* v = value("--builtin")) s.builtin = std::atoi(v) != 0;
    else if (const char* v = value("--jobs")) s.jobs = std::max(1, std::atoi(v));
    else if (const char* v = value("--first")) s.first = std::max(0, std::atoi(v));
    else if (std::strcmp(argv[i], "--verbose") == 0) s.verbose = true;
    else {
      std::fprintf(stderr, "bench_tasks: unknown argument '%s'\n", argv[i]);
      std::exit(2);
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings settings = parse(argc, argv);
  const int count = settings.count, jobs = settings.jobs, first = settings.first;
  const uint64_t seed = settings.seed;
  const bool builtin = settings.builtin, verbose = settings.verbose;
  const std::string mode = settings.mode;
  std::vector<Mode> modes;
  if (mode == "both" || mode == "true") modes.push_back({"true_poses", true});
  if (mode == "both" || mode == "perceived") modes.push_back({"perceived", false});
  if (modes.empty()) {
    std::fprintf(stderr, "bench_tasks: --mode must be both, true or perceived\n");
    return 2;
  }
  try {
    const motion::RobotModel robot = motion::load_robot(std::string(SRP_SOURCE_DIR) + "/data/robots/fetch_like.robot.json");
    const Catalog catalog = make_tableware();
    execute::TaskSuiteOptions so;
    so.count = count;
    so.seed = seed;
    so.threads = jobs;
    const auto g0 = std::chrono::steady_clock::now();
    std::vector<execute::TrayTask> suite = execute::generate_tray_tasks(catalog, robot, so);
    const double generation_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
    const size_t generated = suite.size();
    if (first > 0) suite.erase(suite.begin(), suite.begin() + std::min(suite.size(), size_t(first)));
    std::vector<std::pair<std::string, std::vector<execute::TrayTask>>> sets{{"generated", suite}};
    if (builtin) sets.push_back({"builtin", execute::builtin_tray_tasks(catalog, robot, 1)});
    nlohmann::json out;
    out["seed"] = seed;
    out["requested"] = count;
    out["tasks_generated"] = generated;
    out["generation_s"] = generation_s;
    out["jobs"] = jobs;
    for (const auto& [set_name, tasks] : sets)
      for (const Mode& m : modes) {
        std::vector<execute::TrayTaskResult> results(tasks.size());
        std::vector<double> seconds(tasks.size());
        std::atomic<size_t> next{0};
        auto worker = [&] {
          for (size_t i; (i = next++) < tasks.size();) {
            execute::TrayTaskOptions o;
            o.true_poses = m.true_poses;
            o.estimate.threads = 1;
            const auto t0 = std::chrono::steady_clock::now();
            results[i] = execute::run_tray_task(robot, catalog, tasks[i], o);
            seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            results[i].goal_view = results[i].start_view = results[i].final_view = {};
          }
        };
        std::vector<std::thread> pool;
        for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
        int ok = 0, relations_ok = 0, floating = 0, penetrating = 0;
        std::map<std::string, int> failures;
        std::map<std::string, std::pair<int, int>> by_family;  // ok, total
        nlohmann::json failed = nlohmann::json::array();
        for (size_t i = 0; i < tasks.size(); ++i) {
          const auto& r = results[i];
          ok += r.true_success;
          relations_ok += r.verdict.relations_hold;
          floating += !r.verdict.supported;
          penetrating += !r.verdict.penetration_free;
          for (const std::string& f : {tasks[i].goal_family, tasks[i].start_family})
            if (!f.empty()) by_family[f].first += r.true_success, by_family[f].second += 1;
          if (r.true_success) continue;
          ++failures[failure_class(r)];
          nlohmann::json steps = nlohmann::json::array();
          for (const auto& s : r.executed) steps.push_back(s.action + (s.success ? "" : " FAILED: " + s.message));
          failed.push_back({{"task", r.name},
                            {"class", failure_class(r)},
                            {"message", r.message},
                            {"problems", r.verdict.problems},
                            {"steps", steps},
                            {"planning_notes", r.planning_notes}});
          if (verbose) std::fprintf(stderr, "%s [%s] %s: %s\n", set_name.c_str(), m.name.c_str(), r.name.c_str(), failure_class(r).c_str());
        }
        std::vector<size_t> by_time(tasks.size());
        for (size_t i = 0; i < tasks.size(); ++i) by_time[i] = i;
        std::sort(by_time.begin(), by_time.end(), [&](size_t a, size_t b) { return seconds[a] > seconds[b]; });
        nlohmann::json slowest = nlohmann::json::array();
        for (size_t k = 0; k < std::min<size_t>(3, by_time.size()); ++k)
          slowest.push_back({{"task", results[by_time[k]].name}, {"seconds", seconds[by_time[k]]}, {"replans", results[by_time[k]].replans}});
        nlohmann::json fam;
        for (const auto& [f, c] : by_family) fam[f] = {{"succeeded", c.first}, {"tasks", c.second}};
        out[set_name][m.name] = {{"tasks", tasks.size()},
                                 {"succeeded", ok},
                                 {"success_rate", tasks.empty() ? 0.0 : double(ok) / double(tasks.size())},
                                 {"relations_hold", relations_ok},
                                 {"left_floating", floating},
                                 {"interpenetrating", penetrating},
                                 {"failures", failures},
                                 {"by_family", fam},
                                 {"median_s_per_task", quantile(seconds, 0.5)},
                                 {"p95_s_per_task", quantile(seconds, 0.95)},
                                 {"slowest", slowest},
                                 {"failed", failed}};
      }
    out["targets"] = {{"generated_perceived", 0.95}, {"generated_true_poses", 0.98}, {"builtin", 1.0}};
    std::printf("%s\n", out.dump(2).c_str());
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_tasks: %s\n", e.what());
    return 1;
  }
  return 0;
}
