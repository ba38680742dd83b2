/* Abuse cases: perception (srp_estimate) and the built-in detector (tests/c_abuse_test.c describes the suite). */
#include "abuse.h"

/* ---- perception --------------------------------------------------------------------------------- */
static srp_status call_estimate_options(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_estimate(g.catalog, &g.frame, &g.det, 1, 1, (const srp_estimate_options *)s, &out);
  srp_scene_destroy(out);
  return st;
}
static srp_status call_estimate_detection(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_estimate(g.catalog, &g.frame, (const srp_detection *)s, 1, 1, &g.quick, &out);
  srp_scene_destroy(out);
  return st;
}
static srp_status call_estimate_info(void *s) { return srp_scene_estimate_info(g.estimated, (srp_estimate_info *)s); }

/* srp_scene_settle: every argument checked; a scene without its table pose refused. */
static void settle_cases(void) {
  srp_scene *settled = NULL, *no_table = NULL;
  const int32_t known[2] = {2, 4242};
  FAILS(srp_scene_settle(NULL, g.init, NULL, 0, &settled), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_scene_settle(g.catalog, NULL, NULL, 0, &settled), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_settle(g.catalog, g.init, NULL, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_settle(g.catalog, g.init, NULL, 1, &settled), SRP_E_INVALID_ARG, "known_ids");
  FAILS(srp_scene_settle(g.catalog, g.init, known, SIZE_MAX, &settled), SRP_E_INVALID_ARG, "num_known");
  FAILS(srp_scene_settle(g.catalog, g.init, known, 2, &settled), SRP_E_NOT_FOUND, "known_ids[1]");
  if (srp_scene_create(NULL, NULL, NULL, 0, &no_table) == SRP_OK)
    FAILS(srp_scene_settle(g.catalog, no_table, NULL, 0, &settled), SRP_E_INVALID_ARG, "camera_from_table");
  srp_scene_destroy(no_table);
}

void section_estimate(void) {
  srp_scene *s = (srp_scene *)&g;
  srp_estimate_info info;
  srp_detection det;
  srp_frame f;
  double ll = 0;
  const int32_t ids[2] = {7, 4};
  const double scores[2] = {0.5, NAN};
  static const poke bad_options[] = {
      P_I32(srp_estimate_options, mode, 3, "mode"),
      P_I32(srp_estimate_options, mode, -1, "mode"),
      P_I32(srp_estimate_options, particles, 0, "particles"),
      P_I32(srp_estimate_options, particles, -1, "particles"),
      P_I32(srp_estimate_options, particles, INT32_MAX, "particles"),
      P_I32(srp_estimate_options, iterations, 0, "iterations"),
      P_I32(srp_estimate_options, iterations, INT32_MIN, "iterations"),
      P_F64(srp_estimate_options, lambda, NAN, "lambda"),
      P_F64(srp_estimate_options, lambda, INFINITY, "lambda"),
      P_F64(srp_estimate_options, lambda, 0.0, "lambda"),
      P_F64(srp_estimate_options, lambda, -1.0, "lambda"),
      P_F64(srp_estimate_options, truncation, NAN, "truncation"),
      P_F64(srp_estimate_options, truncation, 0.0, "truncation"),
      P_F64(srp_estimate_options, truncation, -INFINITY, "truncation"),
      P_F64(srp_estimate_options, time_budget_s, NAN, "time_budget_s"),
      P_I32(srp_estimate_options, threads, -1, "threads"),
      P_I32(srp_estimate_options, threads, 5000, "threads"),
      P_I32(srp_estimate_options, max_hypotheses, 0, "max_hypotheses"),
      P_I32(srp_estimate_options, max_hypotheses, INT32_MIN, "max_hypotheses"),
      P_I32(srp_estimate_options, timeout_returns_best, 2, "timeout_returns_best"),
      P_I32(srp_estimate_options, renderer, 2, "renderer"),
      P_I32(srp_estimate_options, renderer, -1, "renderer"),
      P_I32(srp_estimate_options, full_frame, 2, "full_frame"),
      P_I32(srp_estimate_options, full_frame, -7, "full_frame"),
      P_I32(srp_estimate_options, turn_check, 2, "turn_check"),
      P_I32(srp_estimate_options, table_support, -1, "table_support"),
      P_F64(srp_estimate_options, min_box_span, NAN, "min_box_span"),
      P_F64(srp_estimate_options, min_box_span, 1.5, "min_box_span"),
      P_F64(srp_estimate_options, min_box_span, -0.1, "min_box_span"),
      P_I32(srp_estimate_options, refine_sweeps, -1, "refine_sweeps"),
      P_I32(srp_estimate_options, refine_sweeps, 101, "refine_sweeps"),
      P_I32(srp_estimate_options, label_top_k, 0, "label_top_k"),
      P_I32(srp_estimate_options, label_top_k, 65, "label_top_k"),
  };
  static const poke bad_detections[] = {
      P_F64(srp_detection, x, NAN, "x"),
      P_F64(srp_detection, y, INFINITY, "y"),
      P_F64(srp_detection, width, NAN, "width"),
      P_F64(srp_detection, height, -INFINITY, "height"),
      P_F64(srp_detection, width, 0.0, "box"),
      P_F64(srp_detection, height, -3.0, "box"),
      P_F64(srp_detection, width, 1e300, "box"),
      P_F64(srp_detection, x, -1e300, "box"),
      P_F64(srp_detection, x, 1e4, "detections[0]"), /* wholly outside the image */
      P_F64(srp_detection, score, NAN, "score"),
      P_F64(srp_detection, score, INFINITY, "score"),
      P_F64(srp_detection, score, -0.5, "score"),
      P_I32(srp_detection, num_scores, -1, "num_scores"),
      P_I32(srp_detection, num_scores, INT32_MAX, "num_scores"),
      P_I32(srp_detection, num_scores, 2, "class_ids"), /* class_ids is NULL */
  };

  VOID(srp_estimate_options_init(NULL));
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, 1, 1, &g.quick, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_estimate(NULL, &g.frame, &g.det, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "catalog");
  CHECK(s == NULL);
  FAILS(srp_estimate(g.catalog, NULL, &g.det, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "frame");
  FAILS(srp_estimate(g.catalog, &g.frame, NULL, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "detections");
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, SIZE_MAX, 1, &g.quick, &s), SRP_E_INVALID_ARG, "num_detections");
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, 0, 1, &g.quick, &s), SRP_E_NO_SOLUTION, "no detections");
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, 1, 0, &g.quick, &s), SRP_E_INVALID_ARG, "num_objects");
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, 1, -1, &g.quick, &s), SRP_E_INVALID_ARG, "num_objects");
  FAILS(srp_estimate(g.catalog, &g.frame, &g.det, 1, 65, &g.quick, &s), SRP_E_INVALID_ARG, "num_objects");
  RUN_STRUCT_SIZES("srp_estimate", call_estimate_frame, g.frame);
  RUN_POKES("srp_estimate", call_estimate_frame, g.frame, k_bad_frames, SRP_E_INVALID_ARG);
  huge_frame(&f);
  FAILS(srp_estimate(g.catalog, &f, &g.det, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "size");
  RUN_STRUCT_SIZES("srp_estimate", call_estimate_options, g.quick);
  RUN_POKES("srp_estimate", call_estimate_options, g.quick, bad_options, SRP_E_INVALID_ARG);
  RUN_POKES("srp_estimate", call_estimate_detection, g.det, bad_detections, SRP_E_INVALID_ARG);
  det = g.det;
  det.label = 4242;
  FAILS(srp_estimate(g.catalog, &g.frame, &det, 1, 1, &g.quick, &s), SRP_E_NOT_FOUND, "4242");
  det = g.det;
  det.num_scores = 2;
  det.class_ids = ids;
  det.class_scores = NULL;
  FAILS(srp_estimate(g.catalog, &g.frame, &det, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "class_scores");
  det.class_scores = scores;
  FAILS(srp_estimate(g.catalog, &g.frame, &det, 1, 1, &g.quick, &s), SRP_E_INVALID_ARG, "class_scores[1]");
  /* A 3-DoF estimate needs a table: none given and a box-only depth has no plane. */
  {
    srp_estimate_options o = g.quick;
    o.mode = SRP_MODE_3DOF;
    ANY(srp_estimate(g.catalog, &g.frame, &g.det, 1, 1, &o, &s));
    srp_scene_destroy(s);
    s = NULL;
  }
  /* U16 depth with a huge (finite) scale, and F32 depth full of NaN/inf/negative values. */
  {
    static uint16_t d16[W * H];
    static float dnan[W * H];
    int i;
    for (i = 0; i < W * H; ++i) {
      d16[i] = (uint16_t)(i * 37);
      dnan[i] = (i % 4 == 0) ? NAN : (i % 4 == 1) ? INFINITY : (i % 4 == 2) ? -1.0f : FLT_MAX;
    }
    f = g.frame;
    f.depth.data = d16;
    f.depth.format = SRP_DEPTH_U16;
    f.depth.stride_bytes = W * 2;
    f.depth.depth_scale = 1e300;
    ANY(srp_estimate(g.catalog, &f, &g.det, 1, 1, &g.quick, &s));
    srp_scene_destroy(s);
    s = NULL;
    f.depth.depth_scale = DBL_MIN;
    ANY(srp_estimate(g.catalog, &f, &g.det, 1, 1, &g.quick, &s));
    srp_scene_destroy(s);
    s = NULL;
    f = g.frame;
    f.depth.data = dnan;
    ANY(srp_estimate(g.catalog, &f, &g.det, 1, 1, &g.quick, &s));
    srp_scene_destroy(s);
    s = NULL;
  }

  FAILS(srp_scene_estimate_info(NULL, &info), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_estimate_info(g.estimated, NULL), SRP_E_INVALID_ARG, "out");
  info.struct_size = sizeof info;
  FAILS(srp_scene_estimate_info(g.init, &info), SRP_E_NOT_FOUND, "srp_estimate");
  RUN_STRUCT_SIZES("srp_scene_estimate_info", call_estimate_info, info);
  FAILS(srp_scene_hypothesis_log_likelihood(NULL, 0, &ll), SRP_E_INVALID_ARG, "scene");
  FAILS(srp_scene_hypothesis_log_likelihood(g.estimated, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_scene_hypothesis_log_likelihood(g.init, 0, &ll), SRP_E_NOT_FOUND, "srp_estimate");
  FAILS(srp_scene_hypothesis_log_likelihood(g.estimated, -1, &ll), SRP_E_INVALID_ARG, "index");
  FAILS(srp_scene_hypothesis_log_likelihood(g.estimated, INT32_MAX, &ll), SRP_E_INVALID_ARG, "index");
  settle_cases();
}

/* ---- the built-in detector ---------------------------------------------------------------------- */
static srp_detector_options g_detector_options; /* a tiny view set: fast to build */
static srp_status call_detector_options(void *s) {
  srp_detector *d = NULL;
  srp_status st = srp_detector_create_linemod(g.catalog, &g.k, (const srp_detector_options *)s, NULL, &d);
  srp_detector_destroy(d);
  return st;
}
static srp_detector *g_detector;
static srp_status call_detect_frame(void *s) {
  srp_detections *out = NULL;
  srp_status st = srp_detect(g_detector, g.catalog, (const srp_frame *)s, &out);
  srp_detections_destroy(out);
  return st;
}
static srp_status call_detector_info(void *s) { return srp_detector_get_info(g_detector, (srp_detector_info *)s); }

void section_detect(void) {
  srp_detector *d = (srp_detector *)&g;
  srp_detections *dets = (srp_detections *)&g;
  const srp_detection *array = NULL;
  size_t count = 7;
  srp_detector_info info;
  srp_frame f;
  srp_intrinsics k2;
  srp_catalog *other = NULL;
  char path[4096], cache[4096];
  FILE *file;
  static const poke bad_options[] = {
      P_I32(srp_detector_options, view_points, 0, "view_points"),
      P_I32(srp_detector_options, view_points, INT32_MAX, "view_points"),
      P_I32(srp_detector_options, in_plane_steps, -1, "in_plane_steps"),
      P_I32(srp_detector_options, num_distances, 0, "num_distances"),
      P_F64(srp_detector_options, min_distance, NAN, "min_distance"),
      P_F64(srp_detector_options, max_distance, INFINITY, "max_distance"),
      P_F64(srp_detector_options, min_distance, 0.0, "min_distance"),
      P_F64(srp_detector_options, max_distance, 0.1, "max_distance"), /* below min */
      P_F64(srp_detector_options, match_threshold, 0.0, "match_threshold"),
      P_F64(srp_detector_options, match_threshold, 101.0, "match_threshold"),
      P_F64(srp_detector_options, match_threshold, NAN, "match_threshold"),
      P_F64(srp_detector_options, nms_iou, -1.0, "nms_iou"),
      P_I32(srp_detector_options, max_detections, 0, "max_detections"),
      P_I32(srp_detector_options, threads, -1, "threads"),
  };

  VOID(srp_detector_options_init(NULL));
  VOID(srp_detector_destroy(NULL));
  VOID(srp_detections_destroy(NULL));
  srp_detector_options_init(&g_detector_options);
  g_detector_options.view_points = 4;
  g_detector_options.in_plane_steps = 1;
  g_detector_options.num_distances = 1;
  g_detector_options.min_distance = g_detector_options.max_distance = 0.6;
  g_detector_options.threads = 1;
  FAILS(srp_detector_create_linemod(g.catalog, &g.k, &g_detector_options, NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_detector_create_linemod(NULL, &g.k, &g_detector_options, NULL, &d), SRP_E_INVALID_ARG, "catalog");
  CHECK(d == NULL);
  FAILS(srp_detector_create_linemod(g.catalog, NULL, &g_detector_options, NULL, &d), SRP_E_INVALID_ARG, "intrinsics");
  k2 = g.k;
  k2.fx = NAN;
  FAILS(srp_detector_create_linemod(g.catalog, &k2, &g_detector_options, NULL, &d), SRP_E_INVALID_ARG, "fx");
  RUN_STRUCT_SIZES("srp_detector_create_linemod", call_detector_options, g_detector_options);
  RUN_POKES("srp_detector_create_linemod", call_detector_options, g_detector_options, bad_options, SRP_E_INVALID_ARG);
  snprintf(path, sizeof path, "%s/empty.json/templates.yml.gz", g.dir); /* under a regular file */
  FAILS(srp_detector_create_linemod(g.catalog, &g.k, &g_detector_options, path, &d), SRP_E_IO, "cache");
  snprintf(path, sizeof path, "%s/not_a_cache.yml", g.dir);
  file = fopen(path, "wb");
  if (file) {
    fputs("%YAML:1.0\n---\nhello: 1\n", file);
    fclose(file);
  }
  FAILS(srp_detector_create_linemod(g.catalog, &g.k, &g_detector_options, path, &d), SRP_E_FORMAT, "not a LINEMOD");
  snprintf(cache, sizeof cache, "%s/tableware_templates.yml.gz", g.dir);
  remove(cache);
  OK(srp_detector_create_linemod(g.catalog, &g.k, &g_detector_options, cache, &g_detector));
  if (!g_detector) return;
  /* The cache was written: loading it again works, with other intrinsics it is rejected. */
  OK(srp_detector_create_linemod(g.catalog, &g.k, &g_detector_options, cache, &d));
  info.struct_size = sizeof info;
  OK(srp_detector_get_info(d, &info));
  CHECK(info.from_cache == 1);
  srp_detector_destroy(d);
  k2 = g.k;
  k2.fx = 61;
  FAILS(srp_detector_create_linemod(g.catalog, &k2, &g_detector_options, cache, &d), SRP_E_INVALID_ARG, "camera");

  /* Another catalog (the box alone): its cache and its detections are rejected. */
  snprintf(path, sizeof path, "%s/box_only.json", g.dir);
  file = fopen(path, "wb");
  if (file) {
    fputs("{\"objects\": [{\"id\": 7, \"name\": \"box\", \"mesh\": \"tableware/box.ply\", \"unit_scale\": 1}]}\n", file);
    fclose(file);
  }
  OK(srp_catalog_load(path, NULL, &other));
  if (other) {
    FAILS(srp_detector_create_linemod(other, &g.k, &g_detector_options, cache, &d), SRP_E_INVALID_ARG,
          "another catalog");
    FAILS(srp_detect(g_detector, other, &g.frame, &dets), SRP_E_INVALID_ARG, "another catalog");
    CHECK(dets == NULL);
    srp_catalog_destroy(other);
  }

  FAILS(srp_detector_get_info(NULL, &info), SRP_E_INVALID_ARG, "detector");
  FAILS(srp_detector_get_info(g_detector, NULL), SRP_E_INVALID_ARG, "out");
  RUN_STRUCT_SIZES("srp_detector_get_info", call_detector_info, info);

  FAILS(srp_detect(g_detector, g.catalog, &g.frame, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_detect(NULL, g.catalog, &g.frame, &dets), SRP_E_INVALID_ARG, "detector");
  FAILS(srp_detect(g_detector, NULL, &g.frame, &dets), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_detect(g_detector, g.catalog, NULL, &dets), SRP_E_INVALID_ARG, "frame");
  RUN_STRUCT_SIZES("srp_detect", call_detect_frame, g.frame);
  RUN_POKES("srp_detect", call_detect_frame, g.frame, k_bad_frames, SRP_E_INVALID_ARG);
  huge_frame(&f);
  FAILS(srp_detect(g_detector, g.catalog, &f, &dets), SRP_E_INVALID_ARG, "size");
  f = g.frame; /* a frame of another camera than the detector's */
  f.intrinsics.fx = 61;
  FAILS(srp_detect(g_detector, g.catalog, &f, &dets), SRP_E_INVALID_ARG, "intrinsics");
  f = g.frame; /* colour of another size */
  f.color.data = g.rgb;
  f.color.width = W / 2;
  f.color.height = H;
  f.color.stride_bytes = W * 3;
  f.color.format = SRP_PIXEL_RGB8;
  FAILS(srp_detect(g_detector, g.catalog, &f, &dets), SRP_E_INVALID_ARG, "color");
  f.color.width = W;
  OK(srp_detect(g_detector, g.catalog, &f, &dets)); /* colour + depth */
  srp_detections_destroy(dets);
  OK(srp_detect(g_detector, g.catalog, &g.frame, &dets)); /* depth only */
  FAILS(srp_detections_get(NULL, &array, &count), SRP_E_INVALID_ARG, "detections");
  CHECK(array == NULL && count == 0);
  FAILS(srp_detections_get(dets, NULL, &count), SRP_E_INVALID_ARG, "out_array");
  FAILS(srp_detections_get(dets, &array, NULL), SRP_E_INVALID_ARG, "out_count");
  OK(srp_detections_get(dets, &array, &count));
  if (count > 0) {
    srp_scene *s = NULL;
    CHECK(array != NULL && array[0].num_scores >= 1);
    ANY(srp_estimate(g.catalog, &g.frame, array, count, 1, &g.quick, &s)); /* straight into DIGEST */
    srp_scene_destroy(s);
  }
  srp_detections_destroy(dets);
  srp_detector_destroy(g_detector);
  g_detector = NULL;
}

/* ---- the segment detector ---------------------------------------------------------------------- */
static srp_status call_segment_options(void *s) {
  srp_detector *d = NULL;
  srp_status st = srp_detector_create_segment(g.catalog, (const srp_segment_options *)s, &d);
  srp_detector_destroy(d);
  return st;
}
static srp_detector *g_segment;

void section_detect_segment(void) {
  srp_segment_options o;
  srp_detector_info info;
  srp_detections *dets = NULL;
  srp_dropped_proposal dropped;
  srp_frame f;
  size_t count = 7;
  static const poke bad_options[] = {
      P_F64(srp_segment_options, min_height, NAN, "min_height"),
      P_F64(srp_segment_options, min_height, -0.1, "min_height"),
      P_F64(srp_segment_options, depth_jump, 0.0, "depth_jump"),
      P_F64(srp_segment_options, min_depth_jump, INFINITY, "min_depth_jump"),
      P_F64(srp_segment_options, concave_angle_deg, 0.0, "concave_angle_deg"),
      P_F64(srp_segment_options, concave_angle_deg, 180.0, "concave_angle_deg"),
      P_I32(srp_segment_options, normal_step, 0, "normal_step"),
      P_I32(srp_segment_options, normal_step, 17, "normal_step"),
      P_I32(srp_segment_options, min_pixels, 0, "min_pixels"),
      P_F64(srp_segment_options, max_size_factor, 0.5, "max_size_factor"),
      P_I32(srp_segment_options, top_k, 0, "top_k"),
      P_I32(srp_segment_options, top_k, INT32_MAX, "top_k"),
      P_F64(srp_segment_options, min_label_score, 1.0, "min_label_score"),
      P_F64(srp_segment_options, min_label_score, NAN, "min_label_score"),
      P_I32(srp_segment_options, max_proposals, 0, "max_proposals"),
      P_I32(srp_segment_options, max_proposals, 100000, "max_proposals"),
  };
  VOID(srp_segment_options_init(NULL));
  srp_segment_options_init(&o);
  FAILS(srp_detector_create_segment(g.catalog, &o, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_detector_create_segment(NULL, &o, &g_segment), SRP_E_INVALID_ARG, "catalog");
  CHECK(g_segment == NULL);
  RUN_STRUCT_SIZES("srp_detector_create_segment", call_segment_options, o);
  RUN_POKES("srp_detector_create_segment", call_segment_options, o, bad_options, SRP_E_INVALID_ARG);
  OK(srp_detector_create_segment(g.catalog, NULL, &g_segment)); /* NULL options: the defaults */
  if (!g_segment) return;
  info.struct_size = sizeof info;
  OK(srp_detector_get_info(g_segment, &info));
  CHECK(info.kind == SRP_DETECTOR_SEGMENT && info.num_templates == 0 && info.num_classes >= 1);
  FAILS(srp_detect(g_segment, g.catalog, NULL, &dets), SRP_E_INVALID_ARG, "frame");
  g_detector = g_segment; /* call_detect_frame's detector */
  RUN_POKES("srp_detect", call_detect_frame, g.frame, k_bad_frames, SRP_E_INVALID_ARG);
  g_detector = NULL;
  f = g.frame; /* any intrinsics: the proposals need no templates */
  f.intrinsics.fx = 61;
  ANY(srp_detect(g_segment, g.catalog, &f, &dets));
  srp_detections_destroy(dets);
  dets = NULL;
  ANY(srp_detect(g_segment, g.catalog, &g.frame, &dets)); /* no table in a tiny frame: NO_SOLUTION */
  FAILS(srp_detections_dropped_count(NULL, &count), SRP_E_INVALID_ARG, "detections");
  CHECK(count == 0);
  if (dets) {
    FAILS(srp_detections_dropped_count(dets, NULL), SRP_E_INVALID_ARG, "out_count");
    OK(srp_detections_dropped_count(dets, &count));
    dropped.struct_size = sizeof dropped;
    FAILS(srp_detections_get_dropped(dets, count, &dropped), SRP_E_INVALID_ARG, "index");
    FAILS(srp_detections_get_dropped(dets, SIZE_MAX, &dropped), SRP_E_INVALID_ARG, "index");
    if (count > 0) {
      FAILS(srp_detections_get_dropped(dets, 0, NULL), SRP_E_INVALID_ARG, "out");
      dropped.struct_size = 3;
      FAILS(srp_detections_get_dropped(dets, 0, &dropped), SRP_E_INVALID_ARG, "struct_size");
      dropped.struct_size = sizeof dropped;
      OK(srp_detections_get_dropped(dets, 0, &dropped));
      CHECK(dropped.reason != NULL && dropped.reason[0] != 0);
    }
    srp_detections_destroy(dets);
  }
  FAILS(srp_detections_get_dropped(NULL, 0, &dropped), SRP_E_INVALID_ARG, "detections");
  srp_detector_destroy(g_segment);
  g_segment = NULL;
}
