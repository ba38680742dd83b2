/* Memory stays bounded over a long run (docs/testing.md): 100 frames, each rendered with
 * srp_render from a different two-object scene, estimated (srp_estimate, a small budget), written
 * as JSON, everything destroyed again. The heap in use (glibc's mallinfo2, all arenas)
 * and the resident set (/proc/self/statm) after frame 10 and after frame 100 must agree within a
 * small slack. Skipped under AddressSanitizer, whose allocator quarantines freed memory.
 * argv[1]: a scratch directory. Prints the figures and "N passed, N failed". */
#define _POSIX_C_SOURCE 200809L /* sysconf */
#include <srp/srp.h>

#include "c_check.h"

#include <malloc.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define SRP_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SRP_UNDER_ASAN 1
#endif
#endif

enum { W = 320, H = 240, FRAMES = 100, OBJECTS = 2 };

static double resident_mib(void) {
  long pages = 0, resident = 0;
  FILE *f = fopen("/proc/self/statm", "r");
  if (!f) return -1;
  if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = -1;
  fclose(f);
  return (double)resident * (double)sysconf(_SC_PAGESIZE) / (1024.0 * 1024.0);
}

static double heap_in_use_mib(void) {
  const struct mallinfo2 m = mallinfo2();
  return (double)(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
}

/* Frame i's scene: a box and a can on a plane 0.9 m away, their positions and turns varying. */
static void scene_of_frame(int i, srp_placement out[OBJECTS]) {
  const int32_t ids[OBJECTS] = {7, 6};
  int k;
  for (k = 0; k < OBJECTS; ++k) {
    const double yaw = 0.37 * i + 1.3 * k, tilt = -1.1;
    const double cy = cos(yaw / 2), sy = sin(yaw / 2), ct = cos(tilt / 2), st = sin(tilt / 2);
    out[k].object_id = ids[k];
    out[k].camera_from_object.p[0] = -0.09 + 0.18 * k + 0.01 * (i % 5);
    out[k].camera_from_object.p[1] = 0.02 - 0.004 * (i % 7);
    out[k].camera_from_object.p[2] = 0.9 + 0.01 * (i % 3);
    /* q = q_tilt(x) * q_yaw(z): the object's up axis leans towards the camera. */
    out[k].camera_from_object.q[0] = ct * cy;
    out[k].camera_from_object.q[1] = st * cy;
    out[k].camera_from_object.q[2] = st * sy;
    out[k].camera_from_object.q[3] = ct * sy;
  }
}

/* One frame through the pipeline; 0 on success. */
static int run_frame(const srp_catalog *catalog, int i, float *depth, int32_t *labels) {
  const srp_intrinsics k = {286.2, 286.8, 160.0, 120.0, W, H};
  srp_placement truth[OBJECTS];
  srp_render_output output;
  srp_frame frame;
  srp_detection det[OBJECTS];
  srp_estimate_options options;
  srp_scene *scene = NULL;
  size_t needed = 0;
  char json[1 << 14];
  int n, ok = 1;
  scene_of_frame(i, truth);
  memset(&output, 0, sizeof output);
  output.depth = depth;
  output.depth_capacity = W * H;
  output.labels = labels;
  output.labels_capacity = W * H;
  if (srp_render(catalog, &k, truth, OBJECTS, NULL, &output) != SRP_OK) return 1;
  memset(det, 0, sizeof det);
  for (n = 0; n < OBJECTS; ++n) {
    int box[4];
    if (!label_box(labels, W, H, n, box)) return 2;
    det[n].x = box[0] - 2;
    det[n].y = box[1] - 2;
    det[n].width = box[2] - box[0] + 5;
    det[n].height = box[3] - box[1] + 5;
    det[n].label = truth[n].object_id;
    det[n].score = 0.9 - 0.1 * n;
  }
  float_depth_frame(&frame, &k, depth);
  srp_estimate_options_init(&options);
  options.particles = 40;
  options.iterations = 30;
  options.seed = (uint64_t)i + 1;
  options.threads = 2;
  if (srp_estimate(catalog, &frame, det, OBJECTS, OBJECTS, &options, &scene) != SRP_OK) return 3;
  if (srp_scene_to_json(scene, json, sizeof json, &needed) != SRP_OK) ok = 0;
  srp_scene_destroy(scene);
  return ok ? 0 : 4;
}

int main(int argc, char **argv) {
  static float depth[W * H];
  static int32_t labels[W * H];
  srp_catalog *catalog = NULL;
  char path[4096];
  double heap10 = 0, rss10 = 0, heap100 = 0, rss100 = 0;
  int i, failures = 0;
  snprintf(path, sizeof path, "%s/tableware", argc > 1 ? argv[1] : ".");
  if (srp_tableware_write(path, &catalog) != SRP_OK) {
    fprintf(stderr, "tableware: %s\n", srp_last_error());
    return 1;
  }
  for (i = 1; i <= FRAMES; ++i) {
    const int r = run_frame(catalog, i, depth, labels);
    if (r != 0) {
      fprintf(stderr, "frame %d: step %d failed: %s\n", i, r, srp_last_error());
      ++failures;
    }
    if (i == 10) heap10 = heap_in_use_mib(), rss10 = resident_mib();
  }
  heap100 = heap_in_use_mib();
  rss100 = resident_mib();
  CHECK(failures == 0);
  printf("heap in use: %.3f MiB after frame 10, %.3f MiB after frame %d (%+.1f KiB)\n", heap10, heap100, FRAMES,
         (heap100 - heap10) * 1024);
  printf("resident:    %.2f MiB after frame 10, %.2f MiB after frame %d (%+.1f KiB)\n", rss10, rss100, FRAMES,
         (rss100 - rss10) * 1024);
#ifdef SRP_UNDER_ASAN
  printf("AddressSanitizer build: the bounds are not asserted (its quarantine holds freed memory)\n");
#else
  CHECK(heap100 - heap10 < 64.0 / 1024);  /* 64 KiB of slack: no per-frame growth */
  CHECK(rss100 - rss10 < 2.0);            /* allocator caching, not growth */
#endif
  srp_catalog_destroy(catalog);
  printf("%d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
