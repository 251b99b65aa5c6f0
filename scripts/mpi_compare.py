#!/usr/bin/python3
"""Compares two GhostFSI output folders (an MPI run against a serial one, or a restarted run
against an uninterrupted one): summary.json numbers, probes.csv columns and the last fields
frame, particles matched by id. Prints the largest relative differences; exits 1 when one
exceeds --tol (relative to each quantity's largest magnitude).

usage: scripts/mpi_compare.py A B [--tol 1e-10] [--skip KEY ...]
Needs Debian's python3-numpy and python3-h5py (exits 77 without them)."""
import argparse, csv, json, math, sys
try:
    import h5py
    import numpy as np
except ImportError:
    sys.exit(77)

# Timings and run facts, not results: wall_seconds, the passes' seconds_*, the rate, re-cuts.
IGNORED = {"wall_seconds", "threads", "ranks", "case", "status", "particle_steps_per_second",
           "rebalances"}


def rel(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    scale = max(np.max(np.abs(b)) if b.size else 0.0, 1e-300)
    return float(np.max(np.abs(a - b)) / scale) if a.size else 0.0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--tol", type=float, default=1e-10)
    p.add_argument("--skip", nargs="*", default=[])
    args = p.parse_args()
    worst = []
    sa = json.load(open(f"{args.a}/summary.json"))
    sb = json.load(open(f"{args.b}/summary.json"))
    for k, v in sb.items():
        if (k in IGNORED or k.startswith("seconds_") or k in args.skip
                or not isinstance(v, (int, float))):
            continue
        if k not in sa:
            print(f"summary: {k} missing in {args.a}")
            worst.append((math.inf, f"summary {k}"))
            continue
        if isinstance(v, float) and math.isnan(v) and math.isnan(sa[k]):
            continue
        worst.append((rel([sa[k]], [v]), f"summary {k}"))
    ra = list(csv.reader(open(f"{args.a}/probes.csv")))
    rb = list(csv.reader(open(f"{args.b}/probes.csv")))
    if ra[0] != rb[0] or len(ra) != len(rb):
        print(f"probes.csv: columns or rows differ ({len(ra)} vs {len(rb)} rows)")
        worst.append((math.inf, "probes.csv shape"))
    else:
        xa = np.array(ra[1:], float)
        xb = np.array(rb[1:], float)
        cols = {name: c for c, name in enumerate(rb[0])}
        pairs = {"vx": "vy", "vy": "vx", "ux": "uy", "uy": "ux", "fx": "fy", "fy": "fx"}
        for c, name in enumerate(rb[0]):
            if name in args.skip:
                continue
            # A vector's components against the vector's size: a component that is zero by
            # symmetry (1e-16) is not compared with itself.
            stem, _, comp = name.rpartition(".")
            other = cols.get(f"{stem}.{pairs.get(comp, '')}")
            scale = np.max(np.abs(xb[:, c]))
            if other is not None:
                scale = max(scale, np.max(np.abs(xb[:, other])))
            d = np.max(np.abs(xa[:, c] - xb[:, c])) / max(scale, 1e-300) if len(xb) else 0.0
            worst.append((float(d), f"probes {name}"))
    fa, fb = h5py.File(f"{args.a}/fields.h5"), h5py.File(f"{args.b}/fields.h5")
    last = sorted(k for k in fb.keys() if k.startswith("frame_"))[-1]
    ga, gb = fa[last], fb[last]
    ia, ib = np.argsort(ga["id"][()]), np.argsort(gb["id"][()])
    if not np.array_equal(ga["id"][()][ia], gb["id"][()][ib]):
        print(f"{last}: particle ids differ")
        worst.append((math.inf, "fields ids"))
    else:
        for name in ("xy", "rho", "p"):
            worst.append((rel(ga[name][()][ia], gb[name][()][ib]), f"fields {last}/{name}"))
        speed = np.hypot(gb["vx"][()], gb["vy"][()]).max()
        for name in ("vx", "vy"):
            d = np.abs(ga[name][()][ia] - gb[name][()][ib]).max() / max(speed, 1e-300)
            worst.append((float(d), f"fields {last}/{name} (of max |v|)"))
        if "structure" in gb:
            for name in ("ux", "uy", "vx", "vy", "sxx", "segment_fx", "segment_fy"):
                if name in gb["structure"]:
                    worst.append((rel(ga["structure"][name][()], gb["structure"][name][()]),
                                  f"fields {last}/structure/{name}"))
    worst.sort(reverse=True)
    for d, what in worst[:8]:
        print(f"{d:10.3g}  {what}")
    bad = [w for w in worst if not w[0] <= args.tol]
    print(f"{len(worst)} quantities compared, largest relative difference {worst[0][0]:.3g}"
          f" ({worst[0][1]}); tolerance {args.tol:g}: {'FAIL' if bad else 'ok'}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
