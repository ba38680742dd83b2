/* Abuse cases: scenes, scene graphs, PDDL domains and plans (tests/c_abuse_test.c describes the suite). */
#include "abuse.h"

/* ---- scenes ------------------------------------------------------------------------------------- */
static srp_status call_scene_create_intrinsics(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_scene_create((const srp_intrinsics *)s, NULL, NULL, 0, &out);
  srp_scene_destroy(out);
  return st;
}
static srp_status call_scene_create_table(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_scene_create(NULL, (const srp_pose *)s, NULL, 0, &out);
  srp_scene_destroy(out);
  return st;
}
static srp_status call_scene_create_object(void *s) {
  srp_scene *out = NULL;
  srp_object_pose o;
  srp_status st;
  o.object_id = 7;
  memcpy(&o.camera_from_object, s, sizeof o.camera_from_object);
  o.score = 1;
  st = srp_scene_create(NULL, NULL, &o, 1, &out);
  srp_scene_destroy(out);
  return st;
}

void section_scene(void) {
  srp_scene *s = (srp_scene *)&g;
  srp_object_pose o;
  srp_pose pose;
  srp_intrinsics k;
  int32_t n = 0;
  char buf[16], path[4096];
  size_t needed = 0;
  const srp_pose table = pose_at(0, 0, 1);

  VOID(srp_scene_destroy(NULL));
  FAILS(srp_scene_create(NULL, NULL, NULL, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_create(NULL, NULL, NULL, 1, &s), SRP_E_INVALID_ARG, "objects");
  CHECK(s == NULL);
  o.object_id = 7;
  o.camera_from_object = pose_at(0, 0, 1);
  o.score = 1;
  FAILS(srp_scene_create(NULL, NULL, &o, SIZE_MAX, &s), SRP_E_INVALID_ARG, "count");
  o.score = NAN;
  FAILS(srp_scene_create(NULL, NULL, &o, 1, &s), SRP_E_INVALID_ARG, "score");
  o.score = -INFINITY;
  FAILS(srp_scene_create(NULL, NULL, &o, 1, &s), SRP_E_INVALID_ARG, "score");
  RUN_POKES("srp_scene_create", call_scene_create_intrinsics, g.k, k_bad_intrinsics, SRP_E_INVALID_ARG);
  RUN_ANY("srp_scene_create", call_scene_create_intrinsics, g.k, k_huge_intrinsics);
  RUN_POKES("srp_scene_create", call_scene_create_table, table, k_bad_poses, SRP_E_INVALID_ARG);
  RUN_ANY("srp_scene_create", call_scene_create_table, table, k_huge_poses);
  RUN_POKES("srp_scene_create", call_scene_create_object, table, k_bad_poses, SRP_E_INVALID_ARG);
  RUN_ANY("srp_scene_create", call_scene_create_object, table, k_huge_poses);

  FAILS(srp_scene_load_json(NULL, &s), SRP_E_INVALID_ARG, "path");
  FAILS(srp_scene_load_json(SRP_DATA_DIR "/tray_init.json", NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_load_json("/nonexistent/scene.json", &s), SRP_E_NOT_FOUND, "/nonexistent/scene.json");
  CHECK(s == NULL);
  {
    /* Malformed scene files: each must be SRP_E_FORMAT (or INVALID_ARG for a bad pose) naming the file. */
    static const char *const bad[] = {
        "",
        "[]",
        "{\"objects\": 3}",
        "{\"objects\": [{\"id\": 1}]}",
        "{\"objects\": [{\"id\": 1, \"pose\": {\"p\": [0, 0], \"q\": [1, 0, 0, 0]}}]}",
        "{\"objects\": [{\"id\": 1, \"pose\": {\"p\": [0, 0, 1e999], \"q\": [1, 0, 0, 0]}}]}",
        "{\"objects\": [{\"id\": 1, \"pose\": {\"p\": [0, 0, 1], \"q\": [0, 0, 0, 0]}}]}",
        "{\"objects\": [{\"id\": \"one\", \"pose\": {\"p\": [0, 0, 1], \"q\": [1, 0, 0, 0]}}]}",
        "{\"objects\": [{\"id\": 1e20, \"pose\": {\"p\": [0, 0, 1], \"q\": [1, 0, 0, 0]}}]}",
        "{\"camera\": {\"fx\": -1, \"fy\": 1, \"cx\": 0, \"cy\": 0, \"width\": 10, \"height\": 10}, \"objects\": []}",
        "{\"camera\": {\"fx\": 1, \"fy\": 1, \"cx\": 0, \"cy\": 0, \"width\": 1e12, \"height\": 10}, \"objects\": []}",
        "{\"frame\": \"table\", \"objects\": [{\"id\": 1, \"pose\": {\"p\": [0, 0, 1], \"q\": [1, 0, 0, 0]}}]}",
        "{\"frame\": \"moon\", \"objects\": []}",
    };
    size_t i;
    snprintf(path, sizeof path, "%s/bad_scene.json", g.dir);
    for (i = 0; i < COUNT(bad); ++i) {
      srp_status st;
      CHECK(write_file(path, bad[i]));
      srp_clear_error();
      st = srp_scene_load_json(path, &s);
      if ((st == SRP_E_FORMAT || st == SRP_E_INVALID_ARG) && message_ok("srp_scene_load_json", "bad_scene.json") &&
          s == NULL) {
        ++g_passed;
      } else {
        ++g_failed;
        fprintf(stderr, "%s:%d: srp_scene_load_json('%s') returned %d (%s): '%s'\n", __FILE__, __LINE__, bad[i],
                (int)st, srp_status_str(st), srp_last_error());
        srp_scene_destroy(s);
        s = NULL;
      }
    }
  }

  FAILS(srp_scene_count(NULL, &n), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_count(g.init, NULL), SRP_E_INVALID_ARG, "out_count");
  FAILS(srp_scene_get(NULL, 0, &o), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_get(g.init, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_get(g.init, -1, &o), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_get(g.init, INT32_MAX, &o), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_get(g.empty, 0, &o), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_camera_from_table(NULL, &pose), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_camera_from_table(g.init, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_camera_from_table(g.empty, &pose), SRP_E_NOT_FOUND, "camera_from_table");
  FAILS(srp_scene_intrinsics(NULL, &k), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_intrinsics(g.init, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_to_json(NULL, buf, sizeof buf, &needed), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_to_json(g.init, NULL, 100, &needed), SRP_E_INVALID_ARG, "buf");
  FAILS(srp_scene_to_json(g.init, buf, sizeof buf, &needed), SRP_E_BUFFER_TOO_SMALL, "capacity");
  CHECK(needed > sizeof buf);
  FAILS(srp_scene_to_json(g.init, NULL, 0, NULL), SRP_E_BUFFER_TOO_SMALL, "capacity");
  FAILS(srp_scene_save_json(NULL, "x.json"), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_save_json(g.init, NULL), SRP_E_INVALID_ARG, "path");
  FAILS(srp_scene_save_json(g.init, "/nonexistent/dir/scene.json"), SRP_E_IO, "/nonexistent/dir/scene.json");
}

/* ---- scene graphs ------------------------------------------------------------------------------- */
static srp_status call_graph_options(void *s) {
  srp_scene_graph *out = NULL;
  srp_status st = srp_scene_graph_build(g.catalog, g.init, (const srp_scene_graph_options *)s, &out);
  srp_scene_graph_destroy(out);
  return st;
}
static srp_status call_graph_node(void *s) { return srp_scene_graph_node(g.graph, 0, (srp_graph_node *)s); }

static const poke k_bad_graph_options[] = {
    P_F64(srp_scene_graph_options, contact_tolerance, NAN, "contact_tolerance"),
    P_F64(srp_scene_graph_options, contact_tolerance, -1.0, "contact_tolerance"),
    P_F64(srp_scene_graph_options, contact_tolerance, INFINITY, "contact_tolerance"),
    P_F64(srp_scene_graph_options, table_tolerance, NAN, "table_tolerance"),
    P_F64(srp_scene_graph_options, table_tolerance, -INFINITY, "table_tolerance"),
    P_F64(srp_scene_graph_options, axis_tolerance, NAN, "axis_tolerance"),
    P_F64(srp_scene_graph_options, axis_tolerance, 4.0, "axis_tolerance"),
    P_F64(srp_scene_graph_options, axis_tolerance, -0.1, "axis_tolerance"),
    P_F64(srp_scene_graph_options, footprint_band, 0.0, "footprint_band"),
    P_F64(srp_scene_graph_options, footprint_band, NAN, "footprint_band"),
    P_F64(srp_scene_graph_options, footprint_band, INFINITY, "footprint_band"),
    P_I32(srp_scene_graph_options, lod, -1, "lod"),
    P_I32(srp_scene_graph_options, lod, 17, "lod"),
    P_I32(srp_scene_graph_options, near_enabled, 2, "near_enabled"),
    P_I32(srp_scene_graph_options, near_use_regions, -1, "near_use_regions"),
    P_F64(srp_scene_graph_options, near_factor, NAN, "near_factor"),
    P_F64(srp_scene_graph_options, near_factor, -2.0, "near_factor"),
    P_I32(srp_scene_graph_options, num_near_pairs, 1, "near_pairs"), /* near_pairs is NULL */
    P_I32(srp_scene_graph_options, num_near_pairs, -1, "near_pairs"),
    P_I32(srp_scene_graph_options, num_near_pairs, INT32_MAX, "near_pairs"),
};

void section_graph(void) {
  srp_scene_graph *gr = (srp_scene_graph *)&g;
  srp_scene_graph_options options;
  srp_graph_node node;
  srp_graph_edge edge;
  int32_t n = 0;
  char buf[8];
  size_t needed = 0;
  const int32_t self_pair[2] = {4, 4};

  VOID(srp_scene_graph_options_init(NULL));
  VOID(srp_scene_graph_destroy(NULL));
  srp_scene_graph_options_init(&options);
  FAILS(srp_scene_graph_build(g.catalog, g.init, NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_graph_build(NULL, g.init, NULL, &gr), SRP_E_INVALID_ARG, "catalog");
  CHECK(gr == NULL);
  FAILS(srp_scene_graph_build(g.catalog, NULL, NULL, &gr), SRP_E_INVALID_ARG, "scene");
  RUN_STRUCT_SIZES("srp_scene_graph_build", call_graph_options, options);
  RUN_POKES("srp_scene_graph_build", call_graph_options, options, k_bad_graph_options, SRP_E_INVALID_ARG);
  options.near_pairs = self_pair;
  options.num_near_pairs = 1;
  FAILS(srp_scene_graph_build(g.catalog, g.init, &options, &gr), SRP_E_INVALID_ARG, "near_pairs");
  {
    /* An object id the catalog lacks; duplicate object ids; a scene with a non-finite-free but huge pose. */
    srp_object_pose o[2];
    srp_scene *s = NULL;
    o[0].object_id = 4242;
    o[0].camera_from_object = pose_at(0, 0, 1);
    o[0].score = 1;
    o[1] = o[0];
    CHECK(srp_scene_create(NULL, NULL, o, 1, &s) == SRP_OK);
    FAILS(srp_scene_graph_build(g.catalog, s, NULL, &gr), SRP_E_NOT_FOUND, "4242");
    srp_scene_destroy(s);
    s = NULL;
    o[0].object_id = o[1].object_id = 4;
    CHECK(srp_scene_create(NULL, NULL, o, 2, &s) == SRP_OK);
    FAILS(srp_scene_graph_build(g.catalog, s, NULL, &gr), SRP_E_INVALID_ARG, "twice");
    srp_scene_destroy(s);
    s = NULL;
    o[0].camera_from_object.p[2] = 1e300;
    o[1].object_id = 7;
    CHECK(srp_scene_create(NULL, NULL, o, 2, &s) == SRP_OK);
    gr = NULL;
    ANY(srp_scene_graph_build(g.catalog, s, NULL, &gr));
    srp_scene_graph_destroy(gr);
    srp_scene_destroy(s);
    ANY(srp_scene_graph_build(g.catalog, g.empty, NULL, &gr)); /* no objects, no table */
    srp_scene_graph_destroy(gr);
    gr = NULL;
  }

  FAILS(srp_scene_graph_node_count(NULL, &n), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_node_count(g.graph, NULL), SRP_E_INVALID_ARG, "out_count");
  node.struct_size = sizeof node;
  FAILS(srp_scene_graph_node(NULL, 0, &node), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_node(g.graph, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_graph_node(g.graph, -1, &node), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_graph_node(g.graph, INT32_MAX, &node), SRP_E_INVALID_ARG, "index");
  RUN_STRUCT_SIZES("srp_scene_graph_node", call_graph_node, node);
  FAILS(srp_scene_graph_edge_count(NULL, &n), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_edge_count(g.graph, NULL), SRP_E_INVALID_ARG, "out_count");
  FAILS(srp_scene_graph_edge(NULL, 0, &edge), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_edge(g.graph, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_graph_edge(g.graph, -1, &edge), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_graph_edge(g.graph, INT32_MAX, &edge), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_graph_to_json(NULL, buf, sizeof buf, &needed), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_to_json(g.graph, NULL, 64, &needed), SRP_E_INVALID_ARG, "buf");
  FAILS(srp_scene_graph_to_json(g.graph, buf, sizeof buf, &needed), SRP_E_BUFFER_TOO_SMALL, "capacity");
  FAILS(srp_scene_graph_to_dot(NULL, buf, sizeof buf, &needed), SRP_E_INVALID_ARG, "graph");
  FAILS(srp_scene_graph_to_dot(g.graph, NULL, 64, NULL), SRP_E_INVALID_ARG, "buf");
  FAILS(srp_scene_graph_to_dot(g.graph, buf, sizeof buf, NULL), SRP_E_BUFFER_TOO_SMALL, "capacity");
}

/* ---- PDDL domains and plans --------------------------------------------------------------------- */
static srp_status call_plan_options(void *s) {
  srp_task_plan *out = NULL;
  srp_status st = srp_plan(g.catalog, g.init, g.goal, NULL, (const srp_plan_options *)s, &out);
  srp_task_plan_destroy(out);
  return st;
}
static srp_status call_plan_graph_options(void *s) {
  srp_plan_options o;
  srp_plan_options_init(&o);
  o.graph = (const srp_scene_graph_options *)s;
  return call_plan_options(&o);
}
static srp_status call_plan_action(void *s) { return srp_task_plan_action(g.plan, 0, (srp_plan_action *)s); }
static srp_status call_plan_stats(void *s) { return srp_task_plan_stats(g.plan, (srp_plan_stats *)s); }

void section_plan(void) {
  srp_domain *d = (srp_domain *)&g;
  srp_task_plan *p = (srp_task_plan *)&g;
  srp_plan_options options;
  srp_scene_graph_options graph_options;
  srp_plan_action action;
  srp_plan_stats stats;
  int32_t n = 0, id = 0;
  const char *name = NULL;
  char buf[8], path[4096];
  size_t needed = 0;
  static const poke bad_options[] = {
      P_I32(srp_plan_options, planner, 4, "planner"),
      P_I32(srp_plan_options, planner, -1, "planner"),
      P_I64(srp_plan_options, max_nodes, -1, "max_nodes"),
      P_I64(srp_plan_options, max_nodes, INT64_MIN, "max_nodes"),
      P_F64(srp_plan_options, time_limit_s, NAN, "time_limit_s"),
      P_I32(srp_plan_options, table_goals, 2, "table_goals"),
      P_I32(srp_plan_options, num_goal_near_pairs, 1, "goal_near_pairs"), /* goal_near_pairs is NULL */
      P_I32(srp_plan_options, num_goal_near_pairs, -7, "goal_near_pairs"),
  };

  VOID(srp_domain_destroy(NULL));
  FAILS(srp_domain_load(NULL, &d), SRP_E_INVALID_ARG, "path");
  CHECK(d == NULL);
  FAILS(srp_domain_load("x.pddl", NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_domain_load("/nonexistent/domain.pddl", &d), SRP_E_NOT_FOUND, "/nonexistent/domain.pddl");
  {
    static const char *const bad[] = {
        "",
        "(",
        ")",
        "(define (domain d) (:requirements :adl))",
        "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (q ?x) :effect (p ?x)))",
        "(define (domain d) (:action a :parameters (?x ?x) :effect (and)))",
        "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :effect (forall (?y) (p ?y))))",
        "(define (problem p) (:domain d))",
        "(define (domain d) (:types a - b b - a))",
    };
    size_t i;
    snprintf(path, sizeof path, "%s/bad_domain.pddl", g.dir);
    for (i = 0; i < COUNT(bad); ++i) {
      srp_status st;
      CHECK(write_file(path, bad[i]));
      srp_clear_error();
      st = srp_domain_load(path, &d);
      if (st == SRP_E_FORMAT && message_ok("srp_domain_load", "bad_domain.pddl") && d == NULL) {
        ++g_passed;
      } else {
        ++g_failed;
        fprintf(stderr, "%s:%d: srp_domain_load('%s') returned %d (%s): '%s'\n", __FILE__, __LINE__, bad[i], (int)st,
                srp_status_str(st), srp_last_error());
        srp_domain_destroy(d);
        d = NULL;
      }
    }
  }
  FAILS(srp_domain_default(NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_domain_to_pddl(NULL, buf, sizeof buf, &needed), SRP_E_INVALID_ARG, "domain");
  FAILS(srp_domain_to_pddl(g.domain, NULL, 64, &needed), SRP_E_INVALID_ARG, "buf");
  FAILS(srp_domain_to_pddl(g.domain, buf, sizeof buf, &needed), SRP_E_BUFFER_TOO_SMALL, "capacity");

  VOID(srp_plan_options_init(NULL));
  VOID(srp_task_plan_destroy(NULL));
  srp_plan_options_init(&options);
  FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_plan(NULL, g.init, g.goal, NULL, NULL, &p), SRP_E_INVALID_ARG, "catalog");
  CHECK(p == NULL);
  FAILS(srp_plan(g.catalog, NULL, g.goal, NULL, NULL, &p), SRP_E_INVALID_ARG, "initial");
  FAILS(srp_plan(g.catalog, g.init, NULL, NULL, NULL, &p), SRP_E_INVALID_ARG, "goal");
  RUN_STRUCT_SIZES("srp_plan", call_plan_options, options);
  RUN_POKES("srp_plan", call_plan_options, options, bad_options, SRP_E_INVALID_ARG);
  srp_scene_graph_options_init(&graph_options);
  RUN_STRUCT_SIZES("srp_plan", call_plan_graph_options, graph_options);
  RUN_POKES("srp_plan", call_plan_graph_options, graph_options, k_bad_graph_options, SRP_E_INVALID_ARG);
  {
    const int32_t pairs[2] = {4, 4242};
    options.goal_near_pairs = pairs;
    options.num_goal_near_pairs = 1;
    FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &p), SRP_E_NOT_FOUND, "goal_near_pairs");
    srp_plan_options_init(&options);
    options.time_limit_s = INFINITY; /* documented: no limit */
    OK(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &p));
    srp_task_plan_destroy(p);
    p = NULL;
    options.time_limit_s = -INFINITY;
    ANY(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &p));
    srp_task_plan_destroy(p);
    p = NULL;
    options.time_limit_s = 1e-300;
    ANY(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &p));
    srp_task_plan_destroy(p);
    p = NULL;
    srp_plan_options_init(&options);
    options.max_nodes = 1; /* NO_SOLUTION (max_nodes) or a plan */
    ANY(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &p));
    srp_task_plan_destroy(p);
    p = NULL;
    /* Goal objects missing from the initial scene. */
    FAILS(srp_plan(g.catalog, g.empty, g.goal, NULL, NULL, &p), SRP_E_NO_SOLUTION, "");
  }

  FAILS(srp_task_plan_action_count(NULL, &n), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_action_count(g.plan, NULL), SRP_E_INVALID_ARG, "out_count");
  action.struct_size = sizeof action;
  FAILS(srp_task_plan_action(NULL, 0, &action), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_action(g.plan, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_task_plan_action(g.plan, -1, &action), SRP_E_INVALID_ARG, "index");
  FAILS(srp_task_plan_action(g.plan, INT32_MAX, &action), SRP_E_INVALID_ARG, "index");
  RUN_STRUCT_SIZES("srp_task_plan_action", call_plan_action, action);
  FAILS(srp_task_plan_action_arg(NULL, 0, 0, &name, &id), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_action_arg(g.plan, -1, 0, &name, &id), SRP_E_INVALID_ARG, "index");
  FAILS(srp_task_plan_action_arg(g.plan, 0, -1, &name, &id), SRP_E_INVALID_ARG, "arg_index");
  FAILS(srp_task_plan_action_arg(g.plan, 0, INT32_MAX, &name, &id), SRP_E_INVALID_ARG, "arg_index");
  OK(srp_task_plan_action_arg(g.plan, 0, 0, NULL, NULL)); /* both outputs may be NULL */
  stats.struct_size = sizeof stats;
  FAILS(srp_task_plan_stats(NULL, &stats), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_stats(g.plan, NULL), SRP_E_INVALID_ARG, "out");
  RUN_STRUCT_SIZES("srp_task_plan_stats", call_plan_stats, stats);
  FAILS(srp_task_plan_problem_pddl(NULL, buf, sizeof buf, &needed), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_problem_pddl(g.plan, NULL, 64, &needed), SRP_E_INVALID_ARG, "buf");
  FAILS(srp_task_plan_problem_pddl(g.plan, buf, sizeof buf, &needed), SRP_E_BUFFER_TOO_SMALL, "capacity");
  FAILS(srp_task_plan_write_pddl(NULL, g.dir), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_write_pddl(g.plan, NULL), SRP_E_INVALID_ARG, "directory");
  snprintf(path, sizeof path, "%s/empty.json/pddl", g.dir); /* under a regular file */
  FAILS(srp_task_plan_write_pddl(g.plan, path), SRP_E_IO, "empty.json");
}
