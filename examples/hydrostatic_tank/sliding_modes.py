#!/usr/bin/python3
"""Hydrostatic tank: stiffness of the particle rows against sliding sideways (a diagnostic).

Lattice rows that slide rigidly past each other keep div u = 0, so the PPE does not resist it;
only the absolute-pressure part of the symmetric gradient (Eq. 5) does. This script freezes the
pressure and computes, for the top N_ROWS rows, the matrix K_mn = -d a_x(row m) / d shift(row n) of
the symmetric-gradient acceleration a = -(1/rho) sum_b V_b (p_a + p_b) grad W_ab (Wendland C2 or C4,
rows of infinite extent on the scene's lattice: Square, or Hexagonal with odd rows offset by half a
column; missing neighbours beyond the surface absent). A negative eigenvalue lambda is a sliding
mode that grows at sqrt(-lambda) per second. It is evaluated twice: on the rows of the last snapshot
(mean height and pressure of each row, middle half of the tank) and on the ideal lattice with
p = rho g (depth + c/2), c the row spacing.
Usage: sliding_modes.py DIR [--rows 10]
       sliding_modes.py DIR --ideal  (only the run's ideal lattice, from DIR/scene.resolved.xml: exit
                                   status 1 if its rows slide; a guard for scenes that must keep still)
       sliding_modes.py --scan    (ideal-lattice stability for both kernels, both lattices, h = 1.3 ... 3 dx)
       sliding_modes.py --scan3d  (the same in 3D: layers of the cubic, face-centred cubic and body-centred
                                   tetragonal lattices)
       sliding_modes.py --cross3d (3D: the force along the surface that a horizontal pressure curvature
                                   gives on each lattice's top layers)
       sliding_modes.py --checker3d (3D: a deep layer's vertical checkerboard stiffness and the top
                                   layers' slide on the cube-axes lattices, per kernel, h and c/a)
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402

RHO, G = 1000.0, 9.81


def dwdr(kernel, r, h):
    """dW/dr of the 2D Wendland C2 or C4 kernel, support 2h (core/Kernel.hpp)."""
    q = np.minimum(r / h, 2.0)
    t = 1.0 - q / 2.0
    if kernel == "Wendland C2":
        return 7.0 / (4.0 * np.pi * h * h) * (-5.0 * q) * t ** 3 / h
    return 9.0 / (4.0 * np.pi * h * h) * (-14.0 / 3.0) * q * (1.0 + 2.5 * q) * t ** 5 / h


def dwdr3d(kernel, r, h):
    """dW/dr of the 3D Wendland C2 or C4 kernel: the 2D one times sigma_3D / sigma_2D."""
    ratio = {"Wendland C2": (21.0 / 16.0) / (7.0 / 4.0), "Wendland C4": (495.0 / 256.0) / (9.0 / 4.0)}[kernel]
    return ratio / h * dwdr(kernel, r, h)


def lattice_spacings(out_dir, dx):
    """Column and row spacing (a, c) of the scene's lattice (core/Lattice.cpp fits a hexagonal one
    to the first fluid box; here: the 'Water' block)."""
    if vc.read_param(out_dir, "Lattice", within="Geometry", default="Square") != "Hexagonal":
        return dx, dx
    lo = vc.read_param(out_dir, "Lower Corner", within="Water")
    hi = vc.read_param(out_dir, "Upper Corner", within="Water")
    W, H = hi[0] - lo[0], hi[1] - lo[1]
    a0, c0 = ideal_spacings(dx, True)
    a = W / (max(1.0, np.round(W / a0 - 0.5)) + 0.5)
    c = H / max(1.0, np.round(H / c0))
    return a, c


def shift_derivative(ax, n_all, n, eps):
    """K[m, n] = -d ax(m, shift) / d shift[n] for the top n of n_all rows (central differences)."""
    K = np.zeros((n, n))
    for k in range(n):
        d = np.zeros(n_all)
        d[k] = eps
        for m in range(n):
            K[m, k] = -(ax(m, d) - ax(m, -d)) / (2 * eps)
    return K


def stiffness(kernel, Y, P, offsets, a, vol, h, n_rows, eps=1e-7):
    """K[m, n] for rows at heights Y (top first) with pressures P, columns a apart, row m shifted
    by offsets[m] along x, particle volume vol."""
    cols = np.arange(-int(np.ceil(2 * h / a)) - 2, int(np.ceil(2 * h / a)) + 3) * a

    def ax(m, shift):
        rx = (shift[m] + offsets[m] - shift - offsets)[:, None] - cols[None, :]
        ry = np.broadcast_to((Y[m] - Y)[:, None], rx.shape)
        r = np.hypot(rx, ry)
        r[r < 1e-9 * a] = np.inf  # the particle itself
        g = np.where(r < 2 * h, dwdr(kernel, r, h) * rx / r, 0.0)
        return -(vol / RHO) * np.sum((P[m] + P)[:, None] * g)

    return shift_derivative(ax, len(Y), n_rows, eps)


def report(name, K):
    w, v = np.linalg.eig(K)
    order = np.argsort(w.real)
    lo = w.real[order[0]]
    growth = f"grows at {np.sqrt(-lo):.2f} /s" if lo < 0 else "stable"
    mode = " ".join(f"{c:+.2f}" for c in v[:6, order[0]].real)
    print(f"{name}: lowest eigenvalues {', '.join(f'{x:+.3f}' for x in w.real[order[:3]])} 1/s^2 "
          f"({growth}); mode on rows 0-5: {mode}")


def ideal_spacings(dx, hexagonal):
    """Column and row spacing (a, c) of the unfitted 2D lattice: dx, dx (Square) or the hexagonal
    one, a = dx (4/3)^(1/4), c = dx^2 / a (a c = dx^2; core/Lattice.cpp)."""
    if not hexagonal:
        return dx, dx
    a0 = dx * (4.0 / 3.0) ** 0.25
    return a0, dx * dx / a0


def ideal(kernel, a, c, h, hexagonal, n_rows):
    """Lowest eigenvalue on the ideal lattice under hydrostatic pressure (1 m of water, dx = 0.02)."""
    k = np.arange(int(np.ceil(2 * h / c)) + n_rows + 4)
    offsets = (k % 2) * (a / 2 if hexagonal else 0.0)
    K = stiffness(kernel, -k * c, RHO * G * (k + 0.5) * c, offsets, a, a * c, h, n_rows)
    return np.linalg.eigvals(K).real.min()


def scan(n_rows):
    dx = 0.02
    print("lowest sliding eigenvalue [1/s^2] of the top rows on the ideal lattice (negative: they slide)")
    print("h/dx    " + "  ".join(f"{k[-2:]} {l:9s}" for k in ("Wendland C2", "Wendland C4")
                             for l in ("square", "hexagonal")))
    for hf in (1.3, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0):
        vals = [ideal(k, *ideal_spacings(dx, l == "hexagonal"), hf * dx, l == "hexagonal", n_rows)
                for k in ("Wendland C2", "Wendland C4") for l in ("square", "hexagonal")]
        print(f"{hf:5.2f}  " + "  ".join(f"{v:+12.3f}" for v in vals))


def stiffness3d(kernel, lattice, s, h, Y, P, n_layers, eps=1e-7):
    """K[m, n] = -d a_x(layer m) / d shift_x(layer n) in 3D: horizontal layers at heights Y (top
    first) with pressures P, in-plane grid step s, every point (Square) or those with i + j + layer
    even (face-centred cubic in its cube axes)."""
    m_in = int(np.ceil(2 * h / s)) + 2
    i, j = np.meshgrid(np.arange(-m_in, m_in + 1), np.arange(-m_in, m_in + 1), indexing="ij")
    c = -np.mean(np.diff(Y))
    vol = (2.0 if lattice == "fcc" else 1.0) * s * s * c

    def ax(m, shift):
        total = 0.0
        for k in range(len(Y)):
            keep = np.ones(i.shape, bool) if lattice == "square" else (i + j + k - m) % 2 == 0
            px, py = i[keep] * s, j[keep] * s
            rx = shift[m] - shift[k] - px
            r = np.sqrt(rx * rx + py * py + (Y[k] - Y[m]) ** 2)
            r[r < 1e-9 * s] = np.inf
            g = np.where(r < 2 * h, dwdr3d(kernel, r, h) * rx / r, 0.0)
            total += -(vol / RHO) * np.sum((P[m] + P[k]) * g)
        return total

    return shift_derivative(ax, len(Y), n_layers, eps)


def ideal3d(kernel, lattice, s, h, n_layers, dz=None):
    """Layers of the ideal 3D lattice (in-plane grid step s, layers dz apart, s by default) under
    p = rho g (depth + dz/2)."""
    dz = s if dz is None else dz
    k = np.arange(int(np.ceil(2 * h / dz)) + n_layers + 4)
    return stiffness3d(kernel, lattice, s, h, -k * dz, RHO * G * (k + 0.5) * dz, n_layers)


def staggered_steps(dx, axial_ratio):
    """In-plane grid step s and layer spacing dz of the cube-axes construction at axial ratio c/a
    (sqrt(2): face-centred cubic): q = (c/a) / sqrt(2), s = dx / (2 q)^(1/3), dz = q s (core/Lattice.cpp)."""
    q = axial_ratio / np.sqrt(2.0)
    s = dx / (2.0 * q) ** (1.0 / 3.0)
    return s, q * s


def run_axial_ratio(out_dir):
    """The axial ratio c/a of a 3D run's lattice (None: Square) from its scene.resolved.xml."""
    name = vc.read_param(out_dir, "Lattice", within="Geometry", default="Square")
    if name == "Square":
        return None
    if name == "Face Centred Cubic":
        return np.sqrt(2.0)
    if name == "Body Centred Tetragonal":
        return vc.read_param(out_dir, "Axial Ratio", within="Geometry")
    raise SystemExit(f"{out_dir}: the row model has no 3D '{name}' lattice")


def run_kernel(out_dir):
    """Kernel type, dx and h of a run (Wendland C2 or C4 only)."""
    kernel = vc.read_param(out_dir, "Type", within="Kernel", default="Wendland C2")
    if kernel not in ("Wendland C2", "Wendland C4"):
        raise SystemExit(f"{out_dir}: Kernel/Type = {kernel}; this diagnostic implements Wendland C2 and C4")
    dx = vc.read_param(out_dir, "Particle Spacing")
    return kernel, dx, vc.read_param(out_dir, "Smoothing Length Factor", within="Kernel", default=1.5) * dx


def scan3d(n_layers, axial_ratio=1.8):
    """Cubic, face-centred cubic and body-centred tetragonal (the fcc construction with its layers
    q s apart, q = (c/a) / sqrt(2), s = dx / (2 q)^(1/3); core/Lattice.hpp)."""
    dx = 0.02
    lattices = {"cubic": ("square", dx, dx), "fcc": ("fcc", *staggered_steps(dx, np.sqrt(2.0))),
                f"bct {axial_ratio:g}": ("fcc", *staggered_steps(dx, axial_ratio))}
    print("3D: lowest sliding eigenvalue [1/s^2] of the top layers on the ideal lattice (negative: they slide)")
    print("h/dx    " + "  ".join(f"{k[-2:]} {l:9s}" for k in ("Wendland C2", "Wendland C4") for l in lattices))
    for hf in (1.3, 1.5, 1.75, 2.0, 2.5):
        vals = [np.linalg.eigvals(ideal3d(k, kind, s, hf * dx, n_layers, dz)).real.min()
                for k in ("Wendland C2", "Wendland C4") for kind, s, dz in lattices.values()]
        print(f"{hf:5.2f}  " + "  ".join(f"{v:+12.3f}" for v in vals))


def checker_deep3d(kernel, axial_ratio, h, dx=0.02, m=10):
    """Vertical checkerboard stiffness of layer m (0 = the top) of the ideal cube-axes lattice at
    axial ratio c/a under p = rho g (depth + dz/2), its columns up and down in turn, (-1)^i, the rest
    in place, frozen pressure; per unit p / (rho dx^2), so that it is the lattice's and the kernel's,
    not the depth's (examples/hydrostatic_tank/layer_response.py measures it in a run)."""
    s, dz = staggered_steps(dx, axial_ratio)
    m_in = int(np.ceil(2 * h / s)) + 2
    i, j = np.meshgrid(np.arange(-m_in, m_in + 1), np.arange(-m_in, m_in + 1), indexing="ij")
    layers = m + int(np.ceil(2 * h / dz)) + 2
    Y, P = -np.arange(layers) * dz, RHO * G * (np.arange(layers) + 0.5) * dz

    def az(eps):
        total = 0.0
        for k in range(layers):
            keep = (i + j + k - m) % 2 == 0
            zb = Y[k] + (eps * (-1.0) ** i[keep] if k == m else 0.0)
            rz = Y[m] + eps - zb
            r = np.sqrt((i[keep] * s) ** 2 + (j[keep] * s) ** 2 + rz * rz)
            r[r < 1e-9 * s] = np.inf
            g = np.where(r < 2 * h, dwdr3d(kernel, r, h) * rz / r, 0.0)
            total += -(2.0 * s * s * dz / RHO) * np.sum((P[m] + P[k]) * g)
        return total
    eps = 1e-7
    return -(az(eps) - az(-eps)) / (2 * eps) / (P[m] / (RHO * dx * dx))


def checker3d(n_layers):
    """Per kernel, h and axial ratio: the deep layers' checkerboard stiffness (checker_deep3d) and
    the top layers' lowest sliding eigenvalue (ideal3d)."""
    dx = 0.02
    ratios = (1.2, np.sqrt(2.0), 1.6, 1.8, 2.0)
    print("3D, the cube-axes lattices at c/a = " + ", ".join(f"{r:.3g}" for r in ratios) +
          ": deep-layer vertical checkerboard stiffness / (p / (rho dx^2)) / top layers' lowest sliding "
          "eigenvalue [1/s^2] (negative: soft)")
    for kernel in ("Wendland C4", "Wendland C2"):
        for hf in (1.5, 1.75, 2.0):
            cells = []
            for r in ratios:
                s, dz = staggered_steps(dx, r)
                slide = np.linalg.eigvals(ideal3d(kernel, "fcc", s, hf * dx, n_layers, dz)).real.min()
                cells.append(f"{checker_deep3d(kernel, r, hf * dx, dx):+.4f} / {slide:+6.2f}")
            print(f"{kernel[-2:]} h = {hf:4.2f} dx:  " + "  |  ".join(cells))


def layer_points3d(lattice, dx, k, m=10):
    """Points of horizontal layer k (z = -k dz, k = 0 the top) of an ideal 3D lattice around the
    origin, and dz: "cp" the close-packed layers (triangle lattice of edge a = 2^(1/6) dx, stacked
    A B C by (a/2, c/3)), "fcc" and "bct R" the square layers of the cube-axes construction (axial
    ratio c/a = sqrt(2) and R), each particle over a hollow of four (core/Lattice.hpp)."""
    i, j = np.meshgrid(np.arange(-m, m + 1), np.arange(-m, m + 1), indexing="ij")
    if lattice == "cp":
        a = 2.0 ** (1.0 / 6.0) * dx
        c = a * np.sqrt(3.0) / 2.0
        pts = np.stack([i * a + (j % 2) * a / 2 + (k % 3) * a / 2, j * c + (k % 3) * c / 3], -1).reshape(-1, 2)
        return pts, a * np.sqrt(2.0 / 3.0)
    s, dz = staggered_steps(dx, np.sqrt(2.0) if lattice == "fcc" else float(lattice.split()[1]))
    keep = ((i + j + k) % 2 == 0).reshape(-1)
    return np.stack([i * s, j * s], -1).reshape(-1, 2)[keep], dz


def cross3d(dx=0.02):
    """The in-plane force on a particle of the top layers (missing neighbours above the surface
    absent) from a pressure perturbation p = x^2 or y^2 about it, sum_b p_b grad W_ab (Wendland C4):
    a lattice whose layers are mirror-symmetric in x and y gives no force along the surface; the
    close-packed layers (three-fold, not symmetric under y -> -y) push along y."""
    print("force -sum_b p_b grad_a W_ab on layer m from p = x^2 and p = y^2 (Wendland C4): x, y, z components")
    for lattice in ("cp", "fcc", "bct 1.8"):
        for hf in (1.5, 2.0):
            h = hf * dx
            centre, dz = layer_points3d(lattice, dx, 0)
            for m in range(2):
                here = layer_points3d(lattice, dx, m)[0]
                origin = here[np.argmin(np.hypot(here[:, 0], here[:, 1]))]
                out = []
                for pert in (lambda x, y: x * x, lambda x, y: y * y):
                    F = np.zeros(3)
                    for k in range(m + int(np.ceil(2 * h / dz)) + 2):
                        pts = layer_points3d(lattice, dx, k)[0] - origin
                        rz = (k - m) * dz  # z_a - z_b
                        r = np.sqrt(np.sum(pts ** 2, 1) + rz * rz)
                        ok = (r > 1e-9 * dx) & (r < 2 * h)
                        rv = np.column_stack([-pts[ok], np.full(ok.sum(), rz)])
                        g = (dwdr3d("Wendland C4", r[ok], h) / r[ok])[:, None] * rv
                        F -= np.sum(pert(pts[ok, 0], pts[ok, 1])[:, None] * g, 0)
                    out.append(" ".join(f"{v:+10.3g}" for v in F))
                print(f"{lattice:8s} h = {hf:.1f} dx, layer {m}:  p = x^2: {out[0]}   p = y^2: {out[1]}")


def layers_from_snapshot(y, p, mid, c, n):
    """Mean height and pressure of the top n particle layers (rows) of the middle of the tank:
    layer by layer downwards, the particles within c/3 of the layer's top."""
    Y, P = [], []
    level = y[mid].max()
    for _ in range(n):
        row = mid & (np.abs(y - level) < c / 3)
        if not row.any():
            raise SystemExit(f"no particle layer near height {level:.4f}: the lattice is not in layers")
        Y.append(y[row].mean())
        P.append(p[row].mean())
        below = mid & (y < Y[-1] - c / 2)
        level = y[below].max() if below.any() else level - c
    return np.array(Y), np.array(P)


def snapshot3d(args, kernel, dx, h, snap, y, p, mid):
    """The 3D tank: its top layers' heights and pressures in the row model (stiffness3d)."""
    name = vc.read_param(args.dir, "Lattice", within="Geometry", default="Square")
    ratio = run_axial_ratio(args.dir)
    s = dz = dx
    if ratio is not None:  # core/Lattice.cpp fits the vertical step to the first fluid box (here: its height)
        s, dz0 = staggered_steps(dx, ratio)
        H = float(vc.read_param(args.dir, "Upper Corner", within="Water")[-1] - vc.read_param(args.dir, "Lower Corner", within="Water")[-1])
        dz = H / max(1.0, np.round(H / dz0))
    lattice = "square" if ratio is None else "fcc"
    Y, P = layers_from_snapshot(y, p, mid, dz, int(np.ceil(2 * h / dz)) + args.rows + 4)
    print(f"snapshot t = {snap['time']:.4g} s; dx = {dx:g}, h = {h / dx:g} dx, {kernel}, {name} lattice "
          f"(layers {dz / dx:.4f} dx apart)")
    print("top layer spacings / layer spacing: " + " ".join(f"{v:.3f}" for v in (-np.diff(Y[:args.rows + 1]) / dz)[:8]))
    print("top layer pressures / (rho g (depth + dz/2)): " +
          " ".join(f"{P[k] / (RHO * G * (Y[0] - Y[k] + dz / 2)):.3f}" for k in range(6)))
    report("snapshot layers", stiffness3d(kernel, lattice, s, h, Y, P, args.rows))
    report("ideal lattice", ideal3d(kernel, lattice, s, h, args.rows, dz))


def ideal_for_run(out_dir, rows):
    """The lowest sliding eigenvalue of the ideal lattice, kernel and h of a run (its
    scene.resolved.xml, no snapshot needed), and a description. A guard for scenes whose water must
    keep still: a negative value is a lattice whose rows slide under pressure."""
    kernel, dx, h = run_kernel(out_dir)
    lattice = vc.read_param(out_dir, "Lattice", within="Geometry", default="Square")
    dim = vc.read_param(out_dir, "Dimension", within="Domain")
    if dim == 2 and lattice in ("Square", "Hexagonal"):
        hexagonal = lattice == "Hexagonal"
        value = ideal(kernel, *ideal_spacings(dx, hexagonal), h, hexagonal, rows)
    elif dim == 3:
        ratio = run_axial_ratio(out_dir)
        if ratio is None:
            K = ideal3d(kernel, "square", dx, h, rows)
        else:
            s, dz = staggered_steps(dx, ratio)
            K = ideal3d(kernel, "fcc", s, h, rows, dz)
        value = np.linalg.eigvals(K).real.min()
    else:
        raise SystemExit(f"{out_dir}: the row model has no {dim}D '{lattice}' lattice")
    return value, f"{lattice} lattice, {kernel}, h = {h / dx:g} dx"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", nargs="?")
    ap.add_argument("--rows", type=int, default=10, help="rows from the top in the matrix")
    ap.add_argument("--scan", action="store_true", help="ideal lattices only, no run directory")
    ap.add_argument("--scan3d", action="store_true", help="the same for the 3D lattices (cubic, face-centred cubic, body-centred tetragonal)")
    ap.add_argument("--checker3d", action="store_true",
                    help="3D: the deep layers' vertical checkerboard and the top layers' slide, per kernel, h, c/a")
    ap.add_argument("--cross3d", action="store_true",
                    help="3D: the force along the surface from a horizontal pressure curvature, per lattice")
    ap.add_argument("--ideal", action="store_true",
                    help="only the run's ideal lattice (scene.resolved.xml): exit status 1 if its rows slide")
    args = ap.parse_args()
    if args.ideal:
        if args.dir is None:
            ap.error("--ideal needs a run directory")
        value, what = ideal_for_run(args.dir, args.rows)
        verdict = "stable" if value > 0 else f"SLIDES, grows at {np.sqrt(-value):.2f} /s"
        print(f"{args.dir}: {what}: lowest sliding eigenvalue of the ideal rows {value:+.3f} 1/s^2 ({verdict})")
        return 0 if value > 0 else 1
    if args.scan:
        return scan(args.rows)
    if args.scan3d:
        return scan3d(args.rows)
    if args.cross3d:
        return cross3d()
    if args.checker3d:
        return checker3d(args.rows)
    if args.dir is None:
        ap.error("a run directory (or --scan) is needed")
    kernel, dx, h = run_kernel(args.dir)
    snap = vc.load_snapshot(vc.snapshot_paths(args.dir)[-1])
    fluid = snap["kind"] == 0
    pos, p = snap["position"][fluid], snap["pressure"][fluid]
    x, y = pos[:, 0], pos[:, -1]
    mid = np.ones(len(x), bool)
    for d in range(pos.shape[1] - 1):  # the middle half of the tank on every horizontal axis
        mid &= (pos[:, d] > pos[:, d].min() + 0.25 * np.ptp(pos[:, d])) & (pos[:, d] < pos[:, d].max() - 0.25 * np.ptp(pos[:, d]))
    if pos.shape[1] == 3:
        return snapshot3d(args, kernel, dx, h, snap, y, p, mid)
    a, c = lattice_spacings(args.dir, dx)
    depth_rows = int(np.ceil(2 * h / c)) + args.rows + 4
    Y, P = layers_from_snapshot(y, p, mid, c, depth_rows)
    hexagonal = a != c
    offsets = (np.arange(depth_rows) % 2) * (a / 2 if hexagonal else 0.0)
    print(f"snapshot t = {snap['time']:.4g} s; dx = {dx:g}, h = {h / dx:g} dx, {kernel}, "
          f"{'hexagonal' if hexagonal else 'square'} lattice (rows {c / dx:.4f} dx apart)")
    spacing = -np.diff(Y[:args.rows + 1]) / c
    print("top row spacings / row spacing: " + " ".join(f"{s:.3f}" for s in spacing[:8]))
    if np.any(np.abs(spacing - 1.0) > 0.3):
        print("warning: the top rows are no longer a lattice (a spacing differs from the lattice's by more "
              "than 30 %): the row model below does not describe this state")
    print("top row pressures / (rho g (depth + c/2)): " +
          " ".join(f"{P[k] / (RHO * G * (Y[0] - Y[k] + c / 2)):.3f}" for k in range(6)))
    report("snapshot rows", stiffness(kernel, Y, P, offsets, a, a * c, h, args.rows))
    k = np.arange(depth_rows)
    report("ideal lattice", stiffness(kernel, Y[0] - k * c, RHO * G * (k + 0.5) * c, offsets, a, a * c, h, args.rows))

if __name__ == "__main__":
    sys.exit(main())
