"""Finds and loads libsrp.so once, binds the FUNCTIONS table of _ffi.

Search order: the SRP_LIBRARY environment variable (a path to libsrp.so; an error if it does not
load), a libsrp.so.* next to this package, <prefix>/lib (and lib64, lib/<multiarch>) of the
prefixes above this package and of sys.prefix, then the system loader (ldconfig, LD_LIBRARY_PATH).
"""
import ctypes
import os
import sys
import sysconfig
import threading

from . import _ffi
from ._errors import LibraryNotFoundError

_NAMES = ("libsrp.so.%d" % _ffi.SRP_VERSION_MAJOR, "libsrp.so")
_lock = threading.Lock()
_lib = None
_path = None


def _candidates():
    here = os.path.dirname(os.path.abspath(__file__))
    dirs = [here]
    multiarch = sysconfig.get_config_var("MULTIARCH") or ""
    prefixes = []
    p = here
    for _ in range(5):  # <prefix>/lib/python3.X/site-packages/srp -> <prefix>
        p = os.path.dirname(p)
        prefixes.append(p)
    prefixes.append(sys.prefix)
    for prefix in prefixes:
        for sub in ("lib", "lib64", os.path.join("lib", multiarch) if multiarch else None):
            if sub:
                dirs.append(os.path.join(prefix, sub))
    for d in dirs:
        for n in _NAMES:
            yield os.path.join(d, n)


def _load():
    global _path
    env = os.environ.get("SRP_LIBRARY")
    if env:
        try:
            lib = ctypes.CDLL(env)
        except OSError as e:
            raise LibraryNotFoundError("SRP_LIBRARY=%s could not be loaded: %s" % (env, e)) from None
        _path = env
        return lib
    tried = []
    for c in _candidates():
        if os.path.exists(c):
            try:
                lib = ctypes.CDLL(c)
                _path = c
                return lib
            except OSError as e:
                tried.append("%s (%s)" % (c, e))
    for n in _NAMES:
        try:
            lib = ctypes.CDLL(n)
            _path = n
            return lib
        except OSError:
            tried.append(n + " (system loader)")
    raise LibraryNotFoundError(
        "libsrp.so not found: set SRP_LIBRARY to its path (e.g. build/lib/libsrp.so), install it "
        "into this package's prefix, or add its folder to LD_LIBRARY_PATH. Tried: "
        + "; ".join(tried[-4:] if tried else ["nothing"]))


def _missing_stub(name, path):
    def stub(*args):
        raise LibraryNotFoundError("%s lacks %s (older than this binding)" % (path, name))
    return stub


def lib():
    """The loaded, bound libsrp (a ctypes.CDLL); loads it on first use."""
    global _lib
    if _lib is None:
        with _lock:
            if _lib is None:
                handle = _load()
                major = handle.srp_version
                major.restype = ctypes.c_uint32
                got = major() // 10000
                if got != _ffi.SRP_VERSION_MAJOR:
                    raise LibraryNotFoundError("%s is libsrp %d.x; this binding needs %d.x"
                                               % (_path, got, _ffi.SRP_VERSION_MAJOR))
                for name in _ffi.bind(handle):
                    setattr(handle, name, _missing_stub(name, _path))
                _lib = handle
    return _lib


def path():
    """Where libsrp was loaded from."""
    lib()
    return _path
