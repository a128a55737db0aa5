#!/usr/bin/python3
"""Keep the histories of finished study cases (scripts/study.py) where they outlive the run folder.

    keep_histories.py STUDY_DIR CASE [CASE ...] --into ARCHIVE_DIR

A D/40 case of the paper's study takes more than an hour on one core, so its cases are run over
several sessions, and a run folder (GBs of snapshots) does not last. What the study's comparisons
read of a case is small: its scene.resolved.xml, bodies.csv, diagnostics.csv and cavity.csv
(about 1.4 MB, 0.4 MB gzipped), and cavity_wall.csv where the study measured its snapshots. This
copies them, gzipped, into ARCHIVE_DIR/cases/CASE/ and puts the case's row of
STUDY_DIR/summary.csv into ARCHIVE_DIR/summary.csv (in the place of a row of that name, e.g. a
pending one; the other rows kept). ARCHIVE_DIR then reads as a study folder: examples/cylinder_entry/compare.py and
scripts/water_entry.py open the .gz files where the plain ones are absent
(validation_common.open_text). A case that is not "ok" in the study's summary is refused, as is
one whose files are missing: nothing is written for it.
"""
import argparse
import csv
import gzip
import os
import shutil
import sys

HISTORIES = ("scene.resolved.xml", "bodies.csv", "diagnostics.csv", "cavity.csv")
MEASURED = ("cavity_wall.csv",)  # kept too where present (scripts/cavity_wall.py: 2D runs with snapshots)


def read_summary(path):
    if not os.path.exists(path):
        return [], []
    with open(path, newline="") as f:
        r = csv.DictReader(f)
        return list(r.fieldnames or []), list(r)


def require_columns(archive, columns):
    """Refuses (SystemExit) an archive whose summary.csv has other columns than COLUMNS."""
    kept_columns, _ = read_summary(os.path.join(archive, "summary.csv"))
    if kept_columns and kept_columns != list(columns):
        raise SystemExit(f"{archive}/summary.csv has other columns than the study's summary: "
                         "the study's summary changed; keep the cases in a new folder")


def has_histories(case_dir):
    """Whether CASE_DIR holds a case's histories, plain (a run folder) or gzipped (kept here): a
    summary row kept without them can be tabled but not analysed."""
    return any(os.path.exists(os.path.join(case_dir, f)) for f in ("bodies.csv", "bodies.csv.gz"))


def write_summary(archive, columns, rows):
    """ARCHIVE/summary.csv with ROWS, replaced whole (a partly written file is never left)."""
    tmp = os.path.join(archive, "summary.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(columns))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, os.path.join(archive, "summary.csv"))


def gzip_copy(src, dst):
    """SRC copied into DST, gzipped."""
    with open(src, "rb") as f, gzip.open(dst, "wb") as g:
        shutil.copyfileobj(f, g)


def keep(study_dir, cases, archive):
    columns, rows = read_summary(os.path.join(study_dir, "summary.csv"))
    if not rows:
        raise SystemExit(f"{study_dir}/summary.csv: missing or empty (is this a study folder?)")
    by_name = {r["case"]: r for r in rows}
    problems = []
    for c in cases:
        if c not in by_name:
            problems.append(f"{c}: not in {study_dir}/summary.csv (cases there: {', '.join(by_name)})")
        elif by_name[c]["status"] != "ok":
            problems.append(f"{c}: status '{by_name[c]['status']}' in {study_dir}/summary.csv, not ok")
        else:
            missing = [h for h in HISTORIES if not os.path.exists(os.path.join(study_dir, "cases", c, h))]
            if missing:
                problems.append(f"{c}: {', '.join(missing)} missing in {study_dir}/cases/{c}")
    if problems:
        raise SystemExit("keep_histories.py: nothing written:\n  " + "\n  ".join(problems))

    for c in cases:
        keep_case(os.path.join(study_dir, "cases", c), by_name[c], columns, archive, order=list(by_name))


def keep_case(case_dir, row, columns, archive, order=()):
    """One finished case: its histories from CASE_DIR, gzipped, into ARCHIVE/cases/NAME, and its
    summary ROW (columns COLUMNS, as study.py writes them) in place in ARCHIVE/summary.csv, its rows
    in the study's ORDER of case names (cases it does not name after them, as they were).
    scripts/study.py --keep calls this as each case finishes."""
    require_columns(archive, columns)
    _, kept = read_summary(os.path.join(archive, "summary.csv"))
    name = row["case"]
    target = os.path.join(archive, "cases", name)
    os.makedirs(target, exist_ok=True)
    for h in HISTORIES + tuple(m for m in MEASURED if os.path.exists(os.path.join(case_dir, m))):
        gzip_copy(os.path.join(case_dir, h), os.path.join(target, h + ".gz"))
    names = [r["case"] for r in kept]
    if name in names:
        kept[names.index(name)] = row
    else:
        kept.append(row)
    rank = {c: i for i, c in enumerate(order)}
    kept.sort(key=lambda r: rank.get(r["case"], len(rank)))  # stable: unnamed cases keep their order
    write_summary(archive, columns, kept)
    print(f"kept {name} in {target}; summary: {os.path.join(archive, 'summary.csv')} ({len(kept)} cases)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir")
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--into", required=True, help="the archive folder (a study folder of kept histories)")
    a = ap.parse_args()
    keep(a.study_dir, a.cases, a.into)


if __name__ == "__main__":
    sys.exit(main())
