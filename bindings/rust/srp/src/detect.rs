//! The built-in LINEMOD detector (srp_detector_*, srp_detect); its detections feed [`crate::estimate`].
use std::panic::resume_unwind;
use std::path::Path;
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Result};
use crate::scene::{with_progress, Detection, Frame};
use crate::sys;
use crate::util::{handle, path};
use crate::Intrinsics;

pub type DetectorInfo = sys::srp_detector_info;

/// srp_detector_options with the library's defaults; fields via Deref (`progress` is set by
/// [`Detector::create_linemod`] from its closure).
#[derive(Debug, Clone, Copy)]
pub struct DetectorOptions(pub sys::srp_detector_options);

impl Default for DetectorOptions {
    fn default() -> Self {
        let mut o = sys::srp_detector_options::default();
        // SAFETY: a valid out pointer.
        unsafe { sys::srp_detector_options_init(&mut o) };
        DetectorOptions(o)
    }
}
crate::util_deref!(DetectorOptions, sys::srp_detector_options);

handle!(
    /// LINEMOD templates rendered from a catalog's meshes. Send but not Sync: one thread at a time.
    Detector, sys::srp_detector, sys::srp_detector_destroy
);
// SAFETY: a detector may move between threads; it is not shared (no Sync).
unsafe impl Send for Detector {}

handle!(
    /// What srp_detect found (srp_detections).
    Detections, sys::srp_detections, sys::srp_detections_destroy
);
// SAFETY: immutable after srp_detect.
unsafe impl Send for Detections {}

impl Detector {
    /// srp_detector_create_linemod: builds the templates for this camera, or loads them from
    /// `cache` (written there when the file does not exist). `progress(fraction)` returning true
    /// cancels; a panic inside it cancels and is resumed here.
    pub fn create_linemod(
        catalog: &Catalog,
        intrinsics: &Intrinsics,
        options: Option<&DetectorOptions>,
        cache: Option<&Path>,
        progress: Option<&mut dyn FnMut(f64) -> bool>,
    ) -> Result<Detector> {
        let cache = cache.map(path).transpose()?;
        let mut opts = options.copied().unwrap_or_default().0;
        let mut out = ptr::null_mut();
        let status = with_progress(progress, |f, user| {
            opts.progress = f;
            opts.progress_user = user;
            // SAFETY: all pointers are valid for the call.
            unsafe {
                sys::srp_detector_create_linemod(
                    catalog.as_ptr(),
                    intrinsics,
                    &opts,
                    cache.as_ref().map_or(ptr::null(), |c| c.as_ptr()),
                    &mut out,
                )
            }
        });
        let status = status.unwrap_or_else(|payload| {
            if !out.is_null() {
                unsafe { sys::srp_detector_destroy(out) };
            }
            resume_unwind(payload)
        });
        check(status)?;
        Detector::from_out(out)
    }

    /// srp_detector_get_info.
    pub fn info(&self) -> Result<DetectorInfo> {
        let mut i = DetectorInfo { struct_size: std::mem::size_of::<DetectorInfo>() as u32, ..Default::default() };
        check(unsafe { sys::srp_detector_get_info(self.as_ptr(), &mut i) })?;
        Ok(i)
    }
}

impl Detections {
    /// srp_detections_get, copied out as [`Detection`]s (class_scores filled).
    pub fn get(&self) -> Result<Vec<Detection>> {
        let mut array = ptr::null();
        let mut n = 0usize;
        check(unsafe { sys::srp_detections_get(self.as_ptr(), &mut array, &mut n) })?;
        if n == 0 || array.is_null() {
            return Ok(Vec::new());
        }
        // SAFETY: libsrp keeps n detections (and their class arrays) alive until the handle drops.
        let raw = unsafe { std::slice::from_raw_parts(array, n) };
        Ok(raw
            .iter()
            .map(|d| {
                let k = d.num_scores.max(0) as usize;
                let (ids, scores) = unsafe {
                    (std::slice::from_raw_parts(d.class_ids, k), std::slice::from_raw_parts(d.class_scores, k))
                };
                Detection {
                    x: d.x,
                    y: d.y,
                    width: d.width,
                    height: d.height,
                    label: d.label,
                    score: d.score,
                    class_scores: ids.iter().copied().zip(scores.iter().copied()).collect(),
                }
            })
            .collect())
    }
}

/// srp_detect: the catalog's objects in `frame` (colour + depth, or depth alone without colour),
/// with a detector made for this catalog.
pub fn detect(detector: &Detector, catalog: &Catalog, frame: &Frame<'_>) -> Result<Detections> {
    let mut out = ptr::null_mut();
    check(unsafe { sys::srp_detect(detector.as_ptr(), catalog.as_ptr(), frame.as_raw(), &mut out) })?;
    Detections::from_out(out)
}
