#!/usr/bin/python3
"""Plots the rigid bodies of one run or several against time: kinetic energy of the body
(translation, rotation) and of the fluid, probe pressure (the body's lowest surface point),
penetration (downward travel of the centre of mass from where it started), vertical velocity and
angular velocity, each run (and each body of it) one curve.

Usage: plot_bodies.py RUN_DIR[:label] [RUN_DIR[:label] ...] --output bodies.png [--body N]
A run is a plunge output folder with bodies.csv and diagnostics.csv. Prints the figure's path.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation_common as vc  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN_DIR or RUN_DIR:label")
    ap.add_argument("--output", required=True)
    ap.add_argument("--body", type=int, help="only this body index (default: all)")
    args = ap.parse_args()

    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5))
    (ax_ke, ax_p, ax_pen), (ax_vy, ax_w, ax_fl) = axes
    for run in args.runs:
        path, _, label = run.partition(":")
        label = label or os.path.basename(os.path.normpath(path))
        if not os.path.exists(os.path.join(path, "bodies.csv")):
            sys.exit(f"plot_bodies.py: {path}: no bodies.csv (not a run with rigid bodies)")
        bodies = vc.read_bodies(path)
        diag = vc.read_diagnostics(path)
        for i, b in enumerate(bodies):
            if args.body is not None and i != args.body:
                continue
            name = label if len(bodies) == 1 else f"{label} body {i}"
            t = b["time"] * 1e3
            line, = ax_ke.plot(t, b["ke_trans"] + b["ke_rot"], label=f"{name}: body total")
            ax_ke.plot(t, b["ke_trans"], "--", color=line.get_color(), label=f"{name}: body translation")
            ax_p.plot(t, b["p_probe"] / 1e3, color=line.get_color(), label=name)
            ax_pen.plot(t, b["y"][0] - b["y"], color=line.get_color(), label=name)  # row 0: the start
            ax_vy.plot(t, b["vy"], color=line.get_color(), label=name)
            ax_w.plot(t, b["wz"], color=line.get_color(), label=name)
        ax_fl.plot(diag["time"] * 1e3, diag["fluid_ke"], label=label)
    for ax, title, unit in [(ax_ke, "kinetic energy of the body", "J/m"), (ax_p, "probe pressure (lowest point)", "kPa"),
                            (ax_pen, "penetration of the centre of mass", "m"), (ax_vy, "vertical velocity", "m/s"),
                            (ax_w, "angular velocity", "rad/s"), (ax_fl, "kinetic energy of the fluid", "J/m")]:
        ax.set_title(title)
        ax.set_xlabel("t [ms]")
        ax.set_ylabel(unit)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    print(f"plot: {args.output}")


if __name__ == "__main__":
    main()
