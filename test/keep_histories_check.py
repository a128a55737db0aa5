#!/usr/bin/python3
"""scripts/keep_histories.py on the finished ctest study (verify:cylinder_entry-study's folder):

- the kept (gzipped) histories give scripts/water_entry.py's measurements exactly as the run folder
  does, and the archive's summary.csv holds the case's row as the study wrote it;
- keeping a case again replaces its row (one row per case); a case kept into an archive whose rows
  came in another order goes in the study's order, with the cases the study does not name after;
- a failed case is refused and nothing is written;
- study.py --keep (STUDY_DIR.kept, the ctest study's first run) kept the circle as it finished, with
  the same row and measurements, and not the failed case.
Usage: keep_histories_check.py STUDY_DIR WORK_DIR. Exit status 0 when all hold.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "scripts")
sys.path.insert(0, SCRIPTS)
import keep_histories  # noqa: E402
import water_entry  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def keep(study, archive, *cases):
    return subprocess.run([sys.executable, os.path.join(SCRIPTS, "keep_histories.py"), study, *cases, "--into", archive],
                          capture_output=True, text=True)


def same(a, b):
    """Equal, NaN equal to NaN, through dicts, lists and arrays."""
    if isinstance(a, dict):
        return isinstance(b, dict) and set(a) == set(b) and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple, np.ndarray)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, (float, np.floating)) and isinstance(b, (float, np.floating)) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def main():
    study, work = sys.argv[1], sys.argv[2]
    archive = os.path.join(work, "archive")
    shutil.rmtree(archive, ignore_errors=True)
    failures = []
    r = keep(study, archive, "circle")
    if r.returncode != 0:
        raise SystemExit(f"keep_histories.py failed: {r.stderr}")
    for name in ("scene.resolved.xml", "bodies.csv", "diagnostics.csv", "cavity.csv"):
        if not os.path.exists(os.path.join(archive, "cases", "circle", name + ".gz")):
            failures.append(f"{name}.gz not kept")
    _, run = water_entry.analyse(os.path.join(study, "cases", "circle"))
    _, kept = water_entry.analyse(os.path.join(archive, "cases", "circle"))
    differ = [k for k in run if not same(run[k], kept.get(k))]
    if differ or set(run) != set(kept):
        failures.append(f"measurements differ between the run and the kept histories: {differ}")
    study_row = [x for x in rows(os.path.join(study, "summary.csv")) if x["case"] == "circle"]
    if rows(os.path.join(archive, "summary.csv")) != study_row:
        failures.append("the archive's summary is not the study's row of the circle")
    r = keep(study, archive, "circle")
    if r.returncode != 0 or len(rows(os.path.join(archive, "summary.csv"))) != 1:
        failures.append("keeping the circle again did not replace its row")
    # The study's order: rows "spin200", "other" and "ar0.5" kept in that order (as cases finish), then
    # the circle kept with the study's order ar0.5, circle, spin200.
    ordered = os.path.join(work, "ordered")
    shutil.rmtree(ordered, ignore_errors=True)
    os.makedirs(ordered)
    columns = list(study_row[0])
    keep_histories.write_summary(ordered, columns, [dict(study_row[0], case=c) for c in ("spin200", "other", "ar0.5")])
    keep_histories.keep_case(os.path.join(study, "cases", "circle"), study_row[0], columns, ordered,
                             order=["ar0.5", "circle", "spin200"])
    got = [x["case"] for x in rows(os.path.join(ordered, "summary.csv"))]
    if got != ["ar0.5", "circle", "spin200", "other"]:
        failures.append(f"the archive's rows are not in the study's order: {got}")
    before = open(os.path.join(archive, "summary.csv")).read()
    r = keep(study, archive, "too_thin")
    if r.returncode == 0 or "nothing written" not in r.stderr or "not ok" not in r.stderr:
        failures.append(f"the failed case was not refused: exit {r.returncode}, {r.stderr.strip()}")
    if open(os.path.join(archive, "summary.csv")).read() != before or os.path.exists(os.path.join(archive, "cases", "too_thin")):
        failures.append("refusing the failed case still wrote to the archive")
    # study.py --keep (the first run of the ctest study): the circle kept as it finished, its row as
    # the study's summary wrote it; the failed case not kept.
    at_once = study + ".kept"
    if rows(os.path.join(at_once, "summary.csv")) != study_row:
        failures.append(f"study.py --keep: {at_once}/summary.csv is not the study's row of the circle")
    else:
        _, kept_at_once = water_entry.analyse(os.path.join(at_once, "cases", "circle"))
        if not same(run, kept_at_once):
            failures.append("study.py --keep: the kept circle's measurements differ from the run folder's")
    if os.path.exists(os.path.join(at_once, "cases", "too_thin")):
        failures.append("study.py --keep kept the failed case")
    for f in failures:
        print("FAIL:", f)
    print(f"keep-histories: {len(run)} measurements of the circle identical from the kept histories"
          if not failures else f"keep-histories: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
