/* The tray-setting loop on the simulated robot through the C ABI: perceive, plan, execute.
 *
 *   tray_setting_loop DATA_DIR SCRATCH_DIR [START.json GOAL.json]
 *
 * DATA_DIR is the project's data/ folder (robots/fetch_like.robot.json; tray_init.json and
 * tray_goal.json unless given). The built-in tableware set is written into SCRATCH_DIR. The goal and
 * the start are each set up in the built-in simulator (srp_sim_robot) and shown to the robot's head
 * camera; srp_estimate perceives them from those RGB-D frames. Then srp_plan plans task and motion
 * between the two perceived scenes, and srp_execute runs the plan through `driver`, a controller in
 * C of the kind a host writes for its arm. It checks each trajectory (starts where the arm is, times
 * increasing, inside the joint limits) before handing it to the arm, here the simulator, which also
 * supplies the head camera's frames for re-perception after each place. Exit status 0 when the
 * goal's relations hold at the end. */
#include <srp/srp.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_DOF 16
#define MAX_OBJECTS 64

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

/* Boxes of what the camera sees, from a label render of the simulator's true scene: the stand-in
 * for the host's detector (a trained one, or the built-in LINEMOD detector). Objects with fewer than
 * 40 visible pixels are left out, as a detector would miss them. Returns the number of boxes. */
static srp_status visible_boxes(const srp_catalog *catalog, const srp_scene *truth, srp_detection *boxes,
                                int32_t *num_boxes) {
  srp_intrinsics K;
  srp_placement placements[MAX_OBJECTS];
  srp_render_options options;
  srp_render_output output;
  int32_t count = 0, i, x, y;
  size_t pixels;
  srp_status s;
  *num_boxes = 0;
  if ((s = srp_scene_intrinsics(truth, &K)) != SRP_OK || (s = srp_scene_count(truth, &count)) != SRP_OK) return s;
  if (count > MAX_OBJECTS) count = MAX_OBJECTS;
  for (i = 0; i < count; ++i) {
    srp_object_pose o;
    srp_scene_get(truth, i, &o);
    placements[i].object_id = o.object_id;
    placements[i].camera_from_object = o.camera_from_object;
  }
  pixels = (size_t)K.width * (size_t)K.height;
  memset(&output, 0, sizeof output);
  output.labels = (int32_t *)malloc(pixels * sizeof(int32_t));
  output.labels_capacity = pixels;
  if (!output.labels) {
    fprintf(stderr, "no memory for a %d x %d label image\n", (int)K.width, (int)K.height);
    return SRP_E_INTERNAL;
  }
  srp_render_options_init(&options);
  if ((s = srp_render(catalog, &K, placements, (size_t)count, &options, &output)) == SRP_OK) {
    for (i = 0; i < count; ++i) {
      int32_t x0 = K.width, y0 = K.height, x1 = -1, y1 = -1, seen = 0;
      for (y = 0; y < K.height; ++y)
        for (x = 0; x < K.width; ++x)
          if (output.labels[(size_t)y * (size_t)K.width + (size_t)x] == i) {
            if (x < x0) x0 = x;
            if (x > x1) x1 = x;
            if (y < y0) y0 = y;
            if (y > y1) y1 = y;
            ++seen;
          }
      if (seen < 40) continue;
      memset(&boxes[*num_boxes], 0, sizeof boxes[*num_boxes]);
      boxes[*num_boxes].x = x0;
      boxes[*num_boxes].y = y0;
      boxes[*num_boxes].width = x1 - x0 + 1;
      boxes[*num_boxes].height = y1 - y0 + 1;
      boxes[*num_boxes].label = placements[i].object_id;
      /* Larger objects first: supports are estimated before what stands on them. */
      boxes[*num_boxes].score = 0.5 + 0.5 * (double)seen / (double)pixels;
      ++*num_boxes;
    }
  }
  free(output.labels);
  return s;
}

/* Sets `arrangement` up in the simulator, takes the head camera's RGB-D frame and estimates the
 * scene in it with srp_estimate (SRP_MODE_UPRIGHT: the tableware stands upright, on the table or on
 * and in each other).
 * The task knows which objects it has (the arrangement's ids): srp_scene_settle puts one that no box
 * shows under what hides it, and lowers what the estimate left floating onto its support. */
static srp_status perceive(const srp_catalog *catalog, const srp_robot *robot, const srp_scene *arrangement,
                           srp_scene **out) {
  srp_sim_robot *sim = NULL;
  srp_scene *truth = NULL, *estimated = NULL;
  srp_controller camera;
  int32_t known[MAX_OBJECTS], num_known = 0, i;
  srp_frame frame;
  srp_detection boxes[MAX_OBJECTS];
  srp_estimate_options options;
  int32_t num_boxes = 0;
  srp_status s;
  if ((s = srp_sim_robot_create(catalog, robot, arrangement, NULL, &sim)) != SRP_OK) return s;
  camera.struct_size = sizeof camera;
  if ((s = srp_sim_robot_controller(sim, &camera)) == SRP_OK && (s = srp_sim_robot_scene(sim, &truth)) == SRP_OK &&
      (s = visible_boxes(catalog, truth, boxes, &num_boxes)) == SRP_OK) {
    srp_frame_init(&frame);
    if (camera.observe(camera.user, &frame) != 0) {
      s = SRP_E_BACKEND;
    } else {
      srp_estimate_options_init(&options);
      options.mode = SRP_MODE_UPRIGHT;
      options.particles = 250;
      options.iterations = 200;
      s = srp_estimate(catalog, &frame, boxes, (size_t)num_boxes, num_boxes, &options, &estimated);
    }
  }
  if (s == SRP_OK) {
    srp_scene_count(truth, &num_known);
    if (num_known > MAX_OBJECTS) num_known = MAX_OBJECTS;
    for (i = 0; i < num_known; ++i) {
      srp_object_pose o;
      srp_scene_get(truth, i, &o);
      known[i] = o.object_id;
    }
    s = srp_scene_settle(catalog, estimated, known, (size_t)num_known, out);
  }
  srp_scene_destroy(estimated);
  srp_scene_destroy(truth);
  srp_sim_robot_destroy(sim);
  return s;
}

/* Fills the driver from the robot's joints and hands it `arm`, the simulator's callbacks. */
static int driver_setup(driver *d, const srp_robot *robot, const srp_controller *arm) {
  srp_robot_info info;
  int32_t i;
  memset(d, 0, sizeof *d);
  d->arm = *arm;
  d->robot = robot;
  info.struct_size = sizeof info;
  srp_robot_get_info(robot, &info);
  d->dof = info.dof;
  if (d->dof > MAX_DOF) {
    fprintf(stderr, "the robot has %d arm joints, the driver handles %d\n", (int)d->dof, MAX_DOF);
    return 1;
  }
  for (i = 0; i < d->dof; ++i) {
    srp_joint_info joint;
    joint.struct_size = sizeof joint;
    srp_robot_joint(robot, i, &joint);
    /* Continuous joints are planned within [-pi, pi]. */
    d->lower[i] = joint.type == SRP_JOINT_CONTINUOUS ? -3.14159265358979323846 : joint.lower;
    d->upper[i] = joint.type == SRP_JOINT_CONTINUOUS ? 3.14159265358979323846 : joint.upper;
  }
  return 0;
}

int main(int argc, char **argv) {
  srp_catalog *catalog = NULL;
  srp_robot *robot = NULL;
  srp_scene *start = NULL, *goal = NULL, *seen_start = NULL, *seen_goal = NULL;
  srp_task_plan *plan = NULL;
  srp_sim_robot *sim = NULL;
  srp_execution_report *report = NULL;
  srp_plan_options plan_options;
  srp_execute_options execute_options;
  srp_execution_summary summary;
  srp_controller arm, controller;
  driver d;
  char path[4096];
  int32_t count = 0;
  srp_status s;
  int rc = 1;
  if (argc != 3 && argc != 5) {
    fprintf(stderr, "usage: %s DATA_DIR SCRATCH_DIR [START.json GOAL.json]\n", argv[0]);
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
  if ((s = srp_scene_load_json(argc == 5 ? argv[3] : path, &start)) != SRP_OK) {
    rc = fail("loading the start scene", s);
    goto done;
  }
  snprintf(path, sizeof path, "%s/tray_goal.json", argv[1]);
  if ((s = srp_scene_load_json(argc == 5 ? argv[4] : path, &goal)) != SRP_OK) {
    rc = fail("loading the goal scene", s);
    goto done;
  }

  /* The user's two steps: show the goal, then the start; the robot perceives each. */
  if ((s = perceive(catalog, robot, goal, &seen_goal)) != SRP_OK) {
    rc = fail("perceiving the goal", s);
    goto done;
  }
  if ((s = perceive(catalog, robot, start, &seen_start)) != SRP_OK) {
    rc = fail("perceiving the start", s);
    goto done;
  }
  srp_scene_count(seen_goal, &count);
  printf("perceived: goal %d objects, ", (int)count);
  srp_scene_count(seen_start, &count);
  printf("start %d objects\n", (int)count);

  /* Task and motion between the perceived scenes: every action gets its grasp or place and joint
   * trajectories. */
  srp_plan_options_init(&plan_options);
  plan_options.robot = robot;
  if ((s = srp_plan(catalog, seen_start, seen_goal, NULL, &plan_options, &plan)) != SRP_OK) {
    rc = fail("planning", s);
    goto done;
  }
  srp_task_plan_action_count(plan, &count);
  printf("plan: %d actions\n", (int)count);

  /* The arm: the simulator starts from the start scene as the truth. */
  if ((s = srp_sim_robot_create(catalog, robot, start, NULL, &sim)) != SRP_OK) {
    rc = fail("creating the simulator", s);
    goto done;
  }
  arm.struct_size = sizeof arm;
  srp_sim_robot_controller(sim, &arm);
  if (driver_setup(&d, robot, &arm) != 0) goto done;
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
  srp_scene_destroy(seen_start);
  srp_scene_destroy(seen_goal);
  srp_scene_destroy(goal);
  srp_scene_destroy(start);
  srp_robot_destroy(robot);
  srp_catalog_destroy(catalog);
  return rc;
}
