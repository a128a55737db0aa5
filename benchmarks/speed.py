#!/usr/bin/python3
"""Speed and memory of the whole ISPH step (issue: speed and memory), run by hand on an idle machine.

Cases (each one plunge run, wrapped in /usr/bin/time for the peak resident memory):
  dam40   examples/dam_break at L/40 (dx 0.00365, 4 658 particles) to t = 0.3 s, 2 threads
  dam80   the same at L/80 (dx 0.001825, 15 698 particles), 2 threads
  tank3d  benchmarks/tank3d.xml (238 000 particles, 3D) for 5 steps, 1 thread

Per run: wall time, steps, particle-steps per second per core (particles x steps / wall / threads),
the step's phases (the run's own table), PPE iterations (mean, max), the dam break's front deviation
from Koshizuka & Oka (examples/dam_break/compare.py), the peak resident memory and bytes per
particle. Rows are appended to results/speed.csv under a --label (e.g. 'before' for a build of an
older commit given with --plunge, 'after' for this one); results/speed.md is rewritten from the CSV
with one table per case.

  /usr/bin/python3 benchmarks/speed.py --label after
  /usr/bin/python3 benchmarks/speed.py --label before --plunge /tmp/build_old/plunge --cases dam40
  /usr/bin/python3 benchmarks/speed.py --label cfl0.4 --cases dam40 --set "Time Stepping/CFL Factor=0.4"
  /usr/bin/python3 benchmarks/speed.py --label sgs --cases tank3d --solver cg-muelu.xml
  /usr/bin/python3 benchmarks/speed.py --label after --cases tank3d --memory   # + the peak's largest arrays
"""
import argparse
import contextlib
import csv
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from validation_common import parse_run_log  # noqa: E402  (particles, threads, steps, wall)

CASES = {
    "dam40": dict(scene="examples/dam_break/scene.xml", threads=2,
                  sets=["Geometry/Particle Spacing=0.00365"], front=True),
    "dam80": dict(scene="examples/dam_break/scene.xml", threads=2,
                  sets=["Geometry/Particle Spacing=0.001825"], front=True),
    "tank3d": dict(scene="benchmarks/tank3d.xml", threads=1, sets=["Output/Snapshot Interval=10"], front=False),
}
PHASES = ["neighbour search", "predictor (forces)", "PPE assembly", "PPE matrix (Tpetra)", "preconditioner",
          "Krylov solve", "other"]
FIELDS = ["case", "label", "particles", "threads", "steps", "wall_s", "cpu_s", "particle_steps_per_s_per_core",
          "iterations_mean", "iterations_max", "fallback_steps", "front_deviation_pct", "peak_rss_mb",
          "bytes_per_particle"] + [p + " %" for p in PHASES] + ["sets", "load_before", "status", "kokkos_peak"]


@contextlib.contextmanager
def scene_with_solver(scene, preset):
    """The scene, or (preset given) a copy beside it whose Linear Solver includes that preset
    instead (--set cannot replace an Include: it is resolved when the file is read)."""
    if not preset:
        yield scene
        return
    tree = ET.parse(scene)
    include = tree.getroot().find("./ParameterList[@name='Linear Solver']/Parameter[@name='Include']")
    if include is None:
        raise SystemExit(f"{scene}: no 'Linear Solver/Include' to replace with --solver {preset}")
    include.set("value", preset)
    copy = os.path.join(os.path.dirname(scene), f".speed-{os.getpid()}-{os.path.basename(scene)}")
    tree.write(copy)
    try:
        yield copy
    finally:
        os.remove(copy)


def kokkos_memory_tool(out_root):
    """benchmarks/kokkos_memory.cpp built into the runs folder (a Kokkos Tools library)."""
    lib = os.path.join(out_root, "libkokkos_memory.so")
    src = os.path.join(HERE, "kokkos_memory.cpp")
    if not os.path.exists(lib) or os.path.getmtime(lib) < os.path.getmtime(src):
        os.makedirs(out_root, exist_ok=True)
        subprocess.run(["g++", "-O2", "-shared", "-fPIC", "-o", lib, src], check=True)
    return lib


def kokkos_peak(stderr):
    """'total 172 MB: pressure values 65, pressure cols 33, ...' (the five largest) or ''."""
    total = re.search(r"kokkos memory peak: ([0-9.]+) MB", stderr)
    if not total:
        return ""
    parts = re.findall(r"kokkos memory\s+([0-9.]+) MB  (.+)", stderr)[:5]
    return f"total {float(total.group(1)):.0f} MB: " + ", ".join(f"{l} {float(b):.0f}" for b, l in parts)


def run_case(name, plunge, label, extra_sets, out_root, solver=None, memory=False):
    case = CASES[name]
    out = os.path.join(out_root, f"{name}-{label}")
    load = os.getloadavg()[0]
    t0 = time.time()
    with scene_with_solver(os.path.join(ROOT, case["scene"]), solver) as scene:
        cmd = ["/usr/bin/time", "-f", "maxrss_kb %M cpu_s %U %S", plunge, "run", scene, "--output", out]
        for s in case["sets"] + extra_sets:
            cmd += ["--set", s]
        env = dict(os.environ, OMP_NUM_THREADS=str(case["threads"]))
        if memory:
            env["KOKKOS_PROFILE_LIBRARY"] = kokkos_memory_tool(out_root)
        proc = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    print(f"  {name} [{label}]: {time.time() - t0:.1f} s", flush=True)
    with open(out + ".log", "w") as f:
        f.write(" ".join(cmd) + "\n" + proc.stdout + "\n--- stderr ---\n" + proc.stderr)
    text = proc.stdout
    info = parse_run_log(text)
    row = {k: "" for k in FIELDS}
    row.update(case=name, label=label, sets="; ".join(([f"solver {solver}"] if solver else []) + extra_sets),
               load_before=f"{load:.2f}", kokkos_peak=kokkos_peak(proc.stderr))
    if info["particles"] is not None:
        row["particles"], row["threads"] = info["particles"], info["threads"]
    m_rss = re.search(r"maxrss_kb (\d+) cpu_s ([0-9.]+) ([0-9.]+)", proc.stderr)
    if m_rss:
        row["peak_rss_mb"] = f"{int(m_rss.group(1)) / 1024:.0f}"
        row["cpu_s"] = f"{float(m_rss.group(2)) + float(m_rss.group(3)):.2f}"
        if row["particles"]:
            row["bytes_per_particle"] = f"{int(m_rss.group(1)) * 1024 / row['particles']:.0f}"
    if proc.returncode != 0 or info["wall_s"] is None:
        err = [l for l in proc.stderr.splitlines() if l.strip() and not l.startswith("maxrss")]
        row["status"] = err[-1] if err else f"exit status {proc.returncode}"
        return row
    row["status"] = "ok"
    row["fallback_steps"] = info["fallback_steps"]
    steps, wall = info["steps"], info["wall_s"]
    row["steps"], row["wall_s"] = steps, f"{wall:.2f}"
    row["particle_steps_per_s_per_core"] = f"{row['particles'] * steps / wall / row['threads']:.3g}"
    for p in PHASES:
        mp = re.search(re.escape(p) + r"\s+([0-9.]+) s\s+([0-9.]+) %", text)
        if mp:
            row[p + " %"] = mp.group(2)
    mi = re.search(r"PPE iterations: mean ([0-9.]+), max (\d+)", text)
    if mi:
        row["iterations_mean"], row["iterations_max"] = mi.group(1), mi.group(2)
    if case["front"]:
        c = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "examples/dam_break/compare.py"), out],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        mf = re.search(r"mean \|relative deviation\| = ([0-9.]+) %", c.stdout)
        if mf:
            row["front_deviation_pct"] = mf.group(1)
    return row


def write_tables(csv_path, md_path):
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    lines = ["# Speed and memory (benchmarks/speed.py)", "",
             "Rows in run order; wall times only compare between runs on an otherwise idle machine "
             "(load_before is the 1-minute load average before the run); cpu_s (user + system, all "
             "threads) is less sensitive to other load. Phases are % of the step's timed total.", ""]
    cols = ["label", "sets", "particles", "threads", "steps", "wall_s", "cpu_s", "particle_steps_per_s_per_core",
            "iterations_mean", "iterations_max", "fallback_steps", "front_deviation_pct", "peak_rss_mb", "bytes_per_particle"] + \
           [p + " %" for p in PHASES] + ["load_before", "status", "kokkos_peak"]
    for case in CASES:
        sel = [r for r in rows if r["case"] == case]
        if not sel:
            continue
        lines += [f"## {case}", "", "| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
        lines += ["| " + " | ".join(r.get(c, "") for c in cols) + " |" for r in sel]
        lines.append("")
    with open(md_path, "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--label", required=True, help="the row's name in the tables (e.g. before, after)")
    ap.add_argument("--plunge", default=os.path.join(ROOT, "build", "plunge"))
    ap.add_argument("--set", action="append", default=[], help="an override for every case")
    ap.add_argument("--solver", help="a solver preset (parameter-lists/) to include instead of the scene's")
    ap.add_argument("--memory", action="store_true",
                    help="name the largest arrays at the peak of Kokkos memory (benchmarks/kokkos_memory.cpp)")
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--runs", default=os.path.join(ROOT, "output", "benchmarks", "speed"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    csv_path = os.path.join(args.out, "speed.csv")
    new = not os.path.exists(csv_path)
    for name in args.cases:
        row = run_case(name, args.plunge, args.label, args.set, args.runs, args.solver, args.memory)
        with open(csv_path, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            if new:
                w.writeheader()
                new = False
            w.writerow(row)
        write_tables(csv_path, os.path.join(args.out, "speed.md"))
        print("    " + ", ".join(f"{k}={row[k]}" for k in ("steps", "wall_s", "particle_steps_per_s_per_core",
                                                            "iterations_mean", "front_deviation_pct",
                                                            "bytes_per_particle", "status")), flush=True)


if __name__ == "__main__":
    main()
