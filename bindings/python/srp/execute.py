"""Execution: srp_execute with a Python controller or the simulated robot (srp_sim_robot_*), and
the execution report (srp_execution_report_*)."""
from __future__ import annotations

import ctypes
from typing import Any, Callable, List, Optional

import numpy as np

from . import _ffi
from ._core import Handle, Options, bad, check, handle_arg, sized, to_record
from ._lib import lib
from .catalog import Catalog
from .plan import TaskPlan
from .robot import Robot
from .scene import Frame, Scene


class ExecuteOptions(Options, _ffi.srp_execute_options):
    """srp_execute_options, filled by srp_execute_options_init. Fields: max_replans, perceive,
    particles, iterations, threads, confirm_distance."""
    _init = "srp_execute_options_init"


class SimOptions(Options, _ffi.srp_sim_options):
    """srp_sim_options, filled by srp_sim_options_init. Fields: seed, sensor_noise,
    fail_trajectory, table_size_x, table_size_y."""
    _init = "srp_sim_options_init"


class Controller:
    """The host's arm driver for srp.execute (the header's srp_controller). Subclass it:

    execute_trajectory(times, positions, velocities) -- required: runs the trajectory (times (n,)
        seconds, positions and velocities (n, dof) float64, read-only views valid during the call);
        return True (or None) when done, False when the arm failed (execution replans).
    set_gripper(opening, close) -- required: close=True grasps (return True when an object is
        held); close=False opens to `opening` metres (return True when done).
    joint_state(dof) -- optional: the arm's joint positions now (dof values), or None.
    observe() -- optional (absent = open loop): an srp.Frame of the scene now, or None.
    report(step) -- optional: called after every step with an ExecutionStep record; truthy cancels.

    A callback that raises cancels the execution; srp.execute re-raises the exception once the
    library has returned."""

    def execute_trajectory(self, times: np.ndarray, positions: np.ndarray, velocities: np.ndarray) -> Any:
        raise NotImplementedError

    def set_gripper(self, opening: float, close: bool) -> Any:
        raise NotImplementedError


class ExecutionReport(Handle):
    """srp_execution_report: what srp_execute did."""

    _ctype = _ffi.srp_execution_report
    _destroy = "srp_execution_report_destroy"

    def summary(self) -> tuple:
        """srp_execution_report_summary as an ExecutionSummary record."""
        s = sized(_ffi.srp_execution_summary)
        check(lib().srp_execution_report_summary(self._handle, ctypes.byref(s)))
        return to_record(s, "ExecutionSummary")

    def step(self, index: int) -> tuple:
        """srp_execution_report_step as an ExecutionStep record."""
        s = sized(_ffi.srp_execution_step)
        check(lib().srp_execution_report_step(self._handle, int(index), ctypes.byref(s)))
        return to_record(s, "ExecutionStep")

    def steps(self) -> List[tuple]:
        return [self.step(i) for i in range(self.summary().num_steps)]

    def scene(self):
        """srp_execution_report_scene: the final scene (a new Scene)."""
        out = Scene._out()
        check(lib().srp_execution_report_scene(self._handle, ctypes.byref(out)))
        return Scene._adopt(out)


class SimRobot(Handle):
    """srp_sim_robot: the built-in simulated robot over a true scene. One thread at a time. Keeps
    its catalog and robot alive (the header requires them to outlive it)."""

    _ctype = _ffi.srp_sim_robot
    _destroy = "srp_sim_robot_destroy"

    @classmethod
    def create(cls, catalog: Catalog, robot: Robot, truth: Scene, options: Optional[SimOptions] = None) -> SimRobot:
        """srp_sim_robot_create. truth: a Scene with a table frame; options: SimOptions."""
        if options is not None and not isinstance(options, SimOptions):
            raise bad("SimRobot.create: options must be srp.SimOptions")
        out = cls._out()
        check(lib().srp_sim_robot_create(handle_arg(catalog, Catalog, "SimRobot.create: catalog"),
                                         handle_arg(robot, Robot, "SimRobot.create: robot"),
                                         handle_arg(truth, Scene, "SimRobot.create: truth"),
                                         options, ctypes.byref(out)))
        sim = cls._adopt(out)
        sim._keep = (catalog, robot)
        return sim

    def controller(self) -> Controller:
        """srp_sim_robot_controller: the raw srp_controller driving this simulator."""
        c = _ffi.srp_controller()
        lib().srp_controller_init(ctypes.byref(c))
        check(lib().srp_sim_robot_controller(self._handle, ctypes.byref(c)))
        return c

    def scene(self):
        """srp_sim_robot_scene: the simulator's true scene now (a new Scene)."""
        out = Scene._out()
        check(lib().srp_sim_robot_scene(self._handle, ctypes.byref(out)))
        return Scene._adopt(out)


class _Trampolines:
    """ctypes callbacks around a Python Controller (or report callable); exceptions are kept and
    turn into failure / cancel codes, never crossing into C."""

    def __init__(self, c_struct, controller, report):
        self.errors = []
        self.frame = None  # the last observed Frame: its views must stay valid until the next call
        self.keep = []
        if controller is not None:
            self._set(c_struct, "execute_trajectory", _ffi.execute_trajectory_fn, self._trajectory(controller))
            self._set(c_struct, "set_gripper", _ffi.set_gripper_fn, self._gripper(controller))
            if callable(getattr(controller, "joint_state", None)):
                self._set(c_struct, "joint_state", _ffi.joint_state_fn, self._joint_state(controller))
            if callable(getattr(controller, "observe", None)):
                self._set(c_struct, "observe", _ffi.observe_fn, self._observe(controller))
            if report is None and callable(getattr(controller, "report", None)):
                report = controller.report
        if report is not None or controller is not None:
            self._set(c_struct, "report", _ffi.report_fn, self._report(report))

    def _set(self, c_struct, field, ftype, fn):
        cb = ftype(fn)
        self.keep.append(cb)
        setattr(c_struct, field, cb)

    def _guard(self, fn, failure):
        def call(*args):
            if self.errors:
                return failure
            try:
                return fn(*args)
            except BaseException as e:  # never into C: fail now, cancel at the next report
                self.errors.append(e)
                return failure
        return call

    def _trajectory(self, c):
        def f(user, n, dof, times, positions, velocities):
            t = np.ctypeslib.as_array(times, (n,)) if n else np.zeros(0)
            p = np.ctypeslib.as_array(positions, (n, dof)) if n else np.zeros((0, dof))
            v = np.ctypeslib.as_array(velocities, (n, dof)) if n else np.zeros((0, dof))
            for a in (t, p, v):
                a.flags.writeable = False
            return 0 if c.execute_trajectory(t, p, v) in (None, True) else 1
        return self._guard(f, 1)

    def _gripper(self, c):
        return self._guard(lambda user, opening, close:
                           0 if c.set_gripper(opening, bool(close)) in (None, True) else 1, 1)

    def _joint_state(self, c):
        def f(user, q, dof):
            got = c.joint_state(dof)
            if got is None:
                return 1
            got = np.asarray(got, dtype=np.float64).reshape(-1)
            if got.size != dof:
                raise bad("Controller.joint_state: %d values, the robot has %d joints" % (got.size, dof))
            ctypes.memmove(q, got.ctypes.data, 8 * dof)
            return 0
        return self._guard(f, 1)

    def _observe(self, c):
        def f(user, out):
            frame = c.observe()
            if frame is None:
                return 1
            if not isinstance(frame, Frame):
                raise bad("Controller.observe: expected srp.Frame or None")
            self.frame = frame
            ctypes.memmove(out, ctypes.byref(frame.struct), ctypes.sizeof(_ffi.srp_frame))
            return 0
        return self._guard(f, 1)

    def _report(self, report):
        def f(user, step):
            if self.errors:
                return 1  # a callback raised: cancel
            if report is None:
                return 0
            return 1 if report(to_record(step.contents, "ExecutionStep")) else 0
        return self._guard(f, 1)


def execute(catalog: Catalog, robot: Robot, plan: TaskPlan, controller: Controller,
            options: Optional[ExecuteOptions] = None, report: Optional[Callable[[tuple], Any]] = None) -> ExecutionReport:
    """srp_execute: runs plan (made with PlanOptions.robot = robot) through controller -- a
    Controller subclass, a SimRobot, or a raw srp_controller struct. report: optional callable(step)
    -> truthy to cancel (replaces the controller's own report). Returns an ExecutionReport."""
    if options is not None and not isinstance(options, ExecuteOptions):
        raise bad("execute: options must be srp.ExecuteOptions")
    if report is not None and not callable(report):
        raise bad("execute: report must be callable")
    if isinstance(controller, SimRobot):
        c, py = controller.controller(), None
    elif isinstance(controller, _ffi.srp_controller):
        c, py = _ffi.srp_controller.from_buffer_copy(controller), None
    elif isinstance(controller, Controller) or (callable(getattr(controller, "execute_trajectory", None))
                                                and callable(getattr(controller, "set_gripper", None))):
        c, py = _ffi.srp_controller(), controller
        lib().srp_controller_init(ctypes.byref(c))
    else:
        raise bad("execute: controller must be an srp.Controller, an srp.SimRobot or an srp_controller")
    tramp = _Trampolines(c, py, report)
    args = (handle_arg(catalog, Catalog, "execute: catalog"), handle_arg(robot, Robot, "execute: robot"),
            handle_arg(plan, TaskPlan, "execute: plan"))
    out = ExecutionReport._out()
    status = lib().srp_execute(*args, ctypes.byref(c), options, ctypes.byref(out))
    if tramp.errors:
        if status == _ffi.SRP_OK:
            lib().srp_execution_report_destroy(out)
        raise tramp.errors[0]
    check(status)
    return ExecutionReport._adopt(out)
