#!/usr/bin/python3
"""examples/hydrostatic_tank/layer_response.py against a run. A tank is settled and checkpointed;
the diagnostic measures its layers' checkerboard stiffnesses and seeds the coupled mode of least
stiffness k (1e-5 m); plunge then runs T seconds from the checkpoint as it is and from the seeded
one. The seeded run minus the other, projected on the seeded pattern, must follow what k predicts:
- default (ctest verify:layer-response): the 2D hydrostatic tank (0.4 m, the hexagonal lattice, 2 s
  of settling), whose layers are stiff (k > 0): the mode oscillates at sqrt(k) within 15 %, from a
  damped cosine fitted over its first period (the pattern is not an eigenmode of the whole step, so
  it spreads into other motions and seems damped; sqrt(w^2 + g^2) is the stiffness's frequency);
- --tank3d (by hand, about 15 minutes): tank3d_periodic.xml (2 s of settling), whose fourth layer
  is soft (k < 0): the mode grows as cosh(sqrt(-k) t) from rest, its rate within 5 % over 1.5 s.
The diagnostic's own check (its frozen-pressure stiffness summed directly against k_total - k_PPE)
must pass too.
Usage: layer_response_check.py PLUNGE WORK_DIR [--tank3d]. Exit status 0 when all hold."""
import argparse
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
# (scene, its overrides, seconds followed, snapshot interval)
TANKS = {
    "2d": ("scene.xml", ["Domain/Upper Corner={0.5, 0.6}", "Geometry/Blocks/Water/Upper Corner={0.4, 0.4}",
                         "Geometry/Blocks/Tank/Upper Corner={0.4, 0.4}", "Time Stepping/Settling Time=2"],
           1.0, 0.01),  # beyond the first period of the mode (0.73 s at +74 1/s^2)
    "3d": ("tank3d_periodic.xml", [], 1.5, 0.05),
}
T0 = 0.002  # the checkpoint: one step after the settling


def plunge(binary, scene, sets, out, *args):
    cmd = [binary, "run", scene, "--output", out, "--threads", "1"] + [a for s in sets for a in ("--set", s)]
    r = subprocess.run(cmd + list(args), capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if r.returncode != 0:
        sys.exit(f"plunge failed ({out}):\n{r.stdout[-2000:]}{r.stderr[-2000:]}")


def heights(run_dir):
    """Times and vertical positions (rows by particle id) of a run's snapshots."""
    times, z = [], []
    for f in sorted(glob.glob(os.path.join(run_dir, "particles_*.h5"))):
        with h5py.File(f, "r") as g:
            o = np.argsort(g["id"][...])
            times.append(float(g.attrs["time"]))
            z.append(g["position"][...][o, int(g.attrs["dimension"]) - 1])
    return np.array(times), np.array(z)


def oscillates(t, amp, k):
    """The 2D tank: a damped cosine over the first period against sqrt(k)."""
    if k <= 0:
        print(f"FAIL  the 2D tank's least stiff mode has k = {k:+.2f} 1/s^2 (expected > 0: an oscillation)")
        return False
    first = t <= 2 * np.pi / np.sqrt(k)
    f = lambda t, A, w, g, phi, c: A * np.exp(-g * t) * np.cos(w * t + phi) + c  # noqa: E731
    (A, w, g, phi, c), _ = curve_fit(f, t[first], amp[first], p0=[1.0, np.sqrt(k), 1.0, 0.0, 0.0])
    misfit = np.sqrt(np.mean((f(t[first], A, w, g, phi, c) - amp[first]) ** 2))
    measured, predicted = np.hypot(w, g), np.sqrt(k)
    err = abs(measured - predicted) / predicted
    print(f"seeded mode over its first period ({first.sum()} snapshots): w = {w:.3f} rad/s, apparent damping "
          f"{g:.3f} /s (rms misfit {misfit:.3f} of the seed), sqrt(w^2 + g^2) = {measured:.3f} rad/s against "
          f"the predicted sqrt(k) = {predicted:.3f} rad/s: {err:.1%} apart (target 15 %)")
    return err <= 0.15 and misfit < 0.05


def grows(t, amp, k):
    """The 3D tank: A cosh(s t) (displaced from rest) against s = sqrt(-k)."""
    if k >= 0:
        print(f"FAIL  the 3D tank's least stiff mode has k = {k:+.2f} 1/s^2 (expected < 0: it grows)")
        return False
    f = lambda t, A, s: A * np.cosh(s * t)  # noqa: E731
    (A, s), _ = curve_fit(f, t, amp, p0=[1.0, np.sqrt(-k)])
    misfit = np.sqrt(np.mean((f(t, A, s) - amp) ** 2)) / np.abs(amp).max()
    err = abs(s - np.sqrt(-k)) / np.sqrt(-k)
    print(f"seeded mode over {t[-1]:.2f} s: x {amp[-1] / amp[0]:.2f}; A cosh(s t) fitted: s = {s:.3f} /s (rms misfit "
          f"{misfit:.4f} of the largest) against the predicted sqrt(-k) = {np.sqrt(-k):.3f} /s: {err:.1%} apart "
          "(target 5 %)")
    return err <= 0.05 and misfit < 0.02


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("plunge")
    ap.add_argument("work")
    ap.add_argument("--tank3d", action="store_true")
    a = ap.parse_args()
    name, sets, T, interval = TANKS["3d" if a.tank3d else "2d"]
    scene = os.path.join(EXAMPLE, name)
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    settled = os.path.join(a.work, "settled")
    plunge(a.plunge, scene, sets, settled, "--set", f"Time Stepping/End Time={T0}",
           "--set", "Output/Checkpoint Every Steps=100000")
    checkpoint = os.path.join(settled, "checkpoint.h5")
    seed = os.path.join(a.work, "seeded.h5")
    r = subprocess.run([sys.executable, os.path.join(EXAMPLE, "layer_response.py"), scene, checkpoint,
                        "--layers", "10" if a.tank3d else "8", "--work", os.path.join(a.work, "response"),
                        "--plunge", a.plunge, "--seed", seed] + [x for s in sets for x in ("--set", s)],
                       capture_output=True, text=True)
    print(r.stdout + r.stderr)
    ok = r.returncode == 0
    mode = np.load(seed + ".mode.npz")
    runs = {}
    for run, start in (("base", checkpoint), ("seeded", seed)):
        out = os.path.join(a.work, run)
        plunge(a.plunge, scene, sets, out, "--restart", start, "--set", f"Time Stepping/End Time={T0 + T}",
               "--set", f"Output/Snapshot Interval={interval}", "--set", "Output/Checkpoint Every Steps=0")
        runs[run] = heights(out)
    (tb, zb), (ts, zs) = runs["base"], runs["seeded"]
    n = min(len(zb), len(zs))
    if not np.allclose(tb[:n], ts[:n]):
        sys.exit("the two runs' snapshots are not at the same times")
    dz0 = mode["dz"]
    # The seeded pattern's amplitude in the difference of the runs (1 at the checkpoint).
    amp = ((zs[:n] - zb[:n]) @ dz0) / (dz0 @ dz0)
    good = (grows if a.tank3d else oscillates)(tb[:n] - T0, amp, float(mode["stiffness"]))
    print(("PASS" if good and ok else "FAIL") + "  layer response predicts the seeded mode")
    return 0 if good and ok else 1


if __name__ == "__main__":
    sys.exit(main())
