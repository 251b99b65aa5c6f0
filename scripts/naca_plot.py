#!/usr/bin/python3
"""Airfoil post-processing of a GhostFSI run (section 7.2): force coefficients, Strouhal
number, the time-averaged pressure coefficient on both surfaces, and the comparison with the
OpenFOAM reference in shared/reference/naca (see its README).

    scripts/naca_plot.py OUT_DIR [--body airfoil] [--U 0.15] [--chord 2] [--alpha 15] ...
    scripts/naca_plot.py --self-test      # synthetic run and reference, checks the numbers

Inputs (in OUT_DIR):
  probes.csv            columns t, BODY.fx, BODY.fy: force of the fluid on the body, N per m
                        of depth. With the flow in +x, lift is along (-sin, cos) of the flow
                        direction, i.e. +y: cl = fy / (q c), cd = fx / (q c), q = rho U^2 / 2.
  fields/frame_*.h5     attribute time; structure/xy (node positions), structure/segments
                        (n_seg x 2 node ids, the body on the left of a -> b, so the outward
                        normal is (dy, -dx) / L), structure/segment_body, structure/segment_fx,
                        structure/segment_fy (force of the fluid on each segment, N/m); xy, p of
                        the particles for the pressure sampled in the fluid next to the wall.

Outputs (in OUT_DIR/naca or --out): forces.csv, cp.csv, metrics.csv, metrics.json, forces.png,
cp.png, profiles.csv and profiles.png (time-mean u along x = 5, 7, 9 m against the reference's
line samples, RMS relative to U in the metrics), fields_tTIME.png (speed and Cp contours of the
last frame, interpolated onto a grid with the walls drawn, like Figs. 14-17); the metrics are
printed too.

Means are taken over whole shedding periods: the period comes from the spectrum of cl after
--t-from, and the window is the largest whole number of periods that ends at the last sample.
The surface pressure of a segment is p = -F.n / L (its normal force per length; the viscous
traction is tangential to first order), Cp = (p - p_ref) / q with p_ref the inlet static
pressure (--p-ref: a number in Pa, or the name of a probe whose .p column is averaged over the
same window).
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import sys
import tempfile

try:
    import numpy as np
except ImportError as e:  # ctest treats 77 as skipped
    print(f"naca_plot: {e}; apt-get install python3-numpy", file=sys.stderr)
    sys.exit(77)

# The shared reference beside the checkout (../shared/reference/naca), as the README says.
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REFERENCE = os.path.join(ROOT, "..", "shared", "reference", "naca")


# ---- NACA 4-digit, eqs. (32)-(34), closed trailing edge (as src/geometry/naca.cpp) --------

def naca_camber(m, p, x):  # (32)
    x = np.asarray(x, dtype=float)
    if m == 0.0:
        return np.zeros_like(x)
    return np.where(x <= p, m * (2 * p * x - x * x) / p**2,
                    m * (2 * p * (x - 1) + 1 - x * x) / (1 - p)**2)


def naca_camber_slope(m, p, x):  # d(32)/dx
    x = np.asarray(x, dtype=float)
    if m == 0.0:
        return np.zeros_like(x)
    return np.where(x <= p, 2 * m * (p - x) / p**2, 2 * m * (p - x) / (1 - p)**2)


def naca_thickness(t, x):  # (33), closed-edge coefficients 0.2843, -0.1036
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    return 5 * t * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x**2 + 0.2843 * x**3
                    - 0.1036 * x**4)


def naca_surface(m, p, t, x, upper):  # (34), chord units
    yc, phi, yt = naca_camber(m, p, x), np.arctan(naca_camber_slope(m, p, x)), naca_thickness(t, x)
    s = 1.0 if upper else -1.0
    return x - s * yt * np.sin(phi), yc + s * yt * np.cos(phi)


class Frame:
    """Chord frame of the placed profile: leading edge le, chord c, angle of attack alpha
    (positive nose up for a flow in +x: the profile is turned clockwise about le)."""

    def __init__(self, le, chord, alpha_deg):
        self.le, self.c, self.a = np.asarray(le, float), chord, math.radians(alpha_deg)

    def to_local(self, x, y):
        dx, dy = np.asarray(x) - self.le[0], np.asarray(y) - self.le[1]
        ca, sa = math.cos(self.a), math.sin(self.a)
        return (dx * ca - dy * sa) / self.c, (dx * sa + dy * ca) / self.c

    def to_global(self, X, Y):
        ca, sa = math.cos(self.a), math.sin(self.a)
        X, Y = self.c * np.asarray(X), self.c * np.asarray(Y)
        return self.le[0] + X * ca + Y * sa, self.le[1] - X * sa + Y * ca


# ---- forces ----------------------------------------------------------------------------

def read_csv_columns(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r]
    head = [h.strip() for h in rows[0]]
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(head)}


def dominant_frequency(t, y):
    """Frequency of the strongest spectral peak of y(t) (mean removed, Hann window), refined by
    a parabola through the log-magnitudes around the peak bin. None if no peak is resolved."""
    n = max(256, 4 * len(t))
    tu = np.linspace(t[0], t[-1], n)
    yu = np.interp(tu, t, y)
    yu = (yu - np.polyval(np.polyfit(tu, yu, 1), tu)) * np.hanning(n)  # drift is no peak
    pad = 8 * n  # zero padding: a finer frequency grid for the peak
    mag = np.abs(np.fft.rfft(yu, pad))
    freq = np.fft.rfftfreq(pad, tu[1] - tu[0])
    # A peak needs at least about 1.5 periods in the window to be more than the trend.
    lo = int(np.searchsorted(freq, 1.5 / (t[-1] - t[0])))
    if lo >= len(mag) - 2:
        return None
    k = lo + int(np.argmax(mag[lo:]))
    if k <= lo or k >= len(mag) - 1 or mag[k] <= 0:
        return None
    a, b, c = np.log(mag[k - 1:k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return float((k + shift) * (freq[1] - freq[0]))


def window_mean(t, y, t0, t1):
    """Time average of the sampled y(t) over [t0, t1] (trapezoids, ends interpolated)."""
    inside = (t > t0) & (t < t1)
    tt = np.concatenate([[t0], t[inside], [t1]])
    yy = np.concatenate([[np.interp(t0, t, y)], y[inside], [np.interp(t1, t, y)]])
    return float(np.trapz(yy, tt) / (t1 - t0))


def moving_average(t, y, width):
    """Centred moving average over a time window `width` (samples within width/2 either side),
    as [[analysis.oscillation]] smooth does; width 0 returns y."""
    if width <= 0:
        return y
    c = np.concatenate([[0.0], np.cumsum(y)])
    lo = np.searchsorted(t, t - 0.5 * width, side="left")
    hi = np.searchsorted(t, t + 0.5 * width, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


def force_statistics(t, cl, cd, t_from, t_to=None, smooth=0.0):
    """Means over whole periods of cl after t_from (or up to t_to), the period and Strouhal;
    the period from the spectrum of cl averaged over `smooth` seconds (particle noise off)."""
    t_to = t[-1] if t_to is None else t_to
    sel = (t >= t_from) & (t <= t_to)
    if sel.sum() < 8:
        raise SystemExit(f"fewer than 8 force samples in [{t_from}, {t_to}] s")
    ts, ls, ds = t[sel], cl[sel], cd[sel]
    f = dominant_frequency(ts, moving_average(ts, ls, smooth))
    periods = 0 if f is None else int(math.floor((ts[-1] - ts[0]) * f + 1e-9))
    t1 = ts[-1]
    t0 = t1 - periods / f if periods >= 1 else ts[0]
    w = (ts >= t0) & (ts <= t1)
    return {
        "t0": t0, "t1": t1, "periods": periods,
        "frequency_hz": f if periods >= 1 else float("nan"),
        "cl_mean": window_mean(ts, ls, t0, t1), "cd_mean": window_mean(ts, ds, t0, t1),
        "cl_min": float(ls[w].min()), "cl_max": float(ls[w].max()),
        "cd_min": float(ds[w].min()), "cd_max": float(ds[w].max()),
        "cl_rms_fluct": float(np.std(ls[w])), "cd_rms_fluct": float(np.std(ds[w])),
    }


# ---- surface pressure ------------------------------------------------------------------

def frame_files(out):
    return sorted(glob.glob(os.path.join(out, "fields", "frame_*.h5")))


def cubic_spline_w(r, h):  # 2-D normalisation; Shepard sums do not need it, but no harm
    q = r / h
    w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q)**3, 0.0))
    return w * 10.0 / (7.0 * math.pi * h * h)


def estimate_dx(xy, rng):
    """Median nearest-neighbour distance of 100 random particles: the lattice spacing."""
    if len(xy) < 2:
        return float("nan")
    idx = rng.choice(len(xy), size=min(100, len(xy)), replace=False)
    d = []
    for i in idx:
        r2 = np.sum((xy - xy[i])**2, axis=1)
        r2[i] = np.inf
        d.append(math.sqrt(r2.min()))
    return float(np.median(d))


def shepard(xy, p, points, h):
    """Kernel (Shepard) average of the particle values p (n, or n x k) at each point; nan with
    no neighbour."""
    cell = 2 * h
    keys = np.floor(xy / cell).astype(np.int64)
    order = np.lexsort((keys[:, 1], keys[:, 0]))
    k_sorted = keys[order]
    out = np.full((len(points),) + np.shape(p)[1:], np.nan)
    uniq, start = np.unique(k_sorted, axis=0, return_index=True)
    table = {tuple(u): (s, e) for u, s, e in zip(uniq, start, list(start[1:]) + [len(order)])}
    for n, pt in enumerate(points):
        ci, cj = np.floor(pt / cell).astype(np.int64)
        ids = [order[s:e] for di in (-1, 0, 1) for dj in (-1, 0, 1)
               for s, e in [table.get((ci + di, cj + dj), (0, 0))]]
        ids = np.concatenate(ids) if ids else np.array([], dtype=int)
        if len(ids) == 0:
            continue
        w = cubic_spline_w(np.hypot(*(xy[ids] - pt).T), h)
        if w.sum() > 0:
            out[n] = np.dot(w, p[ids]) / w.sum()
    return out


def pick_body(segments, xy, seg_body, frame):
    """The body whose segment midpoints lie closest to the mid-chord point, on average."""
    mid = 0.5 * (xy[segments[:, 0]] + xy[segments[:, 1]])
    target = np.array(frame.to_global(0.5, 0.0))
    best, best_d = None, np.inf
    for b in np.unique(seg_body):
        d = np.mean(np.hypot(*(mid[seg_body == b] - target).T))
        if d < best_d:
            best, best_d = int(b), d
    return best


def surface_pressure(out, frame, t0, t1, body_index=None, fluid_offset=None, h_over_dx=1.3):
    """Time-averaged segment pressure -F.n/L (and the fluid pressure sampled `fluid_offset`
    dx outside each segment midpoint, if given) over the frames with t0 <= time <= t1."""
    import h5py
    acc_force, acc_fluid, n_fluid, used = None, None, None, []
    geo = None
    rng = np.random.default_rng(1)
    for path in frame_files(out):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
            if t < t0 - 1e-12 or t > t1 + 1e-12 or "structure/segment_fx" not in f:
                continue
            xy = f["structure/xy"][:]
            seg = f["structure/segments"][:].astype(int).reshape(-1, 2)
            sb = f["structure/segment_body"][:].astype(int)
            if body_index is None:
                body_index = pick_body(seg, xy, sb, frame)
            sel = sb == body_index
            s = seg[sel]
            a, b = xy[s[:, 0]], xy[s[:, 1]]
            d = b - a
            length = np.hypot(d[:, 0], d[:, 1])
            normal = np.stack([d[:, 1], -d[:, 0]], axis=1) / length[:, None]
            fx, fy = f["structure/segment_fx"][:][sel], f["structure/segment_fy"][:][sel]
            p_force = -(fx * normal[:, 0] + fy * normal[:, 1]) / length
            mid = 0.5 * (a + b)
            if geo is None:
                geo = (mid, normal, length)
                acc_force = np.zeros(len(mid))
                acc_fluid, n_fluid = np.zeros(len(mid)), np.zeros(len(mid))
            acc_force += p_force
            if fluid_offset is not None and "xy" in f and len(f["xy"]) > 0:
                pxy, pp = f["xy"][:], f["p"][:]
                dx = estimate_dx(pxy, rng)
                pf = shepard(pxy, pp, mid + fluid_offset * dx * normal, h_over_dx * dx)
                ok = np.isfinite(pf)
                acc_fluid[ok] += pf[ok]
                n_fluid[ok] += 1
            used.append(t)
    if not used:
        return None
    mid, normal, length = geo
    X, Y = frame.to_local(mid[:, 0], mid[:, 1])
    res = {"x_over_c": X, "y_over_c": Y, "mid": mid, "length": length, "frames": used,
           "body_index": body_index, "p_force": acc_force / len(used)}
    res["p_fluid"] = (np.where(n_fluid > 0, acc_fluid / np.maximum(n_fluid, 1), np.nan)
                      if fluid_offset is not None else None)
    return res


def upper_flags(m, p, X, Y):
    """Upper surface: the segment midpoint lies above the camber line in the chord frame."""
    return (Y > naca_camber(m, p, np.clip(X, 0, 1))).astype(int)


# ---- reference -------------------------------------------------------------------------

def read_reference(ref):
    """Forces summary, force history and surface Cp of the OpenFOAM reference."""
    out = {}
    summary = open(os.path.join(ref, "forces_summary.txt")).read()
    for key, name in (("Cl", "cl"), ("Cd", "cd")):
        m = re.search(rf"^{key}\s+mean\s+([-\d.eE+]+)", summary, re.M)
        out[name] = float(m.group(1))
    m = re.search(r"St = f c/U = ([-\d.eE+]+)", summary)
    out["st"] = float(m.group(1)) if m else float("nan")
    m = re.search(r"averaging window t = ([\d.]+) \.\. ([\d.]+)", summary)
    out["window"] = (float(m.group(1)), float(m.group(2))) if m else None
    hist = np.loadtxt(os.path.join(ref, "forceCoeffs_history.dat"), comments="#")
    out["history"] = {"t": hist[:, 0], "cd": hist[:, 1], "cl": hist[:, 2]}
    cp_path = os.path.join(ref, "cp_surface.dat")
    head = open(cp_path).read()
    m = re.search(r"p_inlet_kin[^)]*\)\s*=\s*([-\d.eE+]+)\s*;\s*U\s*=\s*([-\d.eE+]+)", head)
    p_in, U = float(m.group(1)), float(m.group(2))
    d = np.loadtxt(cp_path, comments="#")
    # Columns: x/c, upper, x, y, p_kin, Cp_outletRef, Cp_inletRef, pMean_kin, CpMean_outletRef.
    out["cp"] = {"x_over_c": d[:, 0], "upper": d[:, 1].astype(int), "x": d[:, 2], "y": d[:, 3],
                 "cp_t_end": d[:, 6], "cp_mean": (d[:, 7] - p_in) / (0.5 * U * U)}
    return out


def pressure_force_coefficients(x, y, cp, chord):
    """(cd, cl) of the pressure alone, -(sum of Cp n ds) / c, over surface stations in the order
    of a closed loop, each standing for the surface between the half-way points to its two
    neighbours; n is the outward normal whichever way the loop runs."""
    P = np.stack([x, y], 1)
    t = 0.5 * (np.roll(P, -1, 0) - np.roll(P, 1, 0))
    area = 0.5 * np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1])
    n = np.stack([t[:, 1], -t[:, 0]], 1) * (1.0 if area > 0 else -1.0)
    c = -(cp[:, None] * n).sum(0) / chord
    return float(c[0]), float(c[1])


def cp_rms(x_ours, up_ours, cp_ours, ref_cp, key, x_min=None):
    """RMS of (ours interpolated at the reference stations - reference), per surface."""
    err = []
    for up in (0, 1):
        o = (up_ours == up) & np.isfinite(cp_ours)
        if o.sum() < 2:
            continue
        xs, cs = x_ours[o], cp_ours[o]
        order = np.argsort(xs)
        xs, cs = xs[order], cs[order]
        r = (ref_cp["upper"] == up) & (ref_cp["x_over_c"] >= xs[0]) & (ref_cp["x_over_c"] <= xs[-1])
        if x_min is not None:
            r &= ref_cp["x_over_c"] > x_min
        err.append(np.interp(ref_cp["x_over_c"][r], xs, cs) - ref_cp[key][r])
    e = np.concatenate(err) if err else np.array([])
    return float(math.sqrt(np.mean(e**2))) if len(e) else float("nan")


# ---- flow fields (Figs. 14-17) and mean velocity profiles --------------------------------

def frames_in(out, t0, t1):
    """(time, path) of the frames with t0 <= time <= t1."""
    import h5py
    found = []
    for path in frame_files(out):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
        if t0 - 1e-12 <= t <= t1 + 1e-12:
            found.append((t, path))
    return found


def mean_velocity_profiles(out, t0, t1, xs, y0, y1, dy, h_over_dx=1.3):
    """Time mean of the Shepard-interpolated (u, v) along the vertical lines x = xs, over the
    frames in [t0, t1]: {x: (y, u, v)} and the frame count."""
    import h5py
    ys = np.arange(y0 + 0.5 * dy, y1, dy)
    acc = {x: np.zeros((len(ys), 2)) for x in xs}
    cnt = {x: np.zeros(len(ys)) for x in xs}
    rng = np.random.default_rng(1)
    frames = frames_in(out, t0, t1)
    for _, path in frames:
        with h5py.File(path, "r") as f:
            if "xy" not in f or len(f["xy"]) == 0:
                continue
            pxy, v = f["xy"][:], np.stack([f["vx"][:], f["vy"][:]], 1)
        h = h_over_dx * estimate_dx(pxy, rng)
        for x in xs:
            uv = shepard(pxy, v, np.stack([np.full(len(ys), x), ys], 1), h)
            ok = np.all(np.isfinite(uv), axis=1)
            acc[x][ok] += uv[ok]
            cnt[x][ok] += 1
    prof = {}
    for x in xs:
        m = cnt[x] > 0
        uv = np.full((len(ys), 2), np.nan)
        uv[m] = acc[x][m] / cnt[x][m][:, None]
        prof[x] = (ys, uv[:, 0], uv[:, 1])
    return prof, len(frames)


def read_reference_line(ref, x):
    """OpenFOAM line sample lines/x{X}_U_UMean.xy: y and the time-mean (u, v); None if absent."""
    path = os.path.join(ref, "lines", f"x{x:g}_U_UMean.xy".replace(".", "p", 1)
                        if float(x) != int(x) else f"x{int(x)}_U_UMean.xy")
    if not os.path.exists(path):
        return None
    d = np.loadtxt(path)
    return d[:, 1], d[:, 6], d[:, 7]  # columns x y z Ux Uy Uz UMeanx UMeany UMeanz


def profile_rms(ys, u, ref_line, U):
    """RMS of (ours - reference) mean u along the line, relative to U, where both exist."""
    ry, ru, _ = ref_line
    ok = np.isfinite(u) & (ys >= ry.min()) & (ys <= ry.max())
    if ok.sum() < 2:
        return float("nan")
    return float(math.sqrt(np.mean((u[ok] - np.interp(ys[ok], ry, ru))**2)) / U)


def field_on_grid(path, box, spacing, h_over_dx=1.3):
    """Speed and pressure of a frame on a grid over box = (x0, x1, y0, y1), Shepard-averaged
    from the particles; the structure's segments for drawing."""
    import h5py
    with h5py.File(path, "r") as f:
        t = float(f.attrs["time"])
        pxy, p = f["xy"][:], f["p"][:]
        v = np.stack([f["vx"][:], f["vy"][:], p], 1)
        segs = None
        if "structure/segments" in f:
            sxy = f["structure/xy"][:]
            seg = f["structure/segments"][:].astype(int).reshape(-1, 2)
            segs = np.stack([sxy[seg[:, 0]], sxy[seg[:, 1]]], 1)
    gx = np.arange(box[0] + 0.5 * spacing, box[1], spacing)
    gy = np.arange(box[2] + 0.5 * spacing, box[3], spacing)
    X, Y = np.meshgrid(gx, gy)
    h = h_over_dx * estimate_dx(pxy, np.random.default_rng(1))
    vals = shepard(pxy, v, np.stack([X.ravel(), Y.ravel()], 1), h).reshape(X.shape + (3,))
    return t, X, Y, np.hypot(vals[..., 0], vals[..., 1]), vals[..., 2], segs


def plot_fields(dest, path, box, spacing, q, p_ref):
    """Figs. 14-17: speed and Cp contours of one frame with the walls drawn on top."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    t, X, Y, speed, p, segs = field_on_grid(path, box, spacing)
    fig, ax = plt.subplots(2, 1, figsize=(9, 7.5))
    for a, z, name in ((ax[0], speed, "|v| (m/s)"), (ax[1], (p - p_ref) / q, "Cp")):
        cs = a.contourf(X, Y, np.ma.masked_invalid(z), levels=24, cmap="jet")
        fig.colorbar(cs, ax=a, label=name)
        if segs is not None:
            a.add_collection(LineCollection(segs, colors="k", linewidths=0.8))
        a.set_aspect("equal")
        a.set_xlim(box[0], box[1])
        a.set_ylim(box[2], box[3])
        a.set_ylabel("y (m)")
    ax[1].set_xlabel("x (m)")
    ax[0].set_title(f"t = {t:.4g} s")
    fig.tight_layout()
    name = os.path.join(dest, f"fields_t{t:08.2f}.png")
    fig.savefig(name, dpi=110)
    plt.close(fig)
    return name


def plot_profiles(dest, prof, ref_lines, U):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(prof), figsize=(3.2 * len(prof), 4.5), sharey=True)
    ax = np.atleast_1d(ax)
    for a, (x, (ys, u, _)) in zip(ax, prof.items()):
        a.plot(u / U, ys, "C0-", label="GhostFSI")
        if ref_lines.get(x) is not None:
            ry, ru, _ = ref_lines[x]
            a.plot(ru / U, ry, "k--", lw=0.8, label="OpenFOAM")
        a.set_title(f"x = {x:g} m")
        a.set_xlabel("mean u / U")
    ax[0].set_ylabel("y (m)")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(dest, "profiles.png"), dpi=130)
    plt.close(fig)


# ---- the analysis ----------------------------------------------------------------------

def analyse(args):
    out = args.out_dir
    dest = args.dest or os.path.join(out, "naca")
    os.makedirs(dest, exist_ok=True)
    q = 0.5 * args.rho * args.U**2
    frame = Frame(args.le, args.chord, args.alpha)
    m, p, t = int(args.code[0]) / 100, int(args.code[1]) / 10, int(args.code[2:]) / 100
    metrics = {"q_pa": q}

    pr = read_csv_columns(os.path.join(out, "probes.csv"))
    fxk, fyk = f"{args.body}.fx", f"{args.body}.fy"
    if fxk not in pr or fyk not in pr:
        raise SystemExit(f"probes.csv has no {fxk} / {fyk}; columns: {', '.join(pr)}")
    tt, cl, cd = pr["t"], pr[fyk] / (q * args.chord), pr[fxk] / (q * args.chord)
    with open(os.path.join(dest, "forces.csv"), "w") as f:
        f.write("t,cl,cd\n")
        for row in zip(tt, cl, cd):
            f.write("{:.9g},{:.9g},{:.9g}\n".format(*row))
    st = force_statistics(tt, cl, cd, args.t_from, args.t_to, args.smooth)
    metrics.update(st)
    # The pressure and viscous parts over the same window, where probes.csv has them: the
    # pressure part is what the reference's mean Cp can be checked against (cl_pressure_ref).
    for part in ("pressure", "viscous"):
        kx, ky = f"{args.body}.fx_{part}", f"{args.body}.fy_{part}"
        if kx in pr and ky in pr:
            metrics[f"cl_{part}"] = window_mean(tt, pr[ky] / (q * args.chord), st["t0"], st["t1"])
            metrics[f"cd_{part}"] = window_mean(tt, pr[kx] / (q * args.chord), st["t0"], st["t1"])
    metrics["strouhal"] = st["frequency_hz"] * args.chord / args.U

    # p_ref: a number, or a probe's pressure averaged over the same window.
    p_ref = 0.0
    if args.p_ref is not None:
        try:
            p_ref = float(args.p_ref)
        except ValueError:
            col = f"{args.p_ref}.p"
            if col not in pr:
                raise SystemExit(f"--p-ref {args.p_ref}: probes.csv has no column {col}")
            p_ref = window_mean(tt, pr[col], st["t0"], st["t1"])
    metrics["p_ref_pa"] = p_ref

    cp = surface_pressure(out, frame, st["t0"] if args.cp_window == "forces" else args.t_from,
                          st["t1"], args.body_index, args.fluid_offset)
    if cp is not None:
        up = upper_flags(m, p, cp["x_over_c"], cp["y_over_c"])
        cp_f = (cp["p_force"] - p_ref) / q
        cp_fl = (cp["p_fluid"] - p_ref) / q if cp["p_fluid"] is not None else np.full(len(cp_f), np.nan)
        metrics["cp_frames"] = len(cp["frames"])
        metrics["cp_body_index"] = cp["body_index"]
        with open(os.path.join(dest, "cp.csv"), "w") as f:
            f.write("x_over_c,upper,x,y,length,cp_segment_force,cp_fluid_sampled\n")
            for k in np.lexsort((cp["x_over_c"], -up)):
                f.write(f"{cp['x_over_c'][k]:.7g},{up[k]},{cp['mid'][k, 0]:.7g},{cp['mid'][k, 1]:.7g},"
                        f"{cp['length'][k]:.6g},{cp_f[k]:.6g},{cp_fl[k]:.6g}\n")
    else:
        print("no frame with structure/segment_fx in the window: no Cp", file=sys.stderr)

    ref = None
    if args.reference and os.path.isdir(args.reference):
        ref = read_reference(args.reference)
        metrics["cl_ref"], metrics["cd_ref"], metrics["strouhal_ref"] = ref["cl"], ref["cd"], ref["st"]
        metrics["cl_rel_error"] = (metrics["cl_mean"] - ref["cl"]) / ref["cl"]
        metrics["cd_rel_error"] = (metrics["cd_mean"] - ref["cd"]) / ref["cd"]
        metrics["strouhal_rel_error"] = (metrics["strouhal"] - ref["st"]) / ref["st"]
        rc = ref["cp"]
        metrics["cd_pressure_ref"], metrics["cl_pressure_ref"] = pressure_force_coefficients(
            rc["x"], rc["y"], rc["cp_mean"], args.chord)
        if cp is not None:
            for name, cps in (("segment", cp_f), ("fluid", cp_fl)):
                metrics[f"cp_rms_{name}"] = cp_rms(cp["x_over_c"], up, cps, ref["cp"], "cp_mean")
                metrics[f"cp_rms_{name}_te"] = cp_rms(cp["x_over_c"], up, cps, ref["cp"], "cp_mean", 0.8)
            metrics["cp_rms_segment_vs_t_end"] = cp_rms(cp["x_over_c"], up, cp_f, ref["cp"], "cp_t_end")

    prof, nprof = mean_velocity_profiles(out, st["t0"], st["t1"], args.lines, 0.0, args.height,
                                         args.line_dy)
    metrics["profile_frames"] = nprof
    ref_lines = {x: (read_reference_line(args.reference, x) if args.reference else None)
                 for x in args.lines}
    with open(os.path.join(dest, "profiles.csv"), "w") as f:
        f.write("x,y,u_mean,v_mean,u_mean_reference\n")
        for x, (ys, u, v) in prof.items():
            r = ref_lines[x]
            ur = np.interp(ys, r[0], r[1]) if r is not None else np.full(len(ys), np.nan)
            for row in zip(ys, u, v, ur):
                f.write(f"{x:g},{row[0]:.6g},{row[1]:.6g},{row[2]:.6g},{row[3]:.6g}\n")
            if r is not None:
                metrics[f"profile_rms_x{x:g}"] = profile_rms(ys, u, r, args.U)
    if nprof:
        plot_profiles(dest, prof, ref_lines, args.U)
    if frame_files(out):  # the last frame, as Figs. 14-17 show one instant
        plot_fields(dest, frame_files(out)[-1], (0.0, args.length, 0.0, args.height), args.grid, q,
                    p_ref)

    with open(os.path.join(dest, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=1, default=float)
    with open(os.path.join(dest, "metrics.csv"), "w") as f:
        f.write("metric,value\n")
        for k, v in metrics.items():
            f.write(f"{k},{v:.9g}\n")
    plot(dest, tt, cl, cd, st, cp, up if cp is not None else None,
         cp_f if cp is not None else None, cp_fl if cp is not None else None, ref, args)
    return metrics


def plot(dest, t, cl, cd, st, cp, up, cp_f, cp_fl, ref, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for a, y, name in ((ax[0], cl, "cl"), (ax[1], cd, "cd")):
        a.plot(t, y, lw=0.7, label="GhostFSI")
        a.axvspan(st["t0"], st["t1"], color="0.9", label=f"{st['periods']} periods")
        a.axhline(st[f"{name}_mean"], color="C0", ls="--", lw=0.8)
        if ref is not None:
            a.plot(ref["history"]["t"], ref["history"][name], "k-", lw=0.6, label="OpenFOAM")
            a.axhline(ref[name], color="k", ls="--", lw=0.8)
        a.set_ylabel(name)
        lo, hi = np.percentile(y[t >= args.t_from], [1, 99]) if np.any(t >= args.t_from) else (0, 1)
        pad = 0.5 * (hi - lo) + 0.05
        a.set_ylim(lo - pad, hi + pad)
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("t (s)")
    fig.suptitle(f"cl = {st['cl_mean']:.3f}, cd = {st['cd_mean']:.3f} over t = "
                 f"{st['t0']:.4g}-{st['t1']:.4g} s")
    fig.tight_layout()
    fig.savefig(os.path.join(dest, "forces.png"), dpi=130)
    plt.close(fig)
    if cp is None:
        return
    fig, a = plt.subplots(figsize=(7, 5))
    for u, mk in ((1, "-"), (0, "--")):
        s = up == u
        o = np.argsort(cp["x_over_c"][s])
        side = "upper" if u else "lower"
        a.plot(cp["x_over_c"][s][o], cp_f[s][o], "C0" + mk, lw=1, label=f"segment force, {side}")
        if np.any(np.isfinite(cp_fl)):
            a.plot(cp["x_over_c"][s][o], cp_fl[s][o], "C1" + mk, lw=1, label=f"fluid sampled, {side}")
        if ref is not None:
            r = ref["cp"]["upper"] == u
            a.plot(ref["cp"]["x_over_c"][r], ref["cp"]["cp_mean"][r], "k" + mk, lw=0.8,
                   label=f"OpenFOAM mean, {side}")
    a.invert_yaxis()
    a.set_xlabel("x / c")
    a.set_ylabel("Cp = (p - p_inlet) / (rho U^2 / 2)")
    a.legend(fontsize=7)
    a.set_title(f"time-averaged pressure coefficient ({len(cp['frames'])} frames)")
    fig.tight_layout()
    fig.savefig(os.path.join(dest, "cp.png"), dpi=130)
    plt.close(fig)


# ---- self test on synthetic data -------------------------------------------------------

def write_synthetic(run, ref, rng):
    """A run whose exact answers are known, and a reference in the OpenFOAM files' format."""
    import h5py
    U, c, rho, alpha, le = 0.15, 2.0, 1000.0, 15.0, (4.0, 3.0)
    q = 0.5 * rho * U * U
    frame = Frame(le, c, alpha)
    m, p, t = 0.05, 0.5, 0.15
    cl0, cd0, amp, f0 = 0.8, 0.38, 0.02, 0.0405
    # Reference: a smooth made-up Cp on both surfaces, and a force history.
    xs = 0.5 * (1 - np.cos(np.linspace(0, math.pi, 60)))
    cp_up = 1.0 - 2.4 * np.sqrt(np.clip(xs, 1e-9, 1)) * (1 - xs) - 0.2 * xs
    cp_lo = 1.0 - 1.2 * np.sqrt(np.clip(xs, 1e-9, 1)) * (1 - xs) - 0.2 * xs
    p_in_kin = 0.0015158
    os.makedirs(ref, exist_ok=True)
    with open(os.path.join(ref, "cp_surface.dat"), "w") as f:
        f.write("# x/c upper x y p_kin Cp_out Cp_in pMean_kin CpMean_out tau_x tau_y\n")
        f.write(f"#  p_inlet_kin (x=0,y=3.5) = {p_in_kin} ; U = {U}\n")
        for up, cps in ((1, cp_up), (0, cp_lo)):
            for x, cpv in zip(xs, cps):
                pk = cpv * 0.5 * U * U + p_in_kin
                f.write(f"{x} {up} 0 0 {pk} 0 {cpv} {pk} 0 0 0\n")
    th = np.linspace(0.0, 210.0, 4001)
    with open(os.path.join(ref, "forceCoeffs_history.dat"), "w") as f:
        f.write("# t Cd Cl Cm\n")
        for tv in th:
            f.write(f"{tv} {cd0} {cl0 + amp * math.sin(2 * math.pi * f0 * tv)} 0\n")
    with open(os.path.join(ref, "forces_summary.txt"), "w") as f:
        f.write(f"averaging window t = 120 .. 210 s\nCl     mean {cl0 * 1.1}\nCd     mean {cd0}\n"
                f"Cl oscillation: 3 periods, f = {f0} Hz, St = f c/U = {f0 * c / U}\n")
    # Run: forces 10 % above the reference in cl, with noise and a start-up transient.
    os.makedirs(os.path.join(run, "fields"), exist_ok=True)
    tr = np.arange(0.0, 200.0, 0.05)
    clr = 1.1 * cl0 + amp * np.sin(2 * math.pi * f0 * tr + 0.3) + 3 * np.exp(-tr / 5)
    cdr = cd0 + 0.5 * amp * np.sin(4 * math.pi * f0 * tr) + 3 * np.exp(-tr / 5)
    clr += 0.002 * rng.standard_normal(len(tr))
    with open(os.path.join(run, "probes.csv"), "w") as f:
        f.write("t,step,kinetic_energy,momentum_x,momentum_y,inlet.vx,inlet.vy,inlet.p,"
                "airfoil.fx,airfoil.fy\n")
        for k, tv in enumerate(tr):
            f.write(f"{tv},{k},0,0,0,{U},0,{p_in_kin * rho},{cdr[k] * q * c},{clr[k] * q * c}\n")
    # Frames: the airfoil (uniform points per surface) plus a floor body, the segment forces
    # from the reference Cp shifted by +0.1, particles whose pressure is that same field.
    n = 120
    xc = 0.5 * (1 - np.cos(np.linspace(0, math.pi, n + 1)))
    xu, yu = naca_surface(m, p, t, xc[::-1], True)          # TE -> LE
    xl, yl = naca_surface(m, p, t, xc[1:-1], False)          # LE -> TE (open)
    X, Y = np.concatenate([xu, xl]), np.concatenate([yu, yl])
    gx, gy = frame.to_global(X, Y)
    nn = len(gx)
    xy = np.vstack([np.stack([gx, gy], 1), [[0.0, 0.0], [15.0, 0.0]]])
    segs = np.array([[k, (k + 1) % nn] for k in range(nn)] + [[nn, nn + 1]])
    body = np.array([1] * nn + [0])
    a, b = xy[segs[:, 0]], xy[segs[:, 1]]
    d = b - a
    L = np.hypot(d[:, 0], d[:, 1])
    nrm = np.stack([d[:, 1], -d[:, 0]], 1) / L[:, None]
    mid = 0.5 * (a + b)
    Xm, Ym = frame.to_local(mid[:, 0], mid[:, 1])
    upm = Ym > naca_camber(m, p, np.clip(Xm, 0, 1))
    cp_true = np.where(upm, np.interp(Xm, xs, cp_up), np.interp(Xm, xs, cp_lo)) + 0.1
    p_true = cp_true * q + p_in_kin * rho
    # Particles on a lattice around the profile, with the pressure of the nearest segment.
    gxv, gyv = np.meshgrid(np.arange(3.5, 6.5, 0.02), np.arange(2.0, 3.6, 0.02))
    from matplotlib.path import Path
    pxy = np.stack([gxv.ravel(), gyv.ravel()], 1)
    pxy = pxy[~Path(xy[:nn]).contains_points(pxy)]
    near = np.argmin(np.hypot(*(pxy[:, None, :] - mid[None, :-1, :]).transpose(2, 0, 1)), axis=1)
    pp = p_true[near]
    # A sheared mean flow u = U (1 + 0.2 (y - 3)), v = 0, and the reference's line samples of it.
    def u_of(y):
        return U * (1.0 + 0.2 * (y - 3.0))
    os.makedirs(os.path.join(ref, "lines"), exist_ok=True)
    for xl in (4.5, 5.5):
        yl = np.arange(0.0, 6.0001, 0.01)
        with open(os.path.join(ref, "lines", f"x{xl:g}_U_UMean.xy".replace(".", "p", 1)), "w") as f:
            for yv in yl:
                f.write(f"{xl}\t{yv}\t0.5\t0\t0\t0\t{u_of(yv)}\t0\t0\n")
    for k, tv in enumerate(np.arange(100.0, 201.0, 10.0)):
        with h5py.File(os.path.join(run, "fields", f"frame_{k:06d}.h5"), "w") as f:
            f.attrs["time"] = tv
            f["xy"], f["p"] = pxy, pp
            f["vx"], f["vy"] = u_of(pxy[:, 1]), np.zeros(len(pxy))
            f["structure/xy"] = xy
            f["structure/segments"] = segs
            f["structure/segment_body"] = body
            force = -(p_true * L)[:, None] * nrm  # F = -p n L
            force[-1] = 0.0
            f["structure/segment_fx"], f["structure/segment_fy"] = force[:, 0], force[:, 1]
    return {"cl": 1.1 * cl0, "cd": cd0, "st": f0 * c / U, "cp_offset": 0.1}


def self_test():
    rng = np.random.default_rng(7)
    with tempfile.TemporaryDirectory(prefix="naca_plot_") as tmp:
        run, ref = os.path.join(tmp, "run"), os.path.join(tmp, "ref")
        truth = write_synthetic(run, ref, rng)
        args = parse([run, "--reference", ref, "--t-from", "60", "--p-ref", "inlet",
                      "--fluid-offset", "1.0", "--lines", "4.5", "5.5", "--grid", "0.25"])
        mtr = analyse(args)
        checks = [
            ("cl mean", mtr["cl_mean"], truth["cl"], 2e-3),
            ("cd mean", mtr["cd_mean"], truth["cd"], 2e-3),
            ("Strouhal", mtr["strouhal"], truth["st"], 0.01 * truth["st"]),
            ("cl relative error", mtr["cl_rel_error"], 0.0, 2e-3),
            ("Cp RMS (segments) = the offset", mtr["cp_rms_segment"], truth["cp_offset"], 0.01),
            ("Cp RMS x/c > 0.8", mtr["cp_rms_segment_te"], truth["cp_offset"], 0.01),
            ("Cp RMS (fluid sampled)", mtr["cp_rms_fluid"], truth["cp_offset"], 0.05),
            ("airfoil body picked", mtr["cp_body_index"], 1, 0),
            # A one-sided Shepard average (at the lattice's edges, beside the profile) of a field
            # of slope 0.2 U per m is off by up to slope x h = 0.2 x 0.026 = 0.0052 U.
            ("mean u profile at x = 4.5 (RMS / U)", mtr["profile_rms_x4.5"], 0.0, 0.0052),
            ("mean u profile at x = 5.5 (RMS / U)", mtr["profile_rms_x5.5"], 0.0, 0.0052),
        ]
        if mtr["periods"] < 3:
            checks.append(("whole periods", mtr["periods"], 3, 0))
        # Cp = a y on a circle of radius R: -(closed sum of Cp n ds) = -a pi R^2 in y, whichever
        # way the loop runs (400 stations: the midpoint rule's (2 pi / 400)^2 = 2.5e-4 relative).
        phi = np.linspace(0.0, 2.0 * np.pi, 400, endpoint=False)
        for name, sgn in (("counter-clockwise", 1.0), ("clockwise", -1.0)):
            cx, cy = 0.5 * np.cos(sgn * phi), 0.5 * np.sin(sgn * phi)
            cdp, clp = pressure_force_coefficients(cx, cy, 0.3 * cy, 2.0)
            checks += [(f"pressure cl of Cp = 0.3 y, circle {name}", clp,
                        -0.3 * np.pi * 0.25 / 2.0, 1e-4),
                       (f"pressure cd of Cp = 0.3 y, circle {name}", cdp, 0.0, 1e-12)]
        # The reference's own history through the same code: its summary's means.
        if os.path.isdir(REFERENCE):
            r = read_reference(REFERENCE)
            h = r["history"]
            s = force_statistics(h["t"], h["cl"], h["cd"], r["window"][0], r["window"][1])
            checks += [("reference cl from its history", s["cl_mean"], r["cl"], 0.01 * r["cl"]),
                       ("reference cd from its history", s["cd_mean"], r["cd"], 0.01 * r["cd"]),
                       ("reference St from its history", s["frequency_hz"] * 2.0 / 0.15, r["st"],
                        0.05 * r["st"])]
        bad = 0
        for name, got, want, tol in checks:
            ok = abs(got - want) <= tol
            bad += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {name}: {got:.6g} (expected {want:.6g} +- {tol:.2g})")
        for fn in ("forces.csv", "cp.csv", "metrics.csv", "metrics.json", "forces.png", "cp.png",
                   "profiles.csv", "profiles.png", "fields_t00200.00.png"):
            if not os.path.exists(os.path.join(run, "naca", fn)):
                print(f"FAIL missing output {fn}")
                bad += 1
        return 1 if bad else 0


def parse(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir", nargs="?", help="run output folder")
    ap.add_argument("--self-test", action="store_true", help="check the script on synthetic data")
    ap.add_argument("--body", default="airfoil", help="body name of the probes.csv columns")
    ap.add_argument("--body-index", type=int, default=None,
                    help="structure/segment_body value of the airfoil (default: nearest body)")
    ap.add_argument("--code", default="5515", help="NACA 4-digit code (upper/lower split)")
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--U", type=float, default=0.15, help="free-stream speed, m/s")
    ap.add_argument("--chord", type=float, default=2.0)
    ap.add_argument("--alpha", type=float, default=15.0, help="angle of attack, deg, nose up")
    ap.add_argument("--le", type=float, nargs=2, default=[4.0, 3.0], help="leading edge x y")
    ap.add_argument("--t-from", type=float, default=0.0, help="start of the averaging, s")
    ap.add_argument("--t-to", type=float, default=None, help="end of the averaging, s")
    ap.add_argument("--smooth", type=float, default=5.0,
                    help="moving average of cl (s) before its spectrum: the shedding period")
    ap.add_argument("--cp-window", choices=["forces", "all"], default="forces",
                    help="frames for Cp: the whole periods of the forces, or all after --t-from")
    ap.add_argument("--p-ref", default=None,
                    help="inlet static pressure: Pa, or a probe name whose .p is averaged")
    ap.add_argument("--fluid-offset", type=float, default=None,
                    help="also sample the fluid pressure this many dx outside each segment")
    ap.add_argument("--reference", default=REFERENCE, help="OpenFOAM reference folder")
    ap.add_argument("--lines", type=float, nargs="+", default=[5.0, 7.0, 9.0],
                    help="x of the vertical lines of the mean velocity profiles, m")
    ap.add_argument("--line-dy", type=float, default=0.05, help="spacing along the lines, m")
    ap.add_argument("--length", type=float, default=15.0, help="channel length, m (contours)")
    ap.add_argument("--height", type=float, default=6.0, help="channel height, m")
    ap.add_argument("--grid", type=float, default=0.05, help="contour grid spacing, m")
    ap.add_argument("--out", dest="dest", default=None, help="output folder (OUT_DIR/naca)")
    a = ap.parse_args(argv)
    if not a.self_test and not a.out_dir:
        ap.error("give OUT_DIR or --self-test")
    if len(a.code) != 4 or not a.code.isdigit():
        ap.error("--code must be four digits")
    return a


def main(argv):
    a = parse(argv)
    if a.self_test:
        return self_test()
    mtr = analyse(a)
    for k, v in mtr.items():
        print(f"{k:28s} {v:.6g}")
    return 0


if __name__ == "__main__":
    try:
        import h5py  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError as e:  # ctest treats 77 as skipped
        print(f"naca_plot: {e}; apt-get install python3-h5py python3-matplotlib", file=sys.stderr)
        sys.exit(77)
    sys.exit(main(sys.argv[1:]))
