#!/usr/bin/python3
"""Set the Turek-Hron bar of a checkpoint moving in one of its cantilever bending modes.

Usage: scripts/bar_mode_kick.py CHECKPOINT_H5 [--mode 2] [--tip-velocity 0.02]

FSI2's flutter is the bar's second bending mode, driven by the flow. Its frequency is short of
the reference's; whether the SPH's added mass is the cause can be measured in still water, where
the bar's wet frequency from potential flow is known (scripts/turek_hron_added_mass.py: 1.517 Hz
for mode 2, 0.217 Hz for mode 1, with Euler-Bernoulli stiffness). A step load excites mode 1
mostly, and a short window cannot separate the two. This gives the bar's free part (x beyond
the root on the cylinder, 0.19 <= y <= 0.21 m) the velocity vy = V phi_n(x - x_root) of the
Euler-Bernoulli mode n (tip value 1), V the tip velocity (m/s), on a checkpoint at rest. The
bar then rings down in mode n; the tip's crossings of uy = 0 give its wet frequency. The
checkpoint is changed in place: copy the run's folder first. The structure's state is the flat
vector of src/fem/structure.cpp (x, y, vx, vy, fint_x, fint_y per node; 4 values per element;
ax, ay per node), for FSI2's 360-element bar and its rigid bodies.
"""
import argparse
import os
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:
    print(f"bar_mode_kick: {e}; apt-get install python3-h5py python3-numpy", file=sys.stderr)
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from turek_hron_added_mass import LENGTH, X_ROOT, mode_shape  # noqa: E402

ELEMENTS = 360  # cases/turek_hron_fsi2.toml: nx = 90, ny = 4, the only body with elements


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--mode", type=int, default=2, choices=[1, 2, 3, 4])
    ap.add_argument("--tip-velocity", type=float, default=0.02, help="m/s")
    args = ap.parse_args()
    if not os.path.isfile(args.checkpoint):
        sys.exit(f"bar_mode_kick: {args.checkpoint} not found; write one with "
                 "`ghostfsi run CASE --set time.t_end=1e-6 --out DIR` first")
    with h5py.File(args.checkpoint, "r+") as f:
        s = f["structure_state"][:]
        n = (len(s) - 4 * ELEMENTS) // 8
        if 8 * n + 4 * ELEMENTS != len(s):
            sys.exit(f"bar_mode_kick: {args.checkpoint}: a structure state of {len(s)} values is "
                     f"not FSI2's (8 per node and 4 for each of {ELEMENTS} elements)")
        x, y = s[:n], s[n:2 * n]
        bar = (x > X_ROOT) & (x <= X_ROOT + LENGTH + 1e-9) & (y >= 0.19 - 1e-9) & (y <= 0.21 + 1e-9)
        s[3 * n:4 * n][bar] = args.tip_velocity * mode_shape(args.mode, x[bar] - X_ROOT)
        f["structure_state"][:] = s
        print(f"bar_mode_kick: {bar.sum()} bar nodes of {args.checkpoint} (t = {f.attrs['t']:g} s) "
              f"move in mode {args.mode}, tip vy {args.tip_velocity:g} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
