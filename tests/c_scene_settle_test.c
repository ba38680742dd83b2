/* srp_scene_settle from C: a plate estimated 7 cm above the table with nothing under it, and the
 * task knows a bowl is there: the bowl is put under the plate; a mug estimated 4 cm above the table
 * is lowered onto it. argv[1]: a scratch directory. */
#include <srp/srp.h>

#include "c_check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>


static srp_object_pose upright(int32_t id, double x, double y, double z) {
  srp_object_pose o;
  memset(&o, 0, sizeof o);
  o.object_id = id;
  o.camera_from_object.p[0] = x;
  o.camera_from_object.p[1] = y;
  o.camera_from_object.p[2] = z;
  o.camera_from_object.q[0] = 1;
  o.score = 1;
  return o;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : ".";
  char path[4096];
  srp_catalog *catalog = NULL;
  srp_scene *seen = NULL, *settled = NULL;
  srp_pose table; /* the camera frame is the table's here: z up from its top */
  srp_object_pose objects[2], got;
  const int32_t known[3] = {2, 3, 4}; /* plate, bowl, mug */
  int32_t n = 0, i, bowls = 0;

  snprintf(path, sizeof path, "%s/tableware", dir);
  if (srp_tableware_write(path, &catalog) != SRP_OK) {
    fprintf(stderr, "tableware: %s\n", srp_last_error());
    return 1;
  }
  memset(&table, 0, sizeof table);
  table.q[0] = 1;
  objects[0] = upright(2, 0.10, 0.05, 0.07); /* the plate, on the bowl's rim height */
  objects[1] = upright(4, -0.15, 0.0, 0.04); /* the mug, floating */
  CHECK(srp_scene_create(NULL, &table, objects, 2, &seen) == SRP_OK);
  CHECK(srp_scene_settle(catalog, seen, known, 3, &settled) == SRP_OK);
  if (settled) {
    CHECK(srp_scene_count(settled, &n) == SRP_OK && n == 3);
    for (i = 0; i < n; ++i) {
      CHECK(srp_scene_get(settled, i, &got) == SRP_OK);
      printf("object %d at (%.4f %.4f %.4f)\n", (int)got.object_id, got.camera_from_object.p[0],
             got.camera_from_object.p[1], got.camera_from_object.p[2]);
      if (got.object_id == 3) {
        ++bowls;
        CHECK(fabs(got.camera_from_object.p[0] - 0.10) < 0.02 && fabs(got.camera_from_object.p[1] - 0.05) < 0.02);
        CHECK(fabs(got.camera_from_object.p[2]) < 0.005);
      }
      if (got.object_id == 4) CHECK(fabs(got.camera_from_object.p[2]) < 0.005);
      if (got.object_id == 2) CHECK(fabs(got.camera_from_object.p[2] - 0.07) < 0.01);
    }
    CHECK(bowls == 1);
  }
  /* The input scene is unchanged. */
  CHECK(srp_scene_count(seen, &n) == SRP_OK && n == 2);
  CHECK(srp_scene_get(seen, 1, &got) == SRP_OK && fabs(got.camera_from_object.p[2] - 0.04) < 1e-12);
  srp_scene_destroy(settled);
  srp_scene_destroy(seen);
  srp_catalog_destroy(catalog);
  printf("c_scene_settle_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
