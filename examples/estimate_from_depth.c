/* Estimate a scene from one depth PNG: load a catalog, read a 16-bit depth image (libpng here; any
 * image loader does, libsrp only needs a view of the pixels) and a list of detections, run DIGEST
 * (srp_estimate), print each object's pose and optionally save the scene as JSON.
 *
 *   estimate_from_depth CATALOG DEPTH.png DEPTH_SCALE FX FY CX CY DETECTIONS.txt NUM_OBJECTS
 *                       [--3dof] [--particles N] [--iterations N] [--seed S] [--out SCENE.json]
 *
 * DEPTH_SCALE: metres per PNG unit (0.001 for millimetre PNGs; BOP's depth_scale / 1000).
 * FX FY CX CY: pinhole intrinsics in pixels. DETECTIONS.txt: one detection per line,
 * "OBJECT_ID X Y WIDTH HEIGHT SCORE" (the box's top-left corner and size in pixels), '#' starts a
 * comment. --3dof: objects stand upright on the table (fitted to the depth). Prints one line per
 * object, "OBJECT_ID tx ty tz qw qx qy qz score" (camera frame, metres), then how it was found.
 * Exit status 0 on success, 1 on any error (the library's message goes to stderr). */
#include <srp/srp.h>

#include <png.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DETECTIONS 256

static int fail(const char *what, srp_status status) {
  fprintf(stderr, "%s failed: %s: %s\n", what, srp_status_str(status), srp_last_error());
  return 1;
}

/* Reads a 16-bit greyscale PNG into a malloc'ed buffer of host-order uint16 (caller frees). */
static uint16_t *read_depth_png(const char *path, int32_t *width, int32_t *height) {
  FILE *f = fopen(path, "rb");
  png_structp png = NULL;
  png_infop info = NULL;
  uint16_t *volatile pixels = NULL;
  png_bytep *volatile rows = NULL;
  uint32_t y;
  if (!f) {
    fprintf(stderr, "%s: cannot open\n", path);
    return NULL;
  }
  png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  if (png) info = png_create_info_struct(png);
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    fprintf(stderr, "%s: not a readable PNG\n", path);
    png_destroy_read_struct(&png, &info, NULL);
    free(pixels);
    free(rows);
    fclose(f);
    return NULL;
  }
  png_init_io(png, f);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY) {
    fprintf(stderr, "%s: a depth PNG must be 16-bit greyscale\n", path);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return NULL;
  }
  {
    const uint16_t probe = 1;
    if (*(const uint8_t *)&probe == 1) png_set_swap(png); /* PNG stores big-endian */
  }
  *width = (int32_t)png_get_image_width(png, info);
  *height = (int32_t)png_get_image_height(png, info);
  pixels = (uint16_t *)malloc((size_t)*width * (size_t)*height * sizeof(uint16_t));
  rows = (png_bytep *)malloc((size_t)*height * sizeof(png_bytep));
  if (!pixels || !rows) png_error(png, "out of memory");
  for (y = 0; y < (uint32_t)*height; ++y) rows[y] = (png_bytep)(pixels + (size_t)y * (size_t)*width);
  png_read_image(png, rows);
  png_read_end(png, NULL);
  png_destroy_read_struct(&png, &info, NULL);
  free(rows);
  fclose(f);
  return pixels;
}

/* Reads "OBJECT_ID X Y WIDTH HEIGHT SCORE" lines; returns the count or -1. */
static int read_detections(const char *path, srp_detection *out, int capacity) {
  FILE *f = fopen(path, "r");
  char line[512];
  int n = 0, line_no = 0;
  if (!f) {
    fprintf(stderr, "%s: cannot open\n", path);
    return -1;
  }
  while (fgets(line, sizeof line, f)) {
    srp_detection d;
    int id = 0;
    char *hash = strchr(line, '#');
    ++line_no;
    if (hash) *hash = '\0';
    if (strspn(line, " \t\r\n") == strlen(line)) continue;
    memset(&d, 0, sizeof d);
    if (sscanf(line, "%d %lf %lf %lf %lf %lf", &id, &d.x, &d.y, &d.width, &d.height, &d.score) != 6 ||
        n == capacity) {
      fprintf(stderr, "%s:%d: expected OBJECT_ID X Y WIDTH HEIGHT SCORE (at most %d lines)\n", path, line_no,
              capacity);
      fclose(f);
      return -1;
    }
    d.label = id;
    out[n++] = d;
  }
  fclose(f);
  return n;
}

int main(int argc, char **argv) {
  srp_catalog *catalog = NULL;
  srp_scene *scene = NULL;
  srp_frame frame;
  srp_estimate_options options;
  srp_estimate_info info;
  static srp_detection detections[MAX_DETECTIONS];
  uint16_t *depth = NULL;
  const char *out_path = NULL;
  int32_t width = 0, height = 0, count = 0, i;
  int num_detections, a, rc = 1;
  srp_status s;
  if (argc < 10) {
    fprintf(stderr,
            "usage: %s CATALOG DEPTH.png DEPTH_SCALE FX FY CX CY DETECTIONS.txt NUM_OBJECTS [--3dof]\n"
            "       [--particles N] [--iterations N] [--seed S] [--out SCENE.json]\n",
            argv[0]);
    return 2;
  }
  srp_estimate_options_init(&options);
  for (a = 10; a < argc; ++a) {
    if (strcmp(argv[a], "--3dof") == 0) options.mode = SRP_MODE_3DOF;
    else if (strcmp(argv[a], "--particles") == 0 && a + 1 < argc) options.particles = atoi(argv[++a]);
    else if (strcmp(argv[a], "--iterations") == 0 && a + 1 < argc) options.iterations = atoi(argv[++a]);
    else if (strcmp(argv[a], "--seed") == 0 && a + 1 < argc) options.seed = strtoull(argv[++a], NULL, 10);
    else if (strcmp(argv[a], "--out") == 0 && a + 1 < argc) out_path = argv[++a];
    else {
      fprintf(stderr, "unknown option %s\n", argv[a]);
      return 2;
    }
  }
  num_detections = read_detections(argv[8], detections, MAX_DETECTIONS);
  if (num_detections < 0) return 1;
  depth = read_depth_png(argv[2], &width, &height);
  if (!depth) return 1;
  if ((s = srp_catalog_load(argv[1], NULL, &catalog)) != SRP_OK) {
    rc = fail("loading the catalog", s);
    goto done;
  }

  /* The frame borrows the pixels: a view with the row stride in bytes. */
  srp_frame_init(&frame);
  frame.intrinsics.fx = atof(argv[4]);
  frame.intrinsics.fy = atof(argv[5]);
  frame.intrinsics.cx = atof(argv[6]);
  frame.intrinsics.cy = atof(argv[7]);
  frame.intrinsics.width = width;
  frame.intrinsics.height = height;
  frame.depth.data = depth;
  frame.depth.width = width;
  frame.depth.height = height;
  frame.depth.stride_bytes = width * (int32_t)sizeof(uint16_t);
  frame.depth.format = SRP_DEPTH_U16;
  frame.depth.depth_scale = atof(argv[3]);

  s = srp_estimate(catalog, &frame, detections, (size_t)num_detections, (int32_t)atoi(argv[9]), &options, &scene);
  if (s != SRP_OK) {
    rc = fail("srp_estimate", s);
    goto done;
  }
  srp_scene_count(scene, &count);
  for (i = 0; i < count; ++i) {
    srp_object_pose o;
    srp_scene_get(scene, i, &o);
    printf("%d %.5f %.5f %.5f %.6f %.6f %.6f %.6f %.3f\n", (int)o.object_id, o.camera_from_object.p[0],
           o.camera_from_object.p[1], o.camera_from_object.p[2], o.camera_from_object.q[0],
           o.camera_from_object.q[1], o.camera_from_object.q[2], o.camera_from_object.q[3], o.score);
  }
  info.struct_size = sizeof info;
  srp_scene_estimate_info(scene, &info);
  printf("# %d hypotheses (best %d), %d object filters, %.2f s%s\n", (int)info.num_hypotheses,
         (int)info.best_hypothesis, (int)info.filters_run, info.seconds, info.timed_out ? ", timed out" : "");
  if (out_path && (s = srp_scene_save_json(scene, out_path)) != SRP_OK) {
    rc = fail("saving the scene", s);
    goto done;
  }
  rc = 0;

done:
  srp_scene_destroy(scene);
  srp_catalog_destroy(catalog);
  free(depth);
  return rc;
}
