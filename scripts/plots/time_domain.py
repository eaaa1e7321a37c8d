#!/usr/bin/python3
"""Time-domain hydroelastic response from a hydroflex run folder (analysis: hydroelastic with
coupling.time_domain), after Figs. 19-22 of the paper (Young 2007).

Reads DIR/time_domain.csv (per blade angle: tip_u_m, tip_v_m, tip_w_m, max_principal_pa, KT_rigid,
KT_elastic, ...) and DIR/time_domain_harmonics.csv (amplitudes per shaft order: rigid_K_Fx,
elastic_K_Fx, ..., tip_u, tip_v, tip_w) and writes DIR/time_domain.png with four panels: K_T
harmonics rigid vs elastic (bars), tip displacement vs blade angle, max principal stress vs blade
angle, tip displacement harmonics (bars).

Usage: time_domain.py DIR --blades Z [--title TEXT]
"""
import argparse
import os
import sys

from hf_tables import read_numeric_table as read

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--blades", type=int, required=True)
    ap.add_argument("--title", default="time-domain response")
    a = ap.parse_args()
    t = read(os.path.join(a.dir, "time_domain.csv"))
    h = read(os.path.join(a.dir, "time_domain_harmonics.csv"))
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    k = [int(v) for v in h["order"]][1:]
    w = 0.4
    ax[0, 0].bar([v - w / 2 for v in k], h["rigid_K_Fx"][1:], width=w, label="rigid blade")
    ax[0, 0].bar([v + w / 2 for v in k], h["elastic_K_Fx"][1:], width=w, label="elastic blade")
    ax[0, 0].set_xlabel("shaft order k")
    ax[0, 0].set_ylabel("|K_Fx| harmonic (key blade)")
    ax[0, 0].set_xticks(k)
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].set_title(a.title + ": force harmonics")
    ang = t["angle_deg"]
    for c, lab in (("tip_u_m", "u (x)"), ("tip_v_m", "v (y)"), ("tip_w_m", "w (z)")):
        ax[0, 1].plot(ang, [1e3 * v for v in t[c]], label=lab)
    ax[0, 1].set_xlabel("key blade angle [deg]")
    ax[0, 1].set_ylabel("tip trailing-edge displacement [mm]")
    ax[0, 1].legend(fontsize=8)
    ax[0, 1].set_title("tip displacement")
    ax[1, 0].plot(ang, [v / 1e6 for v in t["max_principal_pa"]], label="max principal")
    ax[1, 0].plot(ang, [v / 1e6 for v in t["max_von_mises_pa"]], "--", label="max von Mises")
    ax[1, 0].set_xlabel("key blade angle [deg]")
    ax[1, 0].set_ylabel("stress [MPa]")
    ax[1, 0].legend(fontsize=8)
    ax[1, 0].set_title("stress history")
    w = 0.27
    for i, c in enumerate(("tip_u", "tip_v", "tip_w")):
        ax[1, 1].bar([v + (i - 1) * w for v in k], [1e3 * v for v in h[c][1:]], width=w, label=c)
    ax[1, 1].set_xlabel("shaft order k")
    ax[1, 1].set_ylabel("tip displacement harmonic [mm]")
    ax[1, 1].set_xticks(k)
    ax[1, 1].legend(fontsize=8)
    ax[1, 1].set_title("oscillations per revolution")
    for a_ in ax.flat:
        a_.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.dir, "time_domain.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
