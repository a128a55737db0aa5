#!/usr/bin/python3
"""Slamming of a cylinder entering at constant speed: Cs = F_y / (0.5 rho V^2 D) against the
penetration h/D = V t / D (t = 0 at first contact, where the run starts), with von Karman (pi),
Wagner (2 pi) and the empirical fit of Campbell & Weynberg (1980),
Cs = 5.15 / (1 + 9.5 h/D) + 0.275 h/D (their drop tests; a common reference for this curve).

Prints the peak Cs and its h/D, and Cs at h/D = 0.05 and 0.1 (each the mean over +-0.01 D, since
the SPH force oscillates from step to step). There is no accepted exact curve to validate against
(theories and experiments differ by a factor 2 at first contact), so the check is a sanity bound,
not a validation target: at h/D = 0.1 Cs must lie within 50 % of Campbell & Weynberg (--target),
which a wrong sign, a missing pressure or viscous part or a factor of 2 in the force would break.
Usage: compare.py DIR [--plot out.png] [--body Cylinder] [--target 0.5]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402


def campbell_weynberg(s):
    return 5.15 / (1 + 9.5 * s) + 0.275 * s


def slamming(run_dir, body):
    D = 2 * vc.read_param(run_dir, "Semi-Axes", within=body)[0]
    V = abs(vc.read_param(run_dir, "Initial Velocity", within=body)[1])
    rho = vc.read_param(run_dir, "Density", within="Fluid")
    b = vc.read_bodies(run_dir)[0]
    s = (b["y"][0] - b["y"]) / D
    return s[1:], b["fy"][1:] / (0.5 * rho * V * V * D)


def at(s, cs, where, half=0.01):
    m = np.abs(s - where) <= half
    return float(np.mean(cs[m])) if m.any() else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--plot")
    ap.add_argument("--body", default="Cylinder")
    ap.add_argument("--target", type=float, default=0.5)
    ap.add_argument("--other", action="append", default=[], help="DIR:label of a further run to plot")
    args = ap.parse_args()
    s, cs = slamming(args.dir, args.body)
    k = int(np.argmax(cs))
    print(f"peak Cs {cs[k]:.3f} at h/D = {s[k]:.4f} (von Karman {np.pi:.3f}, Wagner {2 * np.pi:.3f})")
    for where in (0.05, 0.1):
        ref = campbell_weynberg(where)
        print(f"Cs at h/D = {where}: {at(s, cs, where):.3f} (Campbell & Weynberg {ref:.3f}, "
              f"{100 * (at(s, cs, where) / ref - 1):+.1f} %)")
    ok = vc.check("|Cs / Campbell & Weynberg - 1| at h/D = 0.1", abs(at(s, cs, 0.1) / campbell_weynberg(0.1) - 1),
                  args.target)
    if args.plot:
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        ax.plot(s, cs, lw=0.8, label=os.path.basename(os.path.normpath(args.dir)))
        for other in args.other:
            d, _, label = other.partition(":")
            so, co = slamming(d, args.body)
            ax.plot(so, co, lw=0.8, label=label or d)
        ss = np.linspace(0, max(s.max(), 0.3), 200)
        ax.plot(ss, campbell_weynberg(ss), "k-", label="Campbell & Weynberg (1980)")
        ax.axhline(np.pi, color="k", ls=":", label=r"von Karman $\pi$")
        ax.axhline(2 * np.pi, color="k", ls="--", label=r"Wagner $2\pi$")
        ax.set_xlabel("penetration h/D")
        ax.set_ylabel(r"$C_s = F / (\frac{1}{2}\rho V^2 D)$")
        ax.set_ylim(0, 10)
        vc.save_figure(fig, args.plot)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
