#!/usr/bin/env python3
"""Still-fluid wet bending frequencies of the Turek-Hron bar (FSI2's structure) from
incompressible potential flow.

The bar (rho_s h per metre, plane-strain E' = E / (1 - nu^2)) is an Euler-Bernoulli cantilever
clamped where it meets the cylinder. Its first `--modes` dry modes move the fluid of the
channel at rest; the potential of each (cell-centred finite volumes on a grid of `--grid` m,
walls and cylinder impermeable, phi = 0 at the outlet, p = 0; the inlet, whose velocity is
prescribed, impermeable, or phi = 0 with `--inlet open`) gives the added-mass
matrix M_a[i, j] = rho int phi_i v_j . n ds, and the wet frequencies solve
det(K - w^2 (M_s + M_a)) = 0. This is the frequency the bar would ring at in still water; FSI2
oscillates in a flow, whose mean pressure field adds its own stiffness.

    /usr/bin/python3 scripts/turek_hron_added_mass.py [--grid 0.002] [--modes 3] [--inlet open]
        [--sound-speed 25]

With --sound-speed the fluid is compressible: each mode's potential solves the Helmholtz
equation at the mode's wet frequency (the channel's closed-open quarter-wave resonance is
c / 4 L_x = 2.5 Hz at the SPH's c0 = 25 m/s, not far above mode 2).
"""
import argparse

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spl

RHO, RHO_S, E, NU_S, H = 1000.0, 10000.0, 1.4e6, 0.4, 0.02  # FSI2, SI units
LX, LY = 2.5, 0.41
CYL = (0.2, 0.2, 0.05)
X_TIP = 0.6
X_ROOT = CYL[0] + np.sqrt(CYL[2] ** 2 - (H / 2) ** 2)  # where the bar's faces meet the cylinder
LENGTH = X_TIP - X_ROOT
BETA_L = [1.875104069, 4.694091133, 7.854757438, 10.99554073]


def mode_shape(n, s):
    """Cantilever mode n (1-based), tip value 1."""
    bl = BETA_L[n - 1]
    sig = (np.cosh(bl) + np.cos(bl)) / (np.sinh(bl) + np.sin(bl))
    b = bl / LENGTH
    phi = lambda u: np.cosh(b * u) - np.cos(b * u) - sig * (np.sinh(b * u) - np.sin(b * u))
    return phi(s) / phi(LENGTH)


def potentials(grid, modes, inlet_open, k=0.0):
    """The modes' velocity potentials; with k = omega / c > 0 those of the acoustic (Helmholtz)
    problem lap phi + k^2 phi = 0 at that frequency, for a fluid of finite sound speed c."""
    nx, ny = int(round(LX / grid)), int(round(LY / grid))
    xc, yc = (np.arange(nx) + 0.5) * grid, (np.arange(ny) + 0.5) * grid
    X, Y = np.meshgrid(xc, yc, indexing="ij")
    in_cyl = (X - CYL[0]) ** 2 + (Y - CYL[1]) ** 2 < CYL[2] ** 2
    in_bar = (X > CYL[0]) & (X < X_TIP) & (np.abs(Y - CYL[1]) < H / 2)
    fluid = ~(in_cyl | in_bar)
    idx = -np.ones((nx, ny), int)
    idx[fluid] = np.arange(fluid.sum())
    n = int(fluid.sum())
    I, J = np.nonzero(fluid)
    c = idx[I, J]
    rows, cols, vals = [], [], []
    sources = np.zeros((n, modes))
    for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        I2, J2 = I + di, J + dj
        inside = (I2 >= 0) & (I2 < nx) & (J2 >= 0) & (J2 < ny)
        if di != 0:  # phi = 0 on the end faces, half a cell away
            end = ~inside if inlet_open else ~inside & (I2 >= nx)
            rows += list(c[end]); cols += list(c[end]); vals += [-2.0] * int(end.sum())
        nb = np.zeros_like(inside)
        nb[inside] = fluid[I2[inside], J2[inside]]
        rows += list(c[nb]) * 2
        cols += list(idx[I2[nb], J2[nb]]) + list(c[nb])
        vals += [1.0] * int(nb.sum()) + [-1.0] * int(nb.sum())
        if dj != 0:  # a bar face: the fluid's normal velocity is the bar's
            face = inside & ~nb
            face &= in_bar[np.clip(I2, 0, nx - 1), np.clip(J2, 0, ny - 1)]
            s = X[I[face], J[face]] - X_ROOT
            for m in range(modes):
                w = np.where(s > 0.0, mode_shape(m + 1, np.clip(s, 0.0, LENGTH)), 0.0)
                np.add.at(sources[:, m], c[face], w * dj * grid)
    A = sp.csc_matrix((vals, (rows, cols)), shape=(n, n))
    if k > 0.0:  # the stencil is grid^2 times the Laplacian
        A = A + (k * grid) ** 2 * sp.identity(n, format="csc")
    lu = spl.splu(A)
    phis = np.column_stack([lu.solve(-sources[:, m]) for m in range(modes)])
    return phis, sources


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--grid", type=float, default=0.002, help="cell size, m")
    ap.add_argument("--modes", type=int, default=3, choices=range(1, 5))
    ap.add_argument("--inlet", choices=("wall", "open"), default="wall",
                    help="the inlet as FSI2's (velocity given: impermeable) or at p = 0")
    ap.add_argument("--sound-speed", type=float, default=None,
                    help="m/s: a compressible fluid (the SPH's c0); each wet frequency is then "
                         "iterated with the added mass at that frequency")
    a = ap.parse_args()
    if a.sound_speed is not None and a.sound_speed <= 0.0:
        ap.error("--sound-speed must be positive (m/s)")

    def added_mass(k):
        phis, sources = potentials(a.grid, a.modes, a.inlet == "open", k)
        ma = RHO * phis.T @ sources
        return 0.5 * (ma + ma.T)

    ma = added_mass(0.0)
    s = np.linspace(0.0, LENGTH, 20001)
    shapes = np.array([mode_shape(m + 1, s) for m in range(a.modes)])
    ms = RHO_S * H * np.trapz(shapes[:, None, :] * shapes[None, :, :], s, axis=2)
    ei = E / (1.0 - NU_S**2) * H**3 / 12.0
    w_dry = np.array([(BETA_L[m] / LENGTH) ** 2 * np.sqrt(ei / (RHO_S * H)) for m in range(a.modes)])
    k = np.diag(w_dry**2 * np.diag(ms))
    w2 = np.sort(sla.eigh(k, ms + ma, eigvals_only=True))
    print(f"grid {a.grid} m, {a.modes} modes, inlet {a.inlet}, bar {X_ROOT:.5f}-{X_TIP} m")
    for m in range(a.modes):
        print(f"mode {m + 1}: dry {w_dry[m] / (2 * np.pi):.4f} Hz (Euler-Bernoulli), "
              f"M_a/M_s {ma[m, m] / ms[m, m]:.3f}, wet {np.sqrt(w2[m]) / (2 * np.pi):.4f} Hz")
    if a.sound_speed is None:
        return
    for m in range(a.modes):
        w = np.sqrt(w2[m])
        for _ in range(8):  # fixed point: the added mass at the mode's own frequency
            mac = added_mass(w / a.sound_speed)
            w_new = np.sqrt(np.sort(sla.eigh(k, ms + mac, eigvals_only=True))[m])
            done = abs(w_new - w) < 1e-6 * w
            w = w_new
            if done:
                break
        print(f"mode {m + 1} at c = {a.sound_speed:g} m/s: M_a/M_s {mac[m, m] / ms[m, m]:.3f}, "
              f"wet {w / (2 * np.pi):.4f} Hz")


if __name__ == "__main__":
    main()
