/* Abuse cases: robots, motion of plans, execution and the simulated robot (tests/c_abuse_test.c describes the suite). */
#include "abuse.h"

/* ---- robots, motion of plans, execution, the simulated robot ------------------------------------ */
static srp_robot *g_robot = NULL;
static int32_t g_robot_dof = 0;

static srp_status call_robot_info(void *s) { return srp_robot_get_info(g_robot, (srp_robot_info *)s); }
static srp_status call_robot_joint(void *s) { return srp_robot_joint(g_robot, 0, (srp_joint_info *)s); }
static srp_status call_plan_robot_options(void *s) {
  srp_task_plan *out = NULL;
  srp_plan_options *o = (srp_plan_options *)s;
  srp_status st;
  o->robot = g_robot;
  st = srp_plan(g.catalog, g.init, g.goal, NULL, o, &out);
  srp_task_plan_destroy(out);
  return st;
}
static srp_status call_sim_options(void *s) {
  srp_sim_robot *out = NULL;
  srp_status st = srp_sim_robot_create(g.catalog, g_robot, g.init, (const srp_sim_options *)s, &out);
  srp_sim_robot_destroy(out);
  return st;
}
static srp_status call_ik_pose(void *s) {
  double q[64];
  return srp_robot_ik(g_robot, (const srp_pose *)s, NULL, g_robot_dof, q);
}
static int32_t fake_trajectory(void *user, int32_t n, int32_t dof, const double *t, const double *p, const double *v) {
  (void)user, (void)n, (void)dof, (void)t, (void)p, (void)v;
  return 0;
}
static int32_t fake_gripper(void *user, double opening, int32_t close) {
  (void)user, (void)opening, (void)close;
  return 0;
}

void section_robot(void) {
  srp_robot *r = (srp_robot *)&g;
  srp_robot_info info;
  srp_joint_info joint;
  srp_pose pose;
  srp_plan_options options;
  srp_action_motion motion;
  srp_motion_segment segment;
  srp_controller controller;
  srp_execute_options exec_options;
  srp_execution_report *report = (srp_execution_report *)&g;
  srp_execution_summary summary;
  srp_execution_step step;
  srp_sim_options sim_options;
  srp_sim_robot *sim = (srp_sim_robot *)&g;
  srp_scene *scene = (srp_scene *)&g;
  srp_task_plan *tp = (srp_task_plan *)&g;
  double q[64], times[4];
  int32_t n = 0, i;
  char path[4096];
  static const poke bad_motion_options[] = {
      P_I32(srp_plan_options, use_table_from_base, 2, "use_table_from_base"),
      P_F64(srp_plan_options, table_size_x, NAN, "table_size_x"),
      P_F64(srp_plan_options, table_size_y, -1.0, "table_size"),
      P_F64(srp_plan_options, velocity_scale, 0.0, "velocity_scale"),
      P_F64(srp_plan_options, velocity_scale, 1.5, "velocity_scale"),
      P_F64(srp_plan_options, velocity_scale, INFINITY, "velocity_scale"),
      P_F64(srp_plan_options, motion_time_limit_s, NAN, "motion_time_limit_s"),
      P_F64(srp_plan_options, motion_time_limit_s, 0.0, "motion_time_limit_s"),
      P_I32(srp_plan_options, max_replans, -1, "max_replans"),
  };
  static const poke bad_sim_options[] = {
      P_I32(srp_sim_options, sensor_noise, 2, "sensor_noise"),
      P_I32(srp_sim_options, fail_trajectory, -2, "fail_trajectory"),
      P_F64(srp_sim_options, table_size_x, NAN, "table_size_x"),
      P_F64(srp_sim_options, table_size_y, 0.0, "table_size"),
  };

  VOID(srp_robot_destroy(NULL));
  FAILS(srp_robot_load(NULL, &r), SRP_E_INVALID_ARG, "config_path");
  CHECK(r == NULL);
  FAILS(srp_robot_load(SRP_DATA_DIR "/robots/fetch_like.robot.json", NULL), SRP_E_INVALID_ARG, "out");
  /* srp.h documents SRP_E_IO here (catalogs, scenes and domains say SRP_E_NOT_FOUND). */
  FAILS(srp_robot_load("/nonexistent/robot.json", &r), SRP_E_IO, "/nonexistent/robot.json");
  snprintf(path, sizeof path, "%s/bad_robot.json", g.dir);
  CHECK(write_file(path, "{\"urdf\": 1e999"));
  FAILS(srp_robot_load(path, &r), SRP_E_FORMAT, "bad_robot.json");
  CHECK(write_file(path, "{\"urdf\": \"missing.urdf\"}"));
  ANY(srp_robot_load(path, &r));
  srp_robot_destroy(r);
  r = NULL;
  if (srp_robot_load(SRP_DATA_DIR "/robots/fetch_like.robot.json", &g_robot) != SRP_OK) {
    fprintf(stderr, "c_abuse_test: robot: %s\n", srp_last_error());
    ++g_failed;
    return;
  }
  info.struct_size = sizeof info;
  OK(srp_robot_get_info(g_robot, &info));
  g_robot_dof = info.dof;
  CHECK(g_robot_dof > 0 && g_robot_dof <= 64);
  FAILS(srp_robot_get_info(NULL, &info), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_get_info(g_robot, NULL), SRP_E_INVALID_ARG, "out");
  RUN_STRUCT_SIZES("srp_robot_get_info", call_robot_info, info);
  joint.struct_size = sizeof joint;
  FAILS(srp_robot_joint(NULL, 0, &joint), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_joint(g_robot, 0, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_robot_joint(g_robot, -1, &joint), SRP_E_INVALID_ARG, "index");
  FAILS(srp_robot_joint(g_robot, g_robot_dof, &joint), SRP_E_INVALID_ARG, "index");
  RUN_STRUCT_SIZES("srp_robot_joint", call_robot_joint, joint);

  /* Kinematics: counts, NULLs, NaN / out-of-limit joints, bad poses. */
  for (i = 0; i < g_robot_dof; ++i) {
    joint.struct_size = sizeof joint;
    q[i] = srp_robot_joint(g_robot, i, &joint) == SRP_OK ? joint.home : 0;
  }
  OK(srp_robot_fk(g_robot, q, g_robot_dof, &pose));
  FAILS(srp_robot_fk(NULL, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_fk(g_robot, NULL, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, NULL), SRP_E_INVALID_ARG, "out_base_from_tcp");
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof - 1, &pose), SRP_E_INVALID_ARG, "num_joints");
  FAILS(srp_robot_fk(g_robot, q, -1, &pose), SRP_E_INVALID_ARG, "num_joints");
  FAILS(srp_robot_fk(g_robot, q, INT32_MAX, &pose), SRP_E_INVALID_ARG, "num_joints");
  q[0] = NAN;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  q[0] = 1e300;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_camera_pose(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  FAILS(srp_robot_ik(g_robot, &pose, q, g_robot_dof, times), SRP_E_INVALID_ARG, "seed");
  q[0] = INFINITY;
  FAILS(srp_robot_fk(g_robot, q, g_robot_dof, &pose), SRP_E_INVALID_ARG, "q");
  OK(srp_robot_camera_pose(g_robot, NULL, 0, &pose)); /* NULL q: home */
  FAILS(srp_robot_camera_pose(NULL, NULL, 0, &pose), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_camera_pose(g_robot, NULL, 0, NULL), SRP_E_INVALID_ARG, "out_base_from_camera");
  pose = pose_at(0.5, 0, 0.8);
  FAILS(srp_robot_ik(NULL, &pose, NULL, g_robot_dof, q), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_robot_ik(g_robot, NULL, NULL, g_robot_dof, q), SRP_E_INVALID_ARG, "base_from_tcp");
  FAILS(srp_robot_ik(g_robot, &pose, NULL, g_robot_dof, NULL), SRP_E_INVALID_ARG, "out_q");
  FAILS(srp_robot_ik(g_robot, &pose, NULL, 0, q), SRP_E_INVALID_ARG, "num_joints");
  RUN_POKES("srp_robot_ik", call_ik_pose, pose, k_bad_poses, SRP_E_INVALID_ARG);
  pose = pose_at(50, 0, 0); /* out of reach */
  FAILS(srp_robot_ik(g_robot, &pose, NULL, g_robot_dof, q), SRP_E_NO_SOLUTION, "");

  /* srp_plan with a robot: the motion options are checked before any planning. */
  srp_plan_options_init(&options);
  RUN_POKES("srp_plan", call_plan_robot_options, options, bad_motion_options, SRP_E_INVALID_ARG);
  options.robot = g_robot;
  options.use_table_from_base = 1;
  options.table_from_base.q[0] = 0;
  FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, &options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_plan(g.catalog, g.init, g.goal, NULL, &options, &tp), SRP_E_INVALID_ARG, "table_from_base");
  CHECK(tp == NULL);
  options.table_from_base = pose_at(0, 0, 0);
  FAILS(srp_plan(g.catalog, g.empty, g.goal, NULL, &options, &tp), SRP_E_INVALID_ARG,
        "camera_from_table"); /* the empty scene has no table frame */

  /* Motion getters of a plan made without a robot. */
  motion.struct_size = sizeof motion;
  segment.struct_size = sizeof segment;
  FAILS(srp_task_plan_motion(NULL, 0, &motion), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_motion(g.plan, 0, &motion), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_segment(NULL, 0, 0, &segment), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_segment(g.plan, 0, 0, &segment), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_segment_points(NULL, 0, 0, times, NULL, NULL, 4), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_segment_points(g.plan, -1, 0, times, NULL, NULL, 4), SRP_E_NOT_FOUND, "robot");
  FAILS(srp_task_plan_replans(NULL, &n), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_task_plan_replans(g.plan, &n), SRP_E_NOT_FOUND, "robot");

  /* Execution: NULLs, a plan without motion, a controller without its required callbacks. */
  VOID(srp_controller_init(NULL));
  VOID(srp_execute_options_init(NULL));
  VOID(srp_execution_report_destroy(NULL));
  srp_controller_init(&controller);
  controller.execute_trajectory = fake_trajectory;
  controller.set_gripper = fake_gripper;
  srp_execute_options_init(&exec_options);
  FAILS(srp_execute(g.catalog, g_robot, g.plan, &controller, &exec_options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_execute(NULL, g_robot, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "catalog");
  CHECK(report == NULL);
  FAILS(srp_execute(g.catalog, NULL, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_execute(g.catalog, g_robot, NULL, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "plan");
  FAILS(srp_execute(g.catalog, g_robot, g.plan, &controller, &exec_options, &report), SRP_E_INVALID_ARG, "motion");
  summary.struct_size = sizeof summary;
  step.struct_size = sizeof step;
  FAILS(srp_execution_report_summary(NULL, &summary), SRP_E_INVALID_ARG, "report");
  FAILS(srp_execution_report_step(NULL, 0, &step), SRP_E_INVALID_ARG, "report");
  FAILS(srp_execution_report_scene(NULL, &scene), SRP_E_INVALID_ARG, "report");
  CHECK(scene == NULL);

  /* The simulated robot. */
  VOID(srp_sim_options_init(NULL));
  VOID(srp_sim_robot_destroy(NULL));
  srp_sim_options_init(&sim_options);
  FAILS(srp_sim_robot_create(g.catalog, g_robot, g.init, &sim_options, NULL), SRP_E_INVALID_ARG, "out");
  FAILS(srp_sim_robot_create(NULL, g_robot, g.init, &sim_options, &sim), SRP_E_INVALID_ARG, "catalog");
  CHECK(sim == NULL);
  FAILS(srp_sim_robot_create(g.catalog, NULL, g.init, &sim_options, &sim), SRP_E_INVALID_ARG, "robot");
  FAILS(srp_sim_robot_create(g.catalog, g_robot, NULL, &sim_options, &sim), SRP_E_INVALID_ARG, "truth");
  FAILS(srp_sim_robot_create(g.catalog, g_robot, g.empty, &sim_options, &sim), SRP_E_INVALID_ARG, "truth");
  RUN_STRUCT_SIZES("srp_sim_robot_create", call_sim_options, sim_options);
  RUN_POKES("srp_sim_robot_create", call_sim_options, sim_options, bad_sim_options, SRP_E_INVALID_ARG);
  FAILS(srp_sim_robot_controller(NULL, &controller), SRP_E_INVALID_ARG, "sim");
  FAILS(srp_sim_robot_scene(NULL, &scene), SRP_E_INVALID_ARG, "sim");
  if (srp_sim_robot_create(g.catalog, g_robot, g.init, NULL, &sim) == SRP_OK) {
    FAILS(srp_sim_robot_controller(sim, NULL), SRP_E_INVALID_ARG, "out");
    controller.struct_size = 0;
    FAILS(srp_sim_robot_controller(sim, &controller), SRP_E_INVALID_ARG, "struct_size");
    controller.struct_size = sizeof controller;
    OK(srp_sim_robot_controller(sim, &controller));
    FAILS(srp_sim_robot_scene(sim, NULL), SRP_E_INVALID_ARG, "out");
    OK(srp_sim_robot_scene(sim, &scene));
    srp_scene_destroy(scene);
    scene = NULL;
    srp_sim_robot_destroy(sim);
  } else {
    ++g_failed;
    fprintf(stderr, "c_abuse_test: srp_sim_robot_create: %s\n", srp_last_error());
  }
  srp_robot_destroy(g_robot);
  g_robot = NULL;
}
