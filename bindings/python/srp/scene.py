"""Scenes (srp_scene_*), RGB-D frames (srp_frame_*) and perception (srp_estimate)."""
from __future__ import annotations

import collections
import ctypes
from typing import Any, Callable, List, Optional, Sequence

import numpy as np

from . import _ffi
from ._core import (Handle, Options, bad, check, check_progress, get_count, get_string, handle_arg,
                    image_in, intrinsics_in, path_arg, pose_in, pose_out, progress_options, sized,
                    to_record)
from ._core import PathLike
from ._lib import lib
from .catalog import Catalog

ObjectPose = collections.namedtuple("ObjectPose", ["object_id", "pose", "score"])
ObjectPose.__doc__ = ("srp_object_pose: catalog id, camera_from_object as [px, py, pz, qw, qx, qy, "
                      "qz], score.")


class Scene(Handle):
    """srp_scene: catalog objects and their poses in the camera frame. One thread at a time."""

    _ctype = _ffi.srp_scene
    _destroy = "srp_scene_destroy"

    @classmethod
    def create(cls, objects: Sequence[Any], intrinsics: Any = None, camera_from_table: Any = None) -> Scene:
        """srp_scene_create from [(object_id, pose) or (object_id, pose, score), ...]; poses are
        camera_from_object 7-arrays. intrinsics and camera_from_table may be None (unknown)."""
        items = list(objects)
        arr = (_ffi.srp_object_pose * max(len(items), 1))()
        for i, item in enumerate(items):
            if not isinstance(item, (tuple, list)) or len(item) not in (2, 3):
                raise bad("Scene.create: objects[%d]: expected (object_id, pose[, score])" % i)
            arr[i].object_id = int(item[0])
            arr[i].camera_from_object = pose_in(item[1], "Scene.create: objects[%d] pose" % i)
            arr[i].score = float(item[2]) if len(item) == 3 else 1.0
        k = None if intrinsics is None else ctypes.byref(intrinsics_in(intrinsics))
        t = None if camera_from_table is None else ctypes.byref(
            pose_in(camera_from_table, "Scene.create: camera_from_table"))
        out = cls._out()
        check(lib().srp_scene_create(k, t, arr, len(items), ctypes.byref(out)))
        return cls._adopt(out)

    @classmethod
    def load_json(cls, path: PathLike) -> Scene:
        """srp_scene_load_json: reads a scene JSON file."""
        out = cls._out()
        check(lib().srp_scene_load_json(path_arg(path), ctypes.byref(out)))
        return cls._adopt(out)

    def count(self) -> int:
        """srp_scene_count."""
        return get_count(lib().srp_scene_count, self._handle)

    __len__ = count

    def get(self, index: int) -> ObjectPose:
        """srp_scene_get as an ObjectPose."""
        o = _ffi.srp_object_pose()
        check(lib().srp_scene_get(self._handle, int(index), ctypes.byref(o)))
        return ObjectPose(o.object_id, pose_out(o.camera_from_object), o.score)

    def objects(self) -> List[ObjectPose]:
        """get(i) for every index."""
        return [self.get(i) for i in range(self.count())]

    def camera_from_table(self) -> Optional[np.ndarray]:
        """srp_scene_camera_from_table (NotFoundError when the scene has none)."""
        pose = _ffi.srp_pose()
        check(lib().srp_scene_camera_from_table(self._handle, ctypes.byref(pose)))
        return pose_out(pose)

    def intrinsics(self) -> Optional[_ffi.srp_intrinsics]:
        """srp_scene_intrinsics as an srp.Intrinsics (zeros when unknown)."""
        k = _ffi.srp_intrinsics()
        check(lib().srp_scene_intrinsics(self._handle, ctypes.byref(k)))
        return k

    def to_json(self) -> str:
        """srp_scene_to_json: the scene as JSON text."""
        return get_string(lib().srp_scene_to_json, self._handle)

    def save_json(self, path: PathLike) -> None:
        """srp_scene_save_json."""
        check(lib().srp_scene_save_json(self._handle, path_arg(path)))

    def estimate_info(self) -> tuple:
        """srp_scene_estimate_info as an EstimateInfo record (NotFoundError if not estimated)."""
        info = sized(_ffi.srp_estimate_info)
        check(lib().srp_scene_estimate_info(self._handle, ctypes.byref(info)))
        return to_record(info, "EstimateInfo")

    def hypothesis_log_likelihood(self, index: int) -> float:
        """srp_scene_hypothesis_log_likelihood."""
        v = ctypes.c_double()
        check(lib().srp_scene_hypothesis_log_likelihood(self._handle, int(index), ctypes.byref(v)))
        return v.value

    def settle(self, catalog: Catalog, known_ids: Sequence[int] = ()) -> Scene:
        """srp_scene_settle: a new scene with the known objects that no detection showed put under
        what hides them, and nothing floating."""
        ids = np.ascontiguousarray(list(known_ids), np.int32)
        out = Scene._out()
        check(lib().srp_scene_settle(catalog._handle, self._handle,
                                     ids.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)), ids.size,
                                     ctypes.byref(out)))
        return Scene(out)


class Frame:
    """srp_frame over numpy images (borrowed, not copied, when rows are contiguous in memory).

    depth: (H, W) uint16 (metres = value * depth_scale) or float32 (metres); color: optional
    (H, W, 3) uint8 in color_format (SRP_PIXEL_RGB8 or SRP_PIXEL_BGR8); camera_from_table: optional
    7-array pose. The arrays are kept alive by this object."""

    def __init__(self, intrinsics, depth, depth_scale=0.001, color=None,
                 color_format=_ffi.SRP_PIXEL_RGB8, camera_from_table=None):
        f = _ffi.srp_frame()
        lib().srp_frame_init(ctypes.byref(f))
        f.intrinsics = intrinsics_in(intrinsics, "Frame: intrinsics")
        d, ptr, stride = image_in(depth, (np.uint16, np.float32), None, "Frame: depth")
        f.depth.data = ptr
        f.depth.height, f.depth.width = d.shape
        f.depth.stride_bytes = stride
        f.depth.format = _ffi.SRP_DEPTH_U16 if d.dtype == np.uint16 else _ffi.SRP_DEPTH_F32
        f.depth.depth_scale = depth_scale
        c = None
        if color is not None:
            c, ptr, stride = image_in(color, (np.uint8,), 3, "Frame: color")
            f.color.data = ctypes.cast(ptr, ctypes.POINTER(ctypes.c_uint8))
            f.color.height, f.color.width = c.shape[:2]
            f.color.stride_bytes = stride
            f.color.format = color_format
        if camera_from_table is not None:
            f.has_camera_from_table = 1
            f.camera_from_table = pose_in(camera_from_table, "Frame: camera_from_table")
        self._frame, self._depth, self._color = f, d, c

    @property
    def struct(self):
        """The underlying srp_frame (points into this object's arrays)."""
        return self._frame

    def validate(self) -> None:
        """srp_frame_validate: raises InvalidArgError naming the field."""
        check(lib().srp_frame_validate(ctypes.byref(self._frame)))


class Detection:
    """srp_detection: a box (pixels, top-left x, y) with one label + score, or per-class
    confidences class_ids[k] -> class_scores[k] (the candidate takes the argmax)."""

    __slots__ = ("x", "y", "width", "height", "label", "score", "class_ids", "class_scores")

    def __init__(self, x, y, width, height, label=0, score=1.0, class_ids=None, class_scores=None):
        self.x, self.y, self.width, self.height = x, y, width, height
        self.label, self.score = label, score
        self.class_ids, self.class_scores = class_ids, class_scores

    def __repr__(self):
        return "srp.Detection(%r, %r, %r, %r, label=%r, score=%r)" % (
            self.x, self.y, self.width, self.height, self.label, self.score)


def _detections(detections):
    items = list(detections)
    arr = (_ffi.srp_detection * max(len(items), 1))()
    keep = []
    for i, d in enumerate(items):
        if not isinstance(d, Detection):
            raise bad("estimate: detections[%d]: expected srp.Detection" % i)
        s = arr[i]
        s.x, s.y, s.width, s.height = float(d.x), float(d.y), float(d.width), float(d.height)
        s.label, s.score = int(d.label), float(d.score)
        if d.class_ids is not None or d.class_scores is not None:
            ids = np.ascontiguousarray(d.class_ids if d.class_ids is not None else [], np.int32)
            sc = np.ascontiguousarray(d.class_scores if d.class_scores is not None else [],
                                      np.float64)
            if ids.ndim != 1 or ids.shape != sc.shape:
                raise bad("estimate: detections[%d]: class_ids and class_scores must be 1-D of "
                          "equal length" % i)
            keep += [ids, sc]
            s.num_scores = ids.size
            s.class_ids = ids.ctypes.data_as(ctypes.POINTER(ctypes.c_int32))
            s.class_scores = sc.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    return arr, len(items), keep


class EstimateOptions(Options, _ffi.srp_estimate_options):
    """srp_estimate_options, filled by srp_estimate_options_init. Fields: mode (SRP_MODE_*),
    particles, iterations, lambda_ (the header's `lambda`), truncation, seed, threads,
    time_budget_s, timeout_returns_best, max_hypotheses, renderer (SRP_RENDER_*), full_frame,
    turn_check, table_support, min_box_span, refine_sweeps.
    Pass a progress callable to estimate()
    rather than setting progress/progress_user."""
    _init = "srp_estimate_options_init"


def estimate(catalog: Catalog, frame: Frame, detections: Sequence[Detection], num_objects: int,
             options: Optional[EstimateOptions] = None, progress: Optional[Callable[[float], Any]] = None) -> Scene:
    """srp_estimate (DIGEST): a Scene of num_objects objects found in frame from detections.

    progress: optional callable(fraction) -> truthy to cancel (CancelledError). An exception raised
    by the callback cancels the call and is re-raised here once the library has returned."""
    if not isinstance(frame, Frame):
        raise bad("estimate: frame must be srp.Frame")
    if options is not None and not isinstance(options, EstimateOptions):
        raise bad("estimate: options must be srp.EstimateOptions")
    arr, n, keep = _detections(detections)
    options, cb, errors = progress_options(options, EstimateOptions, progress, "estimate")
    out = Scene._out()
    cat = handle_arg(catalog, Catalog, "estimate: catalog")
    status = lib().srp_estimate(cat, ctypes.byref(frame.struct), arr, n, int(num_objects),
                                options, ctypes.byref(out))
    del keep, cb
    check_progress(status, errors, out, lib().srp_scene_destroy)
    return Scene._adopt(out)
