#!/usr/bin/python3
"""DIGEST's accuracy and speed benchmark, one run, one JSON object (the grid of docs/benchmarks.md):
on household-3dof and clutter-6dof (generated with `srp gen --seed S` unless --work holds them)
and the real ycbv-dev frames (../shared/data/ycbv-dev, skipped when absent), per set:
  - "default":   the fast default configuration on every image (GT visible boxes with the set's
                 detection jitter; ycbv-dev: the GT visible boxes);
  - "reference_subset" / "default_on_reference_subset": the reference configuration (`srp bench
                 --config reference`: the paper's 625 particles x 400 iterations, OSMesa, the whole
                 frame rendered per particle) and the default on the same fixed subset (the first
                 --reference-images scenes, one image each), with the speed-up between them;
  - "linemod":   the default configuration on LINEMOD detections (--linemod; templates cached in
                 the work folder, built once per set);
  - the baselines fpfh, ppf, bficp when build/bin/srp_baseline exists (-DSRP_BUILD_BASELINES=ON).
Each entry: the (dt, dtheta) recall grid, AR, AR_MSSD / AR_MSPD / AR_VSD and the median seconds
per image; on ycbv-dev (whose models_info annotates no symmetry) also "geometric_symmetries": the
same scores with the meshes' own geometric symmetries honoured (`srp eval --symmetries geometric`,
5 mm; model/geometric_symmetry.hpp). --growth N adds bench_estimate's cost growth (seconds against N_c = 2, 4, 6, 8 and
against m candidates at N_c = 2) over N scenes each.

  bench/run_digest_bench.py [--build DIR] [--work DIR] [--scenes N] [--reference-images K]
                            [--linemod] [--growth N] [--sets A,B,ycbv-dev] [--seed S]
The reference takes minutes per image (OSMesa renders 250 000 full frames); K = 0 skips it."""
import argparse
import os
import re
import sys
import tempfile
import json

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "baselines"))
from run_baselines import ROOT, run, scores  # noqa: E402  (shared with the baselines driver)

YCBV = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "ycbv-dev"))
YCBV_SUBSET = ["--scenes", "3", "--images", "2"]  # 6 frames: two per video (neighbours are near-duplicates)


def bench(srp, dataset, csv, subset, extra):
    """srp bench on `subset` of dataset; returns its stdout (the summary lines)."""
    return run([srp, "bench", dataset, "--out", csv] + subset + extra)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--work", help="folder for the sets, caches and CSVs (default: a temporary one)")
    parser.add_argument("--scenes", type=int, help="scenes per generated set (default: the set's own count)")
    parser.add_argument("--reference-images", type=int, default=1, help="images of the reference subset per set")
    parser.add_argument("--linemod", action="store_true", help="also run on LINEMOD detections")
    parser.add_argument("--growth", type=int, default=0, help="scenes per point of the cost-growth curves")
    parser.add_argument("--sets", default="household-3dof,clutter-6dof,ycbv-dev")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    srp = os.path.join(args.build, "bin", "srp")
    if not os.access(srp, os.X_OK):
        sys.exit("%s: missing (build the project first)" % srp)
    baseline = os.path.join(args.build, "bin", "srp_baseline")
    have_baselines = os.access(baseline, os.X_OK)
    work = args.work or tempfile.mkdtemp(prefix="srp-digest-bench-")
    os.makedirs(work, exist_ok=True)
    seed = ["--seed", str(args.seed)]
    out = {"seed": args.seed, "work": work, "baselines": "run" if have_baselines else
           "not built (configure with -DSRP_BUILD_BASELINES=ON)"}
    for name in args.sets.split(","):
        if name == "ycbv-dev":
            if not os.path.isdir(os.path.join(YCBV, "test")):
                out[name] = "skipped (no %s)" % YCBV
                continue
            dataset, subset = YCBV, YCBV_SUBSET
        else:
            dataset, subset = os.path.join(work, name), []
            if not os.path.isdir(os.path.join(dataset, "test")):
                run([srp, "gen", name, dataset] + seed + (["--scenes", str(args.scenes)] if args.scenes else []))
        res = {}

        def score(csv, frames):
            out = scores(srp, dataset, csv, frames)
            if name == "ycbv-dev":
                out["geometric_symmetries"] = scores(srp, dataset, csv, frames, ["--symmetries", "geometric"])
            return out

        csv = os.path.join(work, "%s-default.csv" % name)
        bench(srp, dataset, csv, subset, seed)
        res["default"] = score(csv, subset)
        k = args.reference_images
        if k > 0:
            ref_subset = ["--scenes", str(k), "--images", "1"]
            for config in ("reference", "default"):
                csv = os.path.join(work, "%s-%s-subset.csv" % (name, config))
                bench(srp, dataset, csv, ref_subset, seed + ["--config", config])
                key = "reference_subset" if config == "reference" else "default_on_reference_subset"
                res[key] = score(csv, ref_subset)
            fast = res["default_on_reference_subset"]["median_seconds_per_image"]
            res["speedup_default_over_reference"] = res["reference_subset"]["median_seconds_per_image"] / fast if fast else None
        if args.linemod:
            csv = os.path.join(work, "%s-linemod.csv" % name)
            cache = os.path.join(work, "%s-linemod.yml.gz" % name)
            text = bench(srp, dataset, csv, subset, seed + ["--detector", "linemod", "--detector-cache", cache])
            res["linemod"] = score(csv, subset)
            recall = re.search(r"linemod: .*", text)
            res["linemod"]["detection_recall"] = recall.group(0) if recall else None
        if have_baselines:
            for method in ("fpfh", "ppf", "bficp"):
                csv = os.path.join(work, "%s-%s.csv" % (name, method))
                run([baseline, dataset, "--method", method, "--out", csv] + seed + subset)
                res[method] = score(csv, subset)
        out[name] = res
    if args.growth > 0:
        report = run([os.path.join(args.build, "bin", "bench_estimate"), "--scenes", "0", "--ycbv-frames", "0",
                      "--reference-scenes", "0", "--growth-scenes", str(args.growth)])
        out["cost_growth"] = json.loads(report).get("cost_growth")
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
