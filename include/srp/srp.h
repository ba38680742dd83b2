/*
 * libsrp — Semantic Robot Programming with DIGEST perception. The whole public C ABI: this header
 * and the sub-headers it includes at its end (srp_plan.h, srp_perceive.h, srp_execute.h; include
 * this one). C99-clean (-std=c99 -Wall -Wextra -pedantic -Werror) and usable from C++.
 * Conventions (docs/c_api.md):
 *  - Every fallible call returns srp_status: SRP_OK (0) or a negative family code. On failure
 *    srp_last_error() holds a thread-local message naming the argument and what was wrong.
 *  - Handles are opaque; srp_X_destroy(NULL) is a no-op. On failure *out is set to NULL. Inputs
 *    are borrowed for the call only; pointers returned by getters live as long as their handle.
 *  - Options structs start with uint32_t struct_size; fill them with srp_X_options_init(). A NULL
 *    options pointer means "all defaults". struct_size must be the size of a version of the struct
 *    this library knows (its own, or an earlier header's: the fields it lacks, only ever appended,
 *    get their defaults); a larger one, from a newer header, is SRP_E_INVALID_ARG, never read in
 *    part, since a field the caller set there would be ignored. Out-structs (srp_object_info, ...)
 *    carry struct_size the same way and are written only up to it.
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

/* Loads a catalog from `path`: a catalog JSON file (format in docs/c_api.md, "Catalog JSON") or a BOP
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
 * (docs/c_api.md, "Scene JSON"), or estimated by perception. A scene is used by one thread at a time;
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

/* The rest of the ABI, one sub-header per stage, in order (inside this extern "C" block). */
#include "srp/srp_plan.h"     /* scene graphs, PDDL, robots, task planning, motion of plans */
#include "srp/srp_perceive.h" /* srp_estimate (DIGEST), the LINEMOD detector */
#include "srp/srp_execute.h"  /* srp_execute, the simulated robot */

#ifdef __cplusplus
}
#endif

#endif /* SRP_SRP_H */
