// Manipulation benchmark (JSON on stdout): random tray-setting tasks from the benchmark world — the
// goal a settled `tray` scene (a tray with 3-5 objects on/in/near it), the start the same objects
// scattered upright on the table where the arm reaches from above — planned with the bundled Fetch-like robot (task + motion) and
// executed open loop on the simulated robot. Reports the median motion-planning time per pick and
// per place (target < 0.5 s), the success rate (target >= 95 %) with failures by category, and the
// end-to-end seconds per task.  Usage: bench_motion [tasks=50] [seed=1]
#include "core/error.hpp"
#include "execute/closed_loop.hpp"
#include "execute/sim_robot.hpp"
#include "execute/tray_tasks.hpp"
#include "motion/workspace.hpp"
#include "model/tableware.hpp"
#include "motion/task_and_motion.hpp"
#include "perceive/synthetic_scene.hpp"
#include "sim/benchmark_sets.hpp"
#include "sim/scatter.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

using namespace srp;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

Scene to_scene(const std::vector<sim::PlacedObject>& objects, const Pose& camera_from_table) {
  Scene s;
  s.camera = Camera{572.4114, 573.57043, 325.2611, 242.04899, 640, 480};
  s.camera_from_table = camera_from_table;
  for (const auto& o : objects) s.objects.push_back({o.object_id, camera_from_table * o.table_from_object, 1.0});
  return s;
}

std::string category(const std::string& message) {
  if (message.find("pick ") != std::string::npos && message.find("grasps") != std::string::npos) return "no reachable grasp";
  if (message.find("no feasible place") != std::string::npos) return "no feasible place";
  if (message.find("motion planning") != std::string::npos) return "no transit path";
  if (message.find("goal relations") != std::string::npos) return "goal not reached in simulation";
  if (message.find("scatter") != std::string::npos) return "no start scene (scatter)";
  return "task planning";
}

}  // namespace

int main(int argc, char** argv) {
  const int tasks = argc > 1 ? std::atoi(argv[1]) : 50;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const motion::RobotModel robot = motion::load_robot(std::string(SRP_SOURCE_DIR) + "/data/robots/fetch_like.robot.json");
  const Catalog catalog = make_tableware();
  const sim::SceneSpec spec = sim::benchmark_set("tray").scene;
  const Pose camera_from_table = camera_from_table_looking_down(1.2, 50);
  // The cluttered starts lie where the arm reaches from above, as the demo's do.
  const motion::TableReach reach(robot, robot.table_from_base, execute::start_region());
  std::vector<double> pick_s, place_s, task_s, plan_s;
  std::map<std::string, int> failures;
  int succeeded = 0, replans = 0, actions = 0;
  for (int t = 0; t < tasks; ++t) {
    sim::Rng rng(sim::Rng::derive(seed, uint64_t(t)));
    const auto t0 = std::chrono::steady_clock::now();
    try {
      sim::SceneSpec s = spec;
      s.object_count = rng.uniform_int(4, 6);
      const sim::GeneratedScene goal_scene = sim::generate_scene(catalog, s, rng);
      // The start: the tray where the goal has it, the other objects scattered upright around it.
      std::vector<int> ids;
      std::vector<sim::PlacedObject> start;
      for (const auto& o : goal_scene.objects)
        if (catalog.find(o.object_id)->support == Support::In && start.empty()) start.push_back(o);
        else ids.push_back(o.object_id);
      const auto scattered = sim::scatter_upright(catalog, ids, execute::start_region(), rng, 0.02, start,
                                                  [&](const Eigen::Vector2d& xy, double) { return reach.reachable(xy); });
      start.insert(start.end(), scattered.begin(), scattered.end());
      const Scene init = to_scene(start, camera_from_table), goal = to_scene(goal_scene.objects, camera_from_table);
      const motion::TaskPlanner planner = [&](const Scene& from, const motion::PlanConstraints& constraints) {
        scene::RearrangeOptions o;
        motion::apply_constraints(constraints, o.search);
        return scene::plan_rearrangement(catalog, from, &goal, nullptr, o);
      };
      motion::ManipulationOptions mo;
      mo.planner.seed = seed + uint64_t(t);
      const auto p0 = std::chrono::steady_clock::now();
      const motion::TaskMotionPlan plan = motion::plan_task_and_motion(robot, catalog, init, &goal, planner, mo);
      plan_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count());
      replans += plan.replans;
      for (const auto& a : plan.motion.actions) (a.pick ? pick_s : place_s).push_back(a.planning_seconds), ++actions;
      execute::SimulatedRobot simulated(robot, catalog, init, execute::SimOptions{});
      execute::ExecuteOptions eo;
      eo.perceive = false;
      eo.motion = mo;
      const execute::ExecutionReport r = execute::execute_plan(robot, catalog, init, goal, planner, plan, simulated, eo);
      // Judge the true (settled) scene, not the expectation.
      const auto want = execute::relation_summary(catalog, goal), got = execute::relation_summary(catalog, simulated.scene());
      bool ok = r.success;
      for (const auto& rel : want) ok = ok && std::find(got.begin(), got.end(), rel) != got.end();
      if (ok) ++succeeded;
      else {
        ++failures[category(r.message.empty() ? "goal relations" : r.message)];
        if (std::getenv("SRP_BENCH_VERBOSE")) std::fprintf(stderr, "task %d: %s\n", t, r.message.c_str());
      }
    } catch (const Error& e) {
      ++failures[category(e.what())];
      if (std::getenv("SRP_BENCH_VERBOSE")) std::fprintf(stderr, "task %d: %s\n", t, e.what());
    }
    task_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  nlohmann::json out;
  out["tasks"] = tasks;
  out["start_region_reachable_fraction"] = reach.fraction();
  out["seed"] = seed;
  out["succeeded"] = succeeded;
  out["success_rate"] = tasks ? double(succeeded) / tasks : 0.0;
  out["failures"] = failures;
  out["actions"] = actions;
  out["replans"] = replans;
  out["median_pick_planning_s"] = median(pick_s);
  out["median_place_planning_s"] = median(place_s);
  out["max_pick_planning_s"] = pick_s.empty() ? 0.0 : *std::max_element(pick_s.begin(), pick_s.end());
  out["max_place_planning_s"] = place_s.empty() ? 0.0 : *std::max_element(place_s.begin(), place_s.end());
  out["median_task_planning_s"] = median(plan_s);
  out["median_end_to_end_s_per_task"] = median(task_s);
  out["targets"] = {{"median_planning_s", 0.5}, {"success_rate", 0.95}};
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
