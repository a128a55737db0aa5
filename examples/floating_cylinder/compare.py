#!/usr/bin/python3
"""Floating cylinder: the draft d (depth of the body's lowest point below the water level) after
its release at t = 0, against Archimedes, and the spurious motion.

Water level: the level the fluid's volume implies, L = (sum of fluid particle volumes + the body's
submerged area A(d)) / tank width, solved together with d = L - (y_c - R) (y_c the centre of mass
from bodies.csv); the fluid volume from diagnostics.csv (column volume). Archimedes: A(d) =
(rho_body / rho_water) pi R^2, with A(d) = R^2 acos((R - d)/R) - (R - d) sqrt(2 R d - d^2)
(for density 500: d = R).
Targets over 0 <= t <= end: max |d - d_Archimedes| <= 2 % of D; max body speed <= 1e-3 sqrt(g D)
(--speed-target). The fluid's max speed (diagnostics max_speed, t >= 0) is reported, not a target:
it is set by the few particles where the surface meets the body (examples/floating_cylinder/README.md).
Usage: compare.py DIR [--plot out.png] [--body Cylinder] [--tank Tank] [--speed-target 1e-3]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import brentq

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402

G = 9.81


def submerged(d, R):
    d = np.clip(d, 0.0, 2 * R)
    return R * R * np.arccos((R - d) / R) - (R - d) * np.sqrt(np.maximum(2 * R * d - d * d, 0.0))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--plot")
    ap.add_argument("--body", default="Cylinder")
    ap.add_argument("--tank", default="Tank")
    ap.add_argument("--speed-target", type=float, default=1e-3, help="in units of sqrt(g D)")
    args = ap.parse_args()

    R = vc.read_param(args.dir, "Semi-Axes", within=args.body)[0]
    D = 2 * R
    rho_b = vc.read_param(args.dir, "Density", within=args.body)
    rho_w = vc.read_param(args.dir, "Density", within="Fluid")
    lo = vc.read_param(args.dir, "Lower Corner", within=args.tank)
    hi = vc.read_param(args.dir, "Upper Corner", within=args.tank)
    width = hi[0] - lo[0]
    d_arch = brentq(lambda d: submerged(d, R) - rho_b / rho_w * np.pi * R * R, 0.0, 2 * R)

    b = vc.read_bodies(args.dir)[0]
    diag = vc.read_diagnostics(args.dir)
    t = b["time"]
    after = t >= -1e-12
    volume = np.interp(t, diag["time"], diag["volume"], left=diag["volume"][0])
    drafts = []
    for yc, vol in zip(b["y"], volume):
        f = lambda d: (vol + submerged(d, R)) / width + lo[1] - (yc - R) - d
        drafts.append(brentq(f, -R, 3 * R))
    drafts = np.array(drafts)
    scale = np.sqrt(G * D)
    body_speed = np.hypot(b["vx"], b["vy"])
    fluid = diag["time"] >= 0
    dev = np.abs(drafts[after] - d_arch) / D
    print(f"Archimedes draft {d_arch:.5f} m ({d_arch / D:.4f} D); simulated at t = 0: {drafts[after][0]:.5f} m, "
          f"at the end (t = {t[-1]:.3f} s): {drafts[-1]:.5f} m")
    ok = vc.check("max |draft - Archimedes| / D over the run", dev.max(), 0.02)
    ok = vc.check("max body speed / sqrt(g D) after release", body_speed[after].max() / scale, args.speed_target) and ok
    print(f"info  max fluid speed / sqrt(g D) after release: {diag['max_speed'][fluid].max() / scale:.4g}")
    if args.plot:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
        a1.plot(t[after], drafts[after] / D, label="simulated")
        a1.axhline(d_arch / D, color="k", ls="--", label="Archimedes")
        a1.fill_between(t[after], d_arch / D - 0.02, d_arch / D + 0.02, color="0.85", label="target +-2 % of D")
        a1.set_xlabel("t [s]")
        a1.set_ylabel("draft / D")
        a2.semilogy(t[after], np.maximum(body_speed[after], 1e-9) / scale, label="body speed")
        a2.semilogy(diag["time"][fluid], np.maximum(diag["max_speed"][fluid], 1e-9) / scale, label="fluid max speed")
        a2.axhline(args.speed_target, color="k", ls="--", label="target")
        a2.set_xlabel("t [s]")
        a2.set_ylabel(r"speed / $\sqrt{gD}$")
        vc.save_figure(fig, args.plot)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
