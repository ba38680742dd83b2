//! srp_execute from Rust: a recording controller (open loop), the simulated robot, cancel, panics.
// Options are set field by field through Deref, which clippy mistakes for plain structs.
#![allow(clippy::field_reassign_with_default)]

use std::path::PathBuf;

use srp::{Controller, ErrorKind, ExecutionStep};

/// libsrp's data folder, as srp's build script found it (SRP_DATA_DIR, the repository, pkg-config).
fn data() -> PathBuf {
    PathBuf::from(env!("SRP_CRATE_DATA_DIR"))
}

struct World {
    catalog: srp::Catalog,
    robot: srp::Robot,
    init: srp::Scene,
    plan: srp::TaskPlan,
}

fn world(name: &str) -> World {
    let dir = std::env::temp_dir().join(format!("srp-rust-{}-{name}", std::process::id()));
    let catalog = srp::Catalog::tableware(&dir).unwrap();
    let robot = srp::Robot::load(&data().join("robots/fetch_like.robot.json")).unwrap();
    let init = srp::Scene::load_json(&data().join("tray_init.json")).unwrap();
    let goal = srp::Scene::load_json(&data().join("tray_goal.json")).unwrap();
    let mut o = srp::PlanOptions { robot: Some(&robot), ..Default::default() };
    o.motion_seed = 3;
    let plan = srp::plan(&catalog, &init, &goal, None, Some(&o)).unwrap();
    World { catalog, robot, init, plan }
}

#[derive(Default)]
struct Recorder {
    trajectories: usize,
    points: usize,
    grasps: usize,
    steps: Vec<ExecutionStep>,
    cancel: bool,
    panic_in_trajectory: bool,
}

impl Controller for Recorder {
    fn execute_trajectory(&mut self, dof: usize, times: &[f64], positions: &[f64], velocities: &[f64]) -> bool {
        assert!(!self.panic_in_trajectory, "arm driver crashed");
        assert_eq!((positions.len(), velocities.len()), (times.len() * dof, times.len() * dof));
        self.trajectories += 1;
        self.points += times.len();
        true
    }
    fn set_gripper(&mut self, _opening: f64, close: bool) -> bool {
        self.grasps += close as usize;
        true
    }
    fn report(&mut self, step: &ExecutionStep) -> bool {
        self.steps.push(step.clone());
        self.cancel
    }
}

#[test]
fn rust_controller_open_loop() {
    let w = world("exec-rust");
    let mut c = Recorder::default();
    let rep = srp::execute(&w.catalog, &w.robot, &w.plan, &mut c, None).unwrap();
    let s = rep.summary().unwrap();
    assert!(s.success && !s.cancelled && !s.final_observed, "{}", s.message);
    assert_eq!(s.num_steps, c.steps.len());
    assert_eq!(rep.steps().unwrap(), c.steps);
    assert!(c.trajectories > 0 && c.points > c.trajectories && c.grasps > 0);
    assert_eq!(rep.scene().unwrap().count().unwrap(), w.init.count().unwrap());

    let mut cancel = Recorder { cancel: true, ..Default::default() };
    let rep = srp::execute(&w.catalog, &w.robot, &w.plan, &mut cancel, None).unwrap();
    assert!(rep.summary().unwrap().cancelled);
    assert_eq!(cancel.steps.len(), 1);

    let mut broken = Recorder { panic_in_trajectory: true, ..Default::default() };
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        srp::execute(&w.catalog, &w.robot, &w.plan, &mut broken, None)
    }));
    assert!(caught.is_err(), "the controller's panic is resumed after srp_execute");

    let no_motion = srp::plan(&w.catalog, &w.init, &w.init, None, None).unwrap();
    let e = srp::execute(&w.catalog, &w.robot, &no_motion, &mut Recorder::default(), None).unwrap_err();
    assert_eq!(e.kind, ErrorKind::InvalidArg);
}

#[test]
fn simulated_robot() {
    let w = world("exec-sim");
    let mut so = srp::SimOptions::default();
    so.sensor_noise = 0;
    let mut sim = srp::SimRobot::create(&w.catalog, &w.robot, &w.init, Some(&so)).unwrap();
    assert!(sim.observes());
    let mut eo = srp::ExecuteOptions::default();
    eo.perceive = 0;
    let mut seen = 0;
    let rep = srp::execute(
        &w.catalog,
        &w.robot,
        &w.plan,
        &mut srp::Reporting(&mut sim, |_: &ExecutionStep| {
            seen += 1;
            false
        }),
        Some(&eo),
    )
    .unwrap();
    let s = rep.summary().unwrap();
    assert!(s.success, "{}", s.message);
    assert_eq!(seen, s.num_steps);
    let now = sim.scene().unwrap();
    assert_eq!(now.count().unwrap(), w.init.count().unwrap());
}
