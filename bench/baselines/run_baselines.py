#!/usr/bin/python3
"""The paper's baselines on the named synthetic sets: generates household-3dof and clutter-6dof
(`srp gen`), runs srp_baseline for each method (and, with --digest, `srp bench`), scores every CSV
with `srp eval --json` and prints one JSON object: per set and method the (dt, dtheta) grid, AR,
AR_MSSD / AR_MSPD / AR_VSD, the median seconds per image (one image per scene in these sets).

  bench/baselines/run_baselines.py [--build DIR] [--work DIR] [--scenes N] [--sets A,B]
                                   [--methods fpfh,ppf,bficp] [--digest] [--seed S]
Needs a build with -DSRP_BUILD_BASELINES=ON (build/bin/srp and build/bin/srp_baseline)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(cmd):
    print("+ " + " ".join(cmd), file=sys.stderr, flush=True)
    done = subprocess.run(cmd, stdout=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit("failed (%d): %s" % (done.returncode, " ".join(cmd)))
    return done.stdout


def scores(srp, dataset, csv, subset=(), eval_flags=()):
    """`srp eval --json` of csv over dataset (subset: the --scenes / --images flags the CSV was made
    with; eval_flags: more srp eval flags, e.g. --symmetries geometric)."""
    report = json.loads(run([srp, "eval", dataset, csv, "--json"] + list(subset) + list(eval_flags)))
    return {
        "grid": {"%g cm / %g deg" % (g["dt_m"] * 100, g["dtheta_deg"]): g["recall"] for g in report["grid"]},
        "ar": report["ar"], "ar_mssd": report["ar_mssd"], "ar_mspd": report["ar_mspd"], "ar_vsd": report["ar_vsd"],
        "median_seconds_per_image": report["time_per_image_median_s"],
        "targets": report["targets"], "estimates": report["estimates"], "images": report["images"],
        "symmetries": report["symmetries"],
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--work", help="folder for the sets and CSVs (default: a temporary one)")
    parser.add_argument("--scenes", type=int, help="scenes per set (default: the set's own count)")
    parser.add_argument("--sets", default="household-3dof,clutter-6dof")
    parser.add_argument("--methods", default="fpfh,ppf,bficp")
    parser.add_argument("--digest", action="store_true", help="also run DIGEST (srp bench) on the same sets")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    srp = os.path.join(args.build, "bin", "srp")
    baseline = os.path.join(args.build, "bin", "srp_baseline")
    for tool in (srp, baseline):
        if not os.access(tool, os.X_OK):
            sys.exit("%s: missing (build with -DSRP_BUILD_BASELINES=ON)" % tool)
    work = args.work or tempfile.mkdtemp(prefix="srp-baselines-")
    os.makedirs(work, exist_ok=True)
    out = {"seed": args.seed, "work": work}
    for name in args.sets.split(","):
        dataset = os.path.join(work, name)
        if not os.path.isdir(os.path.join(dataset, "test")):
            run([srp, "gen", name, dataset, "--seed", str(args.seed)] + (["--scenes", str(args.scenes)] if args.scenes else []))
        out[name] = {}
        for method in args.methods.split(","):
            csv = os.path.join(work, "%s-%s.csv" % (name, method))
            run([baseline, dataset, "--method", method, "--out", csv, "--seed", str(args.seed)])
            out[name][method] = scores(srp, dataset, csv)
        if args.digest:
            csv = os.path.join(work, "%s-digest.csv" % name)
            run([srp, "bench", dataset, "--out", csv, "--seed", str(args.seed)])
            out[name]["digest"] = scores(srp, dataset, csv)
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
