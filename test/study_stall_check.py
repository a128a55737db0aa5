#!/usr/bin/env python3
"""scripts/study.py's stall watchdog: the two cases of test/data/entry.study.xml run by a plunge
that prints one progress line and then hangs, deaf to SIGTERM (test/data/plunge_hangs.sh). With
--stall-minutes 0.05 (3 s) each case must be stopped (SIGKILL after the 10 s of grace), reported
failed in summary.csv as stalled after its last progress line, and the second must start after the
first is stopped; the driver exits 1. The same with each case under mpirun on 2 ranks. Exits
non-zero on a miss."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
expected = ("stalled: no output for 0.05 min after 't = 0.001 s  0.4 %  step 10  1.0 steps/s  elapsed 00:10  "
            "ETA 40:00', stopped by the study driver")
ok = True
# One process: 3 s of silence and the 10 s of grace before SIGKILL, per case, one case after the
# other. On 2 ranks mpirun takes its ranks down at the SIGTERM: 3 s per case. The driver can only
# return once every process holding the case's output has gone.
for ranks, least in ((1, 26), (2, 6)):
    out = tempfile.mkdtemp(prefix="study-stall-")
    t0 = time.time()
    r = subprocess.run([sys.executable, os.path.join(here, "..", "scripts", "study.py"),
                        os.path.join(here, "data", "entry.study.xml"), "--output", out, "--jobs", "1",
                        "--ranks", str(ranks), "--plunge", os.path.join(here, "data", "plunge_hangs.sh"),
                        "--stall-minutes", "0.05"], capture_output=True, text=True, timeout=120)
    wall = time.time() - t0
    print(r.stdout[-1500:], r.stderr[-1500:])
    rows = list(csv.DictReader(open(os.path.join(out, "summary.csv"))))
    good = r.returncode == 1 and len(rows) == 2 and least <= wall < 60
    for row in rows:
        right = row["status"] == "failed" and row["error"] == expected
        print(f"{ranks} rank(s), {row['case']}: {row['status']}: {row['error']} -> {'ok' if right else 'WRONG'}")
        good = good and right
    print(f"{ranks} rank(s): driver exit status {r.returncode} (want 1), {wall:.0f} s (want {least}-60 s): "
          f"{'PASS' if good else 'FAIL'}")
    ok = ok and good
    shutil.rmtree(out)
# A watchdog that would stop every case at once is refused before anything runs.
r = subprocess.run([sys.executable, os.path.join(here, "..", "scripts", "study.py"),
                    os.path.join(here, "data", "entry.study.xml"), "--stall-minutes", "0"],
                   capture_output=True, text=True, timeout=60)
refused = r.returncode != 0 and "--stall-minutes 0.0: must be positive" in r.stderr
print(f"--stall-minutes 0: exit status {r.returncode}, {r.stderr.strip()!r}: {'PASS' if refused else 'FAIL'}")
sys.exit(0 if ok and refused else 1)
