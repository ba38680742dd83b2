/* The abuse suite's harness (abuse.h): recording, checks, pokes, fixtures, header coverage. */
#include "abuse.h"

#ifndef SRP_PUBLIC_HEADERS
#error "SRP_PUBLIC_HEADERS (the paths of include/srp/*.h, as string literals) must be defined by the build"
#endif
#ifndef SRP_DATA_DIR
#error "SRP_DATA_DIR (the repository's data/ folder) must be defined by the build"
#endif

int g_passed = 0, g_failed = 0;

/* ---- recording which functions were called ---------------------------------------------------- */
#define MAX_FUNCTIONS 1024
static char g_called[MAX_FUNCTIONS][64];
static int g_num_called = 0;

/* Records the function named at the start of `text` ("srp_x(a, b)" or "srp_x"). */
void record(const char *text) {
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

int is_documented_failure(srp_status s) { return s <= SRP_E_INVALID_ARG && s > SRP_E_INTERNAL; }

/* The message must start with "function:" (the guard's prefix) and contain needle. */
int message_ok(const char *function_text, const char *needle) {
  const char *msg = srp_last_error();
  size_t n = strcspn(function_text, "( ");
  return msg != NULL && msg[0] != '\0' && strncmp(msg, function_text, n) == 0 && msg[n] == ':' &&
         strstr(msg, needle) != NULL;
}

void expect_fails(srp_status got, srp_status want, const char *needle, const char *text, const char *file,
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

void expect_any(srp_status got, const char *text, const char *file, int line) {
  record(text);
  if (got == SRP_OK || (is_documented_failure(got) && message_ok(text, ""))) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "%s:%d: %s returned %d (%s), message '%s'; wanted SRP_OK or a documented failure\n", file, line,
            text, (int)got, srp_status_str(got), srp_last_error());
  }
}

void expect_ok(srp_status got, const char *text, const char *file, int line) {
  record(text);
  if (got == SRP_OK) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "%s:%d: %s returned %d (%s): %s\n", file, line, text, (int)got, srp_status_str(got),
            srp_last_error());
  }
}

void apply_poke(void *base, const poke *p) {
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
void run_pokes(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes,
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

/* Every versioned struct: struct_size 0, 1, too small by one, too large by one and by a lot. */
void run_struct_sizes(const char *function, struct_call call, const void *valid, size_t size, const char *file,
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

/* Applies each huge poke; the call must give SRP_OK or a documented failure. */
void run_any(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes,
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

/* Writes text to path; 1 on success. */
int write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  if (!f) return 0;
  fputs(text, f);
  return fclose(f) == 0;
}

abuse_fixtures g;

int make_fixtures(void) {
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

void free_fixtures(void) {
  srp_scene_destroy(g.init);
  srp_scene_destroy(g.goal);
  srp_scene_destroy(g.empty);
  srp_scene_destroy(g.estimated);
  srp_scene_graph_destroy(g.graph);
  srp_domain_destroy(g.domain);
  srp_task_plan_destroy(g.plan);
  srp_catalog_destroy(g.catalog);
}

/* ---- coverage of the header --------------------------------------------------------------------- */
/* Every "SRP_API <type> srp_name(" declaration of the public headers must have been recorded. */
void check_header_coverage(void) {
  static const char *const headers[] = {SRP_PUBLIC_HEADERS};
  static char text[1 << 20];
  size_t len = 0, h;
  const char *at;
  int declared = 0, missing = 0;
  for (h = 0; h < sizeof headers / sizeof headers[0]; ++h) {
    FILE *f = fopen(headers[h], "rb");
    CHECK(f != NULL);
    if (!f) return;
    len += fread(text + len, 1, sizeof text - 1 - len, f);
    fclose(f);
  }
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
          fprintf(stderr, "c_abuse_test: %.*s is declared in srp.h but has no case in tests/abuse/\n", (int)n,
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
