// srp plan: the task-level plan (pick/place actions), each step with the relation it establishes,
// for a goal scene (--init A.json --goal B.json), declared goal relations (--init A.json
// --goal-relations G.json) or a PDDL problem (--domain D.pddl --problem P.pddl); optionally the PDDL.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/help.hpp"
#include "cli/scene_args.hpp"
#include "io/scene_json.hpp"
#include "scene/declared_goal.hpp"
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
  for (auto p : {task::Planner::BFS, task::Planner::AStar, task::Planner::GBFS, task::Planner::Lazy})
    if (s == task::to_string(p)) return p;
  usage_fail("--planner must be bfs, astar, gbfs or lazy (got '" + s + "')");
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

task::SearchOptions search_options(const Args& args) {
  task::SearchOptions o;
  o.started = task::Deadline::Clock::now();  // the time limit covers reading and grounding too
  o.planner = parse_planner(args.get("planner", "astar"));
  const int max_nodes = args.get_int("max-nodes", int(o.max_nodes));
  if (max_nodes < 0) usage_fail("--max-nodes must be >= 0");
  o.max_nodes = size_t(max_nodes);
  const double max_memory = args.get_double("max-state-bytes", double(o.max_state_bytes));
  if (!(max_memory >= 0)) usage_fail("--max-state-bytes must be >= 0 bytes");
  o.max_state_bytes = size_t(max_memory);
  o.time_limit_s = args.get_double("time-limit", o.time_limit_s);
  return o;
}

void print_plan(const scene::RearrangePlan& plan, const task::SearchOptions& o) {
  const auto& s = plan.search;
  std::printf("plan: %zu actions, cost %ld (%s, %zu expanded, %zu generated, %.3f s; %zu ground actions)\n",
              plan.steps.size(), s.cost, task::to_string(o.planner), s.expanded, s.generated, s.seconds, plan.ground_actions);
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const scene::PlanStep& step = plan.steps[i];
    std::string text = "(" + step.action;
    for (const auto& a : step.args) text += " " + a;
    text += ")";
    std::printf("%3zu. %-48s -> %s\n", i + 1, text.c_str(), step.establishes.c_str());
  }
}

void write_pddl(const Args& args, const std::optional<task::Domain>& user_domain, const task::Problem& problem) {
  if (!args.has("pddl")) return;
  const std::filesystem::path dir = args.get("pddl");
  std::filesystem::create_directories(dir);
  task::write_text_file((dir / "domain.pddl").string(),
                        user_domain ? task::write_domain(*user_domain) : task::default_domain_pddl());
  task::write_text_file((dir / "problem.pddl").string(), task::write_problem(problem));
  std::printf("wrote %s and %s\n", (dir / "domain.pddl").c_str(), (dir / "problem.pddl").c_str());
}

}  // namespace

int cmd_plan(int argc, char** argv) {
  const Args args = parse_args(argc, argv, "plan");
  const int goals = int(args.has("goal")) + int(args.has("goal-relations")) + int(args.has("problem"));
  if (!args.positional().empty() || goals != 1 || args.has("init") == args.has("problem"))
    usage_fail("give --init A.json with --goal B.json or --goal-relations G.json, or --problem P.pddl (with --domain "
               "D.pddl or the built-in domain), and no other arguments");
  const task::SearchOptions search = search_options(args);
  std::optional<task::Domain> user_domain;
  if (args.has("domain")) user_domain = task::load_domain_file(args.get("domain"));
  const task::Domain& domain = user_domain ? *user_domain : task::default_domain();
  scene::RearrangePlan plan;

  if (args.has("problem")) {
    plan.problem.problem = task::load_problem_file(args.get("problem"), domain);
    std::printf("problem: %s (%zu objects, %zu goal atoms)\n", args.get("problem").c_str(),
                plan.problem.problem.objects.size(), plan.problem.problem.goal.size());
    write_pddl(args, user_domain, plan.problem.problem);
    scene::solve_problem(domain, plan, search);
    print_plan(plan, search);
    return 0;
  }

  const SceneFile init = read_scene_json(args.get("init"));
  const Catalog catalog = catalog_for_scene(args, init);
  const scene::SceneGraphOptions graph = graph_options_from_args(args);
  // plan_rearrangement's steps, split so that the PDDL is written before the search (it is most
  // useful exactly when the search fails).
  plan.init_graph = scene::build_scene_graph(catalog, init.scene, graph);
  scene::ProblemOptions po;
  po.near = graph.near;
  const auto near_pairs = parse_near_pairs(args.get("near"));
  if (args.has("goal")) {
    const SceneFile goal = read_scene_json(args.get("goal"));
    // Declared pairs say what the goal means (srp_plan_options.goal_near_pairs): goal scene only.
    scene::SceneGraphOptions goal_options = graph;
    goal_options.near.declared.insert(goal_options.near.declared.end(), near_pairs.begin(), near_pairs.end());
    plan.goal_graph = scene::build_scene_graph(catalog, goal.scene, goal_options);
  } else {
    const std::string path = args.get("goal-relations");
    po.extra_goals = scene::parse_goal_text(task::read_text_file(path, "goal relations file"), catalog, path);
    for (const auto& [parent, child] : near_pairs) po.extra_goals.push_back({scene::GoalRelation::Kind::Near, child, parent});
  }
  plan.problem = scene::make_rearrange_problem(catalog, plan.init_graph, args.has("goal") ? &plan.goal_graph : nullptr, po);

  std::printf("initial: %s\n", args.get("init").c_str());
  for (const auto& r : plan.init_graph.relation_strings()) std::printf("  %s\n", r.c_str());
  std::printf("goal: %s\n", args.get(args.has("goal") ? "goal" : "goal-relations").c_str());
  for (const auto& a : plan.problem.problem.goal) std::printf("  %s\n", task::to_string(a).c_str());
  for (const auto& n : plan.problem.notes) std::printf("note: %s\n", n.c_str());
  write_pddl(args, user_domain, plan.problem.problem);
  scene::solve_problem(domain, plan, search);
  print_plan(plan, search);
  return 0;
}

}  // namespace srp::cli
