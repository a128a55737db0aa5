#!/usr/bin/python3
"""Render 2D plunge snapshots (particles_NNNNNN.h5) to PNG: fluid coloured by pressure or
speed, walls grey, bodies dark. Usage:
    render.py OUTPUT_DIR [--field pressure|speed] [--every N] [--out FRAMES_DIR]
    render.py SNAPSHOT.h5 [--field ...] [--out FILE.png]
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from validation_common import load_snapshot as load, snapshot_paths  # noqa: E402


def render(path, png, field, limits=None, vmax=None):
    d = load(path)
    x = d["position"]
    if x.shape[1] != 2:
        raise SystemExit(f"{path}: render.py draws 2D snapshots; use ParaView (particles.xmf) for 3D")
    kind = d["kind"]
    fluid = kind == 0
    fig, ax = plt.subplots(figsize=(8, 6), dpi=110)
    size = max(0.5, 4.0e4 / max(len(x), 1))
    ax.scatter(x[kind == 1, 0], x[kind == 1, 1], s=size, c="0.6", marker="s", linewidths=0)
    ax.scatter(x[kind == 2, 0], x[kind == 2, 1], s=size, c="0.15", linewidths=0)
    if field == "speed":
        values, label = np.linalg.norm(d["velocity"][fluid], axis=1), "speed [m/s]"
    else:
        values, label = d["pressure"][fluid], "pressure [Pa]"
    sc = ax.scatter(x[fluid, 0], x[fluid, 1], s=size, c=values, cmap="viridis", linewidths=0,
                    vmin=0 if field == "speed" else None, vmax=vmax)
    fig.colorbar(sc, ax=ax, label=label)
    ax.set_aspect("equal")
    if limits is not None:
        ax.set_xlim(limits[0], limits[1])
        ax.set_ylim(limits[2], limits[3])
    ax.set_title(f"t = {d['time']:.4f} s (step {d['step']})")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("path")
    ap.add_argument("--field", choices=["pressure", "speed"], default="pressure")
    ap.add_argument("--every", type=int, default=1, help="render every N-th snapshot")
    ap.add_argument("--out", help="PNG file (one snapshot) or frames folder (a run's output)")
    a = ap.parse_args()
    if os.path.isfile(a.path):
        render(a.path, a.out or os.path.splitext(a.path)[0] + ".png", a.field)
        return
    files = snapshot_paths(a.path)
    out = a.out or os.path.join(a.path, "frames")
    os.makedirs(out, exist_ok=True)
    # One frame size for the whole sequence: the domain the particles ever visit.
    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for f in files[:: max(1, len(files) // 10)] + [files[-1]]:
        x = load(f)["position"]
        lo, hi = np.minimum(lo, x.min(0)), np.maximum(hi, x.max(0))
    pad = 0.02 * (hi - lo).max()
    limits = (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad)
    for i, f in enumerate(files[:: a.every]):
        render(f, os.path.join(out, f"frame_{i:05d}.png"), a.field, limits)
    print(f"{len(files[::a.every])} frames in {out}")


if __name__ == "__main__":
    main()
