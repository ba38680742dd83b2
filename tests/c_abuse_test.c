/* The C ABI abused from C: every public function of srp.h called with NULL for each pointer, wrong
 * struct_size values, out-of-range enums, NaN/inf/huge numbers, impossible images and strides, and
 * destroy(NULL). Each failing call must return its documented status (never SRP_OK, never
 * SRP_E_INTERNAL) with an srp_last_error() that starts with the function's name and names the
 * argument. Huge-but-finite inputs may succeed or fail, but must not crash (the sanitizer build runs
 * this too).
 *
 * Layout: fixtures (a catalog, scenes, a graph, a domain, a plan, an estimated scene), then one
 * section per header area, each a list of FAILS/OK/ANY lines or a table of field pokes applied to a
 * valid options struct or frame. At the end every SRP_API function of the header must have been
 * called at least once here: a new entry point without abuse cases fails this test (add a section).
 *
 * argv[1]: a scratch directory. Prints "N passed, N failed". */
#include <srp/srp.h>

#include "c_check.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef SRP_PUBLIC_HEADER
#error "SRP_PUBLIC_HEADER (the path of include/srp/srp.h) must be defined by the build"
#endif
#ifndef SRP_DATA_DIR
#error "SRP_DATA_DIR (the repository's data/ folder) must be defined by the build"
#endif

/* ---- recording which functions were called ---------------------------------------------------- */
#define MAX_FUNCTIONS 1024
static char g_called[MAX_FUNCTIONS][64];
static int g_num_called = 0;

/* Records the function named at the start of `text` ("srp_x(a, b)" or "srp_x"). */
static void record(const char *text) {
  size_t n = strcspn(text, "( ");
  int i;
  if (n == 0 || n >= sizeof g_called[0]) return;
  for (i = 0; i < g_num_called; ++i)
    if (strlen(g_called[i]) == n && strncmp(g_called[i], text, n) == 0) return;
  if (g_num_called < MAX_FUNCTIONS) {
    memcpy(g_called[g_num_called], text, n);
    g_called[g_num_called][n] = '\0';
    ++g_num_called;
  }
}

static int is_documented_failure(srp_status s) { return s <= SRP_E_INVALID_ARG && s > SRP_E_INTERNAL; }

/* The message must start with "function:" (the guard's prefix) and contain needle. */
static int message_ok(const char *function_text, const char *needle) {
  const char *msg = srp_last_error();
  size_t n = strcspn(function_text, "( ");
  return msg != NULL && msg[0] != '\0' && strncmp(msg, function_text, n) == 0 && msg[n] == ':' &&
         strstr(msg, needle) != NULL;
}

static void expect_fails(srp_status got, srp_status want, const char *needle, const char *text, const char *file,
                         int line) {
  record(text);
  if (got == want && message_ok(text, needle)) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "%s:%d: %s returned %d (%s), message '%s'; wanted %d (%s) mentioning '%s'\n", file, line, text,
            (int)got, srp_status_str(got), srp_last_error(), (int)want, srp_status_str(want), needle);
  }
}

static void expect_any(srp_status got, const char *text, const char *file, int line) {
  record(text);
  if (got == SRP_OK || (is_documented_failure(got) && message_ok(text, ""))) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "%s:%d: %s returned %d (%s), message '%s'; wanted SRP_OK or a documented failure\n", file, line,
            text, (int)got, srp_status_str(got), srp_last_error());
  }
}

static void expect_ok(srp_status got, const char *text, const char *file, int line) {
  record(text);
  if (got == SRP_OK) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "%s:%d: %s returned %d (%s): %s\n", file, line, text, (int)got, srp_status_str(got),
            srp_last_error());
  }
}

/* FAILS: the call returns `status` and the message names the function and mentions `needle`.
 * ANY: SRP_OK or a documented failure with a message (no crash, no SRP_E_INTERNAL).
 * OK: SRP_OK. VOID: a call without a status (init functions, destroy(NULL)): it must not crash. */
#define FAILS(call, status, needle) \
  expect_fails((srp_clear_error(), (call)), (status), (needle), #call, __FILE__, __LINE__)
#define ANY(call) expect_any((srp_clear_error(), (call)), #call, __FILE__, __LINE__)
#define OK(call) expect_ok((srp_clear_error(), (call)), #call, __FILE__, __LINE__)
#define VOID(call) \
  do {             \
    call;          \
    record(#call); \
    ++g_passed;    \
  } while (0)

/* ---- field pokes: one bad value written into an otherwise valid struct ------------------------- */
typedef enum { F_I32, F_U32, F_I64, F_F64, F_PTR_NULL } field_type;
typedef struct {
  const char *what; /* printed on failure */
  size_t offset;
  field_type type;
  long long ival; /* F_I32, F_U32, F_I64 */
  double dval;    /* F_F64 */
  const char *needle;
} poke;
#define P_I32(T, field, v, needle) {#field " = " #v, offsetof(T, field), F_I32, (long long)(v), 0.0, needle}
#define P_U32(T, field, v, needle) {#field " = " #v, offsetof(T, field), F_U32, (long long)(v), 0.0, needle}
#define P_I64(T, field, v, needle) {#field " = " #v, offsetof(T, field), F_I64, (long long)(v), 0.0, needle}
#define P_F64(T, field, v, needle) {#field " = " #v, offsetof(T, field), F_F64, 0, (double)(v), needle}
#define P_NULL(T, field, needle) {#field " = NULL", offsetof(T, field), F_PTR_NULL, 0, 0.0, needle}
#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static void apply_poke(void *base, const poke *p) {
  char *at = (char *)base + p->offset;
  switch (p->type) {
    case F_I32: {
      int32_t v = (int32_t)p->ival;
      memcpy(at, &v, sizeof v);
      break;
    }
    case F_U32: {
      uint32_t v = (uint32_t)p->ival;
      memcpy(at, &v, sizeof v);
      break;
    }
    case F_I64: {
      int64_t v = (int64_t)p->ival;
      memcpy(at, &v, sizeof v);
      break;
    }
    case F_F64: memcpy(at, &p->dval, sizeof p->dval); break;
    case F_PTR_NULL: {
      const void *v = NULL;
      memcpy(at, &v, sizeof v);
      break;
    }
  }
}

/* A call taking a prepared struct (options, a frame, an out-struct). */
typedef srp_status (*struct_call)(void *s);

/* Storage for poked structs: big enough and aligned for every struct of the header. */
typedef union {
  srp_frame frame;
  srp_render_options render;
  srp_estimate_options estimate;
  srp_plan_options plan;
  srp_scene_graph_options graph;
  srp_catalog_options catalog;
  srp_object_info object_info;
  srp_graph_node node;
  srp_plan_action action;
  srp_plan_stats stats;
  srp_estimate_info estimate_info;
  srp_intrinsics intrinsics;
  srp_pose pose;
  srp_detection detection;
  srp_detector_options detector;
  srp_detector_info detector_info;
  unsigned char bytes[2048];
  long double align_;
} any_struct;

/* For each poke: copy `valid` (size bytes), apply the poke, run; the call must fail with `status`
 * and name the function and the poke's needle. */
static void run_pokes(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes,
                      size_t n, srp_status status, const char *file, int line) {
  size_t i;
  record(function);
  for (i = 0; i < n; ++i) {
    any_struct s;
    srp_status got;
    memset(&s, 0, sizeof s);
    memcpy(&s, valid, size);
    apply_poke(&s, &pokes[i]);
    srp_clear_error();
    got = call(&s);
    if (got == status && message_ok(function, pokes[i].needle)) {
      ++g_passed;
    } else {
      ++g_failed;
      fprintf(stderr, "%s:%d: %s with %s returned %d (%s), message '%s'; wanted %d mentioning '%s'\n", file, line,
              function, pokes[i].what, (int)got, srp_status_str(got), srp_last_error(), (int)status,
              pokes[i].needle);
    }
  }
}
#define RUN_POKES(function, call, valid, pokes, status) \
  run_pokes(function, call, &(valid), sizeof(valid), pokes, COUNT(pokes), status, __FILE__, __LINE__)

/* Every versioned struct: struct_size 0, 1, too small by one, too large by one and by a lot. */
static void run_struct_sizes(const char *function, struct_call call, const void *valid, size_t size, const char *file,
                             int line) {
  const long long sizes[] = {0, 1, 3, (long long)size - 1, (long long)size + 1, (long long)size + 64, 0xffffffffLL};
  poke pokes[COUNT(sizes)];
  size_t i;
  for (i = 0; i < COUNT(sizes); ++i) {
    pokes[i].what = "struct_size";
    pokes[i].offset = 0;
    pokes[i].type = F_U32;
    pokes[i].ival = sizes[i];
    pokes[i].dval = 0;
    pokes[i].needle = "struct_size";
  }
  run_pokes(function, call, valid, size, pokes, COUNT(sizes), SRP_E_INVALID_ARG, file, line);
}
#define RUN_STRUCT_SIZES(function, call, valid) run_struct_sizes(function, call, &(valid), sizeof(valid), __FILE__, __LINE__)

/* ---- fixtures ----------------------------------------------------------------------------------- */
enum { W = 64, H = 48 };
static struct {
  const char *dir;
  srp_catalog *catalog;
  srp_scene *init, *goal, *empty, *estimated;
  srp_scene_graph *graph;
  srp_domain *domain;
  srp_task_plan *plan;
  srp_intrinsics k;
  srp_placement placement;
  float depth[W * H];
  int32_t labels[W * H];
  uint8_t rgb[W * H * 3];
  srp_render_output out;
  srp_frame frame; /* valid: the rendered depth as F32 */
  srp_detection det;
  srp_estimate_options quick; /* small particle counts */
} g;

static int make_fixtures(void) {
  char path[4096];
  int x0, y0, x1, y1, box[4];
  snprintf(path, sizeof path, "%s/tableware", g.dir);
  if (srp_tableware_write(path, &g.catalog) != SRP_OK) return 0;
  if (srp_scene_load_json(SRP_DATA_DIR "/tray_init.json", &g.init) != SRP_OK) return 0;
  if (srp_scene_load_json(SRP_DATA_DIR "/tray_goal.json", &g.goal) != SRP_OK) return 0;
  if (srp_scene_create(NULL, NULL, NULL, 0, &g.empty) != SRP_OK) return 0;
  if (srp_scene_graph_build(g.catalog, g.init, NULL, &g.graph) != SRP_OK) return 0;
  if (srp_domain_default(&g.domain) != SRP_OK) return 0;
  if (srp_plan(g.catalog, g.init, g.goal, NULL, NULL, &g.plan) != SRP_OK) return 0;

  g.k.fx = g.k.fy = 60;
  g.k.cx = (W - 1) / 2.0;
  g.k.cy = (H - 1) / 2.0;
  g.k.width = W;
  g.k.height = H;
  g.placement.object_id = 7; /* the box */
  g.placement.camera_from_object = pose_at(0, 0, 0.6);
  memset(&g.out, 0, sizeof g.out);
  g.out.depth = g.depth;
  g.out.depth_capacity = W * H;
  g.out.labels = g.labels;
  g.out.labels_capacity = W * H;
  if (srp_render(g.catalog, &g.k, &g.placement, 1, NULL, &g.out) != SRP_OK) return 0;
  if (!label_box(g.labels, W, H, 0, box)) return 0;
  x0 = box[0], y0 = box[1], x1 = box[2], y1 = box[3];
  float_depth_frame(&g.frame, &g.k, g.depth);
  memset(g.rgb, 128, sizeof g.rgb);
  memset(&g.det, 0, sizeof g.det);
  g.det.x = x0 - 2;
  g.det.y = y0 - 2;
  g.det.width = x1 - x0 + 5;
  g.det.height = y1 - y0 + 5;
  g.det.label = 7;
  g.det.score = 0.9;
  srp_estimate_options_init(&g.quick);
  g.quick.particles = 8;
  g.quick.iterations = 4;
  g.quick.threads = 1;
  if (srp_estimate(g.catalog, &g.frame, &g.det, 1, 1, &g.quick, &g.estimated) != SRP_OK) return 0;
  return 1;
}

static void free_fixtures(void) {
  srp_scene_destroy(g.init);
  srp_scene_destroy(g.goal);
  srp_scene_destroy(g.empty);
  srp_scene_destroy(g.estimated);
  srp_scene_graph_destroy(g.graph);
  srp_domain_destroy(g.domain);
  srp_task_plan_destroy(g.plan);
  srp_catalog_destroy(g.catalog);
}

/* ---- shared tables: intrinsics and poses ------------------------------------------------------- */
static const poke k_bad_intrinsics[] = {
    P_F64(srp_intrinsics, fx, NAN, "fx"),          P_F64(srp_intrinsics, fy, INFINITY, "fy"),
    P_F64(srp_intrinsics, cx, NAN, "cx"),          P_F64(srp_intrinsics, cy, -INFINITY, "cy"),
    P_F64(srp_intrinsics, fx, 0.0, "focal"),       P_F64(srp_intrinsics, fy, -1.0, "focal"),
    P_I32(srp_intrinsics, width, 0, "size"),       P_I32(srp_intrinsics, height, -1, "size"),
    P_I32(srp_intrinsics, width, 100000, "size"),  P_I32(srp_intrinsics, height, 100000, "size"),
    P_I32(srp_intrinsics, width, INT32_MIN, "size"),
};
/* Finite but absurd: these may succeed or fail, never crash. */
static const poke k_huge_intrinsics[] = {
    P_F64(srp_intrinsics, fx, 1e300, ""),   P_F64(srp_intrinsics, fy, 1e-300, ""), P_F64(srp_intrinsics, cx, 1e300, ""),
    P_F64(srp_intrinsics, cy, -1e300, ""),  P_F64(srp_intrinsics, fx, DBL_MAX, ""), P_F64(srp_intrinsics, fx, DBL_MIN, ""),
    P_I32(srp_intrinsics, width, 16384, ""),
};
static const poke k_bad_poses[] = {
    P_F64(srp_pose, p[0], NAN, "p[0]"),      P_F64(srp_pose, p[1], INFINITY, "p[1]"), P_F64(srp_pose, p[2], -INFINITY, "p[2]"),
    P_F64(srp_pose, q[0], NAN, "q[0]"),      P_F64(srp_pose, q[3], INFINITY, "q[3]"), P_F64(srp_pose, q[0], 0.0, "norm"),
    P_F64(srp_pose, q[0], 1e-9, "norm"),
};
static const poke k_huge_poses[] = {
    P_F64(srp_pose, p[0], 1e300, ""), P_F64(srp_pose, p[2], -1e300, ""), P_F64(srp_pose, p[2], DBL_MAX, ""),
    P_F64(srp_pose, q[0], 1e300, ""), P_F64(srp_pose, q[0], DBL_MAX, ""), P_F64(srp_pose, q[0], 1e-5, ""),
    P_F64(srp_pose, p[2], 1e-300, ""),
};

/* Applies each huge poke; the call must give SRP_OK or a documented failure. */
static void run_any(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes,
                    size_t n, const char *file, int line) {
  size_t i;
  record(function);
  for (i = 0; i < n; ++i) {
    any_struct s;
    srp_status got;
    memset(&s, 0, sizeof s);
    memcpy(&s, valid, size);
    apply_poke(&s, &pokes[i]);
    srp_clear_error();
    got = call(&s);
    if (got == SRP_OK || (is_documented_failure(got) && message_ok(function, ""))) {
      ++g_passed;
    } else {
      ++g_failed;
      fprintf(stderr, "%s:%d: %s with %s returned %d (%s), message '%s'\n", file, line, function, pokes[i].what,
              (int)got, srp_status_str(got), srp_last_error());
    }
  }
}
#define RUN_ANY(function, call, valid, pokes) \
  run_any(function, call, &(valid), sizeof(valid), pokes, COUNT(pokes), __FILE__, __LINE__)

/* ---- basics ------------------------------------------------------------------------------------- */
static void log_sink(srp_log_level level, const char *message, void *user) {
  (void)level;
  (void)message;
  (void)user;
}

static void section_basics(void) {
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
static const poke k_bad_frames[] = {
    P_F64(srp_frame, intrinsics.fx, NAN, "fx"),
    P_F64(srp_frame, intrinsics.cy, INFINITY, "cy"),
    P_F64(srp_frame, intrinsics.fy, 0.0, "focal"),
    P_I32(srp_frame, intrinsics.width, 0, "size"),
    P_NULL(srp_frame, depth.data, "depth.data"),
    P_I32(srp_frame, depth.format, 7, "format"),
    P_I32(srp_frame, depth.format, -1, "format"),
    P_I32(srp_frame, depth.width, 0, "size"),
    P_I32(srp_frame, depth.height, 0, "size"),
    P_I32(srp_frame, depth.width, -5, "size"),
    P_I32(srp_frame, depth.stride_bytes, W * 4 - 1, "stride_bytes"),
    P_I32(srp_frame, depth.stride_bytes, 0, "stride_bytes"),
    P_I32(srp_frame, depth.stride_bytes, -W * 4, "stride_bytes"),
    P_I32(srp_frame, depth.width, W - 1, "intrinsics"), /* depth and intrinsics disagree */
    P_I32(srp_frame, has_camera_from_table, 2, "has_camera_from_table"),
    P_I32(srp_frame, has_camera_from_table, -1, "has_camera_from_table"),
};

/* A frame claiming 100000 x 100000 pixels (and the intrinsics to match) over a small buffer. */
static void huge_frame(srp_frame *f) {
  *f = g.frame;
  f->intrinsics.width = f->intrinsics.height = 100000;
  f->depth.width = f->depth.height = 100000;
  f->depth.stride_bytes = 100000 * 4;
}

static srp_status call_frame_validate(void *s) { return srp_frame_validate((const srp_frame *)s); }
static srp_status call_estimate_frame(void *s) {
  srp_scene *out = NULL;
  srp_status st = srp_estimate(g.catalog, (const srp_frame *)s, &g.det, 1, 1, &g.quick, &out);
  srp_scene_destroy(out);
  return st;
}

static void section_frame(void) {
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

static int write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  if (!f) return 0;
  fputs(text, f);
  return fclose(f) == 0;
}

static void section_catalog(void) {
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

static void section_render(void) {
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

static void section_scene(void) {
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

static void section_graph(void) {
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

static void section_plan(void) {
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
      P_I32(srp_plan_options, planner, 3, "planner"),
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

static void section_estimate(void) {
  srp_scene *s = (srp_scene *)&g;
  srp_estimate_info info;
  srp_detection det;
  srp_frame f;
  double ll = 0;
  const int32_t ids[2] = {7, 4};
  const double scores[2] = {0.5, NAN};
  static const poke bad_options[] = {
      P_I32(srp_estimate_options, mode, 2, "mode"),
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
}

/* ---- robots, motion of plans, execution, the simulated robot ------------------------------------ */
static srp_robot *g_robot = NULL;
static int32_t g_robot_dof = 0;

static srp_status call_robot_info(void *s) { return srp_robot_get_info(g_robot, (srp_robot_info *)s); }
static srp_status call_robot_joint(void *s) { return srp_robot_joint(g_robot, 0, (srp_joint_info *)s); }
static srp_status call_plan_robot_options(void *s) {
  srp_task_plan *out = NULL;
  srp_plan_options *o = (srp_plan_options *)s;
  srp_status st;
  o->robot = g_robot;
  st = srp_plan(g.catalog, g.init, g.goal, NULL, o, &out);
  srp_task_plan_destroy(out);
  return st;
}
static srp_status call_sim_options(void *s) {
  srp_sim_robot *out = NULL;
  srp_status st = srp_sim_robot_create(g.catalog, g_robot, g.init, (const srp_sim_options *)s, &out);
  srp_sim_robot_destroy(out);
  return st;
}
static srp_status call_ik_pose(void *s) {
  double q[64];
  return srp_robot_ik(g_robot, (const srp_pose *)s, NULL, g_robot_dof, q);
}
static int32_t fake_trajectory(void *user, int32_t n, int32_t dof, const double *t, const double *p, const double *v) {
  (void)user, (void)n, (void)dof, (void)t, (void)p, (void)v;
  return 0;
}
static int32_t fake_gripper(void *user, double opening, int32_t close) {
  (void)user, (void)opening, (void)close;
  return 0;
}

static void section_robot(void) {
  srp_robot *r = (srp_robot *)&g;
  srp_robot_info info;
  srp_joint_info joint;
  srp_pose pose;
  srp_plan_options options;
  srp_action_motion motion;
  srp_motion_segment segment;
  srp_controller controller;
  srp_execute_options exec_options;
  srp_execution_report *report = (srp_execution_report *)&g;
  srp_execution_summary summary;
  srp_execution_step step;
  srp_sim_options sim_options;
  srp_sim_robot *sim = (srp_sim_robot *)&g;
  srp_scene *scene = (srp_scene *)&g;
  srp_task_plan *tp = (srp_task_plan *)&g;
  double q[64], times[4];
  int32_t n = 0, i;
  char path[4096];
  static const poke bad_motion_options[] = {
      P_I32(srp_plan_options, use_table_from_base, 2, "use_table_from_base"),
      P_F64(srp_plan_options, table_size_x, NAN, "table_size_x"),
      P_F64(srp_plan_options, table_size_y, -1.0, "table_size"),
      P_F64(srp_plan_options, velocity_scale, 0.0, "velocity_scale"),
      P_F64(srp_plan_options, velocity_scale, 1.5, "velocity_scale"),
      P_F64(srp_plan_options, velocity_scale, INFINITY, "velocity_scale"),
      P_F64(srp_plan_options, motion_time_limit_s, NAN, "motion_time_limit_s"),
      P_F64(srp_plan_options, motion_time_limit_s, 0.0, "motion_time_limit_s"),
      P_I32(srp_plan_options, max_replans, -1, "max_replans"),
  };
  static const poke bad_sim_options[] = {
      P_I32(srp_sim_options, sensor_noise, 2, "sensor_noise"),
      P_I32(srp_sim_options, fail_trajectory, -2, "fail_trajectory"),
      P_F64(srp_sim_options, table_size_x, NAN, "table_size_x"),
      P_F64(srp_sim_options, table_size_y, 0.0, "table_size"),
  };

  VOID(srp_robot_destroy(NULL));
  FAILS(srp_robot_load(NULL, &r), SRP_E_INVALID_ARG, "config_path");
  CHECK(r == NULL);
  FAILS(srp_robot_load(SRP_DATA_DIR "/robots/fetch_like.robot.json", NULL), SRP_E_INVALID_ARG, "out");
  /* srp.h documents SRP_E_IO here (catalogs, scenes and domains say SRP_E_NOT_FOUND). */
  FAILS(srp_robot_load("/nonexistent/robot.json", &r), SRP_E_IO, "/nonexistent/robot.json");
  snprintf(path, sizeof path, "%s/bad_robot.json", g.dir);
  CHECK(write_file(path, "{\"urdf\": 1e999"));
  FAILS(srp_robot_load(path, &r), SRP_E_FORMAT, "bad_robot.json");
  CHECK(write_file(path, "{\"urdf\": \"missing.urdf\"}"));
  ANY(srp_robot_load(path, &r));
  srp_robot_destroy(r);
  r = NULL;
  if (srp_robot_load(SRP_DATA_DIR "/robots/fetch_like.robot.json", &g_robot) != SRP_OK) {
    fprintf(stderr, "c_abuse_test: robot: %s\n", srp_last_error());
    ++g_failed;
    return;
  }
  info.struct_size = sizeof info;
  OK(srp_robot_get_info(g_robot, &info));
  g_robot_dof = info.dof;
  CHECK(g_robot_dof > 0 && g_robot_dof <= 64);
  FAILS(srp_robot_get_info(NULL, &info), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_get_info(g_robot, NULL), SRP_E_INVALID_ARG, "out");
  RUN_STRUCT_SIZES("srp_robot_get_info", call_robot_info, info);
  joint.struct_size = sizeof joint;
  FAILS(srp_robot_joint(NULL, 0, &joint), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_joint(g_robot, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_robot_joint(g_robot, -1, &joint), SRP_E_INVALID_ARG, "index");
  FAILS(srp_robot_joint(g_robot, g_robot_dof, &joint), SRP_E_INVALID_ARG, "index");
  RUN_STRUCT_SIZES("srp_robot_joint", call_robot_joint, joint);

  /* Kinematics: counts, NULLs, NaN / out-of-limit joints, bad poses. */
  for (i = 0; i < g_robot_dof; ++i) {
    joint.struct_size = sizeof joint;
    q[i] = srp_robot_joint(g_robot, i, &joint) == SRP_OK ? joint.home : 0;
  }
  OK(srp_robot_fk(g_robot, q, g_robot_dof, &pose));
  FAILS(srp_robot_fk(NULL, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_fk(g_robot, NULL, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, NULL), SRP_E_INVALID_ARG, "out_base_from_tcp");
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof - 1, &pose), SRP_E_INVALID_ARG, "num_joints");
  FAILS(srp_robot_fk(g_robot, q, -1, &pose), SRP_E_INVALID_ARG, "num_joints");
  FAILS(srp_robot_fk(g_robot, q, INT32_MAX, &pose), SRP_E_INVALID_ARG, "num_joints");
  q[0] = NAN;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  q[0] = 1e300;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_camera_pose(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_ik(g_robot, &pose, q, g_robot_dof, times), SRP_E_INVALID_ARG, "seed");
  q[0] = INFINITY;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  OK(srp_robot_camera_pose(g_robot, NULL, 0, &pose)); /* NULL q: home */
  FAILS(srp_robot_camera_pose(NULL, NULL, 0, &pose), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_camera_pose(g_robot, NULL, 0, NULL), SRP_E_INVALID_ARG, "out_base_from_camera");
  pose = pose_at(0.5, 0, 0.8);
  FAILS(srp_robot_ik(NULL, &pose, NULL, g_robot_dof, q), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_ik(g_robot, NULL, NULL, g_robot_dof, q), SRP_E_INVALID_ARG, "base_from_tcp");
  FAILS(srp_robot_ik(g_robot, &pose, NULL, g_robot_dof, NULL), SRP_E_INVALID_ARG, "out_q");
  FAILS(srp_robot_ik(g_robot, &pose, NULL, 0, q), SRP_E_INVALID_ARG, "num_joints");
  RUN_POKES("srp_robot_ik", call_ik_pose, pose, k_bad_poses, SRP_E_INVALID_ARG);
  pose = pose_at(50, 0, 0); /* out of reach */
  FAILS(srp_robot_ik(g_robot, &pose, NULL, g_robot_dof, q), SRP_E_NO_SOLUTION, "");

  /* srp_plan with a robot: the motion options are checked before any planning. */
  srp_plan_options_init(&options);
  RUN_POKES("srp_plan", call_plan_robot_options, options, bad_motion_options, SRP_E_INVALID_ARG);
  options.robot = g_robot;
  options.use_table_from_base = 1;
  options.table_from_base.q[0] = 0;
  FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, &options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &tp), SRP_E_INVALID_ARG, "table_from_base");
  CHECK(tp == NULL);
  options.table_from_base = pose_at(0, 0, 0);
  FAILS(srp_plan(g.catalog, g.empty, g.goal, NULL, &options, &tp), SRP_E_INVALID_ARG,
        "camera_from_table"); /* the empty scene has no table frame */

  /* Motion getters of a plan made without a robot. */
  motion.struct_size = sizeof motion;
  segment.struct_size = sizeof segment;
  FAILS(srp_task_plan_motion(NULL, 0, &motion), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_motion(g.plan, 0, &motion), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_segment(NULL, 0, 0, &segment), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_segment(g.plan, 0, 0, &segment), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_segment_points(NULL, 0, 0, times, NULL, NULL, 4), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_segment_points(g.plan, -1, 0, times, NULL, NULL, 4), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_replans(NULL, &n), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_replans(g.plan, &n), SRP_E_NOT_FOUND, "robot");

  /* Execution: NULLs, a plan without motion, a controller without its required callbacks. */
  VOID(srp_controller_init(NULL));
  VOID(srp_execute_options_init(NULL));
  VOID(srp_execution_report_destroy(NULL));
  srp_controller_init(&controller);
  controller.execute_trajectory = fake_trajectory;
  controller.set_gripper = fake_gripper;
  srp_execute_options_init(&exec_options);
  FAILS(srp_execute(g.catalog, g_robot, g.plan, &controller, &exec_options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_execute(NULL, g_robot, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "catalog");
  CHECK(report == NULL);
  FAILS(srp_execute(g.catalog, NULL, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_execute(g.catalog, g_robot, NULL, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_execute(g.catalog, g_robot, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "motion");
  summary.struct_size = sizeof summary;
  step.struct_size = sizeof step;
  FAILS(srp_execution_report_summary(NULL, &summary), SRP_E_INVALID_ARG, "report");
  FAILS(srp_execution_report_step(NULL, 0, &step), SRP_E_INVALID_ARG, "report");
  FAILS(srp_execution_report_scene(NULL, &scene), SRP_E_INVALID_ARG, "report");
  CHECK(scene == NULL);

  /* The simulated robot. */
  VOID(srp_sim_options_init(NULL));
  VOID(srp_sim_robot_destroy(NULL));
  srp_sim_options_init(&sim_options);
  FAILS(srp_sim_robot_create(g.catalog, g_robot, g.init, &sim_options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_sim_robot_create(NULL, g_robot, g.init, &sim_options, &sim), SRP_E_INVALID_ARG, "catalog");
  CHECK(sim == NULL);
  FAILS(srp_sim_robot_create(g.catalog, NULL, g.init, &sim_options, &sim), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_sim_robot_create(g.catalog, g_robot, NULL, &sim_options, &sim), SRP_E_INVALID_ARG, "truth");
  FAILS(srp_sim_robot_create(g.catalog, g_robot, g.empty, &sim_options, &sim), SRP_E_INVALID_ARG, "truth");
  RUN_STRUCT_SIZES("srp_sim_robot_create", call_sim_options, sim_options);
  RUN_POKES("srp_sim_robot_create", call_sim_options, sim_options, bad_sim_options, SRP_E_INVALID_ARG);
  FAILS(srp_sim_robot_controller(NULL, &controller), SRP_E_INVALID_ARG, "sim");
  FAILS(srp_sim_robot_scene(NULL, &scene), SRP_E_INVALID_ARG, "sim");
  if (srp_sim_robot_create(g.catalog, g_robot, g.init, NULL, &sim) == SRP_OK) {
    FAILS(srp_sim_robot_controller(sim, NULL), SRP_E_INVALID_ARG, "out");
    controller.struct_size = 0;
    FAILS(srp_sim_robot_controller(sim, &controller), SRP_E_INVALID_ARG, "struct_size");
    controller.struct_size = sizeof controller;
    OK(srp_sim_robot_controller(sim, &controller));
    FAILS(srp_sim_robot_scene(sim, NULL), SRP_E_INVALID_ARG, "out");
    OK(srp_sim_robot_scene(sim, &scene));
    srp_scene_destroy(scene);
    scene = NULL;
    srp_sim_robot_destroy(sim);
  } else {
    ++g_failed;
    fprintf(stderr, "c_abuse_test: srp_sim_robot_create: %s\n", srp_last_error());
  }
  srp_robot_destroy(g_robot);
  g_robot = NULL;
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

static void section_detect(void) {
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

/* ---- coverage of the header --------------------------------------------------------------------- */
/* Every "SRP_API <type> srp_name(" declaration of the header must have been recorded. */
static void check_header_coverage(void) {
  FILE *f = fopen(SRP_PUBLIC_HEADER, "rb");
  static char text[1 << 20];
  size_t len;
  const char *at;
  int declared = 0, missing = 0;
  CHECK(f != NULL);
  if (!f) return;
  len = fread(text, 1, sizeof text - 1, f);
  fclose(f);
  text[len] = '\0';
  for (at = strstr(text, "SRP_API "); at; at = strstr(at + 1, "SRP_API ")) {
    const char *end = at + strcspn(at, ";{");
    const char *p;
    for (p = at; p < end; ++p) {
      size_t n;
      if (strncmp(p, "srp_", 4) != 0 || (p > text && (p[-1] == '_' || (p[-1] >= 'a' && p[-1] <= 'z')))) continue;
      n = 4 + strspn(p + 4, "abcdefghijklmnopqrstuvwxyz0123456789_");
      if (p[n] == '(') {
        int i, found = 0;
        ++declared;
        for (i = 0; i < g_num_called; ++i)
          if (strlen(g_called[i]) == n && strncmp(g_called[i], p, n) == 0) found = 1;
        if (!found) {
          ++missing;
          fprintf(stderr, "c_abuse_test: %.*s is declared in srp.h but has no case in tests/c_abuse_test.c\n", (int)n,
                  p);
        }
        break;
      }
    }
  }
  printf("c_abuse_test: %d functions declared in srp.h, %d called here, %d without cases\n", declared, g_num_called,
         missing);
  CHECK(declared >= 50);
  CHECK(missing == 0);
}

int main(int argc, char **argv) {
  char cmd[4200];
  g.dir = argc > 1 ? argv[1] : ".";
  snprintf(cmd, sizeof cmd, "mkdir -p '%s'", g.dir);
  if (system(cmd) != 0) return 2;
  if (!make_fixtures()) {
    fprintf(stderr, "c_abuse_test: fixtures failed: %s\n", srp_last_error());
    free_fixtures();
    return 1;
  }
  section_basics();
  section_frame();
  section_catalog();
  section_render();
  section_scene();
  section_graph();
  section_plan();
  section_estimate();
  section_detect();
  section_robot();
  free_fixtures();
  check_header_coverage();
  printf("c_abuse_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
