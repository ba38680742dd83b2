/* srp_execute from C: the tray plan run on the simulated robot (closed loop with re-perception),
 * a controller written in C that fails once (replanning) and one that cancels, and bad input.
 * argv[1]: a scratch directory. Prints "N passed, N failed". */
#include <srp/srp.h>

#include "c_check.h"

#include <stdio.h>
#include <string.h>

/* A controller in C wrapping the simulator's: counts calls, fails trajectory `fail_at`, cancels
 * after `cancel_after` reported steps (-1: never). */
typedef struct {
  srp_controller inner;
  int trajectories, grips, reports;
  int fail_at, cancel_after;
} wrapper;

static int32_t w_execute(void *user, int32_t n, int32_t dof, const double *t, const double *p, const double *v) {
  wrapper *w = (wrapper *)user;
  if (w->trajectories++ == w->fail_at) return 7;
  return w->inner.execute_trajectory(w->inner.user, n, dof, t, p, v);
}
static int32_t w_gripper(void *user, double opening, int32_t close) {
  wrapper *w = (wrapper *)user;
  ++w->grips;
  return w->inner.set_gripper(w->inner.user, opening, close);
}
static int32_t w_joints(void *user, double *q, int32_t dof) {
  wrapper *w = (wrapper *)user;
  return w->inner.joint_state(w->inner.user, q, dof);
}
static int32_t w_report(void *user, const srp_execution_step *step) {
  wrapper *w = (wrapper *)user;
  ++w->reports;
  (void)step;
  return w->cancel_after >= 0 && w->reports > w->cancel_after;
}

static srp_controller wrap(wrapper *w, srp_sim_robot *sim, int fail_at, int cancel_after) {
  srp_controller c;
  memset(w, 0, sizeof *w);
  w->inner.struct_size = sizeof w->inner;
  srp_sim_robot_controller(sim, &w->inner);
  w->fail_at = fail_at;
  w->cancel_after = cancel_after;
  srp_controller_init(&c);
  c.user = w;
  c.execute_trajectory = w_execute;
  c.set_gripper = w_gripper;
  c.joint_state = w_joints;
  c.report = w_report;
  return c;
}

int main(int argc, char **argv) {
  srp_robot *robot = NULL;
  srp_catalog *catalog = NULL;
  srp_scene *init = NULL, *goal = NULL, *final_scene = NULL;
  srp_task_plan *plan = NULL, *task_only = NULL;
  srp_plan_options po;
  srp_sim_robot *sim = NULL;
  srp_controller controller;
  srp_execute_options eo;
  srp_execution_report *report = NULL;
  srp_execution_summary summary;
  srp_execution_step step;
  wrapper w;
  char path[4096];
  int32_t count = 0, i;
  if (argc < 2) return 2;
  snprintf(path, sizeof path, "%s/tableware", argv[1]);
  CHECK(srp_tableware_write(path, &catalog) == SRP_OK);
  CHECK(srp_robot_load(SRP_DATA_DIR "/robots/fetch_like.robot.json", &robot) == SRP_OK);
  CHECK(srp_scene_load_json(SRP_DATA_DIR "/tray_init.json", &init) == SRP_OK);
  CHECK(srp_scene_load_json(SRP_DATA_DIR "/tray_goal.json", &goal) == SRP_OK);
  if (!catalog || !robot || !init || !goal) return 1;
  srp_plan_options_init(&po);
  CHECK(srp_plan(catalog, init, goal, NULL, &po, &task_only) == SRP_OK);
  po.robot = robot;
  CHECK(srp_plan(catalog, init, goal, NULL, &po, &plan) == SRP_OK);
  CHECK(srp_task_plan_action_count(plan, &count) == SRP_OK && count >= 2);
  summary.struct_size = sizeof summary;
  step.struct_size = sizeof step;

  /* 1. The simulator's own controller, closed loop. */
  CHECK(srp_sim_robot_create(catalog, robot, init, NULL, &sim) == SRP_OK);
  controller.struct_size = sizeof controller;
  CHECK(srp_sim_robot_controller(sim, &controller) == SRP_OK);
  srp_execute_options_init(&eo);
  CHECK(srp_execute(catalog, robot, plan, &controller, &eo, &report) == SRP_OK);
  CHECK(srp_execution_report_summary(report, &summary) == SRP_OK);
  CHECK(summary.success == 1 && summary.replans == 0 && summary.num_steps == count);
  if (!summary.success) fprintf(stderr, "message: %s\n", summary.message);
  CHECK(summary.final_observed == 1);
  for (i = 0; i < summary.num_steps; ++i) {
    CHECK(srp_execution_report_step(report, i, &step) == SRP_OK && step.success == 1);
    if (i % 2 == 1) CHECK(strstr(step.observed, "tray on table") != NULL);
  }
  CHECK(srp_execution_report_scene(report, &final_scene) == SRP_OK && final_scene != NULL);
  srp_scene_destroy(final_scene);
  CHECK_FAILS(srp_execution_report_step(report, summary.num_steps, &step), SRP_E_INVALID_ARG, "index");
  srp_execution_report_destroy(report);
  report = NULL;
  srp_sim_robot_destroy(sim);

  /* 2. A C controller whose first trajectory fails: execution replans and still succeeds. */
  CHECK(srp_sim_robot_create(catalog, robot, init, NULL, &sim) == SRP_OK);
  controller = wrap(&w, sim, 0, -1);
  eo.perceive = 0;
  CHECK(srp_execute(catalog, robot, plan, &controller, &eo, &report) == SRP_OK);
  CHECK(srp_execution_report_summary(report, &summary) == SRP_OK);
  CHECK(summary.success == 1 && summary.replans == 1);
  CHECK(srp_execution_report_step(report, 0, &step) == SRP_OK && step.success == 0 && strstr(step.message, "returned 7"));
  CHECK(w.grips >= count && w.reports == summary.num_steps);
  srp_execution_report_destroy(report);
  report = NULL;
  srp_sim_robot_destroy(sim);

  /* 3. A controller that cancels after two steps stops cleanly. */
  CHECK(srp_sim_robot_create(catalog, robot, init, NULL, &sim) == SRP_OK);
  controller = wrap(&w, sim, -1, 2);
  CHECK(srp_execute(catalog, robot, plan, &controller, &eo, &report) == SRP_OK);
  CHECK(srp_execution_report_summary(report, &summary) == SRP_OK);
  CHECK(summary.cancelled == 1 && summary.success == 0 && summary.num_steps == 3);
  srp_execution_report_destroy(report);
  report = NULL;
  srp_sim_robot_destroy(sim);
  sim = NULL;

  /* 4. Bad input (rejected before any callback runs). */
  controller.set_gripper = NULL;
  CHECK_FAILS(srp_execute(catalog, robot, plan, &controller, &eo, &report), SRP_E_INVALID_ARG, "set_gripper");
  CHECK(report == NULL);
  controller.set_gripper = w_gripper;
  controller.struct_size = 4;
  CHECK_FAILS(srp_execute(catalog, robot, plan, &controller, &eo, &report), SRP_E_INVALID_ARG, "struct_size");
  controller.struct_size = sizeof controller;
  CHECK_FAILS(srp_execute(catalog, robot, task_only, &controller, &eo, &report), SRP_E_INVALID_ARG, "without a robot");
  CHECK_FAILS(srp_execute(catalog, robot, plan, NULL, &eo, &report), SRP_E_INVALID_ARG, "controller");
  eo.particles = 0;
  CHECK_FAILS(srp_execute(catalog, robot, plan, &controller, &eo, &report), SRP_E_INVALID_ARG, "particles");
  CHECK_FAILS(srp_sim_robot_create(catalog, robot, NULL, NULL, &sim), SRP_E_INVALID_ARG, "truth");
  srp_sim_robot_destroy(sim);
  srp_sim_robot_destroy(NULL);
  srp_execution_report_destroy(NULL);

  srp_task_plan_destroy(plan);
  srp_task_plan_destroy(task_only);
  srp_scene_destroy(init);
  srp_scene_destroy(goal);
  srp_robot_destroy(robot);
  srp_catalog_destroy(catalog);
  printf("%d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
