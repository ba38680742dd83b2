#include "cli/help.hpp"

#include "cli/data_dir.hpp"
#include "eval/evaluate.hpp"
#include "model/geometric_symmetry.hpp"
#include "scene/rearrange.hpp"

#include <cstdio>

#include <algorithm>
#include <cstring>
#include <set>

namespace srp::cli {

namespace {

std::string mm(double metres) { return num(metres * 1000) + " mm"; }

const char* kExitStatus = "exit status: 0 success, 1 error (bad input file, failed computation), 2 usage error "
                          "(unknown command or option, missing or malformed argument)\n";

using Options = std::vector<OptionDoc>;

Options joined(Options a, const Options& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A command's own options, then the detector's and DIGEST's (srp estimate, srp bench).
Options with_estimator_options(const Options& own, const std::string& mode_default) {
  return joined(joined(own, detector_option_docs()), estimate_option_docs(mode_default));
}

CommandDoc demo_doc() {
  return {"demo", "[options]",
          "write the tableware catalog, render the bundled scene, write depth/label/overlay PNGs",
          {},
          {{"out", "DIR", "srp-demo", "output folder (catalog/, depth.png, labels.png, overlay.png)"},
           {"scene", "SCENE.json", "demo_scene.json of the data folder", "the scene to render"},
           {"backend", "cpu|osmesa", "cpu", "renderer"}},
          "data folder: " + data_dir() + " (share/srp/data beside the installed tool)\n"};
}

CommandDoc tableware_doc() {
  return {"tableware", "DIR", "write the built-in tableware set (PLY meshes + catalog.json)",
          {{"DIR", "output folder"}}, {}, ""};
}

CommandDoc catalog_doc() {
  return {"catalog", "PATH", "list a catalog's objects (ids, sizes, symmetries, grasps, levels of detail)",
          {{"PATH", "a catalog JSON file or a BOP models folder"}}, {}, ""};
}

CommandDoc render_doc() {
  return {"render", "SCENE.json [options]",
          "render a scene file to depth.png (16-bit, millimetres), labels.png and overlay.png",
          {{"SCENE.json", "a scene file (srp estimate --out, data/*.json)"}},
          {{"catalog", "PATH", "the scene file's \"catalog\"", "catalog JSON file or BOP models folder"},
           {"out", "DIR", ". (current folder)", "output folder"},
           {"backend", "cpu|osmesa", "cpu", "renderer"},
           {"lod", "K", "0 (full meshes)", "mesh level of detail"},
           {"color", "RGB.png", "none (the depth)", "colour image under the overlay"}},
          ""};
}

CommandDoc gen_doc() {
  return {"gen", "SET OUT_DIR [options]",
          "write a synthetic BOP benchmark set (physically settled scenes, Kinect-like depth noise), or tray tasks",
          {{"SET", "household-3dof, clutter-6dof or tray; or tasks: generated tray tasks (goal.json + start.json each, tasks.json)"},
           {"OUT_DIR", "the BOP dataset folder (or the tasks folder) to write"}},
          {{"seed", "S", "1", "random seed (non-negative integer)"},
           {"count", "N", "100", "tasks only: number of tasks"},
           {"robot", "CONFIG.json", "robots/fetch_like.robot.json of the data folder", "tasks only: robot configuration"},
           {"catalog", "PATH|tableware", "tableware", "the objects"},
           {"scenes", "N", "the set's own count", "number of scenes"},
           {"images", "K", "1", "images per scene"},
           {"det-jitter", "F", "0 (exact boxes)", "detection box edge noise, sigma as a fraction of the box size"},
           {"det-confusion", "P", "0", "probability (0..1) that a detection carries a wrong object id"},
           {"det-false-positives", "K", "0", "extra false detection boxes per image"}},
          ""};
}

CommandDoc estimate_doc() {
  Options own = {
      {"catalog", "PATH|tableware", "required", "catalog JSON file, BOP models folder or the built-in tableware"},
      {"depth", "D.png", "required", "16-bit depth PNG (depth_scale of the camera file: millimetres per unit)"},
      {"camera", "CAMERA.json", "required",
       "BOP camera file: fx, fy, cx, cy (pixels), width, height, depth_scale (mm per unit, 1 when absent)"},
      {"count", "N", "required", "number of objects in the scene (1..64)"},
      {"detections", "DET.json", "none; this or --detector is required", "detection boxes with per-label scores"},
      {"rgb", "R.png", "none (depth alone)", "colour image: overlay background, LINEMOD colour gradients"},
      {"out", "SCENE.json", "none", "write the estimated scene"},
      {"overlay", "OUT.png", "none", "write the estimate's silhouettes over the colour image (or the depth)"},
      {"detections-out", "DET.json", "none", "write the detections used (e.g. LINEMOD's)"},
      {"proposals-out", "DIR", "none", "with --detector segment: write proposals.json (kept and dropped, with reasons) "
       "and proposals.png"}};
  return {"estimate", "--catalog PATH --depth D.png --camera CAMERA.json --count N (--detections DET.json | "
          "--detector linemod|segment) [options]",
          "DIGEST on one RGB-D frame: the objects' poses printed, optionally a scene file and an overlay",
          {},
          with_estimator_options(own, "6dof"),
          "poses are printed in metres with quaternions (w, x, y, z) in the camera frame\n"};
}

CommandDoc bench_doc() {
  Options own = {
      {"out", "RESULTS.csv", "srp_results.csv (with --method: the folder, default .)", "the BOP results CSV"},
      {"method", "NAME", "none", "BOP file naming: the CSV is NAME_DATASET-test.csv (NAME without '_')"},
      {"detections", "FILE", "detections_gt.json (each scene folder; else the GT visible boxes)",
       "detections file name in each scene folder"},
      {"extra-detections", "E", "0", "with --detector: boxes beyond the image's instance count given to DIGEST"},
      {"scenes", "N", "all", "estimate the first N scenes (by id)"},
      {"images", "K", "all", "and the first K images of each (by id)"},
      {"score", "annotated|geometric", "off", "score the CSV at the end (srp eval with these symmetries) and print "
       "the recall within 2 cm / 20 deg"}};
  return {"bench", "DATASET [options]",
          "DIGEST over a BOP dataset: a BOP results CSV and its test_targets_bop19.json",
          {{"DATASET", "a BOP dataset folder (models/, test/SCENE/{depth,rgb}/, scene_gt*.json)"}},
          with_estimator_options(own, "3dof when dataset_info.json says \"pose_mode\": \"upright\", else 6dof"),
          "progress on a terminal: \"image i of N\", the elapsed time and an ETA, the current image's search beneath;\n"
          "beside the CSV: test_targets_bop19.json (BOP's targets: the images estimated, instances per object)\n"};
}

CommandDoc eval_doc() {
  return {"eval", "DATASET RESULTS.csv [options]",
          "score a BOP results CSV: the (dt, dtheta) grid, BOP AR (VSD, MSSD, MSPD) and run time",
          {{"DATASET", "the BOP dataset the results are for"}, {"RESULTS.csv", "a BOP results CSV (srp bench)"}},
          {{"json", "", "off", "print the report as JSON (with every instance)"},
           {"targets", "FILE", "DATASET/test_targets_bop19.json when present, else every visible instance",
            "BOP targets file: the images and the instances per object to score"},
           {"scenes", "N", "all", "score the first N scenes (by id)"},
           {"images", "K", "all", "and the first K images of each (by id)"},
           {"symmetries", "FILE|geometric", "models_info.json's", "symmetries from FILE (models_info format) or found in the meshes"},
           {"symmetry-tolerance", "MM", mm(eval::EvalOptions().symmetry_tolerance), "with --symmetries geometric: largest surface deviation"}},
          ""};
}

CommandDoc symmetries_doc() {
  return {"symmetries", "PATH [options]", "the geometric symmetries of a catalog's meshes (for eval --symmetries)",
          {{"PATH", "a catalog JSON file or a BOP models folder"}},
          {{"tolerance", "MM", mm(SymmetrySearchOptions().tolerance), "largest surface deviation of an accepted symmetry"},
           {"out", "FILE", "none", "write the symmetries in models_info format"},
           {"tests", "", "off", "print every symmetry tested with its deviation"}},
          ""};
}

Options near_docs() {
  return {{"no-near", "", "off", "leave out the near relations"},
          {"near-factor", "F", num(scene::SceneGraphOptions().near.distance_factor),
           "near: centres (on the table plane) closer than F times the sum of the objects' radii"}};
}

CommandDoc graph_doc() {
  return {"graph", "SCENE.json [options]", "the scene graph: relations printed, JSON, DOT, SVG (Graphviz)",
          {{"SCENE.json", "a scene file"}},
          joined({{"catalog", "PATH|tableware", "the scene file's \"catalog\", else tableware", "the objects"},
                  {"dot", "OUT.dot", "none", "write Graphviz DOT (and its SVG beside it when dot is on PATH)"},
                  {"json", "OUT.json", "none", "write the graph as JSON"},
                  {"svg", "OUT.svg", "none", "write SVG (needs Graphviz's dot on PATH)"}},
                 near_docs()),
          ""};
}

CommandDoc plan_doc() {
  const task::SearchOptions search = scene::RearrangeOptions().search;
  return {"plan", "--init A.json --goal B.json | --init A.json --goal-relations G.json | --domain D.pddl --problem P.pddl [options]",
          "the pick/place plan that makes B's relations (or the declared ones, or a PDDL problem's goal) true",
          {},
          joined({{"init", "A.json", "required with --goal or --goal-relations", "the initial scene"},
                  {"goal", "B.json", "one of --goal, --goal-relations, --problem", "the goal scene"},
                  {"goal-relations", "G.json|G.pddl", "none",
                   "declared goal: JSON [{\"on\": [\"mug\", \"plate\"]}, {\"in\": [\"cup\", \"tray\"]}, {\"near\": "
                   "[\"can\", \"plate\"]}, {\"on_table\": \"bowl\"}] or PDDL (:goal (and (on mug plate) ...)); names or ids"},
                  {"problem", "P.pddl", "none", "a PDDL problem for --domain (or the built-in domain); no scenes"},
                  {"catalog", "PATH|tableware", "the initial scene's \"catalog\", else tableware", "the objects"},
                  {"pddl", "DIR", "none", "write domain.pddl and problem.pddl"},
                  {"planner", "bfs|astar|gbfs|lazy", "astar", "search (lazy: greedy with preferred operators, for 20+ objects)"},
                  {"domain", "D.pddl", "the built-in domain", "PDDL domain file"},
                  {"max-nodes", "N", num(double(search.max_nodes)), "distinct states stored at most (0: no limit)"},
                  {"max-state-bytes", "BYTES", num(double(search.max_state_bytes)), "bytes of search states at most (0: no limit)"},
                  {"time-limit", "S", num(search.time_limit_s) + " s", "time limit of the whole call in seconds (<= 0: none)"},
                  {"near", "PARENT_ID:CHILD_ID,...", "none", "declared goal near pairs (object ids)"}},
                 near_docs()),
          ""};
}

CommandDoc tray_demo_doc() {
  return {"tray-demo", "[options]",
          "the end-to-end demo: tray goals perceived, planned and executed on the simulated robot",
          {},
          {{"out", "DIR", "srp-tray-demo", "output folder (task-N.png strips, report.json)"},
           {"tasks", "N", "all 10 (5 goals x 2 starts)", "run the first N tasks"},
           {"robot", "CONFIG.json", "robots/fetch_like.robot.json of the data folder", "robot configuration"},
           {"seed", "S", "1", "random seed"}},
          "data folder: " + data_dir() + " (share/srp/data beside the installed tool)\n"};
}

CommandDoc run_doc() {
  return {"run", "--goal GOAL.json --start START.json [options]",
          "one custom tray task: set up in the simulator, perceived, planned, executed, judged in the true final scene",
          {},
          {{"goal", "GOAL.json", "required", "the goal scene (scene JSON with camera_from_table)"},
           {"start", "START.json", "required", "the start scene, the same objects (scene JSON with camera_from_table)"},
           {"out", "DIR", "srp-run", "output folder (task.png strip, report.json)"},
           {"true-poses", "", "off (DIGEST perceives)", "plan and re-observe from the simulator's true scenes"},
           {"replans", "N", "3", "replans during execution"},
           {"catalog", "PATH|tableware", "tableware", "the objects"},
           {"robot", "CONFIG.json", "robots/fetch_like.robot.json of the data folder", "robot configuration"}},
          "exit status 0 when the goal is reached in the simulator's true final scene, 1 otherwise\n"};
}

CommandDoc version_doc() { return {"version", "", "print the version (also: srp --version)", {}, {}, ""}; }

std::string option_head(const OptionDoc& o) { return "--" + o.name + (o.value.empty() ? "" : " " + o.value); }

}  // namespace

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

const std::vector<CommandDoc>& command_docs() {
  static const std::vector<CommandDoc> docs = {demo_doc(),     tableware_doc(),  catalog_doc(), render_doc(),
                                               gen_doc(),      estimate_doc(),   bench_doc(),   eval_doc(),
                                               symmetries_doc(), graph_doc(),    plan_doc(),    tray_demo_doc(),
                                               run_doc(),      version_doc()};
  return docs;
}

const CommandDoc* find_command_doc(const std::string& name) {
  for (const CommandDoc& d : command_docs())
    if (d.name == name) return &d;
  return nullptr;
}

std::string format_command_help(const CommandDoc& doc) {
  std::string out = "usage: srp " + doc.name + (doc.synopsis.empty() ? "" : " " + doc.synopsis) + "\n\n" +
                    doc.summary + "\n";
  size_t width = 0;
  for (const auto& a : doc.arguments) width = std::max(width, a.first.size());
  for (const OptionDoc& o : doc.options) width = std::max(width, option_head(o).size());
  width = std::min<size_t>(width, 34);
  auto row = [&](const std::string& head, const std::string& text) {
    std::string line = "  " + head;
    line += head.size() <= width ? std::string(width - head.size() + 2, ' ') : "\n" + std::string(width + 4, ' ');
    return line + text + "\n";
  };
  if (!doc.arguments.empty()) {
    out += "\narguments:\n";
    for (const auto& a : doc.arguments) out += row(a.first, a.second);
  }
  if (!doc.options.empty()) {
    out += "\noptions:\n";
    for (const OptionDoc& o : doc.options)
      out += row(option_head(o), o.text + (o.fallback == "required" ? " (required)" : " (default: " + o.fallback + ")"));
  }
  out += row("--help, -h", "this help");
  if (!doc.notes.empty()) out += "\n" + doc.notes;
  return out + "\n" + kExitStatus;
}

std::string format_usage() {
  std::string out = "usage: srp <command> [options]     srp <command> --help     srp --version\n\ncommands:\n";
  for (const CommandDoc& d : command_docs()) {
    std::string head = "  " + d.name;
    head.resize(std::max<size_t>(head.size() + 2, 14), ' ');
    out += head + d.summary + "\n";
  }
  out += "\n`srp COMMAND --help` lists the command's options with their defaults and units.\n";
  return out + kExitStatus;
}

Args parse_args(int argc, char** argv, const std::string& command) {
  const CommandDoc* doc = find_command_doc(command);
  if (!doc) usage_fail("unknown command '" + command + "'");
  std::set<std::string> known, flags;
  for (const OptionDoc& o : doc->options) {
    known.insert(o.name);
    if (o.value.empty()) flags.insert(o.name);
  }
  Args args(argc, argv, 2, flags, known);
  args.allow_only(known);  // a command without options: known is empty
  return args;
}

}  // namespace srp::cli
