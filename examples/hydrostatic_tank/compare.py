#!/usr/bin/python3
"""Hydrostatic tank: compare the fluid pressure of the last snapshot with p = rho g (H - z), z the
vertical (last) axis: y in 2D, z in 3D (rho = 1000, g = 9.81, H and the widths = the "Water"
block's Upper Corner; defaults 1.0).

Only particles away from the first particle layer are compared: more than 1.5 dx below the free
surface (the top particle of their column of width 2 dx per horizontal axis, which, when the
column is whole, holds a top-layer particle on the square, hexagonal, face-centred cubic and
body-centred tetragonal lattices, whose neighbours in a layer are at most 1.12 dx apart) and at least 3 dx from every side wall.
Targets: max |p - exact| / (rho g H) <= 1 %; max over the run of diagnostics max_speed
< 1e-3 sqrt(g H); free-surface flatness (std of the top-layer heights about their mean, over the whole columns:
a part column at the far side can miss the top layer of a staggered 3D lattice) < 0.1 dx.
With Time Stepping/Settling Time the run starts at t < 0 with damped settling; the speed target
is checked on t >= 0 (from rest at the settled state) and the settling phase is reported apart.
Usage: compare.py DIR [--plot out.png]
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402

RHO, G = 1000.0, 9.81


def main():
    args = vc.compare_arguments(__doc__, "hydrostatic_tank")

    dx = vc.read_param(args.dir, "Particle Spacing")
    snap = vc.load_snapshot(vc.snapshot_paths(args.dir)[-1])
    fluid = snap["kind"] == 0
    pos = snap["position"][fluid]
    dim = pos.shape[1]
    upper = vc.read_param(args.dir, "Upper Corner", within="Water", default=np.ones(dim))
    widths, H = [float(w) for w in upper[:-1]], float(upper[-1])
    horizontal, y = pos[:, :-1], pos[:, -1]
    p = snap["pressure"][fluid]
    print(f"last snapshot: step {snap['step']}, t = {snap['time']:.4g} s; dx = {dx:g}, H = {H:g}, "
          f"widths = {', '.join(f'{w:g}' for w in widths)}")

    # top layer: highest fluid particle of each column of width 2 dx
    col = np.floor(horizontal / (2 * dx)).astype(int)
    cols, which = np.unique(col, axis=0, return_inverse=True)
    which = which.ravel()
    top = np.full(len(cols), -np.inf)
    np.maximum.at(top, which, y)
    below = top[which] - y > 1.5 * dx
    away = np.all((horizontal >= 3 * dx) & (horizontal <= np.array(widths) - 3 * dx), axis=1)
    sel = below & away
    exact = RHO * G * (H - y)
    err = np.abs(p - exact) / (RHO * G * H)
    print(f"compared {sel.sum()} of {fluid.sum()} fluid particles")

    print("\n  depth bin [m]      n   max err   mean err")
    depth = H - y[sel]
    edges = np.linspace(0.0, H, 11)
    for lo, hi in zip(edges[:-1], edges[1:]):
        b = (depth >= lo) & (depth < hi)
        if b.any():
            print(f"  {lo:5.2f} - {hi:5.2f}  {b.sum():5d}  {100 * err[sel][b].max():7.3f} %  {100 * err[sel][b].mean():7.3f} %")
    max_err, mean_err = float(err[sel].max()), float(err[sel].mean())
    print(f"\nmean |p - exact| / (rho g H) = {100 * mean_err:.3f} %")

    diag = vc.read_diagnostics(args.dir)
    settling = diag["time"] <= 0.0
    if settling.any():
        print(f"settling (t = {diag['time'][0] - diag['dt'][0]:.3g} ... 0 s, damped): max speed "
              f"{diag['max_speed'][settling].max():.4g} m/s, at t = 0 {diag['max_speed'][settling][-1]:.3g} m/s")
    vmax = float(diag["max_speed"][~settling].max())
    # Flatness over the whole columns only: a part column at the far side of a staggered lattice
    # (3D) can hold no particle of the top layer, and its top is then the layer below.
    whole = np.all((cols >= 0) & ((cols + 1) * 2 * dx <= np.array(widths) + 1e-9 * dx), axis=1)
    surface = top[whole]
    flat = float(np.std(surface))
    print(f"top layer: {surface.size} whole columns of 2 dx, mean height {surface.mean():.5f} m, "
          f"std {flat:.3g} m = {flat / dx:.3g} dx")
    print()
    ok = vc.check("max |p - exact| / (rho g H)", max_err, 0.01)
    ok &= vc.check("max speed over the run (t >= 0) [m/s]", vmax, 1e-3 * np.sqrt(G * H), strict=True)
    ok &= vc.check("free-surface std / dx", flat / dx, 0.1, strict=True)

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=110)
    a1.plot(p[~sel], y[~sel], ".", ms=2, color="0.7", label="sim (not compared)")
    a1.plot(p[sel], y[sel], ".", ms=2, color="C0", label="sim (compared)")
    yy = np.linspace(0, H, 50)
    a1.plot(RHO * G * (H - yy), yy, "-", color="C3", label=r"exact $\rho g (H-z)$")
    a1.set_xlabel("p [Pa]")
    a1.set_ylabel("height [m]")
    a1.set_title(f"t = {snap['time']:.3g} s: max err {100 * max_err:.2f} %")
    a1.legend()
    a1.grid(alpha=0.3)
    a2.semilogy(diag["time"], np.maximum(diag["max_speed"], 1e-12), color="C0", label="max speed")
    a2.axhline(1e-3 * np.sqrt(G * H), color="C3", ls="--", label=r"target $10^{-3}\sqrt{gH}$")
    if settling.any():
        a2.axvspan(diag["time"][0], 0.0, color="0.9", label="settling (damped)")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("max speed [m/s]")
    a2.legend()
    a2.grid(alpha=0.3)
    vc.finish(fig, args.plot, ok)


if __name__ == "__main__":
    main()
