#!/usr/bin/python3
"""Greenhow & Lin (1983) cylinder entry: the penetration pen = (y0 - y)/D of the body's centre of
mass against T = t sqrt(g/D) (t = 0 at first contact, where the run starts), compared with the
experiment (reference/greenhow_lin_rho500.csv) at each reference point with T <= --t-max (1.1).

Target: |pen_sim - pen_ref| <= 0.05 (5 % of D) at every such point (--target). The body is the
block named --body (Cylinder); D = 2 x its first semi-axis. Usage:
    compare.py DIR [--plot out.png] [--target 0.05] [--t-max 1.1] [--body Cylinder] [--other DIR:label]...
--other adds further runs to the plot (e.g. other resolutions or a wider tank).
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

G = 9.81


def penetration(run_dir, body_name):
    """(T, pen, D) of the run's body 0 (the block BODY_NAME gives y0 and D)."""
    D = 2.0 * vc.read_param(run_dir, "Semi-Axes", within=body_name)[0]
    b = vc.read_bodies(run_dir)[0]  # row 0: the start (t = 0, first contact)
    return b["time"] * np.sqrt(G / D), (b["y"][0] - b["y"]) / D, D


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--plot")
    ap.add_argument("--target", type=float, default=0.05)
    ap.add_argument("--t-max", type=float, default=1.1)
    ap.add_argument("--body", default="Cylinder")
    ap.add_argument("--other", action="append", default=[], help="DIR:label of a further run to plot")
    args = ap.parse_args()

    ref = vc.read_csv(os.path.join(HERE, "reference", "greenhow_lin_rho500.csv"))
    T, pen, D = penetration(args.dir, args.body)
    use = ref["T"] <= args.t_max + 1e-9
    worst, ok = 0.0, True
    print(f"{'T':>7} {'pen (exp)':>10} {'pen (sim)':>10} {'dev / D':>9}")
    for Tr, pr in zip(ref["T"][use], ref["pen"][use]):
        if Tr > T[-1]:
            print(f"{Tr:7.4f} {pr:10.4f} {'(not reached)':>10}")
            ok = False
            continue
        ps = np.interp(Tr, T, pen)
        worst = max(worst, abs(ps - pr))
        print(f"{Tr:7.4f} {pr:10.4f} {ps:10.4f} {ps - pr:+9.4f}")
    ok = vc.check(f"largest |penetration deviation| / D up to T = {args.t_max}", worst, args.target) and ok

    if args.plot:
        fig, ax = plt.subplots(figsize=(6, 4.2))
        ax.plot(ref["T"], ref["pen"], "ko", label="Greenhow & Lin (1983)")
        ax.plot(T, pen, "-", label=os.path.basename(os.path.normpath(args.dir)))
        for other in args.other:
            d, _, label = other.partition(":")
            To, po, _ = penetration(d, args.body)
            ax.plot(To, po, "--", label=label or d)
        ax.set_xlabel(r"$T = t\,\sqrt{g/D}$")
        ax.set_ylabel(r"penetration $(y_0 - y)/D$")
        ax.set_xlim(0, max(1.25, args.t_max))
        vc.save_figure(fig, args.plot)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
