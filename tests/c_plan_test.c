/* Scene graphs, PDDL domains and task planning (srp_plan) exercised from C: the built-in tableware,
 * hand-made initial and goal scenes (the paper's tray setting), graph edges, BFS and A* plans
 * replayed by an independent applier of the reported relations, PDDL out, and bad input.
 * argv[1]: a scratch directory. Prints "N passed, N failed". */
#include <srp/srp.h>

#include "c_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* Yaw rotations about the table's z axis as (cos, sin) of the half angle: the test links libsrp
 * only (no libm), so there are no trigonometric calls. */
#define YAW_0 1.0, 0.0
#define YAW_HALF_RAD 0.9689124217106447, 0.2474039592545229 /* 0.5 rad */
#define YAW_PI 0.0, 1.0

enum { TRAY = 1, PLATE = 2, BOWL = 3, MUG = 4, CUP = 5, CAN = 6, BOX = 7 };

/* ---- poses: objects are placed in the table frame and handed over in the camera frame ---------- */
static void quat_mul(const double a[4], const double b[4], double out[4]) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

static void quat_rotate(const double q[4], const double v[3], double out[3]) {
  const double p[4] = {0, v[0], v[1], v[2]};
  const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
  double t[4], r[4];
  quat_mul(q, p, t);
  quat_mul(t, qc, r);
  out[0] = r[1];
  out[1] = r[2];
  out[2] = r[3];
}

/* A camera 1.2 m from the table looking down at it, 40 degrees from the vertical: 140 degrees about
 * the camera's x axis, q = (cos 70, sin 70, 0, 0). */
static srp_pose camera_from_table(void) {
  srp_pose t;
  t.p[0] = 0.0;
  t.p[1] = 0.02;
  t.p[2] = 1.2;
  t.q[0] = 0.3420201433256687;
  t.q[1] = 0.9396926207859084;
  t.q[2] = t.q[3] = 0;
  return t;
}

/* The object `id` with its origin (bottom centre) at table point (x, y, z), turned about z by the
 * yaw whose half angle has cosine ch and sine sh (YAW_*). */
static srp_object_pose on_table(int32_t id, double x, double y, double z, double ch, double sh) {
  const srp_pose c = camera_from_table();
  const double q_obj[4] = {ch, 0, 0, sh};
  const double p_obj[3] = {x, y, z};
  double rotated[3];
  srp_object_pose o;
  o.object_id = id;
  quat_mul(c.q, q_obj, o.camera_from_object.q);
  quat_rotate(c.q, p_obj, rotated);
  o.camera_from_object.p[0] = c.p[0] + rotated[0];
  o.camera_from_object.p[1] = c.p[1] + rotated[1];
  o.camera_from_object.p[2] = c.p[2] + rotated[2];
  o.score = 1;
  return o;
}

static srp_scene *make_scene(const srp_object_pose *objects, size_t count) {
  const srp_pose t = camera_from_table();
  srp_scene *scene = NULL;
  if (srp_scene_create(NULL, &t, objects, count, &scene) != SRP_OK) return NULL;
  return scene;
}

/* The paper's tray setting: plate in the tray (on its 5 mm floor), bowl on the plate's well (5 mm
 * up), mug in the tray beside the plate, handle towards it. */
static srp_scene *goal_scene(void) {
  srp_object_pose o[4];
  o[0] = on_table(TRAY, 0.0, 0.0, 0.0, YAW_0);
  o[1] = on_table(PLATE, -0.06, 0.0, 0.005, YAW_0);
  o[2] = on_table(BOWL, -0.06, 0.0, 0.010, YAW_0);
  o[3] = on_table(MUG, 0.11, 0.0, 0.005, YAW_PI);
  return make_scene(o, 4);
}

/* Everything apart on the table. */
static srp_scene *initial_scene(void) {
  srp_object_pose o[5];
  o[0] = on_table(TRAY, 0.0, 0.0, 0.0, YAW_0);
  o[1] = on_table(PLATE, 0.40, 0.0, 0.0, YAW_0);
  o[2] = on_table(BOWL, 0.40, 0.30, 0.0, YAW_0);
  o[3] = on_table(MUG, -0.35, 0.25, 0.0, YAW_HALF_RAD);
  o[4] = on_table(CAN, -0.35, -0.25, 0.0, YAW_0);
  return make_scene(o, 5);
}

/* ---- graph queries ---------------------------------------------------------------------------- */
/* Node index of the object with catalog id `id`, -1 if none. */
static int32_t node_of(const srp_scene_graph *g, int32_t id) {
  int32_t n = 0, i;
  srp_graph_node node;
  srp_scene_graph_node_count(g, &n);
  for (i = 0; i < n; ++i) {
    node.struct_size = sizeof node;
    if (srp_scene_graph_node(g, i, &node) == SRP_OK && node.kind == SRP_NODE_OBJECT && node.object_id == id)
      return i;
  }
  return -1;
}

static int has_edge(const srp_scene_graph *g, srp_relation relation, int32_t from, int32_t to) {
  int32_t n = 0, i;
  srp_graph_edge e;
  srp_scene_graph_edge_count(g, &n);
  for (i = 0; i < n; ++i)
    if (srp_scene_graph_edge(g, i, &e) == SRP_OK && e.relation == relation && e.from == from && e.to == to) return 1;
  return 0;
}

/* The virtual node attached to `parent` whose child is `child` (node indices), -1 if none. */
static int32_t region_between(const srp_scene_graph *g, int32_t parent, int32_t child) {
  int32_t n = 0, i;
  srp_graph_node node;
  srp_scene_graph_node_count(g, &n);
  for (i = 0; i < n; ++i) {
    node.struct_size = sizeof node;
    if (srp_scene_graph_node(g, i, &node) == SRP_OK && node.kind == SRP_NODE_VIRTUAL && node.parent == parent &&
        node.child == child)
      return i;
  }
  return -1;
}

static char *graph_text(const srp_scene_graph *g, int dot) {
  size_t needed = 0;
  char *buf;
  srp_status s = dot ? srp_scene_graph_to_dot(g, NULL, 0, &needed) : srp_scene_graph_to_json(g, NULL, 0, &needed);
  if (s != SRP_E_BUFFER_TOO_SMALL || needed == 0) return NULL;
  buf = (char *)malloc(needed);
  s = dot ? srp_scene_graph_to_dot(g, buf, needed, &needed) : srp_scene_graph_to_json(g, buf, needed, &needed);
  if (s != SRP_OK) {
    free(buf);
    return NULL;
  }
  return buf;
}

static void test_graphs(const srp_catalog *catalog) {
  srp_scene *goal = goal_scene(), *init = initial_scene();
  srp_scene_graph *g = NULL;
  srp_scene_graph_options options;
  srp_graph_node node;
  int32_t count = 0, tray, plate, bowl, mug, v, i;
  const int32_t declared[2] = {BOWL, MUG};
  char *text;
  CHECK(goal != NULL && init != NULL);
  if (!goal || !init) goto done;

  /* Support only. */
  srp_scene_graph_options_init(&options);
  CHECK(fabs(options.near_factor - 1.2) < 1e-12 && fabs(options.contact_tolerance - 0.01) < 1e-12);
  CHECK(options.near_enabled == 1 && options.near_use_regions == 1);
  options.near_enabled = 0;
  CHECK(srp_scene_graph_build(catalog, goal, &options, &g) == SRP_OK);
  CHECK(srp_scene_graph_node_count(g, &count) == SRP_OK && count == 5);
  node.struct_size = sizeof node;
  CHECK(srp_scene_graph_node(g, 0, &node) == SRP_OK && node.kind == SRP_NODE_TABLE && node.scene_index == -1 &&
        strcmp(node.name, "table") == 0);
  tray = node_of(g, TRAY), plate = node_of(g, PLATE), bowl = node_of(g, BOWL), mug = node_of(g, MUG);
  CHECK(tray > 0 && plate > 0 && bowl > 0 && mug > 0);
  CHECK(has_edge(g, SRP_REL_ON, tray, 0));
  CHECK(has_edge(g, SRP_REL_IN, plate, tray));
  CHECK(has_edge(g, SRP_REL_ON, bowl, plate));
  CHECK(has_edge(g, SRP_REL_IN, mug, tray));
  CHECK(!has_edge(g, SRP_REL_ON, mug, plate) && !has_edge(g, SRP_REL_IN, bowl, tray));
  CHECK(srp_scene_graph_edge_count(g, &count) == SRP_OK && count == 4);
  node.struct_size = sizeof node;
  CHECK(srp_scene_graph_node(g, bowl, &node) == SRP_OK && node.scene_index == 2 && strcmp(node.name, "bowl") == 0 &&
        node.clear == 1 && node.supported == 1);
  /* Table-frame centroids: the bowl (70 mm high, standing 10 mm up) is centred near z = 0.045. */
  CHECK(fabs(node.centroid[0] + 0.06) < 2e-3 && fabs(node.centroid[1]) < 2e-3 && fabs(node.centroid[2] - 0.045) < 3e-3);
  node.struct_size = sizeof node;
  CHECK(srp_scene_graph_node(g, plate, &node) == SRP_OK && node.clear == 0);
  text = graph_text(g, 0);
  CHECK(text != NULL && strstr(text, "on(bowl,plate)") != NULL && strstr(text, "in(plate,tray)") != NULL);
  free(text);
  text = graph_text(g, 1);
  CHECK(text != NULL && strncmp(text, "digraph", 7) == 0 && strstr(text, "\"bowl\"") != NULL);
  free(text);
  {
    char small[8];
    size_t needed = 0;
    CHECK_FAILS(srp_scene_graph_to_json(g, small, sizeof small, &needed), SRP_E_BUFFER_TOO_SMALL, "needs");
    CHECK(needed > sizeof small);
  }
  srp_scene_graph_destroy(g);

  /* A declared pair: the mug is near the bowl — has(bowl, v), in(v, mug). */
  options.near_pairs = declared;
  options.num_near_pairs = 1;
  CHECK(srp_scene_graph_build(catalog, goal, &options, &g) == SRP_OK);
  bowl = node_of(g, BOWL), mug = node_of(g, MUG);
  v = region_between(g, bowl, mug);
  CHECK(v > 0);
  CHECK(has_edge(g, SRP_REL_HAS, bowl, v) && has_edge(g, SRP_REL_IN_REGION, v, mug));
  node.struct_size = sizeof node;
  CHECK(srp_scene_graph_node(g, v, &node) == SRP_OK && node.kind == SRP_NODE_VIRTUAL && node.object_id == BOWL &&
        node.scene_index == -1);
  srp_scene_graph_destroy(g);

  /* The default rule (catalog proximity regions) on the goal: the mug beside the plate lies in the
   * plate's 0.175 m region, not in the bowl's 0.13 m one. */
  CHECK(srp_scene_graph_build(catalog, goal, NULL, &g) == SRP_OK);
  CHECK(region_between(g, node_of(g, PLATE), node_of(g, MUG)) > 0);
  CHECK(region_between(g, node_of(g, BOWL), node_of(g, MUG)) < 0);
  srp_scene_graph_destroy(g);

  /* Initial scene: everything on the table, nothing near anything. */
  CHECK(srp_scene_graph_build(catalog, init, NULL, &g) == SRP_OK);
  CHECK(srp_scene_graph_edge_count(g, &count) == SRP_OK && count == 5);
  for (i = 1; i <= 5; ++i) CHECK(has_edge(g, SRP_REL_ON, i, 0));
  srp_scene_graph_destroy(g);
done:
  srp_scene_destroy(goal);
  srp_scene_destroy(init);
}

/* ---- an independent applier of the reported relations ---------------------------------------- */
typedef struct world {
  int32_t relation[8]; /* by catalog id: SRP_REL_ON / SRP_REL_IN / SRP_REL_HOLDING */
  int32_t target[8];   /* supporter id, 0 = the table */
  int32_t near[8];     /* near parent id, 0 = none */
} world;

/* Replays the plan from "everything on the table"; 0 on an inconsistent action. */
static int replay(const srp_task_plan *plan, world *w, int print) {
  int32_t n = 0, i, k, held = 0;
  srp_plan_action a;
  for (i = 0; i < 8; ++i) w->relation[i] = SRP_REL_ON, w->target[i] = 0, w->near[i] = 0;
  if (srp_task_plan_action_count(plan, &n) != SRP_OK) return 0;
  for (i = 0; i < n; ++i) {
    a.struct_size = sizeof a;
    if (srp_task_plan_action(plan, i, &a) != SRP_OK) return 0;
    if (print) printf("  %d. %-40s -> %s\n", (int)(i + 1), a.text, a.establishes);
    if (a.object_id < 1 || a.object_id > 7 || a.num_args < 1) return 0;
    for (k = 0; k < a.num_args; ++k) {
      const char *name = NULL;
      int32_t id = -2;
      if (srp_task_plan_action_arg(plan, i, k, &name, &id) != SRP_OK || name == NULL || strstr(a.text, name) == NULL)
        return 0;
      if (k == 0 && id != a.object_id) return 0;
    }
    if (a.relation == SRP_REL_HOLDING) {
      int32_t j;
      if (held) return 0; /* one hand */
      for (j = 1; j < 8; ++j)
        if (w->relation[j] != SRP_REL_HOLDING && w->target[j] == a.object_id) return 0; /* something on it */
      held = a.object_id;
      w->relation[a.object_id] = SRP_REL_HOLDING;
      w->near[a.object_id] = 0;
    } else if (a.relation == SRP_REL_ON || a.relation == SRP_REL_IN) {
      if (held != a.object_id) return 0;
      if (a.target_is_table != (a.target_id == -1) || (a.target_is_table && a.target_index != -1)) return 0;
      held = 0;
      w->relation[a.object_id] = a.relation;
      w->target[a.object_id] = a.target_is_table ? 0 : a.target_id;
      if (a.near_parent_id > 0) w->near[a.object_id] = a.near_parent_id;
    } else {
      return 0;
    }
  }
  return held == 0;
}

static int tray_goal_holds(const world *w) {
  return w->relation[PLATE] == SRP_REL_IN && w->target[PLATE] == TRAY && w->relation[BOWL] == SRP_REL_ON &&
         w->target[BOWL] == PLATE && w->relation[MUG] == SRP_REL_IN && w->target[MUG] == TRAY &&
         w->relation[TRAY] == SRP_REL_ON && w->target[TRAY] == 0;
}

static int file_exists(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return 0;
  fclose(f);
  return 1;
}

static void test_plans(const srp_catalog *catalog, const char *dir) {
  srp_scene *goal = goal_scene(), *init = initial_scene();
  srp_task_plan *bfs = NULL, *astar = NULL, *plan = NULL;
  srp_plan_options options;
  srp_scene_graph_options graph;
  srp_plan_action a;
  srp_plan_stats stats;
  world w;
  int32_t n_bfs = 0, n_astar = 0, n = 0;
  const int32_t declared[2] = {BOWL, MUG};
  char path[4200];
  CHECK(goal != NULL && init != NULL);
  if (!goal || !init) goto done;

  srp_plan_options_init(&options);
  CHECK(options.planner == SRP_PLANNER_ASTAR && options.max_nodes == 500000 && options.table_goals == 1);
  /* Goal relations: the support of every goal object plus the declared "mug near the bowl". */
  srp_scene_graph_options_init(&graph);
  graph.near_enabled = 0;
  options.graph = &graph;
  options.goal_near_pairs = declared;
  options.num_goal_near_pairs = 1;

  options.planner = SRP_PLANNER_BFS;
  CHECK(srp_plan(catalog, init, goal, NULL, &options, &bfs) == SRP_OK);
  CHECK(srp_task_plan_action_count(bfs, &n_bfs) == SRP_OK && n_bfs > 0);
  printf("BFS plan:\n");
  CHECK(replay(bfs, &w, 1));
  CHECK(tray_goal_holds(&w) && w.near[MUG] == BOWL);
  /* plate into the tray, bowl onto the plate, mug into the tray near the bowl: 3 picks + 3 places. */
  CHECK(n_bfs == 6);
  a.struct_size = sizeof a;
  CHECK(srp_task_plan_action(bfs, n_bfs - 1, &a) == SRP_OK);
  CHECK(a.establishes_goal == 1 && a.object_id == MUG && a.object_index == 3 && a.relation == SRP_REL_IN &&
        a.target_id == TRAY && a.target_index == 0 && a.near_parent_id == BOWL && a.near_parent_index == 2);
  CHECK(strstr(a.establishes, "(in mug tray)") != NULL && strstr(a.establishes, "(in v-bowl-mug mug)") != NULL);
  a.struct_size = sizeof a;
  CHECK(srp_task_plan_action(bfs, 0, &a) == SRP_OK && a.relation == SRP_REL_HOLDING && a.establishes_goal == 0 &&
        strncmp(a.name, "pick-", 5) == 0);
  stats.struct_size = sizeof stats;
  CHECK(srp_task_plan_stats(bfs, &stats) == SRP_OK && stats.expanded > 0 && stats.generated >= stats.expanded &&
        stats.ground_actions > 0 && stats.seconds >= 0);

  options.planner = SRP_PLANNER_ASTAR;
  CHECK(srp_plan(catalog, init, goal, NULL, &options, &astar) == SRP_OK);
  CHECK(srp_task_plan_action_count(astar, &n_astar) == SRP_OK && n_astar >= n_bfs);
  printf("A* plan:\n");
  CHECK(replay(astar, &w, 1));
  CHECK(tray_goal_holds(&w) && w.near[MUG] == BOWL);

  /* PDDL out. */
  snprintf(path, sizeof path, "%s/pddl", dir);
  CHECK(srp_task_plan_write_pddl(bfs, path) == SRP_OK);
  snprintf(path, sizeof path, "%s/pddl/domain.pddl", dir);
  CHECK(file_exists(path));
  snprintf(path, sizeof path, "%s/pddl/problem.pddl", dir);
  CHECK(file_exists(path));
  {
    size_t needed = 0;
    char *buf;
    CHECK(srp_task_plan_problem_pddl(bfs, NULL, 0, &needed) == SRP_E_BUFFER_TOO_SMALL && needed > 0);
    buf = (char *)malloc(needed);
    CHECK(srp_task_plan_problem_pddl(bfs, buf, needed, NULL) == SRP_OK);
    CHECK(strstr(buf, "(:goal") != NULL && strstr(buf, "(on bowl plate)") != NULL &&
          strstr(buf, "(in plate tray)") != NULL);
    free(buf);
  }

  /* The default near rule instead of the declaration: the mug must end near the plate. */
  options.graph = NULL;
  options.goal_near_pairs = NULL;
  options.num_goal_near_pairs = 0;
  CHECK(srp_plan(catalog, init, goal, NULL, &options, &plan) == SRP_OK);
  CHECK(replay(plan, &w, 0) && tray_goal_holds(&w) && w.near[MUG] == PLATE);
  srp_task_plan_destroy(plan);
  plan = NULL;

  /* The goal already holds: an empty plan. */
  CHECK(srp_plan(catalog, goal, goal, NULL, NULL, &plan) == SRP_OK);
  CHECK(srp_task_plan_action_count(plan, &n) == SRP_OK && n == 0);
  CHECK_FAILS(srp_task_plan_action(plan, 0, &a), SRP_E_INVALID_ARG, "index");
  srp_task_plan_destroy(plan);
  plan = NULL;

  /* Domains: the built-in one as a handle, and the same text loaded back from a file. */
  {
    srp_domain *d = NULL, *loaded = NULL;
    size_t needed = 0;
    char *text = NULL;
    FILE *f;
    CHECK(srp_domain_default(&d) == SRP_OK);
    CHECK(srp_domain_to_pddl(d, NULL, 0, &needed) == SRP_E_BUFFER_TOO_SMALL);
    text = (char *)malloc(needed);
    CHECK(srp_domain_to_pddl(d, text, needed, NULL) == SRP_OK && strstr(text, "(domain srp-tabletop)") != NULL);
    snprintf(path, sizeof path, "%s/user_domain.pddl", dir);
    f = fopen(path, "wb");
    CHECK(f != NULL);
    if (f) {
      fputs(text, f);
      fclose(f);
    }
    CHECK(srp_domain_load(path, &loaded) == SRP_OK);
    options.planner = SRP_PLANNER_BFS;
    CHECK(srp_plan(catalog, init, goal, loaded, &options, &plan) == SRP_OK);
    CHECK(srp_task_plan_action_count(plan, &n) == SRP_OK && n > 0);
    CHECK(replay(plan, &w, 0) && tray_goal_holds(&w));
    srp_task_plan_destroy(plan);
    plan = NULL;
    free(text);
    srp_domain_destroy(d);
    srp_domain_destroy(loaded);
  }
done:
  srp_task_plan_destroy(bfs);
  srp_task_plan_destroy(astar);
  srp_scene_destroy(goal);
  srp_scene_destroy(init);
}

/* Declared goals (JSON and relations) and the PDDL problem of a plan solved again through
 * srp_problem_parse / srp_plan_pddl. */
static void test_declared_goals(const srp_catalog *catalog) {
  srp_scene *init = initial_scene();
  srp_goal *parsed = NULL, *created = NULL;
  srp_task_plan *lazy = NULL, *bfs = NULL, *pddl = NULL;
  srp_problem *problem = NULL;
  srp_domain *domain = NULL;
  srp_plan_options options;
  srp_plan_stats stats;
  srp_goal_relation r;
  world w;
  int32_t n = 0, n_bfs = -1, n_pddl = -2;
  size_t needed = 0;
  char *text = NULL;
  const srp_goal_relation relations[4] = {
      {SRP_GOAL_IN, PLATE, TRAY}, {SRP_GOAL_ON, BOWL, PLATE}, {SRP_GOAL_IN, MUG, TRAY}, {SRP_GOAL_NEAR, MUG, BOWL}};
  CHECK(init != NULL);
  if (!init) return;
  CHECK(srp_goal_parse(catalog,
                       "[{\"in\": [\"plate\", \"tray\"]}, {\"on\": [\"bowl\", \"plate\"]}, {\"in\": [\"mug\", 1]},"
                       " {\"near\": [\"mug\", \"bowl\"]}]",
                       &parsed) == SRP_OK);
  CHECK(srp_goal_relation_count(parsed, &n) == SRP_OK && n == 4);
  CHECK(srp_goal_relation_at(parsed, 3, &r) == SRP_OK && r.kind == SRP_GOAL_NEAR && r.child_id == MUG &&
        r.parent_id == BOWL);
  srp_plan_options_init(&options);
  CHECK(options.max_state_bytes == (int64_t)1 << 30);
  options.planner = SRP_PLANNER_LAZY;
  CHECK(srp_plan_goal(catalog, init, parsed, NULL, &options, &lazy) == SRP_OK);
  CHECK(replay(lazy, &w, 0) && tray_goal_holds(&w) && w.near[MUG] == BOWL);
  CHECK(srp_goal_create(relations, 4, &created) == SRP_OK);
  options.planner = SRP_PLANNER_BFS;
  CHECK(srp_plan_goal(catalog, init, created, NULL, &options, &bfs) == SRP_OK);
  CHECK(replay(bfs, &w, 0) && tray_goal_holds(&w) && w.near[MUG] == BOWL);
  CHECK(srp_task_plan_action_count(bfs, &n_bfs) == SRP_OK && srp_task_plan_action_count(lazy, &n) == SRP_OK &&
        n_bfs <= n && n_bfs >= 6);
  stats.struct_size = sizeof stats;
  CHECK(srp_task_plan_stats(bfs, &stats) == SRP_OK && stats.plan_cost == n_bfs && stats.state_bytes > 0);

  /* The problem PDDL of that plan, solved as a PDDL problem: the same length. */
  CHECK(srp_task_plan_problem_pddl(bfs, NULL, 0, &needed) == SRP_E_BUFFER_TOO_SMALL);
  text = (char *)malloc(needed);
  CHECK(text && srp_task_plan_problem_pddl(bfs, text, needed, NULL) == SRP_OK);
  CHECK(srp_domain_default(&domain) == SRP_OK);
  CHECK(text && srp_problem_parse(domain, text, &problem) == SRP_OK);
  CHECK(srp_plan_pddl(domain, problem, &options, &pddl) == SRP_OK);
  CHECK(srp_task_plan_action_count(pddl, &n_pddl) == SRP_OK && n_pddl == n_bfs);
  free(text);
  srp_problem_destroy(problem);
  srp_domain_destroy(domain);
  srp_task_plan_destroy(pddl);
  srp_task_plan_destroy(bfs);
  srp_task_plan_destroy(lazy);
  srp_goal_destroy(created);
  srp_goal_destroy(parsed);
  srp_scene_destroy(init);
}

static void test_bad_input(const srp_catalog *catalog, const char *dir) {
  srp_scene *goal = goal_scene(), *init = initial_scene(), *scene = NULL;
  srp_scene_graph *g = (srp_scene_graph *)1;
  srp_task_plan *plan = (srp_task_plan *)1;
  srp_domain *d = (srp_domain *)1;
  srp_scene_graph_options graph;
  srp_plan_options options;
  srp_graph_node node;
  srp_graph_edge edge;
  int32_t count;
  const int32_t bad_pair[2] = {BOWL, 99};
  char path[4200];
  FILE *f;
  CHECK(goal != NULL && init != NULL);
  if (!goal || !init) goto done;

  /* NULL everywhere, and *out = NULL on failure. */
  CHECK_FAILS(srp_scene_graph_build(NULL, goal, NULL, &g), SRP_E_INVALID_ARG, "catalog");
  CHECK(g == NULL);
  CHECK_FAILS(srp_scene_graph_build(catalog, NULL, NULL, &g), SRP_E_INVALID_ARG, "scene");
  CHECK_FAILS(srp_scene_graph_build(catalog, goal, NULL, NULL), SRP_E_INVALID_ARG, "out");
  CHECK_FAILS(srp_scene_graph_node_count(NULL, &count), SRP_E_INVALID_ARG, "graph");
  CHECK_FAILS(srp_scene_graph_edge(NULL, 0, &edge), SRP_E_INVALID_ARG, "graph");
  CHECK_FAILS(srp_scene_graph_to_dot(NULL, NULL, 0, NULL), SRP_E_INVALID_ARG, "graph");
  CHECK_FAILS(srp_plan(NULL, init, goal, NULL, NULL, &plan), SRP_E_INVALID_ARG, "catalog");
  CHECK(plan == NULL);
  CHECK_FAILS(srp_plan(catalog, NULL, goal, NULL, NULL, &plan), SRP_E_INVALID_ARG, "initial");
  CHECK_FAILS(srp_plan(catalog, init, NULL, NULL, NULL, &plan), SRP_E_INVALID_ARG, "goal");
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, NULL, NULL), SRP_E_INVALID_ARG, "out");
  CHECK_FAILS(srp_task_plan_action_count(NULL, &count), SRP_E_INVALID_ARG, "plan");
  CHECK_FAILS(srp_task_plan_write_pddl(NULL, dir), SRP_E_INVALID_ARG, "plan");
  CHECK_FAILS(srp_domain_load(NULL, &d), SRP_E_INVALID_ARG, "path");
  CHECK(d == NULL);
  CHECK_FAILS(srp_domain_default(NULL), SRP_E_INVALID_ARG, "out");
  CHECK_FAILS(srp_domain_to_pddl(NULL, NULL, 0, NULL), SRP_E_INVALID_ARG, "domain");
  srp_scene_graph_destroy(NULL);
  srp_task_plan_destroy(NULL);
  srp_domain_destroy(NULL);
  srp_scene_graph_options_init(NULL);
  srp_plan_options_init(NULL);

  /* Wrong struct sizes and bad option values. */
  srp_scene_graph_options_init(&graph);
  graph.struct_size = 4;
  CHECK_FAILS(srp_scene_graph_build(catalog, goal, &graph, &g), SRP_E_INVALID_ARG, "options->struct_size");
  srp_scene_graph_options_init(&graph);
  graph.near_factor = NAN;
  CHECK_FAILS(srp_scene_graph_build(catalog, goal, &graph, &g), SRP_E_INVALID_ARG, "near_factor");
  srp_scene_graph_options_init(&graph);
  graph.near_enabled = 2;
  CHECK_FAILS(srp_scene_graph_build(catalog, goal, &graph, &g), SRP_E_INVALID_ARG, "near_enabled");
  srp_scene_graph_options_init(&graph);
  graph.num_near_pairs = 1;
  CHECK_FAILS(srp_scene_graph_build(catalog, goal, &graph, &g), SRP_E_INVALID_ARG, "near_pairs");
  srp_plan_options_init(&options);
  options.struct_size = sizeof options + 8;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "options->struct_size");
  srp_plan_options_init(&options);
  options.planner = 7;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "options->planner");
  srp_plan_options_init(&options);
  options.max_nodes = -1;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "max_nodes");
  srp_plan_options_init(&options);
  options.time_limit_s = NAN;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "time_limit_s");
  srp_plan_options_init(&options);
  srp_scene_graph_options_init(&graph);
  graph.lod = -1;
  options.graph = &graph;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "options->graph->lod");
  CHECK(srp_scene_graph_build(catalog, goal, NULL, &g) == SRP_OK);
  node.struct_size = 0;
  CHECK_FAILS(srp_scene_graph_node(g, 0, &node), SRP_E_INVALID_ARG, "out->struct_size");
  node.struct_size = sizeof node;
  CHECK_FAILS(srp_scene_graph_node(g, 99, &node), SRP_E_INVALID_ARG, "index 99");
  CHECK_FAILS(srp_scene_graph_edge(g, -1, &edge), SRP_E_INVALID_ARG, "index -1");
  srp_scene_graph_destroy(g);

  /* Goals the planner cannot meet: a goal object not in the initial scene, the node limit. */
  {
    srp_object_pose o[2];
    o[0] = on_table(TRAY, 0, 0, 0, YAW_0);
    o[1] = on_table(CUP, 0.0, 0.0, 0.005, YAW_0);
    scene = make_scene(o, 2);
    CHECK(scene != NULL);
    CHECK_FAILS(srp_plan(catalog, init, scene, NULL, NULL, &plan), SRP_E_NO_SOLUTION, "not in the initial scene");
    CHECK(plan == NULL);
    srp_scene_destroy(scene);
  }
  srp_plan_options_init(&options);
  options.planner = SRP_PLANNER_BFS;
  options.max_nodes = 3;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_NO_SOLUTION, "max_nodes");
  /* A declared goal pair over an object the catalog does not know. */
  srp_plan_options_init(&options);
  options.goal_near_pairs = bad_pair;
  options.num_goal_near_pairs = 1;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_NOT_FOUND, "99");

  /* Scenes the graph rejects: an unknown catalog id, duplicate ids. */
  {
    srp_object_pose o[2];
    o[0] = on_table(99, 0, 0, 0, YAW_0);
    scene = make_scene(o, 1);
    CHECK_FAILS(srp_scene_graph_build(catalog, scene, NULL, &g), SRP_E_NOT_FOUND, "99");
    CHECK_FAILS(srp_plan(catalog, scene, goal, NULL, NULL, &plan), SRP_E_NOT_FOUND, "99");
    srp_scene_destroy(scene);
    o[0] = on_table(MUG, 0, 0, 0, YAW_0);
    o[1] = on_table(MUG, 0.3, 0, 0, YAW_0);
    scene = make_scene(o, 2);
    CHECK_FAILS(srp_scene_graph_build(catalog, scene, NULL, &g), SRP_E_INVALID_ARG, "appears twice");
    srp_scene_destroy(scene);
  }

  /* A malformed domain: the message carries file:line:column. */
  snprintf(path, sizeof path, "%s/broken_domain.pddl", dir);
  f = fopen(path, "wb");
  CHECK(f != NULL);
  if (f) {
    fputs("(define (domain broken)\n"
          "  (:requirements :strips)\n"
          "  (:predicates (on ?x ?y) (clear ?x))\n"
          "  (:action stack :parameters (?x ?y)\n"
          "    :precondition (and (clear ?y) (onn ?x ?y))\n"
          "    :effect (on ?x ?y)))\n",
          f);
    fclose(f);
  }
  CHECK_FAILS(srp_domain_load(path, &d), SRP_E_FORMAT, "broken_domain.pddl:5:");
  CHECK(d == NULL);
  CHECK(strstr(srp_last_error(), "onn") != NULL);
  snprintf(path, sizeof path, "%s/unbalanced_domain.pddl", dir);
  f = fopen(path, "wb");
  if (f) {
    fputs("(define (domain unbalanced)\n  (:predicates (on ?x ?y)\n", f);
    fclose(f);
  }
  CHECK_FAILS(srp_domain_load(path, &d), SRP_E_FORMAT, "unbalanced_domain.pddl:");
  snprintf(path, sizeof path, "%s/no_such_domain.pddl", dir);
  CHECK_FAILS(srp_domain_load(path, &d), SRP_E_NOT_FOUND, "no_such_domain.pddl");
done:
  srp_scene_destroy(goal);
  srp_scene_destroy(init);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  srp_catalog *catalog = NULL;
  char cmd[4200], path[4200];
  snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
  if (system(cmd) != 0) return 2;
  snprintf(path, sizeof path, "%s/tableware", dir);
  CHECK(srp_tableware_write(path, &catalog) == SRP_OK);
  if (catalog) {
    test_graphs(catalog);
    test_plans(catalog, dir);
    test_declared_goals(catalog);
    test_bad_input(catalog, dir);
  }
  srp_catalog_destroy(catalog);
  printf("c_plan_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
