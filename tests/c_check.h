/* Assertions for the C test programs: CHECK(cond) and CHECK_FAILS(call, status, needle) count
 * passes and failures in g_passed / g_failed; each main() prints "N passed, N failed". */
#ifndef SRP_TESTS_C_CHECK_H
#define SRP_TESTS_C_CHECK_H

#include <srp/srp.h>

#include <stdio.h>
#include <string.h>

#ifdef SRP_C_CHECK_SHARED_COUNTERS
extern int g_passed, g_failed; /* a program of several files defines them once */
#else
static int g_passed = 0, g_failed = 0;
#endif

#define CHECK(cond)                                                           \
  do {                                                                        \
    if (cond) {                                                               \
      ++g_passed;                                                             \
    } else {                                                                  \
      ++g_failed;                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__, \
              __LINE__, #cond, srp_last_error());                             \
    }                                                                         \
  } while (0)

/* The call fails with `status` and srp_last_error() mentions `needle`. */
#define CHECK_FAILS(call, status, needle)                                           \
  do {                                                                              \
    srp_status s_ = (call);                                                         \
    if (s_ == (status) && strstr(srp_last_error(), (needle)) != NULL) {             \
      ++g_passed;                                                                   \
    } else {                                                                        \
      ++g_failed;                                                                   \
      fprintf(stderr, "%s:%d: %s returned %d (%s), message '%s', wanted %d '%s'\n", \
              __FILE__, __LINE__, #call, (int)s_, srp_status_str(s_),               \
              srp_last_error(), (int)(status), (needle));                           \
    }                                                                               \
  } while (0)

/* A pose at (x, y, z) metres with the identity rotation. */
static inline srp_pose pose_at(double x, double y, double z) {
  srp_pose p;
  p.p[0] = x;
  p.p[1] = y;
  p.p[2] = z;
  p.q[0] = 1;
  p.q[1] = p.q[2] = p.q[3] = 0;
  return p;
}

/* A frame over a float depth image of k's size (metres, no padding). */
static inline void float_depth_frame(srp_frame *frame, const srp_intrinsics *k, const float *depth) {
  srp_frame_init(frame);
  frame->intrinsics = *k;
  frame->depth.data = depth;
  frame->depth.width = k->width;
  frame->depth.height = k->height;
  frame->depth.stride_bytes = k->width * (int32_t)sizeof(float);
  frame->depth.format = SRP_DEPTH_F32;
}

/* The bounding box (x0, y0, x1, y1, inclusive) of `label` in a w x h label image; 0 when absent. */
static inline int label_box(const int32_t *labels, int w, int h, int32_t label, int box[4]) {
  int x, y, found = 0;
  box[0] = w, box[1] = h, box[2] = -1, box[3] = -1;
  for (y = 0; y < h; ++y)
    for (x = 0; x < w; ++x)
      if (labels[y * w + x] == label) {
        found = 1;
        if (x < box[0]) box[0] = x;
        if (y < box[1]) box[1] = y;
        if (x > box[2]) box[2] = x;
        if (y > box[3]) box[3] = y;
      }
  return found;
}

#endif
