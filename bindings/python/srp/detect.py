"""The built-in detectors (LINEMOD, segment): srp_detector_* and srp_detect (their detections feed
estimate())."""
from __future__ import annotations

import ctypes
from typing import Any, Callable, List, Optional

from . import _ffi
from ._core import (Handle, Options, bad, check, check_progress, handle_arg, intrinsics_in, path_arg,
                    progress_options, sized, to_record)
from ._core import PathLike
from ._lib import lib
from .catalog import Catalog
from .scene import Detection, Frame


class DetectorOptions(Options, _ffi.srp_detector_options):
    """srp_detector_options, filled by srp_detector_options_init. Fields: view_points,
    in_plane_steps, min_distance, max_distance, num_distances (template views), match_threshold,
    nms_iou, max_detections, threads. Pass a progress callable to Detector.create_linemod rather
    than setting progress/progress_user."""
    _init = "srp_detector_options_init"


class SegmentOptions(Options, _ffi.srp_segment_options):
    """srp_segment_options, filled by srp_segment_options_init. Fields: min_height, depth_jump,
    min_depth_jump, concave_angle_deg, normal_step, min_pixels, max_size_factor, top_k,
    min_label_score, max_proposals, seed."""
    _init = "srp_segment_options_init"


class Detector(Handle):
    """srp_detector: LINEMOD templates rendered from a catalog's meshes, or the segment detector's
    proposals from the frame's geometry. One thread at a time."""

    _ctype = _ffi.srp_detector
    _destroy = "srp_detector_destroy"

    @classmethod
    def create_linemod(cls, catalog: Catalog, intrinsics: Any, options: Optional[DetectorOptions] = None,
                       cache_path: Optional[PathLike] = None, progress: Optional[Callable[[float], Any]] = None) -> Detector:
        """srp_detector_create_linemod: builds the templates for this camera, or loads them from
        cache_path (written there when the file does not exist). progress: optional
        callable(fraction) -> truthy to cancel; an exception in it cancels and is re-raised."""
        if options is not None and not isinstance(options, DetectorOptions):
            raise bad("Detector.create_linemod: options must be srp.DetectorOptions")
        options, cb, errors = progress_options(options, DetectorOptions, progress,
                                               "Detector.create_linemod")
        cat = handle_arg(catalog, Catalog, "Detector.create_linemod: catalog")
        k = intrinsics_in(intrinsics, "Detector.create_linemod: intrinsics")
        out = cls._out()
        status = lib().srp_detector_create_linemod(cat, ctypes.byref(k), options,
                                                   path_arg(cache_path), ctypes.byref(out))
        del cb
        check_progress(status, errors, out, lib().srp_detector_destroy)
        return cls._adopt(out)

    @classmethod
    def create_segment(cls, catalog: Catalog, options: Optional[SegmentOptions] = None) -> Detector:
        """srp_detector_create_segment: object proposals from the depth above the table, labelled
        by their extent against the catalog's objects."""
        if options is not None and not isinstance(options, SegmentOptions):
            raise bad("Detector.create_segment: options must be srp.SegmentOptions")
        cat = handle_arg(catalog, Catalog, "Detector.create_segment: catalog")
        out = cls._out()
        check(lib().srp_detector_create_segment(cat, options if options is not None else SegmentOptions(),
                                                ctypes.byref(out)))
        return cls._adopt(out)

    def info(self) -> tuple:
        """srp_detector_get_info as a DetectorInfo record."""
        info = sized(_ffi.srp_detector_info)
        check(lib().srp_detector_get_info(self._handle, ctypes.byref(info)))
        return to_record(info, "DetectorInfo")


class Detections(Handle):
    """srp_detections: what srp_detect found. Iterable of srp.Detection (with class_ids and
    class_scores copied out), so it can be passed to estimate() as it is."""

    _ctype = _ffi.srp_detections
    _destroy = "srp_detections_destroy"

    def get(self) -> List[Detection]:
        """srp_detections_get as a list of srp.Detection."""
        arr = ctypes.POINTER(_ffi.srp_detection)()
        n = ctypes.c_size_t()
        check(lib().srp_detections_get(self._handle, ctypes.byref(arr), ctypes.byref(n)))
        out = []
        for i in range(n.value):
            d = arr[i]
            out.append(Detection(d.x, d.y, d.width, d.height, d.label, d.score,
                                 [d.class_ids[k] for k in range(d.num_scores)],
                                 [d.class_scores[k] for k in range(d.num_scores)]))
        return out

    def dropped(self) -> List[tuple]:
        """srp_detections_dropped_count / srp_detections_get_dropped: the regions a segment
        detector dropped, as (x, y, width, height, reason)."""
        n = ctypes.c_size_t()
        check(lib().srp_detections_dropped_count(self._handle, ctypes.byref(n)))
        out = []
        for i in range(n.value):
            d = sized(_ffi.srp_dropped_proposal)
            check(lib().srp_detections_get_dropped(self._handle, i, ctypes.byref(d)))
            out.append((d.x, d.y, d.width, d.height, d.reason.decode()))
        return out

    def __len__(self):
        return len(self.get())

    def __iter__(self):
        return iter(self.get())


def detect(detector: Detector, catalog: Catalog, frame: Frame) -> Detections:
    """srp_detect: the catalog's objects found in frame (colour + depth, or depth alone when the
    frame has no colour) by a detector made for this catalog."""
    det = handle_arg(detector, Detector, "detect: detector")
    cat = handle_arg(catalog, Catalog, "detect: catalog")
    if not isinstance(frame, Frame):
        raise bad("detect: frame must be srp.Frame")
    out = Detections._out()
    check(lib().srp_detect(det, cat, ctypes.byref(frame.struct), ctypes.byref(out)))
    return Detections._adopt(out)
