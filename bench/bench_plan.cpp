// Task-planning benchmark (JSON on stdout): random rearrangement problems with 4, 6, 10 and 20
// objects — BFS vs A* (h_FF) time, expanded/generated nodes, plan length — and the time to build
// the scene graph of a 20-object scene. Targets: A* solves 20 objects in < 100 ms where BFS
// hits its node limit; the 20-object scene graph takes < 10 ms.
#include "core/error.hpp"
#include "scene/rearrange.hpp"
#include "../tests/plan_fixtures.hpp"
#include "../tests/plan_validator.hpp"
#include "../tests/tray_problems.hpp"

#include <nlohmann/json.hpp>

#include "task/default_domain.hpp"
#include "task/pddl_writer.hpp"

#include <chrono>
#include <filesystem>
#include <cstdio>
#include <random>

using namespace srp;
using namespace srp::scene;

namespace {

// n objects: every third a convex block, every fourth a container, the rest plain items.
Catalog bench_catalog(int n) {
  Catalog c;
  for (int i = 0; i < n; ++i) {
    const int id = i + 1;
    const std::string name = "o" + std::to_string(id);
    if (i % 4 == 1) c.objects.push_back(test::make_model(id, name.c_str(), test::open_box_mesh(0.12f, 0.12f, 0.05f, 0.005f), Support::In));
    else if (i % 3 == 0) c.objects.push_back(test::make_model(id, name.c_str(), test::box_mesh(0.08f, 0.08f, 0.04f), Support::On));
    else c.objects.push_back(test::make_model(id, name.c_str(), test::box_mesh(0.05f, 0.05f, 0.07f), Support::None));
  }
  return c;
}

std::vector<GoalRelation> random_goal(const Catalog& c, std::mt19937& rng) {
  std::vector<int> order;
  for (const auto& o : c.objects) order.push_back(o.id);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<GoalRelation> goals;
  std::vector<int> used_on;
  for (size_t i = 0; i + 1 < order.size(); ++i) {
    const int child = order[i], sup = order[i + 1 + rng() % (order.size() - i - 1)];
    const Support s = c.find(sup)->support;
    if (s == Support::None || (s == Support::On && std::count(used_on.begin(), used_on.end(), sup))) continue;
    if (s == Support::On) used_on.push_back(sup);
    goals.push_back({s == Support::On ? GoalRelation::Kind::On : GoalRelation::Kind::In, child, sup});
  }
  return goals;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// One planner on one generated tray problem: status, plan length, whole-call time, replay verdict.
nlohmann::json run_tray(const test::TrayProblem& p, task::Planner planner, double time_limit_s) {
  RearrangeOptions o;
  o.problem.extra_goals = p.goals;
  o.search.planner = planner;
  o.search.max_nodes = 0;
  o.search.max_state_bytes = size_t(1) << 30;
  o.search.time_limit_s = time_limit_s;
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json r;
  try {
    const RearrangePlan plan = plan_rearrangement(p.catalog, p.init, nullptr, nullptr, o);
    const std::string err = test::replay_error(p.catalog, plan, p.goals);
    r = {{"status", err.empty() ? "solved" : "invalid_plan"}, {"plan_length", plan.steps.size()},
         {"expanded", plan.search.expanded}, {"ground_actions", plan.ground_actions},
         {"search_ms", plan.search.seconds * 1e3}};
    if (!err.empty()) r["error"] = err;
  } catch (const Error& e) {
    r = {{"status", e.code() == SRP_E_TIMEOUT ? "time_limit" : "no_solution"}, {"message", e.what()}};
  }
  r["total_ms"] = ms_since(t0);
  return r;
}

// Generated tray problems (tests/tray_problems.hpp) at n = 10, 20, 30, 40, five seeds each; BFS
// (the optimal lengths) where it finishes within its limit, n = 10 only.
nlohmann::json tray_section(const std::vector<task::Planner>& planners) {
  nlohmann::json sizes = nlohmann::json::array();
  for (int n : {10, 20, 30, 40}) {
    nlohmann::json per = nlohmann::json::object();
    std::vector<nlohmann::json> bfs;
    if (n == 10)
      for (unsigned seed = 1; seed <= 5; ++seed) bfs.push_back(run_tray(test::make_tray_problem(n, seed), task::Planner::BFS, 20));
    for (task::Planner planner : planners) {
      nlohmann::json runs = nlohmann::json::array();
      std::vector<double> ms, ratio;
      int solved = 0;
      for (unsigned seed = 1; seed <= 5; ++seed) {
        nlohmann::json r = run_tray(test::make_tray_problem(n, seed), planner, 30);
        r["seed"] = seed;
        if (r["status"] == "solved") {
          ++solved;
          ms.push_back(r["total_ms"]);
          if (!bfs.empty() && bfs[seed - 1]["status"] == "solved" && bfs[seed - 1]["plan_length"] > 0) {
            r["bfs_length"] = bfs[seed - 1]["plan_length"];
            ratio.push_back(r["plan_length"].get<double>() / r["bfs_length"].get<double>());
          }
        }
        runs.push_back(r);
      }
      nlohmann::json s{{"solved", solved}, {"of", 5}, {"median_ms", median(ms)}, {"runs", runs}};
      if (!ratio.empty()) s["max_length_over_bfs"] = *std::max_element(ratio.begin(), ratio.end());
      per[task::to_string(planner)] = s;
    }
    sizes.push_back({{"objects", n}, {"planners", per}});
  }
  return sizes;
}

}  // namespace

// Limits: a 200-object tray problem under time limits (the whole call — scene graph, grounding,
// search — must end within the limit +- 10 %), and BFS on a 14-object one under a memory bound.
nlohmann::json limits_section() {
  nlohmann::json out = nlohmann::json::array();
  const test::TrayProblem big = test::make_tray_problem(200, 1);
  for (task::Planner planner : {task::Planner::AStar, task::Planner::Lazy, task::Planner::BFS})
    for (double limit : {0.5, 2.0}) {
      nlohmann::json r = run_tray(big, planner, limit);
      r.erase("runs");
      r["objects"] = 200;
      r["planner"] = task::to_string(planner);
      r["time_limit_s"] = limit;
      r["within_10_percent"] = r["total_ms"].get<double>() <= limit * 1.1e3;
      out.push_back(r);
    }
  const test::TrayProblem mid = test::make_tray_problem(14, 3);
  RearrangeOptions o;
  o.problem.extra_goals = mid.goals;
  o.search.planner = task::Planner::BFS;
  o.search.max_nodes = 0;
  o.search.time_limit_s = 60;
  o.search.max_state_bytes = size_t(64) << 20;
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json r{{"objects", 14}, {"planner", "bfs"}, {"max_state_bytes", o.search.max_state_bytes}};
  try {
    const RearrangePlan plan = plan_rearrangement(mid.catalog, mid.init, nullptr, nullptr, o);
    r["status"] = "solved";
    r["plan_length"] = plan.steps.size();
  } catch (const Error& e) {
    r["status"] = e.code() == SRP_E_TIMEOUT ? "time_limit" : "no_solution";
    r["message"] = e.what();
  }
  r["total_ms"] = ms_since(t0);
  out.push_back(r);
  return out;
}

// --write-pddl DIR: the generated tray problems as PDDL (domain.pddl, tray-N-SEED.pddl) for
// external planners (pyperplan, Fast Downward), then exit.
void write_tray_pddl(const std::string& dir) {
  std::filesystem::create_directories(dir);
  task::write_text_file(dir + "/domain.pddl", task::default_domain_pddl());
  for (int n : {10, 20, 30, 40})
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const test::TrayProblem p = test::make_tray_problem(n, seed);
      ProblemOptions po;
      po.extra_goals = p.goals;
      const SceneGraph g = build_scene_graph(p.catalog, p.init);
      const RearrangeProblem rp = make_rearrange_problem(p.catalog, g, nullptr, po);
      task::write_text_file(dir + "/tray-" + std::to_string(n) + "-" + std::to_string(seed) + ".pddl",
                            task::write_problem(rp.problem));
    }
}

// Arguments: the planners for the tray section (astar, gbfs, lazy; default all three), "--tray"
// for the tray section alone.
int main(int argc, char** argv) {
  std::vector<task::Planner> tray_planners;
  bool tray_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tray") tray_only = true;
    if (a == "--write-pddl" && i + 1 < argc) {
      write_tray_pddl(argv[i + 1]);
      return 0;
    }
    for (auto p : {task::Planner::AStar, task::Planner::GBFS, task::Planner::Lazy})
      if (a == task::to_string(p)) tray_planners.push_back(p);
  }
  if (tray_planners.empty()) tray_planners = {task::Planner::AStar, task::Planner::GBFS, task::Planner::Lazy};
  nlohmann::json out;
  out["benchmark"] = "bench_plan";
  std::mt19937 rng(42);
  nlohmann::json problems = nlohmann::json::array();
  for (int n : {4, 6, 10, 20}) {
    if (tray_only) break;
    const Catalog c = bench_catalog(n);
    // Initial scene: a row on the table, with a few items already in containers.
    test::TableScene init(c);
    for (int i = 0; i < n; ++i) init.add(i + 1, 0.3 * i, 0, 0);
    const std::vector<GoalRelation> goals = random_goal(c, rng);
    nlohmann::json pj{{"objects", n}, {"goal_relations", goals.size()}};
    for (auto planner : {task::Planner::BFS, task::Planner::AStar}) {
      RearrangeOptions o;
      o.problem.extra_goals = goals;
      o.search.planner = planner;
      o.search.max_nodes = 200000;
      o.search.time_limit_s = 20;
      const auto t0 = std::chrono::steady_clock::now();
      nlohmann::json r;
      try {
        const RearrangePlan plan = plan_rearrangement(c, init.scene, nullptr, nullptr, o);
        r = {{"status", "solved"}, {"plan_length", plan.steps.size()}, {"expanded", plan.search.expanded},
             {"generated", plan.search.generated}, {"search_ms", plan.search.seconds * 1e3},
             {"ground_actions", plan.ground_actions}};
      } catch (const Error& e) {
        r = {{"status", e.code() == SRP_E_TIMEOUT ? "time_limit" : "no_solution_or_node_limit"},
             {"message", e.what()}};
      }
      r["total_ms"] = ms_since(t0);  // scene graph + problem + grounding + search
      pj[task::to_string(planner)] = r;
    }
    problems.push_back(pj);
  }
  out["problems"] = problems;
  out["tray"] = tray_section(tray_planners);
  out["limits"] = limits_section();
  if (tray_only) {
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }

  // Scene graph of 20 objects: ten supporters on the table, each carrying an item.
  const Catalog c = bench_catalog(20);
  test::TableScene s(c);
  std::vector<int> supporters, items;
  for (const auto& o : c.objects) (o.support != Support::None ? supporters : items).push_back(o.id);
  for (size_t i = 0; i < supporters.size(); ++i) s.add(supporters[i], 0.2 * double(i), 0, 0);
  for (size_t i = 0; i < items.size() && i < supporters.size(); ++i)
    s.add(items[i], 0.2 * double(i), 0, c.find(supporters[i])->support == Support::In ? 0.005 : 0.04);
  for (size_t i = supporters.size(); i < items.size(); ++i) s.add(items[i], 0.2 * double(i), 0.3, 0);
  build_scene_graph(c, s.scene);  // warm-up
  const int reps = 20;
  const auto t0 = std::chrono::steady_clock::now();
  size_t edges = 0;
  for (int r = 0; r < reps; ++r) edges = build_scene_graph(c, s.scene).edges.size();
  out["scene_graph"] = {{"objects", s.scene.objects.size()}, {"edges", edges}, {"ms_per_graph", ms_since(t0) / reps},
                        {"target_ms", 10}};
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}
