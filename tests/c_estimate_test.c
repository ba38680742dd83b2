/* srp_estimate from C: a depth frame rendered by srp_render from a known pose, the object's box as
 * the detection, the pose recovered; cancellation and bad input. argv[1]: a scratch directory. */
#include <srp/srp.h>

#include "c_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* The box's centre (0.03 m above its bottom-centre origin along its z axis) in the camera frame:
 * invariant under the box's half-turn symmetries, unlike the origin. */
static void box_centre(const srp_pose *p, double out[3]) {
  const double w = p->q[0], x = p->q[1], y = p->q[2], z = p->q[3], h = 0.03;
  out[0] = p->p[0] + h * 2 * (x * z + w * y);
  out[1] = p->p[1] + h * 2 * (y * z - w * x);
  out[2] = p->p[2] + h * (1 - 2 * (x * x + y * y));
}

static int cancel_after_first(const srp_progress *progress, void *user) {
  (void)progress;
  return ++*(int *)user > 1;
}

int main(int argc, char **argv) {
  enum { W = 320, H = 240 };
  const char *dir = argc > 1 ? argv[1] : ".";
  char path[4096];
  srp_catalog *catalog = NULL;
  srp_intrinsics k = {286.2, 286.8, 160.0, 120.0, W, H};
  srp_placement truth;
  srp_render_output output;
  static float depth[W * H];
  static int32_t labels[W * H];
  srp_frame frame;
  srp_detection det;
  srp_estimate_options options;
  srp_scene *scene = NULL;
  srp_object_pose got;
  int x0, y0, x1, y1, box[4], calls = 0;
  const double s = sin(0.35), c = cos(0.35);

  snprintf(path, sizeof path, "%s/tableware", dir);
  if (srp_tableware_write(path, &catalog) != SRP_OK) {
    fprintf(stderr, "tableware: %s\n", srp_last_error());
    return 1;
  }
  /* The box, tilted 40 degrees about x and turned 0.7 rad about z, 0.9 m away. */
  truth.object_id = 7;
  truth.camera_from_object.p[0] = 0.02;
  truth.camera_from_object.p[1] = -0.01;
  truth.camera_from_object.p[2] = 0.9;
  truth.camera_from_object.q[0] = cos(0.35) * c;
  truth.camera_from_object.q[1] = sin(0.35) * c;
  truth.camera_from_object.q[2] = sin(0.35) * s;
  truth.camera_from_object.q[3] = cos(0.35) * s;
  memset(&output, 0, sizeof output);
  output.depth = depth;
  output.depth_capacity = W * H;
  output.labels = labels;
  output.labels_capacity = W * H;
  CHECK(srp_render(catalog, &k, &truth, 1, NULL, &output) == SRP_OK);
  CHECK(label_box(labels, W, H, 0, box));
  x0 = box[0], y0 = box[1], x1 = box[2], y1 = box[3];
  CHECK(x1 > x0 && y1 > y0);

  float_depth_frame(&frame, &k, depth);
  memset(&det, 0, sizeof det);
  det.x = x0 - 3;
  det.y = y0 - 3;
  det.width = x1 - x0 + 7;
  det.height = y1 - y0 + 7;
  det.label = 7;
  det.score = 0.9;

  srp_estimate_options_init(&options);
  options.particles = 200;
  options.iterations = 150;
  options.seed = 7;
  CHECK(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene) == SRP_OK);
  if (scene) {
    int32_t n = 0;
    srp_estimate_info info;
    double ll = 0, dq;
    CHECK(srp_scene_count(scene, &n) == SRP_OK && n == 1);
    CHECK(srp_scene_get(scene, 0, &got) == SRP_OK);
    CHECK(got.object_id == 7);
    {
      double a[3], b[3];
      box_centre(&got.camera_from_object, a);
      box_centre(&truth.camera_from_object, b);
      printf("estimated centre (%.4f %.4f %.4f), true (%.4f %.4f %.4f), score %.3f\n", a[0], a[1], a[2], b[0], b[1], b[2], got.score);
      CHECK(fabs(a[0] - b[0]) < 0.005 && fabs(a[1] - b[1]) < 0.005 && fabs(a[2] - b[2]) < 0.005);
    }
    /* The box has half-turn symmetries, so only the position and the score are asserted tightly;
     * the rotation must at least be a unit quaternion. */
    dq = got.camera_from_object.q[0] * got.camera_from_object.q[0] + got.camera_from_object.q[1] * got.camera_from_object.q[1] +
         got.camera_from_object.q[2] * got.camera_from_object.q[2] + got.camera_from_object.q[3] * got.camera_from_object.q[3];
    CHECK(fabs(dq - 1) < 1e-9);
    CHECK(got.score > 0.8);
    info.struct_size = sizeof info;
    CHECK(srp_scene_estimate_info(scene, &info) == SRP_OK);
    CHECK(info.num_hypotheses == 1 && info.best_hypothesis == 0 && info.num_candidates == 1);
    CHECK(srp_scene_hypothesis_log_likelihood(scene, 0, &ll) == SRP_OK && ll <= 0);
    CHECK_FAILS(srp_scene_hypothesis_log_likelihood(scene, 1, &ll), SRP_E_INVALID_ARG, "index");
  }
  srp_scene_destroy(scene);

  /* Cancellation from the progress callback. */
  options.progress = cancel_after_first;
  options.progress_user = &calls;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_CANCELLED, "cancel");
  CHECK(scene == NULL);
  srp_estimate_options_init(&options);
  options.particles = 50;
  options.iterations = 20;

  /* Bad input. */
  CHECK_FAILS(srp_estimate(NULL, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "catalog");
  CHECK_FAILS(srp_estimate(catalog, NULL, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "frame");
  CHECK_FAILS(srp_estimate(catalog, &frame, NULL, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "detections");
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, NULL), SRP_E_INVALID_ARG, "out");
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 0, 1, &options, &scene), SRP_E_NO_SOLUTION, "no detections");
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 0, &options, &scene), SRP_E_INVALID_ARG, "num_objects");
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1000, &options, &scene), SRP_E_INVALID_ARG, "num_objects");
  options.struct_size = 4;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "struct_size");
  srp_estimate_options_init(&options);
  options.mode = 9;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "mode");
  srp_estimate_options_init(&options);
  options.lambda = NAN;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "lambda");
  srp_estimate_options_init(&options);
  options.particles = 50;
  options.iterations = 20;
  det.score = NAN;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "detections[0].score");
  det.score = 0.9;
  det.label = 4242;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_NOT_FOUND, "4242");
  det.label = 7;
  det.x = 5000;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "detections");
  det.x = x0;
  frame.depth.stride_bytes = 10;
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "frame->depth: stride_bytes");
  frame.depth.stride_bytes = W * (int32_t)sizeof(float);
  memset(depth, 0, sizeof depth);
  CHECK_FAILS(srp_estimate(catalog, &frame, &det, 1, 1, &options, &scene), SRP_E_INVALID_ARG, "no valid depth");
  {
    srp_estimate_info info;
    srp_scene *hand = NULL;
    CHECK(srp_scene_create(NULL, NULL, NULL, 0, &hand) == SRP_OK);
    info.struct_size = sizeof info;
    CHECK_FAILS(srp_scene_estimate_info(hand, &info), SRP_E_NOT_FOUND, "srp_estimate");
    srp_scene_destroy(hand);
  }
  srp_catalog_destroy(catalog);
  printf("c_estimate_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
