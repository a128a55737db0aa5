#!/usr/bin/python3
"""scripts/park_cases.py across a change of machine: the circle of test/data/entry.study.xml is
interrupted half-way (SIGINT to the study driver), parked, its run folder deleted (as on a new
machine), put back and resumed by running the study's command again. It must end with the same
bodies.csv, cavity.csv and cavity_wall.csv (whose rows of the snapshots before the park were
measured when it was parked), byte for byte, and the same diagnostics (all but the timing
columns) as the same interrupted case resumed from plunge's own checkpoint: parking changes
nothing. Against the case run without a break the body's histories may differ only as a restart
between two preconditioner set-ups makes them (README, "Preconditioner Reuse"): by the solver's
tolerance per step after the restart, relative to each quantity's largest value (positions,
velocities and forces as vectors), also when it is put back once more and resumed on 2 MPI ranks.
The parked checkpoint must be smaller than plunge's; putting a case back over a checkpoint at the
same step, or into a checkout whose C++ sources differ from those that ran it, must be refused.
Usage: park_cases_check.py PLUNGE. Exits non-zero on a miss."""
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
scripts = os.path.join(here, "..", "scripts")
plunge = sys.argv[1]
out = tempfile.mkdtemp(prefix="park-cases-")
ok = True


def check(what, good, detail=""):
    global ok
    print(f"{what}: {detail}{' ' if detail else ''}{'PASS' if good else 'FAIL'}", flush=True)
    ok = ok and good


def study(folder, *more):
    cmd = [sys.executable, os.path.join(scripts, "study.py"), os.path.join(here, "data", "entry.study.xml"),
           "--only", "circle", "--threads", "1", "--output", folder, "--plunge", plunge] + list(more)
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def park(*args):
    p = subprocess.run([sys.executable, os.path.join(scripts, "park_cases.py")] + list(args),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout, end="")
    return p


def rows(path, drop=()):
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k not in drop} for r in csv.DictReader(f)]


ref, run, parked = (os.path.join(out, d) for d in ("ref", "run", "parked"))
text = study(ref).communicate()[0]
steps = len(rows(os.path.join(ref, "cases", "circle", "diagnostics.csv")))
check("the uninterrupted run", "circle: ok" in text, f"{steps} steps,")

p = study(run)
log = os.path.join(run, "cases", "circle.log")
t0, step = time.time(), 0
while time.time() - t0 < 300 and step < steps // 2 and p.poll() is None:
    time.sleep(0.2)
    if os.path.exists(log):
        step = max([step] + [int(s) for s in re.findall(r"step (\d+)", open(log).read())])
p.send_signal(signal.SIGINT)
p.communicate()
case = os.path.join(run, "cases", "circle")
check("interrupted half-way with a checkpoint", p.returncode == 130 and os.path.isfile(os.path.join(case, "checkpoint.h5")),
      f"exit status {p.returncode} (want 130) after step {step},")

# Resumed from plunge's own checkpoint first (its histories kept aside), then the case is as interrupted again.
interrupted, direct = os.path.join(out, "interrupted"), os.path.join(out, "direct")
shutil.copytree(case, interrupted)
shutil.copy2(log, interrupted + ".log")
check("resumed from plunge's checkpoint", "circle: ok" in study(run).communicate()[0])
shutil.copytree(case, direct)
shutil.rmtree(case)
shutil.copytree(interrupted, case)
shutil.copy2(interrupted + ".log", log)

p = park("park", run, "circle", "--into", parked)
manifest = os.path.join(parked, "circle", "parked.json")
stopped = json.load(open(manifest)) if os.path.isfile(manifest) else {}
sizes = [os.path.getsize(os.path.join(d, "checkpoint.h5")) for d in (case, os.path.join(parked, "circle"))
         if os.path.isfile(os.path.join(d, "checkpoint.h5"))]
check("parked", p.returncode == 0 and 0 < stopped.get("step", 0) < steps and len(sizes) == 2 and sizes[1] < sizes[0],
      f"at step {stopped.get('step')}, checkpoint {sizes} bytes,")

p = park("unpark", parked, "circle", "--into", run)
check("putting it back over its own checkpoint is refused", p.returncode != 0 and "not replaced" in p.stdout)

shutil.rmtree(case)  # the new machine: no run folder, no log
os.remove(log)
# ... whose plunge was built from other sources: refused.
kept = open(manifest).read()
json.dump(dict(stopped, sources_patch="0" * 64), open(manifest, "w"))
p = park("unpark", parked, "circle", "--into", run)
check("putting it back with other C++ sources is refused",
      p.returncode != 0 and "C++ sources differ" in p.stdout and not os.path.exists(case))
open(manifest, "w").write(kept)
p = park("unpark", parked, "circle", "--into", run)
check("put back", p.returncode == 0 and os.path.isfile(os.path.join(case, "checkpoint.h5")) and os.path.isfile(log))

text = study(run).communicate()[0]
check("resumed and finished", "circle: running (resumed)" in text and "circle: ok" in text)
for f in ("bodies.csv", "cavity.csv", "cavity_wall.csv"):  # the last: its early rows from snapshots since gone
    a, b = os.path.join(direct, f), os.path.join(case, f)
    check(f"{f} as resumed from plunge's checkpoint", os.path.isfile(b) and open(a).read() == open(b).read())
timing = [k for k in open(os.path.join(case, "diagnostics.csv")).readline().strip().split(",") if k.startswith("t_")]
check("diagnostics as resumed from plunge's checkpoint (but the timings)",
      rows(os.path.join(direct, "diagnostics.csv"), timing) == rows(os.path.join(case, "diagnostics.csv"), timing))

# Against the uninterrupted run: the restart's own difference, bounded by the solver's tolerance.
scene = open(os.path.join(case, "scene.resolved.xml")).read()
tol = float(re.search(r'name="Convergence Tolerance" type="double" value="([^"]+)"', scene).group(1))
bound = (steps - stopped.get("step", steps)) * tol


def as_without_a_break(how):
    a, b = (rows(os.path.join(d, "bodies.csv")) for d in (os.path.join(ref, "cases", "circle"), case))
    for group in (("x", "y"), ("vx", "vy"), ("fx", "fy"), ("wz",), ("tz",), ("p_probe",)):
        size = max(math.hypot(*(float(r[k]) for k in group)) for r in a)
        diff = max(math.hypot(*(float(r[k]) - float(s[k]) for k in group)) for r, s in zip(a, b))
        check(f"{', '.join(group)} as without a break{how}", len(a) == len(b) and diff <= bound * size,
              f"largest difference {diff / size:.2g} of its largest value (bound {bound:.2g}),")


as_without_a_break("")
# Put back once more and resumed on 2 MPI ranks: plunge reads the compressed checkpoint there too.
shutil.rmtree(case)
os.remove(log)
p = park("unpark", parked, "circle", "--into", run)
text = study(run, "--ranks", "2").communicate()[0]
check("resumed on 2 ranks and finished", p.returncode == 0 and "circle: running (resumed)" in text
      and "circle: ok" in text)
as_without_a_break(", on 2 ranks")
print(out) if not ok else shutil.rmtree(out)
sys.exit(0 if ok else 1)
