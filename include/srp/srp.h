/*
 * libsrp — Semantic Robot Programming with DIGEST perception.
 *
 * The whole public C ABI. C99-clean (compiles with -std=c99 -Wall -Wextra -pedantic -Werror) and
 * usable from C++.
 *
 * Conventions (see README "C ABI"):
 *  - Every fallible call returns srp_status: SRP_OK (0) or a negative family code. On failure
 *    srp_last_error() holds a thread-local message naming the argument and what was wrong.
 *  - Handles are opaque; srp_X_destroy(NULL) is a no-op. On failure *out is set to NULL.
 *  - Inputs are borrowed for the duration of the call only. Pointers returned by getters stay valid
 *    until the handle they came from is destroyed.
 *  - Options structs start with uint32_t struct_size; fill them with srp_X_options_init(). A NULL
 *    options pointer means "all defaults". The library reads min(struct_size, sizeof) bytes.
 *  - Units: metres and radians. Poses are srp_pose: position p[3] (metres) and a unit quaternion
 *    q[4] in (w, x, y, z) order. A pose "a_from_b" maps coordinates in frame b to frame a.
 *  - Camera frame: OpenCV convention (x right, y down, z forward along the optical axis); pixel
 *    (u, v) with integer coordinates at pixel centres; u = fx * x / z + cx.
 *  - Thread safety: a srp_catalog is immutable after load and may be used from many threads at
 *    once. Functions without a handle are thread-safe.
 */
#ifndef SRP_SRP_H
#define SRP_SRP_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(SRP_BUILDING_LIBRARY)
#define SRP_API __attribute__((visibility("default")))
#else
#define SRP_API
#endif

/* ---------------------------------------------------------------------------------------------
 * Versions
 * ------------------------------------------------------------------------------------------- */
#define SRP_VERSION_MAJOR 0
#define SRP_VERSION_MINOR 1
#define SRP_VERSION_PATCH 0
/* Compile-time version as one number: major * 10000 + minor * 100 + patch. */
#define SRP_VERSION_NUMBER (SRP_VERSION_MAJOR * 10000 + SRP_VERSION_MINOR * 100 + SRP_VERSION_PATCH)

/* Runtime version as major * 10000 + minor * 100 + patch. Thread-safe. */
SRP_API uint32_t srp_version(void);
/* Runtime version as "MAJOR.MINOR.PATCH"; a static string, never NULL. Thread-safe. */
SRP_API const char *srp_version_string(void);

/* ---------------------------------------------------------------------------------------------
 * Status codes and errors
 * ------------------------------------------------------------------------------------------- */
typedef int32_t srp_status;
#define SRP_OK 0
#define SRP_E_INVALID_ARG (-1)      /* an argument is NULL, out of range, NaN, inconsistent */
#define SRP_E_NOT_FOUND (-2)        /* a file, object id or name does not exist */
#define SRP_E_IO (-3)               /* a file could not be read or written */
#define SRP_E_FORMAT (-4)           /* a file or string is malformed (JSON, PLY, PNG, BOP, PDDL) */
#define SRP_E_BUFFER_TOO_SMALL (-5) /* a caller buffer is too small; `needed` says how big */
#define SRP_E_NO_SOLUTION (-6)      /* a planner proved there is no plan within its limits */
#define SRP_E_TIMEOUT (-7)          /* a time budget ran out */
#define SRP_E_CANCELLED (-8)        /* a progress callback or srp_X_cancel() stopped the call */
#define SRP_E_BACKEND (-9)          /* a backend (OSMesa, assimp, OpenCV) failed */
#define SRP_E_INTERNAL (-10)        /* a bug or out of memory; the message says more */

/* Name of a status ("SRP_E_IO: input/output error"); a static string, never NULL. Thread-safe. */
SRP_API const char *srp_status_str(srp_status status);
/* Message of the last failure on the calling thread; "" if none. Never NULL. Valid until the next
 * libsrp call on this thread. */
SRP_API const char *srp_last_error(void);
/* Clears the calling thread's last error. */
SRP_API void srp_clear_error(void);

/* ---------------------------------------------------------------------------------------------
 * Logging. The library never prints; it calls the log callback if one is set.
 * ------------------------------------------------------------------------------------------- */
typedef int32_t srp_log_level;
#define SRP_LOG_DEBUG 0
#define SRP_LOG_INFO 1
#define SRP_LOG_WARN 2
#define SRP_LOG_ERROR 3
#define SRP_LOG_OFF 4

/* level: one of SRP_LOG_*; message: NUL-terminated, valid during the call only. May be called from
 * any thread the library uses, concurrently: the callback must be thread-safe. */
typedef void (*srp_log_fn)(srp_log_level level, const char *message, void *user);
/* Sets (fn != NULL) or clears (fn == NULL) the process-wide log callback; messages below min_level
 * are dropped. Returns SRP_E_INVALID_ARG for an unknown level. Thread-safe. */
SRP_API srp_status srp_set_log_callback(srp_log_fn fn, void *user, srp_log_level min_level);

/* ---------------------------------------------------------------------------------------------
 * Geometry and images (borrowed views)
 * ------------------------------------------------------------------------------------------- */
/* A rigid transform: p in metres, q a unit quaternion (w, x, y, z). Inputs are renormalised; a
 * quaternion of norm < 1e-6 or any NaN/inf is SRP_E_INVALID_ARG. */
typedef struct srp_pose {
  double p[3];
  double q[4];
} srp_pose;

/* Pinhole intrinsics of an image of width x height pixels (OpenCV convention, see top). */
typedef struct srp_intrinsics {
  double fx, fy, cx, cy;
  int32_t width, height;
} srp_intrinsics;

typedef int32_t srp_depth_format;
#define SRP_DEPTH_U16 0 /* uint16 per pixel; metres = value * depth_scale; 0 = no reading */
#define SRP_DEPTH_F32 1 /* float per pixel, metres; 0, NaN or inf = no reading */

/* A depth image view. stride_bytes >= width * bytes per pixel. */
typedef struct srp_depth_view {
  const void *data;
  int32_t width, height;
  int32_t stride_bytes;
  srp_depth_format format;
  double depth_scale; /* metres per unit for SRP_DEPTH_U16 (0.001 for millimetres); ignored for F32 */
} srp_depth_view;

typedef int32_t srp_pixel_format;
#define SRP_PIXEL_RGB8 0 /* 3 bytes per pixel, R, G, B */
#define SRP_PIXEL_BGR8 1 /* 3 bytes per pixel, B, G, R (OpenCV's order) */

/* A colour image view; data == NULL means "no colour image". */
typedef struct srp_image_view {
  const uint8_t *data;
  int32_t width, height;
  int32_t stride_bytes;
  srp_pixel_format format;
} srp_image_view;

/* One RGB-D frame: intrinsics, depth, optional colour of the same size, and optionally the pose of
 * the table in the camera frame (camera_from_table: the table's z axis is up, against gravity, and
 * its origin lies on the table's top surface). Fill with srp_frame_init(). */
typedef struct srp_frame {
  uint32_t struct_size;
  srp_intrinsics intrinsics;
  srp_depth_view depth;
  srp_image_view color;
  int32_t has_camera_from_table; /* 0 or 1 */
  srp_pose camera_from_table;
} srp_frame;

/* Sets struct_size, zeroes the views, identity pose, has_camera_from_table = 0. NULL is ignored. */
SRP_API void srp_frame_init(srp_frame *frame);
/* Checks a frame: sizes > 0 and <= 16384, strides, formats, finite intrinsics with fx, fy > 0,
 * colour of the same size as depth. SRP_OK or SRP_E_INVALID_ARG naming the field. */
SRP_API srp_status srp_frame_validate(const srp_frame *frame);

/* ---------------------------------------------------------------------------------------------
 * Object catalog: the known objects (meshes + metadata). Immutable after load; thread-safe to read.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_catalog srp_catalog;

typedef int32_t srp_symmetry;
#define SRP_SYMMETRY_NONE 0
#define SRP_SYMMETRY_DISCRETE 1   /* a finite set of object-frame transforms leaves it unchanged */
#define SRP_SYMMETRY_CONTINUOUS 2 /* any rotation about symmetry_axis through symmetry_axis_point */

typedef int32_t srp_support;
#define SRP_SUPPORT_NONE 0 /* nothing is placed on or in it */
#define SRP_SUPPORT_ON 1   /* convex top: objects stand `on` it (plate, box) */
#define SRP_SUPPORT_IN 2   /* concave: objects go `in` it (tray, bowl) */

typedef struct srp_catalog_options {
  uint32_t struct_size;
  /* Level-of-detail targets: triangle counts of the simplified meshes made at load, coarsest last.
   * 0 entries are skipped. Defaults: 1000, 300. */
  int32_t lod_triangles[4];
} srp_catalog_options;

SRP_API void srp_catalog_options_init(srp_catalog_options *options);

/* Loads a catalog from `path`: a catalog JSON file (format in README "Catalog JSON") or a BOP
 * models folder holding models_info.json and obj_XXXXXX.ply (millimetres, converted to metres).
 * options may be NULL. Returns SRP_E_INVALID_ARG, SRP_E_NOT_FOUND, SRP_E_IO, SRP_E_FORMAT (the
 * message names the file and field), SRP_E_BACKEND (assimp). */
SRP_API srp_status srp_catalog_load(const char *path, const srp_catalog_options *options,
                                    srp_catalog **out);
SRP_API void srp_catalog_destroy(srp_catalog *catalog);

/* Writes the built-in procedural tableware set (tray, plate, bowl, mug, cup, can, box) as PLY meshes
 * plus catalog.json into `directory` (created if missing). If out is not NULL the written catalog is
 * also loaded into *out. */
SRP_API srp_status srp_tableware_write(const char *directory, srp_catalog **out);

SRP_API srp_status srp_catalog_count(const srp_catalog *catalog, int32_t *out_count);
/* Index of the object with this id, or SRP_E_NOT_FOUND. */
SRP_API srp_status srp_catalog_find(const srp_catalog *catalog, int32_t object_id,
                                    int32_t *out_index);

/* What the catalog knows of one object. Strings stay valid until the catalog is destroyed. */
typedef struct srp_object_info {
  uint32_t struct_size;
  int32_t id;
  const char *name;
  const char *mesh_path;   /* as resolved at load */
  double unit_scale;       /* metres per mesh unit (0.001 for millimetre meshes) */
  srp_symmetry symmetry;
  double symmetry_axis[3]; /* object frame; for SRP_SYMMETRY_CONTINUOUS */
  int32_t num_symmetries;  /* discrete transforms, identity excluded */
  srp_support support;
  int32_t num_vertices, num_triangles; /* of the full-detail mesh */
  double bbox_min[3], bbox_max[3];     /* object frame, metres */
  double diameter;                     /* largest vertex distance, metres */
  int32_t num_grasps;
  int32_t has_proximity_region; /* 0 or 1 */
  int32_t num_lods;             /* simplified meshes, finest first */
  double symmetry_axis_point[3]; /* a point on the continuous axis (object frame, metres; BOP's
                                  * "offset"); 0 0 0 for catalog JSON axes (through the origin) */
} srp_object_info;

/* Set out->struct_size = sizeof(srp_object_info) before the call. index in [0, count). */
SRP_API srp_status srp_catalog_object_info(const srp_catalog *catalog, int32_t index,
                                           srp_object_info *out);
/* The grasp_index-th precomputed grasp: the gripper frame in the object frame (object_from_gripper).
 * The gripper's z axis points along the approach, x across the fingers. */
SRP_API srp_status srp_catalog_grasp(const srp_catalog *catalog, int32_t index, int32_t grasp_index,
                                     srp_pose *out);
/* The discrete symmetry transform symmetry_index (object frame, object_from_object). */
SRP_API srp_status srp_catalog_symmetry(const srp_catalog *catalog, int32_t index,
                                        int32_t symmetry_index, srp_pose *out);

/* ---------------------------------------------------------------------------------------------
 * Depth rendering
 * ------------------------------------------------------------------------------------------- */
typedef int32_t srp_render_backend;
#define SRP_RENDER_CPU 0    /* the library's multi-threaded rasterizer */
#define SRP_RENDER_OSMESA 1 /* OpenGL through OSMesa (llvmpipe): the reference */

/* One object to draw: a catalog object id and its pose in the camera frame (camera_from_object). */
typedef struct srp_placement {
  int32_t object_id;
  srp_pose camera_from_object;
} srp_placement;

typedef struct srp_render_options {
  uint32_t struct_size;
  srp_render_backend backend; /* default SRP_RENDER_CPU */
  /* Region of interest in the full image's pixels; roi_width == 0 means the whole image. */
  int32_t roi_x, roi_y, roi_width, roi_height;
  /* Output size; 0 means the ROI's size. The ROI is resampled to this size (coarse-to-fine). */
  int32_t out_width, out_height;
  /* Level of detail: 0 = full mesh, k = the catalog's k-th simplified mesh (clamped). */
  int32_t lod;
  /* Threads for the CPU backend: 0 = all cores, 1 = the calling thread only. */
  int32_t threads;
} srp_render_options;

SRP_API void srp_render_options_init(srp_render_options *options);

/* Render output: caller-owned buffers of out_width x out_height (row-major, no padding).
 * depth: metres along the optical axis, 0 where nothing is drawn. labels: index into the placements
 * array of the closest object, -1 where nothing is drawn. Either may be NULL. When background_depth
 * is not NULL the render is composited over it (same size as the output): the nearer surface wins and
 * pixels taken from the background keep background_labels' value (or -1 without it). */
typedef struct srp_render_output {
  float *depth;
  size_t depth_capacity; /* elements */
  int32_t *labels;
  size_t labels_capacity; /* elements */
  const float *background_depth;
  const int32_t *background_labels;
} srp_render_output;

/* Renders placements[0..count) with the catalog's meshes. count may be 0 (an empty render).
 * Returns SRP_E_INVALID_ARG (NULL, NaN pose, bad intrinsics or ROI), SRP_E_NOT_FOUND (unknown
 * object id), SRP_E_BUFFER_TOO_SMALL (a capacity below out_width * out_height), SRP_E_BACKEND.
 * Thread-safe for distinct output buffers. */
SRP_API srp_status srp_render(const srp_catalog *catalog, const srp_intrinsics *intrinsics,
                              const srp_placement *placements, size_t count,
                              const srp_render_options *options, const srp_render_output *output);

/* ---------------------------------------------------------------------------------------------
 * Scenes: which catalog objects are where. Made by hand (srp_scene_create), read from scene JSON
 * (README "Scene JSON"), or estimated by perception. A scene is used by one thread at a time;
 * distinct scenes are independent.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_scene srp_scene;

/* One object of a scene: catalog id, pose in the camera frame, score (1 for hand-made scenes). */
typedef struct srp_object_pose {
  int32_t object_id;
  srp_pose camera_from_object;
  double score;
} srp_object_pose;

/* Makes a scene of objects[0..count) (count may be 0). intrinsics may be NULL (size 0 = unknown);
 * camera_from_table may be NULL (unknown: consumers then estimate the table). Poses are checked
 * (finite, |q| > 1e-6) and renormalised; duplicate entries are allowed (two identical cups). */
SRP_API srp_status srp_scene_create(const srp_intrinsics *intrinsics, const srp_pose *camera_from_table,
                                    const srp_object_pose *objects, size_t count, srp_scene **out);
/* Reads a scene JSON file. SRP_E_NOT_FOUND, SRP_E_IO, SRP_E_FORMAT (message: file and JSON path). */
SRP_API srp_status srp_scene_load_json(const char *path, srp_scene **out);
SRP_API void srp_scene_destroy(srp_scene *scene);

SRP_API srp_status srp_scene_count(const srp_scene *scene, int32_t *out_count);
SRP_API srp_status srp_scene_get(const srp_scene *scene, int32_t index, srp_object_pose *out);
/* The table pose in the camera frame; SRP_E_NOT_FOUND when the scene has none. */
SRP_API srp_status srp_scene_camera_from_table(const srp_scene *scene, srp_pose *out);
/* The camera the scene was seen with (zeros when unknown). */
SRP_API srp_status srp_scene_intrinsics(const srp_scene *scene, srp_intrinsics *out);
/* Scene JSON (poses in the camera frame) into buf[0..capacity) including the terminating NUL;
 * *needed (may be NULL) gets the size required. buf may be NULL when capacity is 0.
 * SRP_E_BUFFER_TOO_SMALL when capacity < needed (buf is then left untouched). */
SRP_API srp_status srp_scene_to_json(const srp_scene *scene, char *buf, size_t capacity, size_t *needed);
SRP_API srp_status srp_scene_save_json(const srp_scene *scene, const char *path);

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
   * (srp_task_plan_motion); an action with no feasible motion makes the task planner try another
   * order (at most max_replans times) before SRP_E_NO_SOLUTION. Both scenes need a table frame.
   * NULL = a task plan only. Borrowed for the call. */
  const srp_robot *robot;
  int32_t use_table_from_base; /* 1: the robot stands at table_from_base; 0: where its config says */
  srp_pose table_from_base;
  double table_size_x, table_size_y; /* the table slab (centred on the table origin), metres; 1.2 x 0.8 */
  double velocity_scale;       /* fraction of the joint velocity limits, (0, 1]; 1 */
  double motion_time_limit_s;  /* per transit (RRTConnect), > 0; 10 (a safety net: 4000 iterations
                                  decide, so the same seed gives the same motion on any machine) */
  uint64_t motion_seed;        /* same seed -> same trajectories; 1 */
  int32_t max_replans;         /* >= 0; 3 */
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
 * Perception: srp_estimate (DIGEST). Detections -> candidates (argmax label, box) -> scene
 * hypotheses (C(m, N_c) when N_c <= m, else one with all m) -> per-hypothesis particle filtering on
 * rendered depth, objects in order of detection confidence -> ranking by likelihood.
 * ------------------------------------------------------------------------------------------- */

/* One detection from any external detector: a box and either one label + score (num_scores == 0)
 * or confidences for several classes (class_ids[k] -> class_scores[k], k < num_scores; the
 * candidate takes the argmax). Boxes are clipped to the image; one wholly outside is an error. */
typedef struct srp_detection {
  double x, y, width, height; /* pixels; (x, y) the top-left corner */
  int32_t label;              /* catalog id, when num_scores == 0 */
  double score;               /* >= 0, finite */
  int32_t num_scores;
  const int32_t *class_ids;   /* catalog ids; may be NULL when num_scores == 0 */
  const double *class_scores; /* >= 0, finite */
} srp_detection;

typedef int32_t srp_pose_mode;
#define SRP_MODE_6DOF 0 /* arbitrary 6-DoF poses (orientation uniform on SO(3) at start) */
#define SRP_MODE_3DOF 1 /* upright on the table, uniform yaw about its normal (needs a table) */

/* Progress of a long call. */
typedef struct srp_progress {
  uint32_t struct_size;
  double fraction; /* 0..1 */
} srp_progress;
/* Return nonzero to cancel: the call then returns SRP_E_CANCELLED promptly. Called on the calling
 * thread. */
typedef int (*srp_progress_fn)(const srp_progress *progress, void *user);

typedef struct srp_estimate_options {
  uint32_t struct_size;
  srp_pose_mode mode;        /* default SRP_MODE_6DOF */
  int32_t particles;         /* per object; default 625 (the paper's); the fine half of the
                              * iterations resamples them down to 250 (EstimateOptions::fine_particles) */
  int32_t iterations;        /* per hypothesis, split evenly over its objects; default 400 */
  double lambda;             /* w = exp(-lambda * d), d the mean truncated distance (m); 30000 */
  double truncation;         /* per-pixel distance cap tau, metres; default 0.02 */
  uint64_t seed;             /* default 1; same seed -> same scene for any thread count */
  int32_t threads;           /* 0 = all cores */
  double time_budget_s;      /* <= 0: none */
  int32_t timeout_returns_best; /* 1: when the budget runs out return the best finished hypothesis */
  int32_t max_hypotheses;    /* cap on C(m, N_c); default 1000 */
  srp_progress_fn progress;  /* may be NULL */
  void *progress_user;
  /* How the likelihood is rendered (appended fields; the same likelihood either way):
   * renderer SRP_RENDER_CPU (default) or SRP_RENDER_OSMESA; full_frame 0 (default: each particle
   * drawn into its detection's region of interest over the fixed objects composited once) or 1
   * (each particle draws the whole frame with every fixed object and is scored over the region
   * at the image's own resolution). The reference configuration of bench_estimate, the paper's
   * way, is 625 x 400, OSMesa, full_frame 1: tens of times slower, kept to measure against. */
  srp_render_backend renderer;
  int32_t full_frame;
} srp_estimate_options;

SRP_API void srp_estimate_options_init(srp_estimate_options *options);

/* Estimates num_objects objects (N_c, 1..64) in the frame from detections[0..num_detections).
 * The frame's camera_from_table is used when given, else the table plane is fitted to the depth
 * (RANSAC). *out gets a scene (poses in the camera frame, scores in [0, 1]: the fraction of each
 * object's rendered pixels explained by the observed depth) with its hypotheses' likelihoods.
 * Returns SRP_E_INVALID_ARG (frame, detections, options; the message names the field),
 * SRP_E_NOT_FOUND (a detection's label is not in the catalog), SRP_E_TIMEOUT, SRP_E_CANCELLED,
 * SRP_E_NO_SOLUTION (no detections; 3-DoF and no table plane found in the depth). The catalog may be shared between
 * threads; everything else is borrowed for the call. */
SRP_API srp_status srp_estimate(const srp_catalog *catalog, const srp_frame *frame,
                                const srp_detection *detections, size_t num_detections,
                                int32_t num_objects, const srp_estimate_options *options,
                                srp_scene **out);

/* For a scene made by srp_estimate: how it was found. Set out->struct_size before the call.
 * SRP_E_NOT_FOUND for a scene not made by srp_estimate. */
typedef struct srp_estimate_info {
  uint32_t struct_size;
  int32_t num_hypotheses;
  int32_t best_hypothesis;
  int32_t num_candidates;
  int32_t filters_run;     /* object filters computed after sharing between hypotheses */
  int32_t timed_out;       /* 1 when the time budget cut it short */
  double seconds;
} srp_estimate_info;

SRP_API srp_status srp_scene_estimate_info(const srp_scene *scene, srp_estimate_info *out);
/* Log-likelihood (-lambda * d) of hypothesis index in [0, num_hypotheses); -inf if unfinished. */
SRP_API srp_status srp_scene_hypothesis_log_likelihood(const srp_scene *scene, int32_t index, double *out);

/* ---------------------------------------------------------------------------------------------
 * Built-in detector: LINEMOD (OpenCV contrib cv::linemod) with templates rendered from the
 * catalog's meshes over a view sphere, so it needs no training images. Its detections go straight
 * to srp_estimate. A detector is used by one thread at a time; distinct detectors are independent.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_detector srp_detector;
/* Detections made by srp_detect: an array of srp_detection whose class_ids / class_scores point
 * into the handle (valid until srp_detections_destroy). */
typedef struct srp_detections srp_detections;

typedef struct srp_detector_options {
  uint32_t struct_size;
  /* Template views (they change the templates; a cache built with others is rejected):
   * view_points directions on the whole sphere around each object (Fibonacci spiral) x
   * in_plane_steps rolls about the optical axis (360 / steps degrees apart) x num_distances
   * distances spaced geometrically over [min_distance, max_distance] metres. Defaults 30 x 8 x 3
   * over [0.6, 1.6] (720 views per object, 45 degree rolls: a fast set); a fuller one is e.g.
   * 80 x 16 x 4. */
  int32_t view_points;       /* 1..10000 */
  int32_t in_plane_steps;    /* 1..360 */
  double min_distance, max_distance; /* 0.05 <= min <= max <= 20 */
  int32_t num_distances;     /* 1..32 */
  /* Matching (free to change for a cached template set): */
  double match_threshold;    /* LINEMOD similarity in percent, (0, 100]; 80 */
  double nms_iou;            /* boxes overlapping a kept box at least this much merge into it; 0.5 */
  int32_t max_detections;    /* 1..10000; 10 */
  int32_t threads;           /* template building; 0 = all cores */
  srp_progress_fn progress;  /* template building; may be NULL */
  void *progress_user;
} srp_detector_options;

SRP_API void srp_detector_options_init(srp_detector_options *options);

/* Makes a LINEMOD detector for `catalog`'s objects seen by a camera with `intrinsics` (frames given
 * to srp_detect must have the same intrinsics). cache_path may be NULL (build in memory); else when
 * the file exists its templates are loaded (SRP_E_INVALID_ARG when it was built for another
 * catalog, camera or view sampling, SRP_E_FORMAT when it is not a template cache; it is never
 * rebuilt silently), and when it does not exist the templates are built and written to it
 * (SRP_E_IO when that fails). Other statuses: SRP_E_INVALID_ARG (NULL, options out of range, an
 * empty catalog), SRP_E_CANCELLED. The catalog is borrowed for the call only. */
SRP_API srp_status srp_detector_create_linemod(const srp_catalog *catalog, const srp_intrinsics *intrinsics,
                                               const srp_detector_options *options, const char *cache_path,
                                               srp_detector **out);
SRP_API void srp_detector_destroy(srp_detector *detector);

typedef struct srp_detector_info {
  uint32_t struct_size;
  int32_t num_classes;       /* catalog objects with at least one template */
  int32_t num_templates;
  int32_t from_cache;        /* 1 when the templates were loaded from cache_path */
  double build_seconds;      /* building or loading time */
} srp_detector_info;

/* Set out->struct_size = sizeof(srp_detector_info) before the call. */
SRP_API srp_status srp_detector_get_info(const srp_detector *detector, srp_detector_info *out);

/* Detects the catalog's objects in `frame` (colour and depth; without colour, frame->color.data ==
 * NULL, only the templates' depth-normal features are matched). `catalog` must be the one the
 * detector was made for (same objects and meshes), else SRP_E_INVALID_ARG. Also SRP_E_INVALID_ARG
 * for NULL, a bad frame, or intrinsics other than the detector's. *out may hold no detections. */
SRP_API srp_status srp_detect(const srp_detector *detector, const srp_catalog *catalog, const srp_frame *frame,
                              srp_detections **out);
/* The detections as an array for srp_estimate: *out_array (NULL when *out_count is 0) stays valid
 * until the handle is destroyed; each has num_scores >= 1 (catalog ids and similarity / 100). */
SRP_API srp_status srp_detections_get(const srp_detections *detections, const srp_detection **out_array,
                                      size_t *out_count);
SRP_API void srp_detections_destroy(srp_detections *detections);


/* ---------------------------------------------------------------------------------------------
 * Execution (srp_execute): runs a plan made with a robot through a controller — the host's arm
 * driver as callbacks, or the built-in simulated robot (srp_sim_robot). After each place, when
 * the controller can observe, the scene is re-perceived (DIGEST seeded with the expected scene) and
 * its graph compared with the expected one; a failed callback or a deviation replans task and
 * motion from what was observed (else from the expected state), at most max_replans times.
 * Callbacks are called on the calling thread, in order, and block until done.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_execution_step {
  uint32_t struct_size;
  int32_t index;             /* in execution order; replans continue counting */
  const char *action;        /* "(place-on mug plate)"; valid during a report callback, or until the
                                report is destroyed */
  int32_t success;
  const char *message;       /* why it failed, else "" */
  const char *observed;      /* the observed relations ("mug on plate; ..."), "" when not perceived */
  double seconds;
} srp_execution_step;

typedef struct srp_controller {
  uint32_t struct_size;
  void *user;
  /* Required. Runs num_points states (times[i] s from the start; positions/velocities row-major
   * num_points x dof, the robot's arm joints in srp_robot_joint order) to the end. 0 = done,
   * nonzero = the arm failed (execution replans). */
  int32_t (*execute_trajectory)(void *user, int32_t num_points, int32_t dof, const double *times,
                                const double *positions, const double *velocities);
  /* Required. close = 1: grasp (0 = an object is held, nonzero = nothing grasped); close = 0: open
   * to `opening` metres (0 = done). */
  int32_t (*set_gripper)(void *user, double opening, int32_t close);
  /* Optional (NULL). The arm's joint positions now, dof values; 0 = filled. */
  int32_t (*joint_state)(void *user, double *q, int32_t dof);
  /* Optional (NULL = open loop). Fills a fresh RGB-D frame whose views stay valid until the next
   * call or the end of srp_execute; 0 = filled. */
  int32_t (*observe)(void *user, srp_frame *out);
  /* Optional. After every step; nonzero cancels the execution. */
  int32_t (*report)(void *user, const srp_execution_step *step);
} srp_controller;

/* Sets struct_size and every callback to NULL. */
SRP_API void srp_controller_init(srp_controller *controller);

typedef struct srp_execute_options {
  uint32_t struct_size;
  int32_t max_replans;       /* >= 0; 3 */
  int32_t perceive;          /* 0 or 1: re-perceive after each place when the controller observes; 1 */
  int32_t particles;         /* re-perception, per object; 200 */
  int32_t iterations;        /* re-perception, per hypothesis; 120 */
  int32_t threads;           /* re-perception; 0 = all cores; 1 */
  double confirm_distance;   /* metres: an estimate this close to the expected pose confirms it; 0.03 */
} srp_execute_options;
SRP_API void srp_execute_options_init(srp_execute_options *options);

typedef struct srp_execution_report srp_execution_report;

/* Executes `plan` (made by srp_plan with options.robot = robot, from the same catalog). Returns
 * SRP_OK when the execution ran to a conclusion (see the report: success, cancelled, message),
 * SRP_E_INVALID_ARG (NULL, a plan without motion, a controller without execute_trajectory or
 * set_gripper, bad options), or the errors of re-perception. */
SRP_API srp_status srp_execute(const srp_catalog *catalog, const srp_robot *robot, const srp_task_plan *plan,
                               const srp_controller *controller, const srp_execute_options *options,
                               srp_execution_report **out);
SRP_API void srp_execution_report_destroy(srp_execution_report *report);

typedef struct srp_execution_summary {
  uint32_t struct_size;
  int32_t success;           /* every step ran and the goal's relations hold in the final scene */
  int32_t cancelled;
  int32_t replans;
  int32_t num_steps;
  int32_t final_observed;    /* 1: the final scene was perceived, 0: it is the expected one */
  double seconds;
  const char *message;       /* why it stopped when not successful, else "" */
} srp_execution_summary;
SRP_API srp_status srp_execution_report_summary(const srp_execution_report *report, srp_execution_summary *out);
SRP_API srp_status srp_execution_report_step(const srp_execution_report *report, int32_t index, srp_execution_step *out);
/* A new scene handle with the final scene (caller destroys it). */
SRP_API srp_status srp_execution_report_scene(const srp_execution_report *report, srp_scene **out);

/* ---- The simulated robot: a controller over a true scene ------------------------------------
 * Moves the arm kinematically (a collision of the arm with the scene fails the trajectory),
 * grasps the object between the fingers, lets released objects settle (Bullet), and observes the
 * scene from the robot's head camera through a Kinect-like depth model. One thread at a time. */
typedef struct srp_sim_robot srp_sim_robot;

typedef struct srp_sim_options {
  uint32_t struct_size;
  uint64_t seed;             /* sensor noise; 1 */
  int32_t sensor_noise;      /* 0 or 1; 1 */
  int32_t fail_trajectory;   /* this (0-based) trajectory call fails, to test replanning; -1 = none */
  double table_size_x, table_size_y; /* metres; 1.2 x 0.8 */
} srp_sim_options;
SRP_API void srp_sim_options_init(srp_sim_options *options);

/* `truth` needs a table frame; the robot stands where its config says. The catalog and robot must
 * outlive the simulator. */
SRP_API srp_status srp_sim_robot_create(const srp_catalog *catalog, const srp_robot *robot, const srp_scene *truth,
                                        const srp_sim_options *options, srp_sim_robot **out);
SRP_API void srp_sim_robot_destroy(srp_sim_robot *sim);
/* Fills *out with callbacks driving this simulator (user = sim). */
SRP_API srp_status srp_sim_robot_controller(srp_sim_robot *sim, srp_controller *out);
/* A new scene handle with the simulator's true scene now (the head camera's frame). */
SRP_API srp_status srp_sim_robot_scene(const srp_sim_robot *sim, srp_scene **out);

#ifdef __cplusplus
}
#endif

#endif /* SRP_SRP_H */
