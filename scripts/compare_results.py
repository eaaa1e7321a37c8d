#!/usr/bin/env python3
"""Run every shipped case with one hydroflex binary, or compare two such result trees.

A refactoring must not change a result. This script records the figures of every shipped case
(studies/*.yaml and studies/cases/*.yaml) with one binary and compares the summary.json files of
two recordings number by number:

    python3 scripts/compare_results.py run  --hydroflex OLD/bin/hydroflex --out /tmp/before
    python3 scripts/compare_results.py run  --hydroflex build/bin/hydroflex --out /tmp/after
    python3 scripts/compare_results.py diff /tmp/before /tmp/after --rtol 1e-10

`diff` walks both summary.json trees; every number must agree to rtol relative (with an absolute
floor of rtol times the largest magnitude of its list or object, so that a value that is zero up
to round-off in a vector of O(1) entries is not compared relative to itself); strings and
booleans must be equal (file paths by their last component: the checkouts differ). Keys that record the run rather than the result (wall time, per-stage
timings and their shares, date, source path, version, memory, threads) are skipped. Exit 0 when everything agrees,
1 otherwise, with one line per difference.
"""
import argparse
import json
import math
import pathlib
import re
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
SKIP = re.compile(r"^(wall_time_s|timings|timings_s|seconds|mean_seconds|start_evaluation_seconds|"
                  r"[a-z]+_s|seconds_per_step|stage_share.*|"  # per-stage timings: assembly_s, lu_s, steps_s, ...
                  r"date_utc|source|version|memory.*|threads|peak.*)$")


def shipped_cases():
    return sorted(ROOT.glob("studies/*.yaml")) + sorted(ROOT.glob("studies/cases/*.yaml"))


def run(args):
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    failed = 0
    for case in shipped_cases():
        if args.only and case.stem not in args.only:
            continue
        folder = out / case.stem
        t0 = time.time()
        proc = subprocess.run([args.hydroflex, "run", str(case), "--out", str(folder)],
                              stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
        (out / f"{case.stem}.log").write_text(proc.stdout)
        print(f"{case.stem:32s} exit {proc.returncode}  {time.time() - t0:7.1f} s", flush=True)
        failed += proc.returncode != 0
    return 1 if failed else 0


def scale_of(container):
    values = container.values() if isinstance(container, dict) else container
    mags = [abs(v) for v in values if isinstance(v, (int, float)) and not isinstance(v, bool)]
    return max(mags) if mags else 0.0


def compare(a, b, path, rtol, floor, diffs):
    if isinstance(a, dict) and isinstance(b, dict):
        f = scale_of(a)
        for key in sorted(set(a) | set(b)):
            if SKIP.search(key):
                continue
            if key not in a or key not in b:
                diffs.append(f"{path}/{key}: only in {'after' if key not in a else 'before'}")
                continue
            compare(a[key], b[key], f"{path}/{key}", rtol, f, diffs)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{path}: length {len(a)} != {len(b)}")
            return
        f = scale_of(a)
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", rtol, f, diffs)
    elif (isinstance(a, (int, float)) and isinstance(b, (int, float))
          and not isinstance(a, bool) and not isinstance(b, bool)):
        tol = rtol * max(abs(a), abs(b), floor)
        if not (math.isfinite(a) and math.isfinite(b)) or abs(a - b) > tol:
            rel = abs(a - b) / max(abs(a), abs(b), 1e-300)
            diffs.append(f"{path}: {a!r} vs {b!r} (relative {rel:.2e})")
    elif isinstance(a, str) and isinstance(b, str) and "/" in a and "/" in b:
        if pathlib.PurePath(a).name != pathlib.PurePath(b).name:  # files: where the checkout lies differs
            diffs.append(f"{path}: {a!r} vs {b!r}")
    elif a != b:
        diffs.append(f"{path}: {a!r} vs {b!r}")


def diff(args):
    before, after = pathlib.Path(args.before), pathlib.Path(args.after)
    total = 0
    cases = sorted(p.parent.name for p in before.glob("*/summary.json"))
    if not cases:
        print(f"no summary.json under {before}")
        return 1
    for name in cases:
        fa, fb = before / name / "summary.json", after / name / "summary.json"
        if not fb.exists():
            print(f"{name}: no summary.json after")
            total += 1
            continue
        diffs = []
        compare(json.loads(fa.read_text()), json.loads(fb.read_text()), "", args.rtol, 0.0, diffs)
        print(f"{name:32s} {'agrees' if not diffs else f'{len(diffs)} differences'}")
        for d in diffs[:args.show]:
            print(f"    {d}")
        total += len(diffs)
    print(f"{len(cases)} cases, {total} differences at rtol {args.rtol:g}")
    return 1 if total else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run every shipped case")
    r.add_argument("--hydroflex", default=str(ROOT / "build/bin/hydroflex"))
    r.add_argument("--out", required=True)
    r.add_argument("--only", nargs="*", help="case file stems to run (default: all)")
    d = sub.add_parser("diff", help="compare two recordings")
    d.add_argument("before")
    d.add_argument("after")
    d.add_argument("--rtol", type=float, default=1e-10)
    d.add_argument("--show", type=int, default=20, help="differences shown per case")
    args = parser.parse_args()
    return run(args) if args.command == "run" else diff(args)


if __name__ == "__main__":
    sys.exit(main())
