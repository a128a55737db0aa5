#!/usr/bin/python3
"""scripts/water_entry.py's bubble collapse and entry peak on made-up histories: the collapse is the
first measurement after the seal from which the body's bubble stays gone (a bubble that vanishes for
one measurement is not collapsed), none where the walls met on the body or there was no seal; the
entry's peak is the largest probe pressure before the seal, not the collapse's pulse after it.
Exit status 0 when all hold."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import water_entry  # noqa: E402

dt = 1e-4
time = np.arange(0.0, 0.05, dt)


def cavity(gone_from, flicker=None, at_seal=1e-5):
    bubble = np.where(time < gone_from, at_seal, 0.0)
    if flicker is not None:
        bubble[np.argmin(abs(time - flicker))] = 0.0
    return {"time": time, "attached_volume": bubble}


checks = []
ts = 0.01
tc = water_entry.collapse_time(cavity(0.03, flicker=0.02), ts)
checks.append(("a one-measurement gap at 20 ms is not the collapse; gone from 30 ms is", abs(tc - 0.03) < dt / 2, tc))
tc = water_entry.collapse_time(cavity(0.03, at_seal=0.0), ts)
checks.append(("no bubble at the seal: no collapse", np.isnan(tc), tc))
tc = water_entry.collapse_time(cavity(0.03), float("nan"))
checks.append(("no seal: no collapse", np.isnan(tc), tc))
tc = water_entry.collapse_time(cavity(0.0485), ts)
checks.append(("gone within SEAL_WINDOW of the end: not yet known", np.isnan(tc), tc))
p = np.where(time < 2 * dt, 4e4, 1e3)
p[np.argmin(abs(time - 0.03))] = 9e4  # the collapse's pulse
peak, tp = water_entry.entry_peak(time, p, ts)
checks.append(("the entry's peak is the impact's, before the seal", peak == 4e4 and tp == 0.0, (peak, tp)))
peak, tp = water_entry.entry_peak(time, p, float("nan"))
checks.append(("with no seal, the largest of all", peak == 9e4, (peak, tp)))
ok = True
for text, good, value in checks:
    print(f"{'ok    ' if good else 'FAILED'} {text}: {value}")
    ok = ok and good
sys.exit(0 if ok else 1)
