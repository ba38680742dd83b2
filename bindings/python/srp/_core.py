"""Shared machinery: status checks, the handle base class, conversions between numpy and the
header's structs, and typed records for out-structs."""
import collections
import ctypes
import keyword
import os
from typing import Union

import numpy as np

from . import _ffi
from ._errors import ClosedError, InvalidArgError, error_for
from ._lib import lib

# A filesystem path argument: str, bytes or os.PathLike (pathlib.Path).
PathLike = Union[str, bytes, "os.PathLike[str]"]


def check(status):
    """Raises the typed exception for a non-OK status, carrying srp_last_error()."""
    if status != _ffi.SRP_OK:
        msg = lib().srp_last_error()
        raise error_for(status, msg.decode("utf-8", "replace") if msg else "")


def bad(message):
    """An InvalidArgError raised by the binding itself (before calling the library)."""
    return InvalidArgError(message)


def path_arg(path):
    """A filesystem path (str, bytes, os.PathLike) as bytes for a const char* argument."""
    if path is None:
        return None
    return os.fsencode(path)


def text(b):
    return None if b is None else b.decode("utf-8", "replace")


class Handle:
    """Owns one opaque srp_X* handle. close() destroys it (twice is harmless); a closed handle
    raises ClosedError when used. Context manager; __del__ closes a forgotten handle."""

    _ctype = None      # the opaque _ffi struct
    _destroy = None    # name of srp_X_destroy

    def __init__(self, ptr):
        self._ptr = ptr

    @classmethod
    def _out(cls):
        """A fresh srp_X* for a **out argument."""
        return ctypes.POINTER(cls._ctype)()

    @classmethod
    def _adopt(cls, out):
        obj = cls.__new__(cls)
        Handle.__init__(obj, out)
        return obj

    @property
    def _handle(self):
        """The srp_X* to pass to the library; ClosedError after close()."""
        ptr = self.__dict__.get("_ptr")
        if not ptr:
            raise ClosedError("srp.%s is closed" % type(self).__name__)
        return ptr

    @property
    def closed(self):
        return not self.__dict__.get("_ptr")

    def close(self):
        """Destroys the handle now. Harmless when already closed."""
        ptr = self.__dict__.get("_ptr")
        if ptr:
            self._ptr = None
            getattr(lib(), self._destroy)(ptr)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: the library may be gone already
            pass

    def __repr__(self):
        return "<srp.%s%s>" % (type(self).__name__, " closed" if self.closed else "")


def handle_arg(obj, cls, what, optional=False):
    """The srp_X* of a handle argument, checked to be a cls (None allowed when optional)."""
    if obj is None and optional:
        return None
    if not isinstance(obj, cls):
        raise bad("%s: expected srp.%s%s, got %s" % (what, cls.__name__, " or None" if optional
                                                      else "", type(obj).__name__))
    return obj._handle


def get_string(fn, *args):
    """Calls a (…, buf, capacity, needed) function twice: size, then copy. Returns str."""
    needed = ctypes.c_size_t(0)
    status = fn(*args, None, 0, ctypes.byref(needed))
    if status == _ffi.SRP_OK and needed.value <= 1:
        return ""
    if status not in (_ffi.SRP_OK, _ffi.SRP_E_BUFFER_TOO_SMALL):
        check(status)
    buf = ctypes.create_string_buffer(needed.value)
    check(fn(*args, buf, needed.value, ctypes.byref(needed)))
    return buf.value.decode("utf-8", "replace")


def get_count(fn, handle):
    n = ctypes.c_int32(0)
    check(fn(handle, ctypes.byref(n)))
    return n.value


# ---- poses and intrinsics -----------------------------------------------------------------------
def pose_in(value, what="pose"):
    """A pose as the header's srp_pose from an array-like [px, py, pz, qw, qx, qy, qz] (metres,
    unit quaternion w first) or an srp_pose."""
    if isinstance(value, _ffi.srp_pose):
        return value
    a = np.asarray(value, dtype=np.float64)
    if a.shape != (7,):
        raise bad("%s: expected 7 numbers [px, py, pz, qw, qx, qy, qz], got shape %s"
                  % (what, a.shape))
    pose = _ffi.srp_pose()
    pose.p[:] = a[:3].tolist()
    pose.q[:] = a[3:].tolist()
    return pose


def pose_out(pose):
    """An srp_pose as a float64 array [px, py, pz, qw, qx, qy, qz]."""
    return np.array(list(pose.p) + list(pose.q), dtype=np.float64)


def intrinsics_in(value, what="intrinsics"):
    """srp_intrinsics from an srp_intrinsics (srp.Intrinsics) or (fx, fy, cx, cy, width, height)."""
    if isinstance(value, _ffi.srp_intrinsics):
        return value
    try:
        fx, fy, cx, cy, w, h = value
    except (TypeError, ValueError):
        raise bad("%s: expected srp.Intrinsics or (fx, fy, cx, cy, width, height)" % what) from None
    return _ffi.srp_intrinsics(fx, fy, cx, cy, int(w), int(h))


def int_pairs(pairs, what):
    """[(a, b), ...] as a flat int32 ctypes array of 2n entries (None, 0 for no pairs)."""
    if pairs is None:
        return None, 0
    a = np.asarray(pairs, dtype=np.int32).reshape(-1)
    if a.size % 2:
        raise bad("%s: expected (parent_id, child_id) pairs" % what)
    arr = (ctypes.c_int32 * max(a.size, 1))(*a.tolist())
    return arr, a.size // 2


def image_in(a, dtypes, channels, what):
    """Checks a numpy image: dtype in dtypes, 2-D (or H x W x channels), pixels contiguous in a row.
    Returns (array, pointer as int, stride_bytes); rows may be strided, else a contiguous copy."""
    if not isinstance(a, np.ndarray):
        raise bad("%s: expected a numpy array, got %s" % (what, type(a).__name__))
    if a.dtype not in [np.dtype(d) for d in dtypes]:
        raise bad("%s: dtype %s, expected %s" % (what, a.dtype, " or ".join(np.dtype(d).name
                                                                            for d in dtypes)))
    want = (2,) if channels is None else (3,)
    if a.ndim not in want or (channels is not None and a.shape[2] != channels):
        raise bad("%s: shape %s, expected (height, width%s)"
                  % (what, a.shape, "" if channels is None else ", %d" % channels))
    pixel = a.itemsize * (1 if channels is None else channels)
    inner_ok = a.strides[1] == pixel and (channels is None or a.strides[2] == a.itemsize)
    if not inner_ok or a.strides[0] < a.shape[1] * pixel:
        a = np.ascontiguousarray(a)
    return a, a.ctypes.data, a.strides[0]


def out_array(a, shape, dtype, what):
    """A caller-given output array (checked: dtype, C-contiguous, writeable, size) or a new one."""
    if a is None:
        return np.empty(shape, dtype=dtype)
    if not isinstance(a, np.ndarray) or a.dtype != np.dtype(dtype):
        raise bad("%s: expected a numpy %s array" % (what, np.dtype(dtype).name))
    if a.shape != shape or not a.flags.c_contiguous or not a.flags.writeable:
        raise bad("%s: expected a writeable C-contiguous array of shape %s, got %s"
                  % (what, shape, a.shape))
    return a


# ---- out-structs as immutable records -----------------------------------------------------------
_records = {}


def _py_name(name):
    return name + "_" if keyword.iskeyword(name) else name


def record_type(ctype, typename):
    """A namedtuple type with ctype's fields (less struct_size; Python keywords get a trailing _)."""
    rt = _records.get(ctype)
    if rt is None:
        names = [_py_name(n) for n, _ in ctype._fields_ if n != "struct_size"]
        rt = collections.namedtuple(typename, names)
        rt.__doc__ = "Fields of %s (see include/srp/srp.h)." % ctype.__name__
        _records[ctype] = rt
    return rt


def _value(v):
    if isinstance(v, bytes):
        return text(v)
    if isinstance(v, _ffi.srp_pose):
        return pose_out(v)
    if isinstance(v, ctypes.Array):
        return tuple(v)
    return v


def to_record(struct, typename):
    rt = record_type(type(struct), typename)
    return rt(*[_value(getattr(struct, n)) for n, _ in type(struct)._fields_ if n != "struct_size"])


def sized(ctype):
    """An out-struct with struct_size set."""
    s = ctype()
    if any(n == "struct_size" for n, _ in ctype._fields_):
        s.struct_size = ctypes.sizeof(ctype)
    return s


class Options:
    """Mixin for options structs: __init__ calls the header's srp_X_options_init (so struct_size and
    every default are the library's), then sets keyword fields (a trailing _ for Python keywords:
    lambda_)."""

    _init = None  # name of srp_X_options_init

    def __init__(self, **fields):
        super().__init__()
        getattr(lib(), self._init)(ctypes.byref(self))
        names = {_py_name(n): n for n, _ in self._fields_}
        for k, v in fields.items():
            if k not in names or k == "struct_size":
                raise bad("%s: unknown field %r" % (type(self).__name__, k))
            try:
                self._set(names[k], v)
            except (TypeError, ValueError) as e:
                if isinstance(e, InvalidArgError):
                    raise
                raise bad("%s.%s: %s" % (type(self).__name__, k, e)) from None

    def _set(self, name, value):
        field = dict(self._fields_)[name]
        if field is _ffi.srp_pose:
            setattr(self, name, pose_in(value, "%s.%s" % (type(self).__name__, name)))
        elif issubclass(field, ctypes.Array):
            getattr(self, name)[:] = list(value)
        else:
            setattr(self, name, value)

    def __repr__(self):
        return "srp.%s(%s)" % (type(self).__name__, ", ".join(
            "%s=%r" % (_py_name(n), _value(getattr(self, n))) for n, _ in self._fields_))


def progress_options(options, options_cls, progress, what):
    """options (a copy, or options_cls() for None) with a progress trampoline installed that calls
    progress(fraction) -> truthy to cancel. Returns (options, keepalive, errors): an exception
    raised by the callback is caught (it must not cross into C), cancels, and is appended to
    errors for raise_progress_error. progress None: (options, None, [])."""
    errors = []
    if progress is None:
        return options, None, errors
    if not callable(progress):
        raise bad("%s: progress must be callable" % what)
    opts = options_cls.from_buffer_copy(options) if options is not None else options_cls()

    def trampoline(p, user):
        try:
            return 1 if progress(p.contents.fraction) else 0
        except BaseException as e:  # never into C: cancel, re-raise afterwards
            errors.append(e)
            return 1

    cb = _ffi.srp_progress_fn(trampoline)
    opts.progress = cb
    opts.progress_user = None
    return opts, cb, errors


def check_progress(status, errors, out, destroy):
    """check(status), but a progress callback's exception wins: the call's result (out, when it
    succeeded anyway) is destroyed with destroy and the exception re-raised."""
    from ._errors import CancelledError
    if errors:
        if status == _ffi.SRP_OK:
            destroy(out)
        try:
            check(status)
        except CancelledError as cancelled:
            raise errors[0] from cancelled
        raise errors[0]
    check(status)
