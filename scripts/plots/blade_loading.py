#!/usr/bin/python3
"""Blade loading plots from hydroflex open_water output: radial circulation and chordwise C_p.

Inputs (written by `hydroflex run` with analysis: open_water):
    circulation.csv   J,strip,r_R,delta_phi_m2_s,dphi_over_nD2,G
    cp_chordwise.csv  J,r_R_requested,strip,r_R,x_c,cp_back,cp_face,...
Writes circulation.png (G = Gamma/(pi D V_A) against r/R, one curve per J) and cp_chordwise.png
(-C_p on back and face against x/c at each requested radius, at the J nearest --design-j).

Usage: blade_loading.py DIR [--design-j 0.833] [--title TEXT]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    header = [h.strip() for h in rows[0]]
    return [dict(zip(header, r)) for r in rows[1:]]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--design-j", type=float, default=0.833)
    ap.add_argument("--title", default="")
    a = ap.parse_args()

    circ = read(os.path.join(a.dir, "circulation.csv"))
    js = sorted({float(r["J"]) for r in circ})
    fig, ax = plt.subplots(figsize=(7, 5))
    for j in js:
        pts = sorted((float(r["r_R"]), float(r["G"])) for r in circ if float(r["J"]) == j)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3, label=f"J = {j:g}")
    ax.set_xlabel("r/R")
    ax.set_ylabel(r"$G = \Gamma / (\pi D V_A)$")
    ax.set_title(("Radial circulation " + a.title).strip())
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, "circulation.png"), dpi=120)

    cp = read(os.path.join(a.dir, "cp_chordwise.csv"))
    jd = min({float(r["J"]) for r in cp}, key=lambda j: abs(j - a.design_j))
    radii = sorted({float(r["r_R_requested"]) for r in cp})
    fig, axes = plt.subplots(1, len(radii), figsize=(4.5 * len(radii), 4.5), squeeze=False)
    for ax, rr in zip(axes[0], radii):
        rows = sorted((r for r in cp if float(r["J"]) == jd and float(r["r_R_requested"]) == rr),
                      key=lambda r: float(r["x_c"]))
        x = [float(r["x_c"]) for r in rows]
        ax.plot(x, [-float(r["cp_back"]) for r in rows], marker="o", ms=3, label="back (suction side)")
        ax.plot(x, [-float(r["cp_face"]) for r in rows], marker="s", ms=3, label="face (pressure side)")
        ax.set_xlabel("x/c")
        ax.set_ylabel(r"$-C_p$ (on $n^2 D^2$)")
        ax.set_title(f"r/R = {float(rows[0]['r_R']):.3f}, J = {jd:g}" if rows else f"r/R = {rr:g}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, "cp_chordwise.png"), dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
