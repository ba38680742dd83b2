// Task planning end to end: scenes -> graphs -> PDDL -> BFS / A* / lazy GBFS. Every plan is replayed
// by the independent applier of plan_validator.hpp (physical semantics, not the PDDL).
#include "core/error.hpp"
#include "plan_fixtures.hpp"
#include "plan_validator.hpp"
#include "tray_problems.hpp"
#include "scene/rearrange.hpp"

#include <gtest/gtest.h>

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
