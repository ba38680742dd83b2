/*
 * libsrp — scene graphs, PDDL, robots, task planning and the motion of plans.
 *
 * Part of the public C ABI: include <srp/srp.h>, which includes this sub-header (inside its
 * extern "C" block) after the core declarations and the sub-headers before it; the conventions
 * are at the top of srp.h.
 */
#ifndef SRP_SRP_PLAN_H
#define SRP_SRP_PLAN_H

#ifndef SRP_SRP_H
#error "include <srp/srp.h>: it includes this sub-header, in order"
#endif

/* ---------------------------------------------------------------------------------------------
 * Scene graphs (the paper's "Scene Graph Structure"): the table as root, one node per scene object,
 * one virtual node per "near" pair; edges on(a, b), in(a, b), has(parent, v), in(v, child).
 * Support comes from the gravity axis and the table plane (camera_from_table, or estimated from the
 * objects when the scene has none), mesh footprints and FCL contact distances. Near rule: a parent's
 * catalog proximity region decides when it has one (use_regions), else centroid distance on the
 * table < near_factor * (r1 + r2) (footprint radii); declared pairs are always near. A graph is
 * immutable after build: it may be read from many threads at once.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_scene_graph srp_scene_graph;

typedef int32_t srp_node_kind;
#define SRP_NODE_TABLE 0   /* node 0, the root */
#define SRP_NODE_OBJECT 1  /* a scene object */
#define SRP_NODE_VIRTUAL 2 /* a proximity region attached to a parent object */

typedef int32_t srp_relation;
#define SRP_REL_NONE 0      /* plans: an action of a user domain the library cannot classify */
#define SRP_REL_ON 1        /* on(from, to): to is convex (plate, box) or the table */
#define SRP_REL_IN 2        /* in(from, to): to is concave (tray, bowl) */
#define SRP_REL_HAS 3       /* has(parent object, virtual region) */
#define SRP_REL_IN_REGION 4 /* in(virtual region, child object): the child lies near the parent */
#define SRP_REL_NEAR 5      /* plans: the object now lies in a region of near_parent */
#define SRP_REL_HOLDING 6   /* plans: a pick; the gripper holds the object */

typedef struct srp_scene_graph_options {
  uint32_t struct_size;
  double contact_tolerance;  /* metres between child and supporter meshes still "touching"; 0.01 */
  double table_tolerance;    /* metres above the table plane still "resting on it"; 0.003 */
  double axis_tolerance;     /* radians between an object axis and gravity still "aligned"; 10 deg */
  double footprint_band;     /* metres: vertices this close to the bottom/top form the footprints; 0.01 */
  int32_t lod;               /* catalog mesh level for footprints and contacts; 1 */
  int32_t near_enabled;      /* 0 or 1: apply the geometric near rule; 1 */
  int32_t near_use_regions;  /* 0 or 1: a parent's catalog proximity region decides; 1 */
  double near_factor;        /* distance rule factor f in d < f (r1 + r2); 1.2 */
  /* Pairs that are always near: near_pairs[2k] = parent object id, near_pairs[2k + 1] = child id.
   * May be NULL when num_near_pairs is 0. Borrowed for the call. */
  const int32_t *near_pairs;
  int32_t num_near_pairs;
} srp_scene_graph_options;

SRP_API void srp_scene_graph_options_init(srp_scene_graph_options *options);

/* Builds the scene graph of `scene`. options may be NULL. Returns SRP_E_INVALID_ARG (NULL, bad
 * options, duplicate object ids, a non-finite pose), SRP_E_NOT_FOUND (an object id not in the
 * catalog). */
SRP_API srp_status srp_scene_graph_build(const srp_catalog *catalog, const srp_scene *scene,
                                         const srp_scene_graph_options *options, srp_scene_graph **out);
SRP_API void srp_scene_graph_destroy(srp_scene_graph *graph);

/* One node. Set struct_size = sizeof(srp_graph_node) before the call. name stays valid until the
 * graph is destroyed. */
typedef struct srp_graph_node {
  uint32_t struct_size;
  srp_node_kind kind;
  int32_t scene_index;   /* objects: index in the scene; -1 otherwise */
  int32_t object_id;     /* objects: catalog id; virtual nodes: the parent's id; 0 for the table */
  const char *name;      /* catalog name, "table", or "v_<parent>_<child>" */
  int32_t parent, child; /* virtual nodes: node indices of the parent and the child; -1 otherwise */
  int32_t clear;         /* objects: 1 when nothing is on or in it */
  int32_t supported;     /* objects: 0 when nothing supports it (planning treats it as on the table) */
  double centroid[3];    /* objects: centre of the transformed mesh's box, table frame, metres */
} srp_graph_node;

/* One edge: relation(from, to), node indices. */
typedef struct srp_graph_edge {
  srp_relation relation; /* SRP_REL_ON, SRP_REL_IN, SRP_REL_HAS or SRP_REL_IN_REGION */
  int32_t from, to;
  double contact_distance; /* on/in above an object: FCL distance, metres; 0 otherwise */
} srp_graph_edge;

SRP_API srp_status srp_scene_graph_node_count(const srp_scene_graph *graph, int32_t *out_count);
/* index in [0, node count); node 0 is the table. */
SRP_API srp_status srp_scene_graph_node(const srp_scene_graph *graph, int32_t index, srp_graph_node *out);
SRP_API srp_status srp_scene_graph_edge_count(const srp_scene_graph *graph, int32_t *out_count);
SRP_API srp_status srp_scene_graph_edge(const srp_scene_graph *graph, int32_t index, srp_graph_edge *out);
/* The graph as JSON (nodes, edges, relation strings such as "on(mug,plate)", notes) or Graphviz DOT
 * (render with `dot -Tsvg`), with the (buf, capacity, needed) convention of srp_scene_to_json. */
SRP_API srp_status srp_scene_graph_to_json(const srp_scene_graph *graph, char *buf, size_t capacity,
                                           size_t *needed);
SRP_API srp_status srp_scene_graph_to_dot(const srp_scene_graph *graph, char *buf, size_t capacity,
                                          size_t *needed);

/* ---------------------------------------------------------------------------------------------
 * PDDL domains (STRIPS + typing). The built-in pick-and-place domain is over ontable, on, in,
 * clear, holding, handempty, has (srp_domain_to_pddl of srp_domain_default shows it). A domain is
 * immutable: it may be used from many threads at once.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_domain srp_domain;

/* Reads a user domain. Returns SRP_E_INVALID_ARG, SRP_E_NOT_FOUND, SRP_E_IO, SRP_E_FORMAT (syntax
 * errors, ADL, unknown predicates; the message is "path:line:column: what"). */
SRP_API srp_status srp_domain_load(const char *path, srp_domain **out);
/* The built-in domain. */
SRP_API srp_status srp_domain_default(srp_domain **out);
SRP_API void srp_domain_destroy(srp_domain *domain);
/* The domain as PDDL text (buf, capacity, needed convention). */
SRP_API srp_status srp_domain_to_pddl(const srp_domain *domain, char *buf, size_t capacity, size_t *needed);

/* ---------------------------------------------------------------------------------------------
 * Robots (srp_robot): a URDF plus a companion JSON config naming the arm's joint chain, the
 * end-effector link and tool centre point (TCP: z = approach, x = across the fingers, the origin
 * between the finger pads, as the catalog's grasps), the gripper's opening range, the head camera
 * and where the robot stands at the table. data/robots/fetch_like.robot.json is a Fetch-like 7-DoF
 * arm on a prismatic torso. Arm configurations are arrays of `dof` doubles (radians, metres for
 * prismatic joints) in chain order. A robot is immutable: it may be used from many threads at once.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_robot srp_robot;

/* Loads the config (and the URDF it names, relative to the config's folder). Returns SRP_E_IO,
 * SRP_E_FORMAT (malformed JSON/URDF, a broken chain, inverted joint limits, a home outside the
 * limits; the message names the file and field), SRP_E_NOT_FOUND (a named joint or link). */
SRP_API srp_status srp_robot_load(const char *config_path, srp_robot **out);
SRP_API void srp_robot_destroy(srp_robot *robot);

typedef struct srp_robot_info {
  uint32_t struct_size;
  const char *name;          /* valid until the robot is destroyed */
  int32_t dof;               /* arm joints */
  double min_opening, max_opening; /* gripper, metres between the pads */
  srp_pose table_from_base;  /* where the config places the robot's root link in the table frame */
  int32_t has_camera;        /* 1 when the config names a head camera */
} srp_robot_info;
SRP_API srp_status srp_robot_get_info(const srp_robot *robot, srp_robot_info *out);

typedef int32_t srp_joint_type;
#define SRP_JOINT_REVOLUTE 0
#define SRP_JOINT_CONTINUOUS 1 /* planned within [-pi, pi] */
#define SRP_JOINT_PRISMATIC 2

typedef struct srp_joint_info {
  uint32_t struct_size;
  const char *name;          /* valid until the robot is destroyed */
  srp_joint_type type;
  double lower, upper;       /* radians or metres */
  double max_velocity;       /* rad/s or m/s (the URDF's) */
  double max_acceleration;   /* rad/s^2 or m/s^2 (the config's) */
  double home;
} srp_joint_info;
/* Arm joint `index` in [0, dof). */
SRP_API srp_status srp_robot_joint(const srp_robot *robot, int32_t index, srp_joint_info *out);

/* Forward kinematics: the TCP pose in the robot's base frame for q[0..num_joints), num_joints == dof.
 * SRP_E_INVALID_ARG for a wrong count, a non-finite value or one outside the joint limits. */
SRP_API srp_status srp_robot_fk(const srp_robot *robot, const double *q, int32_t num_joints, srp_pose *out_base_from_tcp);
/* Inverse kinematics (damped least squares from `seed`, then home, then seeded random restarts;
 * 1 mm / 0.3 degree tolerance; joint limits respected; no collision checks). seed may be NULL
 * (home). out_q gets num_joints values. SRP_E_NO_SOLUTION when the pose is out of reach. */
SRP_API srp_status srp_robot_ik(const srp_robot *robot, const srp_pose *base_from_tcp, const double *seed,
                                int32_t num_joints, double *out_q);
/* The head camera's optical frame (z forward, x right, y down) in the base frame, with the arm at q
 * (may be NULL: home; the camera does not depend on the arm for robots whose head is not on it).
 * SRP_E_NOT_FOUND when the config names no camera. */
SRP_API srp_status srp_robot_camera_pose(const srp_robot *robot, const double *q, int32_t num_joints,
                                         srp_pose *out_base_from_camera);

/* ---------------------------------------------------------------------------------------------
 * Task planning (srp_plan): initial and goal scenes -> scene graphs -> PDDL problem -> search ->
 * grounded pick/place actions. Goal semantics (the paper): every goal object keeps its support
 * relation (on, in, on the table) and every goal near pair must hold; exact poses need not; objects
 * absent from the goal are free to stay or move. A plan is immutable: it may be read from many
 * threads at once.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_task_plan srp_task_plan;

typedef int32_t srp_planner;
#define SRP_PLANNER_BFS 0   /* breadth-first (the paper's): shortest plans, slow beyond ~8 objects */
#define SRP_PLANNER_ASTAR 1 /* A* with h_FF: short plans, fast */
#define SRP_PLANNER_GBFS 2  /* greedy best-first with h_FF: fastest, longer plans */

typedef struct srp_plan_options {
  uint32_t struct_size;
  srp_planner planner;    /* default SRP_PLANNER_ASTAR */
  int64_t max_nodes;      /* states stored before giving up; 0 = no limit; 500000 */
  double time_limit_s;    /* seconds; <= 0 = no limit; 30 */
  int32_t table_goals;    /* 0 or 1: a goal object on the table must end on the table; 1 */
  /* Scene graph options for both scenes (its near_pairs too); NULL = defaults. Borrowed. */
  const srp_scene_graph_options *graph;
  /* The user's declaration of what is near in the goal: goal_near_pairs[2k] = parent object id,
   * [2k + 1] = child id, applied to the goal scene only and winning over a geometric near parent
   * (a child lies near one parent). Both objects must be in the goal scene, neither on or in the
   * other. May be NULL when num_goal_near_pairs is 0. */
  const int32_t *goal_near_pairs;
  int32_t num_goal_near_pairs;
  /* Motion: with a robot, every action also gets its grasp or place pose and joint trajectories
   * (srp_task_plan_motion); a place with no feasible motion becomes a constraint the task planner
   * keeps (that object not into that container as full as it was, not on that supporter) and a
   * pick with none makes it try another order, at most max_replans times, before
   * SRP_E_NO_SOLUTION with the reasons. Both scenes need a table frame.
   * NULL = a task plan only. Borrowed for the call. */
  const srp_robot *robot;
  int32_t use_table_from_base; /* 1: the robot stands at table_from_base; 0: where its config says */
  srp_pose table_from_base;
  double table_size_x, table_size_y; /* the table slab (centred on the table origin), metres; 1.2 x 0.8 */
  double velocity_scale;       /* fraction of the joint velocity limits, (0, 1]; 1 */
  double motion_time_limit_s;  /* per transit (RRTConnect), > 0; 10 (a safety net: 4000 iterations
                                  decide, so the same seed gives the same motion on any machine) */
  uint64_t motion_seed;        /* same seed -> same trajectories; 1 */
  int32_t max_replans;         /* >= 0; 8 */
  /* ---- appended: limits ---- */
  /* Bytes of the search's state store and open lists; the search stops before it holds more and
   * returns SRP_E_NO_SOLUTION naming max_state_bytes. 0 = no limit; 1 GiB. (time_limit_s bounds
   * the whole call: scene graphs, grounding and search.) */
  int64_t max_state_bytes;
} srp_plan_options;

SRP_API void srp_plan_options_init(srp_plan_options *options);

/* Plans the rearrangement from `initial` to the relations of `goal`. domain NULL = the built-in
 * domain (a user domain must use its predicates and action names). options may be NULL.
 * Returns SRP_E_INVALID_ARG (NULL, bad options, unknown planner, invalid scenes),
 * SRP_E_NOT_FOUND (an object id not in the catalog), SRP_E_NO_SOLUTION with the reason (a goal
 * object not in the initial scene, a cyclic stack, a supporter of the wrong kind, no plan exists,
 * max_nodes reached), SRP_E_TIMEOUT (time_limit_s ran out), SRP_E_FORMAT (a user domain lacking
 * the predicates the problem uses). An already satisfied goal gives a plan of 0 actions. */
SRP_API srp_status srp_plan(const srp_catalog *catalog, const srp_scene *initial, const srp_scene *goal,
                            const srp_domain *domain, const srp_plan_options *options, srp_task_plan **out);
SRP_API void srp_task_plan_destroy(srp_task_plan *plan);

/* One grounded action. Set struct_size = sizeof(srp_plan_action) before the call. Strings stay
 * valid until the plan is destroyed. Object indices are into the initial scene. */
typedef struct srp_plan_action {
  uint32_t struct_size;
  const char *name;         /* schema name, e.g. "place-on" */
  const char *text;         /* grounded, e.g. "(place-on mug plate)" */
  int32_t num_args;         /* see srp_task_plan_action_arg */
  srp_relation relation;    /* what it makes true of the object: SRP_REL_ON, SRP_REL_IN, SRP_REL_HOLDING,
                               or SRP_REL_NONE (unclassified user action) */
  int32_t object_id;        /* the object moved (catalog id); -1 if none */
  int32_t object_index;     /* -1 if none */
  int32_t target_is_table;  /* 1: SRP_REL_ON the table (target_id / target_index are -1) */
  int32_t target_id;        /* supporter or container for SRP_REL_ON / SRP_REL_IN; -1 otherwise */
  int32_t target_index;
  int32_t near_parent_id;   /* the object now lies near this parent (SRP_REL_NEAR); -1 if not */
  int32_t near_parent_index;
  int32_t establishes_goal; /* 1 if the action adds one of the goal's atoms */
  const char *establishes;  /* the goal atoms it adds, else its first add effect: "(on mug plate)" */
} srp_plan_action;

SRP_API srp_status srp_task_plan_action_count(const srp_task_plan *plan, int32_t *out_count);
SRP_API srp_status srp_task_plan_action(const srp_task_plan *plan, int32_t index, srp_plan_action *out);
/* Argument arg_index of action `index`: its PDDL object name (valid until the plan is destroyed)
 * and catalog id (-1 for regions and counter levels). Either output may be NULL. */
SRP_API srp_status srp_task_plan_action_arg(const srp_task_plan *plan, int32_t index, int32_t arg_index,
                                            const char **out_name, int32_t *out_object_id);

/* Search statistics. Set struct_size = sizeof(srp_plan_stats) before the call. */
typedef struct srp_plan_stats {
  uint32_t struct_size;
  int64_t expanded, generated;          /* states */
  double seconds;                       /* search time */
  int64_t ground_actions, ground_facts; /* size of the grounded task */
  /* ---- appended ---- */
  int64_t plan_cost;                    /* sum of action costs (:action-costs), else the plan length */
  int64_t state_bytes;                  /* the state store and open lists at the end of the search */
} srp_plan_stats;

SRP_API srp_status srp_task_plan_stats(const srp_task_plan *plan, srp_plan_stats *out);
/* The PDDL problem that was solved (buf, capacity, needed convention); with the domain's PDDL
 * (srp_domain_to_pddl) it is readable by pyperplan and Fast Downward. */
SRP_API srp_status srp_task_plan_problem_pddl(const srp_task_plan *plan, char *buf, size_t capacity,
                                              size_t *needed);
/* Writes domain.pddl and problem.pddl into `directory` (created if missing). SRP_E_IO. */
SRP_API srp_status srp_task_plan_write_pddl(const srp_task_plan *plan, const char *directory);

/* ---- Motion of a plan made with a robot (srp_plan_options.robot) ------------------------------
 * Each action has segments: a pick = transit (to the pre-grasp), approach (gripper closes after
 * it), lift; a place = transit (carrying), descend (gripper opens after it), retreat. A last
 * return-home transit is action index -1. Trajectories are rest to rest, in the robot's arm joints
 * (srp_robot_joint order), time-parameterised under its velocity and acceleration limits. */
typedef int32_t srp_segment_kind;
#define SRP_SEGMENT_TRANSIT 0
#define SRP_SEGMENT_APPROACH 1
#define SRP_SEGMENT_LIFT 2
#define SRP_SEGMENT_DESCEND 3
#define SRP_SEGMENT_RETREAT 4
#define SRP_SEGMENT_HOME 5

typedef int32_t srp_gripper_command;
#define SRP_GRIPPER_KEEP 0
#define SRP_GRIPPER_CLOSE 1 /* grasp: close on the object */
#define SRP_GRIPPER_OPEN 2  /* release: open fully */

typedef struct srp_action_motion {
  uint32_t struct_size;
  int32_t pick;                /* 1 pick, 0 place */
  int32_t object_index;        /* in the initial scene */
  srp_pose object_from_tcp;    /* the grasp (for places: the grasp the object is held by) */
  int32_t grasp_index;         /* index into the catalog object's grasps, -1 when generated */
  srp_pose table_from_object;  /* picks: where the object was; places: its resting pose */
  int32_t num_segments;
  double duration_s;           /* sum of the segments' durations */
  double planning_s;
} srp_action_motion;

typedef struct srp_motion_segment {
  uint32_t struct_size;
  srp_segment_kind kind;
  srp_gripper_command gripper_after;
  int32_t num_points;
  int32_t dof;
  double duration_s;
  int32_t smoothed;            /* transits: 1 when the CHOLMOD-smoothed path was kept */
} srp_motion_segment;

/* SRP_E_NOT_FOUND when the plan was made without a robot. */
SRP_API srp_status srp_task_plan_motion(const srp_task_plan *plan, int32_t action, srp_action_motion *out);
/* action in [0, count) or -1 (return home; SRP_E_NOT_FOUND if none); segment in [0, num_segments). */
SRP_API srp_status srp_task_plan_segment(const srp_task_plan *plan, int32_t action, int32_t segment,
                                         srp_motion_segment *out);
/* Copies the segment's trajectory: times[num_points] (s), positions and velocities
 * [num_points * dof] row-major. Any output may be NULL; capacity_points < num_points is
 * SRP_E_BUFFER_TOO_SMALL. */
SRP_API srp_status srp_task_plan_segment_points(const srp_task_plan *plan, int32_t action, int32_t segment,
                                                double *times, double *positions, double *velocities,
                                                int32_t capacity_points);
/* How many task-level replans the motion needed. */
SRP_API srp_status srp_task_plan_replans(const srp_task_plan *plan, int32_t *out);

/* ---------------------------------------------------------------------------------------------
 * Declared goals and PDDL problems (appended block).
 * ------------------------------------------------------------------------------------------- */
#define SRP_PLANNER_LAZY 3 /* lazy greedy best-first with h_FF and preferred operators, then cheaper-plan
                              passes within a fixed evaluation budget (LAMA-style): for 20+ objects */

/* A goal as relations instead of a goal scene (the objects must be in the initial scene). */
typedef int32_t srp_goal_kind;
#define SRP_GOAL_ON 0       /* child on parent, a convex supporter (catalog support "on") */
#define SRP_GOAL_IN 1       /* child in parent, a container (catalog support "in") */
#define SRP_GOAL_ON_TABLE 2 /* child on the table; parent_id is ignored */
#define SRP_GOAL_NEAR 3     /* child lies in parent's proximity region (beside it, on the table or a support) */

typedef struct srp_goal_relation {
  srp_goal_kind kind;
  int32_t child_id;  /* catalog ids */
  int32_t parent_id;
} srp_goal_relation;

/* A declared goal: a conjunction of relations (possibly none: an empty goal plans 0 actions). A goal
 * is immutable after creation: it may be used from many threads at once. */
typedef struct srp_goal srp_goal;

/* From relations[0..num_relations) (relations may be NULL when num_relations is 0). Returns
 * SRP_E_INVALID_ARG (NULL out, a negative count, an unknown kind). Ids are checked by the planner. */
SRP_API srp_status srp_goal_create(const srp_goal_relation *relations, int32_t num_relations, srp_goal **out);
/* Parses `text` (NUL-terminated): JSON when it starts with '[' or '{' — [{"on": ["mug", "plate"]},
 * {"in": ["cup", "tray"]}, {"near": ["can", "plate"]}, {"on_table": "bowl"}] or {"goal": [...]}
 * ("near": [child, parent]) — else PDDL, "(:goal (and (on mug plate) (ontable bowl)))" with on, in,
 * near, ontable. Objects are catalog names (exact, case-insensitive or PDDL-safe "mug-2") or ids.
 * Returns SRP_E_INVALID_ARG (NULL), SRP_E_FORMAT (the JSON path or line:column), SRP_E_NOT_FOUND
 * (an object name or id not in the catalog). */
SRP_API srp_status srp_goal_parse(const srp_catalog *catalog, const char *text, srp_goal **out);
SRP_API void srp_goal_destroy(srp_goal *goal);
SRP_API srp_status srp_goal_relation_count(const srp_goal *goal, int32_t *out_count);
SRP_API srp_status srp_goal_relation_at(const srp_goal *goal, int32_t index, srp_goal_relation *out);

/* Plans from `initial` until every relation of `goal` holds (the other objects are free), as srp_plan
 * (domain NULL = built-in; options may be NULL; options->robot must be NULL: task plans only).
 * Returns SRP_E_INVALID_ARG, SRP_E_NOT_FOUND (an id not in the catalog), SRP_E_NO_SOLUTION naming
 * the relations when they contradict each other (an object in two places, near two parents, near what
 * it rests on, two objects on one convex supporter, a support cycle, an object not in the initial
 * scene) or no plan exists within the limits, SRP_E_TIMEOUT. */
SRP_API srp_status srp_plan_goal(const srp_catalog *catalog, const srp_scene *initial, const srp_goal *goal,
                                 const srp_domain *domain, const srp_plan_options *options, srp_task_plan **out);

/* A PDDL problem read against a domain (STRIPS, typing, negative preconditions, equality, either,
 * constants, action costs). Immutable: it may be used from many threads at once. It keeps its own copy
 * of what it needs from the domain. */
typedef struct srp_problem srp_problem;

/* Reads the problem file at `path` / the NUL-terminated `text`. Returns SRP_E_INVALID_ARG (NULL),
 * SRP_E_NOT_FOUND, SRP_E_IO (files), SRP_E_FORMAT ("path:line:column: what": syntax, a problem for
 * another domain, unknown objects, types or predicates). */
SRP_API srp_status srp_problem_load(const srp_domain *domain, const char *path, srp_problem **out);
SRP_API srp_status srp_problem_parse(const srp_domain *domain, const char *text, srp_problem **out);
SRP_API void srp_problem_destroy(srp_problem *problem);

/* Solves `problem` in `domain` (the one it was read against): the srp_task_plan's actions carry
 * names, texts and arguments (catalog ids -1, relations SRP_REL_NONE unless the domain is the
 * built-in one). options may be NULL; planner, max_nodes, time_limit_s and max_state_bytes apply
 * (with :action-costs, SRP_PLANNER_ASTAR minimises the total cost; BFS the number of actions).
 * Returns SRP_E_INVALID_ARG (NULL, options->robot set, a domain other than the problem's),
 * SRP_E_NO_SOLUTION, SRP_E_TIMEOUT. */
SRP_API srp_status srp_plan_pddl(const srp_domain *domain, const srp_problem *problem,
                                 const srp_plan_options *options, srp_task_plan **out);

#endif /* SRP_SRP_PLAN_H */
