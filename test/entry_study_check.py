#!/usr/bin/python3
"""Checks the two-case study of test/data/entry.study.xml (ctest verify:cylinder_entry-study):
  - the circle ran and the too-thin case failed with its message, reported in summary.csv;
  - a second invocation skipped both (the study is resumable, nothing is run twice);
  - the cavity analysis obeys incompressibility at every measurement: the air below the undisturbed
    surface (open cavity + closed bubbles, core/Cavity.hpp) plus the body below it equals the water
    raised above it, to the boundary's length (cavity walls and floor, the body's wetted surface,
    and the free surface across the analysis window, whose rows rise by a fraction of a spacing as
    they find their discrete equilibrium: 0.06 dx in 6 ms on the hexagonal lattice) times half a
    cell: whether a cell on a boundary counts;
  - no energy is created: from step 1 on, the fluid's kinetic + potential energy gained never exceeds
    the body's kinetic + potential energy lost (by more than 1e-6 of the entry kinetic energy).
  - the figures are written: a comparison plot per quantity, the circle's energies and its strip
    (PNGs newer than the run), none for the failed case;
  - the cavity wall is measured in every snapshot after t = 0 (cavity_wall.csv) and kept.
Usage: entry_study_check.py STUDY_DIR SECOND_RUN_LOG"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import validation_common as vc  # noqa: E402
import water_entry  # noqa: E402

out, second = sys.argv[1], sys.argv[2]
ok = True
rows = {r["case"]: r for r in csv.DictReader(open(os.path.join(out, "summary.csv")))}
ok &= vc.check("circle ran (status ok)", 0.0 if rows.get("circle", {}).get("status") == "ok" else 1.0, 0.5)
thin = rows.get("too_thin", {})
ok &= vc.check("too_thin reported failed with its message",
               0.0 if thin.get("status") == "failed" and "thinner than the kernel support" in thin.get("error", "")
               and "-----" not in thin.get("error", "") else 1.0, 0.5)  # not mpirun's banner (--ranks)
text = open(second).read()
skipped = sum(f"[study] {n}: already" in text for n in ("circle", "too_thin"))
ok &= vc.check("cases skipped by the second invocation (of 2)", 2 - skipped, 0.5)

case = os.path.join(out, "cases", "circle")
c = vc.read_csv(os.path.join(case, "cavity.csv"))
s = water_entry.scene_values(case)
cell = 0.5 * s["dx"]  # Output/Cavity/Cell Size (default 0.5 spacings)
lo, hi = (vc.read_param(case, corner, within="Cavity") for corner in ("Lower Corner", "Upper Corner"))
surface = hi[0] - lo[0]  # the free surface across the window (2D)
worst = 0.0
for i in range(len(c["time"])):
    error = abs(c["open_volume"][i] + c["closed_volume"][i] + c["body_below"][i] - c["raised_volume"][i])
    boundary = 2 * c["bottom"][i] + 2 * c["width"][i] + math.pi * s["D"] + surface
    worst = max(worst, error / (boundary * 0.5 * cell))
print(f"incompressibility of the measured cavity: largest |air + body - raised| = {worst:.3f} x (boundary x cell / 2) "
      f"over {len(c['time'])} measurements, the last at t = {c['time'][-1] * 1e3:.1f} ms with "
      f"{c['open_volume'][-1] * 1e6:.0f} mm^2 of open cavity")
ok &= vc.check("incompressibility error / (boundary x cell / 2)", worst, 1.0)
ok &= vc.check("open cavity at the end (mm^2, must be > 0)", -c["open_volume"][-1] * 1e6, 0.0, strict=True)

b = vc.read_bodies(case)[0]
d = vc.read_csv(os.path.join(case, "diagnostics.csv"))
# From step 1 (diagnostics.csv's first row; bodies.csv's row k is step k).
body_energy = (b["ke_trans"] + b["ke_rot"] + b["pe"])[1:]
fluid_energy = d["fluid_ke"] + d["fluid_pe"]
created = max((fluid_energy - fluid_energy[0]) - (body_energy[0] - body_energy)) / (b["ke_trans"][0] + b["ke_rot"][0])
ok &= vc.check("energy created / entry energy", created, 1e-6)

# The figures the study writes: one comparison plot per quantity, and the circle's energies with its
# phases and its strip of particles at them (the failed case has none), each a PNG of this study's.
figures = os.path.join(out, "figures")
expected = [f"{q}.png" for q in ("probe_pressure", "probe_pressure_early", "drag", "deceleration", "penetration",
                                 "vertical_velocity", "angular_velocity", "body_energy", "fluid_energy",
                                 "energy_transferred", "cavity_area", "splash_height", "axis_level")]
expected += ["energy_circle.png", "strip_circle.png"]
since = os.path.getmtime(os.path.join(out, "cases", "circle", "diagnostics.csv"))
bad = []
for name in expected:
    path = os.path.join(figures, name)
    if not os.path.isfile(path) or os.path.getmtime(path) < since:
        bad.append(f"{name} (missing or older than the run)")
        continue
    with open(path, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            bad.append(f"{name} (not a PNG)")
print("figures: " + (", ".join(bad) if bad else f"all {len(expected)} written"))
ok &= vc.check("figures missing or not PNG", float(len(bad)), 0.5)
ok &= vc.check("figures of the failed case", float(len([f for f in os.listdir(figures) if "too_thin" in f])), 0.5)

# The cavity wall (scripts/cavity_wall.py), a row per snapshot after t = 0 in the case's
# cavity_wall.csv, and kept with the histories by --keep (the archive beside the study folder).
snaps = [f for f in os.listdir(case) if f.startswith("particles_") and f.endswith(".h5")]
walls = vc.read_csv(os.path.join(case, "cavity_wall.csv"))
ok &= vc.check("cavity_wall.csv rows against snapshots after t = 0", abs(len(walls["time"]) - (len(snaps) - 1)), 0.5)
ok &= vc.check("cavity_wall.csv kept", 0.0 if os.path.isfile(os.path.join(out + ".kept", "cases", "circle",
                                                                            "cavity_wall.csv.gz")) else 1.0, 0.5)
sys.exit(0 if ok else 1)
