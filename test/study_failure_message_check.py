#!/usr/bin/env python3
"""scripts/study.py's failure_message: what the summary says of a failed case, from the last lines of
its output (a run that failed mid-way on one process, the same on MPI ranks with Open MPI's log lines
and mpirun's banner around it, and a scene refused before the first step). Exits non-zero on a miss."""
import importlib.util
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("study", os.path.join(here, "..", "scripts", "study.py"))
study = importlib.util.module_from_spec(spec)
spec.loader.exec_module(study)

cases = [
    (["t = 0.2 s  88 %", "plunge: run failed at step 3549 (t = 0.2235 s -> 0.2236 s): particle 102259 is outside the domain",
      "plunge: last good state written to out/particles_003548.h5"],
     "plunge: run failed at step 3549 (t = 0.2235 s -> 0.2236 s): particle 102259 is outside the domain (exit status 1)"),
    # On 2 ranks (a blow-up of the cylinder_entry study): every rank reports the collective failure;
    # Open MPI's own log line came last before mpirun's banner and had been taken for the reason.
    (["t = 0.066 s  26 %",
      "plunge: rank 0 of 2: step 1240 (t = 0.06622 s): the time step collapsed: the run has gone unstable",
      "plunge: rank 1 of 2: step 1240 (t = 0.06622 s): the time step collapsed: the run has gone unstable",
      "[vm:21240] [[15878,0],0] ORTE_ERROR_LOG: Data unpack would read past end of buffer in file show_help.c at line 501",
      "-" * 74, "MPI_ABORT was invoked on rank 0 in communicator MPI_COMM_WORLD", "-" * 74],
     "plunge: rank 0 of 2: step 1240 (t = 0.06622 s): the time step collapsed: the run has gone unstable (exit status 1)"),
    (["plunge: error: Geometry/Blocks/Water: thinner than the kernel support"],
     "plunge: error: Geometry/Blocks/Water: thinner than the kernel support (exit status 1)"),
]
ok = True
for tail, expected in cases:
    got = study.failure_message(tail, 1)
    print(("PASS  " if got == expected else "FAIL  ") + got)
    ok = ok and got == expected
sys.exit(0 if ok else 1)
