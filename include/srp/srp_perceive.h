/*
 * libsrp — perception: srp_estimate (DIGEST) and the built-in LINEMOD detector.
 *
 * Part of the public C ABI: include <srp/srp.h>, which includes this sub-header (inside its
 * extern "C" block) after the core declarations and the sub-headers before it; the conventions
 * are at the top of srp.h.
 */
#ifndef SRP_SRP_PERCEIVE_H
#define SRP_SRP_PERCEIVE_H

#ifndef SRP_SRP_H
#error "include <srp/srp.h>: it includes this sub-header, in order"
#endif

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
#define SRP_MODE_UPRIGHT 2 /* upright, uniform yaw, free height: on the table or on and in other objects
                          * (stacks, containers; needs a table) */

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
  /* Checks and priors of each object's filter (appended fields; docs/digest.md):
   * turn_check 1 (default) or 0: at the end of a 6-DoF object filter its pose's turns about the
   * object's axes in 30 degree steps are judged on a wider region of interest;
   * table_support 1 (default) or 0: with the table known, a pose sunk into it by more than 1.5 cm
   * pays for the excess in d;
   * min_box_span in [0, 1], default 0 (off): a pose whose silhouette reaches less than this
   * fraction of its detection box's rows or columns pays up to truncation in d. */
  int32_t turn_check;
  int32_t table_support;
  double min_box_span;
  /* Scene refinement (appended field): after each hypothesis's objects are estimated in sequence,
   * every object is re-fitted by a local search on d with all the others in the background (from
   * its pose, its turns about the table normal and, with the table known in 6-DoF, resting poses
   * on the table at its detection box); this many sweeps over the objects, 0..100, default 1
   * (0 = off). */
  int32_t refine_sweeps;
  /* Labels decided by the likelihood (appended field): 1 (default) = each detection's argmax
   * label; k in 2..64 = each detection carrying several labels gets a short screening filter per
   * label (its k best, iterations / k each, so about one full filter per detection) and the labels
   * with the lowest costs are estimated, each catalog object at most once (docs/digest.md). */
  int32_t label_top_k;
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
  /* Appended field: which kind of detector (SRP_DETECTOR_LINEMOD or SRP_DETECTOR_SEGMENT); a
   * segment detector reports num_classes = the catalog's objects, num_templates = 0. */
  int32_t kind;
} srp_detector_info;

/* Set out->struct_size = sizeof(srp_detector_info) before the call. */
SRP_API srp_status srp_detector_get_info(const srp_detector *detector, srp_detector_info *out);

/* Detects the catalog's objects in `frame` (colour and depth; without colour, frame->color.data ==
 * NULL, only the templates' depth-normal features are matched). `catalog` must be the one the
 * detector was made for (same objects and meshes), else SRP_E_INVALID_ARG. Also SRP_E_INVALID_ARG
 * for NULL, a bad frame, or intrinsics other than the detector's. *out may hold no detections.
 * A segment detector (srp_detector_create_segment, below) takes any intrinsics, reads the depth
 * and the frame's camera_from_table, and returns SRP_E_NO_SOLUTION when there is no table. */
SRP_API srp_status srp_detect(const srp_detector *detector, const srp_catalog *catalog, const srp_frame *frame,
                              srp_detections **out);
/* The detections as an array for srp_estimate: *out_array (NULL when *out_count is 0) stays valid
 * until the handle is destroyed; each has num_scores >= 1 (catalog ids and similarity / 100). */
SRP_API srp_status srp_detections_get(const srp_detections *detections, const srp_detection **out_array,
                                      size_t *out_count);
SRP_API void srp_detections_destroy(srp_detections *detections);

/* ---------------------------------------------------------------------------------------------
 * A perceived scene made physically consistent for manipulation
 * ------------------------------------------------------------------------------------------- */
/* known_ids[0..num_known) are the catalog ids the task knows are present (a repeated id = that many
 * instances; num_known may be 0). A known object the scene lacks is put where "hidden under
 * another" explains it: under an object that stands raised with nothing estimated below it, when the
 * missing object is tall enough to hold it up there (a bowl under the plate resting on it), upright
 * and centred below it. Then every object that nothing holds up is lowered straight down onto the
 * table or what is below it. *out is a new scene (the input is unchanged; poses in its camera frame).
 * SRP_E_INVALID_ARG (NULL, num_known over 100000, a scene without camera_from_table),
 * SRP_E_NOT_FOUND (a known id or a scene object not in the catalog). */
SRP_API srp_status srp_scene_settle(const srp_catalog *catalog, const srp_scene *scene, const int32_t *known_ids,
                                    size_t num_known, srp_scene **out);

/* ---------------------------------------------------------------------------------------------
 * Built-in detector: segment (object proposals from the frame's geometry; no templates, no
 * training). The table is the frame's camera_from_table when given, else a plane fitted to the
 * depth; the points above it are cut into regions at depth jumps and concave creases (so objects
 * standing against or on each other come apart), small fragments merged, and each region's 3-D
 * extent in the table frame scored against every catalog object's dimensions (a partial view
 * bounds them from below): the top_k labels go into the detection's class scores. Regions no
 * catalog object could be (too small, too flat, too large, no extent fits, beyond max_proposals)
 * are dropped with the reason (srp_detections_get_dropped). Used through srp_detect like the
 * LINEMOD detector; any intrinsics. Deterministic.
 * ------------------------------------------------------------------------------------------- */
#define SRP_DETECTOR_LINEMOD 0
#define SRP_DETECTOR_SEGMENT 1

typedef struct srp_segment_options {
  uint32_t struct_size;
  double min_height;         /* metres above the table that count as an object; [0, 1]; 0.012 */
  double depth_jump;         /* neighbours with |dz| > depth_jump * z^2 are apart; [1e-4, 1]; 0.015 */
  double min_depth_jump;     /* metres; the jump threshold's floor; [1e-4, 1]; 0.006 */
  double concave_angle_deg;  /* creases folding inwards by more than this cut; (0, 180); 25 */
  int32_t normal_step;       /* pixels between the points a normal is taken from; 1..16; 5 */
  int32_t min_pixels;        /* smallest proposal per 640x480 pixels (scaled with the image); 500 */
  double max_size_factor;    /* extents above the largest catalog object times this are dropped; [1, 100]; 1.3 */
  int32_t top_k;             /* catalog labels per proposal; 1..64; 3 */
  double min_label_score;    /* proposals whose best label scores below are dropped; (0, 1); 0.001 */
  int32_t max_proposals;     /* at most this many proposals (the largest); 1..1000; 32 */
  uint64_t seed;             /* the table fit's RANSAC; 1 */
} srp_segment_options;

SRP_API void srp_segment_options_init(srp_segment_options *options);

/* Makes a segment detector for `catalog`'s objects (borrowed for the call; srp_detect must be given
 * the same catalog). SRP_E_INVALID_ARG: NULL, options out of range (the message names the field),
 * an empty catalog. srp_detect with it returns SRP_E_NO_SOLUTION when the frame has no
 * camera_from_table and no table plane is found in its depth. */
SRP_API srp_status srp_detector_create_segment(const srp_catalog *catalog, const srp_segment_options *options,
                                               srp_detector **out);

/* The regions a segment detector dropped in its srp_detect call (none for LINEMOD's detections):
 * index in [0, count). Set out->struct_size before the call; out->reason is a message valid until
 * the handle is destroyed ("too small: 120 pixels (min_pixels 500)", ...). */
typedef struct srp_dropped_proposal {
  uint32_t struct_size;
  double x, y, width, height; /* the region's box, pixels */
  const char *reason;
} srp_dropped_proposal;

SRP_API srp_status srp_detections_dropped_count(const srp_detections *detections, size_t *out_count);
SRP_API srp_status srp_detections_get_dropped(const srp_detections *detections, size_t index,
                                              srp_dropped_proposal *out);

#endif /* SRP_SRP_PERCEIVE_H */
