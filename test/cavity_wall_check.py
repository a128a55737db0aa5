#!/usr/bin/python3
"""scripts/cavity_wall.py's measurement on made-up 2D snapshots at D / dx = 40: a pool on the
hexagonal lattice with a cavity 1.5 D wide from the surface down to a body 4 D deep.
  - straight walls: the undulation is the lattice's own, under half a spacing (the grid's cells are
    one spacing, the rows of the lattice alternate by half one);
  - walls waving by A = 0.1 D with a wavelength of D / 2: the undulation is A / sqrt(2) (a sine's
    rms), to 15 % (the cells' quantisation, and a running fit over D that is two wavelengths);
  - 20 particles off the wall inside the cavity are one piece, a lone particle none, and a drop
    above the surface is not counted.
Exit status 0 when all hold."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import cavity_wall  # noqa: E402

D, dx = 0.0254, 0.0254 / 40
ok = True


def scene(wall, extra=()):
    """Fluid on the hexagonal lattice in |x| < 4 D, -8 D < y < 0, but for |x| < wall(y) above the
    body; the body a disc of D at 4 D depth; extra: more fluid particles."""
    rows = np.arange(-8 * D, 0.0, dx * math.sqrt(3) / 2)
    pts = [(x + (0.5 * dx if k % 2 else 0.0), y) for k, y in enumerate(rows) for x in np.arange(-4 * D, 4 * D, dx)]
    pts = np.array([(x, y) for x, y in pts if not (y > -4.5 * D and abs(x) < wall(y))] + list(extra))
    body = np.array([(x, y) for x in np.arange(-D, D, dx) for y in np.arange(-5 * D, -3 * D, dx)
                     if x * x + (y + 4 * D) ** 2 < (D / 2) ** 2])
    x = np.vstack([pts, body])
    kind = np.r_[np.zeros(len(pts), int), np.full(len(body), 2)]
    return x, kind


def check(what, good, value):
    global ok
    print(f"{'ok    ' if good else 'FAILED'} {what}: {value}")
    ok = ok and good


und, rows, pieces, _ = cavity_wall.measure(*scene(lambda y: 0.75 * D), dx, D)
check("straight walls: the lattice's undulation, under half a spacing", und * D / dx < 0.5 and rows > 100,
      f"{und * D / dx:.3f} dx over {rows} rows")
A = 0.1 * D
und, rows, pieces, _ = cavity_wall.measure(*scene(lambda y: 0.75 * D + A * math.sin(2 * math.pi * y / (0.5 * D))), dx, D)
check("walls waving by 0.1 D: A / sqrt(2) = 0.0707 D to 15 %", abs(und / (A / D / math.sqrt(2)) - 1) < 0.15,
      f"{und:.4f} D")
drop = [(-0.2 * D + i * dx, -2 * D + j * dx) for i in range(5) for j in range(4)]
lone = [(0.3 * D, -1.5 * D)]
spray = [(i * dx, 0.5 * D + j * dx) for i in range(5) for j in range(4)]
und, rows, pieces, area = cavity_wall.measure(*scene(lambda y: 0.75 * D, drop + lone + spray), dx, D)
check("20 particles inside the cavity one piece; a lone one and a drop above the surface none",
      pieces == 1 and 0 < area < 40 * (dx / D) ** 2, f"{pieces} piece(s), {area / (dx / D) ** 2:.0f} dx^2")
sys.exit(0 if ok else 1)
