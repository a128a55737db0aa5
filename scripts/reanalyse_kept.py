#!/usr/bin/python3
"""Measure the kept cases of an archive (scripts/keep_histories.py) again with the present
scripts/water_entry.py, after its analysis changed:

    reanalyse_kept.py ARCHIVE_DIR [CASE ...]        (all of the archive's ok cases by default)

Each case's measured columns in ARCHIVE_DIR/summary.csv are replaced by those of its kept
histories; what came from the run itself (status, error, run time, fallback steps) is kept. Every
value that changed is printed, old and new. A case that is not ok, or has no histories kept, is
refused: nothing is written then.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import keep_histories  # noqa: E402
import study  # noqa: E402


def reanalyse(archive, cases=None):
    columns, rows = keep_histories.read_summary(os.path.join(archive, "summary.csv"))
    if not rows:
        raise SystemExit(f"{archive}/summary.csv: missing or empty (is this an archive of kept cases?)")
    keep_histories.require_columns(archive, study.SUMMARY_COLUMNS)
    by_name = {r["case"]: r for r in rows}
    cases = cases or [r["case"] for r in rows if r["status"] == "ok"]
    problems = [f"{c}: not in {archive}/summary.csv" for c in cases if c not in by_name]
    problems += [f"{c}: status '{by_name[c]['status']}', not ok" for c in cases
                 if c in by_name and by_name[c]["status"] != "ok"]
    problems += [f"{c}: no bodies.csv(.gz) in {archive}/cases/{c}" for c in cases
                 if c in by_name and not keep_histories.has_histories(os.path.join(archive, "cases", c))]
    if problems:
        raise SystemExit("reanalyse_kept.py: nothing written:\n  " + "\n  ".join(problems))
    changed = 0
    for c in cases:
        fields, _ = study.measured_fields(os.path.join(archive, "cases", c))
        new = study.as_written(fields)
        for k, v in new.items():
            if by_name[c].get(k) != v:
                print(f"{c}: {k} {by_name[c].get(k)} -> {v}")
                changed += 1
        by_name[c].update(new)
    keep_histories.write_summary(archive, columns, rows)
    print(f"{archive}/summary.csv: {len(cases)} cases measured again, {changed} values changed")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("archive")
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    reanalyse(a.archive, a.cases)


if __name__ == "__main__":
    sys.exit(main())
