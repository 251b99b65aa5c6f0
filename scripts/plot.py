"""Figures of a GhostFSI run, chosen by the case name in summary.json.

Every run gets: particles coloured by pressure at the last output (with the structure drawn
on top) and the probe time series. Case families add their comparison with the reference:
Taylor-Green energy decay, still-water pressure profile (Fig. 9), Poiseuille velocity
profiles, Turek-Hron tip displacement.
"""
import argparse
import csv
import json
import math
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_columns(path):
    """A CSV file with a header row as {column: array}; lines starting with # are skipped."""
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, k] for k, name in enumerate(rows[0])}


def read_probes(out):
    return read_columns(os.path.join(out, "probes.csv"))


def last_frame(out):
    f = h5py.File(os.path.join(out, "fields.h5"), "r")
    names = sorted(k for k in f.keys() if k.startswith("frame_"))
    return f[names[-1]], float(f["time"][-1])


def draw_structure(ax, frame):
    if "structure" not in frame:
        return
    xy = frame["structure/xy"][:]
    for q in frame["structure/quads"][:].reshape(-1, 4):
        p = xy[np.append(q, q[0])]
        ax.plot(p[:, 0], p[:, 1], color="0.3", lw=0.4)


def plot_particles(out, name, plots):
    frame, t = last_frame(out)
    fig, ax = plt.subplots(figsize=(7, 6))
    xy = frame["xy"][:]
    if len(xy):
        sc = ax.scatter(xy[:, 0], xy[:, 1], c=frame["p"][:], s=4, cmap="viridis")
        fig.colorbar(sc, ax=ax, label="pressure (Pa)")
    draw_structure(ax, frame)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: particles at t = {t:.3g} s")
    fig.savefig(os.path.join(plots, "particles_pressure.png"), dpi=130)
    plt.close(fig)


def plot_probes(out, name, plots):
    pr = read_probes(out)
    cols = [k for k in pr if k not in ("t", "step", "momentum_x", "momentum_y")]
    fig, axes = plt.subplots(len(cols), 1, figsize=(7, 1.8 * len(cols)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, c in zip(axes, cols):
        ax.plot(pr["t"], pr[c], lw=0.8)
        ax.set_ylabel(c, fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle(f"{name}: probes")
    fig.tight_layout()
    fig.savefig(os.path.join(plots, "probes.png"), dpi=130)
    plt.close(fig)


def plot_taylor_green(out, summary, plots):
    pr = read_probes(out)
    nu = 0.01
    e0 = pr["kinetic_energy"][0]
    fig, ax = plt.subplots()
    ax.semilogy(pr["t"], pr["kinetic_energy"], label="SPH")
    ax.semilogy(pr["t"], e0 * np.exp(-16 * math.pi**2 * nu * pr["t"]), "k--", label="exp(-16 pi^2 nu t)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("kinetic energy (J/m)")
    ax.legend()
    ax.set_title(f"Taylor-Green, n = {summary['n_fluid']}: energy error {100 * summary['kinetic_energy_error']:.2f} %")
    fig.savefig(os.path.join(plots, "energy_decay.png"), dpi=130)
    plt.close(fig)


def plot_still_water(out, summary, plots):
    frame, t = last_frame(out)
    xy, p = frame["xy"][:], frame["p"][:]
    sel = np.abs(xy[:, 0] - 2.0) <= 0.1
    H, g, rho = 2.0, 9.81, 1000.0
    y = np.linspace(0, H, 50)
    fig, ax = plt.subplots(figsize=(5, 6))
    ax.plot(p[sel], xy[sel, 1], "o", ms=3, label="SPH, |x - 2| <= dx")
    ax.plot(rho * g * (H - y), y, "k-", label="rho g (H - y)")
    ax.set_xlabel("pressure (Pa)")
    ax.set_ylabel("y (m)")
    ax.legend()
    ax.set_title(f"still water at t = {t:.2f} s: L2 error {100 * summary['pressure_l2_error']:.2f} %")
    fig.savefig(os.path.join(plots, "pressure_profile.png"), dpi=130)
    plt.close(fig)


def plot_poiseuille(out, summary, plots):
    sys.path.insert(0, os.path.dirname(__file__))
    f = h5py.File(os.path.join(out, "fields.h5"), "r")
    L, nu, F = 1e-3, 1e-6, 2e-4
    y = np.linspace(0, L, 101)

    def series(y, t):
        u = F / (2 * nu) * y * (L - y)
        for n in range(200):
            k = 2 * n + 1
            u -= 4 * F * L**2 / (nu * math.pi**3 * k**3) * np.sin(k * math.pi * y / L) * np.exp(-k * k * math.pi**2 * nu * t / L**2)
        return u

    fig, ax = plt.subplots()
    times = f["time"][:]
    for k, t in enumerate(times):
        if k == 0:
            continue
        fr = f[f"frame_{k:06d}"]
        xy, vx = fr["xy"][:], fr["vx"][:]
        ax.plot(xy[:, 1], vx, ".", ms=2)
        ax.plot(y, series(y, t), "k-", lw=0.6)
    ax.set_xlabel("y (m)")
    ax.set_ylabel("vx (m/s)")
    ax.set_title(f"Poiseuille: steady L2 error {100 * summary['velocity_l2_error']:.2f} %")
    fig.savefig(os.path.join(plots, "velocity_profiles.png"), dpi=130)
    plt.close(fig)


def plot_moments(out, summary, plots):
    """Fig. 10 (moments along a line at the end) and Fig. 11 (M0 at a point over time)."""
    line = os.path.join(out, "moments_line.csv")
    if os.path.exists(line):
        d = np.genfromtxt(line, delimiter=",", names=True)
        fig, axes = plt.subplots(1, 4, figsize=(12, 4), sharey=True)
        for ax, key, ref, label in zip(axes, ["M0", "M1_z", "M0p_z", "M1p_zz"], [1, 0, 0, 1],
                                       ["M0", "M1_z / h", "M0'_z h", "M1'_zz"]):
            ax.plot(d[key], d["y"], "o-", ms=3)
            ax.axvline(ref, color="k", lw=0.6)
            ax.set_xlabel(label)
        axes[0].set_ylabel("y (m)")
        fig.suptitle(f"{summary['case']}: kernel moments along x = {d['x'][0]:g} at the end")
        fig.tight_layout()
        fig.savefig(os.path.join(plots, "moments_line.png"), dpi=130)
        plt.close(fig)
    pr = read_probes(out)
    if "moments.M0" in pr:
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(pr["t"], pr["moments.M0"], lw=0.8)
        ax.axhline(1.0, color="k", lw=0.6)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("M0")
        ax.set_title(f"{summary['case']}: M0 at the moments point over time")
        fig.savefig(os.path.join(plots, "moments_point.png"), dpi=130)
        plt.close(fig)


def read_featflow_history(reference):
    """FEATFLOW's FSI2 history (level 4, dt = 5e-4 s): time, drag, lift, ux, uy; None if absent."""
    path = os.path.join(reference, "featflow_fsi2_reference_history.csv")
    if not os.path.exists(path):
        print(f"plot: no {path}: the tip figure is drawn without the reference history")
        return None
    return read_columns(path)


def upward_crossings(t, y):
    """Times where y rises through its mean, by linear interpolation between samples."""
    y = y - y.mean()
    k = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def plot_tip(out, summary, plots, reference):
    """Fig. 20: uy of point A against time, with the 2006 band and FEATFLOW's history."""
    pr = read_probes(out)
    if "A.uy" not in pr:
        return
    t, uy = pr["t"], pr["A.uy"] * 1e3
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(t, uy, lw=0.8, label="GhostFSI")
    if summary["case"] == "turek_hron_fsi2":
        # Turek & Hron (2006) summary: uy = 1.23 +- 80.6 mm.
        for v in (1.23 + 80.6, 1.23 - 80.6):
            ax.axhline(v, color="k", lw=0.6, ls="--")
        ax.plot([], [], "k--", lw=0.6, label="Turek & Hron 2006: 1.23 +- 80.6 mm")
        ref = read_featflow_history(reference)
        ours = upward_crossings(t[t >= t[-1] - 2.0], uy[t >= t[-1] - 2.0])
        if ref is not None and len(ours):
            # FEATFLOW's phase is arbitrary against ours: its last upward crossing is put on ours.
            theirs = upward_crossings(ref["time"], ref["uy"])
            shift = ours[-1] - theirs[-1]
            ax.plot(ref["time"] + shift, ref["uy"] * 1e3, "r-", lw=0.8,
                    label=f"FEATFLOW L4 history, shifted by {shift:+.3f} s")
        ax.set_xlim(max(0.0, t[-1] - 4.0), t[-1])
    ax.set_xlabel("t (s)")
    ax.set_ylabel("uy(A) (mm)")
    amp = summary.get("tip_uy_amplitude", float("nan")) * 1e3
    freq = summary.get("tip_uy_frequency_hz", float("nan"))
    ax.set_title(f"{summary['case']}: tip y-displacement ({amp:.1f} mm at {freq:.3f} Hz)")
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(os.path.join(plots, "tip_displacement.png"), dpi=130)
    plt.close(fig)


def frames_at_phases(out, summary, phases):
    """The saved frames nearest to the given phases of the periodic tip uy oscillation.

    Phase 0 is the last upward crossing of uy through its mean. Every frame of the last 5 s is
    a candidate: its phase (t - t0) f mod 1 is matched to each quarter, so frames saved every
    0.25 s (about half a period) still sample the cycle finely.
    """
    pr = read_probes(out)
    f0 = summary["tip_uy_frequency_hz"]
    window = pr["t"] >= pr["t"][-1] - 5.0 / f0
    t0 = upward_crossings(pr["t"][window], pr["A.uy"][window])[-1]
    fh = h5py.File(os.path.join(out, "fields.h5"), "r")
    times = fh["time"][:]
    late = np.nonzero(times >= pr["t"][-1] - 5.0)[0]
    picks = []
    for ph in phases:
        d = ((times[late] - t0) * f0 - ph) % 1.0
        d = np.minimum(d, 1.0 - d)
        k = late[np.argmin(d)]
        picks.append((k, times[k], ((times[k] - t0) * f0) % 1.0))
    return fh, picks


def bar_quads(st):
    """Corner coordinates and mean nodal sigma_xx of the structure's quads behind the cylinder."""
    xy, quads, sxx = st["xy"][:], st["quads"][:].reshape(-1, 4), st["sxx"][:]
    corners = xy[quads]
    bar = (corners[:, :, 0].min(axis=1) > 0.245) & (np.abs(corners[:, :, 1].mean(axis=1) - 0.2) < 0.2)
    return corners[bar], sxx[quads[bar]].mean(axis=1)


def plot_fsi_cycle(out, summary, plots):
    """Figs. 21 and 22: pressure with the bar coloured by sigma_xx, and speed, over one cycle."""
    from matplotlib.collections import PolyCollection

    if not math.isfinite(summary.get("tip_uy_frequency_hz", float("nan"))):
        return
    fh, picks = frames_at_phases(out, summary, [0.0, 0.25, 0.5, 0.75])
    frames = [fh[f"frame_{k:06d}"] for k, _, _ in picks]
    view = [(fr["xy"][:, 0] > 0.25) for fr in frames]
    p_lim = np.percentile(np.abs(np.concatenate([fr["p"][:][v] for fr, v in zip(frames, view)])), 98)
    s_lim = max(np.abs(bar_quads(fr["structure"])[1]).max() for fr in frames) / 1e3
    labels = ["t0", "t0 + T/4", "t0 + T/2", "t0 + 3T/4"]
    for kind in ("pressure", "velocity"):
        fig, axes = plt.subplots(4, 1, figsize=(7, 11), sharex=True)
        for ax, fr, (k, t, got), lab in zip(axes, frames, picks, labels):
            xy = fr["xy"][:]
            if kind == "pressure":
                sc = ax.scatter(xy[:, 0], xy[:, 1], c=fr["p"][:], s=1.2, cmap="coolwarm",
                                vmin=-p_lim, vmax=p_lim, rasterized=True)
            else:
                sc = ax.scatter(xy[:, 0], xy[:, 1], c=np.hypot(fr["vx"][:], fr["vy"][:]), s=1.2,
                                cmap="viridis", vmin=0, vmax=2.2, rasterized=True)
            draw_structure(ax, fr)
            corners, sxx = bar_quads(fr["structure"])
            pc = PolyCollection(corners, array=sxx / 1e3, cmap="jet", edgecolors="k",
                                linewidths=0.1, zorder=3)
            pc.set_clim(-s_lim, s_lim)
            if kind == "pressure":
                ax.add_collection(pc)
            ax.set_aspect("equal")
            ax.set_xlim(0.1, 0.8)
            ax.set_ylim(0.0, 0.41)
            ax.set_ylabel("y (m)")
            ax.set_title(f"{lab}: t = {t:.3f} s (phase {got:.2f} of the cycle)", fontsize=9)
        axes[-1].set_xlabel("x (m)")
        if kind == "pressure":
            fig.colorbar(sc, ax=axes, label="fluid pressure (Pa)", orientation="horizontal",
                         fraction=0.025, pad=0.05, extend="both")
            fig.colorbar(pc, ax=axes, label="bar sigma_xx, element mean of the nodes (kPa)",
                         orientation="horizontal", fraction=0.025, pad=0.06)
            fig.suptitle(f"{summary['case']}: pressure and bar stress over a cycle (Fig. 21)")
        else:
            fig.colorbar(sc, ax=axes, label="speed (m/s)", orientation="horizontal",
                         fraction=0.025, pad=0.05, extend="max")
            fig.suptitle(f"{summary['case']}: speed over a cycle (Fig. 22)")
        fig.savefig(os.path.join(plots, f"cycle_{kind}.png"), dpi=130)
        plt.close(fig)


def main(argv):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description="PNG figures of GhostFSI runs (OUT_DIR/plots/)")
    ap.add_argument("outs", nargs="+", metavar="OUT_DIR")
    ap.add_argument("--reference", default=os.path.join(root, "..", "shared", "reference"),
                    help="folder with featflow_fsi2_reference_history.csv (default ../shared/reference)")
    args = ap.parse_args(argv)
    for out in args.outs:
        summary = json.load(open(os.path.join(out, "summary.json")))
        name = summary["case"]
        plots = os.path.join(out, "plots")
        os.makedirs(plots, exist_ok=True)
        if summary.get("n_fluid", 0) > 0:
            plot_particles(out, name, plots)
        plot_probes(out, name, plots)
        if "kinetic_energy_error" in summary:
            plot_taylor_green(out, summary, plots)
        if "pressure_l2_error" in summary:
            plot_still_water(out, summary, plots)
        plot_moments(out, summary, plots)
        if "velocity_l2_error_transient" in summary:
            plot_poiseuille(out, summary, plots)
        if name.startswith("turek_hron"):
            plot_tip(out, summary, plots, args.reference)
        if name == "turek_hron_fsi2" and summary.get("n_fluid", 0) > 0:
            plot_fsi_cycle(out, summary, plots)
        print(f"plots: {plots}")


if __name__ == "__main__":
    main(sys.argv[1:])
