#!/usr/bin/python3
"""examples/cylinder_entry/compare.py on an archive with a summary row kept without its histories
(the ctest study's circle, kept by study.py --keep, copied as three spin cases):

- spin200 gets the circle's histories, spin157 only its summary row, with the peak pressure
  scaled by 0.9 (spin157) and 0.8 (spin200);
- the statements that read only the summary rows are decided, not SKIPPED, from the rows: spin
  lowers the impact pressure AGREEs (the scaled peaks); more spin a slower penetration is
  UNRESOLVED (equal numbers: within the resolution's spread), and DISAGREEs once spin200's
  penetration is 2 % deeper than the circle's; the open cavity of the 30 ms run is not a deep seal;
- the density statement from rows rho500, circle, rho2000, rho4000 with made-up seals: AGREE for
  seal times 100, 104, 109, 113 ms at 0, 0.3, 1.3, 3.2 D above the body; UNRESOLVED with the
  seal points all 0.3 D above it; DISAGREE with rho4000's seal at 103 ms;
- those that read the histories (the fastest spin gives the fluid the least energy, the widest
  cavity later with spin) are SKIPPED and name spin157 as a row without histories; the shapes'
  statements name their missing cases.
Then spin157 gets the circle's histories too, and the widest cavity's statement is decided by its
1 % bands: UNRESOLVED on the same histories; AGREE once the circle's open cavity is made to peak
early (times a decay after 15 ms), and DISAGREE once spin200's is instead. Last, the bottom pressures
are replaced by a made-up decay after the impact: the inflection disappears with spin AGREEs with a
rebound (600 Pa at 1.2 ms) in the circle's only, DISAGREEs with one in spin200's too, and is
UNRESOLVED with none in the circle's. And the four ellipses as copies of the circle, their open
cavity's width scaled: the cavity wider with the aspect ratio AGREEs for widths 0.8, 0.9, 1, 1.1,
1.2 times the circle's, DISAGREEs with ar1.5's 0.9 times, and is UNRESOLVED with all equal. And
their bottom pressures made up as broken lines whose slope falls 162, 54, 18, 6 and 2-fold at
0.8 ms (ar0.5 to ar1.5): the knee sharper for low aspect ratios AGREEs, DISAGREEs with the folds
reversed, and is UNRESOLVED with all 20-fold. And the fluid's kinetic energy made up as a peak at
5 ms, a minimum at 15 ms and a rise to 25 ms: with
spin the minimum more pronounced AGREEs where the spinning cases dip deeper (minimum / peak 0.2
and 0.1 against the circle's 0.3) and DISAGREEs where they dip less; after it the fluid's energy
approaches the circle's AGREEs where their peaks are lower and their rises the circle's, and
DISAGREEs where their peaks are the circle's too. Last, the shapes' rotations made up: the prolate
cylinder's small rotations AGREE with ar0.5 turned 0.06 rad and the others 0.005, DISAGREE with
ar0.5 at 0.005 too, and are UNRESOLVED with ar0.8 turned more (0.08). And the cavity wall against the
density: SKIPPED, naming them, where the density cases have no cavity_wall.csv; with one made up
for each, AGREE where the undulation (0.05, 0.07, 0.09, 0.11 D) and the pieces shed (5, 10, 40,
90) rise with the density, DISAGREE where rho4000's wall is as smooth as rho500's, UNRESOLVED
where all are equal; AGREE where rho500's wall is never D high (no undulation) and the other
three rise. Last, --figures writes the comparison plots, per family, and the energies.
Usage: entry_compare_check.py KEPT_ARCHIVE WORK_DIR. Exit status 0 when all hold.
"""
import csv
import gzip
import math
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = os.path.join(HERE, "..", "examples", "cylinder_entry", "compare.py")
WIDEST = "With spin the widest cavity (fluid-KE minimum) comes later (figure 12b)"
INFLECTION = "The inflection after the impact disappears with spin (figure 10)"
WIDER = "The cavity becomes wider with the aspect ratio (figures 6-9)"
DEEPER_DIP = "With spin the fluid's kinetic-energy minimum is more pronounced (figure 12b)"
CATCHES_UP = "After that minimum the fluid's kinetic energy with spin approaches the circle's (figure 12b)"
PROLATE = "The prolate cylinder (AR 0.5) shows small rotations (figure 6)"
KNEE = "The inflection after the impact is more remarkable for low aspect ratios (figure 4)"
WALL = "Denser cylinders' cavity walls undulate more and break up into filaments (figures 13-15)"
DENSITY = "Denser cylinders pinch off later and farther from the body (figure 15)"


def verdicts(work):
    out = subprocess.run([sys.executable, COMPARE, work], capture_output=True, text=True)
    print(out.stdout + out.stderr)
    return out, {line.split(None, 1)[1].split(":")[0]: line.split()[0] for line in out.stdout.splitlines()
                 if line.split(None, 1)[0] in ("AGREE", "DISAGREE", "UNRESOLVED", "SKIPPED")}


def rewrite(path, column, value):
    """The gzipped CSV history at path with column set to value(t, old value) in every row."""
    with gzip.open(path, "rt", newline="") as f:
        reader = csv.DictReader(f)
        fields, rows = reader.fieldnames, list(reader)
    for r in rows:
        r[column] = repr(value(float(r["time"]), float(r[column])))
    with gzip.open(path, "wt", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def peak_early(case):
    """The case's open cavity times exp(-(t - 15 ms) / 3 ms) after 15 ms: its largest comes early."""
    rewrite(os.path.join(case, "cavity.csv.gz"), "open_volume",
            lambda t, v: v * (math.exp(-(t - 0.015) / 0.003) if t > 0.015 else 1.0))


def plant_pressure(case, rebound):
    """The case's bottom pressure (bodies.csv p_probe) made up: a decay from the impact, with a rise
    of 600 Pa about 1.2 ms where rebound is True."""
    rewrite(os.path.join(case, "bodies.csv.gz"), "p_probe",
            lambda t, _: 4e4 * math.exp(-t / 1.5e-4) + 3e3 * max(0.0, 1.0 - t / 0.01)
            + (600.0 * math.exp(-((t - 1.2e-3) / 1.5e-4) ** 2) if rebound else 0.0))


def main():
    kept, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "cases"))
    with open(os.path.join(kept, "summary.csv"), newline="") as f:
        reader = csv.DictReader(f)
        fields, circle = reader.fieldnames, next(r for r in reader if r["case"] == "circle")
    D = float(circle["D"])

    def write_summary(spin200_penetration=1.0, seals=None, shapes=False):
        """The circle's row as three spin cases and, with seals = {case: (seal time [s], seal point
        above the body [D])}, as the density cases; with shapes, as the four ellipses too."""
        with open(os.path.join(work, "summary.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            for name, scale in (("circle", 1.0), ("spin157", 0.9), ("spin200", 0.8)):
                pen = float(circle["penetration_20ms"]) * (spin200_penetration if name == "spin200" else 1.0)
                row = dict(circle, case=name, peak_pressure=str(scale * float(circle["peak_pressure"])),
                           penetration_20ms=repr(pen))
                if seals and name == "circle":  # the 30 ms run has not sealed
                    row.update(seal_time=repr(seals[name][0]), seal_to_body=repr(seals[name][1] * D))
                w.writerow(row)
            for name, (t, d) in (seals or {}).items():
                if name != "circle":
                    w.writerow(dict(circle, case=name, seal_time=repr(t), seal_to_body=repr(d * D)))
            for name in ("ar0.5", "ar0.8", "ar1.2", "ar1.5") if shapes else ():
                w.writerow(dict(circle, case=name))
    write_summary()
    for name in ("circle", "spin200"):
        shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", name))
    out, verdict = verdicts(work)
    expect = {
        "Spin lowers the impact pressure (figure 10)": "AGREE",
        "More spin, slower penetration (figure 11)": "UNRESOLVED",
        WIDEST: "SKIPPED",
        "The circle at Fr 4.6 seals deep, close to the cylinder (figure 1e)": "DISAGREE",
        "The fastest spin gives the fluid the least energy (figure 12)": "SKIPPED",
        "AR 0.5 loses its kinetic energy more slowly at the start of the entry (figure 3)": "SKIPPED",
    }
    ok = out.returncode == 0
    for text, v in expect.items():
        if verdict.get(text) != v:
            print(f"FAIL  {text}: {verdict.get(text)} (expected {v})")
            ok = False
    write_summary(spin200_penetration=1.02)
    got = verdicts(work)[1].get("More spin, slower penetration (figure 11)")
    print(f"{'ok  ' if got == 'DISAGREE' else 'FAIL'}  spin200 2 % deeper: {got} (expected DISAGREE)")
    ok = ok and got == "DISAGREE"
    # The density statement, seal times [s] and seal points above the body [D] made up.
    later = {"rho500": (0.100, 0.0), "circle": (0.104, 0.3), "rho2000": (0.109, 1.3), "rho4000": (0.113, 3.2)}
    for step, seals, expected in (
            ("later and farther", later, "AGREE"),
            ("the same seal point", {c: (t, 0.3) for c, (t, _) in later.items()}, "UNRESOLVED"),
            ("rho4000 seals early", dict(later, rho4000=(0.103, 3.2)), "DISAGREE")):
        write_summary(seals=seals)
        got = verdicts(work)[1].get(DENSITY)
        print(f"{'ok  ' if got == expected else 'FAIL'}  density, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    write_summary()
    lines = out.stdout.splitlines()
    if not any("least energy" in s and "histories missing (summary row only): spin157" in s for s in lines):
        print("FAIL  the energy statement does not name spin157 as a row without histories")
        ok = False
    if not any("AR 0.5" in s and "cases missing: ar0.5, ar0.8, ar1.2, ar1.5" in s for s in lines):
        print("FAIL  the shapes' statement does not name its missing cases")
        ok = False
    if not any("widest" in s and "histories missing (summary row only): spin157" in s for s in lines):
        print("FAIL  the widest cavity's statement does not name spin157 as a row without histories")
        ok = False
    # The widest cavity by its bands.
    shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", "spin157"))
    for step, early, expected in (("same histories", None, "UNRESOLVED"), ("circle early", "circle", "AGREE"),
                                  ("spin200 early", "spin200", "DISAGREE")):
        if early:
            for name in ("circle", "spin157", "spin200"):  # all three from the kept circle again
                shutil.rmtree(os.path.join(work, "cases", name))
                shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", name))
            peak_early(os.path.join(work, "cases", early))
        got = verdicts(work)[1].get(WIDEST)
        print(f"{'ok  ' if got == expected else 'FAIL'}  widest cavity, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # The inflection after the impact, by the bottom pressure's rebound.
    for step, with_rebound, expected in (("in the circle only", ("circle",), "AGREE"),
                                         ("in spin200 too", ("circle", "spin200"), "DISAGREE"),
                                         ("in none", (), "UNRESOLVED")):
        for name in ("circle", "spin157", "spin200"):
            plant_pressure(os.path.join(work, "cases", name), name in with_rebound)
        got = verdicts(work)[1].get(INFLECTION)
        print(f"{'ok  ' if got == expected else 'FAIL'}  inflection, a rebound {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # The cavity's width against the aspect ratio.
    write_summary(shapes=True)
    for step, scales, expected in (("rising", (0.8, 0.9, 1.0, 1.1, 1.2), "AGREE"),
                                   ("ar1.5 narrower", (0.8, 0.9, 1.0, 1.1, 0.9), "DISAGREE"),
                                   ("all equal", (1.0,) * 5, "UNRESOLVED")):
        for name, scale in zip(("ar0.5", "ar0.8", "circle", "ar1.2", "ar1.5"), scales):
            shutil.rmtree(os.path.join(work, "cases", name), ignore_errors=True)
            shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", name))
            rewrite(os.path.join(work, "cases", name, "cavity.csv.gz"), "width", lambda t, v: v * scale)
        got = verdicts(work)[1].get(WIDER)
        print(f"{'ok  ' if got == expected else 'FAIL'}  cavity width, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # The knee of the bottom pressure's decay against the aspect ratio: a broken line turning at 0.8 ms
    # to 1.2 kPa/ms from FOLD times that.
    for step, folds, expected in (("sharper for low AR", (162, 54, 18, 6, 2), "AGREE"),
                                  ("sharper for high AR", (2, 6, 18, 54, 162), "DISAGREE"),
                                  ("all equal", (20,) * 5, "UNRESOLVED")):
        for name, fold in zip(("ar0.5", "ar0.8", "circle", "ar1.2", "ar1.5"), folds):
            rewrite(os.path.join(work, "cases", name, "bodies.csv.gz"), "p_probe",
                    lambda t, _: 5e3 - 1.2e6 * (t - 8e-4) * (fold if t < 8e-4 else 1.0))
        got = verdicts(work)[1].get(KNEE)
        print(f"{'ok  ' if got == expected else 'FAIL'}  knee, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # The fluid's kinetic-energy minimum with spin: (peak at 5 ms, minimum at 15 ms, level at 25 ms) in J/m.
    for step, curves, expected in (
            ("spin dips deeper", {"circle": (1.0, 0.3, 0.6), "spin157": (1.0, 0.2, 0.6), "spin200": (1.0, 0.1, 0.6)},
             {DEEPER_DIP: "AGREE", CATCHES_UP: "DISAGREE"}),
            ("spin dips less, catches up", {"circle": (1.0, 0.3, 0.6), "spin157": (0.7, 0.3, 0.6),
                                            "spin200": (0.5, 0.3, 0.6)}, {DEEPER_DIP: "DISAGREE", CATCHES_UP: "AGREE"})):
        for name, (peak, low, later) in curves.items():
            rewrite(os.path.join(work, "cases", name, "diagnostics.csv.gz"), "fluid_ke",
                    lambda t, _: float(np.interp(t, [0.0, 0.005, 0.015, 0.025], [0.0, peak, low, later])))
        got = verdicts(work)[1]
        for text, want in expected.items():
            print(f"{'ok  ' if got.get(text) == want else 'FAIL'}  {step}: {text}: {got.get(text)} (expected {want})")
            ok = ok and got.get(text) == want
    # The prolate cylinder's rotation, |angle| in rad made up for each shape.
    for step, turns, expected in (("ar0.5 turns", {"ar0.5": 0.06}, "AGREE"), ("none turns", {}, "DISAGREE"),
                                  ("ar0.8 turns more", {"ar0.5": 0.06, "ar0.8": 0.08}, "UNRESOLVED")):
        for name in ("ar0.5", "ar0.8", "circle", "ar1.2", "ar1.5"):
            rewrite(os.path.join(work, "cases", name, "bodies.csv.gz"), "angle",
                    lambda t, _: turns.get(name, 0.005) * math.sin(t / 0.01))
        got = verdicts(work)[1].get(PROLATE)
        print(f"{'ok  ' if got == expected else 'FAIL'}  rotation, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # The cavity wall against the density: cavity_wall.csv made up, a row every 5 ms over 5-110 ms,
    # (undulation [D], pieces) for each density case (the rows' means over 40-90 ms are these).
    later = {"rho500": (0.100, 0.0), "circle": (0.104, 0.3), "rho2000": (0.109, 1.3), "rho4000": (0.113, 3.2)}
    write_summary(seals=later)
    got = verdicts(work)
    text = next((s for s in got[0].stdout.splitlines() if WALL in s), "")
    missing = got[1].get(WALL) == "SKIPPED" and "cavity_wall.csv missing: rho500, rho2000, rho4000" in text
    print(f"{'ok  ' if missing else 'FAIL'}  cavity wall, the density cases' files missing: {text}")
    ok = ok and missing
    for step, walls, expected in (
            ("rising", {"rho500": (0.05, 5), "circle": (0.07, 10), "rho2000": (0.09, 40), "rho4000": (0.11, 90)},
             "AGREE"),
            ("rho4000 smoother", {"rho500": (0.05, 5), "circle": (0.07, 10), "rho2000": (0.09, 40),
                                  "rho4000": (0.05, 90)}, "DISAGREE"),
            ("all equal", {c: (0.08, 20) for c in later}, "UNRESOLVED"),
            ("rho500's wall never D high", {"rho500": (math.nan, 5), "circle": (0.07, 10), "rho2000": (0.09, 40),
                                            "rho4000": (0.11, 90)}, "AGREE")):
        for name, (undulation, pieces) in walls.items():
            if name != "circle":
                shutil.rmtree(os.path.join(work, "cases", name), ignore_errors=True)
                shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", name))
            with gzip.open(os.path.join(work, "cases", name, "cavity_wall.csv.gz"), "wt", newline="") as f:
                f.write("time,rows,undulation_D,undulation_dx,pieces,pieces_area_D2\n")
                f.writelines(f"{t * 1e-3!r},50,{undulation!r},{undulation * 40!r},{pieces},0.1\n" for t in range(5, 115, 5))
        got = verdicts(work)[1].get(WALL)
        print(f"{'ok  ' if got == expected else 'FAIL'}  cavity wall, {step}: {got} (expected {expected})")
        ok = ok and got == expected
    # --figures: the comparison plots from the kept histories, per family, and each case's energies.
    figures = os.path.join(work, "figures")
    out = subprocess.run([sys.executable, COMPARE, work, "--figures", figures], capture_output=True, text=True)
    wanted = ["penetration.png", "spin_penetration.png", "density_probe_pressure_early.png", "shapes_drag.png",
              "energy_spin200.png"]
    bad = [f for f in wanted if not os.path.isfile(os.path.join(figures, f))
           or open(os.path.join(figures, f), "rb").read(8) != b"\x89PNG\r\n\x1a\n"]
    print(f"{'ok  ' if out.returncode == 0 and not bad else 'FAIL'}  --figures: "
          + (f"missing or not PNG: {', '.join(bad)}" if bad else f"{len(os.listdir(figures))} written") + out.stderr)
    ok = ok and out.returncode == 0 and not bad
    print("entry compare check: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
