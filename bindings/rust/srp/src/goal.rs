//! Declared goals (srp_goal_*, srp_plan_goal) and PDDL problems (srp_problem_*, srp_plan_pddl).
use std::ffi::CString;
use std::path::Path;
use std::ptr;

use crate::catalog::Catalog;
use crate::error::{check, Error, Result};
use crate::plan::{planned, Domain, PlanOptions, TaskPlan};
use crate::scene::Scene;
use crate::sys;
use crate::util::{count, handle, index, path};

/// One declared relation (srp_goal_relation): kind SRP_GOAL_*, catalog ids.
pub type GoalRelation = sys::srp_goal_relation;

fn text_arg(text: &str, what: &str) -> Result<CString> {
    CString::new(text).map_err(|_| Error::invalid(format!("{what}: text contains a NUL byte")))
}

handle!(
    /// Declared goal relations, immutable: Send + Sync.
    Goal, sys::srp_goal, sys::srp_goal_destroy
);
// SAFETY: immutable after creation; documented as usable from many threads.
unsafe impl Send for Goal {}
unsafe impl Sync for Goal {}

impl Goal {
    /// srp_goal_create.
    pub fn create(relations: &[GoalRelation]) -> Result<Goal> {
        let n = i32::try_from(relations.len()).map_err(|_| Error::invalid("too many relations"))?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_goal_create(relations.as_ptr(), n, &mut out) })?;
        Goal::from_out(out)
    }

    /// srp_goal_parse: JSON ([{"on": ["mug", "plate"]}, ...]) or PDDL ((:goal (and ...))).
    pub fn parse(catalog: &Catalog, text: &str) -> Result<Goal> {
        let t = text_arg(text, "Goal::parse")?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_goal_parse(catalog.as_ptr(), t.as_ptr(), &mut out) })?;
        Goal::from_out(out)
    }

    /// srp_goal_relation_count.
    pub fn len(&self) -> Result<usize> {
        count(|n| unsafe { sys::srp_goal_relation_count(self.as_ptr(), n) })
    }

    /// srp_goal_relation_at.
    pub fn relation(&self, i: usize) -> Result<GoalRelation> {
        let mut r = GoalRelation::default();
        check(unsafe { sys::srp_goal_relation_at(self.as_ptr(), index(i)?, &mut r) })?;
        Ok(r)
    }
}

handle!(
    /// A PDDL problem read against a domain, immutable: Send + Sync.
    Problem, sys::srp_problem, sys::srp_problem_destroy
);
// SAFETY: immutable after load; documented as usable from many threads.
unsafe impl Send for Problem {}
unsafe impl Sync for Problem {}

impl Problem {
    /// srp_problem_load.
    pub fn load(domain: &Domain, file: &Path) -> Result<Problem> {
        let p = path(file)?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_problem_load(domain.as_ptr(), p.as_ptr(), &mut out) })?;
        Problem::from_out(out)
    }

    /// srp_problem_parse.
    pub fn parse(domain: &Domain, text: &str) -> Result<Problem> {
        let t = text_arg(text, "Problem::parse")?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_problem_parse(domain.as_ptr(), t.as_ptr(), &mut out) })?;
        Problem::from_out(out)
    }
}

/// srp_plan_goal: from `initial` until `goal` holds; domain None = built-in.
pub fn plan_goal(
    catalog: &Catalog,
    initial: &Scene,
    goal: &Goal,
    domain: Option<&Domain>,
    options: Option<&PlanOptions<'_>>,
) -> Result<TaskPlan> {
    let d = domain.map_or(ptr::null(), |d| d.as_ptr() as *const _);
    // SAFETY: the option pointers point into locals alive for the call.
    planned(options, |o, out| unsafe { sys::srp_plan_goal(catalog.as_ptr(), initial.as_ptr(), goal.as_ptr(), d, o, out) })
}

/// srp_plan_pddl: a PDDL problem in the domain it was read against.
pub fn plan_pddl(domain: &Domain, problem: &Problem, options: Option<&PlanOptions<'_>>) -> Result<TaskPlan> {
    // SAFETY: the option pointers point into locals alive for the call.
    planned(options, |o, out| unsafe { sys::srp_plan_pddl(domain.as_ptr(), problem.as_ptr(), o, out) })
}
