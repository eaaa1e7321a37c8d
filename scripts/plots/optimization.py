#!/usr/bin/python3
"""Optimisation plots from a hydroflex run folder (`hydroflex run` with an optimisation).

Reads from RUN_DIR (all files may start with '#' comment lines; '# key: value' lines are read):
    history.csv        run,index,gradients,status,seconds,<design variables>,f,max_violation,
                       grad_norm,KT,mass_kg,ks,max_stress_pa[,f<mode>_hz ...]
                       (one row per evaluation; rows with status != ok are skipped;
                       '# constraint_tolerance: TOL' marks the feasibility limit)
    campbell.csv       rpm,start_f1_hz..start_fN_hz,final_f1_hz..final_fN_hz
                       ('# orders:', '# margin:', '# rpm_design:', '# rpm_min:', '# rpm_max:', '# blades:')
    distributions.csv  r_over_R,<quantity>_start,<quantity>_final,... (chord, pitch, skew, rake, camber,
                       thickness)
    stress_start.csv, stress_final.csv
                       node,r_over_R,x_over_c,side,x_m,y_m,z_m,stress_pa (side 0 face, 1 back, 2 LE,
                       3 TE; '# stress: von_mises' names the measure)
Writes into RUN_DIR:
    convergence.png            objective, constraint violation, design variables and tracked
                               frequencies (or K_T) against the evaluation index
    campbell_before_after.png  start and optimised modes over the excitation orders and margins
    distributions.png          radial blade distributions, start vs optimised
    stress_before_after.png    stress on face and back, start vs optimised (shared colour scale)
A missing input skips its plot (message on stderr); the exit status is 1 only if nothing was plotted.

Usage: optimization.py RUN_DIR [--title TEXT]
"""
import argparse
import csv
import math
import os
import re
import sys

from hf_tables import read_numeric_table as read

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

DPI = 130


def read_comments(path):
    """The '# key: value' comment lines of a CSV as {key: value string}."""
    meta = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"\s*#\s*([A-Za-z_][\w ]*?)\s*:\s*(.*?)\s*$", line)
            if m:
                meta[m.group(1)] = m.group(2)
    return meta


def to_float(text):
    """A CSV cell as float; empty or unparsable cells give nan."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_history(path):
    """history.csv as (runs {name: {column: [float]}} in file order, design variable names, frequency columns)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
    head = [h.strip() for h in rows[0]]
    names = head[head.index("seconds") + 1:head.index("f")]
    freqs = [h for h in head[head.index("max_stress_pa") + 1:] if re.fullmatch(r"f\d+_hz", h)]
    numeric = [h for h in head if h not in ("run", "status")]
    runs = {}
    for r in rows[1:]:
        cell = dict(zip(head, (c.strip() for c in r)))
        if cell.get("status") != "ok":
            continue
        values = {h: to_float(cell.get(h, "")) for h in numeric}
        if math.isnan(values["f"]) or math.isnan(values["index"]):
            continue
        run = runs.setdefault(cell["run"], {h: [] for h in numeric})
        for h in numeric:
            run[h].append(values[h])
    return runs, names, freqs


def plot_convergence(run_dir, title):
    """convergence.png: objective, max violation, design variables, tracked frequencies (or K_T)."""
    path = os.path.join(run_dir, "history.csv")
    runs, names, freqs = read_history(path)
    if not runs:
        raise ValueError("no evaluation with status ok")
    tol = to_float(read_comments(path).get("constraint_tolerance", "nan"))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    styles = ["-", "--", ":", "-."]
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    for i, (name, h) in enumerate(runs.items()):
        c, idx = colours[i % len(colours)], h["index"]
        f0 = h["f"][0]
        ax[0, 0].plot(idx, [v / f0 if f0 != 0 else v for v in h["f"]], "o-", ms=3, color=c, label=name)
        ax[0, 1].plot(idx, [max(v, 1e-8) for v in h["max_violation"]], "o-", ms=3, color=c, label=name)
        for k, col in enumerate(freqs or ["KT"]):
            ax[1, 1].plot(idx, h[col], marker="o", ms=3, ls=styles[i % len(styles)],
                          color=colours[k % len(colours)] if freqs else c, label=f"{name}: {col}")
    ax[0, 0].set_ylabel("objective f / f(start) [-]")
    ax[0, 0].set_title("objective")
    ax[0, 1].set_yscale("log")
    if not math.isnan(tol):
        ax[0, 1].axhline(tol, color="k", ls="--", lw=1, label=f"tolerance {tol:g}")
    ax[0, 1].set_ylabel("max constraint violation [-] (clipped at 1e-8)")
    ax[0, 1].set_title("constraint violation")
    # Design variables of the first run: raw values, or the change from the start if their spans differ a lot.
    first_name, first = next(iter(runs.items()))
    spans = [max(abs(v) for v in first[n]) for n in names]
    relative = bool(spans) and min(spans) > 0 and max(spans) / min(spans) > 100
    for n in names:
        ax[1, 0].plot(first["index"], [v - first[n][0] for v in first[n]] if relative else first[n], lw=1.2, label=n)
    ax[1, 0].set_ylabel("design variable - start value" if relative else "design variable value")
    ax[1, 0].set_title(f"design variables ({first_name})")
    ax[1, 1].set_ylabel("tracked frequency [Hz]" if freqs else "thrust coefficient K_T [-]")
    ax[1, 1].set_title("tracked frequencies" if freqs else "K_T")
    for a_ in ax.flat:
        a_.set_xlabel("evaluation index")
        a_.grid(alpha=0.3)
        if a_.get_legend_handles_labels()[0]:
            a_.legend(fontsize=7, ncol=2 if a_ is ax[1, 0] and len(names) > 6 else 1)
    fig.suptitle(f"{title}: convergence")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "convergence.png"), dpi=DPI)
    plt.close(fig)


def plot_campbell(run_dir, title):
    """campbell_before_after.png: start vs optimised modes over excitation lines and margin bands."""
    path = os.path.join(run_dir, "campbell.csv")
    t, meta = read(path), read_comments(path)
    orders = [float(v) for v in meta.get("orders", "1,2,3,4,5,6").split(",") if v.strip()]
    margin = float(meta.get("margin", "0.1"))
    blades = int(float(meta.get("blades", "0")))
    rpm = np.array(t["rpm"])
    start = sorted((h for h in t if h.startswith("start_f")), key=lambda h: int(re.findall(r"\d+", h)[0]))
    final = sorted((h for h in t if h.startswith("final_f")), key=lambda h: int(re.findall(r"\d+", h)[0]))
    fmax = 1.15 * max(max(t[h]) for h in start + final)
    fig, ax = plt.subplots(figsize=(9, 6.5))
    if "rpm_min" in meta and "rpm_max" in meta:
        ax.axvspan(float(meta["rpm_min"]), float(meta["rpm_max"]), color="gold", alpha=0.25,
                   label="operating range")
    if "rpm_design" in meta:
        design = float(meta["rpm_design"])
        ax.axvline(design, color="k", ls="-.", lw=1.1, label=f"design {design:g} rpm")
    x = np.linspace(rpm.min(), rpm.max(), 200)
    for e in orders:
        line = e * x / 60.0
        if line[0] > fmax:
            continue  # the whole line lies above the plotted modes
        blade_rate = blades > 0 and e % blades == 0
        colour = "tab:red" if blade_rate else "0.45"
        ax.fill_between(x, line * (1 - margin), line * (1 + margin), color=colour, alpha=0.08, lw=0)
        keep = line <= fmax  # cut the line at the top of the axis, label its end
        ax.plot(x[keep], line[keep], color=colour, lw=0.9)
        label = f"{e:g}n = {e / blades:g}Z" if blade_rate else f"{e:g}n"
        at_top = not keep[-1]  # label below the top edge, or above the right end of the line
        ax.annotate(label, (x[keep][-1], line[keep][-1]), xytext=(-4, -11 if at_top else 3),
                    textcoords="offset points", ha="right", fontsize=8, color=colour)
    colours = [c for c in plt.rcParams["axes.prop_cycle"].by_key()["color"] if c != "#d62728"]  # red: blade rate
    for k, h in enumerate(start):
        ax.plot(rpm, t[h], "o--", ms=4, mfc="none", color="0.5", lw=1.1, label="start modes" if k == 0 else None)
    for k, h in enumerate(final):
        ax.plot(rpm, t[h], "s-", ms=4, lw=1.6, color=colours[k % len(colours)],
                label=f"optimised mode {k + 1} ({t[h][-1]:.4g} Hz at {rpm[-1]:g} rpm)")
    ax.set_xlim(rpm.min(), rpm.max())
    ax.set_ylim(0, fmax)
    ax.set_xlabel("shaft speed n [rpm]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title(f"{title}: Campbell diagram, start vs optimised (margin +/-{100 * margin:g} %)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "campbell_before_after.png"), dpi=DPI)
    plt.close(fig)


def plot_distributions(run_dir, title):
    """distributions.png: the six radial blade distributions, start vs optimised."""
    t = read(os.path.join(run_dir, "distributions.csv"))
    panels = [("chord_over_D", "chord c/D [-]"), ("pitch_over_D", "pitch P/D [-]"), ("skew_deg", "skew [deg]"),
              ("rake_over_D", "rake x_m/D [-]"), ("camber_over_c", "max camber f0/c [-]"),
              ("thickness", "max thickness t0/c [-]")]
    fig, ax = plt.subplots(2, 3, figsize=(13, 7.5))
    for a_, (key, label), colour in zip(ax.flat, panels, plt.rcParams["axes.prop_cycle"].by_key()["color"]):
        a_.plot(t["r_over_R"], t[key + "_start"], "o--", ms=4, color="k", lw=1, label="start")
        a_.plot(t["r_over_R"], t[key + "_final"], "s-", ms=4, color=colour, lw=1.6, label="optimised")
        a_.set_xlabel("r/R [-]")
        a_.set_ylabel(label)
        a_.set_title(label.split(" [")[0])
        a_.grid(alpha=0.3)
        a_.legend(fontsize=8)
    fig.suptitle(f"{title}: blade distributions")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "distributions.png"), dpi=DPI)
    plt.close(fig)


def side_field(t, sides):
    """(x/c, r/R, stress [MPa]) of the nodes on the given sides, duplicate (x/c, r/R) points merged (max)."""
    points = {}
    for x, r, s, p in zip(t["x_over_c"], t["r_over_R"], t["side"], t["stress_pa"]):
        if int(s) in sides:
            key = (round(x, 9), round(r, 9))
            points[key] = max(points.get(key, -math.inf), p / 1e6)
    return np.array([k[0] for k in points]), np.array([k[1] for k in points]), np.array(list(points.values()))


def plot_stress(run_dir, title):
    """stress_before_after.png: face and back stress, start vs optimised, one colour scale."""
    paths = [os.path.join(run_dir, f"stress_{w}.csv") for w in ("start", "final")]
    tables = [read(p) for p in paths]
    measure = read_comments(paths[1]).get("stress", "stress").replace("_", " ").replace("von mises", "von Mises")
    vmax = max(max(t["stress_pa"]) for t in tables) / 1e6
    levels = MaxNLocator(20).tick_values(0.0, vmax if vmax > 0 else 1.0)  # ~20 round levels from 0 to the max
    fig, ax = plt.subplots(2, 2, figsize=(11, 8.5), sharex=True, sharey=True, layout="constrained")
    mappable = None
    for i, (side, sides) in enumerate((("face", {0, 2, 3}), ("back", {1, 2, 3}))):
        for j, (t, when) in enumerate(zip(tables, ("start", "optimised"))):
            x, r, s = side_field(t, sides)
            a_ = ax[i, j]
            try:
                mappable = a_.tricontourf(mtri.Triangulation(x, r), s, levels=levels, cmap="viridis")
            except (ValueError, RuntimeError):  # degenerate triangulation: show the nodes instead
                mappable = a_.scatter(x, r, c=s, s=12, cmap="viridis", vmin=levels[0], vmax=levels[-1])
            a_.set_title(f"{side}, {when} (max {s.max() if s.size else 0:.3g} MPa)")
            a_.set_xlabel("x/c [-] (0 = LE)")
            a_.set_ylabel("r/R [-]")
    fig.colorbar(mappable, ax=ax, label=f"{measure} [MPa]", shrink=0.9, ticks=MaxNLocator(10))
    fig.suptitle(f"{title}: {measure} stress, start vs optimised")
    fig.savefig(os.path.join(run_dir, "stress_before_after.png"), dpi=DPI)
    plt.close(fig)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--title", default=None, help="figure title prefix (default: the folder name)")
    a = ap.parse_args()
    title = a.title or os.path.basename(os.path.normpath(a.run_dir))
    plots = [("convergence.png", ["history.csv"], plot_convergence),
             ("campbell_before_after.png", ["campbell.csv"], plot_campbell),
             ("distributions.png", ["distributions.csv"], plot_distributions),
             ("stress_before_after.png", ["stress_start.csv", "stress_final.csv"], plot_stress)]
    written = 0
    for png, inputs, plot in plots:
        missing = [n for n in inputs if not os.path.isfile(os.path.join(a.run_dir, n))]
        if missing:
            print(f"optimization.py: {', '.join(missing)} not found in {a.run_dir}; {png} skipped", file=sys.stderr)
            continue
        try:
            plot(a.run_dir, title)
            written += 1
        except (KeyError, ValueError, IndexError, ZeroDivisionError) as err:
            print(f"optimization.py: cannot plot {png}: {type(err).__name__}: {err}", file=sys.stderr)
            plt.close("all")
    return 0 if written else 1


if __name__ == "__main__":
    sys.exit(main())
