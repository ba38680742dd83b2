/* The C ABI exercised from C (not C++): versions, errors, logging, catalogs, frames, rendering,
 * and bad input on every entry point. argv[1]: a scratch directory. Prints "N passed, N failed". */
#include <srp/srp.h>

#include "c_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


static int g_log_calls = 0;
static void on_log(srp_log_level level, const char *message, void *user) {
  (void)level;
  (void)message;
  ++*(int *)user;
}

static srp_intrinsics vga(void) {
  srp_intrinsics k;
  k.fx = 572.4114;
  k.fy = 573.57043;
  k.cx = 320;
  k.cy = 240;
  k.width = 640;
  k.height = 480;
  return k;
}

static void test_version_and_errors(void) {
  CHECK(srp_version() == SRP_VERSION_NUMBER);
  CHECK(strlen(srp_version_string()) >= 5);
  CHECK(strncmp(srp_status_str(SRP_E_IO), "SRP_E_IO", 8) == 0);
  CHECK(strncmp(srp_status_str(12345), "SRP_E_UNKNOWN", 13) == 0);
  srp_clear_error();
  CHECK(srp_last_error() != NULL && srp_last_error()[0] == '\0');
  CHECK_FAILS(srp_set_log_callback(on_log, &g_log_calls, 99), SRP_E_INVALID_ARG, "min_level");
  CHECK(srp_set_log_callback(on_log, &g_log_calls, SRP_LOG_DEBUG) == SRP_OK);
  CHECK(srp_set_log_callback(NULL, NULL, SRP_LOG_OFF) == SRP_OK);
}

static void test_catalog(const char *dir, srp_catalog **out) {
  char path[4096];
  srp_catalog *catalog = NULL;
  int32_t n = 0, index = -1, i;
  srp_object_info info;
  srp_pose grasp;

  CHECK_FAILS(srp_catalog_load(NULL, NULL, &catalog), SRP_E_INVALID_ARG, "path");
  CHECK(catalog == NULL);
  CHECK_FAILS(srp_catalog_load("x.json", NULL, NULL), SRP_E_INVALID_ARG, "out");
  CHECK_FAILS(srp_catalog_load("/nonexistent/catalog.json", NULL, &catalog), SRP_E_NOT_FOUND, "/nonexistent/catalog.json");
  CHECK(catalog == NULL);
  {
    srp_catalog_options options;
    srp_catalog_options_init(&options);
    options.struct_size = 3;
    CHECK_FAILS(srp_catalog_load("x.json", &options, &catalog), SRP_E_INVALID_ARG, "struct_size");
    options.struct_size = 0;
    CHECK_FAILS(srp_catalog_load("x.json", &options, &catalog), SRP_E_INVALID_ARG, "struct_size");
    options.struct_size = sizeof(options) + 8;
    CHECK_FAILS(srp_catalog_load("x.json", &options, &catalog), SRP_E_INVALID_ARG, "struct_size");
  }
  /* A malformed catalog names the file. */
  snprintf(path, sizeof path, "%s/bad.json", dir);
  {
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (f) {
      fputs("{\"objects\": [ {\"id\": 1, ", f);
      fclose(f);
    }
    CHECK_FAILS(srp_catalog_load(path, NULL, &catalog), SRP_E_FORMAT, "bad.json");
  }

  CHECK_FAILS(srp_tableware_write(NULL, NULL), SRP_E_INVALID_ARG, "directory");
  snprintf(path, sizeof path, "%s/tableware", dir);
  CHECK(srp_tableware_write(path, &catalog) == SRP_OK);
  CHECK(catalog != NULL);
  CHECK(srp_catalog_count(catalog, &n) == SRP_OK);
  CHECK(n == 7);
  CHECK_FAILS(srp_catalog_count(NULL, &n), SRP_E_INVALID_ARG, "catalog");
  CHECK_FAILS(srp_catalog_count(catalog, NULL), SRP_E_INVALID_ARG, "out_count");
  CHECK_FAILS(srp_catalog_find(catalog, 999, &index), SRP_E_NOT_FOUND, "999");
  CHECK(srp_catalog_find(catalog, 6, &index) == SRP_OK);
  info.struct_size = sizeof info;
  CHECK(srp_catalog_object_info(catalog, index, &info) == SRP_OK);
  CHECK(info.id == 6);
  CHECK(info.name != NULL && strlen(info.name) > 0);
  CHECK(info.symmetry == SRP_SYMMETRY_CONTINUOUS);
  CHECK(info.symmetry_axis[2] > 0.999);
  /* The catalog JSON's axes pass through the origin (BOP models may give another point). */
  CHECK(info.symmetry_axis_point[0] == 0 && info.symmetry_axis_point[1] == 0 && info.symmetry_axis_point[2] == 0);
  CHECK(info.num_triangles > 0 && info.num_vertices > 0);
  CHECK(info.diameter > 0.05 && info.diameter < 0.5);
  CHECK(info.bbox_min[2] > -1e-6 && info.bbox_max[2] > 0.05); /* origin at the bottom, z up */
  CHECK(info.num_grasps > 0);
  CHECK(srp_catalog_grasp(catalog, index, 0, &grasp) == SRP_OK);
  CHECK(fabs(grasp.q[0] * grasp.q[0] + grasp.q[1] * grasp.q[1] + grasp.q[2] * grasp.q[2] + grasp.q[3] * grasp.q[3] - 1) < 1e-9);
  CHECK_FAILS(srp_catalog_grasp(catalog, index, info.num_grasps, &grasp), SRP_E_INVALID_ARG, "grasp_index");
  CHECK_FAILS(srp_catalog_object_info(catalog, n, &info), SRP_E_INVALID_ARG, "index");
  CHECK_FAILS(srp_catalog_object_info(catalog, -1, &info), SRP_E_INVALID_ARG, "index");
  info.struct_size = 1;
  CHECK_FAILS(srp_catalog_object_info(catalog, 0, &info), SRP_E_INVALID_ARG, "struct_size");
  /* every object: sane info, a box with 3 discrete symmetries */
  for (i = 0; i < n; ++i) {
    info.struct_size = sizeof info;
    CHECK(srp_catalog_object_info(catalog, i, &info) == SRP_OK);
    CHECK(info.bbox_max[0] > info.bbox_min[0]);
    if (info.symmetry == SRP_SYMMETRY_DISCRETE) {
      srp_pose s;
      CHECK(info.num_symmetries >= 1);
      if (info.id == 7) CHECK(info.num_symmetries == 3); /* the box: half turns about x, y, z */
      CHECK(srp_catalog_symmetry(catalog, i, 0, &s) == SRP_OK);
      CHECK_FAILS(srp_catalog_symmetry(catalog, i, info.num_symmetries, &s), SRP_E_INVALID_ARG, "symmetry_index");
    }
  }
  srp_catalog_destroy(NULL); /* no-op */
  *out = catalog;
}

static void test_frame(void) {
  srp_frame frame;
  uint16_t depth[4 * 3];
  memset(depth, 0, sizeof depth);
  CHECK_FAILS(srp_frame_validate(NULL), SRP_E_INVALID_ARG, "frame");
  srp_frame_init(&frame);
  frame.intrinsics.fx = frame.intrinsics.fy = 500;
  frame.intrinsics.cx = 2;
  frame.intrinsics.cy = 1.5;
  frame.intrinsics.width = 4;
  frame.intrinsics.height = 3;
  frame.depth.data = depth;
  frame.depth.width = 4;
  frame.depth.height = 3;
  frame.depth.stride_bytes = 8;
  CHECK(srp_frame_validate(&frame) == SRP_OK);
  frame.depth.stride_bytes = 6;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "stride_bytes 6 < width*2 (8)");
  frame.depth.stride_bytes = 8;
  frame.intrinsics.fx = NAN;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "intrinsics.fx");
  frame.intrinsics.fx = 500;
  frame.depth.width = 100000;
  frame.depth.height = 100000;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "depth");
  frame.depth.width = 4;
  frame.depth.height = 3;
  frame.has_camera_from_table = 1;
  frame.camera_from_table.q[0] = 0;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "camera_from_table.q");
  frame.camera_from_table.q[0] = 1;
  frame.camera_from_table.p[2] = INFINITY;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "camera_from_table.p[2]");
  frame.has_camera_from_table = 0;
  frame.struct_size = 0;
  CHECK_FAILS(srp_frame_validate(&frame), SRP_E_INVALID_ARG, "struct_size");
}

/* The box (0.16 x 0.10 x 0.06 m, origin at its bottom centre, z up) seen top-down with its bottom
 * 0.8 m away: the centre pixel's depth is 0.8 m minus the box's height (its flat top). */
static void test_render(const srp_catalog *catalog) {
  const srp_intrinsics k = vga();
  const size_t n = (size_t)k.width * (size_t)k.height;
  float *depth = (float *)calloc(n, sizeof(float));
  int32_t *labels = (int32_t *)calloc(n, sizeof(int32_t));
  float *depth_gl = (float *)calloc(n, sizeof(float));
  srp_placement placement;
  srp_render_options options;
  srp_render_output output;
  srp_object_info info;
  int32_t index = 0;
  size_t i, covered = 0, agree = 0, both = 0;

  CHECK(srp_catalog_find(catalog, 7, &index) == SRP_OK);
  info.struct_size = sizeof info;
  CHECK(srp_catalog_object_info(catalog, index, &info) == SRP_OK);
  placement.object_id = 7;
  /* Camera looks down +z; the box's z axis points back at the camera (180 degrees about x). */
  placement.camera_from_object = pose_at(0, 0, 0.8);
  placement.camera_from_object.q[0] = 0;
  placement.camera_from_object.q[1] = 1;
  memset(&output, 0, sizeof output);
  output.depth = depth;
  output.depth_capacity = n;
  output.labels = labels;
  output.labels_capacity = n;
  srp_render_options_init(&options);
  CHECK(srp_render(catalog, &k, &placement, 1, &options, &output) == SRP_OK);
  {
    const float centre = depth[240 * 640 + 320];
    CHECK(fabs(centre - (0.8 - info.bbox_max[2])) < 1e-4);
    CHECK(labels[240 * 640 + 320] == 0);
    CHECK(depth[0] == 0.0f && labels[0] == -1);
  }
  for (i = 0; i < n; ++i) covered += depth[i] > 0;
  CHECK(covered > 1000);

  /* The OSMesa reference agrees. */
  options.backend = SRP_RENDER_OSMESA;
  output.depth = depth_gl;
  output.labels = NULL;
  CHECK(srp_render(catalog, &k, &placement, 1, &options, &output) == SRP_OK);
  for (i = 0; i < n; ++i) {
    if (depth[i] > 0 && depth_gl[i] > 0) {
      ++both;
      agree += fabs(depth[i] - depth_gl[i]) < 1e-3;
    }
  }
  CHECK(both > covered * 9 / 10);
  CHECK(agree >= both * 995 / 1000);
  output.depth = depth;
  output.labels = labels;
  options.backend = SRP_RENDER_CPU;

  /* Bad input: each names the argument. */
  CHECK_FAILS(srp_render(NULL, &k, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "catalog");
  CHECK_FAILS(srp_render(catalog, NULL, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "intrinsics");
  CHECK_FAILS(srp_render(catalog, &k, NULL, 1, &options, &output), SRP_E_INVALID_ARG, "placements");
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, NULL), SRP_E_INVALID_ARG, "output");
  output.depth_capacity = n - 1;
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, &output), SRP_E_BUFFER_TOO_SMALL, "depth_capacity");
  output.depth_capacity = n;
  placement.object_id = 4242;
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, &output), SRP_E_NOT_FOUND, "placements[0].object_id 4242");
  placement.object_id = 7;
  placement.camera_from_object.p[0] = NAN;
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "camera_from_object.p[0]");
  placement.camera_from_object.p[0] = 0;
  options.roi_x = 600;
  options.roi_width = 100;
  options.roi_height = 100;
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "roi");
  srp_render_options_init(&options);
  options.backend = 7;
  CHECK_FAILS(srp_render(catalog, &k, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "backend");
  srp_render_options_init(&options);
  {
    srp_intrinsics bad = k;
    bad.width = 0;
    CHECK_FAILS(srp_render(catalog, &bad, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "intrinsics");
    bad = k;
    bad.fy = INFINITY;
    CHECK_FAILS(srp_render(catalog, &bad, &placement, 1, &options, &output), SRP_E_INVALID_ARG, "intrinsics.fy");
  }

  /* An ROI at quarter resolution: 100x100 around the centre rendered at 50x50. */
  srp_render_options_init(&options);
  options.roi_x = 270;
  options.roi_y = 190;
  options.roi_width = 100;
  options.roi_height = 100;
  options.out_width = 50;
  options.out_height = 50;
  CHECK(srp_render(catalog, &k, &placement, 1, &options, &output) == SRP_OK);
  CHECK(fabs(depth[25 * 50 + 25] - (0.8 - info.bbox_max[2])) < 1e-3);

  /* An empty render leaves everything empty. */
  srp_render_options_init(&options);
  CHECK(srp_render(catalog, &k, NULL, 0, &options, &output) == SRP_OK);
  for (i = 0, covered = 0; i < n; ++i) covered += depth[i] > 0 || labels[i] != -1;
  CHECK(covered == 0);
  free(depth);
  free(labels);
  free(depth_gl);
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  srp_catalog *catalog = NULL;
  char cmd[4200];
  snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
  if (system(cmd) != 0) return 2;
  test_version_and_errors();
  test_frame();
  test_catalog(dir, &catalog);
  if (catalog) test_render(catalog);
  srp_catalog_destroy(catalog);
  printf("c_api_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
