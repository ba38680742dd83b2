"""libsrp for Python: a ctypes binding that mirrors include/srp/srp.h (standard library + numpy).

Naming follows the header: srp_<noun>_<verb> is <Noun>.<verb> or a method of the handle class
(srp_scene_load_json -> Scene.load_json, srp_scene_count -> Scene.count, srp_robot_fk -> Robot.fk),
the verbs srp_render, srp_estimate, srp_detect, srp_plan and srp_execute are module functions, options structs
are ctypes Structures named <Noun>Options whose constructor calls srp_X_options_init, out-structs
come back as namedtuple records, constants keep their SRP_* names, and every non-OK srp_status is
raised as a subclass of SrpError carrying srp_last_error().

Poses are float64 arrays [px, py, pz, qw, qx, qy, qz] (metres; quaternion w first), images numpy
arrays. libsrp.so is found through SRP_LIBRARY, next to this package, the install prefix, or the
system loader (srp._lib).
"""
from __future__ import annotations

import ctypes
from typing import Callable, Optional

from . import _ffi
from ._ffi import srp_intrinsics as Intrinsics
from ._errors import (BackendError, BufferTooSmallError, CancelledError, ClosedError, FormatError,
                      InternalError, InvalidArgError, IoError, LibraryNotFoundError, NoSolutionError,
                      NotFoundError, SrpError, TimedOutError)
from ._core import check as _check
from ._lib import lib as _lib, path as library_path
from .catalog import Catalog, CatalogOptions, RenderOptions, render, tableware_write
from .scene import Detection, EstimateOptions, Frame, ObjectPose, Scene, estimate
from .detect import Detections, Detector, DetectorOptions, SegmentOptions, detect
from .graph import SceneGraph, SceneGraphOptions
from .plan import Domain, Goal, PlanOptions, Problem, TaskPlan, plan, plan_goal, plan_pddl
from .robot import Robot
from .execute import Controller, ExecuteOptions, ExecutionReport, SimOptions, SimRobot, execute

_constants = {k: v for k, v in vars(_ffi).items() if k.startswith("SRP_")}
globals().update(_constants)

__all__ = sorted(_constants) + [
    "version", "version_string", "status_str", "last_error", "clear_error", "set_log_callback",
    "library_path", "Intrinsics",
    "SrpError", "InvalidArgError", "NotFoundError", "IoError", "FormatError", "BufferTooSmallError",
    "NoSolutionError", "TimedOutError", "CancelledError", "BackendError", "InternalError",
    "ClosedError", "LibraryNotFoundError",
    "Catalog", "CatalogOptions", "RenderOptions", "render", "tableware_write",
    "Scene", "ObjectPose", "Frame", "Detection", "EstimateOptions", "estimate",
    "Detector", "DetectorOptions", "SegmentOptions", "Detections", "detect",
    "SceneGraph", "SceneGraphOptions", "Domain", "Goal", "PlanOptions", "Problem", "TaskPlan", "plan", "plan_goal", "plan_pddl", "Robot",
    "Controller", "ExecuteOptions", "ExecutionReport", "SimOptions", "SimRobot", "execute",
]

__version__ = "%d.%d.%d" % (_ffi.SRP_VERSION_MAJOR, _ffi.SRP_VERSION_MINOR, _ffi.SRP_VERSION_PATCH)


def version() -> int:
    """srp_version: the runtime version as major * 10000 + minor * 100 + patch."""
    return _lib().srp_version()


def version_string() -> str:
    """srp_version_string: "MAJOR.MINOR.PATCH"."""
    return _lib().srp_version_string().decode()


def status_str(status: int) -> str:
    """srp_status_str: the name of a status, e.g. "SRP_E_IO: input/output error"."""
    return _lib().srp_status_str(int(status)).decode()


def last_error() -> str:
    """srp_last_error: the calling thread's last failure message ("" if none)."""
    return _lib().srp_last_error().decode("utf-8", "replace")


def clear_error() -> None:
    """srp_clear_error."""
    _lib().srp_clear_error()


# Every callback ever installed stays alive: another thread may still be inside an old one while it
# is being replaced.
_log_fns = []


def set_log_callback(fn: Optional[Callable[[int, str], None]], min_level: int = _ffi.SRP_LOG_INFO) -> None:
    """srp_set_log_callback: fn(level, message) receives libsrp's log messages at or above
    min_level, possibly from several threads at once; None clears it. An exception raised by fn
    is caught (it must not cross into C) and reported through the `logging` module."""
    if fn is None:
        _check(_lib().srp_set_log_callback(ctypes.cast(None, _ffi.srp_log_fn), None,
                                           int(min_level)))
        return
    if not callable(fn):
        raise InvalidArgError("set_log_callback: fn must be callable or None")

    def trampoline(level, message, user):
        try:
            fn(level, message.decode("utf-8", "replace") if message else "")
        except BaseException:  # noqa: B902  never into C
            import logging
            logging.getLogger("srp").exception("srp log callback raised")

    cb = _ffi.srp_log_fn(trampoline)
    _log_fns.append(cb)
    _check(_lib().srp_set_log_callback(cb, None, int(min_level)))
