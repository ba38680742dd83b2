//! Scenes (srp_scene_*), RGB-D frames (srp_frame_*) and perception (srp_estimate).
use std::any::Any;
use std::os::raw::{c_int, c_void};
use std::marker::PhantomData;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::path::Path;
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Error, Result};
use crate::sys;
use crate::util::{count, get_string, handle, index, path};
use crate::{Intrinsics, Pose};

pub type ObjectPose = sys::srp_object_pose;
pub type EstimateInfo = sys::srp_estimate_info;

handle!(
    /// Catalog objects and their camera-frame poses. Send but not Sync: one thread at a time.
    Scene, sys::srp_scene, sys::srp_scene_destroy
);
// SAFETY: a scene may move between threads; it is not shared (no Sync).
unsafe impl Send for Scene {}

impl Scene {
    /// srp_scene_create. intrinsics / camera_from_table None = unknown.
    pub fn create(
        objects: &[ObjectPose],
        intrinsics: Option<&Intrinsics>,
        camera_from_table: Option<&Pose>,
    ) -> Result<Scene> {
        let mut out = ptr::null_mut();
        let k = intrinsics.map_or(ptr::null(), |k| k as *const _);
        let t = camera_from_table.map_or(ptr::null(), |t| t as *const _);
        check(unsafe { sys::srp_scene_create(k, t, objects.as_ptr(), objects.len(), &mut out) })?;
        Scene::from_out(out)
    }

    /// srp_scene_load_json.
    pub fn load_json(file: &Path) -> Result<Scene> {
        let p = path(file)?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_scene_load_json(p.as_ptr(), &mut out) })?;
        Scene::from_out(out)
    }

    /// srp_scene_count.
    pub fn count(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_scene_count(self.as_ptr(), n) })
    }

    /// srp_scene_get.
    pub fn get(&self, i: usize) -> Result<ObjectPose> {
        let mut o = ObjectPose::default();
        check(unsafe { sys::srp_scene_get(self.as_ptr(), index(i)?, &mut o) })?;
        Ok(o)
    }

    /// Every object (get(i) for each index).
    pub fn objects(&self) -> Result<Vec<ObjectPose>> {
        (0..self.count()?).map(|i| self.get(i)).collect()
    }

    /// srp_scene_camera_from_table (ErrorKind::NotFound when the scene has none).
    pub fn camera_from_table(&self) -> Result<Pose> {
        let mut p = Pose::default();
        check(unsafe { sys::srp_scene_camera_from_table(self.as_ptr(), &mut p) })?;
        Ok(p)
    }

    /// srp_scene_intrinsics (zeros when unknown).
    pub fn intrinsics(&self) -> Result<Intrinsics> {
        let mut k = Intrinsics::default();
        check(unsafe { sys::srp_scene_intrinsics(self.as_ptr(), &mut k) })?;
        Ok(k)
    }

    /// srp_scene_to_json.
    pub fn to_json(&self) -> Result<String> {
        get_string(|b, c, n| unsafe { sys::srp_scene_to_json(self.as_ptr(), b, c, n) })
    }

    /// srp_scene_save_json.
    pub fn save_json(&self, file: &Path) -> Result<()> {
        let p = path(file)?;
        check(unsafe { sys::srp_scene_save_json(self.as_ptr(), p.as_ptr()) })
    }

    /// srp_scene_estimate_info (ErrorKind::NotFound for a scene not made by estimate).
    pub fn estimate_info(&self) -> Result<EstimateInfo> {
        let mut i = EstimateInfo { struct_size: std::mem::size_of::<EstimateInfo>() as u32, ..Default::default() };
        check(unsafe { sys::srp_scene_estimate_info(self.as_ptr(), &mut i) })?;
        Ok(i)
    }

    /// srp_scene_hypothesis_log_likelihood.
    pub fn hypothesis_log_likelihood(&self, i: usize) -> Result<f64> {
        let mut v = 0.0;
        check(unsafe { sys::srp_scene_hypothesis_log_likelihood(self.as_ptr(), index(i)?, &mut v) })?;
        Ok(v)
    }

    /// srp_scene_settle: a new scene with the known objects that no detection showed put under
    /// what hides them, and nothing floating.
    pub fn settle(&self, catalog: &Catalog, known_ids: &[i32]) -> Result<Scene> {
        let mut out = ptr::null_mut();
        check(unsafe {
            sys::srp_scene_settle(catalog.as_ptr(), self.as_ptr(), known_ids.as_ptr(), known_ids.len(), &mut out)
        })?;
        Scene::from_out(out)
    }
}

/// Depth pixels of a frame: u16 (metres = value * scale) or f32 metres, row-major, no padding.
#[derive(Debug, Clone, Copy)]
pub enum Depth<'a> {
    U16(&'a [u16], f64),
    F32(&'a [f32]),
}

/// An srp_frame borrowing its images for 'a (depth; optional colour, 3 bytes per pixel).
#[derive(Debug, Clone)]
pub struct Frame<'a> {
    raw: sys::srp_frame,
    _data: PhantomData<&'a [u8]>,
}

impl<'a> Frame<'a> {
    /// A frame of width x height pixels. The slices must hold width * height pixels.
    pub fn new(k: Intrinsics, width: usize, height: usize, depth: Depth<'a>) -> Result<Frame<'a>> {
        let mut f = sys::srp_frame::default();
        unsafe { sys::srp_frame_init(&mut f) };
        f.intrinsics = k;
        let (data, len, px, format, scale) = match depth {
            Depth::U16(d, s) => (d.as_ptr() as *const c_void, d.len(), 2, sys::SRP_DEPTH_U16, s),
            Depth::F32(d) => (d.as_ptr() as *const c_void, d.len(), 4, sys::SRP_DEPTH_F32, 0.0),
        };
        if len < width * height {
            return Err(Error::invalid(format!(
                "Frame: depth has {len} pixels, {width}x{height} needs {}",
                width * height
            )));
        }
        f.depth = sys::srp_depth_view {
            data,
            width: dim(width)?,
            height: dim(height)?,
            stride_bytes: dim(width * px)?,
            format,
            depth_scale: scale,
        };
        Ok(Frame { raw: f, _data: PhantomData })
    }

    /// Adds a colour image (SRP_PIXEL_RGB8 or SRP_PIXEL_BGR8) of the depth's size.
    pub fn with_color(mut self, rgb: &'a [u8], format: sys::srp_pixel_format) -> Result<Frame<'a>> {
        let (w, h) = (self.raw.depth.width as usize, self.raw.depth.height as usize);
        if rgb.len() < w * h * 3 {
            return Err(Error::invalid(format!(
                "Frame: colour has {} bytes, {w}x{h} RGB needs {}",
                rgb.len(),
                w * h * 3
            )));
        }
        self.raw.color = sys::srp_image_view {
            data: rgb.as_ptr(),
            width: w as i32,
            height: h as i32,
            stride_bytes: (w * 3) as i32,
            format,
        };
        Ok(self)
    }

    /// Sets the table pose in the camera frame.
    pub fn with_camera_from_table(mut self, t: Pose) -> Frame<'a> {
        self.raw.has_camera_from_table = 1;
        self.raw.camera_from_table = t;
        self
    }

    /// srp_frame_validate.
    pub fn validate(&self) -> Result<()> {
        check(unsafe { sys::srp_frame_validate(&self.raw) })
    }

    pub fn as_raw(&self) -> &sys::srp_frame {
        &self.raw
    }

    /// A frame over views someone else keeps valid (the simulator's observe).
    ///
    /// # Safety
    /// The views must stay valid for as long as the frame is used.
    pub(crate) unsafe fn from_raw(raw: sys::srp_frame) -> Frame<'static> {
        Frame { raw, _data: PhantomData }
    }
}

fn dim(v: usize) -> Result<i32> {
    i32::try_from(v).map_err(|_| Error::invalid(format!("Frame: size {v} too large")))
}

/// One detection (srp_detection): a box in pixels with a label + score, or per-class scores.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Detection {
    pub x: f64,
    pub y: f64,
    pub width: f64,
    pub height: f64,
    pub label: i32,
    pub score: f64,
    /// (catalog id, confidence) pairs; empty = use label and score.
    pub class_scores: Vec<(i32, f64)>,
}

/// srp_estimate_options with the library's defaults; fields via Deref (`progress` is set by
/// [`estimate`] from its closure).
#[derive(Debug, Clone, Copy)]
pub struct EstimateOptions(pub sys::srp_estimate_options);

impl Default for EstimateOptions {
    fn default() -> Self {
        let mut o = sys::srp_estimate_options::default();
        unsafe { sys::srp_estimate_options_init(&mut o) };
        EstimateOptions(o)
    }
}
crate::util_deref!(EstimateOptions, sys::srp_estimate_options);

/// Runs `call(progress_fn, user)` with `progress` (when given) installed as an srp_progress_fn;
/// Err(payload) when the closure panicked (the call was cancelled and the panic is to be resumed
/// once the caller has freed what the call made).
pub(crate) fn with_progress(
    progress: Option<&mut dyn FnMut(f64) -> bool>,
    call: impl FnOnce(sys::srp_progress_fn, *mut c_void) -> sys::srp_status,
) -> std::result::Result<sys::srp_status, Box<dyn Any + Send>> {
    let mut ctx = progress.map(|f| Progress { f, panic: None });
    let status = match ctx.as_mut() {
        // SAFETY (of the trampoline's use of user): ctx outlives the call.
        Some(c) => call(Some(progress_trampoline), c as *mut Progress<'_> as *mut c_void),
        None => call(None, ptr::null_mut()),
    };
    match ctx.and_then(|c| c.panic) {
        Some(payload) => Err(payload),
        None => Ok(status),
    }
}

/// The context behind `progress_trampoline`: the caller's closure and a panic caught in it.
struct Progress<'f> {
    f: &'f mut dyn FnMut(f64) -> bool,
    panic: Option<Box<dyn Any + Send>>,
}

unsafe extern "C" fn progress_trampoline(p: *const sys::srp_progress, user: *mut c_void) -> c_int {
    // SAFETY: user is the &mut Progress the caller passed, alive for the call.
    let ctx = &mut *(user as *mut Progress<'_>);
    if ctx.panic.is_some() || p.is_null() {
        return 1;
    }
    let fraction = (*p).fraction;
    match catch_unwind(AssertUnwindSafe(|| (ctx.f)(fraction))) {
        Ok(cancel) => cancel as c_int,
        Err(payload) => {
            ctx.panic = Some(payload); // never unwind into C: cancel, resume after the call
            1
        }
    }
}

/// srp_estimate (DIGEST): num_objects objects in `frame` from `detections`.
///
/// `progress(fraction)` returning true cancels (ErrorKind::Cancelled); a panic inside it cancels
/// the call and is resumed here once libsrp has returned.
pub fn estimate(
    catalog: &Catalog,
    frame: &Frame<'_>,
    detections: &[Detection],
    num_objects: i32,
    options: Option<&EstimateOptions>,
    progress: Option<&mut dyn FnMut(f64) -> bool>,
) -> Result<Scene> {
    let raw: Vec<sys::srp_detection> = detections
        .iter()
        .map(|d| {
            let mut r = sys::srp_detection {
                x: d.x,
                y: d.y,
                width: d.width,
                height: d.height,
                label: d.label,
                score: d.score,
                ..Default::default()
            };
            r.num_scores = d.class_scores.len() as i32;
            r
        })
        .collect();
    let ids: Vec<Vec<i32>> = detections.iter().map(|d| d.class_scores.iter().map(|c| c.0).collect()).collect();
    let scores: Vec<Vec<f64>> = detections.iter().map(|d| d.class_scores.iter().map(|c| c.1).collect()).collect();
    let mut raw = raw;
    for (i, r) in raw.iter_mut().enumerate() {
        if r.num_scores > 0 {
            r.class_ids = ids[i].as_ptr();
            r.class_scores = scores[i].as_ptr();
        }
    }
    let mut opts = options.copied().unwrap_or_default().0;
    let mut out = ptr::null_mut();
    let status = with_progress(progress, |f, user| {
        opts.progress = f;
        opts.progress_user = user;
        // SAFETY: all pointers are valid for the call.
        unsafe {
            sys::srp_estimate(catalog.as_ptr(), frame.as_raw(), raw.as_ptr(), raw.len(), num_objects, &opts, &mut out)
        }
    });
    let status = status.unwrap_or_else(|payload| {
        if !out.is_null() {
            unsafe { sys::srp_scene_destroy(out) };
        }
        resume_unwind(payload)
    });
    check(status)?;
    Scene::from_out(out)
}
