//! Safe Rust wrappers of libsrp's C ABI (`include/srp/srp.h`), over the raw `srp-sys`.
//!
//! The mapping is mechanical so that a new header function is a small edit: `srp_<noun>_<verb>`
//! becomes a method of the handle type `<Noun>` (`srp_scene_count` -> `Scene::count`), the verbs
//! `srp_render`, `srp_estimate`, `srp_detect`, `srp_plan` and `srp_execute` are free functions, options structs are
//! `<Noun>Options` wrappers whose `Default` calls `srp_X_options_init` (fields through `Deref`),
//! and every non-OK status is an [`Error`] with its [`ErrorKind`] family and srp_last_error().
//! Handles free themselves on `Drop`. Immutable handles (Catalog, SceneGraph, Domain, TaskPlan,
//! Robot) are `Send + Sync`; per-thread ones (Scene) are `Send` only. Callbacks catch panics and never
//! unwind into C.
use std::os::raw::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::RwLock;

pub use srp_sys as sys;

/// Implements Deref/DerefMut from an options newtype to its raw struct.
macro_rules! util_deref {
    ($t:ty, $raw:ty) => {
        impl std::ops::Deref for $t {
            type Target = $raw;
            fn deref(&self) -> &$raw {
                &self.0
            }
        }
        impl std::ops::DerefMut for $t {
            fn deref_mut(&mut self) -> &mut $raw {
                &mut self.0
            }
        }
    };
}
pub(crate) use util_deref;

mod catalog;
mod detect;
mod error;
mod execute;
mod goal;
mod graph;
mod plan;
mod robot;
mod scene;
mod util;

pub use catalog::{
    output_size, render, render_into, tableware_write, Catalog, CatalogOptions, ObjectInfo, Placement, Render,
    RenderOptions, RenderTarget,
};
pub use detect::{detect, Detections, Detector, DetectorInfo, DetectorOptions, DroppedProposal, SegmentOptions};
pub use error::{Error, ErrorKind, Result};
pub use execute::{
    execute, Controller, ExecuteOptions, ExecutionReport, ExecutionStep, ExecutionSummary, Reporting, SimOptions,
    SimRobot,
};
pub use goal::{plan_goal, plan_pddl, Goal, GoalRelation, Problem};
pub use graph::{GraphEdge, GraphNode, SceneGraph, SceneGraphOptions};
pub use plan::{plan, ActionMotion, Domain, MotionSegment, PlanAction, PlanOptions, PlanStats, TaskPlan, Trajectory};
pub use robot::{JointInfo, Robot, RobotInfo};
pub use scene::{estimate, Depth, Detection, EstimateInfo, EstimateOptions, Frame, ObjectPose, Scene};

/// srp_pose: p metres, q a unit quaternion (w, x, y, z).
pub type Pose = sys::srp_pose;
/// srp_intrinsics: pinhole camera (OpenCV convention).
pub type Intrinsics = sys::srp_intrinsics;

/// The identity pose.
pub fn identity() -> Pose {
    Pose { p: [0.0; 3], q: [1.0, 0.0, 0.0, 0.0] }
}

/// srp_version: major * 10000 + minor * 100 + patch.
pub fn version() -> u32 {
    unsafe { sys::srp_version() }
}

/// srp_version_string.
pub fn version_string() -> String {
    util::string(unsafe { sys::srp_version_string() })
}

/// srp_status_str.
pub fn status_str(status: sys::srp_status) -> String {
    util::string(unsafe { sys::srp_status_str(status) })
}

/// srp_last_error: the calling thread's last failure message.
pub fn last_error() -> String {
    util::string(unsafe { sys::srp_last_error() })
}

/// srp_clear_error.
pub fn clear_error() {
    unsafe { sys::srp_clear_error() }
}

type LogFn = Box<dyn Fn(sys::srp_log_level, &str) + Send + Sync>;
static LOGGER: RwLock<Option<LogFn>> = RwLock::new(None);

unsafe extern "C" fn log_trampoline(level: sys::srp_log_level, message: *const c_char, _user: *mut c_void) {
    let text = util::string(message);
    // A panic in the user's logger is swallowed: it must not unwind into libsrp's threads.
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Ok(guard) = LOGGER.read() {
            if let Some(f) = guard.as_ref() {
                f(level, &text);
            }
        }
    }));
}

/// srp_set_log_callback: `f(level, message)` receives log messages at or above `min_level`, from
/// any of libsrp's threads; None clears it.
pub fn set_log_callback(f: Option<LogFn>, min_level: sys::srp_log_level) -> Result<()> {
    let install = f.is_some();
    if install {
        *LOGGER.write().unwrap_or_else(|e| e.into_inner()) = f;
        error::check(unsafe { sys::srp_set_log_callback(Some(log_trampoline), std::ptr::null_mut(), min_level) })
    } else {
        let r = error::check(unsafe { sys::srp_set_log_callback(None, std::ptr::null_mut(), min_level) });
        *LOGGER.write().unwrap_or_else(|e| e.into_inner()) = None;
        r
    }
}
