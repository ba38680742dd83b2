"""Robots: srp_robot_* (URDF + config, joints, forward/inverse kinematics, head camera)."""
from __future__ import annotations

import ctypes
from typing import Any, List

import numpy as np

from . import _ffi
from ._core import Handle, bad, check, path_arg, pose_in, pose_out, sized, to_record
from ._core import PathLike
from ._lib import lib


def _joints(q, what, optional=False):
    """q as a contiguous float64 1-D array and its ctypes pointer (None, 0 when optional and None)."""
    if q is None:
        if optional:
            return None, None, 0
        raise bad("%s: expected joint values, got None" % what)
    a = np.ascontiguousarray(q, dtype=np.float64)
    if a.ndim != 1:
        raise bad("%s: expected a 1-D array of joint values, got shape %s" % (what, a.shape))
    return a, a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), a.size


class Robot(Handle):
    """srp_robot: an immutable robot model (may be shared between threads). Configurations are
    float64 arrays of `dof` values (radians, metres for prismatic joints) in chain order."""

    _ctype = _ffi.srp_robot
    _destroy = "srp_robot_destroy"

    @classmethod
    def load(cls, config_path: PathLike) -> Robot:
        """srp_robot_load: a robot config JSON (and the URDF it names)."""
        out = cls._out()
        check(lib().srp_robot_load(path_arg(config_path), ctypes.byref(out)))
        return cls._adopt(out)

    def info(self) -> tuple:
        """srp_robot_get_info as a RobotInfo record (table_from_base as a 7-array pose)."""
        info = sized(_ffi.srp_robot_info)
        check(lib().srp_robot_get_info(self._handle, ctypes.byref(info)))
        return to_record(info, "RobotInfo")

    def joint(self, index: int) -> tuple:
        """srp_robot_joint: arm joint index in [0, dof) as a JointInfo record."""
        j = sized(_ffi.srp_joint_info)
        check(lib().srp_robot_joint(self._handle, int(index), ctypes.byref(j)))
        return to_record(j, "JointInfo")

    def joints(self) -> List[tuple]:
        return [self.joint(i) for i in range(self.info().dof)]

    def fk(self, q: Any) -> np.ndarray:
        """srp_robot_fk: base_from_tcp for the configuration q."""
        _, ptr, n = _joints(q, "Robot.fk: q")
        pose = _ffi.srp_pose()
        check(lib().srp_robot_fk(self._handle, ptr, n, ctypes.byref(pose)))
        return pose_out(pose)

    def ik(self, base_from_tcp: Any, seed: Any = None) -> np.ndarray:
        """srp_robot_ik: a configuration reaching base_from_tcp (NoSolutionError when out of
        reach), searched from seed (None: home)."""
        target = pose_in(base_from_tcp, "Robot.ik: base_from_tcp")
        s, ptr, n = _joints(seed, "Robot.ik: seed", optional=True)
        if s is None:
            n = self.info().dof
        out = np.zeros(n, dtype=np.float64)
        check(lib().srp_robot_ik(self._handle, ctypes.byref(target), ptr, n,
                                 out.ctypes.data_as(ctypes.POINTER(ctypes.c_double))))
        return out

    def camera_pose(self, q: Any = None) -> np.ndarray:
        """srp_robot_camera_pose: base_from_camera (optical frame) with the arm at q (None: home);
        NotFoundError when the config names no camera."""
        _, ptr, n = _joints(q, "Robot.camera_pose: q", optional=True)
        pose = _ffi.srp_pose()
        check(lib().srp_robot_camera_pose(self._handle, ptr, n, ctypes.byref(pose)))
        return pose_out(pose)
