#!/usr/bin/python3
"""The airfoil's recirculation bubble behind its trailing edge, SPH runs against OpenFOAM.

Usage: scripts/naca_bubble.py RUN_DIR [RUN_DIR ...] [--openfoam TIME_DIR] [--t-from T --t-to T]

The wake's weak instability at Re = 300 depends on the backflow in the near wake. This measures
it on the mean streamwise velocity over x = 5.95-9 m, y = 2-4 m (the trailing edge of
cases/naca_re300_a15.toml is at (5.93, 2.48) m), on a 1 cm grid: the area where u < 0, the x at
which that area ends, the most negative u, and the backflow sum rho u dy over u < 0 at
x = 6, 6.5 and 7 m (kg/(s m)). An SPH run's field is the mean of its frames between --t-from
and --t-to, each interpolated linearly from the fluid particles. --openfoam takes a time folder
of an OpenFOAM case (the reference's, or benchmarks/naca_reference_variants' `steady`) that holds
U and the cell centres C (`postProcess -func writeCellCentres -time T`).
"""
import argparse
import glob
import os
import sys

try:
    import h5py
    import numpy as np
    from scipy.interpolate import griddata
except ImportError as e:
    print(f"naca_bubble: {e}; apt-get install python3-h5py python3-numpy python3-scipy",
          file=sys.stderr)
    sys.exit(77)

RHO = 1000.0  # kg/m^3, the case's
STEP = 0.01  # m
GX, GY = np.meshgrid(np.arange(5.95, 9.0, STEP), np.arange(2.0, 4.0, STEP))


def bubble(u):
    """The measures of the docstring, from u on the grid."""
    rev = (u < 0) & np.isfinite(u)
    out = {"area": rev.sum() * STEP * STEP, "x_end": GX[rev].max() if rev.any() else np.nan,
           "u_min": np.nanmin(u)}
    for x in (6.0, 6.5, 7.0):
        col = u[:, np.argmin(np.abs(GX[0] - x))]
        out[f"backflow_{x:g}"] = RHO * np.nansum(np.minimum(col, 0.0)) * STEP
    return out


def sph_mean_u(run, t_from, t_to):
    acc, n = None, 0
    for fr in sorted(glob.glob(os.path.join(run, "fields", "frame_*.h5"))):
        with h5py.File(fr, "r") as f:
            if not t_from <= float(f.attrs["time"]) <= t_to:
                continue
            fluid = f["zone"][:] == 0
            xy = f["xy"][:][fluid]
            u = griddata((xy[:, 0], xy[:, 1]), f["vx"][:][fluid], (GX, GY), method="linear")
        acc = u if acc is None else acc + u
        n += 1
    if n == 0:
        sys.exit(f"naca_bubble: no frame of {run} lies in t = {t_from}-{t_to} s")
    return acc / n, n


def openfoam_u(time_dir):
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from map_openfoam_state import read_internal_field
    for name in ("C", "U"):
        if not os.path.isfile(os.path.join(time_dir, name)):
            sys.exit(f"naca_bubble: {time_dir}/{name} not found; run `postProcess -func "
                     "writeCellCentres -time T` in the case first")
    c = read_internal_field(os.path.join(time_dir, "C"), 3)
    u = read_internal_field(os.path.join(time_dir, "U"), 3)
    return griddata((c[:, 0], c[:, 1]), u[:, 0], (GX, GY), method="linear")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--openfoam", help="an OpenFOAM time folder with U and C")
    ap.add_argument("--t-from", type=float, default=180.0)
    ap.add_argument("--t-to", type=float, default=210.0)
    a = ap.parse_args()
    rows = []
    if a.openfoam:
        rows.append((f"OpenFOAM {a.openfoam}", bubble(openfoam_u(a.openfoam))))
    for run in a.runs:
        u, n = sph_mean_u(run, a.t_from, a.t_to)
        rows.append((f"{run} ({n} frames, t = {a.t_from:g}-{a.t_to:g} s)", bubble(u)))
    print("| field | u < 0 area (m²) | ends at x (m) | min u (m/s) | backflow at x = 6 / 6.5 / 7 m "
          "(kg/(s m)) |")
    print("|---|---|---|---|---|")
    for name, b in rows:
        print(f"| {name} | {b['area']:.3f} | {b['x_end']:.2f} | {b['u_min']:.4f} | "
              f"{b['backflow_6']:.2f} / {b['backflow_6.5']:.2f} / {b['backflow_7']:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
