#!/usr/bin/python3
"""Convergence of the unsteady BEM with the blade-angle step and the grid (like Figs. 17-18 of
the paper, Young 2007): runs `hydroflex run` on a case with analysis: unsteady for every
(NC x MR, step) pair, then plots the key blade's K_T and 10 K_Q against the blade angle and writes
a table of the mean and first blade-rate harmonic of K_T.

Usage: unsteady_convergence.py CASE.yaml --out DIR [--hydroflex build/bin/hydroflex]
           [--grids 20x10,40x20,60x30] [--steps 6,3]
Writes DIR/<NC>x<MR>_<step>/ (each run's folder), DIR/convergence.csv and DIR/convergence.png.
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots"))
from hf_tables import read_numeric_table as read  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--hydroflex", default="build/bin/hydroflex")
    ap.add_argument("--grids", default="20x10,40x20,60x30")
    ap.add_argument("--steps", default="6,3")
    a = ap.parse_args()
    text = open(a.case).read()
    os.makedirs(a.out, exist_ok=True)
    rows = []
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for grid in a.grids.split(","):
        nc, mr = grid.split("x")
        for step in a.steps.split(","):
            t = re.sub(r"chordwise_panels: *\d+", f"chordwise_panels: {nc}", text)
            t = re.sub(r"spanwise_panels: *\d+", f"spanwise_panels: {mr}", t)
            t = re.sub(r"panel_angle_deg: *[0-9.]+", f"panel_angle_deg: {step}", t)
            t = re.sub(r"step_deg: *[0-9.]+", f"step_deg: {step}", t)
            t = re.sub(r"vtu_every: *\d+", "vtu_every: 0", t)
            name = f"{grid}_{step}"
            case = os.path.join(a.out, name + ".yaml")
            # Paths in the case (wake file) stay relative to the original case's folder.
            t = t.replace("wake_file: ", "wake_file: " + os.path.abspath(os.path.dirname(a.case)) + "/")
            open(case, "w").write(t)
            run_dir = os.path.join(a.out, name)
            res = subprocess.run([a.hydroflex, "run", case, "--out", run_dir], capture_output=True, text=True)
            if res.returncode not in (0, 3):
                print(res.stderr, file=sys.stderr)
                return 1
            f = read(os.path.join(run_dir, "unsteady_forces.csv"))
            h = read(os.path.join(run_dir, "harmonics.csv"))
            kt = f["KT_blade"]
            rows.append([grid, step, sum(kt) / len(kt), h["blade_K_Fx"][3] if len(h["blade_K_Fx"]) > 3 else 0.0,
                         max(kt), min(kt)])
            ls = "-" if step == a.steps.split(",")[0] else "--"
            ax[0].plot(f["angle_deg"], kt, ls, label=f"{grid}, {step} deg")
            ax[1].plot(f["angle_deg"], [10 * v for v in f["KQ_blade"]], ls, label=f"{grid}, {step} deg")
            print(f"{grid} step {step}: mean K_T {rows[-1][2]:.5f}, harmonic 3 {rows[-1][3]:.5f}")
    with open(os.path.join(a.out, "convergence.csv"), "w") as f:
        f.write("grid,step_deg,KT_blade_mean,KT_blade_harmonic3,KT_blade_max,KT_blade_min\n")
        for r in rows:
            f.write(",".join(str(v) for v in r) + "\n")
    for x, lab in zip(ax, ("K_T (key blade)", "10 K_Q (key blade)")):
        x.set_xlabel("key blade angle [deg]")
        x.set_ylabel(lab)
        x.grid(alpha=0.3)
        x.legend(fontsize=7)
    ax[0].set_title("unsteady BEM: step and grid convergence")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "convergence.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
