#!/usr/bin/python3
"""The double Kelvin-Helmholtz shear layer of cases/shear_layer.toml: start, reference, growth.

Usage: scripts/shear_layer.py init CHECKPOINT_H5 [--eps 0.005] [--wave A] [--jitter F]
       scripts/shear_layer.py reference OUT_CSV [--grid 192] [--t-end 2.0]
       scripts/shear_layer.py growth RUN_DIR REFERENCE_CSV [--t-from 0.3 --t-to 1.2]
       scripts/shear_layer.py wave RUN_DIR --amplitude A --nu NU
       scripts/shear_layer.py --self-test

The airfoil's and CFD3's wakes shed less in the SPH than in body-fitted solvers; this measures
what the SPH does to the simplest flow with that instability. Two tanh layers of half-thickness d in the unit
square, u = U [tanh((y - 1/4)/d) - tanh((y - 3/4)/d) - 1], with d = 0.4446 / k at the most
unstable wavenumber k = 2 pi of the inviscid layer (Michalke 1964), carry a perturbation of
stream function (eps U / k) cos(k x) [G(y - 1/4) + G(y - 3/4)], G(s) = exp(-s^2 / d^2).
`init` puts that velocity on a checkpoint of the case (its fluid starts at rest; pressure and
density are left uniform and adjust acoustically). `reference` solves the same flow, viscous and
incompressible, with a dealiased pseudo-spectral vorticity solver (RK4) and writes the amplitude
a(t) = 2 |mean(v exp(-i k x))| of the k mode. `growth` reads the run's frames, computes the same
amplitude over the particles (equal volumes), and prints the growth rates (least squares of ln a)
of both over the window, and the ratio of the amplitudes at the end of the window.
`init --wave A` puts a shear wave u = A sin(2 pi y) there instead, and `wave` prints its
amplitude over the viscous decay exp(-4 pi^2 nu t) frame by frame. A weak wave under a positive
pressure shows the stiffness that the sum of (7) gives the particles (README, "The sum's
stiffness"). `--jitter F` moves every particle off its lattice site by up to F dx in x and in y
(a fixed random sequence) first, so that the particles are disordered from the start.
All quantities SI (m, s, m/s); U = 1 m/s, nu from the case file.
"""
import argparse
import glob
import math
import os
import sys

try:
    import numpy as np
except ImportError as e:  # ctest treats 77 as skipped
    print(f"shear_layer: {e}; apt-get install python3-numpy python3-h5py", file=sys.stderr)
    sys.exit(77)

U = 1.0
K = 2 * math.pi
D = 0.4446 / K  # m: the layers' half-thickness
NU = 7.0761e-4  # m^2/s, as cases/shear_layer.toml: Re = U D / nu = 100


def base_and_perturbation(x, y, eps, k=K, d=D):
    """Velocity (u, v) of the two layers and their perturbation at the points (x, y)."""
    y1, y2 = y - 0.25, y - 0.75
    g1, g2 = np.exp(-(y1 / d) ** 2), np.exp(-(y2 / d) ** 2)
    u = U * (np.tanh(y1 / d) - np.tanh(y2 / d) - 1.0)
    u = u + eps * U / k * np.cos(k * x) * (-2 * y1 / d**2 * g1 - 2 * y2 / d**2 * g2)
    v = eps * U * np.sin(k * x) * (g1 + g2)
    return u, v


def mode_amplitude(x, v, k=K):
    """2 |mean(v exp(-i k x))|: the k mode of v over equal volumes."""
    return 2.0 * abs(np.mean(v * np.exp(-1j * k * x)))


def spectral_solution(n, t_end, eps, nu=NU, dt=None, every=0.01, k=K, d=D):
    """Times and k-mode amplitudes of the incompressible flow on an n x n Fourier grid."""
    xs = np.arange(n) / n
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    k1 = 2 * math.pi * np.fft.fftfreq(n, 1.0 / n)
    KX, KY = np.meshgrid(k1, k1, indexing="ij")
    K2 = KX**2 + KY**2
    K2inv = np.where(K2 > 0, 1.0 / np.where(K2 > 0, K2, 1.0), 0.0)
    keep = (np.abs(KX) < (2.0 / 3.0) * np.abs(k1).max()) & (np.abs(KY) < (2.0 / 3.0) * np.abs(k1).max())
    u, v = base_and_perturbation(X, Y, eps, k, d)
    w = np.fft.fft2(v) * 1j * KX - np.fft.fft2(u) * 1j * KY  # omega = dv/dx - du/dy

    def velocity(wh):
        ph = wh * K2inv  # -lap psi = omega
        return np.real(np.fft.ifft2(1j * KY * ph)), np.real(np.fft.ifft2(-1j * KX * ph))

    def rate(wh):
        uu, vv = velocity(wh)
        wx, wy = np.real(np.fft.ifft2(1j * KX * wh)), np.real(np.fft.ifft2(1j * KY * wh))
        return -np.fft.fft2(uu * wx + vv * wy) * keep - nu * K2 * wh

    if dt is None:
        dt = 0.5 / n  # CFL 0.5 at |u| = 1 m/s; nu k_max^2 dt stays inside RK4's bound
    times, amps, t = [0.0], [mode_amplitude(X.ravel(), v.ravel(), k)], 0.0
    nsteps = int(round(t_end / dt))
    out_every = max(1, int(round(every / dt)))
    for s in range(1, nsteps + 1):
        k1r = rate(w)
        k2r = rate(w + 0.5 * dt * k1r)
        k3r = rate(w + 0.5 * dt * k2r)
        k4r = rate(w + dt * k3r)
        w = w + dt / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r)
        t = s * dt
        if s % out_every == 0:
            _, vv = velocity(w)
            times.append(t)
            amps.append(mode_amplitude(X.ravel(), vv.ravel(), k))
    return np.array(times), np.array(amps)


def growth_rate(t, a, t_from, t_to):
    sel = (t >= t_from - 1e-9) & (t <= t_to + 1e-9)
    if sel.sum() < 3:
        sys.exit(f"shear_layer: fewer than 3 samples in t = {t_from}-{t_to} s; widen the window")
    return np.polyfit(t[sel], np.log(a[sel]), 1)[0]


def cmd_init(a):
    import h5py
    if not os.path.isfile(a.checkpoint):
        sys.exit(f"shear_layer: {a.checkpoint} not found; run cases/shear_layer.toml with "
                 "--set time.t_end=1e-9 first and give its checkpoint.h5")
    with h5py.File(a.checkpoint, "r+") as f:
        # A scene without walls or openings writes no zones: every particle is fluid.
        fluid = f["zone"][:] == 0 if "zone" in f else np.ones(f["x"].shape, bool)
        if a.jitter > 0:
            dx = math.sqrt(float(np.mean(f["m"][:] / f["rho"][:])))  # the lattice's spacing
            rng = np.random.default_rng(1)
            for key in ("x", "y"):
                f[key][:] = np.mod(f[key][:] + a.jitter * dx * rng.uniform(-1, 1, f[key].shape),
                                   1.0)  # the case's periodic unit square
        if a.wave is not None:
            u = a.wave * np.sin(2 * math.pi * f["y"][:][fluid])
            v = 0.0 * u
        else:
            u, v = base_and_perturbation(f["x"][:][fluid], f["y"][:][fluid], a.eps)
        for key, val in (("vx", u), ("vy", v)):
            field = f[key][:]
            field[fluid] = val
            f[key][:] = field
    what = f"wave {a.wave:g} m/s" if a.wave is not None else f"layers, eps = {a.eps:g}"
    what += f", jitter {a.jitter:g} dx" if a.jitter > 0 else ""
    print(f"shear_layer: {fluid.sum()} particles of {a.checkpoint} set: {what}")
    return 0


def cmd_reference(a):
    t, amp = spectral_solution(a.grid, a.t_end, a.eps)
    np.savetxt(a.out_csv, np.column_stack([t, amp]), delimiter=",", header="t,amplitude",
               comments="")
    print(f"shear_layer: reference on {a.grid}^2 to t = {a.t_end:g} s in {a.out_csv}")
    return 0


def read_run(run, of_frame):
    """Times and of_frame(x, y, u, v) of the run's frames, from the restart on (the frames of
    the run at rest that made the checkpoint carry a zero amplitude)."""
    import h5py
    frames = sorted(glob.glob(os.path.join(run, "fields", "frame_*.h5")))
    if not frames:
        sys.exit(f"shear_layer: no frames in {run}/fields; was the case run with fields_every?")
    t, amp = [], []
    for fr in frames:
        with h5py.File(fr, "r") as f:
            fluid = f["zone"][:] == 0
            xy = f["xy"][:]
            t.append(float(f.attrs["time"]))
            amp.append(of_frame(xy[fluid, 0], xy[fluid, 1], f["vx"][:][fluid], f["vy"][:][fluid]))
    o = np.argsort(t)
    t, amp = np.array(t)[o], np.array(amp)[o]
    keep = amp != 0.0
    return t[keep], amp[keep]


def cmd_growth(a):
    ts, as_ = read_run(a.run, lambda x, y, u, v: mode_amplitude(x, v))
    ref = np.loadtxt(a.reference_csv, delimiter=",", skiprows=1)
    tr, ar = ref[:, 0], ref[:, 1]
    # Both fitted at the run's frame times: the rate is not yet constant over the window, so a
    # fit over other samples would give another mean.
    sr = growth_rate(ts, np.exp(np.interp(ts, tr, np.log(ar))), a.t_from, a.t_to)
    ss = growth_rate(ts, as_, a.t_from, a.t_to)
    end = np.interp(a.t_to, ts, as_) / np.interp(a.t_to, tr, ar)
    print(f"growth {ss:.4f} 1/s (reference {sr:.4f}, ratio {ss / sr:.3f}); amplitude at "
          f"t = {a.t_to:g} s / reference {end:.3f}")
    return 0


def cmd_wave(a):
    t, amp = read_run(a.run, lambda x, y, u, v: 2.0 * np.mean(u * np.sin(2 * math.pi * y)))
    ratio = amp / (a.amplitude * np.exp(-4 * math.pi**2 * a.nu * t))
    print(" ".join(f"t {ti:.2f}: {r:.4f}" for ti, r in zip(t, ratio)))
    return 0


def self_test():
    """The spectral solver against the inviscid tanh layer's growth rate, Michalke's 0.1897 U/d.
    The case's layers, k * 0.5 m = pi apart, lift each other's rate to 0.207 U/d; at k = 4 pi
    (two wavelengths across, the layers 2 pi / k apart) the coupling exp(-2 pi) leaves 0.1905."""
    ok = True
    t, amp = spectral_solution(32, 0.5, 0.0, nu=0.01, dt=0.005)  # base flow only: v stays 0
    ok &= amp.max() < 1e-12
    print(f"shear_layer self-test: unperturbed layers keep v = 0 to {amp.max():.1e}")
    k = 4 * math.pi
    d = 0.4446 / k
    t, amp = spectral_solution(128, 1.5, 1e-6, nu=0.0, k=k, d=d)
    s = growth_rate(t, amp, 0.75, 1.5) * d / U
    print(f"shear_layer self-test: inviscid growth {s:.4f} U/d against Michalke's 0.1897")
    ok &= abs(s - 0.1897) < 0.005  # the residual coupling and the grid take 0.4 %
    return 0 if ok else 1


def main():
    if "--self-test" in sys.argv[1:]:
        return self_test()
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("init")
    p.add_argument("checkpoint")
    p.add_argument("--eps", type=float, default=0.005)
    p.add_argument("--wave", type=float, default=None, help="amplitude A of u = A sin(2 pi y)")
    p.add_argument("--jitter", type=float, default=0.0, help="disorder, in spacings")
    p = sub.add_parser("reference")
    p.add_argument("out_csv")
    p.add_argument("--grid", type=int, default=192)
    p.add_argument("--t-end", type=float, default=2.0)
    p.add_argument("--eps", type=float, default=0.005)
    p = sub.add_parser("growth")
    p.add_argument("run")
    p.add_argument("reference_csv")
    p.add_argument("--t-from", type=float, default=0.3)
    p.add_argument("--t-to", type=float, default=1.2)
    p = sub.add_parser("wave")
    p.add_argument("run")
    p.add_argument("--amplitude", type=float, required=True, help="A, m/s")
    p.add_argument("--nu", type=float, required=True, help="the case's nu, m^2/s")
    a = ap.parse_args()
    return {"init": cmd_init, "reference": cmd_reference, "growth": cmd_growth,
            "wave": cmd_wave}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
