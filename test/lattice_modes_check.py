#!/usr/bin/python3
"""examples/hydrostatic_tank/lattice_modes.py checked three ways (no run of plunge needed):
1. its frozen-pressure Jacobian J of a set of particles against a finite difference of the symmetric
   gradient's acceleration (layer_response.Gradient, written separately), on a jittered 2D and 3D
   patch with uneven pressures: the pair Hessian's W'' and signs;
2. the snapshot path against the ideal-lattice path: on a periodic box of the 2D hexagonal lattice
   under a uniform pressure, the eigenvalues of J are those of -p K(q) / rho over the box's wave
   vectors, the same numbers from two constructions;
3. the table's verdict on the two 2D lattices the hydrostatic tank measured: the square lattice
   with Wendland C4 at h = 2 dx slides (its margin negative) and the hexagonal one keeps still
   (positive; README, the 2D tank), and in 3D the body-centred tetragonal c/a = 1.8 at h = 1.5 dx
   has the negative margin whose mode the walled box showed.
Exit status 0 when all hold."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "hydrostatic_tank")
sys.path.insert(0, EXAMPLE)
import lattice_modes as lm  # noqa: E402
from layer_response import Gradient  # noqa: E402


def jacobian_against_difference(dim, kernel):
    rng = np.random.default_rng(7)
    dx, h = 0.02, 0.03
    n = 5
    grid = np.stack(np.meshgrid(*[np.arange(n)] * dim, indexing="ij"), -1).reshape(-1, dim) * dx
    x = grid + rng.uniform(-0.15, 0.15, grid.shape) * dx
    p = 1000.0 + 300.0 * rng.uniform(size=len(x))
    free = np.arange(len(x))
    J, _ = lm.snapshot_jacobian(x, p, dx, h, kernel, [np.zeros(dim)], free)
    J = J.toarray()
    V = np.full(len(x), dx ** dim)
    dwdr = lm.derivatives
    worst = 0.0
    for axis in range(dim):
        e = np.eye(dim)[axis]
        grad = Gradient(V, lambda r: dwdr(kernel, dim, r, h)[0], h, [np.zeros(dim)], e)
        for b in (0, len(x) // 2):
            for u in range(dim):
                eps = 1e-7
                xp, xm = x.copy(), x.copy()
                xp[b, u] += eps
                xm[b, u] -= eps
                fd = (grad.accel(xp, p, free) - grad.accel(xm, p, free)) / (2 * eps)
                col = J[axis::dim, dim * b + u]
                worst = max(worst, np.abs(fd - col).max() / np.abs(J).max())
    ok = worst < 1e-5
    print(f"1. {dim}D {kernel}: J against the finite difference of the acceleration, largest misfit "
          f"{worst:.1e} of J's largest entry (limit 1e-5): {'ok' if ok else 'FAILED'}")
    return ok


def box_against_bloch():
    kernel, hf, dx, p = "Wendland C4", 2.0, 0.02, 2000.0
    A = lm.lattice("hexagonal", dx)
    nx, ny = 8, 8
    ij = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij"), -1).reshape(-1, 2)
    x = ij @ A
    spans = [nx * A[0], ny * A[1]]
    shifts = [i * spans[0] + j * spans[1] for i in (-1, 0, 1) for j in (-1, 0, 1)]
    J, _ = lm.snapshot_jacobian(x, np.full(len(x), p), dx, hf * dx, kernel, shifts, np.arange(len(x)))
    box = np.sort(np.linalg.eigvalsh(J.toarray()))
    B = 2 * np.pi * np.linalg.inv(A).T
    f = np.stack(np.meshgrid(np.arange(nx) / nx, np.arange(ny) / ny, indexing="ij"), -1).reshape(-1, 2)
    K, _ = lm.bloch(kernel, hf * dx, A, f @ B)
    bloch = np.sort(np.concatenate([-np.linalg.eigvalsh(k) for k in K]) * p * dx ** 2 / lm.RHO)
    misfit = np.abs(box - bloch).max() / np.abs(box).max()
    ok = misfit < 1e-8
    print(f"2. periodic hexagonal box ({len(x)} particles) against the plane waves: largest misfit {misfit:.1e} "
          f"of the largest eigenvalue (limit 1e-8): {'ok' if ok else 'FAILED'}")
    return ok


def verdicts():
    ok = True
    for name, ratio, hf, sign, why in [
            ("square", 1.0, 2.0, -1, "the 2D square lattice slides"),
            ("hexagonal", 1.0, 2.0, +1, "the 2D hexagonal tank keeps still"),
            ("body-centred tetragonal", 1.8, 1.5, -1, "the walled 3D box's deep layers moved")]:
        k, shear = lm.margin("Wendland C4", hf, lm.lattice(name, 1.0, ratio))[:2]
        m = k if k < 0 else shear
        good = np.sign(m) == sign
        ok = ok and good
        print(f"3. {name} (c/a {ratio:g}), Wendland C4, h = {hf:g} dx: margin {m:+.5f}, expected "
              f"{'negative' if sign < 0 else 'positive'} ({why}): {'ok' if good else 'FAILED'}")
    return ok


def main():
    ok = all([jacobian_against_difference(2, "Wendland C2"), jacobian_against_difference(3, "Wendland C4"),
              box_against_bloch(), verdicts()])
    print("lattice_modes checks: " + ("all hold" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
