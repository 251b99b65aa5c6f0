#!/usr/bin/env python3
"""Fig. 18 side by side: the time-averaged Cp of two airfoil runs (the ghost and the mirror
method on the same particles) against the OpenFOAM reference, from each run's naca/cp.csv
(scripts/naca_plot.py writes it).

  scripts/naca_cp_compare.py GHOST_OUT MIRROR_OUT [--out DIR] [--reference DIR]

Writes DIR/cp_ghost_mirror.png (two panels, segment forces and fluid sampled) and
DIR/cp_ghost_mirror.csv (the RMS deviation from the reference mean, whole chord and
x/c > 0.8, for each method and each way of sampling), and prints the table.
"""
import argparse
import csv
import importlib.util
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("naca_plot", os.path.join(HERE, "naca_plot.py"))
naca_plot = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(naca_plot)


def read_cp(run):
    path = os.path.join(run, "naca", "cp.csv")
    if not os.path.exists(path):
        sys.exit(f"naca_cp_compare: {path} is missing; run scripts/naca_plot.py {run} first")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows])
            for k in ("x_over_c", "upper", "cp_segment_force", "cp_fluid_sampled")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ghost")
    ap.add_argument("mirror")
    ap.add_argument("--out", default=None, help="output folder (default: GHOST_OUT/naca)")
    ap.add_argument("--reference", default=naca_plot.REFERENCE)
    a = ap.parse_args()
    out = a.out or os.path.join(a.ghost, "naca")
    os.makedirs(out, exist_ok=True)
    ref = naca_plot.read_reference(a.reference)["cp"]
    runs = {"ghost": read_cp(a.ghost), "mirror": read_cp(a.mirror)}

    rows = []
    fig, axes = plt.subplots(1, 2, figsize=(13, 5), sharey=True)
    for ax, (name, cp) in zip(axes, runs.items()):
        up = cp["upper"].astype(int)
        for key, colour in (("cp_segment_force", "C0"), ("cp_fluid_sampled", "C1")):
            whole = naca_plot.cp_rms(cp["x_over_c"], up, cp[key], ref, "cp_mean")
            te = naca_plot.cp_rms(cp["x_over_c"], up, cp[key], ref, "cp_mean", x_min=0.8)
            rows.append({"method": name, "sampling": key[3:], "cp_rms": whole, "cp_rms_te": te})
            for surface, style in ((1, "-"), (0, "--")):
                o = up == surface
                order = np.argsort(cp["x_over_c"][o])
                ax.plot(cp["x_over_c"][o][order], cp[key][o][order], style, color=colour, lw=1,
                        label=f"{key[3:].replace('_', ' ')}, {'upper' if surface else 'lower'}"
                        + (f" (RMS {whole:.3f})" if surface else ""))
        for surface, style in ((1, "-"), (0, "--")):
            r = ref["upper"] == surface
            order = np.argsort(ref["x_over_c"][r])
            ax.plot(ref["x_over_c"][r][order], ref["cp_mean"][r][order], style, color="k", lw=1,
                    label=f"OpenFOAM mean, {'upper' if surface else 'lower'}")
        ax.set_title(f"{name} method")
        ax.set_xlabel("x / c")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("Cp = (p - p_inlet) / (rho U^2 / 2)")
    axes[0].invert_yaxis()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cp_ghost_mirror.png"), dpi=110)

    with open(os.path.join(out, "cp_ghost_mirror.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("| method | sampling | Cp RMS | Cp RMS, x/c > 0.8 |\n|---|---|---|---|")
    for r in rows:
        print(f"| {r['method']} | {r['sampling'].replace('_', ' ')} | {r['cp_rms']:.3f} | "
              f"{r['cp_rms_te']:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
