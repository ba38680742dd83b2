// Task-planning benchmark (JSON on stdout): random rearrangement problems with 4, 6, 10 and 20
// objects — BFS vs A* (h_FF) time, expanded/generated nodes, plan length — and the time to build
// the scene graph of a 20-object scene. Targets: A* solves 20 objects in < 100 ms where BFS
// hits its node limit; the 20-object scene graph takes < 10 ms.
#include "core/error.hpp"
#include "scene/rearrange.hpp"
#include "../tests/plan_fixtures.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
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

}  // namespace

int main() {
  nlohmann::json out;
  out["benchmark"] = "bench_plan";
  std::mt19937 rng(42);
  nlohmann::json problems = nlohmann::json::array();
  for (int n : {4, 6, 10, 20}) {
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
