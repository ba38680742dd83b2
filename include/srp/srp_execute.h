/*
 * libsrp — execution: srp_execute over a controller, and the simulated robot.
 *
 * Part of the public C ABI: include <srp/srp.h>, which includes this sub-header (inside its
 * extern "C" block) after the core declarations and the sub-headers before it; the conventions
 * are at the top of srp.h.
 * It uses the types of srp_plan.h and srp_perceive.h.
 */
#ifndef SRP_SRP_EXECUTE_H
#define SRP_SRP_EXECUTE_H

#ifndef SRP_SRP_H
#error "include <srp/srp.h>: it includes this sub-header, in order"
#endif

/* ---------------------------------------------------------------------------------------------
 * Execution (srp_execute): runs a plan made with a robot through a controller — the host's arm
 * driver as callbacks, or the built-in simulated robot (srp_sim_robot). After each place, when
 * the controller can observe, the scene is re-perceived (DIGEST seeded with the expected scene) and
 * its graph compared with the expected one; a failed callback or a deviation replans task and
 * motion from what was observed (else from the expected state), at most max_replans times.
 * Callbacks are called on the calling thread, in order, and block until done.
 * ------------------------------------------------------------------------------------------- */
typedef struct srp_execution_step {
  uint32_t struct_size;
  int32_t index;             /* in execution order; replans continue counting */
  const char *action;        /* "(place-on mug plate)"; valid during a report callback, or until the
                                report is destroyed */
  int32_t success;
  const char *message;       /* why it failed, else "" */
  const char *observed;      /* the observed relations ("mug on plate; ..."), "" when not perceived */
  double seconds;
} srp_execution_step;

typedef struct srp_controller {
  uint32_t struct_size;
  void *user;
  /* Required. Runs num_points states (times[i] s from the start; positions/velocities row-major
   * num_points x dof, the robot's arm joints in srp_robot_joint order) to the end. 0 = done,
   * nonzero = the arm failed (execution replans). */
  int32_t (*execute_trajectory)(void *user, int32_t num_points, int32_t dof, const double *times,
                                const double *positions, const double *velocities);
  /* Required. close = 1: grasp (0 = an object is held, nonzero = nothing grasped); close = 0: open
   * to `opening` metres (0 = done). */
  int32_t (*set_gripper)(void *user, double opening, int32_t close);
  /* Optional (NULL). The arm's joint positions now, dof values; 0 = filled. */
  int32_t (*joint_state)(void *user, double *q, int32_t dof);
  /* Optional (NULL = open loop). Fills a fresh RGB-D frame whose views stay valid until the next
   * call or the end of srp_execute; 0 = filled. */
  int32_t (*observe)(void *user, srp_frame *out);
  /* Optional. After every step; nonzero cancels the execution. */
  int32_t (*report)(void *user, const srp_execution_step *step);
} srp_controller;

/* Sets struct_size and every callback to NULL. */
SRP_API void srp_controller_init(srp_controller *controller);

typedef struct srp_execute_options {
  uint32_t struct_size;
  int32_t max_replans;       /* >= 0; 3 */
  int32_t perceive;          /* 0 or 1: re-perceive after each place when the controller observes; 1 */
  int32_t particles;         /* re-perception, per object; 200 */
  int32_t iterations;        /* re-perception, per hypothesis; 120 */
  int32_t threads;           /* re-perception; 0 = all cores; 1 */
  double confirm_distance;   /* metres: an estimate this close to the expected pose confirms it; 0.03 */
} srp_execute_options;
SRP_API void srp_execute_options_init(srp_execute_options *options);

typedef struct srp_execution_report srp_execution_report;

/* Executes `plan` (made by srp_plan with options.robot = robot, from the same catalog). Returns
 * SRP_OK when the execution ran to a conclusion (see the report: success, cancelled, message),
 * SRP_E_INVALID_ARG (NULL, a plan without motion, a controller without execute_trajectory or
 * set_gripper, bad options), or the errors of re-perception. */
SRP_API srp_status srp_execute(const srp_catalog *catalog, const srp_robot *robot, const srp_task_plan *plan,
                               const srp_controller *controller, const srp_execute_options *options,
                               srp_execution_report **out);
SRP_API void srp_execution_report_destroy(srp_execution_report *report);

typedef struct srp_execution_summary {
  uint32_t struct_size;
  int32_t success;           /* every step ran and the goal's relations hold in the final scene */
  int32_t cancelled;
  int32_t replans;
  int32_t num_steps;
  int32_t final_observed;    /* 1: the final scene was perceived, 0: it is the expected one */
  double seconds;
  const char *message;       /* why it stopped when not successful, else "" */
} srp_execution_summary;
SRP_API srp_status srp_execution_report_summary(const srp_execution_report *report, srp_execution_summary *out);
SRP_API srp_status srp_execution_report_step(const srp_execution_report *report, int32_t index, srp_execution_step *out);
/* A new scene handle with the final scene (caller destroys it). */
SRP_API srp_status srp_execution_report_scene(const srp_execution_report *report, srp_scene **out);

/* ---- The simulated robot: a controller over a true scene ------------------------------------
 * Moves the arm kinematically (a collision of the arm with the scene fails the trajectory),
 * grasps the object between the fingers, lets released objects settle (Bullet), and observes the
 * scene from the robot's head camera through a Kinect-like depth model. One thread at a time. */
typedef struct srp_sim_robot srp_sim_robot;

typedef struct srp_sim_options {
  uint32_t struct_size;
  uint64_t seed;             /* sensor noise; 1 */
  int32_t sensor_noise;      /* 0 or 1; 1 */
  int32_t fail_trajectory;   /* this (0-based) trajectory call fails, to test replanning; -1 = none */
  double table_size_x, table_size_y; /* metres; 1.2 x 0.8 */
} srp_sim_options;
SRP_API void srp_sim_options_init(srp_sim_options *options);

/* `truth` needs a table frame; the robot stands where its config says. The catalog and robot must
 * outlive the simulator. */
SRP_API srp_status srp_sim_robot_create(const srp_catalog *catalog, const srp_robot *robot, const srp_scene *truth,
                                        const srp_sim_options *options, srp_sim_robot **out);
SRP_API void srp_sim_robot_destroy(srp_sim_robot *sim);
/* Fills *out with callbacks driving this simulator (user = sim). */
SRP_API srp_status srp_sim_robot_controller(srp_sim_robot *sim, srp_controller *out);
/* A new scene handle with the simulator's true scene now (the head camera's frame). */
SRP_API srp_status srp_sim_robot_scene(const srp_sim_robot *sim, srp_scene **out);

#endif /* SRP_SRP_EXECUTE_H */
