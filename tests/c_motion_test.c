/* Robots and motion planning through the C ABI: the bundled Fetch-like robot, FK/IK round trips,
 * the tray task planned with the robot (grasp and place poses, rest-to-rest trajectories within
 * the joint limits, gripper commands in pick/place order), and bad input.
 * argv[1]: a scratch directory. Prints "N passed, N failed". */
#include <srp/srp.h>

#include "c_check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ROBOT SRP_DATA_DIR "/robots/fetch_like.robot.json"

static void robot_basics(const srp_robot *robot) {
  srp_robot_info info;
  srp_joint_info joint;
  double q[7], q2[7], home[7];
  srp_pose tcp, tcp2, camera;
  int32_t i;
  info.struct_size = sizeof info;
  CHECK(srp_robot_get_info(robot, &info) == SRP_OK);
  CHECK(info.dof == 7 && strcmp(info.name, "fetch_like") == 0);
  CHECK(fabs(info.max_opening - 0.10) < 1e-12 && info.has_camera == 1);
  joint.struct_size = sizeof joint;
  for (i = 0; i < 7; ++i) {
    CHECK(srp_robot_joint(robot, i, &joint) == SRP_OK);
    CHECK(joint.lower < joint.upper && joint.max_velocity > 0 && joint.max_acceleration > 0);
    home[i] = joint.home;
    q[i] = 0.5 * joint.home + 0.1;
  }
  CHECK(srp_robot_joint(robot, 0, &joint) == SRP_OK && strcmp(joint.name, "shoulder_pan_joint") == 0);
  CHECK(srp_robot_joint(robot, 2, &joint) == SRP_OK && joint.type == SRP_JOINT_CONTINUOUS);
  CHECK_FAILS(srp_robot_joint(robot, 7, &joint), SRP_E_INVALID_ARG, "index 7");
  /* FK -> IK -> FK reproduces the pose. */
  CHECK(srp_robot_fk(robot, q, 7, &tcp) == SRP_OK);
  CHECK(srp_robot_ik(robot, &tcp, home, 7, q2) == SRP_OK);
  CHECK(srp_robot_fk(robot, q2, 7, &tcp2) == SRP_OK);
  CHECK(fabs(tcp.p[0] - tcp2.p[0]) < 1e-3 && fabs(tcp.p[1] - tcp2.p[1]) < 1e-3 && fabs(tcp.p[2] - tcp2.p[2]) < 1e-3);
  CHECK(fabs(fabs(tcp.q[0] * tcp2.q[0] + tcp.q[1] * tcp2.q[1] + tcp.q[2] * tcp2.q[2] + tcp.q[3] * tcp2.q[3]) - 1) < 1e-5);
  CHECK(srp_robot_ik(robot, &tcp, NULL, 7, q2) == SRP_OK);
  CHECK(srp_robot_camera_pose(robot, NULL, 7, &camera) == SRP_OK && camera.p[2] > 1.0);
  /* Bad input. */
  tcp2 = tcp;
  tcp2.p[0] = 5.0;
  CHECK_FAILS(srp_robot_ik(robot, &tcp2, NULL, 7, q2), SRP_E_NO_SOLUTION, "reaches");
  CHECK_FAILS(srp_robot_fk(robot, q, 6, &tcp), SRP_E_INVALID_ARG, "num_joints");
  CHECK_FAILS(srp_robot_fk(NULL, q, 7, &tcp), SRP_E_INVALID_ARG, "robot");
  CHECK_FAILS(srp_robot_fk(robot, NULL, 7, &tcp), SRP_E_INVALID_ARG, "q");
  q2[0] = 10.0;
  CHECK_FAILS(srp_robot_fk(robot, q2, 7, &tcp), SRP_E_INVALID_ARG, "outside the limits");
  q2[0] = NAN;
  CHECK_FAILS(srp_robot_fk(robot, q2, 7, &tcp), SRP_E_INVALID_ARG, "not finite");
  tcp2.q[0] = tcp2.q[1] = tcp2.q[2] = tcp2.q[3] = 0;
  CHECK_FAILS(srp_robot_ik(robot, &tcp2, NULL, 7, q2), SRP_E_INVALID_ARG, "base_from_tcp");
  info.struct_size = 3;
  CHECK_FAILS(srp_robot_get_info(robot, &info), SRP_E_INVALID_ARG, "struct_size");
}

static void planned_motion(const srp_robot *robot, const srp_catalog *catalog) {
  srp_scene *init = NULL, *goal = NULL;
  srp_task_plan *plan = NULL, *task_only = NULL;
  srp_plan_options options;
  srp_action_motion motion;
  srp_motion_segment seg;
  srp_joint_info joints[7];
  int32_t count = 0, a, s, i, j, replans = -1;
  double *times, *pos, *vel;
  double last_end[7];
  int have_last = 0, joined = 1, within = 1, rest = 1, ordered = 1;
  for (i = 0; i < 7; ++i) {
    joints[i].struct_size = sizeof joints[i];
    srp_robot_joint(robot, i, &joints[i]);
  }
  CHECK(srp_scene_load_json(SRP_DATA_DIR "/tray_init.json", &init) == SRP_OK);
  CHECK(srp_scene_load_json(SRP_DATA_DIR "/tray_goal.json", &goal) == SRP_OK);
  srp_plan_options_init(&options);
  CHECK(srp_plan(catalog, init, goal, NULL, &options, &task_only) == SRP_OK);
  motion.struct_size = sizeof motion;
  CHECK_FAILS(srp_task_plan_motion(task_only, 0, &motion), SRP_E_NOT_FOUND, "without a robot");
  options.robot = robot;
  options.velocity_scale = 2.0;
  CHECK_FAILS(srp_plan(catalog, init, goal, NULL, &options, &plan), SRP_E_INVALID_ARG, "velocity_scale");
  options.velocity_scale = 1.0;
  CHECK(srp_plan(catalog, init, goal, NULL, &options, &plan) == SRP_OK);
  CHECK(srp_task_plan_action_count(plan, &count) == SRP_OK && count >= 2);
  CHECK(srp_task_plan_replans(plan, &replans) == SRP_OK && replans == 0);
  times = (double *)malloc(4096 * sizeof(double));
  pos = (double *)malloc(4096 * 7 * sizeof(double));
  vel = (double *)malloc(4096 * 7 * sizeof(double));
  for (a = 0; a < count; ++a) {
    CHECK(srp_task_plan_motion(plan, a, &motion) == SRP_OK);
    CHECK(motion.pick == (a % 2 == 0));  /* the built-in domain alternates pick, place */
    CHECK(motion.num_segments == 3 && motion.duration_s > 0);
    for (s = 0; s < motion.num_segments; ++s) {
      seg.struct_size = sizeof seg;
      CHECK(srp_task_plan_segment(plan, a, s, &seg) == SRP_OK);
      CHECK(seg.dof == 7 && seg.num_points >= 2 && seg.num_points <= 4096);
      if (seg.num_points > 4096) continue;
      /* Pick: the gripper closes after the approach; place: it opens after the descent. */
      if (s == 1) ordered &= seg.gripper_after == (motion.pick ? SRP_GRIPPER_CLOSE : SRP_GRIPPER_OPEN);
      else ordered &= seg.gripper_after == SRP_GRIPPER_KEEP;
      CHECK(srp_task_plan_segment_points(plan, a, s, times, pos, vel, seg.num_points) == SRP_OK);
      if (have_last)
        for (j = 0; j < 7; ++j) joined &= fabs(pos[j] - last_end[j]) < 1e-9;
      for (j = 0; j < 7; ++j) {
        rest &= vel[j] == 0 && vel[(seg.num_points - 1) * 7 + j] == 0;
        last_end[j] = pos[(seg.num_points - 1) * 7 + j];
      }
      have_last = 1;
      for (i = 0; i < seg.num_points; ++i)
        for (j = 0; j < 7; ++j) {
          within &= pos[i * 7 + j] >= joints[j].lower - 1e-9 && pos[i * 7 + j] <= joints[j].upper + 1e-9;
          within &= fabs(vel[i * 7 + j]) <= joints[j].max_velocity * (1 + 1e-6);
        }
      CHECK(fabs(times[seg.num_points - 1] - seg.duration_s) < 1e-12);
    }
  }
  CHECK(joined && within && rest && ordered);
  seg.struct_size = sizeof seg;
  CHECK(srp_task_plan_segment(plan, -1, 0, &seg) == SRP_OK && seg.kind == SRP_SEGMENT_HOME);
  CHECK_FAILS(srp_task_plan_segment(plan, count, 0, &seg), SRP_E_INVALID_ARG, "action");
  CHECK_FAILS(srp_task_plan_segment(plan, 0, 9, &seg), SRP_E_INVALID_ARG, "segment 9");
  CHECK(srp_task_plan_segment(plan, 0, 0, &seg) == SRP_OK);
  CHECK_FAILS(srp_task_plan_segment_points(plan, 0, 0, times, pos, vel, 1), SRP_E_BUFFER_TOO_SMALL, "capacity_points");
  free(times);
  free(pos);
  free(vel);
  srp_task_plan_destroy(plan);
  srp_task_plan_destroy(task_only);
  srp_scene_destroy(init);
  srp_scene_destroy(goal);
}

int main(int argc, char **argv) {
  srp_robot *robot = NULL;
  srp_catalog *catalog = NULL;
  char path[4096];
  if (argc < 2) return 2;
  CHECK_FAILS(srp_robot_load("/nonexistent/robot.json", &robot), SRP_E_IO, "/nonexistent/robot.json");
  CHECK(robot == NULL);
  CHECK_FAILS(srp_robot_load(NULL, &robot), SRP_E_INVALID_ARG, "config_path");
  CHECK(srp_robot_load(ROBOT, &robot) == SRP_OK && robot != NULL);
  snprintf(path, sizeof path, "%s/tableware", argv[1]);
  CHECK(srp_tableware_write(path, &catalog) == SRP_OK);
  if (robot && catalog) {
    robot_basics(robot);
    planned_motion(robot, catalog);
  }
  srp_robot_destroy(robot);
  srp_robot_destroy(NULL);
  srp_catalog_destroy(catalog);
  printf("%d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
