#!/usr/bin/python3
"""Hydrostatic tank: which lattice a fluid at rest can keep, from its stiffness to every small motion
at frozen pressure (a diagnostic).

A motion of the particles that leaves every Shepard (density) sum unchanged to first order has no
divergence, so the pressure equation does not answer it; only the symmetric gradient's own pressure
terms, a = -(1/rho) sum_b V_b (p_a + p_b) grad W_ab (Eq. 5), do. At frozen pressure p the fluid's
linear dynamics is x'' = J x with J the derivative of that acceleration: a block per neighbour pair,
    d a_a / d x_b = (V_b / rho) (p_a + p_b) H(r_ab),   H = W'' e e^T + (W' / r) (I - e e^T),
and d a_a / d x_a = -sum_b of the same. A mode of stiffness k = -eigenvalue < 0 grows at sqrt(-k).

--table (default): on the ideal lattices under a uniform p, a plane wave u exp(i q.r) has the
  stiffness matrix K(q) = (2 p V / rho) sum_b H(r_b) (1 - cos q.r_b) and changes the density sums by
  c(q) = sum_b sin(q.r_b) grad W(r_b) . u. The least eigenvalue of K(q) over the polarizations u
  orthogonal to c(q), and over the wave vectors q of the Brillouin zone, is printed per unit
  p / (rho dx^2): negative, the deep fluid leaves the lattice in that wave at sqrt(-k p / (rho dx^2))
  whatever the pressure equation does. Where none is negative (k -> 0 as q -> 0), the margin is the
  least k / |q dx|^2, a shear stiffness per unit p q^2 / rho. 2D: the square and
  hexagonal lattices; 3D: the simple cubic one and the body-centred tetragonal ones of c/a 1
  (body-centred cubic), 1.2, sqrt(2) (face-centred cubic), 1.6, 1.8 and 2; Wendland C2 and C4,
  h = 1.3 ... 2.5 dx.
--snapshot RUN/particles_N.h5: J of a run's snapshot (its own positions and pressures; solids held
  in place, the scene's periodic images, volumes dx^dim as plunge's lattices give them;
  RUN/scene.resolved.xml gives dx, h and the kernel) and its
  most unstable modes, with where they sit, how horizontal they are and how much they change the
  density sums. --below Z keeps the fluid under height Z free (the rest held): a smaller matrix.
Usage: lattice_modes.py [--table] [--nq 24]
       lattice_modes.py --snapshot RUN/particles_N.h5 [--below Z] [--modes 4]
"""
import argparse
import os
import sys

import h5py
import numpy as np
import scipy.linalg
import scipy.sparse
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402
from layer_response import kernel_dwdr, periodic_shifts  # noqa: E402

RHO = 1000.0
KERNELS = ("Wendland C2", "Wendland C4")
H_FACTORS = (1.3, 1.5, 1.75, 2.0, 2.25, 2.5)


def derivatives(kernel, dim, r, h):
    """W'(r) and W''(r) of the DIM-dimensional Wendland kernel (W'' by central difference)."""
    f = kernel_dwdr(kernel, dim, h)
    eps = 1e-6 * h
    return f(r), (f(r + eps) - f(r - eps)) / (2 * eps)


def pair_hessians(kernel, r, h):
    """H(r_b) (the Hessian of W) and grad W(r_b) for the separations r (n x dim)."""
    d = np.linalg.norm(r, axis=1)
    e = r / d[:, None]
    w1, w2 = derivatives(kernel, r.shape[1], d, h)
    ee = e[:, :, None] * e[:, None, :]
    eye = np.eye(r.shape[1])
    return w2[:, None, None] * ee + (w1 / d)[:, None, None] * (eye - ee), w1[:, None] * e


def lattice(name, dx, ratio=1.0):
    """Primitive vectors (rows) of the named ideal lattice with volume dx^dim per particle, as
    core/Lattice.cpp builds it (body-centred tetragonal: square layers of edge a, c/2 apart)."""
    if name == "square":
        return np.eye(2) * dx
    if name == "hexagonal":
        a = dx * np.sqrt(2.0 / np.sqrt(3.0))
        return np.array([[a, 0.0], [a / 2, a * np.sqrt(3.0) / 2]])
    if name == "cubic":
        return np.eye(3) * dx
    a = (2.0 * dx ** 3 / ratio) ** (1.0 / 3.0)  # body-centred tetragonal: a^2 c / 2 = dx^3
    c = ratio * a
    return np.array([[a, 0.0, 0.0], [0.0, a, 0.0], [a / 2, a / 2, c / 2]])


def neighbours(A, reach):
    dim = len(A)
    n = int(np.ceil(reach / min(np.abs(np.linalg.eigvalsh(A @ A.T)) ** 0.5))) + 2
    ijk = np.stack(np.meshgrid(*[np.arange(-n, n + 1)] * dim, indexing="ij"), -1).reshape(-1, dim)
    r = ijk @ A
    d = np.linalg.norm(r, axis=1)
    return r[(d > 1e-12 * reach) & (d < reach)]


def bloch(kernel, h, A, q):
    """For the lattice of primitive vectors A (rows) and the wave vectors q (rows): the sums
    S(q) = 2 sum_b H(r_b) (1 - cos q.r_b), whose p V / rho times is the stiffness matrix K(q), and
    c(q) = sum_b sin(q.r_b) grad W(r_b), the density sums' change per unit displacement."""
    r = neighbours(A, 2 * h)
    H, G = pair_hessians(kernel, r, h)
    phase = q @ r.T
    return 2.0 * np.einsum("qb,bij->qij", 1 - np.cos(phase), H), np.einsum("qb,bi->qi", np.sin(phase), G)


def margin(kernel, hf, A, nq=24):
    """The lattice's least stiffness over the Brillouin zone and over the polarizations that keep the
    density sums (A in units of dx), as (k, shear, f, u): k the least eigenvalue per unit
    p / (rho dx^2) (negative: the deep fluid grows at sqrt(-k p / (rho dx^2))), shear the least
    eigenvalue over |q dx|^2 (per unit p q^2 / rho: the lattice's shear stiffness under pressure,
    finite as q -> 0, which measures the margin where k is not negative), f the wave vector of the
    least k in reciprocal-lattice coordinates and u its polarization."""
    dim = len(A)
    B = 2 * np.pi * np.linalg.inv(A).T
    f = np.stack(np.meshgrid(*[np.arange(nq) / nq - 0.5] * dim, indexing="ij"), -1).reshape(-1, dim)
    f = f[np.abs(f).sum(1) > 0]
    q = f @ B
    K, c = bloch(kernel, hf, A, q)  # V = 1: per unit p / rho
    cn = np.linalg.norm(c, axis=1)
    u = np.where(cn[:, None] > 1e-9 * cn.max(), c / np.maximum(cn, 1e-300)[:, None], 0.0)
    P = np.eye(dim)[None] - u[:, :, None] * u[:, None, :]
    # the polarizations orthogonal to c: P K P, with the direction of c itself pushed far up
    lam, vec = np.linalg.eigh(P @ K @ P + 1e9 * u[:, :, None] * u[:, None, :])
    i = int(np.argmin(lam[:, 0]))
    return lam[i, 0], (lam[:, 0] / (q ** 2).sum(1)).min(), f[i], vec[i][:, 0]


def table(nq):
    cases = [("2D", "square", 1.0), ("2D", "hexagonal", 1.0), ("3D", "cubic", 1.0)] + \
            [("3D", "body-centred tetragonal", r) for r in (1.0, 1.2, np.sqrt(2.0), 1.6, 1.8, 2.0)]
    print("Least frozen stiffness k of the motions that keep the density sums, over the Brillouin zone, per unit "
          "p / (rho dx^2) (negative: the deep fluid leaves the lattice at sqrt(-k p / (rho dx^2))); where none is "
          "negative, the least shear stiffness per unit p q^2 / rho in brackets")
    print("| lattice | kernel | " + " | ".join(f"h = {h:g} dx" for h in H_FACTORS) + " |")
    print("|---|---|" + "---|" * len(H_FACTORS))
    for dim, name, ratio in cases:
        A = lattice(name, 1.0, ratio)
        label = f"{dim} {name}" + (f" c/a {ratio:.3g}" if name.startswith("body") else "")
        for kernel in KERNELS:
            cells = []
            for hf in H_FACTORS:
                k, shear = margin(kernel, hf, A, nq)[:2]
                cells.append(f"**{k:+.1e}**" if k < 0 else f"stable ({shear:+.1e})")
            print(f"| {label} | {kernel} | " + " | ".join(cells) + " |", flush=True)


def snapshot_jacobian(x, p, dx, h, kernel, shifts, free):
    """J (sparse, a dim x dim block per pair of the FREE particles) and C (the density sums'
    derivative, one row per free particle) of particles at X with frozen pressures P; the others are
    held in place, SHIFTS are the periodic images."""
    dim = x.shape[1]
    n = len(x)
    index = -np.ones(n, int)
    index[free] = np.arange(len(free))
    X = np.concatenate([x + s for s in shifts])
    tree = cKDTree(X)
    V = dx ** dim
    uu, vv = [m.ravel() for m in np.meshgrid(range(dim), range(dim), indexing="ij")]
    rows, cols, vals, crow, ccol, cval = [], [], [], [], [], []
    for i, a in enumerate(free):
        nb = np.array(tree.query_ball_point(x[a], 2 * h))
        r = x[a] - X[nb]
        keep = np.linalg.norm(r, axis=1) > 1e-12 * h
        nb, r = nb[keep], r[keep]
        b = nb % n
        H, G = pair_hessians(kernel, r, h)
        C = (V / RHO) * (p[a] + p[b])
        rows.append(dim * i + uu)
        cols.append(dim * i + vv)
        vals.append(-np.einsum("j,jkl->kl", C, H).ravel())
        fb = index[b]
        m = fb >= 0
        rows.append(np.tile(dim * i + uu, m.sum()))
        cols.append((dim * fb[m][:, None] + vv[None, :]).ravel())
        vals.append((C[m, None, None] * H[m]).reshape(-1))
        crow.append(np.full(dim * (1 + m.sum()), i))
        ccol.append(np.concatenate([dim * i + np.arange(dim), (dim * fb[m][:, None] + np.arange(dim)).ravel()]))
        cval.append(np.concatenate([G.sum(0), -G[m].ravel()]) * V)
    size = dim * len(free)
    J = scipy.sparse.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(size, size))
    Cm = scipy.sparse.csr_matrix((np.concatenate(cval), (np.concatenate(crow), np.concatenate(ccol))), shape=(len(free), size))
    return J, Cm


def snapshot(path, below, modes):
    run = os.path.dirname(os.path.abspath(path))
    dx = vc.read_param(run, "Particle Spacing")
    h = vc.read_param(run, "Smoothing Length Factor", within="Kernel") * dx
    kernel = vc.read_param(run, "Type", within="Kernel")
    if kernel not in KERNELS:
        raise SystemExit(f"{run}: Kernel/Type = {kernel}; this diagnostic implements {', '.join(KERNELS)}")
    with h5py.File(path, "r") as f:
        x, p, kind = f["position"][...], f["pressure"][...], f["kind"][...]
        t = float(f.attrs["time"])
    dim = x.shape[1]
    free = np.where((kind == 0) & (x[:, dim - 1] < below))[0]
    J, Cm = snapshot_jacobian(x, p, dx, h, kernel, periodic_shifts(run, dim), free)
    asym = abs(J - J.T).max() / abs(J).max()
    A = 0.5 * (J + J.T).toarray()  # symmetric for equal volumes; the rest is round-off
    w, vec = scipy.linalg.eigh(A, subset_by_index=[len(A) - modes, len(A) - 1], driver="evr")
    print(f"{path}: t = {t:g} s, {len(free)} free fluid particles, dx = {dx:g} m, h = {h / dx:g} dx, {kernel}; "
          f"J's asymmetry {asym:.1e} of its largest entry")
    print("  k [1/s^2]  grows [1/s]  centre (x, y, z) [m]      horizontal  particles  density change (random motion: 1)")
    xf = x[free]
    random_change = np.sqrt((Cm.multiply(Cm)).sum() / Cm.shape[1])
    for m in np.argsort(-w):
        v = vec[:, m].reshape(-1, dim)
        a2 = (v ** 2).sum(1)
        centre = (a2[:, None] * xf).sum(0) / a2.sum()
        horizontal = (v[:, :dim - 1] ** 2).sum() / a2.sum()
        spread = a2.sum() ** 2 / (a2 ** 2).sum()
        change = np.linalg.norm(Cm @ vec[:, m]) / random_change  # ~1 for a random motion, 0: unseen
        k = -w[m]
        grows = f"{np.sqrt(-k):8.2f}" if k < 0 else "       -"
        print(f"  {k:+9.2f}  {grows}     ({', '.join(f'{c:.3f}' for c in centre)})  {horizontal:10.2f}  "
              f"{spread:9.0f}  {change:.1e}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", action="store_true", help="the ideal lattices' margins (the default)")
    ap.add_argument("--nq", type=int, default=24, help="wave vectors per reciprocal axis (default 24)")
    ap.add_argument("--snapshot", help="a run's particles_N.h5: its own frozen modes")
    ap.add_argument("--below", type=float, default=np.inf, help="--snapshot: free only the fluid under this height [m]")
    ap.add_argument("--modes", type=int, default=4, help="--snapshot: how many of the least stiff modes")
    a = ap.parse_args()
    if a.snapshot:
        snapshot(a.snapshot, a.below, a.modes)
    else:
        table(a.nq)
    return 0


if __name__ == "__main__":
    sys.exit(main())
