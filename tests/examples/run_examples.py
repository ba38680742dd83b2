#!/usr/bin/env python3
"""Runs the C examples (examples/*.c) and the srp tool's perception commands the way a user would
and checks what they print and write; ctest calls it once per case (tests/examples/CMakeLists.txt).

  run_examples.py plan      BIN_DIR DATA_DIR SCRATCH [--valgrind VALGRIND]
  run_examples.py tray      BIN_DIR DATA_DIR SCRATCH
  run_examples.py estimate  BIN_DIR DATA_DIR SCRATCH [--valgrind VALGRIND] [--quick]
  run_examples.py cli       BIN_DIR DATA_DIR SCRATCH

plan: the tray scenes' plan, every action printed, and a clear error for a missing file.
tray: the simulated tray-setting loop reaches its goal through the example's C controller.
estimate: a synthetic household frame written by `srp gen` (BIN_DIR/srp), its detections as the
example's text file; every estimated object lies within 3 cm of its ground truth (--quick: fewer
particles, for valgrind, and only the count and the saved scene are checked).
cli: `srp estimate` on the same kind of frame (poses within 3 cm, the scene JSON and the overlay
written, a missing flag named), then `srp bench` over a 2-image set and `srp eval` of its CSV.
--valgrind runs the example under valgrind: a definite leak or an invalid access fails.
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys


def run(cmd, valgrind=None, expect_rc=0, echo=True):
    if valgrind:
        cmd = [valgrind, "--quiet", "--error-exitcode=99", "--leak-check=full", "--show-leak-kinds=definite",
               "--errors-for-leak-kinds=definite", "--track-origins=no"] + cmd
    print("$ " + " ".join(cmd), flush=True)
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if echo:
        sys.stdout.write(p.stdout)
    sys.stdout.write(p.stderr)
    if p.returncode != expect_rc:
        sys.exit(f"FAIL: exit status {p.returncode}, expected {expect_rc}")
    return p.stdout, p.stderr


def check(cond, what):
    if not cond:
        sys.exit("FAIL: " + what)


def plan(bin_dir, data, scratch, valgrind):
    exe = os.path.join(bin_dir, "plan_between_scenes")
    init, goal = os.path.join(data, "tray_init.json"), os.path.join(data, "tray_goal.json")
    out, _ = run([exe, "tableware:" + os.path.join(scratch, "tableware"), init, goal], valgrind)
    lines = out.splitlines()
    m = re.match(r"(\d+) actions$", lines[0])
    check(m and int(m.group(1)) >= 2, "first line gives the number of actions")
    n = int(m.group(1))
    steps = [l for l in lines[1:] if re.match(r"\s*\d+\. \(", l)]
    check(len(steps) == n, f"{n} numbered actions")
    check(all(re.search(r"\d+\. \((pick|place)[-a-z]* ", s) for s in steps), "pick/place actions")
    check(any("(on " in s or "(in " in s for s in steps), "goal relations named")
    check(lines[-1].startswith("search: "), "search statistics")
    _, err = run([exe, "tableware:" + os.path.join(scratch, "tableware"), init, os.path.join(scratch, "missing.json")],
                 valgrind, expect_rc=1)
    check("missing.json" in err and "NOT_FOUND" in err.upper().replace(" ", "_"), "the missing file is named")


def tray(bin_dir, data, scratch):
    out, _ = run([os.path.join(bin_dir, "tray_setting_loop"), data, scratch])
    check("goal reached after" in out, "goal reached")
    check(len(re.findall(r"^  arm: ", out, re.M)) >= 4, "trajectories went through the C driver")
    check("seen: " in out, "re-perception reported what it saw")


def household_frame(bin_dir, scratch, images=1):
    """A `srp gen household-3dof` set of one scene; returns (set dir, scene dir, camera, detections,
    truth) of image 0, in the dataset's own JSON (millimetres)."""
    gen = os.path.join(scratch, "household")
    shutil.rmtree(gen, ignore_errors=True)
    run([os.path.join(bin_dir, "srp"), "gen", "household-3dof", gen, "--scenes", "1", "--images", str(images),
         "--seed", "5"])
    scene = os.path.join(gen, "test", "000000")
    cam = json.load(open(os.path.join(scene, "scene_camera.json")))["0"]
    dets = json.load(open(os.path.join(scene, "detections_gt.json")))["0"]
    truth = json.load(open(os.path.join(scene, "scene_gt.json")))["0"]
    return gen, scene, cam, dets, truth


def check_translations(estimates, truth):
    """estimates: (object id, [x, y, z] metres); every one within 3 cm of a same-id GT instance."""
    check(len(estimates) == len(truth), f"{len(truth)} objects estimated")
    worst = 0.0
    for oid, t in estimates:
        errs = [math.dist(t, [v / 1000 for v in g["cam_t_m2c"]]) for g in truth if g["obj_id"] == oid]
        check(errs, f"object {oid} is in the ground truth")
        worst = max(worst, min(errs))
        print(f"object {oid}: {1000 * min(errs):.1f} mm from its ground truth")
    check(worst < 0.03, f"every object within 3 cm (worst {1000 * worst:.1f} mm)")


def estimate(bin_dir, data, scratch, valgrind, quick):
    gen, scene, cam, dets, truth = household_frame(bin_dir, scratch)
    det_file = os.path.join(scratch, "detections.txt")
    with open(det_file, "w") as f:
        f.write("# OBJECT_ID X Y WIDTH HEIGHT SCORE\n")
        for d in dets:
            f.write("%d %g %g %g %g %g\n" % (d["obj_id"], *d["bbox"], d["score"]))
    K = cam["cam_K"]
    saved = os.path.join(scratch, "estimated.json")
    cmd = [os.path.join(bin_dir, "estimate_from_depth"), os.path.join(gen, "models"),
           os.path.join(scene, "depth", "000000.png"), str(cam["depth_scale"] * 0.001), str(K[0]), str(K[4]),
           str(K[2]), str(K[5]), det_file, str(len(truth)), "--3dof", "--out", saved]
    if quick:
        cmd += ["--particles", "30", "--iterations", "20"]
    out, _ = run(cmd, valgrind)
    rows = [l.split() for l in out.splitlines() if l and not l.startswith("#")]
    check(len(rows) == len(truth), f"{len(truth)} objects printed")
    check(len(json.load(open(saved))["objects"]) == len(truth), "the saved scene holds every object")
    if not quick:
        check_translations([(int(r[0]), [float(v) for v in r[1:4]]) for r in rows], truth)


def cli(bin_dir, data, scratch):
    srp = os.path.join(bin_dir, "srp")
    usage, _ = run([srp, "bench", "--help"], echo=False)  # a command's --help prints the usage, exit 0
    check("--detector linemod" in usage and "--fine-particles" in usage, "srp bench --help lists the options")
    gen, scene, cam, dets, truth = household_frame(bin_dir, scratch, images=2)
    det_json = os.path.join(scratch, "detections.json")
    json.dump({"detections": [{"bbox": d["bbox"], "label": d["obj_id"], "score": d["score"]} for d in dets]},
              open(det_json, "w"))
    saved, overlay = os.path.join(scratch, "scene.json"), os.path.join(scratch, "overlay.png")
    args = ["estimate", "--catalog", os.path.join(gen, "models"), "--depth", os.path.join(scene, "depth", "000000.png"),
            "--camera", os.path.join(gen, "camera.json"), "--detections", det_json, "--mode", "3dof",
            "--out", saved, "--overlay", overlay]
    out, _ = run([srp] + args + ["--count", str(len(truth))])
    check(re.search(r"\d+ objects from \d+ candidates", out), "the summary line")
    doc = json.load(open(saved))
    objects = doc["objects"]
    check(doc.get("frame", "camera") == "camera", "poses in the camera frame")
    check_translations([(o["id"], o["pose"]["p"]) for o in objects], truth)
    check(open(overlay, "rb").read(8) == b"\x89PNG\r\n\x1a\n", "the overlay is a PNG")
    _, err = run([srp] + args, expect_rc=2)  # a usage error
    check("--count is required" in err, "a missing --count is named")

    csv = os.path.join(scratch, "results.csv")
    out, _ = run([srp, "bench", gen, "--out", csv, "--particles", "150", "--iterations", "120"])
    check(out.startswith("2 images (0 without a result)"), "both images estimated")
    rows = open(csv).read().splitlines()
    check(rows[0].startswith("scene_id,im_id,obj_id,score,R,t,time") and len(rows) == 1 + 2 * len(truth),
          "a BOP results CSV with every object of both images")
    out, _ = run([srp, "eval", gen, csv, "--json"], echo=False)
    report = json.loads(out)
    print("eval:", json.dumps({k: v for k, v in report.items() if not isinstance(v, (list, dict))}))
    check(report["matched"] == report["targets"] == 2 * len(truth), "every instance matched")
    check(report["ar"] > 0.5, f"BOP AR above 0.5 (got {report['ar']:.3f})")
    # A subset: bench and eval agree on the first image of each scene.
    one = os.path.join(scratch, "results_one.csv")
    out, _ = run([srp, "bench", gen, "--out", one, "--images", "1", "--particles", "60", "--iterations", "40"])
    check("srp eval %s %s --images 1" % (gen, one) in out, "bench says how to score its subset")
    sub = json.loads(run([srp, "eval", gen, one, "--json", "--images", "1"], echo=False)[0])
    check(sub["images"] == 1 and sub["targets"] == len(truth), "the subset's targets only")
    _, err = run([srp, "eval", gen, csv, "--images", "1"], expect_rc=1)
    check("im_id: 1 is not an image" in err, "rows outside the subset are named")


def main():
    args = sys.argv[1:]
    valgrind = None
    if "--valgrind" in args:
        i = args.index("--valgrind")
        valgrind = args[i + 1]
        del args[i:i + 2]
    quick = "--quick" in args
    args = [a for a in args if a != "--quick"]
    what, bin_dir, data, scratch = args
    os.makedirs(scratch, exist_ok=True)
    if what == "plan":
        plan(bin_dir, data, scratch, valgrind)
    elif what == "tray":
        tray(bin_dir, data, scratch)
    elif what == "estimate":
        estimate(bin_dir, data, scratch, valgrind, quick)
    elif what == "cli":
        cli(bin_dir, data, scratch)
    else:
        sys.exit("unknown example " + what)
    print("PASS")


if __name__ == "__main__":
    main()
