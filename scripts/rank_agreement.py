#!/usr/bin/python3
"""Runs one scene on 1, 2 and 3 MPI ranks and checks that the runs agree (issue 15).

    rank_agreement.py SCENE OUT_DIR [--steps N] [--ranks 1 2 3] [--plunge BINARY] [--set PATH=VALUE]...
                      [--restart STEP:WRITERS:READERS]

Each run writes OUT_DIR/ranksK; the last snapshots are compared particle by particle (by global
id) against the one-rank run. The runs differ only in the order of floating-point sums and in how
the distributed preconditioner is applied, so they agree to about the pressure solver's tolerance
(Linear Solver/Solver Parameters/Convergence Tolerance, read from the scene as run): the targets
are |p - p1|max <= tol |p1|max, |u - u1|max <= tol |u1|max and |x - x1|max <= tol max(dx, U T)
(positions integrate the velocities: U the largest one-rank particle speed at the end, T the
simulated time, settling included: on 3 ranks the spinning entry at D/12, U T = 15 dx after 100
steps, had a particle 1.9e-7 dx from its one-rank place, with tol 1e-7). Prints one
PASS/FAIL line per rank count and quantity; exit status 1 on any failure (a run that fails too).
--restart 60:2:3 adds a run that writes a checkpoint at step 60 on 2 ranks and is continued from it
to the last step on 3, compared like the others (a checkpoint does not depend on the ranks).
A scene with rigid bodies compares their last rows of bodies.csv too: centre of mass against tol dx,
velocity against tol U and angular velocity against tol U / R (U the largest particle speed of the
one-rank run, R the body's radius, from its particles: the surface speed it makes), and some run on several ranks
must report each body owned by more than one rank: else the test would not test the sums of the
bodies' loads over the ranks. Every row of cavity.csv (Output/Cavity) is compared too, each column
against tol times its largest one-rank value.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation_common as vc  # noqa: E402


def run(plunge, scene, out, ranks, steps, sets, restart=None, fresh=True):
    if fresh:
        shutil.rmtree(out, ignore_errors=True)  # no snapshot of an earlier run is taken for this one's
    cmd = ["mpirun", "--oversubscribe", "--allow-run-as-root", "--mca", "mpi_yield_when_idle", "1",
           "-np", str(ranks), plunge, "run", scene, "--output", out, "--threads", "1",
           "--set", f"Time Stepping/Maximum Steps={steps}", "--set", "Output/Snapshot Interval=0",
           "--set", f"Output/Snapshot Every Steps={steps}", "--set", f"Output/Checkpoint Every Steps={steps}"]
    if restart:
        cmd += ["--restart", restart]
    for s in sets:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0 or "run finished" not in r.stdout:
        print(r.stdout[-3000:], r.stderr[-3000:])
        raise SystemExit(f"FAIL  {ranks} ranks: the run failed (exit status {r.returncode})")
    if restart and not re.search(r"^restart: .* at step [1-9]", r.stdout, re.M):
        raise SystemExit(f"FAIL  {ranks} ranks: the run did not continue from {restart}")
    snap = vc.load_snapshot(vc.snapshot_paths(out)[-1])
    cavity_csv = os.path.join(out, "cavity.csv")
    if os.path.exists(cavity_csv):
        snap["cavity"] = np.genfromtxt(cavity_csv, delimiter=",", names=True)
    bodies_csv = os.path.join(out, "bodies.csv")
    if os.path.exists(bodies_csv):
        rows = np.genfromtxt(bodies_csv, delimiter=",", names=True)
        last = rows[rows["step"] == rows["step"].max()]
        snap["bodies"] = {q: np.column_stack([last[c] for c in cols]) for q, cols in
                        (("X", ("x", "y", "z")), ("V", ("vx", "vy", "vz")), ("Omega", ("wx", "wy", "wz")))}
        snap["owners"] = [int(m) for m in re.findall(r"^body '.*; owned by (\d+) of \d+ ranks$", r.stdout, re.M)]
    return snap


def body_radii(snap):
    """Each body's largest distance of its particles from its centre of mass (snapshot, bodies.csv)."""
    kind_body = 2  # core/Particles.hpp ParticleKind::Body
    return np.array([np.linalg.norm(snap["position"][(snap["kind"] == kind_body) & (snap["body"] == i)]
                                    - X[:snap["position"].shape[1]], axis=1).max()
                     for i, X in enumerate(snap["bodies"]["X"])])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--plunge", default=os.path.join(vc.ROOT, "build", "plunge"))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--restart", help="STEP:WRITERS:READERS")
    a = ap.parse_args()
    snaps = {k: run(a.plunge, a.scene, os.path.join(a.out, f"ranks{k}"), k, a.steps, a.set) for k in a.ranks}
    labels = {k: f"{k} ranks" for k in a.ranks}
    if a.restart:
        step, writers, readers = (int(v) for v in a.restart.split(":"))
        out = os.path.join(a.out, f"restart{writers}to{readers}")
        run(a.plunge, a.scene, out, writers, step, a.set)
        key = f"restart{writers}to{readers}"
        snaps[key] = run(a.plunge, a.scene, out, readers, a.steps, a.set,
                         restart=os.path.join(out, "checkpoint.h5"), fresh=False)
        labels[key] = f"{writers} ranks to step {step}, then {readers}"
    ref_dir = os.path.join(a.out, f"ranks{a.ranks[0]}")
    tol = vc.read_param(ref_dir, "Convergence Tolerance", within="Solver Parameters")
    dx = vc.read_param(ref_dir, "Particle Spacing")
    ref = snaps[a.ranks[0]]
    elapsed = ref["time"] + vc.read_param(ref_dir, "Settling Time", within="Time Stepping", default=0.0)
    path = max(dx, np.linalg.norm(ref["velocity"], axis=1).max() * elapsed)
    ok = True
    for k in [r for r in snaps if r != a.ranks[0]]:
        s = snaps[k]
        if s["step"] != ref["step"] or not np.array_equal(s["id"], ref["id"]):
            print(f"FAIL  {labels[k]}: step {s['step']} / {len(s['id'])} particles against {ref['step']} / {len(ref['id'])}")
            ok = False
            continue
        for name, key, scale in (("pressure", "pressure", np.abs(ref["pressure"]).max()),
                                 ("velocity", "velocity", np.abs(ref["velocity"]).max()),
                                 ("position", "position", path)):
            diff = np.abs(s[key] - ref[key]).max() / scale
            of = f" to U T = {path / dx:.3g} dx" if name == "position" else ""
            ok &= vc.check(f"{os.path.basename(a.scene)} after {ref['step']} steps, {labels[k]} against "
                           f"{a.ranks[0]}: max {name} difference (relative{of})", diff, tol)
        for q, what in (("X", "centre of mass"), ("V", "velocity"), ("Omega", "angular velocity")):
            if "bodies" not in ref:
                break
            U = np.linalg.norm(ref["velocity"], axis=1).max()
            scale = {"X": dx, "V": U, "Omega": U / body_radii(ref)[:, None]}[q]
            diff = (np.abs(s["bodies"][q] - ref["bodies"][q]) / scale).max()
            ok &= vc.check(f"{os.path.basename(a.scene)} after {ref['step']} steps, {labels[k]} against "
                           f"{a.ranks[0]}: bodies' {what} difference (relative)", diff, tol)
    if "cavity" in ref:  # every row of cavity.csv, each column against its largest one-rank value
        for k in [r for r in snaps if r != a.ranks[0]]:
            c, r = snaps[k]["cavity"], ref["cavity"]
            if len(c) != len(r):
                ok &= vc.check(f"cavity.csv rows, {labels[k]} against {a.ranks[0]}: missing", abs(len(c) - len(r)), 0)
                continue
            diff = max(np.nanmax(np.abs(c[n] - r[n])) / max(np.nanmax(np.abs(r[n])), 1e-300)
                       if np.any(np.isfinite(r[n])) else 0.0 for n in r.dtype.names if n not in ("step", "time"))
            ok &= vc.check(f"cavity.csv, {len(r)} rows, {labels[k]} against {a.ranks[0]}: max difference "
                           "(relative to each column's largest)", diff, tol)
    if "bodies" in ref:
        spread = np.max([snaps[k]["owners"] for k in snaps if k != a.ranks[0]], axis=0)
        ok &= vc.check("bodies owned by one rank only in every run on several ranks (their loads' sums over "
                       "ranks untested)", int(np.sum(spread < 2)), 0)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
