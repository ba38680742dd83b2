//! Robots and plans with motion against the real libsrp.
use std::path::PathBuf;

use srp::sys;
use srp::ErrorKind;

/// libsrp's data folder, as srp's build script found it (SRP_DATA_DIR, the repository, pkg-config).
fn data() -> PathBuf {
    PathBuf::from(env!("SRP_CRATE_DATA_DIR"))
}

fn robot() -> srp::Robot {
    srp::Robot::load(&data().join("robots/fetch_like.robot.json")).expect("robot")
}

#[test]
fn robot_model() {
    let r = robot();
    let info = r.info().unwrap();
    assert_eq!(info.name, "fetch_like");
    assert!(info.dof > 0 && info.has_camera);
    let joints: Vec<srp::JointInfo> = (0..info.dof).map(|i| r.joint(i).unwrap()).collect();
    assert!(joints.iter().all(|j| j.lower <= j.home && j.home <= j.upper));
    let home: Vec<f64> = joints.iter().map(|j| j.home).collect();
    let tcp = r.fk(&home).unwrap();
    let q = r.ik(&tcp, Some(&home)).unwrap();
    assert_eq!(q.len(), info.dof);
    let back = r.fk(&q).unwrap();
    assert!((0..3).all(|i| (back.p[i] - tcp.p[i]).abs() < 2e-3));
    assert_eq!(r.ik(&tcp, None).unwrap().len(), info.dof);
    assert_eq!(r.camera_pose(None).unwrap().p, r.camera_pose(Some(&home)).unwrap().p);
    // Errors.
    let e = r.fk(&[0.0, 0.0]).unwrap_err();
    assert!(e.kind == ErrorKind::InvalidArg && e.message.contains("num_joints"), "{e}");
    assert_eq!(r.joint(99).unwrap_err().kind, ErrorKind::InvalidArg);
    let far = srp::Pose { p: [50.0, 0.0, 0.0], q: [1.0, 0.0, 0.0, 0.0] };
    assert_eq!(r.ik(&far, None).unwrap_err().kind, ErrorKind::NoSolution);
    assert!(srp::Robot::load(&data().join("none.robot.json")).is_err());
    // Shared between threads.
    std::thread::scope(|s| {
        s.spawn(|| assert_eq!(r.info().unwrap().dof, info.dof));
    });
}

#[test]
fn plan_with_motion() {
    let r = robot();
    let dof = r.info().unwrap().dof;
    let dir = std::env::temp_dir().join(format!("srp-rust-{}-robot-tableware", std::process::id()));
    let catalog = srp::Catalog::tableware(&dir).unwrap();
    let init = srp::Scene::load_json(&data().join("tray_init.json")).unwrap();
    let goal = srp::Scene::load_json(&data().join("tray_goal.json")).unwrap();
    let mut o = srp::PlanOptions { robot: Some(&r), ..Default::default() };
    o.motion_time_limit_s = 2.0;
    o.motion_seed = 5;
    let p = srp::plan(&catalog, &init, &goal, None, Some(&o)).unwrap();
    let n = p.action_count().unwrap();
    assert!(n > 0);
    let _ = p.replans().unwrap();
    for i in 0..n {
        let m = p.motion(i).unwrap();
        assert_eq!(m.pick == 1, p.action(i).unwrap().relation == sys::SRP_REL_HOLDING);
        for k in 0..m.num_segments as usize {
            let s = p.segment(i as i32, k).unwrap();
            let t = p.segment_points(i as i32, k).unwrap();
            assert_eq!(
                (t.dof, t.times.len(), t.positions.len()),
                (dof, s.num_points as usize, s.num_points as usize * dof)
            );
            assert!((t.times.last().unwrap() - s.duration_s).abs() < 1e-9);
            assert!(t.velocities[..dof].iter().all(|v| v.abs() < 1e-9)); // from rest
        }
    }
    assert_eq!(p.segment(-1, 0).unwrap().kind, sys::SRP_SEGMENT_HOME);
    assert_eq!(p.motion(n).unwrap_err().kind, ErrorKind::InvalidArg);
    let task_only = srp::plan(&catalog, &init, &goal, None, None).unwrap();
    assert_eq!(task_only.motion(0).unwrap_err().kind, ErrorKind::NotFound);
}
