/* The tray-setting loop on the simulated robot, driven through a controller written in C.
 *
 *   tray_setting_loop DATA_DIR SCRATCH_DIR [INITIAL.json GOAL.json]
 *
 * DATA_DIR is the project's data/ folder (robots/fetch_like.robot.json; tray_init.json and
 * tray_goal.json unless given). The built-in tableware set is written into SCRATCH_DIR. The loop:
 * plan task and motion with the robot (srp_plan), then execute (srp_execute) through `driver`, a
 * controller in C of the kind a host writes for its arm. It checks each trajectory (starts where
 * the arm is, times increasing, inside the joint limits) before handing it to the arm, here the
 * built-in simulator (srp_sim_robot), which also supplies the head camera's RGB-D frames for
 * re-perception after each place. Exit status 0 when the goal's relations hold at the end. */
#include <srp/srp.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#define MAX_DOF 16

/* The host's arm driver. `arm` stands for the real arm's interface: the simulator's callbacks. */
typedef struct driver {
  srp_controller arm;
  const srp_robot *robot;
  int32_t dof;
  double lower[MAX_DOF], upper[MAX_DOF];
  int trajectories;
  double seconds_of_motion;
} driver;

static int32_t driver_execute(void *user, int32_t n, int32_t dof, const double *times, const double *positions,
                              const double *velocities) {
  driver *d = (driver *)user;
  double now[MAX_DOF];
  int32_t i, j;
  if (dof != d->dof || n < 1) return 1;
  if (d->arm.joint_state(d->arm.user, now, dof) != 0) return 2;
  for (j = 0; j < dof; ++j)
    if (fabs(positions[j] - now[j]) > 1e-3) {
      fprintf(stderr, "driver: trajectory starts %.4f rad away from joint %d\n", fabs(positions[j] - now[j]), j);
      return 3;
    }
  for (i = 0; i < n; ++i) {
    if (i > 0 && !(times[i] > times[i - 1])) return 4;
    for (j = 0; j < dof; ++j) {
      const double q = positions[i * dof + j];
      if (q < d->lower[j] - 1e-6 || q > d->upper[j] + 1e-6) {
        fprintf(stderr, "driver: point %d puts joint %d at %.4f, outside [%.4f, %.4f]\n", i, j, q, d->lower[j],
                d->upper[j]);
        return 5;
      }
    }
  }
  ++d->trajectories;
  d->seconds_of_motion += times[n - 1];
  printf("  arm: %3d points over %5.2f s\n", (int)n, times[n - 1]);
  return d->arm.execute_trajectory(d->arm.user, n, dof, times, positions, velocities);
}

static int32_t driver_gripper(void *user, double opening, int32_t close) {
  driver *d = (driver *)user;
  const int32_t r = d->arm.set_gripper(d->arm.user, opening, close);
  printf("  gripper: %s%s\n", close ? "close" : "open", close && r != 0 ? " (nothing grasped)" : "");
  return r;
}

static int32_t driver_joints(void *user, double *q, int32_t dof) {
  driver *d = (driver *)user;
  return d->arm.joint_state(d->arm.user, q, dof);
}

static int32_t driver_observe(void *user, srp_frame *out) {
  driver *d = (driver *)user;
  return d->arm.observe(d->arm.user, out);
}

static int32_t driver_report(void *user, const srp_execution_step *step) {
  (void)user;
  printf("step %d %s: %s%s\n", (int)step->index + 1, step->action, step->success ? "done" : "FAILED: ",
         step->success ? "" : step->message);
  if (step->observed[0]) printf("  seen: %s\n", step->observed);
  return 0; /* nonzero would cancel */
}

static int fail(const char *what, srp_status status) {
  fprintf(stderr, "%s failed: %s: %s\n", what, srp_status_str(status), srp_last_error());
  return 1;
}

int main(int argc, char **argv) {
  srp_catalog *catalog = NULL;
  srp_robot *robot = NULL;
  srp_scene *initial = NULL, *goal = NULL;
  srp_task_plan *plan = NULL;
  srp_sim_robot *sim = NULL;
  srp_execution_report *report = NULL;
  srp_plan_options plan_options;
  srp_execute_options execute_options;
  srp_execution_summary summary;
  srp_controller controller;
  srp_robot_info info;
  driver d;
  char path[4096];
  int32_t count = 0, i;
  srp_status s;
  int rc = 1;
  if (argc != 3 && argc != 5) {
    fprintf(stderr, "usage: %s DATA_DIR SCRATCH_DIR [INITIAL.json GOAL.json]\n", argv[0]);
    return 2;
  }
  snprintf(path, sizeof path, "%s/tableware", argv[2]);
  if ((s = srp_tableware_write(path, &catalog)) != SRP_OK) return fail("writing the tableware", s);
  snprintf(path, sizeof path, "%s/robots/fetch_like.robot.json", argv[1]);
  if ((s = srp_robot_load(path, &robot)) != SRP_OK) {
    rc = fail("loading the robot", s);
    goto done;
  }
  snprintf(path, sizeof path, "%s/tray_init.json", argv[1]);
  if ((s = srp_scene_load_json(argc == 5 ? argv[3] : path, &initial)) != SRP_OK) {
    rc = fail("loading the initial scene", s);
    goto done;
  }
  snprintf(path, sizeof path, "%s/tray_goal.json", argv[1]);
  if ((s = srp_scene_load_json(argc == 5 ? argv[4] : path, &goal)) != SRP_OK) {
    rc = fail("loading the goal scene", s);
    goto done;
  }

  /* Task and motion: every action gets its grasp or place and joint trajectories. */
  srp_plan_options_init(&plan_options);
  plan_options.robot = robot;
  if ((s = srp_plan(catalog, initial, goal, NULL, &plan_options, &plan)) != SRP_OK) {
    rc = fail("planning", s);
    goto done;
  }
  srp_task_plan_action_count(plan, &count);
  printf("plan: %d actions\n", (int)count);

  /* The arm: the simulator starts from the initial scene as the truth. */
  if ((s = srp_sim_robot_create(catalog, robot, initial, NULL, &sim)) != SRP_OK) {
    rc = fail("creating the simulator", s);
    goto done;
  }
  memset(&d, 0, sizeof d);
  d.arm.struct_size = sizeof d.arm;
  srp_sim_robot_controller(sim, &d.arm);
  d.robot = robot;
  info.struct_size = sizeof info;
  srp_robot_get_info(robot, &info);
  d.dof = info.dof;
  if (d.dof > MAX_DOF) {
    fprintf(stderr, "the robot has %d arm joints, the driver handles %d\n", (int)d.dof, MAX_DOF);
    goto done;
  }
  for (i = 0; i < d.dof; ++i) {
    srp_joint_info joint;
    joint.struct_size = sizeof joint;
    srp_robot_joint(robot, i, &joint);
    /* Continuous joints are planned within [-pi, pi]. */
    d.lower[i] = joint.type == SRP_JOINT_CONTINUOUS ? -3.14159265358979323846 : joint.lower;
    d.upper[i] = joint.type == SRP_JOINT_CONTINUOUS ? 3.14159265358979323846 : joint.upper;
  }
  srp_controller_init(&controller);
  controller.user = &d;
  controller.execute_trajectory = driver_execute;
  controller.set_gripper = driver_gripper;
  controller.joint_state = driver_joints;
  controller.observe = driver_observe;
  controller.report = driver_report;

  srp_execute_options_init(&execute_options);
  if ((s = srp_execute(catalog, robot, plan, &controller, &execute_options, &report)) != SRP_OK) {
    rc = fail("srp_execute", s);
    goto done;
  }
  summary.struct_size = sizeof summary;
  srp_execution_report_summary(report, &summary);
  printf("%s after %d steps, %d replans, %d trajectories (%.1f s of motion), %.1f s%s%s\n",
         summary.success ? "goal reached" : "goal NOT reached", (int)summary.num_steps, (int)summary.replans,
         d.trajectories, d.seconds_of_motion, summary.seconds, summary.success ? "" : ": ", summary.message);
  rc = summary.success ? 0 : 1;

done:
  srp_execution_report_destroy(report);
  srp_sim_robot_destroy(sim);
  srp_task_plan_destroy(plan);
  srp_scene_destroy(goal);
  srp_scene_destroy(initial);
  srp_robot_destroy(robot);
  srp_catalog_destroy(catalog);
  return rc;
}
