#!/usr/bin/python3
"""The airfoil wake's shedding mode in the lift: its amplitude in windows and its growth rate.

Usage: scripts/naca_mode.py RUN_DIR [RUN_DIR ...] --t-from T --t-to T [--window 30]
       [--frequency 0.0405] [--self-test]

cl, the airfoil's lift coefficient column of probes.csv (the case's [[force]] coefficient), is
fitted in each window by least squares to a + b t + A sin(2 pi f t) + B cos(2 pi f t), at the
shedding frequency f (0.0405 Hz: OpenFOAM's limit cycle, St 0.539). The window's amplitude is
hypot(A, B), its mean cl is a. A straight line through ln(amplitude) over the windows gives the
mode's growth rate (1/s). A steady wake's particle noise has no line at f: its windows scatter
about a floor near 0.01, and a rate over them means nothing unless the amplitudes rise above it.
"""
import argparse
import math
import sys

try:
    import numpy as np
except ImportError as e:
    print(f"naca_mode: {e}; apt-get install python3-numpy", file=sys.stderr)
    sys.exit(77)

def window_fit(t, y, f):
    """Mean and amplitude of the line at f in y(t), the mean and a linear trend fitted with it."""
    w = 2.0 * math.pi * f
    tc = t - t.mean()
    a = np.column_stack([np.ones_like(t), tc, np.sin(w * t), np.cos(w * t)])
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    return coef[0], math.hypot(coef[2], coef[3])


def mode_windows(t, cl, t_from, t_to, width, f):
    rows = []
    t0 = t_from
    while t0 + width <= t_to + 1e-9:
        sel = (t >= t0) & (t < t0 + width)
        if np.count_nonzero(sel) >= 8:
            mean, amp = window_fit(t[sel], cl[sel], f)
            rows.append((t0, t0 + width, mean, amp))
        t0 += width
    return rows


def growth_rate(rows):
    """Slope of ln(amplitude) against the windows' midpoints (1/s); None below two windows."""
    if len(rows) < 2:
        return None
    mid = np.array([0.5 * (r[0] + r[1]) for r in rows])
    return float(np.polyfit(mid, np.log([r[3] for r in rows]), 1)[0])


def read_cl(run):
    a = np.genfromtxt(f"{run}/probes.csv", delimiter=",", names=True)
    return a["t"], a["airfoilcy"]


def self_test():
    # A mode growing at 0.01 1/s under a mean of 0.8, a trend and noise: the fit must find both.
    rng = np.random.default_rng(1)
    t = np.arange(0.0, 300.0, 0.1)
    cl = (0.8 + 1e-4 * t + 0.01 * np.exp(0.01 * t) * np.sin(2 * math.pi * 0.0405 * t + 0.4)
          + 0.02 * rng.standard_normal(t.size))
    rows = mode_windows(t, cl, 0.0, 300.0, 30.0, 0.0405)
    rate = growth_rate(rows)
    ok = len(rows) == 10 and abs(rate - 0.01) < 1e-3
    print(f"naca_mode self-test: {len(rows)} windows, growth {rate:.5f} 1/s (0.01 set)")
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="*")
    ap.add_argument("--t-from", type=float)
    ap.add_argument("--t-to", type=float)
    ap.add_argument("--window", type=float, default=30.0, help="s")
    ap.add_argument("--frequency", type=float, default=0.0405, help="Hz")
    ap.add_argument("--self-test", action="store_true")
    args = ap.parse_args()
    if args.self_test:
        return self_test()
    if not args.runs or args.t_from is None or args.t_to is None:
        ap.error("give RUN_DIR(s), --t-from and --t-to (or --self-test)")
    for run in args.runs:
        t, cl = read_cl(run)
        t_to = min(args.t_to, float(t[-1]))
        rows = mode_windows(t, cl, args.t_from, t_to, args.window, args.frequency)
        print(f"{run}: the {args.frequency} Hz line of cl in {args.window:g} s windows")
        print("| t (s) | mean cl | amplitude |\n|---|---|---|")
        for r in rows:
            print(f"| {r[0]:g}-{r[1]:g} | {r[2]:.4f} | {r[3]:.4f} |")
        rate = growth_rate(rows)
        print(f"growth rate: {rate:+.4f} 1/s" if rate is not None else "growth rate: too few windows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
