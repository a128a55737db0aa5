#!/usr/bin/python3
"""CFL sweep: the dam break (examples/dam_break/scene.xml) at dx = 0.0073 with
"Time Stepping/CFL Factor" = 0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0 and "Time Stepping/Maximum Time
Step = 1" (so the CFL limit, not the scene's 5e-4 cap, governs once the water moves; the force and
viscous limits still apply). For each factor: whether the run finishes (exit 0) or the error line
it printed, steps, wall time, mean dt, and the front deviation from Koshizuka & Oka
(examples/dam_break/compare.py; finished runs only). Runs go to RUNS/cfl_F (default RUNS =
output/benchmarks/cfl_sweep, which git ignores).
Writes OUT/cfl_sweep.md and OUT/cfl_sweep.csv and prints the largest stable CFL factor: the
largest factor whose run, and the runs of every smaller factor, finished.
By hand, not in CI (a few minutes on 2 cores).
Usage: cfl_sweep.py [--out DIR] [--dx 0.0073] [--factors 0.1 0.2 ...]
"""
import argparse
import csv
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validation_common as vc  # noqa: E402

SCENE = os.path.join(ROOT, "examples", "dam_break", "scene.xml")
COMPARE = os.path.join(ROOT, "examples", "dam_break", "compare.py")
FACTORS = [0.1, 0.2, 0.3, 0.4, 0.5, 0.7, 1.0]


def fmt(v, spec):
    if v is None or (isinstance(v, float) and np.isnan(v)):
        return "-"
    return format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(HERE, "results"), help="output folder (default benchmarks/results)")
    ap.add_argument("--runs", default=os.path.join(ROOT, "output", "benchmarks", "cfl_sweep"),
                    help="folder for the runs themselves (default output/benchmarks/cfl_sweep)")
    ap.add_argument("--dx", type=float, default=0.0073)
    ap.add_argument("--factors", type=float, nargs="+", default=FACTORS)
    ap.add_argument("--target", type=float, default=0.05, help="front deviation counted as accurate (default 0.05)")
    ap.add_argument("--plunge", default=os.path.join(ROOT, "build", "plunge"), help="plunge binary (default build/plunge)")
    ap.add_argument("--threads", type=int, help="OMP_NUM_THREADS for the runs (default: plunge's own)")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds before a run is killed (default 1800)")
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    started = time.strftime("%Y-%m-%d %H:%M")

    rows = []
    for cfl in sorted(args.factors):
        run_dir = os.path.join(os.path.abspath(args.runs), f"cfl_{cfl:g}")
        sets = [f"Geometry/Particle Spacing={args.dx:g}", f"Time Stepping/CFL Factor={cfl:g}",
                "Time Stepping/Maximum Time Step=1"]
        print(f"CFL factor {cfl:g} ...", flush=True)
        info = vc.run_plunge(SCENE, run_dir, sets, plunge=args.plunge, threads=args.threads, timeout=args.timeout)
        row = dict(cfl=cfl, ok=info["ok"], outcome="finished" if info["ok"] else (info["error"] or f"exit {info['rc']}"),
                   steps=info["steps"], t_end=info["t_end"], wall_s=info["wall_s"] or info["elapsed_s"],
                   particles=info["particles"], deviation=float("nan"), mean_dt=float("nan"), min_dt=float("nan"))
        diag = os.path.join(run_dir, "diagnostics.csv")
        if os.path.exists(diag):
            try:
                d = vc.read_csv(diag)
                row["mean_dt"], row["min_dt"] = float(np.mean(d["dt"])), float(np.min(d["dt"]))
                row["t_end"] = row["t_end"] if row["t_end"] is not None else float(d["time"][-1])
                row["steps"] = row["steps"] if row["steps"] is not None else int(d["step"][-1])
            except (IndexError, KeyError, ValueError):
                pass
        if info["ok"]:
            _, text = vc.run_compare(COMPARE, run_dir, ["--plot", os.path.join(run_dir, "compare.png")],
                                     save=run_dir + ".compare.txt")
            row["deviation"] = vc.grab_float(r"mean \|rel\. dev\.\| from Koshizuka & Oka: (\S+)", text)
        rows.append(row)
        print(f"    {row['outcome']}; steps {fmt(row['steps'], 'd')}, wall {fmt(row['wall_s'], '.1f')} s, "
              f"mean dt {fmt(row['mean_dt'], '.3g')} s, front deviation " +
              (f"{100 * row['deviation']:.2f} %" if np.isfinite(row["deviation"]) else "-"),
              flush=True)

    stable = None
    for r in rows:
        if not r["ok"]:
            break
        stable = r["cfl"]
    finishing = [r["cfl"] for r in rows if r["ok"]]

    with open(os.path.join(out, "cfl_sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    lines = ["# CFL sweep: dam break", "",
             f"`benchmarks/cfl_sweep.py`, {started}, dx = {args.dx:g} ({fmt(rows[0]['particles'], 'd')} particles), "
             "Time Stepping/Maximum Time Step = 1 (CFL-limited; the force and viscous limits still apply), "
             f"binary `{args.plunge}`. Front deviation: mean |Z_sim - Z_ref| / Z_ref against Koshizuka & Oka "
             "(examples/dam_break/compare.py), finished runs only.", "",
             "| CFL factor | outcome | steps | t reached [s] | wall [s] | mean dt [s] | min dt [s] | front deviation |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        dev = fmt(100 * r["deviation"], ".2f") + (" %" if np.isfinite(r["deviation"]) else "")
        lines.append(f"| {r['cfl']:g} | {r['outcome']} | {fmt(r['steps'], 'd')} | {fmt(r['t_end'], '.4g')} | "
                     f"{fmt(r['wall_s'], '.1f')} | {fmt(r['mean_dt'], '.3g')} | {fmt(r['min_dt'], '.3g')} | {dev} |")
    accurate = [r["cfl"] for r in rows if r["ok"] and r["deviation"] <= args.target]
    lines += ["", f"Largest stable CFL factor (it and every smaller one finished): "
                  f"{fmt(stable, 'g') if stable is not None else 'none'}.",
              f"Factors that finished: {', '.join(f'{c:g}' for c in finishing) or 'none'}; with the front within "
              f"{100 * args.target:g} % of Koshizuka & Oka: {', '.join(f'{c:g}' for c in accurate) or 'none'}.", ""]
    with open(os.path.join(out, "cfl_sweep.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n" + "\n".join(lines))
    print(f"largest stable CFL factor: {fmt(stable, 'g') if stable is not None else 'none'}")
    print(f"wrote {out}/cfl_sweep.md, cfl_sweep.csv")


if __name__ == "__main__":
    main()
