#!/usr/bin/python3
"""The ROS tests (docs/ros.md), each in a real ROS graph: a rosmaster this script starts on a free
port, the nodes as processes, this script as a rospy node.

  ros_graph_test.py BUILD_DIR SOURCE_DIR perception SHARED_DATA_DIR
      A rosbag written from ycbv-dev frames (16UC1 + rgb8, 32FC1 + bgr8, CameraInfo and the
      ground-truth visible boxes as srp_msgs/DetectionArray) is played (rosbag play) to
      srp_perception_node: its poses equal `srp estimate`'s on the same frames, detections and
      seed. Then bad input (an unknown encoding, an out-of-order stamp, an uncalibrated
      CameraInfo, no CameraInfo at all) gives ROS errors naming it, and the node still estimates
      the next good frame. Exit 77 (skipped) without the data.
  ros_graph_test.py BUILD_DIR SOURCE_DIR tray [stall]
      The tray-setting loop through ROS: the simulated robot shows the goal (data/tray_goal.json),
      srp_task_node remembers it; the simulated robot is restarted on the start
      (data/tray_init.json) and "set the table" plans and executes through its action servers.
      With `stall` the arm's second goal is accepted and never finished (a dead controller: the
      controller times out) and its ninth is aborted; each fails its step and execution replans.
"""
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

SKIP = 77


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Graph:
    """A rosmaster on a free port and the processes started in it."""

    def __init__(self, build_dir, work):
        self.build_dir, self.work, self.procs = build_dir, work, []
        port = free_port()
        os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
        os.environ["ROS_IP"] = "127.0.0.1"
        os.environ["ROS_HOME"] = os.environ["ROS_LOG_DIR"] = work
        os.environ["PYTHONPATH"] = os.path.join(build_dir, "bindings/ros/ros_python") + ":" + os.environ.get("PYTHONPATH", "")
        self.master = self.start("rosmaster", ["rosmaster", "--core", "-p", str(port)])
        import rosgraph
        deadline = time.time() + 20
        while not rosgraph.is_master_online():
            if time.time() > deadline:
                raise RuntimeError("rosmaster did not come up on port %d" % port)
            time.sleep(0.1)

    def start(self, name, argv):
        log = open(os.path.join(self.work, name + ".log"), "w")
        p = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        p.log_path = log.name
        self.procs.append(p)
        return p

    def node(self, name, program, params, remaps=(), ns=""):
        argv = [os.path.join(self.build_dir, "bin", program), "__name:=" + name] + list(remaps)
        if ns:
            argv.append("__ns:=" + ns)
        argv += ["_%s:=%s" % (k, v) for k, v in params.items()]
        return self.start(name, argv)

    def stop(self, p):
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()

    def close(self):
        for p in reversed(self.procs):
            self.stop(p)


def show_logs(graph):
    for p in graph.procs:
        with open(p.log_path) as f:
            text = f.read()
        print("---- %s (exit %s)\n%s" % (p.args[0], p.poll(), text[-6000:]))


class Rosout:
    """The graph's log messages (/rosout), to look for a node's errors."""

    def __init__(self):
        import rospy
        from rosgraph_msgs.msg import Log
        self.msgs = []
        self.sub = rospy.Subscriber("/rosout", Log, self.msgs.append, queue_size=100)

    def wait_for(self, node, text, timeout):
        from rosgraph_msgs.msg import Log
        deadline = time.time() + timeout
        while time.time() < deadline:
            for m in list(self.msgs):
                if m.level >= Log.ERROR and m.name.endswith(node) and text in m.msg:
                    return m.msg
            time.sleep(0.05)
        raise AssertionError("no error from %s containing %r within %.0f s; errors seen: %s" % (
            node, text, timeout, [m.msg for m in self.msgs if m.level >= Log.ERROR]))


def wait_until(what, predicate, timeout):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))


if __name__ == "__main__":
    build_dir, source_dir, case = sys.argv[1], sys.argv[2], sys.argv[3]
    work = tempfile.mkdtemp(prefix="srp-ros-%s-" % case)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    sys.path.insert(0, os.path.join(build_dir, "bindings/ros/ros_python"))
    if case == "perception":
        import perception_case as c
        data = sys.argv[4]
        if not os.path.isdir(os.path.join(data, "ycbv-dev")):
            print("skipped: no %s/ycbv-dev" % data)
            sys.exit(SKIP)
        run = lambda g: c.run(g, build_dir, data, work)
    elif case == "tray":
        import tray_case as c
        run = lambda g: c.run(g, source_dir, work, stall="stall" in sys.argv[4:])
    else:
        sys.exit("unknown case " + case)
    t0 = time.time()
    graph = Graph(build_dir, work)
    ok = False
    try:
        import rospy
        rospy.init_node("srp_ros_test", anonymous=True, disable_signals=True)
        run(graph)
        ok = True
    finally:
        if not ok:
            show_logs(graph)
        graph.close()
    print("%s: passed in %.1f s" % (case, time.time() - t0))
