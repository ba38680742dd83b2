//! Helpers shared by the wrappers: strings, paths, the (buf, capacity, needed) convention.
use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::path::Path;

use crate::error::{check, Error, Result};
use crate::sys;

/// A borrowed C string as an owned String ("" for NULL).
pub(crate) fn string(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: libsrp returns NUL-terminated strings that live as long as their handle.
    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
}

pub(crate) fn path(p: &Path) -> Result<CString> {
    use std::os::unix::ffi::OsStrExt;
    CString::new(p.as_os_str().as_bytes())
        .map_err(|_| Error::invalid(format!("{}: path contains a NUL byte", p.display())))
}

/// Calls a (buf, capacity, needed) getter twice: for the size, then for the text.
pub(crate) fn get_string(f: impl Fn(*mut c_char, usize, *mut usize) -> sys::srp_status) -> Result<String> {
    let mut needed = 0usize;
    let s = f(std::ptr::null_mut(), 0, &mut needed);
    if s != sys::SRP_E_BUFFER_TOO_SMALL {
        check(s)?;
    }
    if needed <= 1 {
        return Ok(String::new());
    }
    let mut buf = vec![0u8; needed];
    check(f(buf.as_mut_ptr() as *mut c_char, buf.len(), &mut needed))?;
    let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
    buf.truncate(end);
    Ok(String::from_utf8_lossy(&buf).into_owned())
}

pub(crate) fn count(f: impl FnOnce(*mut i32) -> sys::srp_status) -> Result<usize> {
    let mut n = 0i32;
    check(f(&mut n))?;
    Ok(n.max(0) as usize)
}

pub(crate) fn index(i: usize) -> Result<i32> {
    i32::try_from(i).map_err(|_| Error::invalid(format!("index {i} out of range")))
}

/// Flattens (parent_id, child_id) pairs into the header's near_pairs layout.
pub(crate) fn flat_pairs(pairs: &[(i32, i32)]) -> Vec<i32> {
    pairs.iter().flat_map(|&(a, b)| [a, b]).collect()
}

/// Declares an owning handle type: a NonNull pointer destroyed on Drop.
macro_rules! handle {
    ($(#[$m:meta])* $name:ident, $raw:ty, $destroy:path) => {
        $(#[$m])*
        pub struct $name {
            ptr: std::ptr::NonNull<$raw>,
        }
        impl $name {
            /// Takes ownership of a handle made by libsrp (non-NULL after an SRP_OK call).
            pub(crate) fn from_out(ptr: *mut $raw) -> crate::Result<Self> {
                std::ptr::NonNull::new(ptr).map(|ptr| $name { ptr }).ok_or_else(|| crate::Error {
                    kind: crate::ErrorKind::Internal, status: crate::sys::SRP_E_INTERNAL,
                    message: concat!(stringify!($name), ": libsrp returned SRP_OK and NULL").into() })
            }
            /// The raw handle, for srp-sys calls; it stays owned by self.
            pub fn as_ptr(&self) -> *mut $raw {
                self.ptr.as_ptr()
            }
        }
        impl Drop for $name {
            fn drop(&mut self) {
                // SAFETY: the pointer came from libsrp and is destroyed exactly once.
                unsafe { $destroy(self.ptr.as_ptr()) }
            }
        }
        impl std::fmt::Debug for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, concat!("srp::", stringify!($name), "({:p})"), self.ptr)
            }
        }
    };
}
pub(crate) use handle;
