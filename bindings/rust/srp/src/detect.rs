//! The built-in detectors, LINEMOD and segment (srp_detector_*, srp_detect); their detections feed
//! [`crate::estimate`].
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

/// srp_segment_options with the library's defaults; fields via Deref.
#[derive(Debug, Clone, Copy)]
pub struct SegmentOptions(pub sys::srp_segment_options);

impl Default for SegmentOptions {
    fn default() -> Self {
        let mut o = sys::srp_segment_options::default();
        // SAFETY: a valid out pointer.
        unsafe { sys::srp_segment_options_init(&mut o) };
        SegmentOptions(o)
    }
}
crate::util_deref!(SegmentOptions, sys::srp_segment_options);

/// A region the segment detector dropped: its box (pixels) and why.
#[derive(Debug, Clone, PartialEq)]
pub struct DroppedProposal {
    pub x: f64,
    pub y: f64,
    pub width: f64,
    pub height: f64,
    pub reason: String,
}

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

    /// srp_detector_create_segment: object proposals from the depth above the table, labelled by
    /// their extent against the catalog's objects.
    pub fn create_segment(catalog: &Catalog, options: Option<&SegmentOptions>) -> Result<Detector> {
        let opts = options.copied().unwrap_or_default().0;
        let mut out = ptr::null_mut();
        // SAFETY: all pointers are valid for the call.
        check(unsafe { sys::srp_detector_create_segment(catalog.as_ptr(), &opts, &mut out) })?;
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

impl Detections {
    /// srp_detections_dropped_count / srp_detections_get_dropped: the regions a segment detector
    /// dropped, with the reasons.
    pub fn dropped(&self) -> Result<Vec<DroppedProposal>> {
        let mut n = 0usize;
        check(unsafe { sys::srp_detections_dropped_count(self.as_ptr(), &mut n) })?;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let mut d = sys::srp_dropped_proposal {
                struct_size: std::mem::size_of::<sys::srp_dropped_proposal>() as u32,
                ..Default::default()
            };
            check(unsafe { sys::srp_detections_get_dropped(self.as_ptr(), i, &mut d) })?;
            // SAFETY: libsrp keeps the reason alive until the handle drops.
            let reason = unsafe { std::ffi::CStr::from_ptr(d.reason) }.to_string_lossy().into_owned();
            out.push(DroppedProposal { x: d.x, y: d.y, width: d.width, height: d.height, reason });
        }
        Ok(out)
    }
}

/// srp_detect: the catalog's objects in `frame` (colour + depth, or depth alone without colour),
/// with a detector made for this catalog.
pub fn detect(detector: &Detector, catalog: &Catalog, frame: &Frame<'_>) -> Result<Detections> {
    let mut out = ptr::null_mut();
    check(unsafe { sys::srp_detect(detector.as_ptr(), catalog.as_ptr(), frame.as_raw(), &mut out) })?;
    Detections::from_out(out)
}
