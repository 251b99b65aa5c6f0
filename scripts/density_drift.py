#!/usr/bin/python3
"""How far the density of (6) has drifted from the particles' own arrangement, frame by frame.

Usage: scripts/density_drift.py RUN_DIR --dx DX [--h-over-dx 1.3] [--rho0 R] [--frames N]
                                [--bins X0,X1,X2,...] [--periodic LX,LY]
       scripts/density_drift.py --self-test

For each fluid particle (zone 0) whose support is full, it compares the density the run carries,
rho_i from the continuity equation (6), with the kernel sum sum_j m_j W_ij of the cubic spline at
h = h_over_dx dx, m = rho0 dx^2 (the lattice mass). "Full" means a Shepard sum sum_j m_j / rho_j
W_ij of at least 0.95, which leaves out particles near a wall or a free surface, whose sums the
ghosts or nothing would complete. It prints the mean and spread of (rho_i - sum_j m_j W_ij) / rho0
over all of them, or in the x bins given, and the mean pressure. Without the displacement (12)
the two agree to a few 1e-4; README, "At Re = 1000", has what (12) does to them. --periodic wraps
the distances for a periodic box of that size.
"""
import argparse
import os
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # plain python3 on Debian lacks them
    print(f"density_drift.py: {e}; run it with /usr/bin/python3 (python3-numpy, python3-h5py)",
          file=sys.stderr)
    sys.exit(77 if "--self-test" in sys.argv else 1)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from naca_plot import cubic_spline_w, frame_files  # noqa: E402  (the kernel and frames, once)

# A Shepard sum this large is a support that no wall or free surface cuts; a 0.2 dx jitter of the
# lattice keeps its particles above it (0.97 dropped 50 of the Taylor-Green box's 10 000).
FULL_SUPPORT = 0.95


def sums(xy, rho, mass, h, periodic, chunk=400):
    """Kernel sum and Shepard sum at every particle, neighbours sought in a band of x."""
    n = len(xy)
    ks, shepard = np.zeros(n), np.zeros(n)
    support = 2.0 * h
    order = np.argsort(xy[:, 0])
    xs = xy[order, 0]
    for a in range(0, n, chunk):
        i = np.arange(a, min(a + chunk, n))
        if periodic is None:
            lo = np.searchsorted(xs, xy[i, 0].min() - support)
            hi = np.searchsorted(xs, xy[i, 0].max() + support)
            j = order[lo:hi]
        else:
            j = np.arange(n)
        d = xy[i, None, :] - xy[None, j, :]
        if periodic is not None:
            d -= np.round(d / periodic) * periodic
        w = cubic_spline_w(np.sqrt((d**2).sum(-1)), h)
        ks[i] = mass * w.sum(1)
        shepard[i] = (w * (mass / rho[j])).sum(1)
    return ks, shepard


def self_test():
    """A jittered periodic box whose densities are its kernel sums less 1 %, and an open cloud."""
    rng = np.random.default_rng(3)
    dx, h, n = 0.05, 0.065, 20
    g = (np.arange(n) + 0.5) * dx
    xy = np.stack(np.meshgrid(g, g), -1).reshape(-1, 2) + 0.2 * dx * (rng.random((n * n, 2)) - 0.5)
    box = np.array([1.0, 1.0])
    xy %= box
    mass = dx * dx
    ks, _ = sums(xy, np.ones(len(xy)), mass, h, box)
    rho = ks - 0.01
    ks2, shepard = sums(xy, rho, mass, h, box)
    drift = rho - ks2
    assert np.allclose(ks2, ks, rtol=0, atol=1e-14), "the kernel sum depends on the densities"
    assert abs(drift.mean() + 0.01) < 1e-12 and drift.std() < 1e-12, drift
    assert (shepard >= FULL_SUPPORT).all(), shepard.min()
    # The same cloud without the wrap: its edge rows have a cut support and are left out.
    _, shepard_open = sums(xy, rho, mass, h, None)
    edge = (xy.min(1) < dx) | (xy.max(1) > 1.0 - dx)
    assert (shepard_open[edge] < FULL_SUPPORT).all()
    assert (shepard_open[~edge] >= FULL_SUPPORT).mean() > 0.9
    print("density_drift.py self-test passed")


def main():
    if "--self-test" in sys.argv:
        self_test()
        return
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--dx", type=float, required=True, help="the case's initial spacing, m")
    ap.add_argument("--h-over-dx", type=float, default=1.3)
    ap.add_argument("--rho0", type=float, default=1000.0, help="kg/m^3")
    ap.add_argument("--frames", type=int, default=1, help="the last N frames")
    ap.add_argument("--bins", default=None, help="x edges, m, comma-separated")
    ap.add_argument("--periodic", default=None, help="LX,LY of a periodic box, m")
    a = ap.parse_args()
    frames = frame_files(a.run_dir)
    if not frames:
        sys.exit(f"density_drift.py: no frames in {a.run_dir}/fields")
    h = a.h_over_dx * a.dx
    mass = a.rho0 * a.dx * a.dx
    periodic = None if a.periodic is None else np.array([float(v) for v in a.periodic.split(",")])
    edges = None if a.bins is None else [float(v) for v in a.bins.split(",")]
    for path in frames[-a.frames:]:
        with h5py.File(path, "r") as f:
            fluid = f["zone"][:] == 0
            xy, rho, p = f["xy"][:][fluid], f["rho"][:][fluid], f["p"][:][fluid]
            t = f.attrs.get("time", float("nan"))
        ks, shepard = sums(xy, rho, mass, h, periodic)
        full = shepard >= FULL_SUPPORT
        drift = (rho - ks) / a.rho0
        print(f"{os.path.basename(path)}  t = {t:.4g} s  {full.sum()} of {len(xy)} particles with a full support")
        ranges = [(-np.inf, np.inf)] if edges is None else list(zip(edges[:-1], edges[1:]))
        for x0, x1 in ranges:
            s = full & (xy[:, 0] >= x0) & (xy[:, 0] < x1)
            if not s.any():
                continue
            print(f"  x {x0:g} to {x1:g} m: {s.sum():6d} particles, (rho - sum m W)/rho0 mean {drift[s].mean():+.5f}"
                  f" std {drift[s].std():.5f}, mean p {p[s].mean():.4g} Pa")


if __name__ == "__main__":
    main()
