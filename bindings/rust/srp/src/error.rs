//! `srp::Error`: the status family of a failed call and srp_last_error().
use std::ffi::CStr;
use std::fmt;

use crate::sys;

/// The srp_status families (stable forever; `Other` for a family newer than this binding).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    InvalidArg,
    NotFound,
    Io,
    Format,
    BufferTooSmall,
    NoSolution,
    Timeout,
    Cancelled,
    Backend,
    Internal,
    Other(i32),
}

impl ErrorKind {
    pub fn from_status(status: sys::srp_status) -> ErrorKind {
        match status {
            sys::SRP_E_INVALID_ARG => ErrorKind::InvalidArg,
            sys::SRP_E_NOT_FOUND => ErrorKind::NotFound,
            sys::SRP_E_IO => ErrorKind::Io,
            sys::SRP_E_FORMAT => ErrorKind::Format,
            sys::SRP_E_BUFFER_TOO_SMALL => ErrorKind::BufferTooSmall,
            sys::SRP_E_NO_SOLUTION => ErrorKind::NoSolution,
            sys::SRP_E_TIMEOUT => ErrorKind::Timeout,
            sys::SRP_E_CANCELLED => ErrorKind::Cancelled,
            sys::SRP_E_BACKEND => ErrorKind::Backend,
            sys::SRP_E_INTERNAL => ErrorKind::Internal,
            other => ErrorKind::Other(other),
        }
    }
}

/// A failed libsrp call: its status and the thread's srp_last_error() at the time (or the
/// binding's own message for input it rejected before calling, such as a path with a NUL byte).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    pub kind: ErrorKind,
    pub status: sys::srp_status,
    pub message: String,
}

impl Error {
    pub(crate) fn invalid(message: impl Into<String>) -> Error {
        Error { kind: ErrorKind::InvalidArg, status: sys::SRP_E_INVALID_ARG, message: message.into() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}: {}", self.kind, self.message)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

/// Ok for SRP_OK, else the Error with srp_last_error() (read on this thread, right after the call).
pub(crate) fn check(status: sys::srp_status) -> Result<()> {
    if status == sys::SRP_OK {
        return Ok(());
    }
    // SAFETY: srp_last_error never returns NULL; the string is valid until the next call here.
    let message = unsafe { CStr::from_ptr(sys::srp_last_error()) }.to_string_lossy().into_owned();
    Err(Error { kind: ErrorKind::from_status(status), status, message })
}
