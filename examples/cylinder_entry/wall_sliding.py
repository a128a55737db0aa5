#!/usr/bin/python3
"""Wall-row sliding in a water-entry run: how fast the water right at the tank's walls moves.

    wall_sliding.py RUN_DIR [RUN_DIR ...] [--label NAME ...] [--plot PNG]

Far from the body the entry's flow is a dipole, u ~ V (a / r)^2: at the bottom of the 8 D tank
(r = 16 a) about 9 mm/s at most, at the side walls (8 a) about 36 mm/s. On a lattice that slides
(examples/hydrostatic_tank: the square lattice) the particle rows along the walls slide past each
other after the impact, faster than that and growing, and can seed a blow-up from the wall.
Per snapshot: the mean |u_x| of the fluid within 4 spacings of the bottom row (|x| < 0.9 of the
half width) and the mean |u_y| within 4 spacings of the side columns (below 1/4 of the depth).
The walls are found from the first snapshot's fluid (its lowest row and outermost columns)."""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import validation_common as vc  # noqa: E402


def series(run):
    dx = vc.read_param(run, "Particle Spacing", within="Geometry")
    paths = vc.snapshot_paths(run)  # one at a time: a D/40 run's snapshots hold GBs together
    first = vc.load_snapshot(paths[0])
    x0 = first["position"][first["kind"] == 0]
    bottom, left, right = x0[:, 1].min(), x0[:, 0].min(), x0[:, 0].max()
    top = x0[:, 1].max()
    centre, half = 0.5 * (left + right), 0.5 * (right - left)
    band = 4 * dx
    rows = []
    for path in paths:
        s = vc.load_snapshot(path)
        f = s["kind"] == 0
        x, u = s["position"][f], s["velocity"][f]
        at_bottom = (x[:, 1] - bottom < band) & (np.abs(x[:, 0] - centre) < 0.9 * half)
        at_sides = ((x[:, 0] - left < band) | (right - x[:, 0] < band)) & (x[:, 1] < bottom + 0.25 * (top - bottom))
        rows.append((s["time"], np.abs(u[at_bottom, 0]).mean(), np.abs(u[at_sides, 1]).mean()))
    return np.array(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--label", action="append", default=[])
    ap.add_argument("--plot")
    a = ap.parse_args()
    labels = a.label + [os.path.basename(os.path.normpath(r)) for r in a.runs[len(a.label):]]
    data = [series(r) for r in a.runs]
    for label, d in zip(labels, data):
        print(f"{label}: t [ms], bottom rows mean |u_x| [mm/s], side columns mean |u_y| [mm/s]")
        for t, b, s in d:
            print(f"  {1e3 * t:7.2f} {1e3 * b:8.2f} {1e3 * s:8.2f}")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4), sharex=True)
        for label, d in zip(labels, data):
            ax[0].semilogy(1e3 * d[1:, 0], 1e3 * d[1:, 1], "o-", label=label)
            ax[1].semilogy(1e3 * d[1:, 0], 1e3 * d[1:, 2], "o-", label=label)
        ax[0].set_title("bottom rows (4 dx): mean |u_x|")
        ax[1].set_title("side columns (4 dx, lowest quarter): mean |u_y|")
        for x in ax:
            x.set_xlabel("t [ms]")
            x.set_ylabel("mm/s")
            x.grid(True, which="both", alpha=0.3)
        ax[0].legend()
        vc.save_figure(fig, a.plot)


if __name__ == "__main__":
    main()
