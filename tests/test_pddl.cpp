// PDDL reader/writer: the built-in domain and written problems parse back to the same model; syntax
// and vocabulary errors carry the file, line and column; a user domain (blocks world) loads and
// both planners solve it, checked by an applier of the STRIPS semantics written here.
#include "core/error.hpp"
#include "plan_fixtures.hpp"
#include "scene/pddl_problem.hpp"
#include "task/default_domain.hpp"
#include "task/grounding.hpp"
#include "task/pddl_parser.hpp"
#include "task/pddl_writer.hpp"
#include "task/search.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace srp;
using namespace srp::task;

namespace {

std::string error_of(const std::function<void()>& f, srp_status expected) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), expected) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

const char* kBlocks = R"(
(define (domain blocks)
  (:requirements :strips :typing)
  (:types block)
  (:predicates (on ?x - block ?y - block) (ontable ?x - block) (clear ?x - block) (handempty) (holding ?x - block))
  (:action pick-up :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";

// Applies a ground plan with set semantics of atoms, from the schemas (not the ground task's fact
// lists): positive preconditions must hold, negative ones must not, equalities must; delete then
// add. `cost` (may be null) gets the summed action costs.
bool replay(const Domain& d, const Problem& p, const GroundTask& t, const std::vector<int>& plan, long* cost = nullptr) {
  std::set<Atom> s(p.init.begin(), p.init.end());
  if (cost) *cost = 0;
  for (int ai : plan) {
    const GroundAction& a = t.actions[size_t(ai)];
    const ActionSchema& sc = d.actions[size_t(a.schema)];
    auto name = [&](const std::string& x) {
      for (size_t k = 0; k < sc.params.size(); ++k)
        if (x == sc.params[k].name) return t.objects[size_t(a.args[k])];
      return x;
    };
    auto inst = [&](Atom at) {
      for (auto& x : at.args) x = name(x);
      return at;
    };
    for (const auto& pre : sc.preconditions)
      if (!s.count(inst(pre))) return false;
    for (const auto& pre : sc.neg_preconditions)
      if (s.count(inst(pre))) return false;
    for (const auto& [x, y] : sc.equal)
      if (name(x) != name(y)) return false;
    for (const auto& [x, y] : sc.not_equal)
      if (name(x) == name(y)) return false;
    if (cost) *cost += sc.cost;
    for (const auto& e : sc.del_effects) s.erase(inst(e));
    for (const auto& e : sc.add_effects) s.insert(inst(e));
  }
  for (const auto& g : p.goal)
    if (!s.count(g)) return false;
  return true;
}

}  // namespace

TEST(Pddl, DefaultDomainRoundTrip) {
  const Domain& d = default_domain();
  EXPECT_EQ(d.name, "srp-tabletop");
  EXPECT_EQ(d.actions.size(), 12u);
  const Domain again = parse_domain(write_domain(d), "written");
  EXPECT_EQ(write_domain(again), write_domain(d));
  ASSERT_EQ(again.actions.size(), d.actions.size());
  for (size_t i = 0; i < d.actions.size(); ++i) {
    EXPECT_EQ(again.actions[i].preconditions, d.actions[i].preconditions);
    EXPECT_EQ(again.actions[i].add_effects, d.actions[i].add_effects);
    EXPECT_EQ(again.actions[i].del_effects, d.actions[i].del_effects);
  }
}

TEST(Pddl, WrittenProblemParsesBackToTheSameProblem) {
  const Catalog c = test::make_test_catalog();
  test::TableScene init(c), goal(c);
  init.add(1, 0, 0, 0).add(2, 0.4, 0, 0).add(3, 0.4, 0.3, 0).add(4, 0.4, 0.3, 0.005);
  goal.add(1, 0, 0, 0).add(2, -0.05, 0, 0.005).add(3, -0.05, 0, 0.02).add(4, 0.13, 0.0, 0.005);
  const auto gi = scene::build_scene_graph(c, init.scene), gg = scene::build_scene_graph(c, goal.scene);
  const scene::RearrangeProblem rp = scene::make_rearrange_problem(c, gi, &gg, {});
  const std::string text = write_problem(rp.problem);
  const Problem back = parse_problem(text, "problem.pddl", default_domain());
  EXPECT_TRUE(back == rp.problem) << text;
  EXPECT_NE(text.find("(in v-bowl-mug mug)"), std::string::npos) << text;
  EXPECT_NE(text.find("(in mug bowl)"), std::string::npos) << text;
  EXPECT_NE(text.find("(load bowl n1)"), std::string::npos) << text;
}

TEST(Pddl, SyntaxErrorsHaveLineAndColumn) {
  const Domain& d = default_domain();
  std::string m = error_of([] { parse_domain("(define (domain x)\n  (:predicates (p ?x)\n", "domain.pddl"); }, SRP_E_FORMAT);
  EXPECT_NE(m.find("domain.pddl:3:1: unexpected end of input, expected ')'"), std::string::npos) << m;
  m = error_of([] { parse_domain("", "empty.pddl"); }, SRP_E_FORMAT);
  EXPECT_NE(m.find("empty.pddl:1:1: empty input"), std::string::npos) << m;
  m = error_of([] { parse_domain("(define (domain x)) )", "d.pddl"); }, SRP_E_FORMAT);
  EXPECT_NE(m.find("d.pddl:1:21: unexpected text"), std::string::npos) << m;
  m = error_of([] {
    parse_domain("(define (domain x)\n (:requirements :strips :adl)\n (:action a :parameters () :effect ()))", "d.pddl");
  }, SRP_E_FORMAT);
  EXPECT_NE(m.find("d.pddl:2:25: requirement ':adl' is not supported"), std::string::npos) << m;
  m = error_of([] {
    parse_domain("(define (domain x)\n (:predicates (p ?x))\n (:action a :parameters (?x)\n   :precondition (q ?x) :effect (p ?x)))",
                 "d.pddl");
  }, SRP_E_FORMAT);
  EXPECT_NE(m.find("d.pddl:4:18: unknown predicate 'q'"), std::string::npos) << m;
  m = error_of([&] {
    parse_problem("(define (problem p) (:domain srp-tabletop)\n (:objects mug - item)\n (:init (onn mug))\n (:goal (ontable mug)))",
                  "p.pddl", d);
  }, SRP_E_FORMAT);
  EXPECT_NE(m.find("p.pddl:3:9: unknown predicate 'onn'"), std::string::npos) << m;
  m = error_of([&] {
    parse_problem("(define (problem p) (:domain srp-tabletop)\n (:objects mug - item)\n (:init (ontable cup))\n (:goal (ontable mug)))",
                  "p.pddl", d);
  }, SRP_E_FORMAT);
  EXPECT_NE(m.find("p.pddl:3:9: unknown object 'cup'"), std::string::npos) << m;
  m = error_of([&] {
    parse_problem("(define (problem p) (:domain srp-tabletop)\n (:objects n0 - level)\n (:init (ontable n0))\n (:goal (ontable n0)))",
                  "p.pddl", d);
  }, SRP_E_FORMAT);
  EXPECT_NE(m.find("'n0' is a level, 'ontable' expects a item"), std::string::npos) << m;
  m = error_of([&] { load_domain_file("/nonexistent/domain.pddl"); }, SRP_E_NOT_FOUND);
  EXPECT_NE(m.find("/nonexistent/domain.pddl"), std::string::npos);
}

TEST(Pddl, UserDomainBlocksWorld) {
  const Domain d = parse_domain(kBlocks, "blocks.pddl");
  const Problem p = parse_problem(R"(
    (define (problem sussman) (:domain blocks)
      (:objects a b c - block)
      (:init (clear c) (on c a) (ontable a) (clear b) (ontable b) (handempty))
      (:goal (and (on a b) (on b c))))
  )", "sussman.pddl", d);
  EXPECT_TRUE(parse_problem(write_problem(p), "again", d) == p);
  const GroundResult g = ground(d, p);
  EXPECT_TRUE(g.unreachable_goal.empty());
  for (Planner pl : {Planner::BFS, Planner::AStar, Planner::GBFS}) {
    SearchOptions o;
    o.planner = pl;
    const SearchResult r = search(g.task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(pl);
    EXPECT_TRUE(replay(d, p, g.task, r.plan)) << to_string(pl);
    if (pl != Planner::GBFS) EXPECT_EQ(r.plan.size(), 6u) << to_string(pl);
  }
  // A goal nothing can reach: a static-free but never-added fact.
  const Problem q = parse_problem(
      "(define (problem q) (:domain blocks) (:objects a - block) (:init (handempty)) (:goal (on a a)))", "q", d);
  EXPECT_EQ(ground(d, q).unreachable_goal, "(on a a)");
}

TEST(Pddl, ExhaustedSearchIsUnsolvable) {
  const Domain d = parse_domain(kBlocks, "blocks.pddl");
  // Two blocks; the goal asks a on b and b on a: relaxed-reachable, truly unsolvable.
  const Problem p = parse_problem(
      "(define (problem x) (:domain blocks) (:objects a b - block)"
      " (:init (clear a) (clear b) (ontable a) (ontable b) (handempty)) (:goal (and (on a b) (on b a))))",
      "x", d);
  const GroundResult g = ground(d, p);
  for (Planner pl : {Planner::BFS, Planner::AStar}) {
    SearchOptions o;
    o.planner = pl;
    const SearchResult r = search(g.task, o);
    EXPECT_EQ(r.status, SearchStatus::Unsolvable) << to_string(pl);
    EXPECT_GT(r.generated, 3u);
  }
}

// Negative preconditions (static and fluent), equality, either-types, constants and action costs:
// flying depot -> c is one action of cost 10, driving depot -> a -> b -> c three of cost 1 (the
// shorter road through x is blocked, and a place once visited is not driven into again).
const char* kRoads = R"(
(define (domain roads)
  (:requirements :strips :typing :negative-preconditions :equality :action-costs)
  (:types place vehicle - object truck car - vehicle)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (road ?a - place ?b - place) (blocked ?p - place) (visited ?p - place))
  (:functions (total-cost) - number)
  (:action drive :parameters (?v - (either truck car) ?a - place ?b - place)
    :precondition (and (at ?v ?a) (road ?a ?b) (not (blocked ?b)) (not (visited ?b)) (not (= ?a ?b)))
    :effect (and (not (at ?v ?a)) (at ?v ?b) (visited ?b) (increase (total-cost) 1)))
  (:action fly :parameters (?v - vehicle ?b - place)
    :precondition (and (at ?v depot) (not (= ?b depot)))
    :effect (and (not (at ?v depot)) (at ?v ?b) (visited ?b) (increase (total-cost) 10))))
)";

const char* kRoadsProblem = R"(
(define (problem trip) (:domain roads)
  (:objects a b c x - place t - truck)
  (:init (= (total-cost) 0) (at t depot) (visited depot) (road depot a) (road a b) (road b c) (road a a)
         (road depot x) (road x c) (blocked x))
  (:goal (at t c))
  (:metric minimize (total-cost)))
)";

TEST(Pddl, NegativePreconditionsEqualityEitherAndActionCosts) {
  const Domain d = parse_domain(kRoads, "roads.pddl");
  EXPECT_TRUE(d.action_costs);
  EXPECT_EQ(write_domain(parse_domain(write_domain(d), "written")), write_domain(d));
  const Problem p = parse_problem(kRoadsProblem, "trip.pddl", d);
  EXPECT_TRUE(p.minimize_cost);
  EXPECT_TRUE(parse_problem(write_problem(p), "written", d) == p) << write_problem(p);
  const GroundResult g = ground(d, p);
  for (const auto& a : g.task.actions) {
    const std::string n = g.task.action_name(a);
    EXPECT_NE(n, "(drive t a a)");  // (not (= ?a ?b))
    EXPECT_EQ(n.find("(drive t depot x)"), std::string::npos);  // x is blocked (static)
  }
  long cost = 0;
  SearchOptions o;
  o.planner = Planner::BFS;  // fewest actions: fly
  SearchResult r = search(g.task, o);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_TRUE(replay(d, p, g.task, r.plan, &cost));
  EXPECT_EQ(r.plan.size(), 1u);
  EXPECT_EQ(cost, 10);
  for (Planner pl : {Planner::AStar, Planner::Lazy}) {  // cheapest: three drives
    o.planner = pl;
    r = search(g.task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved) << to_string(pl);
    EXPECT_TRUE(replay(d, p, g.task, r.plan, &cost)) << to_string(pl);
    EXPECT_EQ(cost, 3) << to_string(pl);
    EXPECT_EQ(r.cost, 3) << to_string(pl);
  }
  // Visited places are not driven into again: with c visited and no flight, c is unreachable by
  // driving (a fluent negative precondition the relaxation ignores, the search does not).
  const Problem q = parse_problem(
      "(define (problem q) (:domain roads) (:objects a c - place t - truck)"
      " (:init (at t a) (visited a) (visited c) (road a c)) (:goal (at t c)))", "q", d);
  const GroundResult gq = ground(d, q);
  EXPECT_TRUE(gq.unreachable_goal.empty());
  for (Planner pl : {Planner::BFS, Planner::AStar, Planner::Lazy}) {
    o.planner = pl;
    EXPECT_EQ(search(gq.task, o).status, SearchStatus::Unsolvable) << to_string(pl);
  }
}

TEST(Pddl, ExtendedSubsetErrors) {
  const std::string head = "(define (domain r) (:requirements :strips :action-costs) (:predicates (p ?x))";
  std::string m = error_of([&] { parse_domain(head + " (:functions (total-cost) - number) (:action a :parameters (?x)"
                                             " :precondition (p ?x) :effect (increase (total-cost) (dist ?x))))", "r.pddl"); },
                           SRP_E_FORMAT);
  EXPECT_NE(m.find("r.pddl:1:"), std::string::npos) << m;
  EXPECT_NE(m.find("constant"), std::string::npos) << m;
  m = error_of([&] { parse_domain(head + " (:action a :parameters (?x) :precondition (p ?x) :effect (increase (total-cost) 2)))", "r.pddl"); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find(":functions"), std::string::npos) << m;
  m = error_of([&] { parse_domain(head + " (:action a :parameters (?x - (either a b)) :precondition (p ?x) :effect (p ?x)))", "r.pddl"); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find("unknown type '(either a b)'"), std::string::npos) << m;
  m = error_of([&] { parse_domain(head + " (:action a :parameters (?x) :precondition (or (p ?x)) :effect (p ?x)))", "r.pddl"); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find("'or' is not supported"), std::string::npos) << m;
  m = error_of([&] { parse_domain(head + " (:action a :parameters (?x) :precondition (= ?x ?y) :effect (p ?x)))", "r.pddl"); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find("'?y'"), std::string::npos) << m;
  const Domain d = parse_domain(kRoads, "roads.pddl");
  m = error_of([&] { parse_problem("(define (problem q) (:domain roads) (:objects t - truck) (:goal (not (at t depot))))", "q.pddl", d); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find("q.pddl:1:"), std::string::npos) << m;
  m = error_of([&] { parse_problem("(define (problem q) (:domain roads) (:objects t - truck) (:goal (at t depot)) (:metric maximize (total-cost)))", "q.pddl", d); },
               SRP_E_FORMAT);
  EXPECT_NE(m.find("minimize"), std::string::npos) << m;
}

// 10 000 objects: the problem is read and checked in well under a second, and the call ends with
// a status within its time limit (grounding checks the clock), never an unbounded call.
TEST(Pddl, TenThousandObjectsEndWithinTheTimeLimit) {
  const Domain d = parse_domain(kRoads, "roads.pddl");
  std::string text = "(define (problem big) (:domain roads) (:objects t - truck";
  for (int i = 0; i < 10000; ++i) text += " p" + std::to_string(i);
  text += " - place) (:init (at t depot)";
  for (int i = 0; i < 10000; ++i) text += " (road depot p" + std::to_string(i) + ") (road p" + std::to_string(i) + " depot)";
  text += ") (:goal (and (at t p9999) (visited p5000))))";
  const Problem p = parse_problem(text, "big.pddl", d);
  EXPECT_EQ(p.objects.size(), 10001u);
  const Deadline deadline{Deadline::Clock::now(), 0.5};
  try {
    const GroundResult g = ground(d, p, 2000000, &deadline);
    SearchOptions o;
    o.planner = Planner::Lazy;
    o.time_limit_s = 0.5;
    o.started = deadline.start;
    const SearchResult r = search(g.task, o);
    EXPECT_TRUE(r.status == SearchStatus::Solved || r.status == SearchStatus::TimeLimit) << to_string(r.status);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), SRP_E_TIMEOUT) << e.what();
  }
  EXPECT_LT(deadline.elapsed_s(), 0.5 * 1.5 + 1.0);  // the limit, plus slack for a loaded machine
}
