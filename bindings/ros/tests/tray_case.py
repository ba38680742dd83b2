"""ros_graph_test.py tray: the tray-setting loop through ROS against the simulated robot's
action servers (goal demonstration, then "set the table"); with stall, a dead arm controller."""
import os

import rospy
from srp_msgs.msg import ExecutionProgress
from srp_msgs.srv import RememberGoal, SetTable

from ros_graph_test import Rosout, wait_until

CAMERA = ["depth_registered/image_raw:=/head_camera/depth_registered/image_raw",
          "rgb/camera_info:=/head_camera/rgb/camera_info", "detections:=/head_camera/detections"]
# What data/tray_goal.json shows: the plate in the tray, the bowl on the plate.
GOAL_RELATIONS = ("in(plate,tray)", "on(bowl,plate)")


def sim_robot(graph, data, scene, work, **extra):
    return graph.node("srp_sim_robot", "srp_sim_robot_node", dict(
        robot=os.path.join(data, "robots/fetch_like.robot.json"), scene=os.path.join(data, scene),
        scratch_dir=os.path.join(work, "sim"), **extra))


def run(graph, source_dir, work, stall):
    data = os.path.join(source_dir, "data")
    rosout = Rosout()
    progress = []
    rospy.Subscriber("/srp_task/progress", ExecutionProgress, progress.append, queue_size=50)
    # The goal, shown to the robot.
    sim = sim_robot(graph, data, "tray_goal.json", work)
    # The simulator lets a released object settle (Bullet) before the gripper's goal finishes: seconds
    # on a loaded machine, where a real gripper takes one.
    params = dict(robot=os.path.join(data, "robots/fetch_like.robot.json"), scratch_dir=os.path.join(work, "task"),
                  gripper_timeout_s=30.0)
    if stall:
        # A goal unfinished 2 s after its motion's end is a dead controller.
        params.update(timeout_factor=1.0, timeout_margin_s=2.0)
    task = graph.node("srp_task", "srp_task_node", params, remaps=CAMERA)
    rospy.wait_for_service("/srp_task/remember_goal", 60)
    goal = rospy.ServiceProxy("/srp_task/remember_goal", RememberGoal)()
    print("remember_goal:", goal.success, goal.message)
    assert goal.success, goal.message
    for r in GOAL_RELATIONS:
        assert r in goal.relations, "goal relations %s lack %s" % (goal.relations, r)
    graph.stop(sim)
    # The start: the same objects scattered. With stall the arm's second goal never finishes and its
    # ninth (a transit to the next pick) is aborted.
    sim = sim_robot(graph, data, "tray_init.json", work, **({"stall_goal": 1, "abort_goal": 8} if stall else {}))
    result = rospy.ServiceProxy("/srp_task/set_table", SetTable)()
    print("set_table:", result.success, result.message, "steps", result.steps, "replans", result.replans,
          "%.1f s" % result.seconds)
    # The last step's message may still be on its way when the service answers.
    try:
        wait_until("a progress message per step", lambda: len(progress) >= result.steps, 5)
    finally:
        for p in progress:
            print("  step %d %s: %s %s" % (p.index + 1, p.action, "done" if p.success else "FAILED " + p.message,
                                          p.observed))
    assert task.poll() is None and sim.poll() is None, "a node exited"
    assert result.success, result.message
    assert len(progress) == result.steps, "%d progress messages for %d steps" % (len(progress), result.steps)
    if stall:
        rosout.wait_for("srp_task", "not finished after", 5)
        rosout.wait_for("srp_task", "FollowJointTrajectory goal ABORTED (error_code -4", 5)
        failed = [p for p in progress if not p.success]
        assert len(failed) >= 2 and all("execute_trajectory" in p.message for p in failed[:2]), \
            "no failed steps for the stalled and the aborted goals"
        assert result.replans >= 2, "%d replans after a dead controller and an aborted goal" % result.replans
