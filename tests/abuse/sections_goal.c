/* Declared goals (srp_goal_*, srp_plan_goal) and PDDL problems (srp_problem_*, srp_plan_pddl): NULL
 * arguments, bad counts and kinds, malformed and contradictory text, other domains, options. */
#include "abuse.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static srp_goal *g_goal;

static srp_status call_plan_goal_options(void *s) {
  srp_task_plan *out = NULL;
  srp_status st = srp_plan_goal(g.catalog, g.init, g_goal, NULL, (const srp_plan_options *)s, &out);
  srp_task_plan_destroy(out);
  return st;
}

static void goals(void) {
  srp_goal *goal = (srp_goal *)&g;
  srp_goal_relation r = {SRP_GOAL_IN, 4, 1}, bad_kind = {7, 4, 1}, out_r;
  srp_task_plan *p = (srp_task_plan *)&g;
  srp_plan_options options;
  int32_t n = -1;
  static const poke bad_options[] = {
      P_I32(srp_plan_options, planner, 4, "planner"),
      P_I64(srp_plan_options, max_state_bytes, -1, "max_state_bytes"),
      P_I64(srp_plan_options, max_nodes, -1, "max_nodes"),
  };
  VOID(srp_goal_destroy(NULL));
  FAILS(srp_goal_create(&r, 1, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_goal_create(NULL, 1, &goal), SRP_E_INVALID_ARG, "relations");
  CHECK(goal == NULL);
  FAILS(srp_goal_create(&r, -1, &goal), SRP_E_INVALID_ARG, "num_relations");
  FAILS(srp_goal_create(&bad_kind, 1, &goal), SRP_E_INVALID_ARG, "relations[0].kind");
  FAILS(srp_goal_parse(NULL, "[]", &goal), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_goal_parse(g.catalog, NULL, &goal), SRP_E_INVALID_ARG, "text");
  FAILS(srp_goal_parse(g.catalog, "[]", NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_goal_parse(g.catalog, "[{\"on\": [\"mug\"", &goal), SRP_E_FORMAT, "goal");
  FAILS(srp_goal_parse(g.catalog, "[{\"under\": [\"mug\", \"tray\"]}]", &goal), SRP_E_FORMAT, "under");
  FAILS(srp_goal_parse(g.catalog, "[{\"on\": [\"mug\", 3.5]}]", &goal), SRP_E_FORMAT, "goal[0].on[1]");
  FAILS(srp_goal_parse(g.catalog, "[{\"on\": [\"spoon\", \"plate\"]}]", &goal), SRP_E_NOT_FOUND, "spoon");
  FAILS(srp_goal_parse(g.catalog, "[{\"in\": [4, 4242]}]", &goal), SRP_E_NOT_FOUND, "4242");
  FAILS(srp_goal_parse(g.catalog, "(:goal (and (on mug plate)", &goal), SRP_E_FORMAT, "goal:1:");
  FAILS(srp_goal_parse(g.catalog, "(:goal (under mug plate))", &goal), SRP_E_FORMAT, "under");
  FAILS(srp_goal_parse(g.catalog, "(:goal (ontable mug plate))", &goal), SRP_E_FORMAT, "takes 1");
  ANY(srp_goal_parse(g.catalog, "\xff\xfe{[", &goal));
  srp_goal_destroy(goal);
  goal = NULL;

  OK(srp_goal_create(&r, 1, &g_goal));
  FAILS(srp_goal_relation_count(NULL, &n), SRP_E_INVALID_ARG, "goal");
  FAILS(srp_goal_relation_count(g_goal, NULL), SRP_E_INVALID_ARG, "out_count");
  FAILS(srp_goal_relation_at(NULL, 0, &out_r), SRP_E_INVALID_ARG, "goal");
  FAILS(srp_goal_relation_at(g_goal, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_goal_relation_at(g_goal, 1, &out_r), SRP_E_INVALID_ARG, "index");
  FAILS(srp_goal_relation_at(g_goal, -1, &out_r), SRP_E_INVALID_ARG, "index");

  FAILS(srp_plan_goal(g.catalog, g.init, g_goal, NULL, NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_plan_goal(NULL, g.init, g_goal, NULL, NULL, &p), SRP_E_INVALID_ARG, "catalog");
  CHECK(p == NULL);
  FAILS(srp_plan_goal(g.catalog, NULL, g_goal, NULL, NULL, &p), SRP_E_INVALID_ARG, "initial");
  FAILS(srp_plan_goal(g.catalog, g.init, NULL, NULL, NULL, &p), SRP_E_INVALID_ARG, "goal");
  srp_plan_options_init(&options);
  RUN_STRUCT_SIZES("srp_plan_goal", call_plan_goal_options, options);
  RUN_POKES("srp_plan_goal", call_plan_goal_options, options, bad_options, SRP_E_INVALID_ARG);
  {
    /* Contradictions and absent objects: SRP_E_NO_SOLUTION naming the relations. */
    static const char *const contradictory[][2] = {
        {"[{\"in\": [\"mug\", \"tray\"]}, {\"on\": [\"mug\", \"plate\"]}]", "both"},
        {"[{\"near\": [\"mug\", \"tray\"]}, {\"near\": [\"mug\", \"plate\"]}]", "near one parent"},
        {"[{\"in\": [\"mug\", \"tray\"]}, {\"near\": [\"mug\", \"tray\"]}]", "near means beside"},
        {"[{\"in\": [\"cup\", \"tray\"]}]", "not in the initial scene"},
        {"[{\"on\": [\"mug\", \"mug\"]}]", "itself"},
        {"[{\"on\": [\"mug\", \"tray\"]}]", "does not support 'on'"},
    };
    size_t i;
    for (i = 0; i < COUNT(contradictory); ++i) {
      srp_goal *c = NULL;
      OK(srp_goal_parse(g.catalog, contradictory[i][0], &c));
      FAILS(srp_plan_goal(g.catalog, g.init, c, NULL, NULL, &p), SRP_E_NO_SOLUTION, contradictory[i][1]);
      srp_goal_destroy(c);
    }
  }
  srp_goal_destroy(g_goal);
  g_goal = NULL;
}

static void problems(void) {
  srp_problem *pr = (srp_problem *)&g, *ok = NULL;
  srp_task_plan *p = (srp_task_plan *)&g;
  srp_domain *other = NULL;
  char path[4096];
  const char *problem_text =
      "(define (problem p) (:domain srp-tabletop) (:objects a b - item n0 n1 - level)\n"
      " (:init (handempty) (ontable a) (ontable b) (clear a) (clear b) (loose a) (loose b) (can-on b)\n"
      "  (load a n0) (load b n0) (anchors a n0) (anchors b n0) (zero n0) (succ n0 n1))\n"
      " (:goal (on a b)))";
  VOID(srp_problem_destroy(NULL));
  FAILS(srp_problem_load(NULL, "p.pddl", &pr), SRP_E_INVALID_ARG, "domain");
  CHECK(pr == NULL);
  FAILS(srp_problem_load(g.domain, NULL, &pr), SRP_E_INVALID_ARG, "path");
  FAILS(srp_problem_load(g.domain, "p.pddl", NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_problem_load(g.domain, "/nonexistent/p.pddl", &pr), SRP_E_NOT_FOUND, "/nonexistent/p.pddl");
  FAILS(srp_problem_load(g.domain, g.dir, &pr), SRP_E_IO, "directory");
  FAILS(srp_problem_parse(NULL, problem_text, &pr), SRP_E_INVALID_ARG, "domain");
  FAILS(srp_problem_parse(g.domain, NULL, &pr), SRP_E_INVALID_ARG, "text");
  FAILS(srp_problem_parse(g.domain, problem_text, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_problem_parse(g.domain, "(define (problem p) (:domain srp-tabletop)", &pr), SRP_E_FORMAT, "problem:1:");
  FAILS(srp_problem_parse(g.domain, "(define (problem p) (:domain blocks) (:goal (handempty)))", &pr), SRP_E_FORMAT,
        "blocks");
  FAILS(srp_problem_parse(g.domain, "(define (problem p) (:domain srp-tabletop) (:goal (ontable zz)))", &pr),
        SRP_E_FORMAT, "unknown object 'zz'");
  FAILS(srp_problem_parse(g.domain, "(define (problem p) (:objects a - spoon) (:goal (handempty)))", &pr), SRP_E_FORMAT,
        "spoon");
  FAILS(srp_problem_parse(g.domain, "(define (problem p) (:goal (flying a)))", &pr), SRP_E_FORMAT, "flying");
  OK(srp_problem_parse(g.domain, problem_text, &ok));

  FAILS(srp_plan_pddl(g.domain, ok, NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_plan_pddl(NULL, ok, NULL, &p), SRP_E_INVALID_ARG, "domain");
  CHECK(p == NULL);
  FAILS(srp_plan_pddl(g.domain, NULL, NULL, &p), SRP_E_INVALID_ARG, "problem");
  snprintf(path, sizeof path, "%s/other_domain.pddl", g.dir);
  if (write_file(path, "(define (domain other) (:predicates (p)) (:action a :parameters () :precondition () :effect (p)))")) {
    OK(srp_domain_load(path, &other));
    FAILS(srp_plan_pddl(other, ok, NULL, &p), SRP_E_INVALID_ARG, "srp-tabletop");
    srp_domain_destroy(other);
  }
  {
    srp_plan_options o;
    srp_plan_options_init(&o);
    o.robot = (const srp_robot *)&g;
    FAILS(srp_plan_pddl(g.domain, ok, &o, &p), SRP_E_INVALID_ARG, "options->robot");
    srp_plan_options_init(&o);
    o.max_state_bytes = -5;
    FAILS(srp_plan_pddl(g.domain, ok, &o, &p), SRP_E_INVALID_ARG, "max_state_bytes");
    o.max_state_bytes = 0;
    OK(srp_plan_pddl(g.domain, ok, &o, &p));
    srp_task_plan_destroy(p);
  }
  srp_problem_destroy(ok);
}

void section_goal(void) {
  goals();
  problems();
}
