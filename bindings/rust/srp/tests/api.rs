//! The safe wrappers against the real libsrp: tableware, render, scenes, estimate (small), graphs,
//! tray plans, errors, callbacks and thread-safety markers.
// Options are set field by field through Deref, which clippy mistakes for plain structs.
#![allow(clippy::field_reassign_with_default)]

use std::path::PathBuf;
use std::sync::Mutex;

use srp::sys;
use srp::ErrorKind;

/// libsrp's data folder, as srp's build script found it (SRP_DATA_DIR, the repository, pkg-config).
fn data() -> PathBuf {
    PathBuf::from(env!("SRP_CRATE_DATA_DIR"))
}

fn work(name: &str) -> PathBuf {
    let base = std::env::var_os("SRP_TEST_WORK").map(PathBuf::from).unwrap_or_else(std::env::temp_dir);
    base.join(format!("srp-rust-{}-{name}", std::process::id()))
}

fn catalog() -> &'static srp::Catalog {
    // Written once, kept for the whole run (std::sync::OnceLock needs Rust 1.70).
    static C: Mutex<Option<&'static srp::Catalog>> = Mutex::new(None);
    let mut c = C.lock().unwrap_or_else(|e| e.into_inner());
    *c.get_or_insert_with(|| Box::leak(Box::new(srp::Catalog::tableware(&work("tableware")).expect("tableware"))))
}

#[test]
fn version_and_status() {
    assert_eq!(srp::version(), sys::SRP_VERSION_NUMBER);
    assert_eq!(srp::version_string(), "0.1.0");
    assert!(srp::status_str(sys::SRP_E_IO).starts_with("SRP_E_IO"));
}

#[test]
fn catalog_queries_and_errors() {
    let c = catalog();
    assert_eq!(c.count().unwrap(), 7);
    let mug = c.object_info(c.find(4).unwrap()).unwrap();
    assert_eq!((mug.id, mug.name.as_str()), (4, "mug"));
    assert!(mug.num_grasps > 0);
    let g = c.grasp(c.find(4).unwrap(), 0).unwrap();
    assert!((g.q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-9);
    let e = c.find(4242).unwrap_err();
    assert_eq!(e.kind, ErrorKind::NotFound);
    assert_eq!(e.status, sys::SRP_E_NOT_FOUND);
    let e = c.object_info(99).unwrap_err();
    assert_eq!(e.kind, ErrorKind::InvalidArg);
    assert!(e.message.contains("index"), "{e}");
    let e = srp::Catalog::load(&work("missing.json"), None).unwrap_err();
    assert_eq!(e.kind, ErrorKind::NotFound);
    assert!(e.to_string().contains("srp_catalog_load"));
    let mut o = srp::CatalogOptions::default();
    assert_eq!(o.lod_triangles[..2], [1000, 300]);
    o.lod_triangles = [200, 0, 0, 0];
    let dir = work("lod");
    srp::tableware_write(&dir).unwrap();
    let c2 = srp::Catalog::load(&dir.join("catalog.json"), Some(&o)).unwrap();
    assert_eq!(c2.object_info(0).unwrap().num_lods, 1);
}

fn placements(scene: &srp::Scene) -> Vec<srp::Placement> {
    scene
        .objects()
        .unwrap()
        .iter()
        .map(|o| srp::Placement { object_id: o.object_id, camera_from_object: o.camera_from_object })
        .collect()
}

#[test]
fn render_demo_scene() {
    let scene = srp::Scene::load_json(&data().join("demo_scene.json")).unwrap();
    let k = scene.intrinsics().unwrap();
    let r = srp::render(catalog(), &k, &placements(&scene), None).unwrap();
    assert_eq!((r.width, r.height), (640, 480));
    let hit = r.labels.iter().filter(|&&l| l >= 0).count();
    assert!(hit > 1000);
    assert!(r.labels.iter().zip(&r.depth).all(|(&l, &d)| (l >= 0) == (d > 0.0)));
    let mut o = srp::RenderOptions::default();
    o.out_width = 160;
    o.out_height = 120;
    let mut depth = vec![0f32; 160 * 120];
    srp::render_into(
        catalog(),
        &k,
        &placements(&scene),
        Some(&o),
        srp::RenderTarget { depth: Some(&mut depth), ..Default::default() },
    )
    .unwrap();
    assert!(depth.iter().any(|&d| d > 0.0));
    let mut small = vec![0f32; 10];
    let e = srp::render_into(
        catalog(),
        &k,
        &placements(&scene),
        Some(&o),
        srp::RenderTarget { depth: Some(&mut small), ..Default::default() },
    )
    .unwrap_err();
    assert_eq!(e.kind, ErrorKind::BufferTooSmall);
    let bad = [srp::Placement { object_id: 4242, camera_from_object: srp::identity() }];
    assert_eq!(srp::render(catalog(), &k, &bad, None).unwrap_err().kind, ErrorKind::NotFound);
}

#[test]
fn scene_roundtrip_and_errors() {
    let s = srp::Scene::load_json(&data().join("tray_init.json")).unwrap();
    let objs = s.objects().unwrap();
    assert_eq!(objs.iter().map(|o| o.object_id).collect::<Vec<_>>(), [1, 2, 3, 4, 6]);
    let json = s.to_json().unwrap();
    assert!(json.contains("\"objects\""));
    let t = s.camera_from_table().unwrap();
    let s2 = srp::Scene::create(&objs, Some(&s.intrinsics().unwrap()), Some(&t)).unwrap();
    assert_eq!(s2.count().unwrap(), 5);
    let empty = srp::Scene::create(&[], None, None).unwrap();
    assert_eq!(empty.camera_from_table().unwrap_err().kind, ErrorKind::NotFound);
    assert_eq!(empty.estimate_info().unwrap_err().kind, ErrorKind::NotFound);
    let bad = srp::Scene::load_json(&data().join("nope.json")).unwrap_err();
    assert_eq!(bad.kind, ErrorKind::NotFound);
}

fn box_world() -> (srp::Intrinsics, srp::Pose, srp::Render, srp::Detection, srp::Pose) {
    let scene = srp::Scene::load_json(&data().join("demo_scene.json")).unwrap();
    let k = scene.intrinsics().unwrap();
    let b = scene.objects().unwrap().into_iter().find(|o| o.object_id == 7).unwrap();
    let r =
        srp::render(catalog(), &k, &[srp::Placement { object_id: 7, camera_from_object: b.camera_from_object }], None)
            .unwrap();
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for (i, &l) in r.labels.iter().enumerate() {
        if l == 0 {
            let (x, y) = (i % r.width, i / r.width);
            x0 = x0.min(x);
            y0 = y0.min(y);
            x1 = x1.max(x);
            y1 = y1.max(y);
        }
    }
    let det = srp::Detection {
        x: x0 as f64 - 3.0,
        y: y0 as f64 - 3.0,
        width: (x1 - x0 + 7) as f64,
        height: (y1 - y0 + 7) as f64,
        label: 7,
        score: 0.9,
        class_scores: vec![],
    };
    (k, scene.camera_from_table().unwrap(), r, det, b.camera_from_object)
}

#[test]
fn estimate_small() {
    let (k, t, r, det, truth) = box_world();
    let frame = srp::Frame::new(k, r.width, r.height, srp::Depth::F32(&r.depth)).unwrap().with_camera_from_table(t);
    frame.validate().unwrap();
    let mut o = srp::EstimateOptions::default();
    o.mode = sys::SRP_MODE_3DOF;
    o.particles = 60;
    o.iterations = 60;
    o.seed = 3;
    let mut calls = 0;
    let mut progress = |f: f64| {
        assert!((0.0..=1.0).contains(&f));
        calls += 1;
        false
    };
    let scene = srp::estimate(catalog(), &frame, std::slice::from_ref(&det), 1, Some(&o), Some(&mut progress)).unwrap();
    assert!(calls > 0);
    let got = scene.get(0).unwrap();
    assert_eq!(got.object_id, 7);
    let d: f64 = (0..3).map(|i| (got.camera_from_object.p[i] - truth.p[i]).powi(2)).sum::<f64>().sqrt();
    assert!(d < 0.03, "position error {d}");
    assert_eq!(scene.estimate_info().unwrap().num_hypotheses, 1);
    assert!(scene.hypothesis_log_likelihood(0).unwrap() <= 0.0);

    // Cancel, and a panic in the callback: caught at the boundary, resumed after the call.
    o.particles = 20;
    o.iterations = 20;
    let e = srp::estimate(catalog(), &frame, std::slice::from_ref(&det), 1, Some(&o), Some(&mut |_| true)).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Cancelled);
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        srp::estimate(
            catalog(),
            &frame,
            std::slice::from_ref(&det),
            1,
            Some(&o),
            Some(&mut |_| panic!("boom in progress")),
        )
    }));
    let payload = caught.unwrap_err();
    assert_eq!(payload.downcast_ref::<&str>().copied(), Some("boom in progress"));
    // Bad input.
    assert_eq!(srp::estimate(catalog(), &frame, &[], 1, Some(&o), None).unwrap_err().kind, ErrorKind::NoSolution);
    let e = srp::estimate(catalog(), &frame, &[det], 0, Some(&o), None).unwrap_err();
    assert!(e.kind == ErrorKind::InvalidArg && e.message.contains("num_objects"), "{e}");
    let short = [0u16; 4];
    assert_eq!(srp::Frame::new(k, 640, 480, srp::Depth::U16(&short, 0.001)).unwrap_err().kind, ErrorKind::InvalidArg);
}

#[test]
fn linemod_detect_into_estimate() {
    let (k, t, r, _det, truth) = box_world();
    let frame = srp::Frame::new(k, r.width, r.height, srp::Depth::F32(&r.depth)).unwrap().with_camera_from_table(t);
    let d = (0..3).map(|i| truth.p[i].powi(2)).sum::<f64>().sqrt();
    let mut o = srp::DetectorOptions::default();
    o.view_points = 12;
    o.in_plane_steps = 1;
    o.num_distances = 1;
    o.min_distance = d;
    o.max_distance = d;
    o.match_threshold = 60.0;
    o.threads = 1;
    let cache = work("linemod.yml.gz");
    let _ = std::fs::remove_file(&cache);
    let mut calls = 0;
    let mut progress = |_: f64| {
        calls += 1;
        false
    };
    let det = srp::Detector::create_linemod(catalog(), &k, Some(&o), Some(&cache), Some(&mut progress)).unwrap();
    assert!(calls > 0);
    let info = det.info().unwrap();
    assert!(info.num_templates > 0 && info.from_cache == 0);
    let found = srp::detect(&det, catalog(), &frame).unwrap().get().unwrap();
    for f in &found {
        assert!(f.width > 0.0 && !f.class_scores.is_empty());
    }
    let again = srp::Detector::create_linemod(catalog(), &k, Some(&o), Some(&cache), None).unwrap();
    assert_eq!(again.info().unwrap().from_cache, 1);
    assert_eq!(srp::detect(&again, catalog(), &frame).unwrap().get().unwrap(), found);
    if !found.is_empty() {
        let mut e = srp::EstimateOptions::default();
        e.mode = sys::SRP_MODE_3DOF;
        e.particles = 20;
        e.iterations = 10;
        assert_eq!(srp::estimate(catalog(), &frame, &found, 1, Some(&e), None).unwrap().count().unwrap(), 1);
    }
    // Errors: options out of range, a frame of another camera.
    o.view_points = 0;
    let e = srp::Detector::create_linemod(catalog(), &k, Some(&o), None, None).unwrap_err();
    assert!(e.kind == ErrorKind::InvalidArg && e.message.contains("view_points"), "{e}");
    let small = [0f32; 64 * 48];
    let k2 = srp::Intrinsics { width: 64, height: 48, ..k };
    let f2 = srp::Frame::new(k2, 64, 48, srp::Depth::F32(&small)).unwrap();
    let e = srp::detect(&det, catalog(), &f2).unwrap_err();
    assert!(e.kind == ErrorKind::InvalidArg && e.message.contains("intrinsics"), "{e}");
}

#[test]
fn graphs_and_plans() {
    let init = srp::Scene::load_json(&data().join("tray_init.json")).unwrap();
    let goal = srp::Scene::load_json(&data().join("tray_goal.json")).unwrap();
    let g = srp::SceneGraph::build(catalog(), &goal, None).unwrap();
    let nodes = g.nodes().unwrap();
    assert_eq!(nodes[0].kind, sys::SRP_NODE_TABLE);
    let rel = |child: &str, r: i32, parent: &str| {
        g.edges()
            .unwrap()
            .iter()
            .any(|e| e.relation == r && nodes[e.from as usize].name == child && nodes[e.to as usize].name == parent)
    };
    assert!(rel("plate", sys::SRP_REL_IN, "tray") && rel("bowl", sys::SRP_REL_ON, "plate"));
    assert!(g.to_json().unwrap().contains("\"edges\""));
    assert!(!g.to_dot().unwrap().is_empty());
    let mut go = srp::SceneGraphOptions::default();
    go.near_pairs = vec![(1, 6)];
    let gn = srp::SceneGraph::build(catalog(), &init, Some(&go)).unwrap();
    assert!(gn.nodes().unwrap().iter().any(|n| n.kind == sys::SRP_NODE_VIRTUAL));

    let p = srp::plan(catalog(), &init, &goal, None, None).unwrap();
    let actions = p.actions().unwrap();
    assert!(actions.len() >= 4 && actions.len() % 2 == 0);
    // Replay: picks and places alternate on the same object; the goal's supports end up true.
    for pair in actions.chunks(2) {
        assert_eq!(pair[0].relation, sys::SRP_REL_HOLDING);
        assert_eq!(pair[0].object_id, pair[1].object_id);
    }
    let placed = |obj: i32, r: i32, target: i32| {
        actions.iter().any(|a| a.object_id == obj && a.relation == r && a.target_id == target)
    };
    assert!(placed(2, sys::SRP_REL_IN, 1) && placed(3, sys::SRP_REL_ON, 2));
    assert_eq!(p.action_arg(0, 0).unwrap().1, actions[0].object_id);
    assert!(p.stats().unwrap().expanded > 0);
    assert!(p.problem_pddl().unwrap().contains("(:goal"));
    let dir = work("pddl");
    p.write_pddl(&dir).unwrap();
    assert!(dir.join("problem.pddl").exists());

    let mut po = srp::PlanOptions::default();
    po.planner = sys::SRP_PLANNER_BFS;
    po.graph = Some(srp::SceneGraphOptions::default());
    po.goal_near_pairs = vec![(2, 4)];
    let d = srp::Domain::builtin().unwrap();
    assert!(d.to_pddl().unwrap().contains("(define (domain"));
    let p2 = srp::plan(catalog(), &init, &goal, Some(&d), Some(&po)).unwrap();
    assert!(p2.actions().unwrap().iter().any(|a| a.near_parent_id == 2));
    po.planner = 9;
    let e = srp::plan(catalog(), &init, &goal, None, Some(&po)).unwrap_err();
    assert!(e.kind == ErrorKind::InvalidArg && e.message.contains("planner"), "{e}");
    assert_eq!(srp::plan(catalog(), &goal, &goal, None, None).unwrap().action_count().unwrap(), 0);
    let bad = work("bad.pddl");
    std::fs::write(&bad, "(define (domain x) (:action").unwrap();
    assert_eq!(srp::Domain::load(&bad).unwrap_err().kind, ErrorKind::Format);
}

#[test]
fn log_callback_and_panics() {
    srp::set_log_callback(Some(Box::new(|_, _| panic!("a logger that panics"))), sys::SRP_LOG_DEBUG).unwrap();
    srp::set_log_callback(None, sys::SRP_LOG_INFO).unwrap();
    assert_eq!(srp::set_log_callback(Some(Box::new(|_, _| {})), 99).unwrap_err().kind, ErrorKind::InvalidArg);
    srp::set_log_callback(None, sys::SRP_LOG_INFO).unwrap();
}

// Thread-safety markers: immutable handles are Send + Sync, a Scene is Send but not Sync.
fn send_sync<T: Send + Sync>() {}
fn send<T: Send>() {}
trait AmbiguousIfSync<A> {
    fn some_item() {}
}
impl<T: ?Sized> AmbiguousIfSync<()> for T {}
#[allow(dead_code)]
struct Invalid;
impl<T: ?Sized + Sync> AmbiguousIfSync<Invalid> for T {}

#[test]
fn thread_markers() {
    send_sync::<srp::Catalog>();
    send_sync::<srp::SceneGraph>();
    send_sync::<srp::Domain>();
    send_sync::<srp::TaskPlan>();
    send::<srp::Scene>();
    // Compiles only while Scene is not Sync (two impls would apply otherwise).
    <srp::Scene as AmbiguousIfSync<_>>::some_item();
    let c = catalog();
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| assert_eq!(c.count().unwrap(), 7));
        }
    });
    let scene = srp::Scene::load_json(&data().join("tray_init.json")).unwrap();
    std::thread::spawn(move || assert_eq!(scene.count().unwrap(), 5)).join().unwrap();
}
