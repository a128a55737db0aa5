#!/usr/bin/env python3
"""scripts/study.py interrupted (SIGINT, as Ctrl-C) while a case runs: the case must get the SIGINT
itself, also under mpirun, where mpirun would take its ranks down (SIGTERM, then SIGKILL) before
their checkpoint. test/data/plunge_checkpoints.sh stands in for plunge: on SIGINT each of its
processes writes checkpoint.rankR into the case's folder, on SIGTERM it writes nothing. On 1 and
on 2 ranks the driver must exit 130, saying the cases wrote their checkpoints, with one file per
rank in the running case's folder and none in the case not started. Exits non-zero on a miss."""
import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
ok = True
for ranks in (1, 2):
    out = tempfile.mkdtemp(prefix="study-interrupt-")
    log = os.path.join(out, "cases", "circle.log")
    p = subprocess.Popen([sys.executable, os.path.join(here, "..", "scripts", "study.py"),
                          os.path.join(here, "data", "entry.study.xml"), "--output", out, "--jobs", "1",
                          "--ranks", str(ranks), "--plunge", os.path.join(here, "data", "plunge_checkpoints.sh")],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    t0 = time.time()
    # Every rank running: as many progress lines in the case's log as ranks, and some more.
    while time.time() - t0 < 30 and not (os.path.exists(log) and open(log).read().count("t = ") >= 4 * ranks):
        time.sleep(0.2)
    p.send_signal(signal.SIGINT)
    try:
        stdout, _ = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        stdout, _ = p.communicate()
    print(stdout[-1500:])
    files = sorted(os.path.basename(f) for f in glob.glob(os.path.join(out, "cases", "*", "checkpoint.rank*")))
    running = sorted(os.path.basename(f) for f in glob.glob(os.path.join(out, "cases", "circle", "checkpoint.rank*")))
    want = [f"checkpoint.rank{r}" for r in range(ranks)]
    good = p.returncode == 130 and "interrupted: the running cases wrote their checkpoints" in stdout \
        and running == want and files == want
    print(f"{ranks} rank(s): exit status {p.returncode} (want 130), checkpoints {files} (want {want} of circle): "
          f"{'PASS' if good else 'FAIL'}")
    ok = ok and good
    shutil.rmtree(out)
sys.exit(0 if ok else 1)
