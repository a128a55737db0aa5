#!/usr/bin/python3
"""examples/hydrostatic_tank/layer_response.py against a run: the 2D hydrostatic tank (0.4 m, the
hexagonal lattice, 2 s of settling) is settled and checkpointed; the diagnostic measures its layers'
checkerboard stiffnesses and seeds the coupled mode of least stiffness (1e-5 m); plunge then runs
T seconds from the checkpoint as it is and from the seeded one. The seeded run minus the other,
projected on the seeded pattern, must oscillate at the predicted sqrt(k) (k > 0: the 2D tank's
layers are stiff) within 15 %, from a damped cosine fitted over its first period. The diagnostic's own check
(its frozen-pressure stiffness computed directly against k_total - k_PPE) must pass too.
Usage: layer_response_check.py PLUNGE WORK_DIR. Exit status 0 when all hold."""
import glob
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from scipy.optimize import curve_fit

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "hydrostatic_tank")
SCENE = os.path.join(EXAMPLE, "scene.xml")
SMALL = ["--set", "Domain/Upper Corner={0.5, 0.6}", "--set", "Geometry/Blocks/Water/Upper Corner={0.4, 0.4}",
         "--set", "Geometry/Blocks/Tank/Upper Corner={0.4, 0.4}", "--set", "Time Stepping/Settling Time=2"]
T = 1.0  # beyond the first period of the mode (0.73 s at +74 1/s^2)


def plunge(binary, out, *args):
    r = subprocess.run([binary, "run", SCENE, "--output", out, "--threads", "1"] + SMALL + list(args),
                       capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if r.returncode != 0:
        sys.exit(f"plunge failed ({out}):\n{r.stdout[-2000:]}{r.stderr[-2000:]}")


def heights(run_dir):
    """Times and vertical positions (rows by particle id) of a run's snapshots."""
    times, z = [], []
    for f in sorted(glob.glob(os.path.join(run_dir, "particles_*.h5"))):
        with h5py.File(f, "r") as g:
            o = np.argsort(g["id"][...])
            times.append(float(g.attrs["time"]))
            z.append(g["position"][...][o, 1])
    return np.array(times), np.array(z)


def main():
    binary, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    settled = os.path.join(work, "settled")
    plunge(binary, settled, "--set", "Time Stepping/End Time=0.002", "--set", "Output/Checkpoint Every Steps=100000")
    checkpoint = os.path.join(settled, "checkpoint.h5")
    seed = os.path.join(work, "seeded.h5")
    r = subprocess.run([sys.executable, os.path.join(EXAMPLE, "layer_response.py"), SCENE, checkpoint, "--layers", "8",
                        "--work", os.path.join(work, "response"), "--plunge", binary, "--seed", seed]
                       + [s for s in SMALL], capture_output=True, text=True)
    print(r.stdout + r.stderr)
    ok = r.returncode == 0
    mode = np.load(seed + ".mode.npz")
    k = float(mode["stiffness"])
    t0 = 0.002
    runs = {}
    for name, start in (("base", checkpoint), ("seeded", seed)):
        out = os.path.join(work, name)
        plunge(binary, out, "--restart", start, "--set", f"Time Stepping/End Time={t0 + T}",
               "--set", "Output/Snapshot Interval=0.01", "--set", "Output/Checkpoint Every Steps=0")
        runs[name] = heights(out)
    (tb, zb), (ts, zs) = runs["base"], runs["seeded"]
    n = min(len(zb), len(zs))
    dz0 = mode["dz"]
    # The seeded pattern's amplitude in the difference of the runs (the pattern normalised to 1 at t0).
    amp = ((zs[:n] - zb[:n]) @ dz0) / (dz0 @ dz0)
    if not np.allclose(tb[:n], ts[:n]):
        sys.exit("the two runs' snapshots are not at the same times")
    t = tb[:n] - t0
    if k <= 0:
        print(f"FAIL  the 2D tank's least stiff mode has k = {k:+.2f} 1/s^2 (expected > 0: an oscillation)")
        return 1
    # A damped cosine A exp(-g t) cos(w t + phi) + c over the first period: the pattern is not an
    # eigenmode of the whole step (the diagnostic leaves out the horizontal motion and the velocity's
    # own terms), so it spreads into other motions and seems damped; sqrt(w^2 + g^2) is the stiffness's
    # frequency.
    first = t <= 2 * np.pi / np.sqrt(k)
    f = lambda t, A, w, g, phi, c: A * np.exp(-g * t) * np.cos(w * t + phi) + c  # noqa: E731
    (A, w, g, phi, c), _ = curve_fit(f, t[first], amp[first], p0=[1.0, np.sqrt(k), 1.0, 0.0, 0.0])
    misfit = np.sqrt(np.mean((f(t[first], A, w, g, phi, c) - amp[first]) ** 2))
    measured, predicted = np.hypot(w, g), np.sqrt(k)
    err = abs(measured - predicted) / predicted
    print(f"seeded mode over its first period ({first.sum()} snapshots): w = {w:.3f} rad/s, apparent damping "
          f"{g:.3f} /s (rms misfit {misfit:.3f} of the seed), sqrt(w^2 + g^2) = {measured:.3f} rad/s against "
          f"the predicted sqrt(k) = {predicted:.3f} rad/s: {err:.1%} apart (target 15 %)")
    good = err <= 0.15 and misfit < 0.05
    print(("PASS" if good and ok else "FAIL") + "  layer response predicts the seeded mode's frequency")
    return 0 if good and ok else 1


if __name__ == "__main__":
    sys.exit(main())
