/* The C ABI abuse suite's harness (tests/c_abuse_test.c describes the suite): recording which
 * functions were called, the FAILS / ANY / OK / VOID checks, field pokes into valid structs, the
 * shared fixtures and tables, and one section per header area (tests/abuse/sections_*.c). */
#ifndef SRP_TESTS_ABUSE_H
#define SRP_TESTS_ABUSE_H

#define SRP_C_CHECK_SHARED_COUNTERS /* one g_passed / g_failed for all of the suite's files */
#include <srp/srp.h>

#include "c_check.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Records the function named at the start of `text` ("srp_x(a, b)" or "srp_x"). */
void record(const char *text);
int is_documented_failure(srp_status s);
/* The message must start with "function:" (the guard's prefix) and contain needle. */
int message_ok(const char *function_text, const char *needle);
void expect_fails(srp_status got, srp_status want, const char *needle, const char *text, const char *file, int line);
void expect_any(srp_status got, const char *text, const char *file, int line);
void expect_ok(srp_status got, const char *text, const char *file, int line);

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

/* Writes one poke's value into the struct at base. */
void apply_poke(void *base, const poke *p);

/* A call taking a prepared struct (options, a frame, an out-struct). */
typedef srp_status (*struct_call)(void *s);

/* For each poke: copy `valid` (size bytes), apply the poke, run; the call must fail with `status`
 * and name the function and the poke's needle. */
void run_pokes(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes, size_t n,
               srp_status status, const char *file, int line);
/* Every versioned struct: struct_size 0, 1, too small by one, too large by one and by a lot. */
void run_struct_sizes(const char *function, struct_call call, const void *valid, size_t size, const char *file,
                      int line);
/* Applies each huge poke; the call must give SRP_OK or a documented failure. */
void run_any(const char *function, struct_call call, const void *valid, size_t size, const poke *pokes, size_t n,
             const char *file, int line);
#define RUN_POKES(function, call, valid, pokes, status) \
  run_pokes(function, call, &(valid), sizeof(valid), pokes, COUNT(pokes), status, __FILE__, __LINE__)
#define RUN_STRUCT_SIZES(function, call, valid) run_struct_sizes(function, call, &(valid), sizeof(valid), __FILE__, __LINE__)
#define RUN_ANY(function, call, valid, pokes) \
  run_any(function, call, &(valid), sizeof(valid), pokes, COUNT(pokes), __FILE__, __LINE__)

/* ---- fixtures ----------------------------------------------------------------------------------- */
enum { W = 64, H = 48 };
typedef struct {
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
} abuse_fixtures;
extern abuse_fixtures g;
/* Writes text to path (a scratch file); 1 on success. */
int write_file(const char *path, const char *text);
int make_fixtures(void);
void free_fixtures(void);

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

/* Frames: one bad field each; a frame claiming 100000 x 100000 pixels over a small buffer; the
 * estimate of one object from a frame (shared by the frame, estimate and detector sections). */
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
void huge_frame(srp_frame *f);
srp_status call_estimate_frame(void *s);

/* Every "SRP_API <type> srp_name(" declaration of the header must have been recorded. */
void check_header_coverage(void);

/* The sections, in the order main() runs them. */
void section_basics(void);
void section_frame(void);
void section_catalog(void);
void section_render(void);
void section_scene(void);
void section_graph(void);
void section_plan(void);
void section_goal(void);
void section_estimate(void);
void section_detect(void);
void section_detect_segment(void);
void section_robot(void);
void section_struct_size(void);

#endif
