/* The C ABI abused from C: every public function of srp.h called with NULL for each pointer, wrong
 * struct_size values, out-of-range enums, NaN/inf/huge numbers, impossible images and strides, and
 * destroy(NULL). Each failing call must return its documented status (never SRP_OK, never
 * SRP_E_INTERNAL) with an srp_last_error() that starts with the function's name and names the
 * argument. Huge-but-finite inputs may succeed or fail, but must not crash (the sanitizer build runs
 * this too).
 *
 * Layout: fixtures (a catalog, scenes, a graph, a domain, a plan, an estimated scene), then one
 * section per header area, each a list of FAILS/OK/ANY lines or a table of field pokes applied to a
 * valid options struct or frame; the harness is tests/abuse/abuse.h + harness.c and the sections
 * are tests/abuse/sections_*.c. At the end every SRP_API function of the header must have been
 * called at least once: a new entry point without abuse cases fails this test (add a section).
 *
 * argv[1]: a scratch directory. Prints "N passed, N failed". */
#include "abuse/abuse.h"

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
  section_goal();
  section_estimate();
  section_detect();
  section_detect_segment();
  section_robot();
  section_struct_size();
  free_fixtures();
  check_header_coverage();
  printf("c_abuse_test: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
