//! PDDL domains (srp_domain_*) and task planning (srp_plan, srp_task_plan_*).
use std::path::Path;
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Result};
use crate::graph::SceneGraphOptions;
use crate::robot::Robot;
use crate::scene::Scene;
use crate::sys;
use crate::util::{count, flat_pairs, get_string, handle, index, path, string};

pub type PlanStats = sys::srp_plan_stats;
pub type ActionMotion = sys::srp_action_motion;
pub type MotionSegment = sys::srp_motion_segment;

handle!(
    /// An immutable PDDL domain: Send + Sync.
    Domain, sys::srp_domain, sys::srp_domain_destroy
);
// SAFETY: immutable; documented as usable from many threads.
unsafe impl Send for Domain {}
unsafe impl Sync for Domain {}

impl Domain {
    /// srp_domain_load.
    pub fn load(file: &Path) -> Result<Domain> {
        let p = path(file)?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_domain_load(p.as_ptr(), &mut out) })?;
        Domain::from_out(out)
    }

    /// srp_domain_default: the built-in pick-and-place domain.
    pub fn builtin() -> Result<Domain> {
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_domain_default(&mut out) })?;
        Domain::from_out(out)
    }

    /// srp_domain_to_pddl.
    pub fn to_pddl(&self) -> Result<String> {
        get_string(|b, c, n| unsafe { sys::srp_domain_to_pddl(self.as_ptr(), b, c, n) })
    }
}

/// srp_plan_options with the library's defaults; plain fields via Deref. `graph`,
/// `goal_near_pairs` and `robot` (motion planning) replace the raw pointer fields at call time.
#[derive(Debug, Clone)]
pub struct PlanOptions<'r> {
    pub raw: sys::srp_plan_options,
    pub graph: Option<SceneGraphOptions>,
    pub goal_near_pairs: Vec<(i32, i32)>,
    pub robot: Option<&'r Robot>,
}

impl Default for PlanOptions<'_> {
    fn default() -> Self {
        let mut raw = sys::srp_plan_options::default();
        unsafe { sys::srp_plan_options_init(&mut raw) };
        PlanOptions { raw, graph: None, goal_near_pairs: Vec::new(), robot: None }
    }
}

impl std::ops::Deref for PlanOptions<'_> {
    type Target = sys::srp_plan_options;
    fn deref(&self) -> &Self::Target {
        &self.raw
    }
}
impl std::ops::DerefMut for PlanOptions<'_> {
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut self.raw
    }
}

/// One grounded action (srp_plan_action, strings copied; indices into the initial scene).
#[derive(Debug, Clone, PartialEq)]
pub struct PlanAction {
    pub name: String,
    pub text: String,
    pub num_args: i32,
    pub relation: sys::srp_relation,
    pub object_id: i32,
    pub object_index: i32,
    pub target_is_table: bool,
    pub target_id: i32,
    pub target_index: i32,
    pub near_parent_id: i32,
    pub near_parent_index: i32,
    pub establishes_goal: bool,
    pub establishes: String,
}

handle!(
    /// An immutable task plan: Send + Sync.
    TaskPlan, sys::srp_task_plan, sys::srp_task_plan_destroy
);
// SAFETY: immutable; documented as readable from many threads.
unsafe impl Send for TaskPlan {}
unsafe impl Sync for TaskPlan {}

/// Calls `f` with the raw srp_plan_options of `options` (NULL for None), its pointer fields set to
/// locals that live for the call.
fn with_raw_options<T>(
    options: Option<&PlanOptions<'_>>,
    f: impl FnOnce(*const sys::srp_plan_options) -> T,
) -> T {
    let mut graph_pairs = Vec::new();
    let graph = options.and_then(|o| o.graph.as_ref()).map(|g| g.to_raw(&mut graph_pairs));
    let goal_pairs = options.map(|o| flat_pairs(&o.goal_near_pairs)).unwrap_or_default();
    let raw = options.map(|o| {
        let mut r = o.raw;
        r.graph = graph.as_ref().map_or(ptr::null(), |g| g as *const _);
        r.goal_near_pairs = if goal_pairs.is_empty() { ptr::null() } else { goal_pairs.as_ptr() };
        r.num_goal_near_pairs = o.goal_near_pairs.len() as i32;
        r.robot = o.robot.map_or(ptr::null(), |robot| robot.as_ptr() as *const _);
        r
    });
    f(raw.as_ref().map_or(ptr::null(), |r| r as *const _))
}

/// Runs one of the planning entry points `call(options, &mut out)` and adopts the plan it made.
pub(crate) fn planned(
    options: Option<&PlanOptions<'_>>,
    call: impl FnOnce(*const sys::srp_plan_options, *mut *mut sys::srp_task_plan) -> sys::srp_status,
) -> Result<TaskPlan> {
    let mut out = ptr::null_mut();
    check(with_raw_options(options, |o| call(o, &mut out)))?;
    TaskPlan::from_out(out)
}

/// srp_plan: from `initial` to the relations of `goal`; domain None = built-in.
pub fn plan(
    catalog: &Catalog,
    initial: &Scene,
    goal: &Scene,
    domain: Option<&Domain>,
    options: Option<&PlanOptions<'_>>,
) -> Result<TaskPlan> {
    let d = domain.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: the option pointers point into locals alive for the call.
    planned(options, |o, out| unsafe { sys::srp_plan(catalog.as_ptr(), initial.as_ptr(), goal.as_ptr(), d, o, out) })
}

/// A segment's trajectory (srp_task_plan_segment_points): times (s), positions and velocities
/// `[num_points * dof]` row-major, in the robot's arm joint order.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub dof: usize,
    pub times: Vec<f64>,
    pub positions: Vec<f64>,
    pub velocities: Vec<f64>,
}

impl TaskPlan {
    pub fn action_count(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_task_plan_action_count(self.as_ptr(), n) })
    }

    /// srp_task_plan_action.
    pub fn action(&self, i: usize) -> Result<PlanAction> {
        let mut a = sys::srp_plan_action {
            struct_size: std::mem::size_of::<sys::srp_plan_action>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_task_plan_action(self.as_ptr(), index(i)?, &mut a) })?;
        Ok(PlanAction {
            name: string(a.name),
            text: string(a.text),
            num_args: a.num_args,
            relation: a.relation,
            object_id: a.object_id,
            object_index: a.object_index,
            target_is_table: a.target_is_table != 0,
            target_id: a.target_id,
            target_index: a.target_index,
            near_parent_id: a.near_parent_id,
            near_parent_index: a.near_parent_index,
            establishes_goal: a.establishes_goal != 0,
            establishes: string(a.establishes),
        })
    }

    pub fn actions(&self) -> Result<Vec<PlanAction>> {
        (0..self.action_count()?).map(|i| self.action(i)).collect()
    }

    /// srp_task_plan_action_arg: (PDDL object name, catalog id or -1).
    pub fn action_arg(&self, i: usize, arg: usize) -> Result<(String, i32)> {
        let mut name = ptr::null();
        let mut id = -1;
        check(unsafe { sys::srp_task_plan_action_arg(self.as_ptr(), index(i)?, index(arg)?, &mut name, &mut id) })?;
        Ok((string(name), id))
    }

    /// srp_task_plan_stats.
    pub fn stats(&self) -> Result<PlanStats> {
        let mut s = PlanStats { struct_size: std::mem::size_of::<PlanStats>() as u32, ..Default::default() };
        check(unsafe { sys::srp_task_plan_stats(self.as_ptr(), &mut s) })?;
        Ok(s)
    }

    /// srp_task_plan_problem_pddl.
    pub fn problem_pddl(&self) -> Result<String> {
        get_string(|b, c, n| unsafe { sys::srp_task_plan_problem_pddl(self.as_ptr(), b, c, n) })
    }

    /// srp_task_plan_write_pddl: domain.pddl and problem.pddl into `dir`.
    pub fn write_pddl(&self, dir: &Path) -> Result<()> {
        let p = path(dir)?;
        check(unsafe { sys::srp_task_plan_write_pddl(self.as_ptr(), p.as_ptr()) })
    }

    /// srp_task_plan_motion (ErrorKind::NotFound when the plan was made without a robot).
    pub fn motion(&self, action: usize) -> Result<ActionMotion> {
        let mut m = ActionMotion { struct_size: std::mem::size_of::<ActionMotion>() as u32, ..Default::default() };
        check(unsafe { sys::srp_task_plan_motion(self.as_ptr(), index(action)?, &mut m) })?;
        Ok(m)
    }

    /// srp_task_plan_segment: `action` in [0, count) or -1 (the return home).
    pub fn segment(&self, action: i32, segment: usize) -> Result<MotionSegment> {
        let mut m = MotionSegment { struct_size: std::mem::size_of::<MotionSegment>() as u32, ..Default::default() };
        check(unsafe { sys::srp_task_plan_segment(self.as_ptr(), action, index(segment)?, &mut m) })?;
        Ok(m)
    }

    /// srp_task_plan_segment_points: the segment's time-parameterised trajectory.
    pub fn segment_points(&self, action: i32, segment: usize) -> Result<Trajectory> {
        let s = self.segment(action, segment)?;
        let (n, dof) = (s.num_points.max(0) as usize, s.dof.max(0) as usize);
        let mut t =
            Trajectory { dof, times: vec![0.0; n], positions: vec![0.0; n * dof], velocities: vec![0.0; n * dof] };
        check(unsafe {
            sys::srp_task_plan_segment_points(
                self.as_ptr(),
                action,
                index(segment)?,
                t.times.as_mut_ptr(),
                t.positions.as_mut_ptr(),
                t.velocities.as_mut_ptr(),
                s.num_points,
            )
        })?;
        Ok(t)
    }

    /// srp_task_plan_replans: task-level replans the motion needed.
    pub fn replans(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_task_plan_replans(self.as_ptr(), n) })
    }
}
