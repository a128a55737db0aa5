#!/usr/bin/python3
"""scripts/reanalyse_kept.py on a copy of a kept case: ar0.5 of the 12 D x 10 D study
(examples/cylinder_entry/results/D40_wide), whose cavity pinched at 71.9 ms, broke open again and
closed for good at 78.6 ms. With the old seal (71.9 ms) and a wrong penetration planted in its row:
- the measured columns come back as scripts/water_entry.py measures the kept histories, and the
  seal is the first closure after the body's last reconnection to the atmosphere of two or more
  measurements before its bubble collapsed (read here from cavity.csv directly);
- what came from the run (status, run time) is kept, and each changed value is printed;
- naming a case that is not ok is refused, and nothing is written.
Usage: reanalyse_kept_check.py WORK_DIR. Exit status 0 when all hold."""
import csv
import gzip
import os
import shutil
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import keep_histories  # noqa: E402
import water_entry  # noqa: E402

source = os.path.join(ROOT, "examples", "cylinder_entry", "results", "D40_wide")
work = sys.argv[1]
shutil.rmtree(work, ignore_errors=True)
shutil.copytree(os.path.join(source, "cases", "ar0.5"), os.path.join(work, "cases", "ar0.5"))
with open(os.path.join(source, "summary.csv"), newline="") as f:
    r = csv.DictReader(f)
    columns, kept = r.fieldnames, [row for row in r if row["case"] == "ar0.5"]
row = dict(kept[0], seal_time="0.0719291", penetration_20ms="1", run_time_s="12345")
pending = dict({k: "" for k in columns}, case="rho500", status="pending")


def read():
    with open(os.path.join(work, "summary.csv"), newline="") as f:
        return {r["case"]: r for r in csv.DictReader(f)}


def run(*cases):
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "reanalyse_kept.py"), work, *cases],
                          capture_output=True, text=True)


checks = []
keep_histories.write_summary(work, columns, [row, pending])
p = run("rho500")
checks.append(("a pending case is refused, nothing written", p.returncode != 0 and read()["ar0.5"] == row,
               p.stderr.strip().splitlines()[-1:]))
p = run()
after = read()["ar0.5"]
_, m = water_entry.analyse(os.path.join(work, "cases", "ar0.5"))
checks.append(("the seal and penetration as water_entry.py measures them",
               float(after["seal_time"]) == float(f"{m['seal_time']:.6g}")
               and float(after["penetration_20ms"]) == float(f"{m['penetration_20ms']:.6g}"),
               (after["seal_time"], after["penetration_20ms"])))
checks.append(("the run's status and time kept", after["status"] == "ok" and after["run_time_s"] == "12345",
               (after["status"], after["run_time_s"])))
checks.append(("the changed values printed", "seal_time 0.0719291 ->" in p.stdout and "penetration_20ms 1 ->" in p.stdout,
               p.stdout.strip().splitlines()[-1:]))
with gzip.open(os.path.join(work, "cases", "ar0.5", "cavity.csv.gz"), "rt") as f:
    cav = list(csv.DictReader(f))
t = np.array([float(c["time"]) for c in cav])
on = np.array([float(c["connected"]) > 0.5 for c in cav])
before = t < m["phases"]["collapse"]
lasting = on & before & np.r_[on[1:], False]  # connected in this and the next measurement
last_on = np.where(lasting)[0][-1] + 1
expected = t[last_on + np.argmax(~on[last_on:])]
checks.append(("the seal after the pinch that broke open: the first closure after the last reconnection",
               abs(float(after["seal_time"]) - expected) < 1e-6 and expected > 0.075, (after["seal_time"], expected)))
ok = True
for text, good, value in checks:
    print(f"{'ok    ' if good else 'FAILED'} {text}: {value}")
    ok = ok and good
sys.exit(0 if ok else 1)
