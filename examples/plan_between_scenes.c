/* Plan between two scene files: the pick-and-place actions that make the goal scene's relations
 * (on, in, near) hold, starting from the initial scene.
 *
 *   plan_between_scenes CATALOG INITIAL.json GOAL.json
 *
 * CATALOG is a catalog JSON file or a BOP models folder ("tableware:DIR" writes the built-in
 * tableware set into DIR and uses it). Prints the plan, one action per line with the goal relation
 * it establishes, then the search statistics. Exit status 0 on a plan, 1 on any error (the
 * library's message goes to stderr). */
#include <srp/srp.h>

#include <stdio.h>
#include <string.h>

static int fail(const char *what, srp_status status) {
  fprintf(stderr, "%s failed: %s: %s\n", what, srp_status_str(status), srp_last_error());
  return 1;
}

static srp_status open_catalog(const char *arg, srp_catalog **out) {
  if (strncmp(arg, "tableware:", 10) == 0) return srp_tableware_write(arg + 10, out);
  return srp_catalog_load(arg, NULL, out);
}

int main(int argc, char **argv) {
  srp_catalog *catalog = NULL;
  srp_scene *initial = NULL, *goal = NULL;
  srp_task_plan *plan = NULL;
  srp_plan_options options;
  srp_plan_stats stats;
  int32_t count = 0, i;
  srp_status s;
  int rc = 1;
  if (argc != 4) {
    fprintf(stderr, "usage: %s CATALOG INITIAL.json GOAL.json\n", argv[0]);
    return 2;
  }
  if ((s = open_catalog(argv[1], &catalog)) != SRP_OK) return fail("loading the catalog", s);
  if ((s = srp_scene_load_json(argv[2], &initial)) != SRP_OK) {
    rc = fail("loading the initial scene", s);
    goto done;
  }
  if ((s = srp_scene_load_json(argv[3], &goal)) != SRP_OK) {
    rc = fail("loading the goal scene", s);
    goto done;
  }

  srp_plan_options_init(&options);
  options.planner = SRP_PLANNER_ASTAR;
  if ((s = srp_plan(catalog, initial, goal, NULL, &options, &plan)) != SRP_OK) {
    rc = fail("planning", s);
    goto done;
  }
  srp_task_plan_action_count(plan, &count);
  printf("%d actions\n", (int)count);
  for (i = 0; i < count; ++i) {
    srp_plan_action action;
    action.struct_size = sizeof action;
    if ((s = srp_task_plan_action(plan, i, &action)) != SRP_OK) {
      rc = fail("reading an action", s);
      goto done;
    }
    printf("%2d. %-40s %s%s\n", (int)i + 1, action.text, action.establishes,
           action.establishes_goal ? "" : " (intermediate)");
  }
  stats.struct_size = sizeof stats;
  srp_task_plan_stats(plan, &stats);
  printf("search: %lld states expanded, %lld generated, %.3f s\n", (long long)stats.expanded,
         (long long)stats.generated, stats.seconds);
  rc = 0;

done:
  srp_task_plan_destroy(plan);
  srp_scene_destroy(goal);
  srp_scene_destroy(initial);
  srp_catalog_destroy(catalog);
  return rc;
}
