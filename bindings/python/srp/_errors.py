"""Exceptions: one per srp_status family, all derived from SrpError."""
from . import _ffi


class SrpError(Exception):
    """A libsrp call failed. `status` is the srp_status code, `message` srp_last_error() (or the
    binding's own message for input it rejected before calling the library)."""

    status = None

    def __init__(self, message, status=None):
        super().__init__(message)
        self.message = message
        if status is not None:
            self.status = status

    def __str__(self):
        return self.message


class InvalidArgError(SrpError, ValueError):
    """SRP_E_INVALID_ARG: an argument is NULL, out of range, NaN or inconsistent (also raised by the
    binding for arrays of the wrong dtype or shape)."""
    status = _ffi.SRP_E_INVALID_ARG


class NotFoundError(SrpError, LookupError):
    """SRP_E_NOT_FOUND: a file, object id or name does not exist."""
    status = _ffi.SRP_E_NOT_FOUND


class IoError(SrpError, OSError):
    """SRP_E_IO: a file could not be read or written."""
    status = _ffi.SRP_E_IO


class FormatError(SrpError):
    """SRP_E_FORMAT: a file or string is malformed (JSON, PLY, PNG, BOP, PDDL)."""
    status = _ffi.SRP_E_FORMAT


class BufferTooSmallError(SrpError):
    """SRP_E_BUFFER_TOO_SMALL: a caller buffer is too small."""
    status = _ffi.SRP_E_BUFFER_TOO_SMALL


class NoSolutionError(SrpError):
    """SRP_E_NO_SOLUTION: a planner proved there is no plan within its limits."""
    status = _ffi.SRP_E_NO_SOLUTION


class TimedOutError(SrpError):
    """SRP_E_TIMEOUT: a time budget ran out."""
    status = _ffi.SRP_E_TIMEOUT


class CancelledError(SrpError):
    """SRP_E_CANCELLED: a progress callback stopped the call. When a Python callback raised, that
    exception is re-raised instead, chained to this one."""
    status = _ffi.SRP_E_CANCELLED


class BackendError(SrpError):
    """SRP_E_BACKEND: a backend (OSMesa, assimp, OpenCV) failed."""
    status = _ffi.SRP_E_BACKEND


class InternalError(SrpError):
    """SRP_E_INTERNAL: a bug or out of memory."""
    status = _ffi.SRP_E_INTERNAL


class ClosedError(SrpError, ValueError):
    """A handle was used after close()."""
    status = _ffi.SRP_E_INVALID_ARG


class LibraryNotFoundError(OSError):
    """libsrp.so could not be found or loaded (see srp._lib for the search order)."""


BY_STATUS = {cls.status: cls for cls in (InvalidArgError, NotFoundError, IoError, FormatError,
                                         BufferTooSmallError, NoSolutionError, TimedOutError,
                                         CancelledError, BackendError, InternalError)}


def error_for(status, message):
    """The exception for a non-OK status (SrpError itself for a family this binding predates)."""
    cls = BY_STATUS.get(status, SrpError)
    if cls is SrpError:
        return SrpError(message or "srp status %d" % status, status)
    return cls(message or "srp status %d" % status)
