"""Robots (srp_robot_*) and plans with motion (PlanOptions.robot, srp_task_plan_motion/segment*)."""
import numpy as np
import pytest

import srp


@pytest.fixture(scope="module")
def robot(data):
    with srp.Robot.load(data / "robots" / "fetch_like.robot.json") as r:
        yield r


def test_robot_model(robot):
    info = robot.info()
    assert info.name == "fetch_like" and info.dof == len(robot.joints()) > 0
    assert info.table_from_base.shape == (7,) and info.has_camera == 1
    j = robot.joint(0)
    assert j.lower < j.home < j.upper and j.type in (srp.SRP_JOINT_REVOLUTE, srp.SRP_JOINT_CONTINUOUS,
                                                      srp.SRP_JOINT_PRISMATIC)
    home = np.array([j.home for j in robot.joints()])
    tcp = robot.fk(home)
    q = robot.ik(tcp, home)
    assert q.shape == (info.dof,)
    np.testing.assert_allclose(robot.fk(q)[:3], tcp[:3], atol=2e-3)
    assert robot.ik(tcp).shape == (info.dof,)  # seed None: from home
    np.testing.assert_allclose(robot.camera_pose(), robot.camera_pose(home))


def test_robot_errors(robot, tmp_path):
    with pytest.raises(srp.InvalidArgError, match="num_joints"):
        robot.fk([0.0, 0.0])
    with pytest.raises(srp.InvalidArgError, match="1-D"):
        robot.fk(np.zeros((2, 7)))
    with pytest.raises(srp.InvalidArgError, match="index"):
        robot.joint(99)
    with pytest.raises(srp.NoSolutionError):
        robot.ik([50.0, 0, 0, 1, 0, 0, 0])  # 50 m away
    with pytest.raises((srp.NotFoundError, srp.IoError)):
        srp.Robot.load(tmp_path / "none.robot.json")
    bad = tmp_path / "bad.robot.json"
    bad.write_text("{")
    with pytest.raises(srp.FormatError):
        srp.Robot.load(bad)
    with pytest.raises(srp.InvalidArgError, match="srp.Robot"):
        srp.PlanOptions(robot="fetch")


def test_plan_with_motion(catalog, robot, data):
    with srp.Scene.load_json(data / "tray_init.json") as init, \
            srp.Scene.load_json(data / "tray_goal.json") as goal:
        opts = srp.PlanOptions(robot=robot, motion_time_limit_s=2.0, motion_seed=5)
        assert opts.velocity_scale == 1.0 and opts.robot
        placed = srp.PlanOptions(use_table_from_base=1, table_from_base=[0, -0.7, -0.72, 1, 0, 0, 0])
        assert list(placed.table_from_base.p) == [0, -0.7, -0.72]  # read back as the raw srp_pose
        with srp.plan(catalog, init, goal, options=opts) as p:
            n = len(p)
            assert n > 0 and p.replans() >= 0
            dof = robot.info().dof
            for i in range(n):
                m = p.motion(i)
                assert m.pick == (1 if p.action(i).relation == srp.SRP_REL_HOLDING else 0)
                assert m.num_segments > 0 and m.duration_s > 0
                for k in range(m.num_segments):
                    seg = p.segment(i, k)
                    t, pos, vel = p.segment_points(i, k)
                    assert t.shape == (seg.num_points,) and pos.shape == vel.shape == (seg.num_points, dof)
                    assert t[0] == 0 and abs(t[-1] - seg.duration_s) < 1e-9 and np.all(np.diff(t) > 0)
                    np.testing.assert_allclose(vel[[0, -1]], 0, atol=1e-9)  # rest to rest
            assert p.segment(-1, 0).kind == srp.SRP_SEGMENT_HOME
            with pytest.raises(srp.InvalidArgError):
                p.motion(n)
        with srp.plan(catalog, init, goal) as task_only:
            with pytest.raises(srp.NotFoundError):
                task_only.motion(0)
