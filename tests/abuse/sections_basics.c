/* Abuse cases: basics, frames, catalogs and rendering (tests/c_abuse_test.c describes the suite). */
#include "abuse.h"

/* ---- basics ------------------------------------------------------------------------------------- */
static void log_sink(srp_log_level level, const char *message, void *user) {
  (void)level;
  (void)message;
  (void)user;
}

void section_basics(void) {
  VOID(srp_version());
  CHECK(srp_version_string() != NULL && srp_version_string()[0] != '\0');
  record("srp_version_string");
  CHECK(srp_status_str(INT32_MIN) != NULL && srp_status_str(INT32_MAX) != NULL && srp_status_str(1) != NULL &&
        srp_status_str(-11) != NULL);
  record("srp_status_str");
  VOID(srp_clear_error());
  CHECK(srp_last_error() != NULL && srp_last_error()[0] == '\0');
  record("srp_last_error");
  FAILS(srp_set_log_callback(log_sink, NULL, -1), SRP_E_INVALID_ARG, "min_level");
  FAILS(srp_set_log_callback(log_sink, NULL, 5), SRP_E_INVALID_ARG, "min_level");
  FAILS(srp_set_log_callback(NULL, NULL, INT32_MIN), SRP_E_INVALID_ARG, "min_level");
  OK(srp_set_log_callback(NULL, NULL, SRP_LOG_OFF)); /* clearing with a NULL fn is allowed */
}

/* ---- frames ------------------------------------------------------------------------------------- */

/* A frame claiming 100000 x 100000 pixels (and the intrinsics to match) over a small buffer. */
void huge_frame(srp_frame *f) {
  *f = g.frame;
  f->intrinsics.width = f->intrinsics.height = 100000;
  f->depth.width = f->depth.height = 100000;
  f->depth.stride_bytes = 100000 * 4;
}

static srp_status call_frame_validate(void *s) { return srp_frame_validate((const srp_frame *)s); }
srp_status call_estimate_frame(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_estimate(g.catalog, (const srp_frame *)s, &g.det, 1, 1, &g.quick, &out);
  srp_scene_destroy(out);
  return st;
}

void section_frame(void) {
  srp_frame f, u16;
  VOID(srp_frame_init(NULL));
  FAILS(srp_frame_validate(NULL), SRP_E_INVALID_ARG, "frame");
  OK(srp_frame_validate(&g.frame));
  RUN_STRUCT_SIZES("srp_frame_validate", call_frame_validate, g.frame);
  RUN_POKES("srp_frame_validate", call_frame_validate, g.frame, k_bad_frames, SRP_E_INVALID_ARG);
  huge_frame(&f);
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "size");
  /* U16 depth: the scale must be finite and > 0. */
  u16 = g.frame;
  u16.depth.format = SRP_DEPTH_U16;
  u16.depth.stride_bytes = W * 2;
  u16.depth.depth_scale = NAN;
  FAILS(srp_frame_validate(&u16), SRP_E_INVALID_ARG, "depth_scale");
  u16.depth.depth_scale = 0;
  FAILS(srp_frame_validate(&u16), SRP_E_INVALID_ARG, "depth_scale");
  u16.depth.depth_scale = -0.001;
  FAILS(srp_frame_validate(&u16), SRP_E_INVALID_ARG, "depth_scale");
  u16.depth.depth_scale = INFINITY;
  FAILS(srp_frame_validate(&u16), SRP_E_INVALID_ARG, "depth_scale");
  u16.depth.depth_scale = 0.001;
  u16.depth.stride_bytes = W * 2 - 1;
  FAILS(srp_frame_validate(&u16), SRP_E_INVALID_ARG, "stride_bytes");
  /* Colour: format, stride, size. */
  f = g.frame;
  f.color.data = g.rgb;
  f.color.width = W;
  f.color.height = H;
  f.color.stride_bytes = W * 3;
  f.color.format = SRP_PIXEL_RGB8;
  OK(srp_frame_validate(&f));
  f.color.format = 2;
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "color.format");
  f.color.format = SRP_PIXEL_BGR8;
  f.color.stride_bytes = W * 3 - 1;
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "stride_bytes");
  f.color.stride_bytes = W * 3;
  f.color.width = W / 2;
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "color");
  f.color.width = 100000;
  f.color.height = 100000;
  f.color.stride_bytes = 300000;
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "size");
  f.color.width = 0;
  f.color.height = 0;
  FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "size");
  /* The table pose. */
  {
    size_t i;
    for (i = 0; i < COUNT(k_bad_poses); ++i) {
      f = g.frame;
      f.has_camera_from_table = 1;
      apply_poke(&f.camera_from_table, &k_bad_poses[i]);
      FAILS(srp_frame_validate(&f), SRP_E_INVALID_ARG, "camera_from_table");
    }
  }
}

/* ---- catalogs ----------------------------------------------------------------------------------- */
static srp_status call_catalog_load_options(void *s) {
  srp_catalog *c = NULL;
  srp_status st = srp_catalog_load("does-not-matter.json", (const srp_catalog_options *)s, &c);
  srp_catalog_destroy(c);
  return st;
}
static srp_status call_object_info(void *s) { return srp_catalog_object_info(g.catalog, 0, (srp_object_info *)s); }

void section_catalog(void) {
  srp_catalog *c = (srp_catalog *)&g; /* a non-NULL garbage value that must be reset to NULL */
  srp_catalog_options options;
  srp_object_info info;
  srp_pose pose;
  int32_t n = 0, index = 0;
  char path[4096];
  static const poke bad_options[] = {
      P_I32(srp_catalog_options, lod_triangles[0], -1, "lod_triangles[0]"),
      P_I32(srp_catalog_options, lod_triangles[3], INT32_MIN, "lod_triangles[3]"),
      P_I32(srp_catalog_options, lod_triangles[1], INT32_MAX, "lod_triangles[1]"),
  };

  VOID(srp_catalog_options_init(NULL));
  VOID(srp_catalog_destroy(NULL));
  srp_catalog_options_init(&options);
  FAILS(srp_catalog_load(NULL, NULL, &c), SRP_E_INVALID_ARG, "path");
  CHECK(c == NULL);
  FAILS(srp_catalog_load("x.json", NULL, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_catalog_load("", NULL, &c), SRP_E_INVALID_ARG, "empty");
  FAILS(srp_catalog_load("/nonexistent/dir/catalog.json", &options, &c), SRP_E_NOT_FOUND, "/nonexistent");
  RUN_STRUCT_SIZES("srp_catalog_load", call_catalog_load_options, options);
  RUN_POKES("srp_catalog_load", call_catalog_load_options, options, bad_options, SRP_E_INVALID_ARG);
  snprintf(path, sizeof path, "%s/empty.json", g.dir);
  CHECK(write_file(path, ""));
  FAILS(srp_catalog_load(path, NULL, &c), SRP_E_FORMAT, "empty.json");
  snprintf(path, sizeof path, "%s/notjson.json", g.dir);
  CHECK(write_file(path, "{\"objects\": [ {\"id\": 1, \"name\": "));
  FAILS(srp_catalog_load(path, NULL, &c), SRP_E_FORMAT, "notjson.json");
  snprintf(path, sizeof path, "%s/badmesh.json", g.dir);
  CHECK(write_file(path, "{\"objects\": [{\"id\": 1, \"name\": \"x\", \"mesh\": \"missing.ply\"}]}"));
  ANY(srp_catalog_load(path, NULL, &c)); /* NOT_FOUND or FORMAT: the mesh is missing */
  CHECK(c == NULL);
  snprintf(path, sizeof path, "%s/nanscale.json", g.dir);
  CHECK(write_file(path, "{\"objects\": [{\"id\": 1, \"name\": \"x\", \"mesh\": \"tableware/box.ply\", "
                         "\"unit_scale\": 1e999}]}"));
  ANY(srp_catalog_load(path, NULL, &c));
  srp_catalog_destroy(c);
  c = NULL;
  /* A folder that is neither a catalog JSON nor a BOP models folder. */
  FAILS(srp_catalog_load(g.dir, NULL, &c), SRP_E_NOT_FOUND, "models_info.json");
  CHECK(c == NULL);

  FAILS(srp_tableware_write(NULL, &c), SRP_E_INVALID_ARG, "directory");
  CHECK(c == NULL);
  snprintf(path, sizeof path, "%s/empty.json/sub", g.dir); /* under a regular file */
  FAILS(srp_tableware_write(path, NULL), SRP_E_IO, "empty.json");

  FAILS(srp_catalog_count(NULL, &n), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_catalog_count(g.catalog, NULL), SRP_E_INVALID_ARG, "out_count");
  FAILS(srp_catalog_find(NULL, 1, &index), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_catalog_find(g.catalog, 1, NULL), SRP_E_INVALID_ARG, "out_index");
  FAILS(srp_catalog_find(g.catalog, 4242, &index), SRP_E_NOT_FOUND, "4242");
  FAILS(srp_catalog_find(g.catalog, INT32_MIN, &index), SRP_E_NOT_FOUND, "object_id");

  info.struct_size = sizeof info;
  FAILS(srp_catalog_object_info(NULL, 0, &info), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_catalog_object_info(g.catalog, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_catalog_object_info(g.catalog, -1, &info), SRP_E_INVALID_ARG, "index");
  FAILS(srp_catalog_object_info(g.catalog, INT32_MAX, &info), SRP_E_INVALID_ARG, "index");
  FAILS(srp_catalog_object_info(g.catalog, INT32_MIN, &info), SRP_E_INVALID_ARG, "index");
  RUN_STRUCT_SIZES("srp_catalog_object_info", call_object_info, info);

  FAILS(srp_catalog_grasp(NULL, 0, 0, &pose), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_catalog_grasp(g.catalog, 0, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_catalog_grasp(g.catalog, -1, 0, &pose), SRP_E_INVALID_ARG, "index");
  FAILS(srp_catalog_grasp(g.catalog, 0, -1, &pose), SRP_E_INVALID_ARG, "grasp_index");
  FAILS(srp_catalog_grasp(g.catalog, 0, INT32_MAX, &pose), SRP_E_INVALID_ARG, "grasp_index");
  FAILS(srp_catalog_symmetry(NULL, 0, 0, &pose), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_catalog_symmetry(g.catalog, 0, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_catalog_symmetry(g.catalog, INT32_MAX, 0, &pose), SRP_E_INVALID_ARG, "index");
  FAILS(srp_catalog_symmetry(g.catalog, 0, -1, &pose), SRP_E_INVALID_ARG, "symmetry_index");
  FAILS(srp_catalog_symmetry(g.catalog, 0, INT32_MAX, &pose), SRP_E_INVALID_ARG, "symmetry_index");
}

/* ---- rendering ---------------------------------------------------------------------------------- */
static srp_status call_render_options(void *s) {
  return srp_render(g.catalog, &g.k, &g.placement, 1, (const srp_render_options *)s, &g.out);
}
static srp_status call_render_intrinsics(void *s) {
  /* A resampled output keeps the buffers large enough for any input size. */
  srp_render_options o;
  srp_render_options_init(&o);
  o.out_width = W;
  o.out_height = H;
  return srp_render(g.catalog, (const srp_intrinsics *)s, &g.placement, 1, &o, &g.out);
}
static srp_status call_render_pose(void *s) {
  srp_placement p;
  p.object_id = 7;
  memcpy(&p.camera_from_object, s, sizeof p.camera_from_object);
  return srp_render(g.catalog, &g.k, &p, 1, NULL, &g.out);
}

void section_render(void) {
  srp_render_options options;
  srp_render_output out;
  srp_placement p;
  srp_intrinsics k;
  static const poke bad_options[] = {
      P_I32(srp_render_options, backend, 2, "backend"),
      P_I32(srp_render_options, backend, -1, "backend"),
      P_I32(srp_render_options, lod, -1, "lod"),
      P_I32(srp_render_options, threads, -1, "threads"),
      P_I32(srp_render_options, threads, 100000, "threads"),
      P_I32(srp_render_options, roi_x, -1, "roi"),
      P_I32(srp_render_options, roi_width, W + 1, "roi"),
      P_I32(srp_render_options, roi_width, -3, "roi"),
      P_I32(srp_render_options, roi_height, INT32_MAX, "roi"),
      P_I32(srp_render_options, roi_y, INT32_MAX, "roi"),
      P_I32(srp_render_options, out_width, -1, "out_width"),
      P_I32(srp_render_options, out_width, 100000, "out_width"),
      P_I32(srp_render_options, out_height, INT32_MIN, "out_height"),
  };

  VOID(srp_render_options_init(NULL));
  srp_render_options_init(&options);
  OK(srp_render(g.catalog, &g.k, &g.placement, 1, &options, &g.out));
  OK(srp_render(g.catalog, &g.k, NULL, 0, NULL, &g.out)); /* an empty render */
  FAILS(srp_render(NULL, &g.k, &g.placement, 1, NULL, &g.out), SRP_E_INVALID_ARG, "catalog");
  FAILS(srp_render(g.catalog, NULL, &g.placement, 1, NULL, &g.out), SRP_E_INVALID_ARG, "intrinsics");
  FAILS(srp_render(g.catalog, &g.k, NULL, 1, NULL, &g.out), SRP_E_INVALID_ARG, "placements");
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, NULL, NULL), SRP_E_INVALID_ARG, "output");
  FAILS(srp_render(g.catalog, &g.k, &g.placement, SIZE_MAX, NULL, &g.out), SRP_E_INVALID_ARG, "count");
  RUN_STRUCT_SIZES("srp_render", call_render_options, options);
  RUN_POKES("srp_render", call_render_options, options, bad_options, SRP_E_INVALID_ARG);
  RUN_POKES("srp_render", call_render_intrinsics, g.k, k_bad_intrinsics, SRP_E_INVALID_ARG);
  RUN_ANY("srp_render", call_render_intrinsics, g.k, k_huge_intrinsics);
  RUN_POKES("srp_render", call_render_pose, g.placement.camera_from_object, k_bad_poses, SRP_E_INVALID_ARG);
  RUN_ANY("srp_render", call_render_pose, g.placement.camera_from_object, k_huge_poses);
  p = g.placement;
  p.object_id = 4242;
  FAILS(srp_render(g.catalog, &g.k, &p, 1, NULL, &g.out), SRP_E_NOT_FOUND, "4242");
  /* Outputs: none, short capacities, huge claimed images. */
  out = g.out;
  out.depth = NULL;
  out.labels = NULL;
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, NULL, &out), SRP_E_INVALID_ARG, "both NULL");
  out = g.out;
  out.depth_capacity = W * H - 1;
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, NULL, &out), SRP_E_BUFFER_TOO_SMALL, "depth_capacity");
  out = g.out;
  out.labels_capacity = 0;
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, NULL, &out), SRP_E_BUFFER_TOO_SMALL, "labels_capacity");
  k = g.k;
  k.width = k.height = 100000;
  FAILS(srp_render(g.catalog, &k, &g.placement, 1, NULL, &g.out), SRP_E_INVALID_ARG, "size");
  k.width = k.height = 16384; /* the largest image: the capacities are far too small */
  FAILS(srp_render(g.catalog, &k, &g.placement, 1, NULL, &g.out), SRP_E_BUFFER_TOO_SMALL, "capacity");
  k.width = k.height = 0;
  FAILS(srp_render(g.catalog, &k, &g.placement, 1, NULL, &g.out), SRP_E_INVALID_ARG, "size");
  /* A background with NaN, inf and negative depths is treated as "nothing there". */
  {
    static float background[W * H];
    int i;
    for (i = 0; i < W * H; ++i) background[i] = (i % 3 == 0) ? NAN : (i % 3 == 1) ? INFINITY : -1.0f;
    out = g.out;
    out.background_depth = background;
    OK(srp_render(g.catalog, &g.k, &g.placement, 1, NULL, &out));
  }
  /* The OSMesa backend sees the same bad input. */
  srp_render_options_init(&options);
  options.backend = SRP_RENDER_OSMESA;
  p = g.placement;
  p.camera_from_object.p[2] = NAN;
  FAILS(srp_render(g.catalog, &g.k, &p, 1, &options, &g.out), SRP_E_INVALID_ARG, "p[2]");
}

/* ---- the struct_size contract (top of srp.h) ---------------------------------------------------- */
/* A struct from a newer header than the library's (struct_size larger than the library's sizeof,
 * the extra bytes zero as a newer _init() would leave them) is rejected, not read in part: a field
 * the caller set there would otherwise be ignored without a word. The message names the size the
 * library expects, and a rejected out-struct is left as the caller filled it. This library's own
 * sizes are accepted, in and out. */
void section_struct_size(void) {
  struct {
    srp_render_options options;
    unsigned char newer[32];
  } in;
  struct {
    srp_object_info info;
    unsigned char newer[32];
  } out;
  char expected[32];
  snprintf(expected, sizeof expected, "expected %u", (unsigned)sizeof(srp_render_options));

  memset(&in, 0, sizeof in);
  srp_render_options_init(&in.options);
  OK(srp_render(g.catalog, &g.k, &g.placement, 1, &in.options, &g.out));
  in.options.struct_size = (uint32_t)sizeof in;
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, &in.options, &g.out), SRP_E_INVALID_ARG, expected);
  FAILS(srp_render(g.catalog, &g.k, &g.placement, 1, &in.options, &g.out), SRP_E_INVALID_ARG, "options->struct_size");

  memset(&out, 0xAB, sizeof out);
  out.info.struct_size = (uint32_t)sizeof out;
  snprintf(expected, sizeof expected, "expected %u", (unsigned)sizeof(srp_object_info));
  FAILS(srp_catalog_object_info(g.catalog, 0, &out.info), SRP_E_INVALID_ARG, expected);
  CHECK(out.info.struct_size == (uint32_t)sizeof out);
  CHECK(out.info.id == (int32_t)0xABABABAB);
  CHECK(out.newer[0] == 0xAB && out.newer[sizeof out.newer - 1] == 0xAB);
  out.info.struct_size = (uint32_t)sizeof out.info;
  OK(srp_catalog_object_info(g.catalog, 0, &out.info));
  CHECK(out.info.struct_size == (uint32_t)sizeof out.info);
  CHECK(out.newer[0] == 0xAB); /* nothing written past the caller's struct_size */
}
