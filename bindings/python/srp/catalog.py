"""Object catalogs and depth rendering: srp_catalog_*, srp_tableware_write, srp_render."""
from __future__ import annotations

import ctypes
from typing import Any, List, Optional, Sequence, Tuple

import numpy as np

from . import _ffi
from ._core import (Handle, Options, bad, check, get_count, handle_arg, intrinsics_in, out_array, path_arg,
                    pose_in, pose_out, sized, to_record)
from ._core import PathLike
from ._lib import lib


class CatalogOptions(Options, _ffi.srp_catalog_options):
    """srp_catalog_options, filled by srp_catalog_options_init. Fields: lod_triangles (4 ints)."""
    _init = "srp_catalog_options_init"


class RenderOptions(Options, _ffi.srp_render_options):
    """srp_render_options, filled by srp_render_options_init. Fields: backend (SRP_RENDER_*),
    roi_x, roi_y, roi_width, roi_height, out_width, out_height, lod, threads."""
    _init = "srp_render_options_init"


class Catalog(Handle):
    """An immutable object catalog (srp_catalog): may be shared between threads."""

    _ctype = _ffi.srp_catalog
    _destroy = "srp_catalog_destroy"

    @classmethod
    def load(cls, path: PathLike, options: Optional[CatalogOptions] = None) -> Catalog:
        """srp_catalog_load: a catalog JSON file or a BOP models folder. options: CatalogOptions."""
        if options is not None and not isinstance(options, CatalogOptions):
            raise bad("Catalog.load: options must be srp.CatalogOptions")
        out = cls._out()
        check(lib().srp_catalog_load(path_arg(path), options, ctypes.byref(out)))
        return cls._adopt(out)

    def count(self) -> int:
        """srp_catalog_count: number of objects."""
        return get_count(lib().srp_catalog_count, self._handle)

    __len__ = count

    def find(self, object_id: int) -> int:
        """srp_catalog_find: index of the object with this id (NotFoundError otherwise)."""
        index = ctypes.c_int32(-1)
        check(lib().srp_catalog_find(self._handle, int(object_id), ctypes.byref(index)))
        return index.value

    def object_info(self, index: int) -> tuple:
        """srp_catalog_object_info as an ObjectInfo record (strings copied)."""
        info = sized(_ffi.srp_object_info)
        check(lib().srp_catalog_object_info(self._handle, int(index), ctypes.byref(info)))
        return to_record(info, "ObjectInfo")

    def objects(self) -> List[tuple]:
        """object_info(i) for every index."""
        return [self.object_info(i) for i in range(self.count())]

    def grasp(self, index: int, grasp_index: int) -> tuple:
        """srp_catalog_grasp: object_from_gripper as [px, py, pz, qw, qx, qy, qz]."""
        pose = _ffi.srp_pose()
        check(lib().srp_catalog_grasp(self._handle, int(index), int(grasp_index), ctypes.byref(pose)))
        return pose_out(pose)

    def symmetry(self, index: int, symmetry_index: int) -> np.ndarray:
        """srp_catalog_symmetry: a discrete symmetry (object_from_object) as a 7-array pose."""
        pose = _ffi.srp_pose()
        check(lib().srp_catalog_symmetry(self._handle, int(index), int(symmetry_index), ctypes.byref(pose)))
        return pose_out(pose)


def tableware_write(directory: PathLike, load: bool = True) -> Optional[Catalog]:
    """srp_tableware_write: writes the built-in tableware (PLY + catalog.json) into directory.
    Returns the loaded Catalog when load is true, else None."""
    if not load:
        check(lib().srp_tableware_write(path_arg(directory), None))
        return None
    out = Catalog._out()
    check(lib().srp_tableware_write(path_arg(directory), ctypes.byref(out)))
    return Catalog._adopt(out)


def _placements(placements):
    items = list(placements)
    arr = (_ffi.srp_placement * max(len(items), 1))()
    for i, item in enumerate(items):
        try:
            object_id, pose = item
        except (TypeError, ValueError):
            raise bad("render: placements[%d]: expected (object_id, pose)" % i) from None
        arr[i].object_id = int(object_id)
        arr[i].camera_from_object = pose_in(pose, "render: placements[%d] pose" % i)
    return arr, len(items)


def _output_size(k, o):
    """The output size the header documents: out_* when > 0, else the ROI's, else the image's."""
    whole = o is None or o.roi_width == 0
    w = o.out_width if o is not None and o.out_width > 0 else (k.width if whole else o.roi_width)
    h = o.out_height if o is not None and o.out_height > 0 else (k.height if whole else o.roi_height)
    return max(int(h), 0), max(int(w), 0)


def _describe(a):
    if isinstance(a, np.ndarray):
        return "%s %s" % (a.dtype, a.shape)
    return type(a).__name__


def render(catalog: Catalog, intrinsics: Any, placements: Sequence[Tuple[int, Any]],
           options: Optional[RenderOptions] = None, *, depth: bool = True, labels: bool = True,
           background_depth: Optional[np.ndarray] = None, background_labels: Optional[np.ndarray] = None,
           out_depth: Optional[np.ndarray] = None, out_labels: Optional[np.ndarray] = None
           ) -> Tuple[Optional[np.ndarray], Optional[np.ndarray]]:
    """srp_render: draws placements [(object_id, camera_from_object pose), ...].

    Returns (depth, labels): float32 metres (0 = nothing) and int32 placement indices (-1 =
    nothing), each (out_height, out_width), or None where depth/labels is false. out_depth and
    out_labels may be caller arrays to fill (no allocation). background_depth (float32) and
    background_labels (int32), of the output's shape, composite the render over them."""
    k = intrinsics_in(intrinsics, "render: intrinsics")
    if options is not None and not isinstance(options, RenderOptions):
        raise bad("render: options must be srp.RenderOptions")
    shape = _output_size(k, options)
    arr, n = _placements(placements)
    out = _ffi.srp_render_output()
    d = l = None
    if depth or out_depth is not None:
        d = out_array(out_depth, shape, np.float32, "render: out_depth")
        out.depth = d.ctypes.data_as(ctypes.POINTER(ctypes.c_float))
        out.depth_capacity = d.size
    if labels or out_labels is not None:
        l = out_array(out_labels, shape, np.int32, "render: out_labels")
        out.labels = l.ctypes.data_as(ctypes.POINTER(ctypes.c_int32))
        out.labels_capacity = l.size
    keep = []  # arrays the output struct points into, alive until the call returns
    for field, a, dt, ctype in (("background_depth", background_depth, np.float32, ctypes.c_float),
                                ("background_labels", background_labels, np.int32, ctypes.c_int32)):
        if a is None:
            continue
        if not isinstance(a, np.ndarray) or a.dtype != np.dtype(dt) or a.shape != shape:
            raise bad("render: %s: expected a numpy %s array of shape %s, got %s"
                      % (field, np.dtype(dt).name, shape, _describe(a)))
        a = np.ascontiguousarray(a)
        keep.append(a)
        setattr(out, field, a.ctypes.data_as(ctypes.POINTER(ctype)))
    cat = handle_arg(catalog, Catalog, "render: catalog")
    check(lib().srp_render(cat, ctypes.byref(k), arr, n, options, ctypes.byref(out)))
    return d, l
