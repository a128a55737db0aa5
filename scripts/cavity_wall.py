#!/usr/bin/python3
"""The cavity's wall in 2D snapshots: how much it undulates, and how much water has broken off it.

    cavity_wall.py CASE_DIR [CASE_DIR ...] [--plot FILE.png]

The paper (section 4.3, figures 13-15): "as the density increases, the undulations on the surface of
the cavity are more pronounced and lead to filament-like breakup of the free surface". Per snapshot
of a run folder (particles_*.h5, with its scene.resolved.xml):
  - the water: the cells of a grid one spacing (dx) wide whose centre lies within WATER_REACH dx of a
    fluid particle (on the hexagonal lattice no point of the water is farther than dx / sqrt(3) =
    0.58 dx from one, so the pool has no holes);
  - the pool: the largest 8-connected body of water cells;
  - the wall: in each row of cells between the body's top and the undisturbed surface, with
    MARGIN_D of each left out, whose cell on the body's vertical line is air, the pool's first cell
    to either side of that line;
  - the undulation: the rms of each wall's x about the straight line fitted to it within D / 2 of
    each row's height, both walls together [D]: the wall's waves shorter than about D, not its
    slope or slow widening (none where the wall is less than D high);
  - the pieces: water not connected to the pool, whose centre is below the surface and within 3 D
    of the body's line, with at least MIN_PIECE particles: drops and filaments shed by the cavity's
    wall. Their number and their water's area [D^2].
The rows (time, rows of wall measured, undulation in D and in dx, pieces, their area) go to the
case's cavity_wall.csv, which keeps the rows of snapshots since deleted: each run measures only
the snapshots it lacks (scripts/study.py, as each case finishes; scripts/park_cases.py, before it
parks a case without its snapshots). Prints the rows; --plot draws the undulation and the pieces
against time, one curve per case.
"""
import argparse
import csv
import glob
import os
import sys

import h5py
import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation_common as vc  # noqa: E402
import water_entry  # noqa: E402

WATER_REACH = 0.75  # [dx] a cell is water within this of a fluid particle
MARGIN_D = 0.25  # [D] rows this close to the body's top or the surface are not wall
MIN_PIECE = 3  # particles: a lone particle off the wall is not a piece
FLUID, BODY = 0, 2  # particle kinds (io/Snapshot.hpp)


def wall_residual(xs, y, window):
    """Each x less the straight line fitted to the wall's points within window / 2 of its height
    (a running linear fit: the wall's slope and slow widening are not undulation)."""
    out = np.empty_like(xs)
    for i, yi in enumerate(y):
        near = np.abs(y - yi) <= 0.5 * window
        slope, offset = np.polyfit(y[near], xs[near], 1) if near.sum() > 2 else (0.0, xs[near].mean())
        out[i] = xs[i] - (slope * yi + offset)
    return out


def measure(x, kind, dx, D, surface=0.0):
    """The wall's undulation [D], its rows, and the pieces (number, area [D^2]) of one 2D snapshot:
    x (n x 2 positions), kind (n: 0 fluid, 1 wall, 2 body)."""
    body = x[kind == BODY]
    cx, top = float(body[:, 0].mean()), float(body[:, 1].max())
    fluid = x[kind == FLUID]
    lo = fluid.min(axis=0) - 2 * dx
    shape = np.ceil((fluid.max(axis=0) + 2 * dx - lo) / dx).astype(int)
    centres = lo + dx * (np.stack(np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij"), -1) + 0.5)
    dist, _ = cKDTree(fluid).query(centres.reshape(-1, 2), distance_upper_bound=WATER_REACH * dx)
    water = np.isfinite(dist).reshape(shape)

    # The pool: the largest 8-connected body of water cells; the rest are pieces broken off.
    labels, n = ndimage.label(water, structure=np.ones((3, 3)))
    pool_label = int(np.argmax(np.bincount(labels.ravel())[1:])) + 1
    pool = labels == pool_label

    # The wall, row by row (index j: y = lo[1] + (j + 0.5) dx): the pool's first cell out from the
    # body's line (column i0) to either side, in the rows where that line is air.
    i0 = int((cx - lo[0]) // dx)
    rows = [j for j in range(shape[1])
            if top + MARGIN_D * D < lo[1] + (j + 0.5) * dx < surface - MARGIN_D * D and not water[i0, j]]
    walls = []
    for side in (-1, 1):
        cols = np.arange(i0, -1, -1) if side < 0 else np.arange(i0, shape[0])
        xs = []
        for j in rows:
            hit = np.nonzero(pool[cols, j])[0]
            xs.append(lo[0] + (cols[hit[0]] + 0.5) * dx if len(hit) else np.nan)
        walls.append(np.array(xs))
    y = lo[1] + (np.array(rows) + 0.5) * dx
    residual = np.concatenate([wall_residual(xs[np.isfinite(xs)], y[np.isfinite(xs)], D) for xs in walls])
    undulation = float(np.sqrt(np.mean(residual ** 2))) if len(rows) * dx >= D else float("nan")

    # The pieces: the other components, near the cavity, with enough particles. Per label, in one
    # pass over the cells: its particles, its cells and its centre.
    particles = np.bincount(labels[tuple(np.floor((fluid - lo) / dx).astype(int).T)], minlength=n + 1)
    ii, jj = np.nonzero(labels)
    k = labels[ii, jj]
    cells = np.bincount(k, minlength=n + 1)
    px = lo[0] + (np.bincount(k, ii, n + 1) / np.maximum(cells, 1) + 0.5) * dx
    py = lo[1] + (np.bincount(k, jj, n + 1) / np.maximum(cells, 1) + 0.5) * dx
    piece = (particles >= MIN_PIECE) & (py < surface) & (np.abs(px - cx) < 3 * D)
    piece[[0, pool_label]] = False
    return undulation / D, len(rows), int(piece.sum()), float(cells[piece].sum() * dx * dx / (D * D))


HISTORY = "cavity_wall.csv"  # in the case's folder, a row per snapshot
FIELDS = ("time", "rows", "undulation_D", "undulation_dx", "pieces", "pieces_area_D2")


def history(case_dir):
    """The rows of CASE_DIR/cavity_wall.csv (plain, or gzipped where a study kept it), one per
    snapshot in time order. The snapshots there that it lacks are measured and the file is written
    again: rows of snapshots since gone (a case parked, scripts/park_cases.py) are kept. None for a
    3D run."""
    s = water_entry.scene_values(case_dir)
    if s["dim"] != 2:
        return None
    rows = []
    if any(os.path.exists(os.path.join(case_dir, HISTORY + z)) for z in ("", ".gz")):
        with vc.open_text(os.path.join(case_dir, HISTORY)) as f:  # the plain file, or else the gzipped
            rows = [{k: (int(v) if k in ("rows", "pieces") else float(v)) for k, v in r.items()}
                    for r in csv.DictReader(f)]
    known = [r["time"] for r in rows]
    new = []
    for path in glob.glob(os.path.join(case_dir, "particles_*.h5")):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
        if t <= 0 or any(abs(t - k) <= 1e-12 for k in known):
            continue
        d = vc.load_snapshot(path)
        und, n, pieces, area = measure(d["position"][:, :2], d["kind"], s["dx"], s["D"], s["surface"])
        new.append({"time": d["time"], "rows": n, "undulation_D": und, "undulation_dx": und * s["D"] / s["dx"],
                    "pieces": pieces, "pieces_area_D2": area})
    rows = sorted(rows + new, key=lambda r: r["time"])
    if new:
        tmp = os.path.join(case_dir, HISTORY + ".tmp")
        with open(tmp, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            w.writerows({k: repr(v) for k, v in r.items()} for r in rows)
        os.replace(tmp, os.path.join(case_dir, HISTORY))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--plot")
    a = ap.parse_args()
    curves = {}
    for case in a.cases:
        rows = history(case)
        if rows is None:
            raise SystemExit(f"{case}: a 3D run; cavity_wall.py measures 2D snapshots")
        print(f"{case}:\n  t [ms]  rows  undulation [D]  [dx]  pieces  their area [D^2]")
        for r in rows:
            print(f"  {r['time'] * 1e3:6.1f}  {r['rows']:4d}  {r['undulation_D']:14.4f}  {r['undulation_dx']:4.2f}  "
                  f"{r['pieces']:6d}  {r['pieces_area_D2']:.4f}")
        curves[os.path.basename(os.path.normpath(case))] = rows
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axs = plt.subplots(1, 2, figsize=(10, 3.8))
        for name, rows in curves.items():
            t = [r["time"] * 1e3 for r in rows]
            axs[0].plot(t, [r["undulation_D"] for r in rows], label=name)
            axs[1].plot(t, [r["pieces"] for r in rows], label=name)
        axs[0].set_ylabel("cavity wall's undulation / D")
        axs[1].set_ylabel("pieces of water off the wall")
        for ax in axs:
            ax.set_xlabel("t [ms]")
        vc.save_figure(fig, a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
