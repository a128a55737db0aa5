#!/usr/bin/python3
"""Hydrostatic tank: how each particle layer under the surface answers a vertical checkerboard of
itself, measured with plunge (a diagnostic for the modes that grow in a tank at rest).

From a checkpoint of the settled tank, every layer L = 1 (the top) ... N in turn is displaced by
eps (-1)^column (neighbouring columns of the layer up and down in turn; the other particles in
place) and plunge takes one step from there and from the checkpoint as it is. The difference of
the two steps is the layer's linear response:
    k_total = -<(dv_z)_a s_a> / (eps dt)          its stiffness [1/s^2]: negative grows at sqrt(-k)
    k_PPE   = -<(a_z[dp])_a s_a> / eps            the part the pressure equation adds: the change dp of
                                                  the solved pressure through the symmetric gradient
                                                  (Eq. 5), evaluated here with the scene's kernel
    k_frozen = k_total - k_PPE                    the symmetric gradient's own stiffness at the frozen
                                                  pressure, also computed directly as a check
(s_a = +-1 the pattern, <> the mean over the layer). Layers are the fluid's horizontal rows found
from the heights (a gap above a third of a spacing starts a new one), columns the distinct x of a
layer. k_PPE and the check need the scene's Pressure/Gradient Form and Surface Gradient Form to be
Symmetric (with others only k_total is given), and they leave out what Dry Wall Gradient = Air does
(wall particles above the water): there the check says so.
The layers together: K[m, L], layer m's answer to layer L's checkerboard, and its eigenvalue of least
stiffness (the coupled mode; its eigenvector shares it among the layers). --seed OUT.h5 writes the
checkpoint with that mode added (each layer's checkerboard times its share of the eigenvector, the
largest --seed-amplitude [m]), to follow it in a run (test/layer_response_check.py).
--split L prints layer L's frozen stiffness by the neighbours' layer, own and neighbours' pressure.
--motion slide moves whole layers along x instead (uniformly; the rows' slide of sliding_modes.py),
--motion diagonal along (1, 1, 0) / sqrt(2) (3D: the nearest-neighbour direction of a square layer).
Usage: layer_response.py SCENE.xml CHECKPOINT.h5 [--layers 8] [--eps 1e-5] [--set PATH=VALUE]...
                         [--work DIR] [--plunge BUILD/plunge] [--motion checkerboard|slide|diagonal] [--split L]...
                         [--seed OUT.h5 [--seed-amplitude 1e-5]]
The checkpoint must come from SCENE.xml with the same --set overrides. Exit status 1 if a check
fails (the direct frozen stiffness against k_total - k_PPE, or a run that took other than one step).
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402
from sliding_modes import dwdr, dwdr3d  # noqa: E402

RHO = 1000.0


def kernel_dwdr(kernel, dim, h):
    """dW/dr of the scene's Wendland kernel in DIM dimensions (sliding_modes.dwdr / dwdr3d)."""
    if kernel not in ("Wendland C2", "Wendland C4"):
        raise SystemExit(f"Kernel/Type = {kernel}: this diagnostic implements Wendland C2 and C4")
    return (lambda r: dwdr(kernel, r, h)) if dim == 2 else (lambda r: dwdr3d(kernel, r, h))


def layers_and_pattern(x, fluid, dx, up):
    """Layer number (1 = top, 0 for solids) of each particle and the checkerboard sign of each fluid
    particle: (-1)^(index of its column among its layer's distinct x)."""
    order = np.argsort(-x[:, up])
    layer = np.zeros(len(x), int)
    n, last = 0, None
    for a in order:
        if not fluid[a]:
            continue
        if last is None or last - x[a, up] > dx / 3:
            n += 1
        layer[a], last = n, x[a, up]
    sign = np.zeros(len(x))
    for L in range(1, n + 1):
        sel = layer == L
        cols = np.unique(np.round(x[sel, 0] / dx, 3))
        sign[sel] = (-1.0) ** np.searchsorted(cols, np.round(x[sel, 0] / dx, 3))
    return layer, sign


class Gradient:
    """The symmetric gradient's acceleration along the unit vector E, -(1/rho) sum_b V_b (p_a + p_b)
    grad W_ab . E, of chosen particles, with the scene's periodic images."""

    def __init__(self, V, dwdr_, h, shifts, e):
        self.V, self.dwdr, self.h, self.e = V, dwdr_, h, np.asarray(e, float)
        self.shifts = shifts

    def accel(self, x, p, idx):
        return sum(own + other for own, other in self.accel_by(x, p, idx, np.zeros(len(x), int)).values())

    def accel_by(self, x, p, idx, label):
        """The same split by the neighbours' LABEL: {label: (the p_a terms, the p_b terms)}."""
        X = np.concatenate([x + s for s in self.shifts])
        n = len(x)
        tree = cKDTree(X)
        out = {}
        for i, a in enumerate(idx):
            nb = np.array(tree.query_ball_point(x[a], 2 * self.h))
            r = x[a] - X[nb]
            d = np.linalg.norm(r, axis=1)
            keep = d > 1e-12 * self.h
            nb, r, d = nb[keep], r[keep], d[keep]
            b = nb % n
            g = -self.V[b] * self.dwdr(d) * (r @ self.e) / d / RHO
            for key in np.unique(label[b]):
                k = label[b] == key
                own, other = out.setdefault(int(key), (np.zeros(len(idx)), np.zeros(len(idx))))
                own[i], other[i] = np.sum(g[k]) * p[a], np.sum(g[k] * p[b][k])
        return out


def periodic_shifts(run_dir, dim):
    lo = np.array(vc.read_param(run_dir, "Lower Corner", within="Domain"), float)
    hi = np.array(vc.read_param(run_dir, "Upper Corner", within="Domain"), float)
    axes = vc.read_param(run_dir, "Periodic", within="Domain", default="").split()
    span = [(hi - lo)[i] if "xyz"[i] in axes else 0.0 for i in range(dim)]
    grids = np.meshgrid(*[(-1, 0, 1) if s else (0,) for s in span], indexing="ij")
    return [np.array([g.flat[k] * span[i] for i, g in enumerate(grids)]) for k in range(grids[0].size)]


def read_checkpoint(path):
    with h5py.File(path, "r") as f:
        o = np.argsort(f["particles/gid"][...])
        data = {k: f["particles/" + k][...][o] for k in ("x", "kind", "mass", "rho")}
        data["time"] = float(f.attrs["time"])
        data["scene"] = f["scene"][()]
        data["order"] = o
    return data


def displaced(src, dst, order, e, dz):
    """Copy of checkpoint SRC with the positions moved along the unit vector E by dz (given in gid order)."""
    shutil.copy(src, dst)
    with h5py.File(dst, "r+") as f:  # the datasets are in the checkpoint's own order
        x = f["particles/x"][...]
        x[order] += np.outer(dz, e)
        f["particles/x"][...] = x


def final_state(run_dir):
    """Velocity, pressure (by particle id) and the number of steps of a one-step run."""
    with h5py.File(sorted(glob.glob(os.path.join(run_dir, "particles_*.h5")))[-1], "r") as f:
        o = np.argsort(f["id"][...])
        v, p = f["velocity"][...][o], f["pressure"][...][o]
    steps = len(vc.read_csv(os.path.join(run_dir, "diagnostics.csv"))["step"])
    return v, p, steps


def one_step(args, checkpoint, run_dir, t_end):
    shutil.rmtree(run_dir, ignore_errors=True)
    cmd = [args.plunge, "run", args.scene, "--output", run_dir, "--threads", "1", "--restart", checkpoint,
           "--set", f"Time Stepping/End Time={t_end!r}", "--set", "Output/Checkpoint Every Steps=0",
           "--set", "Output/Snapshot Interval=1000"] + [a for s in args.set for a in ("--set", s)]
    r = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if r.returncode != 0:
        raise SystemExit(f"plunge failed on {checkpoint}:\n{r.stdout[-1500:]}{r.stderr[-1500:]}")
    return final_state(run_dir)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("checkpoint")
    ap.add_argument("--layers", type=int, default=8)
    ap.add_argument("--eps", type=float, help="displacement [m] (default 1e-5; 1e-4 for --motion slide, whose "
                                              "stiffness is a hundred times smaller and would drown in the solver's tolerance)")
    ap.add_argument("--set", action="append", default=[], help="the scene overrides of the checkpoint's run")
    ap.add_argument("--work", default="layer_response", help="folder of the one-step runs")
    ap.add_argument("--plunge", default=os.path.join(HERE, "..", "..", "build", "plunge"))
    ap.add_argument("--motion", choices=("checkerboard", "slide", "diagonal"), default="checkerboard",
                    help="the layer's columns up and down in turn (default), the whole layer along x "
                         "(the sliding of sliding_modes.py; for tanks periodic in x), or along (1, 1, 0) / sqrt(2) "
                         "(3D, periodic in x and y)")
    ap.add_argument("--split", type=int, action="append", default=[],
                    help="layer L: its frozen stiffness split by the neighbours' layer (offset; walls: 'wall') "
                         "and into the terms of its own pressure and of the neighbours'")
    ap.add_argument("--seed", help="write CHECKPOINT with the coupled mode of least stiffness added here")
    ap.add_argument("--seed-amplitude", type=float, default=1e-5, help="its largest displacement [m]")
    a = ap.parse_args()
    if a.eps is None:
        a.eps = 1e-5 if a.motion == "checkerboard" else 1e-4
    os.makedirs(a.work, exist_ok=True)
    c = read_checkpoint(a.checkpoint)
    x0, kind = c["x"], c["kind"]
    dim = x0.shape[1]
    up = dim - 1
    # The scene the checkpoint was written with (resolved: every parameter there) gives the step's
    # bound, the kernel and the domain.
    probe = os.path.join(a.work, "checkpoint_scene")
    os.makedirs(probe, exist_ok=True)
    with open(os.path.join(probe, "scene.resolved.xml"), "wb") as f:
        f.write(c["scene"])
    t_end = c["time"] + vc.read_param(probe, "Maximum Time Step", within="Time Stepping")
    vb, pb, steps_b = one_step(a, a.checkpoint, os.path.join(a.work, "base"), t_end)
    dx = vc.read_param(probe, "Particle Spacing")
    h = vc.read_param(probe, "Smoothing Length Factor", within="Kernel") * dx
    kernel = vc.read_param(probe, "Type", within="Kernel")
    forms = (vc.read_param(probe, "Gradient Form", within="Pressure"),
             vc.read_param(probe, "Surface Gradient Form", within="Pressure"))
    symmetric = all(f == "Symmetric" for f in forms)
    dt = t_end - c["time"]
    fluid = kind == 0
    layer, sign = layers_and_pattern(x0, fluid, dx, up)
    # The checkerboard moves vertically; the slides move whole layers along x or the diagonal.
    if a.motion == "diagonal" and dim != 3:
        raise SystemExit("--motion diagonal: a 3D checkpoint is needed")
    e = {"checkerboard": np.eye(dim)[up], "slide": np.eye(dim)[0],
         "diagonal": np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)}[a.motion]
    if a.motion != "checkerboard":
        sign = np.where(fluid, 1.0, 0.0)
    grad = Gradient(c["mass"] / c["rho"], kernel_dwdr(kernel, dim, h), h, periodic_shifts(probe, dim), e)
    print(f"{a.checkpoint}: t = {c['time']:g} s, {fluid.sum()} fluid particles in {layer.max()} layers, "
          f"dx = {dx:g} m, h = {h / dx:g} dx, {kernel}, one step of {dt:g} s, eps = {a.eps:g} m")
    print(" layer  particles  height [m]   k_total   k_PPE  k_frozen  (direct)  growth [1/s]")
    ok = steps_b == 1
    n = min(a.layers, layer.max())
    K = np.zeros((n, n))  # K[m, L]: layer m+1's response to layer L+1's checkerboard
    for L in range(1, n + 1):
        sel = layer == L
        idx = np.where(sel)[0]
        pert_ckpt = os.path.join(a.work, f"layer{L}.h5")
        displaced(a.checkpoint, pert_ckpt, c["order"], e, a.eps * sign * sel)
        vp, pp, steps_p = one_step(a, pert_ckpt, os.path.join(a.work, f"layer{L}"), t_end)
        ok = ok and steps_p == 1
        s = sign[idx]
        for m in range(1, n + 1):
            other = layer == m
            K[m - 1, L - 1] = -np.mean(((vp[other] - vb[other]) @ e) * sign[other]) / (a.eps * dt)
        k_total = K[L - 1, L - 1]
        line = f" {L:5d}  {sel.sum():9d}  {x0[idx, up].mean():10.4f}  {k_total:+8.2f}"
        if symmetric:
            k_ppe = -np.mean(grad.accel(x0, pp - pb, idx) * s) / a.eps
            xp = x0.copy()
            xp[idx] += np.outer(a.eps * s, e)
            k_direct = -np.mean((grad.accel(xp, pb, idx) - grad.accel(x0, pb, idx)) * s) / a.eps
            agree = abs(k_direct - (k_total - k_ppe)) <= 0.02 * max(1.0, abs(k_total), abs(k_ppe))
            ok = ok and agree
            line += f"  {k_ppe:+7.2f}  {k_total - k_ppe:+8.2f}  {k_direct:+8.2f}{'' if agree else ' (!)'}"
        else:
            line += "        (gradient not symmetric)        "
        line += f"  {np.sqrt(-k_total):.2f}" if k_total < 0 else "  -"
        print(line, flush=True)
    for L in a.split:
        idx = np.where(layer == L)[0]
        label = np.where(fluid, layer - L, 10 ** 6)  # solids: one label
        xp = x0.copy()
        xp[idx] += np.outer(a.eps * sign[idx], e)
        base, pert = grad.accel_by(x0, pb, idx, label), grad.accel_by(xp, pb, idx, label)
        print(f"layer {L}, frozen stiffness by neighbour layer (offset from it) [1/s^2]: own pressure, the "
              "neighbours', sum")
        total = 0.0
        for key in sorted(base):
            own, other = (-np.mean((pert[key][j] - base[key][j]) * sign[idx]) / a.eps for j in (0, 1))
            total += own + other
            print(f"  {'wall' if key == 10 ** 6 else f'{key:+d}':>5s}  {own:+9.2f}  {other:+9.2f}  {own + other:+9.2f}")
        print(f"  total {total:+.2f}")
    # The layers together: the checkerboard mode of lowest stiffness (K's eigenvalues are those of
    # the patterns' signs flipped per layer, so the columns' numbering does not matter).
    w, vecs = np.linalg.eig(K)
    i = int(np.argmin(w.real))
    share = np.abs(vecs[:, i].real) / np.abs(vecs[:, i].real).sum()
    print(f"layers coupled: lowest stiffness {w.real[i]:+.2f} 1/s^2" +
          (f" (grows at {np.sqrt(-w.real[i]):.2f} /s)" if w.real[i] < 0 else "") + "; its layers: " +
          ", ".join(f"{L + 1} {share[L]:.0%}" for L in np.argsort(-share)[:3]))
    if a.seed:
        amplitude = vecs[:, i].real / np.abs(vecs[:, i].real).max()
        dz = np.zeros(len(x0))
        for m in range(1, n + 1):
            dz[layer == m] = a.seed_amplitude * amplitude[m - 1] * sign[layer == m]
        displaced(a.checkpoint, a.seed, c["order"], e, dz)
        np.savez(a.seed + ".mode.npz", dz=dz, stiffness=w.real[i])  # by gid order
        print(f"seeded: {a.seed} (largest displacement {a.seed_amplitude:g} m)")
    if not ok:
        print("check failed: a run took other than one step, or the direct frozen stiffness differs from "
              "k_total - k_PPE by more than 2 % (marked (!))")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
