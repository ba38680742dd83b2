"""srp_execute: a Python controller (open loop), the simulated robot, cancel, callback errors."""
import numpy as np
import pytest

import srp


@pytest.fixture(scope="module")
def setup(data, catalog):
    with srp.Robot.load(data / "robots" / "fetch_like.robot.json") as robot, \
            srp.Scene.load_json(data / "tray_init.json") as init, \
            srp.Scene.load_json(data / "tray_goal.json") as goal:
        with srp.plan(catalog, init, goal, options=srp.PlanOptions(robot=robot, motion_seed=3)) as p:
            yield robot, init, p


class Recorder(srp.Controller):
    """Accepts everything and records it (open loop: no observe)."""

    def __init__(self):
        self.trajectories, self.gripper, self.steps = [], [], []

    def execute_trajectory(self, times, positions, velocities):
        assert positions.shape == velocities.shape == (times.size, positions.shape[1])
        assert not positions.flags.writeable
        self.trajectories.append((times.copy(), positions.copy()))
        return True

    def set_gripper(self, opening, close):
        self.gripper.append((opening, close))
        return True

    def report(self, step):
        self.steps.append(step)
        return False


def test_execute_python_controller(catalog, setup):
    robot, _, p = setup
    c = Recorder()
    with srp.execute(catalog, robot, p, c) as rep:
        s = rep.summary()
        assert s.success == 1 and s.cancelled == 0 and s.final_observed == 0, s.message
        assert s.num_steps == len(c.steps) == len(rep.steps()) > 0
        assert [st.action for st in rep.steps()] == [st.action for st in c.steps]
        assert all(st.success for st in c.steps)
    dof = robot.info().dof
    assert c.trajectories and all(pos.shape[1] == dof for _, pos in c.trajectories)
    assert any(close for _, close in c.gripper) and any(not close for _, close in c.gripper)


def test_execute_cancel_and_errors(catalog, setup):
    robot, _, p = setup
    c = Recorder()
    with srp.execute(catalog, robot, p, c, report=lambda step: True) as rep:
        assert rep.summary().cancelled == 1 and rep.summary().num_steps == 1

    class Broken(Recorder):
        def execute_trajectory(self, times, positions, velocities):
            raise RuntimeError("arm driver crashed")

    with pytest.raises(RuntimeError, match="arm driver crashed"):
        srp.execute(catalog, robot, p, Broken())
    with pytest.raises(srp.InvalidArgError, match="controller"):
        srp.execute(catalog, robot, p, object())
    with srp.plan(catalog, setup[1], setup[1]) as no_motion:  # a task plan without motion
        with pytest.raises(srp.InvalidArgError):
            srp.execute(catalog, robot, no_motion, Recorder())
    with pytest.raises(srp.InvalidArgError, match="ExecuteOptions"):
        srp.execute(catalog, robot, p, Recorder(), options=srp.SimOptions())


def test_execute_sim_robot(catalog, setup):
    robot, init, p = setup
    opts = srp.ExecuteOptions(perceive=0)
    with srp.SimRobot.create(catalog, robot, init, srp.SimOptions(sensor_noise=0)) as sim:
        steps = []
        with srp.execute(catalog, robot, p, sim, opts, report=lambda s: steps.append(s)) as rep:
            s = rep.summary()
            assert s.success == 1, s.message
            assert len(steps) == s.num_steps
            with rep.scene() as final:
                assert len(final) == len(init)
        with sim.scene() as now:
            moved = {o.object_id: o.pose for o in now.objects()}
            before = {o.object_id: o.pose for o in init.objects()}
            assert set(moved) == set(before)
            assert any(np.linalg.norm(moved[k][:3] - before[k][:3]) > 0.05 for k in moved)
        raw = sim.controller()
        assert raw.execute_trajectory and raw.observe
    # Failure injection: the second trajectory fails; open loop, execution stops with the reason.
    with srp.SimRobot.create(catalog, robot, init, srp.SimOptions(fail_trajectory=1, sensor_noise=0)) as sim:
        with srp.execute(catalog, robot, p, sim, opts) as rep:
            s = rep.summary()
            assert s.success == 0 and s.message
            assert rep.step(0).success == 0 and "execute_trajectory" in rep.step(0).message
    with pytest.raises(srp.InvalidArgError, match="srp.Scene"):
        srp.SimRobot.create(catalog, robot, None)
