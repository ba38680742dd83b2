"""ros_graph_test.py perception: srp_perception_node on a rosbag of ycbv-dev frames against
`srp estimate` on the same frames, detections and seed; then its handling of bad input."""
import json
import os
import subprocess
import time

import numpy as np
import rosbag
import rospy
from geometry_msgs.msg import PoseArray
from PIL import Image as PilImage
from sensor_msgs.msg import CameraInfo, Image
from srp_msgs.msg import Detection, DetectionArray

from ros_graph_test import Rosout, wait_until

SCENE = "ycbv-dev/test/000000"
FRAMES = (1, 2)  # 16UC1 + rgb8, then 32FC1 + bgr8
ESTIMATE = {"particles": 60, "iterations": 60, "seed": 7}
NS = "/head_camera/"


def frame_inputs(data, frame):
    scene = os.path.join(data, SCENE)
    cam = json.load(open(os.path.join(scene, "scene_camera.json")))[str(frame)]
    gts = json.load(open(os.path.join(scene, "scene_gt.json")))[str(frame)]
    infos = json.load(open(os.path.join(scene, "scene_gt_info.json")))[str(frame)]
    dets = [{"bbox": info["bbox_visib"], "label": gt["obj_id"], "score": 0.9 - 0.1 * k}
            for k, (gt, info) in enumerate(zip(gts, infos))]
    depth = np.array(PilImage.open(os.path.join(scene, "depth/%06d.png" % frame))).astype(np.uint16)
    rgb = np.array(PilImage.open(os.path.join(scene, "rgb/%06d.png" % frame)))
    return cam, dets, depth, rgb


def srp_estimate(build_dir, data, frame, work):
    """`srp estimate`'s scene of the frame: [(id, p, q)]."""
    cam, dets, depth, _ = frame_inputs(data, frame)
    k = cam["cam_K"]
    cam_path, det_path, out = (os.path.join(work, "%s-%d.json" % (n, frame)) for n in ("camera", "det", "scene"))
    json.dump({"fx": k[0], "fy": k[4], "cx": k[2], "cy": k[5], "width": depth.shape[1], "height": depth.shape[0],
               "depth_scale": cam["depth_scale"]}, open(cam_path, "w"))
    json.dump({"detections": dets}, open(det_path, "w"))
    scene = os.path.join(data, SCENE)
    argv = [os.path.join(build_dir, "bin/srp"), "estimate", "--catalog", os.path.join(data, "ycbv-dev/models"),
            "--depth", os.path.join(scene, "depth/%06d.png" % frame), "--camera", cam_path, "--detections", det_path,
            "--count", str(len(dets)), "--out", out] + sum([["--" + n, str(v)] for n, v in ESTIMATE.items()], [])
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
    return [(o["id"], o["pose"]["p"], o["pose"]["q"]) for o in json.load(open(out))["objects"]]


def messages(data, frame, stamp, depth_f32, bgr):
    """The frame's rgb, depth, CameraInfo and detections messages, stamped `stamp`."""
    cam, dets, depth, rgb = frame_inputs(data, frame)
    header = lambda: rospy.Header(stamp=stamp, frame_id="head_camera_rgb_optical_frame")
    h, w = depth.shape
    info = CameraInfo(header=header(), width=w, height=h, distortion_model="plumb_bob", D=[0.0] * 5)
    k = cam["cam_K"]
    info.K = k
    info.P = [k[0], 0, k[2], 0, 0, k[4], k[5], 0, 0, 0, 1, 0]
    if depth_f32:
        # The same float metres srp estimate reads from the PNG: value * depth_scale mm.
        metres = (depth.astype(np.float64) * (cam["depth_scale"] / 1000.0)).astype(np.float32)
        d = Image(header=header(), height=h, width=w, encoding="32FC1", step=4 * w, data=metres.tobytes())
    else:
        d = Image(header=header(), height=h, width=w, encoding="16UC1", step=2 * w, data=depth.astype("<u2").tobytes())
    pixels = rgb[:, :, ::-1] if bgr else rgb
    c = Image(header=header(), height=h, width=w, encoding="bgr8" if bgr else "rgb8", step=3 * w,
              data=np.ascontiguousarray(pixels).tobytes())
    det = DetectionArray(header=header(), detections=[
        Detection(x=x["bbox"][0], y=x["bbox"][1], width=x["bbox"][2], height=x["bbox"][3], label=x["label"],
                  score=x["score"]) for x in dets])
    return {"rgb/image_raw": c, "depth_registered/image_raw": d, "rgb/camera_info": info, "detections": det}


def write_bag(path, data):
    with rosbag.Bag(path, "w") as bag:
        for i, frame in enumerate(FRAMES):
            stamp = rospy.Time(1000 + i)
            for topic, msg in messages(data, frame, stamp, depth_f32=i == 1, bgr=i == 1).items():
                bag.write(NS + topic, msg, stamp)


class Poses:
    def __init__(self):
        self.by_stamp = {}
        self.sub = rospy.Subscriber(NS + "srp_perception/poses", PoseArray, self.on, queue_size=10)

    def on(self, msg):
        self.by_stamp[msg.header.stamp.to_sec()] = msg


def check_equal(frame, expected, got):
    assert len(got.poses) == len(expected), "frame %d: %d poses, srp estimate %d" % (frame, len(got.poses), len(expected))
    for k, ((oid, p, q), pose) in enumerate(zip(expected, got.poses)):
        gp = [pose.position.x, pose.position.y, pose.position.z]
        gq = [pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z]
        # Scene JSON keeps 9 significant digits or more: equal estimates agree to far below 1e-6.
        dp = max(abs(a - b) for a, b in zip(gp, p))
        dq = max(abs(a - b) for a, b in zip(gq, q))
        print("frame %d object %d (id %d): |dp| %.2e m, |dq| %.2e" % (frame, k, oid, dp, dq))
        assert dp < 1e-6 and dq < 1e-6, "frame %d object %d: node %s %s, srp estimate %s %s" % (frame, k, gp, gq, p, q)


def publish_bad_input(data, pubs, rosout):
    """Each kind of bad input gives its error; the node keeps running."""
    def send(msgs, skip=()):
        for topic, msg in msgs.items():
            if topic not in skip:
                pubs[topic].publish(msg)

    bad = messages(data, FRAMES[0], rospy.Time(2000), False, False)
    bad["depth_registered/image_raw"].encoding = "yuv422"
    send(bad)
    rosout.wait_for("srp_perception", "encoding 'yuv422'", 20)
    send(messages(data, FRAMES[0], rospy.Time(999), False, False))
    rosout.wait_for("srp_perception", "out-of-order stamps", 20)
    uncalibrated = messages(data, FRAMES[0], rospy.Time(2001), False, False)
    uncalibrated["rgb/camera_info"].K = [0.0] * 9
    send(uncalibrated)
    rosout.wait_for("srp_perception", "no intrinsics", 20)


def run(graph, build_dir, data, work):
    expected = {f: srp_estimate(build_dir, data, f, work) for f in FRAMES}
    bag = os.path.join(work, "ycbv.bag")
    write_bag(bag, data)
    rosout = Rosout()
    poses = Poses()
    node = graph.node("srp_perception", "srp_perception_node", dict(
        catalog=os.path.join(data, "ycbv-dev/models"), depth_unit_mm=0.1, threads=2, **ESTIMATE), ns="head_camera")
    # rosbag play waits for the node's subscriptions (all four topics) before it plays.
    player = graph.start("rosbag_play", ["rosbag", "play", "--wait-for-subscribers", "-q", bag])
    wait_until("the poses of both frames", lambda: len(poses.by_stamp) == len(FRAMES) or node.poll() is not None, 240)
    assert node.poll() is None, "srp_perception_node exited"
    for i, f in enumerate(FRAMES):
        check_equal(f, expected[f], poses.by_stamp[1000.0 + i])
    player.wait(30)

    pubs = {t: rospy.Publisher(NS + t, type(m), queue_size=5) for t, m in messages(data, FRAMES[0], rospy.Time(0), False, False).items()}
    wait_until("the node's subscriptions", lambda: all(p.get_num_connections() > 0 for p in pubs.values()), 20)
    publish_bad_input(data, pubs, rosout)
    # No CameraInfo at all: depth frames arrive, nothing is estimated, the watchdog says why.
    for i in range(4):
        msgs = messages(data, FRAMES[0], rospy.Time(2002 + i), False, False)
        for topic in ("rgb/image_raw", "depth_registered/image_raw", "detections"):
            pubs[topic].publish(msgs[topic])
        time.sleep(0.8)
    rosout.wait_for("srp_perception", "no CameraInfo", 10)
    # Still running: the next good frame is estimated as before.
    for topic, msg in messages(data, FRAMES[0], rospy.Time(3000), False, False).items():
        pubs[topic].publish(msg)
    wait_until("the poses after bad input", lambda: 3000.0 in poses.by_stamp or node.poll() is not None, 120)
    assert node.poll() is None, "srp_perception_node exited after bad input"
    check_equal(FRAMES[0], expected[FRAMES[0]], poses.by_stamp[3000.0])
