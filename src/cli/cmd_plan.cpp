// srp plan --init A.json --goal B.json: the task-level plan (pick/place actions) that makes the goal
// scene's relations true, each step with the relation it establishes; optionally the PDDL.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/scene_args.hpp"
#include "io/scene_json.hpp"
#include "scene/rearrange.hpp"
#include "task/default_domain.hpp"
#include "task/pddl_parser.hpp"
#include "task/pddl_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

namespace srp::cli {

namespace {

task::Planner parse_planner(const std::string& s) {
  if (s == "bfs") return task::Planner::BFS;
  if (s == "astar") return task::Planner::AStar;
  if (s == "gbfs") return task::Planner::GBFS;
  usage_fail("--planner must be bfs, astar or gbfs (got '" + s + "')");
}

// --near P:C[,P:C...]: declared goal near pairs (parent id : child id), as srp_plan_options.
std::vector<std::pair<int, int>> parse_near_pairs(const std::string& text) {
  std::vector<std::pair<int, int>> out;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    int parent = 0, child = 0;
    char extra = 0;
    if (std::sscanf(item.c_str(), "%d:%d%c", &parent, &child, &extra) != 2 || parent == child)
      usage_fail("--near expects PARENT_ID:CHILD_ID[,...] with two different ids, got '" + item + "'");
    out.emplace_back(parent, child);
    start = end + 1;
  }
  return out;
}

}  // namespace

int cmd_plan(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "plan");
  if (!args.positional().empty() || !args.has("init") || !args.has("goal"))
    usage_fail("--init and --goal are required, and no other arguments: srp plan --init A.json --goal B.json [options]");
  const SceneFile init = read_scene_json(args.get("init"));
  const SceneFile goal = read_scene_json(args.get("goal"));
  const Catalog catalog = catalog_for_scene(args, init);

  scene::RearrangeOptions options;
  options.graph = graph_options_from_args(args);
  options.search.planner = parse_planner(args.get("planner", "astar"));
  const int max_nodes = args.get_int("max-nodes", int(options.search.max_nodes));
  if (max_nodes < 0) usage_fail("--max-nodes must be >= 0");
  options.search.max_nodes = size_t(max_nodes);
  if (args.has("time-limit")) {
    try {
      options.search.time_limit_s = std::stod(args.get("time-limit"));
    } catch (...) {
      usage_fail("--time-limit expects seconds, got '" + args.get("time-limit") + "'");
    }
  }
  std::optional<task::Domain> user_domain;
  if (args.has("domain")) user_domain = task::load_domain_file(args.get("domain"));
  const task::Domain& domain = user_domain ? *user_domain : task::default_domain();

  // plan_rearrangement's steps, split so that the PDDL is written before the search (it is most
  // useful exactly when the search fails).
  scene::RearrangePlan plan;
  plan.init_graph = scene::build_scene_graph(catalog, init.scene, options.graph);
  // Declared pairs say what the goal means (srp_plan_options.goal_near_pairs): goal scene only.
  scene::SceneGraphOptions goal_options = options.graph;
  for (const auto& pr : parse_near_pairs(args.get("near"))) goal_options.near.declared.push_back(pr);
  plan.goal_graph = scene::build_scene_graph(catalog, goal.scene, goal_options);
  scene::ProblemOptions po = options.problem;
  po.near = options.graph.near;
  plan.problem = scene::make_rearrange_problem(catalog, plan.init_graph, &plan.goal_graph, po);

  std::printf("initial: %s\n", args.get("init").c_str());
  for (const auto& r : plan.init_graph.relation_strings()) std::printf("  %s\n", r.c_str());
  std::printf("goal: %s\n", args.get("goal").c_str());
  for (const auto& a : plan.problem.problem.goal) std::printf("  %s\n", task::to_string(a).c_str());
  for (const auto& n : plan.problem.notes) std::printf("note: %s\n", n.c_str());

  if (args.has("pddl")) {
    const std::filesystem::path dir = args.get("pddl");
    std::filesystem::create_directories(dir);
    task::write_text_file((dir / "domain.pddl").string(),
                          user_domain ? task::write_domain(domain) : task::default_domain_pddl());
    task::write_text_file((dir / "problem.pddl").string(), task::write_problem(plan.problem.problem));
    std::printf("wrote %s and %s\n", (dir / "domain.pddl").c_str(), (dir / "problem.pddl").c_str());
  }

  scene::solve_problem(domain, plan, options.search);
  const auto& s = plan.search;
  std::printf("plan: %zu actions (%s, %zu expanded, %zu generated, %.3f s; %zu ground actions)\n", plan.steps.size(),
              task::to_string(options.search.planner), s.expanded, s.generated, s.seconds, plan.ground_actions);
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const scene::PlanStep& step = plan.steps[i];
    std::string text = "(" + step.action;
    for (const auto& a : step.args) text += " " + a;
    text += ")";
    std::printf("%3zu. %-48s -> %s\n", i + 1, text.c_str(), step.establishes.c_str());
  }
  return 0;
}

}  // namespace srp::cli
