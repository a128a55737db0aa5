#!/usr/bin/env python3
"""scripts/study.py's stall watchdog: the two cases of test/data/entry.study.xml run by a plunge
that prints one progress line and then hangs, deaf to SIGTERM (test/data/plunge_hangs.sh). With
--stall-minutes 0.05 (3 s) each case must be stopped (SIGKILL after the 10 s of grace), reported
failed in summary.csv as stalled after its last progress line, and the second must start after the
first is stopped; the driver exits 1. Exits non-zero on a miss."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
out = tempfile.mkdtemp(prefix="study-stall-")
t0 = time.time()
r = subprocess.run([sys.executable, os.path.join(here, "..", "scripts", "study.py"),
                    os.path.join(here, "data", "entry.study.xml"), "--output", out, "--jobs", "1",
                    "--plunge", os.path.join(here, "data", "plunge_hangs.sh"), "--stall-minutes", "0.05"],
                   capture_output=True, text=True, timeout=120)
wall = time.time() - t0
print(r.stdout[-2000:], r.stderr[-2000:])
rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
expected = "stalled: no output for 0.05 min after 't = 0.001 s  0.4 %  step 10  1.0 steps/s  elapsed 00:10  ETA 40:00', stopped by the study driver"
ok = r.returncode == 1 and len(rows) == 2
for row in rows:
    good = row["status"] == "failed" and row["error"] == expected
    print(f"{row['case']}: {row['status']}: {row['error']} -> {'ok' if good else 'WRONG'}")
    ok = ok and good
# Both cases: 3 s of silence and 10 s of grace each, one after the other (not the 600 s of the hang).
ok = ok and 26 <= wall < 60
print(f"driver exit status {r.returncode} (want 1), {wall:.0f} s (want 26-60 s): {'PASS' if ok else 'FAIL'}")
shutil.rmtree(out)
sys.exit(0 if ok else 1)
