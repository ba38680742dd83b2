//! Robots: srp_robot_* (URDF + config, arm joints, forward/inverse kinematics, head camera).
use std::path::Path;
use std::ptr;

use crate::error::{check, Error, Result};
use crate::sys;
use crate::util::{handle, index, path, string};
use crate::Pose;

handle!(
    /// An immutable robot model: Send + Sync. Configurations are `dof` values (radians, metres for
    /// prismatic joints) in chain order.
    Robot, sys::srp_robot, sys::srp_robot_destroy
);
// SAFETY: immutable; documented as usable from many threads at once.
unsafe impl Send for Robot {}
unsafe impl Sync for Robot {}

/// srp_robot_info (name copied).
#[derive(Debug, Clone)]
pub struct RobotInfo {
    pub name: String,
    pub dof: usize,
    pub min_opening: f64,
    pub max_opening: f64,
    pub table_from_base: Pose,
    pub has_camera: bool,
}

/// srp_joint_info (name copied).
#[derive(Debug, Clone, PartialEq)]
pub struct JointInfo {
    pub name: String,
    pub kind: sys::srp_joint_type,
    pub lower: f64,
    pub upper: f64,
    pub max_velocity: f64,
    pub max_acceleration: f64,
    pub home: f64,
}

fn count_of(q: &[f64]) -> Result<i32> {
    i32::try_from(q.len()).map_err(|_| Error::invalid("too many joint values"))
}

impl Robot {
    /// srp_robot_load: a robot config JSON (and the URDF it names).
    pub fn load(config: &Path) -> Result<Robot> {
        let p = path(config)?;
        let mut out = ptr::null_mut();
        check(unsafe { sys::srp_robot_load(p.as_ptr(), &mut out) })?;
        Robot::from_out(out)
    }

    /// srp_robot_get_info.
    pub fn info(&self) -> Result<RobotInfo> {
        let mut i = sys::srp_robot_info {
            struct_size: std::mem::size_of::<sys::srp_robot_info>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_robot_get_info(self.as_ptr(), &mut i) })?;
        Ok(RobotInfo {
            name: string(i.name),
            dof: i.dof.max(0) as usize,
            min_opening: i.min_opening,
            max_opening: i.max_opening,
            table_from_base: i.table_from_base,
            has_camera: i.has_camera != 0,
        })
    }

    /// srp_robot_joint: arm joint `i` in [0, dof).
    pub fn joint(&self, i: usize) -> Result<JointInfo> {
        let mut j = sys::srp_joint_info {
            struct_size: std::mem::size_of::<sys::srp_joint_info>() as u32,
            ..Default::default()
        };
        check(unsafe { sys::srp_robot_joint(self.as_ptr(), index(i)?, &mut j) })?;
        Ok(JointInfo {
            name: string(j.name),
            kind: j.r#type,
            lower: j.lower,
            upper: j.upper,
            max_velocity: j.max_velocity,
            max_acceleration: j.max_acceleration,
            home: j.home,
        })
    }

    /// srp_robot_fk: base_from_tcp at configuration `q`.
    pub fn fk(&self, q: &[f64]) -> Result<Pose> {
        let mut p = Pose::default();
        check(unsafe { sys::srp_robot_fk(self.as_ptr(), q.as_ptr(), count_of(q)?, &mut p) })?;
        Ok(p)
    }

    /// srp_robot_ik: a configuration reaching base_from_tcp, searched from `seed` (None: home).
    /// ErrorKind::NoSolution when the pose is out of reach.
    pub fn ik(&self, base_from_tcp: &Pose, seed: Option<&[f64]>) -> Result<Vec<f64>> {
        let n = match seed {
            Some(s) => s.len(),
            None => self.info()?.dof,
        };
        let mut q = vec![0.0; n];
        let s = seed.map_or(ptr::null(), |s| s.as_ptr());
        check(unsafe { sys::srp_robot_ik(self.as_ptr(), base_from_tcp, s, count_of(&q)?, q.as_mut_ptr()) })?;
        Ok(q)
    }

    /// srp_robot_camera_pose: base_from_camera with the arm at `q` (None: home).
    pub fn camera_pose(&self, q: Option<&[f64]>) -> Result<Pose> {
        let mut p = Pose::default();
        let (qp, n) = match q {
            Some(q) => (q.as_ptr(), count_of(q)?),
            None => (ptr::null(), 0),
        };
        check(unsafe { sys::srp_robot_camera_pose(self.as_ptr(), qp, n, &mut p) })?;
        Ok(p)
    }
}
