#!/usr/bin/python3
"""Strong scaling over MPI ranks (issue 15): the same scene for the same steps on 1 and 2 ranks
(one thread each), and on one rank with 2 threads for comparison, per phase of the step.

    /usr/bin/python3 benchmarks/ranks.py [--cases dam80 tank3d] [--steps N] [--repeat K] [--label TEXT]

Cases: dam80 (the dam break at L/80, 18 000 particles, 300 steps) and tank3d (benchmarks/tank3d.xml,
238 000 particles, 10 steps). A phase's time on several ranks is the sum over the steps of its
largest time over the ranks (what the run prints). --repeat K runs the three configurations K times
in turn and keeps each one's fastest run (wall time; its phases with it): single runs here differ by
up to 40 %. Appends one table per case to benchmarks/results/ranks.md; run it on a quiet machine (it
prints the load before each run).
"""
import argparse
import datetime
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import validation_common as vc  # noqa: E402

CASES = {
    "dam80": dict(scene="examples/dam_break/scene.xml", steps=300, sets=["Geometry/Particle Spacing=0.001825"]),
    "tank3d": dict(scene="benchmarks/tank3d.xml", steps=10, sets=[]),
}
PHASES = ["neighbour search", "predictor (forces)", "PPE assembly", "PPE matrix (Tpetra)", "preconditioner",
          "Krylov solve", "other"]
CONFIGS = [(1, 1), (2, 1), (1, 2)]  # (ranks, threads per rank)


def run(case, ranks, threads, steps, out, plunge, extra):
    cmd = ["mpirun", "--allow-run-as-root", "--bind-to", "none", "-np", str(ranks), plunge, "run",
           os.path.join(vc.ROOT, case["scene"]), "--output", out, "--threads", str(threads),
           "--set", f"Time Stepping/Maximum Steps={steps}", "--set", "Output/Snapshot Interval=0"]
    for s in case["sets"] + extra:
        cmd += ["--set", s]
    load = os.getloadavg()[0]
    r = subprocess.run(cmd, capture_output=True, text=True)
    info = vc.parse_run_log(r.stdout, r.stderr)
    if r.returncode != 0 or info["wall_s"] is None:
        raise SystemExit(f"{ranks} ranks x {threads} threads failed: {info['error']}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    phases = {}
    for p in PHASES:
        m = re.search(re.escape(p) + r"\s+([0-9.]+) s", r.stdout)
        phases[p] = float(m.group(1)) if m else float("nan")
    m = re.search(r"PPE iterations: mean ([0-9.]+)", r.stdout)
    return dict(wall=info["wall_s"], phases=phases, iterations=float(m.group(1)) if m else float("nan"),
                particles=info["particles"], load=load)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--steps", type=int, help="steps per run (default: the case's)")
    ap.add_argument("--label", default="")
    ap.add_argument("--repeat", type=int, default=1, help="runs of each configuration; the fastest is kept")
    ap.add_argument("--plunge", default=os.path.join(vc.ROOT, "build", "plunge"))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--output", default="/tmp/plunge-ranks")
    a = ap.parse_args()
    md = os.path.join(vc.ROOT, "benchmarks", "results", "ranks.md")
    lines = []
    for name in a.cases:
        case = CASES[name]
        steps = a.steps or case["steps"]
        res = {}
        for _ in range(a.repeat):
            for ranks, threads in CONFIGS:
                r = run(case, ranks, threads, steps, os.path.join(a.output, f"{name}-{ranks}x{threads}"), a.plunge, a.set)
                print(f"{name}: {ranks} ranks x {threads} threads: {r['wall']:.2f} s wall, {r['iterations']:.1f} PPE "
                      f"iterations (load before {r['load']:.2f})", flush=True)
                if (ranks, threads) not in res or r["wall"] < res[(ranks, threads)]["wall"]:
                    res[(ranks, threads)] = r
        base = res[(1, 1)]
        best = f", fastest of {a.repeat}" if a.repeat > 1 else ""
        lines.append(f"\n### {name}: {base['particles']} particles, {steps} steps "
                     f"({datetime.date.today()}{', ' + a.label if a.label else ''}{best})\n")
        lines.append("| phase | 1 rank x 1 thread [s] | 2 ranks x 1 thread [s] | speed-up | 1 rank x 2 threads [s] | speed-up |")
        lines.append("|---|---|---|---|---|---|")
        rows = [(p, base["phases"][p], res[(2, 1)]["phases"][p], res[(1, 2)]["phases"][p]) for p in PHASES]
        rows.append(("whole step (wall)", base["wall"], res[(2, 1)]["wall"], res[(1, 2)]["wall"]))
        for p, t1, t2, tt in rows:
            lines.append(f"| {p} | {t1:.2f} | {t2:.2f} | {t1 / t2:.2f}x | {tt:.2f} | {t1 / tt:.2f}x |")
        lines.append(f"\nPPE iterations (mean): {base['iterations']:.1f} on 1 rank, {res[(2, 1)]['iterations']:.1f} on 2; "
                     f"1-min load before the runs {', '.join('%.2f' % r['load'] for r in res.values())}.")
    text = "\n".join(lines) + "\n"
    print(text)
    new = not os.path.exists(md)
    with open(md, "a") as f:
        if new:
            f.write("# Strong scaling over MPI ranks (benchmarks/ranks.py)\n")
        f.write(text)
    print(f"appended to {md}")


if __name__ == "__main__":
    main()
