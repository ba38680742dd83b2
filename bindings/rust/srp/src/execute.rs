//! Execution: srp_execute with a Rust controller or the simulated robot (srp_sim_robot_*), and
//! the execution report (srp_execution_report_*).
use std::any::Any;
use std::os::raw::c_void;
use std::marker::PhantomData;
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Error, Result};
use crate::plan::TaskPlan;
use crate::robot::Robot;
use crate::scene::{Frame, Scene};
use crate::sys;
use crate::util::{handle, index, string};

/// srp_execute_options with the library's defaults; fields via Deref.
#[derive(Debug, Clone, Copy)]
pub struct ExecuteOptions(pub sys::srp_execute_options);
impl Default for ExecuteOptions {
    fn default() -> Self {
        let mut o = sys::srp_execute_options::default();
        unsafe { sys::srp_execute_options_init(&mut o) };
        ExecuteOptions(o)
    }
}
crate::util_deref!(ExecuteOptions, sys::srp_execute_options);

/// srp_sim_options with the library's defaults; fields via Deref.
#[derive(Debug, Clone, Copy)]
pub struct SimOptions(pub sys::srp_sim_options);
impl Default for SimOptions {
    fn default() -> Self {
        let mut o = sys::srp_sim_options::default();
        unsafe { sys::srp_sim_options_init(&mut o) };
        SimOptions(o)
    }
}
crate::util_deref!(SimOptions, sys::srp_sim_options);

/// One step of an execution (srp_execution_step, strings copied).
#[derive(Debug, Clone, PartialEq)]
pub struct ExecutionStep {
    pub index: i32,
    pub action: String,
    pub success: bool,
    pub message: String,
    pub observed: String,
    pub seconds: f64,
}

impl ExecutionStep {
    fn from_raw(s: &sys::srp_execution_step) -> ExecutionStep {
        ExecutionStep {
            index: s.index,
            action: string(s.action),
            success: s.success != 0,
            message: string(s.message),
            observed: string(s.observed),
            seconds: s.seconds,
        }
    }
}

/// srp_execution_summary (message copied).
#[derive(Debug, Clone, PartialEq)]
pub struct ExecutionSummary {
    pub success: bool,
    pub cancelled: bool,
    pub replans: i32,
    pub num_steps: usize,
    pub final_observed: bool,
    pub seconds: f64,
    pub message: String,
}

/// The host's arm driver (the header's srp_controller). Required: `execute_trajectory` and
/// `set_gripper`; `joint_state` and `observe` are passed to libsrp only when `has_joint_state()` /
/// `observes()` say so (else NULL: unknown, open loop). A panic in any callback cancels the
/// execution and is resumed after srp_execute returns.
pub trait Controller {
    /// Runs `times.len()` states (seconds; positions/velocities row-major `n x dof`). true = done,
    /// false = the arm failed (execution replans).
    fn execute_trajectory(&mut self, dof: usize, times: &[f64], positions: &[f64], velocities: &[f64]) -> bool;
    /// close = true: grasp (true when an object is held); false: open to `opening` metres.
    fn set_gripper(&mut self, opening: f64, close: bool) -> bool;
    fn has_joint_state(&self) -> bool {
        false
    }
    /// The arm's joint positions now into `q` (dof values); false when unknown.
    fn joint_state(&mut self, _q: &mut [f64]) -> bool {
        false
    }
    fn observes(&self) -> bool {
        false
    }
    /// A fresh RGB-D frame of the scene; its images must stay valid until the next call (keep them
    /// in self). None when no frame is available.
    fn observe(&mut self) -> Option<Frame<'_>> {
        None
    }
    /// After every step; true cancels the execution.
    fn report(&mut self, _step: &ExecutionStep) -> bool {
        false
    }
}

struct Ctx<'c, C> {
    controller: &'c mut C,
    panic: Option<Box<dyn Any + Send>>,
}

/// Runs `f` on the controller unless a callback already panicked; a panic is kept (it never
/// unwinds into C) and gives `failure`.
unsafe fn guarded<C: Controller>(user: *mut c_void, failure: i32, f: impl FnOnce(&mut C) -> i32) -> i32 {
    let ctx = &mut *(user as *mut Ctx<'_, C>);
    if ctx.panic.is_some() {
        return failure;
    }
    let controller = &mut *ctx.controller;
    match catch_unwind(AssertUnwindSafe(|| f(controller))) {
        Ok(v) => v,
        Err(p) => {
            ctx.panic = Some(p);
            failure
        }
    }
}

unsafe fn slice<'a>(p: *const f64, n: usize) -> &'a [f64] {
    if p.is_null() || n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(p, n)
    }
}

unsafe extern "C" fn trajectory_cb<C: Controller>(
    user: *mut c_void,
    n: i32,
    dof: i32,
    t: *const f64,
    p: *const f64,
    v: *const f64,
) -> i32 {
    guarded::<C>(user, 1, |c| {
        let (n, d) = (n.max(0) as usize, dof.max(0) as usize);
        (!c.execute_trajectory(d, slice(t, n), slice(p, n * d), slice(v, n * d))) as i32
    })
}

unsafe extern "C" fn gripper_cb<C: Controller>(user: *mut c_void, opening: f64, close: i32) -> i32 {
    guarded::<C>(user, 1, |c| (!c.set_gripper(opening, close != 0)) as i32)
}

unsafe extern "C" fn joint_state_cb<C: Controller>(user: *mut c_void, q: *mut f64, dof: i32) -> i32 {
    guarded::<C>(user, 1, |c| {
        if q.is_null() {
            return 1;
        }
        (!c.joint_state(std::slice::from_raw_parts_mut(q, dof.max(0) as usize))) as i32
    })
}

unsafe extern "C" fn observe_cb<C: Controller>(user: *mut c_void, out: *mut sys::srp_frame) -> i32 {
    guarded::<C>(user, 1, |c| match c.observe() {
        Some(f) if !out.is_null() => {
            *out = *f.as_raw();
            0
        }
        _ => 1,
    })
}

unsafe extern "C" fn report_cb<C: Controller>(user: *mut c_void, step: *const sys::srp_execution_step) -> i32 {
    // A panic in an earlier callback cancels here (guarded returns the failure value 1).
    guarded::<C>(user, 1, |c| c.report(&ExecutionStep::from_raw(&*step)) as i32)
}

handle!(
    /// What srp_execute did. Send (moves between threads), not Sync.
    ExecutionReport, sys::srp_execution_report, sys::srp_execution_report_destroy
);
// SAFETY: a report is not documented as shareable; moving it is fine.
unsafe impl Send for ExecutionReport {}

impl ExecutionReport {
    /// srp_execution_report_summary.
    pub fn summary(&self) -> Result<ExecutionSummary> {
        let mut s = sys::srp_execution_summary {
            struct_size: std::mem::size_of::<sys::srp_execution_summary>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_execution_report_summary(self.as_ptr(), &mut s) })?;
        Ok(ExecutionSummary {
            success: s.success != 0,
            cancelled: s.cancelled != 0,
            replans: s.replans,
            num_steps: s.num_steps.max(0) as usize,
            final_observed: s.final_observed != 0,
            seconds: s.seconds,
            message: string(s.message),
        })
    }

    /// srp_execution_report_step.
    pub fn step(&self, i: usize) -> Result<ExecutionStep> {
        let mut s = sys::srp_execution_step {
            struct_size: std::mem::size_of::<sys::srp_execution_step>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_execution_report_step(self.as_ptr(), index(i)?, &mut s) })?;
        Ok(ExecutionStep::from_raw(&s))
    }

    pub fn steps(&self) -> Result<Vec<ExecutionStep>> {
        (0..self.summary()?.num_steps).map(|i| self.step(i)).collect()
    }

    /// srp_execution_report_scene: the final scene.
    pub fn scene(&self) -> Result<Scene> {
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_execution_report_scene(self.as_ptr(), &mut out) })?;
        Scene::from_out(out)
    }
}

/// srp_execute with a Rust controller. `plan` must have been made with PlanOptions::robot.
pub fn execute<C: Controller>(
    catalog: &Catalog,
    robot: &Robot,
    plan: &TaskPlan,
    controller: &mut C,
    options: Option<&ExecuteOptions>,
) -> Result<ExecutionReport> {
    let (joint_state, observes) = (controller.has_joint_state(), controller.observes());
    let mut ctx = Ctx { controller, panic: None };
    let mut c = sys::srp_controller::default();
    unsafe { sys::srp_controller_init(&mut c) };
    c.user = &mut ctx as *mut Ctx<'_, C> as *mut c_void;
    c.execute_trajectory = Some(trajectory_cb::<C>);
    c.set_gripper = Some(gripper_cb::<C>);
    c.joint_state = if joint_state { Some(joint_state_cb::<C>) } else { None };
    c.observe = if observes { Some(observe_cb::<C>) } else { None };
    c.report = Some(report_cb::<C>);
    let o = options.map_or(ptr::null(), |o| &o.0 as *const _);
    let mut out = ptr::null_mut();
    // SAFETY: ctx outlives the call; every callback reaches it through `user`.
    let status = unsafe { sys::srp_execute(catalog.as_ptr(), robot.as_ptr(), plan.as_ptr(), &c, o, &mut out) };
    if let Some(p) = ctx.panic.take() {
        if !out.is_null() {
            unsafe { sys::srp_execution_report_destroy(out) };
        }
        resume_unwind(p);
    }
    check(status)?;
    ExecutionReport::from_out(out)
}

/// The built-in simulated robot over a true scene; borrows its catalog and robot ('a), as the
/// header requires them to outlive it. Send, not Sync (one thread at a time). It is a
/// [`Controller`] (forwarding to srp_sim_robot_controller's callbacks), so [`execute`] runs it;
/// wrap it in [`Reporting`] to see the steps.
pub struct SimRobot<'a> {
    ptr: ptr::NonNull<sys::srp_sim_robot>,
    raw: sys::srp_controller,
    _borrows: PhantomData<(&'a Catalog, &'a Robot)>,
}
// SAFETY: used by one thread at a time; may move between threads.
unsafe impl Send for SimRobot<'_> {}

impl Drop for SimRobot<'_> {
    fn drop(&mut self) {
        unsafe { sys::srp_sim_robot_destroy(self.ptr.as_ptr()) }
    }
}

impl<'a> SimRobot<'a> {
    /// srp_sim_robot_create: `truth` needs a table frame.
    pub fn create(catalog: &'a Catalog, robot: &'a Robot, truth: &Scene, options: Option<&SimOptions>) -> Result<Self> {
        let mut out = ptr::null_mut();
        let o = options.map_or(ptr::null(), |o| &o.0 as *const _);
        check(unsafe { sys::srp_sim_robot_create(catalog.as_ptr(), robot.as_ptr(), truth.as_ptr(), o, &mut out) })?;
        let ptr = ptr::NonNull::new(out).ok_or_else(|| Error::invalid("srp_sim_robot_create returned NULL"))?;
        let mut sim = SimRobot { ptr, raw: sys::srp_controller::default(), _borrows: PhantomData };
        sim.raw = sim.controller()?;
        Ok(sim)
    }

    /// srp_sim_robot_controller: the raw callbacks driving this simulator (user = the simulator).
    pub fn controller(&mut self) -> Result<sys::srp_controller> {
        let mut c = sys::srp_controller::default();
        unsafe { sys::srp_controller_init(&mut c) };
        check(unsafe { sys::srp_sim_robot_controller(self.ptr.as_ptr(), &mut c) })?;
        Ok(c)
    }

    /// srp_sim_robot_scene: the simulator's true scene now.
    pub fn scene(&self) -> Result<Scene> {
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_sim_robot_scene(self.ptr.as_ptr(), &mut out) })?;
        Scene::from_out(out)
    }
}

impl Controller for SimRobot<'_> {
    fn execute_trajectory(&mut self, dof: usize, times: &[f64], positions: &[f64], velocities: &[f64]) -> bool {
        let f = self.raw.execute_trajectory.expect("srp_sim_robot_controller sets execute_trajectory");
        let n = times.len() as i32;
        unsafe { f(self.raw.user, n, dof as i32, times.as_ptr(), positions.as_ptr(), velocities.as_ptr()) == 0 }
    }
    fn set_gripper(&mut self, opening: f64, close: bool) -> bool {
        let f = self.raw.set_gripper.expect("srp_sim_robot_controller sets set_gripper");
        unsafe { f(self.raw.user, opening, close as i32) == 0 }
    }
    fn has_joint_state(&self) -> bool {
        self.raw.joint_state.is_some()
    }
    fn joint_state(&mut self, q: &mut [f64]) -> bool {
        self.raw.joint_state.map_or(false, |f| unsafe { f(self.raw.user, q.as_mut_ptr(), q.len() as i32) == 0 })
    }
    fn observes(&self) -> bool {
        self.raw.observe.is_some()
    }
    fn observe(&mut self) -> Option<Frame<'_>> {
        let f = self.raw.observe?;
        let mut frame = sys::srp_frame::default();
        // SAFETY: the simulator keeps the frame's views valid until its next observe call.
        (unsafe { f(self.raw.user, &mut frame) } == 0).then(|| unsafe { Frame::from_raw(frame) })
    }
}

/// A controller plus a report closure (true cancels): `execute(.., &mut Reporting(&mut sim, |s| ..), ..)`.
pub struct Reporting<'c, C, F>(pub &'c mut C, pub F);

impl<C: Controller, F: FnMut(&ExecutionStep) -> bool> Controller for Reporting<'_, C, F> {
    fn execute_trajectory(&mut self, dof: usize, times: &[f64], positions: &[f64], velocities: &[f64]) -> bool {
        self.0.execute_trajectory(dof, times, positions, velocities)
    }
    fn set_gripper(&mut self, opening: f64, close: bool) -> bool {
        self.0.set_gripper(opening, close)
    }
    fn has_joint_state(&self) -> bool {
        self.0.has_joint_state()
    }
    fn joint_state(&mut self, q: &mut [f64]) -> bool {
        self.0.joint_state(q)
    }
    fn observes(&self) -> bool {
        self.0.observes()
    }
    fn observe(&mut self) -> Option<Frame<'_>> {
        self.0.observe()
    }
    fn report(&mut self, step: &ExecutionStep) -> bool {
        (self.1)(step) || self.0.report(step)
    }
}
