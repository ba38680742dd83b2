// Task planning end to end: scenes -> graphs -> PDDL -> BFS / A* / lazy GBFS. Every plan is replayed
// by the independent applier of plan_validator.hpp (physical semantics, not the PDDL).
#include "core/error.hpp"
#include "plan_fixtures.hpp"
#include "plan_validator.hpp"
#include "tray_problems.hpp"
#include "scene/declared_goal.hpp"
#include "scene/rearrange.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include <map>
#include <random>
#include <set>

using namespace srp;
using namespace srp::scene;
using srp::test::TableScene;

namespace {

void check_plan(const Catalog& c, const RearrangePlan& plan, const std::vector<GoalRelation>& goals) {
  EXPECT_EQ(test::replay_error(c, plan, goals), "");
}

std::vector<GoalRelation> goals_of(const SceneGraph& g) {
  std::vector<GoalRelation> out;
  for (const auto& e : g.edges) {
    const auto& f = g.nodes[size_t(e.from)];
    const auto& t = g.nodes[size_t(e.to)];
    if (e.relation == Relation::On || e.relation == Relation::In)
      out.push_back({t.kind == GraphNode::Kind::Table ? GoalRelation::Kind::OnTable
                     : e.relation == Relation::On     ? GoalRelation::Kind::On
                                                      : GoalRelation::Kind::In,
                     f.object_id, t.object_id});
    if (e.relation == Relation::InRegion)
      out.push_back({GoalRelation::Kind::Near, t.object_id, g.nodes[size_t(f.parent)].object_id});
  }
  return out;
}

RearrangeOptions opts(task::Planner p) {
  RearrangeOptions o;
  o.search.planner = p;
  return o;
}

}  // namespace

TEST(Planner, SussmanAnomaly) {
  const Catalog c = test::make_test_catalog();
  // Init: C on A, A and B on the table. Goal: A on B on C.
  TableScene init(c), goal(c);
  init.add(11, 0, 0, 0).add(12, 0.2, 0, 0).add(13, 0, 0, 0.05);
  goal.add(13, 0, 0, 0).add(12, 0, 0, 0.05).add(11, 0, 0, 0.10);
  for (auto p : {task::Planner::BFS, task::Planner::AStar, task::Planner::GBFS}) {
    RearrangeOptions o = opts(p);
    o.graph.near.enabled = false;
    const RearrangePlan plan = plan_rearrangement(c, init.scene, &goal.scene, nullptr, o);
    check_plan(c, plan, goals_of(plan.goal_graph));
    if (p != task::Planner::GBFS) EXPECT_EQ(plan.steps.size(), 6u) << task::to_string(p);
    EXPECT_EQ(plan.steps[0].action, "pick-from-on");
    EXPECT_EQ(plan.steps[0].args[0], "block-c");
  }
}

TEST(Planner, TraySetting) {
  const Catalog c = test::make_test_catalog();
  // Init: everything apart on the table, the mug in the bowl. Goal (the paper's tray setting):
  // plate in the tray, bowl on the plate, mug in the tray near the bowl.
  TableScene init(c), goal(c);
  init.add(1, 0, 0, 0).add(2, 0.4, 0, 0).add(3, 0.4, 0.3, 0).add(4, 0.4, 0.3, 0.005);
  goal.add(1, 0, 0, 0).add(2, -0.05, 0, 0.005).add(3, -0.05, 0, 0.02).add(4, 0.13, 0.0, 0.005);
  RearrangeOptions o = opts(task::Planner::BFS);
  const RearrangePlan plan = plan_rearrangement(c, init.scene, &goal.scene, nullptr, o);
  const auto goals = goals_of(plan.goal_graph);
  bool mug_near_bowl = false;
  for (const auto& g : goals) mug_near_bowl |= g.kind == GoalRelation::Kind::Near && g.child_id == 4 && g.parent_id == 3;
  EXPECT_TRUE(mug_near_bowl);
  check_plan(c, plan, goals);
  // mug out of the bowl, plate into the tray, bowl onto the plate, mug into the tray near the bowl.
  EXPECT_EQ(plan.steps.size(), 8u);
  const RearrangePlan a = plan_rearrangement(c, init.scene, &goal.scene, nullptr, opts(task::Planner::AStar));
  check_plan(c, a, goals);
  EXPECT_LE(a.steps.size(), 10u);
  bool establishes_near = false;
  for (const auto& s : plan.steps) establishes_near |= s.establishes.find("(in v-bowl-mug mug)") != std::string::npos;
  EXPECT_TRUE(establishes_near);
}

TEST(Planner, ObjectsNotInTheGoalAreFree) {
  const Catalog c = test::make_test_catalog();
  TableScene init(c), goal(c);
  init.add(2, 0, 0, 0).add(4, 0, 0, 0.015).add(7, 0.4, 0, 0);  // mug on the plate
  goal.add(7, 0, 0, 0).add(2, 0, 0, 0.06);                      // plate on the box, mug not shown
  const RearrangePlan plan = plan_rearrangement(c, init.scene, &goal.scene, nullptr, opts(task::Planner::BFS));
  check_plan(c, plan, goals_of(plan.goal_graph));
  EXPECT_EQ(plan.steps.size(), 4u);  // the mug goes somewhere, then the plate onto the box
}

TEST(Planner, AlreadySatisfiedGoalIsEmptyPlan) {
  const Catalog c = test::make_test_catalog();
  TableScene s(c);
  s.add(2, 0, 0, 0).add(4, 0, 0, 0.015);
  const RearrangePlan plan = plan_rearrangement(c, s.scene, &s.scene, nullptr, opts(task::Planner::AStar));
  EXPECT_TRUE(plan.steps.empty());
}

TEST(Planner, UnsolvableGoals) {
  const Catalog c = test::make_test_catalog();
  TableScene init(c), goal(c);
  init.add(11, 0, 0, 0).add(12, 0.2, 0, 0);
  goal.add(11, 0, 0, 0).add(13, 0, 0, 0.05);  // block-c is not in the initial scene
  auto expect = [&](const Scene* g, const RearrangeOptions& o, const char* needle) {
    try {
      plan_rearrangement(c, init.scene, g, nullptr, o);
      ADD_FAILURE() << "expected SRP_E_NO_SOLUTION for " << needle;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), SRP_E_NO_SOLUTION) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect(&goal.scene, opts(task::Planner::BFS), "not in the initial scene");
  RearrangeOptions cyc = opts(task::Planner::BFS);
  cyc.problem.extra_goals = {{GoalRelation::Kind::On, 11, 12}, {GoalRelation::Kind::On, 12, 11}};
  expect(nullptr, cyc, "cycle");
  RearrangeOptions wrong = opts(task::Planner::BFS);
  wrong.problem.extra_goals = {{GoalRelation::Kind::In, 11, 12}};
  expect(nullptr, wrong, "not a container");
  RearrangeOptions two = opts(task::Planner::BFS);
  two.problem.extra_goals = {{GoalRelation::Kind::On, 11, 12}, {GoalRelation::Kind::OnTable, 11, 0}};
  expect(nullptr, two, "both");
  RearrangeOptions limit = opts(task::Planner::BFS);
  limit.problem.extra_goals = {{GoalRelation::Kind::On, 11, 12}};
  limit.search.max_nodes = 2;
  expect(nullptr, limit, "max_nodes");
  RearrangeOptions unknown = opts(task::Planner::BFS);
  unknown.problem.extra_goals = {{GoalRelation::Kind::On, 77, 12}};
  try {
    plan_rearrangement(c, init.scene, nullptr, nullptr, unknown);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_NOT_FOUND) << e.what();
  }
}

// Random rearrangements over blocks, plates, boxes, bowls and a tray, declared as goal relations;
// BFS (small ones) and A* plans must both replay; BFS is never longer than A*.
TEST(Planner, RandomRearrangementsReplay) {
  const Catalog c = test::make_test_catalog();
  std::mt19937 rng(7);
  const std::vector<int> ids{1, 2, 3, 4, 5, 7, 11, 12, 13};
  for (int trial = 0; trial < 12; ++trial) {
    TableScene init(c);
    for (size_t i = 0; i < ids.size(); ++i) init.add(ids[i], 0.5 * double(i), 0, 0);
    RearrangeOptions o = opts(task::Planner::AStar);
    std::set<int> used_on;
    std::vector<int> order = ids;
    std::shuffle(order.begin(), order.end(), rng);
    // child -> supporter later in the shuffled order (acyclic by construction)
    for (size_t i = 0; i + 1 < order.size(); ++i) {
      const int child = order[i], sup = order[i + 1 + rng() % (order.size() - i - 1)];
      const Support s = c.find(sup)->support;
      if (rng() % 3 == 0 || s == Support::None || (s == Support::On && used_on.count(sup))) continue;
      if (s == Support::On) used_on.insert(sup);
      o.problem.extra_goals.push_back({s == Support::On ? GoalRelation::Kind::On : GoalRelation::Kind::In, child, sup});
    }
    if (trial % 2) o.problem.extra_goals.push_back({GoalRelation::Kind::Near, order[0], order[1]});
    const RearrangePlan a = plan_rearrangement(c, init.scene, nullptr, nullptr, o);
    check_plan(c, a, o.problem.extra_goals);
    if (o.problem.extra_goals.size() <= 4) {
      o.search.planner = task::Planner::BFS;
      const RearrangePlan b = plan_rearrangement(c, init.scene, nullptr, nullptr, o);
      check_plan(c, b, o.problem.extra_goals);
      EXPECT_LE(b.steps.size(), a.steps.size());
    }
  }
}

// Generated tray problems (containers, supports placed before what rests on them, near regions):
// the lazy planner's plans replay at 10 and 20 objects, and at 10 objects are no longer than 1.2x
// BFS's optimal ones.
TEST(Planner, LazyTrayProblemsReplay) {
  for (int n : {10, 20})
    for (unsigned seed = 1; seed <= 2; ++seed) {
      const test::TrayProblem p = test::make_tray_problem(n, seed);
      RearrangeOptions o = opts(task::Planner::Lazy);
      o.problem.extra_goals = p.goals;
      const RearrangePlan lazy = plan_rearrangement(p.catalog, p.init, nullptr, nullptr, o);
      check_plan(p.catalog, lazy, p.goals);
      EXPECT_EQ(lazy.search.cost, long(lazy.steps.size()));
      if (n == 10) {
        o.search.planner = task::Planner::BFS;
        const RearrangePlan bfs = plan_rearrangement(p.catalog, p.init, nullptr, nullptr, o);
        check_plan(p.catalog, bfs, p.goals);
        EXPECT_LE(double(lazy.steps.size()), 1.2 * double(bfs.steps.size())) << "seed " << seed;
      }
    }
}

// The limits end the call cleanly and say which one was hit.
TEST(Planner, LimitsNameTheLimit) {
  const test::TrayProblem p = test::make_tray_problem(12, 3);
  auto message = [&](RearrangeOptions o, srp_status want) {
    o.problem.extra_goals = p.goals;
    try {
      plan_rearrangement(p.catalog, p.init, nullptr, nullptr, o);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), want) << e.what();
      return std::string(e.what());
    }
    ADD_FAILURE() << "expected an error";
    return std::string();
  };
  RearrangeOptions memory = opts(task::Planner::BFS);
  memory.search.max_nodes = 0;
  memory.search.max_state_bytes = size_t(1) << 20;
  EXPECT_NE(message(memory, SRP_E_NO_SOLUTION).find("max_state_bytes"), std::string::npos);
  RearrangeOptions time = opts(task::Planner::BFS);
  time.search.max_nodes = 0;
  time.search.time_limit_s = 0.05;
  EXPECT_NE(message(time, SRP_E_TIMEOUT).find("time_limit_s"), std::string::npos);
  // The clock started before the call (the caller's entry): it has already run out.
  RearrangeOptions late = opts(task::Planner::Lazy);
  late.search.time_limit_s = 1;
  late.search.started = task::Deadline::Clock::now() - std::chrono::seconds(2);
  EXPECT_NE(message(late, SRP_E_TIMEOUT).find("time_limit_s"), std::string::npos);
}

// Declared goals in JSON and PDDL, by name or id; contradictions name both relations.
TEST(Planner, DeclaredGoals) {
  const Catalog c = test::make_test_catalog();
  TableScene init(c);
  init.add(1, 0, 0, 0).add(2, 0.5, 0, 0).add(3, 1.0, 0, 0).add(4, 1.5, 0, 0).add(6, 2.0, 0, 0);
  const auto json = parse_goal_json(R"([{"in": ["plate", "tray"]}, {"on": ["bowl", 2]}, {"near": ["Mug", "bowl"]},
                                       {"on_table": "can"}])", c, "g.json");
  ASSERT_EQ(json.size(), 4u);
  EXPECT_EQ(json[2].kind, GoalRelation::Kind::Near);
  EXPECT_EQ(json[2].child_id, 4);
  EXPECT_EQ(json[2].parent_id, 3);
  const auto pddl = parse_goal_pddl("(:goal (and (in plate tray) (on bowl plate) (near mug bowl) (ontable can)))", c, "g");
  ASSERT_EQ(pddl.size(), json.size());
  for (size_t i = 0; i < json.size(); ++i) EXPECT_EQ(pddl[i].parent_id, json[i].parent_id);
  RearrangeOptions o = opts(task::Planner::BFS);
  o.problem.extra_goals = json;
  const RearrangePlan plan = plan_rearrangement(c, init.scene, nullptr, nullptr, o);
  check_plan(c, plan, json);
  EXPECT_EQ(plan.steps.size(), 6u);
  o.problem.extra_goals = {};
  EXPECT_TRUE(plan_rearrangement(c, init.scene, nullptr, nullptr, o).steps.empty());
  o.problem.extra_goals = parse_goal_json(R"({"goal": [{"in": ["mug", "tray"]}, {"on": ["mug", "plate"]}]})", c, "g");
  try {
    plan_rearrangement(c, init.scene, nullptr, nullptr, o);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_NO_SOLUTION);
    EXPECT_NE(std::string(e.what()).find("in(mug (id 4), tray (id 1)) and on(mug (id 4), plate (id 2))"), std::string::npos)
        << e.what();
  }
  try {
    parse_goal_json(R"([{"on": ["mug", "spoon"]}])", c, "g.json");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_NOT_FOUND);
    EXPECT_NE(std::string(e.what()).find("g.json[0].on[1]: no catalog object is named 'spoon'"), std::string::npos) << e.what();
  }
}
