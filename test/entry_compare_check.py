#!/usr/bin/python3
"""examples/cylinder_entry/compare.py on an archive with a summary row kept without its histories
(the ctest study's circle, kept by study.py --keep, copied as three spin cases):

- spin200 gets the circle's histories, spin157 only its summary row, with the peak pressure
  scaled by 0.9 (spin157) and 0.8 (spin200);
- the statements that read only the summary rows are decided, not SKIPPED, from the rows: spin
  lowers the impact pressure AGREEs (the scaled peaks); more spin a slower penetration and the
  widest cavity later DISAGREE (equal numbers, strict orderings); the open cavity of the 30 ms run
  is not a deep seal;
- the one that reads the histories (the fastest spin gives the fluid the least energy) is SKIPPED
  and names spin157 as a row without histories; the shapes' statements name their missing cases.
Usage: entry_compare_check.py KEPT_ARCHIVE WORK_DIR. Exit status 0 when all hold.
"""
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = os.path.join(HERE, "..", "examples", "cylinder_entry", "compare.py")


def main():
    kept, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "cases"))
    with open(os.path.join(kept, "summary.csv"), newline="") as f:
        reader = csv.DictReader(f)
        fields, circle = reader.fieldnames, next(r for r in reader if r["case"] == "circle")
    with open(os.path.join(work, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for name, scale in (("circle", 1.0), ("spin157", 0.9), ("spin200", 0.8)):
            w.writerow(dict(circle, case=name, peak_pressure=str(scale * float(circle["peak_pressure"]))))
    for name in ("circle", "spin200"):
        shutil.copytree(os.path.join(kept, "cases", "circle"), os.path.join(work, "cases", name))
    out = subprocess.run([sys.executable, COMPARE, work], capture_output=True, text=True)
    print(out.stdout + out.stderr)
    verdict = {line[10:].split(":")[0]: line[:9].strip() for line in out.stdout.splitlines() if line[:9].strip()}
    expect = {
        "Spin lowers the impact pressure (figure 10)": "AGREE",
        "More spin, slower penetration (figure 11)": "DISAGREE",
        "With spin the widest cavity (fluid-KE minimum) comes later (figure 12b)": "DISAGREE",
        "The circle at Fr 4.6 seals deep, close to the cylinder (figure 1e)": "DISAGREE",
        "The fastest spin gives the fluid the least energy (figure 12)": "SKIPPED",
        "AR 0.5 loses its kinetic energy more slowly at the start of the entry (figure 3)": "SKIPPED",
    }
    ok = out.returncode == 0
    for text, v in expect.items():
        if verdict.get(text) != v:
            print(f"FAIL  {text}: {verdict.get(text)} (expected {v})")
            ok = False
    lines = out.stdout.splitlines()
    if not any("least energy" in s and "histories missing (summary row only): spin157" in s for s in lines):
        print("FAIL  the energy statement does not name spin157 as a row without histories")
        ok = False
    if not any("AR 0.5" in s and "cases missing: ar0.5, ar0.8, ar1.2, ar1.5" in s for s in lines):
        print("FAIL  the shapes' statement does not name its missing cases")
        ok = False
    print("entry compare check: " + ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
