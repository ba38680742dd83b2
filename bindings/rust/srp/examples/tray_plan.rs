//! Plans the bundled tray rearrangement: writes the built-in tableware, loads
//! data/tray_init.json and data/tray_goal.json, prints their scene graphs' relations and the task
//! plan, then plans again with data/robots/fetch_like.robot.json for the arm's motions.
//!
//!     cargo run --offline --example tray_plan [DATA_DIR] [WORK_DIR]
use std::path::PathBuf;

fn relations(catalog: &srp::Catalog, scene: &srp::Scene) -> srp::Result<Vec<String>> {
    let graph = srp::SceneGraph::build(catalog, scene, None)?;
    let nodes = graph.nodes()?;
    Ok(graph
        .edges()?
        .iter()
        .filter_map(|e| {
            let name = match e.relation {
                srp::sys::SRP_REL_ON => "on",
                srp::sys::SRP_REL_IN => "in",
                _ => return None,
            };
            Some(format!("{name}({},{})", nodes[e.from as usize].name, nodes[e.to as usize].name))
        })
        .collect())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let data = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("SRP_CRATE_DATA_DIR")));
    let work = args.next().map(PathBuf::from).unwrap_or_else(|| std::env::temp_dir().join("srp-tray-plan"));
    println!("libsrp {}", srp::version_string());
    let catalog = srp::Catalog::tableware(&work.join("tableware"))?;
    let initial = srp::Scene::load_json(&data.join("tray_init.json"))?;
    let goal = srp::Scene::load_json(&data.join("tray_goal.json"))?;
    println!("initial: {}", relations(&catalog, &initial)?.join(" "));
    println!("goal:    {}", relations(&catalog, &goal)?.join(" "));
    let plan = srp::plan(&catalog, &initial, &goal, None, None)?;
    for (i, a) in plan.actions()?.iter().enumerate() {
        println!("{:2}. {:40} -> {}", i + 1, a.text, a.establishes);
    }
    let s = plan.stats()?;
    println!("{} actions, {} states expanded in {:.4} s", plan.action_count()?, s.expanded, s.seconds);

    // The same with the Fetch-like robot: every action gets its grasp and joint trajectories.
    let robot = srp::Robot::load(&data.join("robots/fetch_like.robot.json"))?;
    let options = srp::PlanOptions { robot: Some(&robot), ..Default::default() };
    let plan = srp::plan(&catalog, &initial, &goal, None, Some(&options))?;
    let mut total = 0.0;
    for i in 0..plan.action_count()? {
        let m = plan.motion(i)?;
        total += m.duration_s;
        println!("{:2}. {:40} {} segments, {:.2} s", i + 1, plan.action(i)?.text, m.num_segments, m.duration_s);
    }
    println!("{} with motion: {:.2} s of arm motion, {} replans", robot.info()?.name, total, plan.replans()?);
    Ok(())
}
