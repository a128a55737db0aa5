#!/usr/bin/python3
"""Rigid-body study (issue "Rigid bodies entering water"): every run the closing note reports.

  greenhow       Greenhow & Lin at D/dx = 11, 22, 44 (convergence, with run times), a tank twice
                 as wide, the Lattice layout, the Passive Fluid coupling, no added-mass
                 stabilisation, an inviscid run (energy drift), the neutral cylinder
  stress         steel (7860) at 5 m/s to the floor, spin 200 rad/s, a light box (200) rising, two
                 cylinders side by side: each must reach its end time
  spin           the cylinder spinning at 200 rad/s with body Viscosity Factor 1 and 100 and the
                 Mirror body velocity: how much the spin drags the water
  slamming       examples/slamming (Prescribed entry at 2 m/s): Cs against h/D
  performance    the Greenhow scene with and without the body, 100 fixed steps, cost per step

Runs go to RUNS/NAME (default output/benchmarks/bodies, ignored by git); two run at a time, each on
one thread (--jobs). A run whose log says "run finished" is not repeated (--fresh repeats all).
Writes OUT/bodies.md (the tables) and figures into OUT (default benchmarks/results/):
greenhow_convergence.png, greenhow_energy.png, stress_bodies.png, spin_bodies.png, slamming.png.
About 30 minutes on 2 cores. Usage: bodies.py [--only GROUP ...] [--jobs 2] [--fresh] [--out DIR]
[--plunge BINARY] [--report-only]; run the performance group alone on an idle machine.
"""
import argparse
import concurrent.futures as cf
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validation_common as vc  # noqa: E402

GL = "examples/greenhow_lin/scene.xml"
WIDE = ["Domain/Upper Corner={2.3, 1.2}", "Geometry/Blocks/Water/Upper Corner={2.0, 0.3}",
        "Geometry/Blocks/Tank/Upper Corner={2.0, 0.6}", "Geometry/Blocks/Cylinder/Centre={1.0, 0.355}"]
SPIN = ["Geometry/Blocks/Cylinder/Initial Angular Velocity={200}", "Time Stepping/End Time=0.08"]
RUNS = {
    "greenhow": {
        "gl_D11": (GL, ["Geometry/Particle Spacing=0.01"]),
        "gl_D22": (GL, []),
        "gl_D44": (GL, ["Geometry/Particle Spacing=0.0025"]),
        "gl_wide": (GL, WIDE),
        "gl_lattice": (GL, ["Geometry/Blocks/Cylinder/Layout=Lattice"]),
        "gl_passive": (GL, ["Rigid Bodies/Pressure Coupling=Passive Fluid"]),
        "gl_explicit": (GL, ["Rigid Bodies/Added Mass Stabilisation=0"]),
        "gl_inviscid": (GL, ["Fluid/Viscosity=0"]),
        "gl_neutral": ("examples/greenhow_lin/neutral.xml", []),
    },
    "stress": {
        "steel_floor": (GL, ["Geometry/Blocks/Cylinder/Density=7860", "Geometry/Blocks/Cylinder/Initial Velocity={0, -5}",
                             "Time Stepping/End Time=0.3", "Domain/Lower Corner={-2, -0.05}",
                             "Domain/Upper Corner={3, 5}"]),
        "spin_200": (GL, SPIN),
        "light_box": ("examples/body_stress/light_box.xml", []),
        "two_cylinders": ("examples/body_stress/two_cylinders.xml", []),
    },
    "spin": {
        "spin_factor100": (GL, SPIN + ["Geometry/Blocks/Cylinder/Viscosity Factor=100"]),
        "spin_mirror": (GL, SPIN + ["Physics/Viscosity/Body Velocity=Mirror"]),
    },
    "slamming": {"slamming": ("examples/slamming/scene.xml", [])},
    "performance": {
        "perf_body": (GL, ["Time Stepping/Mode=Fixed", "Time Stepping/Time Step=2e-4", "Time Stepping/Maximum Steps=100"]),
        "perf_nobody": ("NOBODY", ["Time Stepping/Mode=Fixed", "Time Stepping/Time Step=2e-4",
                                   "Time Stepping/Maximum Steps=100"]),
    },
}
G = 9.81


def no_body_scene(runs):
    """The Greenhow scene without its Cylinder block (same fluid, walls and solver)."""
    text = open(os.path.join(ROOT, GL)).read()
    a = text.index('      <ParameterList name="Cylinder">')
    b = text.index("</ParameterList>", text.index('name="Layout"', a)) + len("</ParameterList>\n")
    path = os.path.join(runs, "nobody.xml")
    os.makedirs(runs, exist_ok=True)
    with open(path, "w") as f:
        f.write(text[:a] + text[b:])
    return path


def finished(run_dir):
    log = run_dir + ".log"
    return os.path.exists(log) and "run finished" in open(log).read()


def run_all(names, runs, jobs, fresh, plunge=None):
    todo = []
    for group in names:
        for name, (scene, sets) in RUNS[group].items():
            d = os.path.join(runs, name)
            if scene == "NOBODY":
                scene = no_body_scene(runs)
            if fresh or not finished(d):
                todo.append((name, scene, sets, d))
    print(f"bodies.py: {len(todo)} runs to do, {jobs} at a time", flush=True)
    with cf.ThreadPoolExecutor(jobs) as pool:
        futures = {pool.submit(vc.run_plunge, s, d, sets, plunge, 1): n for n, s, sets, d in todo}
        for f in cf.as_completed(futures):
            info = f.result()
            print(f"  {futures[f]}: {'ok' if info['ok'] else 'FAILED: ' + str(info['error'])}, "
                  f"{info.get('wall_s') or info['elapsed_s']:.1f} s", flush=True)


def log_info(d):
    text = open(d + ".log").read() if os.path.exists(d + ".log") else ""
    m = re.search(r"run finished: (\d+) steps to t = (\S+) s in (\S+) s wall", text)
    fail = re.search(r"run failed at (.*)", text)
    return dict(ok=m is not None, steps=int(m.group(1)) if m else None, wall=float(m.group(3)) if m else None,
                error=fail.group(1).strip() if fail else (None if m else "no result"),
                body=re.findall(r"^(body '.*)$", text, re.M),
                particles=int(re.search(r"(\d+) particles:", text).group(1)) if "particles:" in text else None)


def penetration(d):
    D = 2 * vc.read_param(d, "Semi-Axes", within="Cylinder")[0]
    b = vc.read_bodies(d)[0]
    return b["time"] * np.sqrt(G / D), (b["y"][0] - b["y"]) / D


def greenhow(runs, out, md):
    import matplotlib.pyplot as plt
    ref = vc.read_csv(os.path.join(ROOT, "examples/greenhow_lin/reference/greenhow_lin_rho500.csv"))
    use = ref["T"] <= 1.1 + 1e-9
    md.append("## Greenhow & Lin (density 500, V0 = 2.955 m/s): penetration (y0 - y)/D against the experiment\n")
    md.append("Deviation (simulated - experiment) / D at each reference point with T <= 1.1 (target 0.05):\n")
    variants = [("D/11", "gl_D11"), ("D/22 (default)", "gl_D22"), ("D/44", "gl_D44"), ("D/22, tank 2 m wide", "gl_wide"),
                ("D/22, Lattice layout", "gl_lattice"), ("D/22, Passive Fluid coupling", "gl_passive"),
                ("D/22, no added-mass stabilisation", "gl_explicit"), ("D/22, inviscid", "gl_inviscid")]
    head = "| run | particles | steps | wall [s] | " + " | ".join(f"T = {T:.3f}" for T in ref["T"][use]) + " | max |\n"
    md.append(head + "|" + "---|" * (head.count("|") - 1) + "\n")
    curves = {}
    for label, name in variants:
        d = os.path.join(runs, name)
        info = log_info(d)
        if not info["ok"]:
            md.append(f"| {label} | | | | failed: {info['error']} |\n")
            continue
        T, pen = penetration(d)
        curves[label] = (T, pen)
        dev = [np.interp(Tr, T, pen) - pr for Tr, pr in zip(ref["T"][use], ref["pen"][use])]
        md.append(f"| {label} | {info['particles']} | {info['steps']} | {info['wall']:.0f} | " +
                  " | ".join(f"{x:+.4f}" for x in dev) + f" | {max(abs(x) for x in dev):.4f} |\n")
    if "D/22 (default)" in curves and "D/22, tank 2 m wide" in curves:
        T0, p0 = curves["D/22 (default)"]
        T1, p1 = curves["D/22, tank 2 m wide"]
        m = T0 <= 1.1
        md.append(f"\nTank width: 1 m against 2 m, max |difference of penetration| up to T = 1.1: "
                  f"{np.max(np.abs(p0[m] - np.interp(T0[m], T1, p1))):.4f} D.\n")
    for name in ("gl_D22", "gl_lattice"):
        info = log_info(os.path.join(runs, name))
        for line in info["body"]:
            md.append(f"\n`{name}`: {line}\n")
    d = os.path.join(runs, "gl_neutral")
    if log_info(d)["ok"]:
        T, pen = penetration(d)
        md.append("\nNeutral cylinder (density 1000): penetration " + ", ".join(
            f"{np.interp(x, T, pen):.3f} D at T = {x}" for x in (0.25, 0.5, 0.8, 1.1)) + " (no reference data).\n")
        curves["D/22, density 1000"] = (T, pen)
    # Energy: fluid KE + PE + body KE + PE, relative to the body's kinetic energy at entry.
    fig2, ax2 = plt.subplots(figsize=(6, 4))
    md.append("\nTotal energy (fluid + body, kinetic + potential) minus its initial value, over the body's initial "
              "kinetic energy:\n\n| run | max growth | at the end |\n|---|---|---|\n")
    for label, name in [("D/22 (water's viscosity)", "gl_D22"), ("D/22 inviscid", "gl_inviscid")]:
        d = os.path.join(runs, name)
        if not log_info(d)["ok"]:
            continue
        diag = vc.read_diagnostics(d)
        b = vc.read_bodies(d)[0]
        # At t = 0 the fluid is at rest (its potential energy moves by O(dt^2) in the first step)
        # and bodies.csv row 0 is the body as placed.
        ke0 = b["ke_trans"][0] + b["ke_rot"][0]
        e = (diag["total_energy"] - (diag["fluid_pe"][0] + ke0 + b["pe"][0])) / ke0
        md.append(f"| {label} | {100 * max(0.0, e.max()):+.2f} % | {100 * e[-1]:+.2f} % |\n")
        ax2.plot(diag["time"] * 1e3, 100 * e, label=label)
    ax2.set_xlabel("t [ms]")
    ax2.set_ylabel("(E - E0) / KE_body(0) [%]")
    ax2.grid(alpha=0.3)
    ax2.legend()
    fig2.tight_layout()
    fig2.savefig(os.path.join(out, "greenhow_energy.png"), dpi=120)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(ref["T"], ref["pen"], "ko", label="Greenhow & Lin (1983)")
    for label, (T, pen) in curves.items():
        ax.plot(T, pen, "-" if label.startswith("D/") and "," not in label else "--", lw=1, label=label)
    ax.set_xlabel(r"$T = t\sqrt{g/D}$")
    ax.set_ylabel(r"$(y_0 - y)/D$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "greenhow_convergence.png"), dpi=130)
    md.append("\nFigures: `greenhow_convergence.png`, `greenhow_energy.png`.\n\n")


def stress(runs, out, md):
    md.append("## Stress runs (each must reach its end time)\n\n| run | outcome | steps | wall [s] | what happened |\n"
              "|---|---|---|---|---|\n")
    dirs = []
    for name in RUNS["stress"]:
        d = os.path.join(runs, name)
        info = log_info(d)
        what = ""
        if os.path.exists(os.path.join(d, "bodies.csv")):
            bodies = vc.read_bodies(d)
            b = bodies[0]
            if name == "steel_floor":
                what = (f"lowest centre y = {b['y'].min():.4f} m (floor at 0, R = 0.055), final speed "
                        f"{np.hypot(b['vx'][-1], b['vy'][-1]):.3f} m/s")
            elif name == "spin_200":
                what = f"omega {b['wz'][0]:.0f} -> {b['wz'][-1]:.1f} rad/s, penetration {(b['y'][0] - b['y'][-1]) / 0.11:.2f} D"
            elif name == "light_box":
                what = (f"centre y {b['y'][0]:.3f} -> max {b['y'].max():.3f} m (water level 0.3), "
                        f"final angle {np.degrees(b['angle'][-1]):.1f} deg")
            elif name == "two_cylinders":
                gap = np.hypot(bodies[0]["x"] - bodies[1]["x"], bodies[0]["y"] - bodies[1]["y"]) - 0.11
                what = f"smallest gap between the surfaces {gap.min():.4f} m, final depths {b['y'][-1]:.3f}, {bodies[1]['y'][-1]:.3f} m"
            dirs.append(d + ":" + name)
        md.append(f"| {name} | {'finished' if info['ok'] else 'FAILED: ' + str(info['error'])} | {info['steps']} | "
                  f"{info['wall'] if info['wall'] is None else round(info['wall'])} | {what} |\n")
    if dirs:
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/plot_bodies.py"), *dirs, "--output",
                        os.path.join(out, "stress_bodies.png")], check=False)
    md.append("\nFigure: `stress_bodies.png`.\n\n")


def spin(runs, out, md):
    md.append("## Spinning cylinder (200 rad/s, Greenhow & Lin set-up, 80 ms): no-slip options\n\n"
              "| body velocity in the viscous term | omega at the end [rad/s] | fluid KE at the end [J/m] | "
              "mean torque [N m/m] | wall [s] |\n|---|---|---|---|---|\n")
    dirs = []
    for label, name in [("Rigid, Viscosity Factor 1", "spin_200"), ("Rigid, Viscosity Factor 100 (paper)", "spin_factor100"),
                        ("Mirror", "spin_mirror")]:
        d = os.path.join(runs, name)
        info = log_info(d)
        if not info["ok"]:
            md.append(f"| {label} | failed: {info['error']} | | | |\n")
            continue
        b = vc.read_bodies(d)[0]
        diag = vc.read_diagnostics(d)
        md.append(f"| {label} | {b['wz'][-1]:.2f} | {diag['fluid_ke'][-1]:.3f} | {np.mean(b['tz'][1:]):.4f} | "
                  f"{info['wall']:.0f} |\n")
        dirs.append(d + ":" + label.split(",")[0] + ("" if "," not in label else label.split(",")[1]))
    if dirs:
        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/plot_bodies.py"), *dirs, "--output",
                        os.path.join(out, "spin_bodies.png")], check=False)
    md.append("\nFigure: `spin_bodies.png`.\n\n")


def slamming(runs, out, md):
    d = os.path.join(runs, "slamming")
    md.append("## Slamming: cylinder at constant 2 m/s (D/dx = 40)\n\n```\n")
    if log_info(d)["ok"]:
        _, text = vc.run_compare(os.path.join(ROOT, "examples/slamming/compare.py"), d,
                                 ["--plot", os.path.join(out, "slamming.png")])
        md.append(text.strip() + "\n")
    else:
        md.append(f"failed: {log_info(d)['error']}\n")
    md.append("```\nFigure: `slamming.png`.\n\n")


def performance(runs, out, md):
    a, b = log_info(os.path.join(runs, "perf_body")), log_info(os.path.join(runs, "perf_nobody"))
    md.append("## Cost of a body (Greenhow & Lin, 100 fixed steps of 2e-4 s, 1 thread)\n\n")
    if a["ok"] and b["ok"]:
        md.append(f"| scene | particles | wall [s] | s/step |\n|---|---|---|---|\n"
                  f"| with the body | {a['particles']} | {a['wall']:.2f} | {a['wall'] / a['steps']:.4f} |\n"
                  f"| without | {b['particles']} | {b['wall']:.2f} | {b['wall'] / b['steps']:.4f} |\n\n"
                  f"Ratio per step: {a['wall'] / a['steps'] / (b['wall'] / b['steps']):.3f} (target <= 1.2); per "
                  f"particle-step: {a['wall'] / a['particles'] / (b['wall'] / b['particles']):.3f}.\n\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", nargs="+", choices=list(RUNS), default=list(RUNS))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--fresh", action="store_true")
    ap.add_argument("--runs", default=os.path.join(ROOT, "output/benchmarks/bodies"))
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--report-only", action="store_true", help="only re-read the runs already there")
    ap.add_argument("--plunge", help="the plunge binary (default build/plunge; a copy shields a study from a rebuild)")
    args = ap.parse_args()
    if not args.report_only:
        run_all(args.only, args.runs, args.jobs, args.fresh, args.plunge)
    os.makedirs(args.out, exist_ok=True)
    md = ["# Rigid-body study (benchmarks/bodies.py)\n\n"]
    for group in args.only:
        globals()[group](args.runs, args.out, md)
    path = os.path.join(args.out, "bodies.md")
    with open(path, "w") as f:
        f.write("".join(md))
    print("".join(md))
    print(f"written: {path}")


if __name__ == "__main__":
    main()
