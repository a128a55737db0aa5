#!/usr/bin/python3
"""scripts/water_entry.py's seal, bubble collapse and entry peak on made-up histories: the seal is
the first closure of the opened cavity that holds for SEAL_HOLD with no reopening longer than one
measurement (spray bridging it, or a pinch that breaks open again, is not); the collapse is the
first measurement after the seal from which the body's bubble stays gone (a bubble that vanishes for
one measurement is not collapsed), none where the walls met on the body or there was no seal; the
entry's peak is the largest probe pressure before the seal, not the collapse's pulse after it; the
post-seal jet emerges where the axis level's JET_WINDOW average rises through the surface, not
where a single measurement pokes above it, and never before the seal; the bottom pressure's rebound
after the impact (the paper's inflection) is found where a made-up decay rises again, at its size,
and a noisy decay without one rises by less than three times its noise; the knee of a made-up
decay whose slope falls 25-fold is found at its time, with both slopes.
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


def connected(*closed):
    """The body's contact with the atmosphere: open from 1 ms, closed over each (from, to) in s."""
    on = time >= 0.001
    for a, b in closed:
        on[(time >= a - dt / 2) & (time < b - dt / 2)] = False
    return {"time": time, "connected": on.astype(float)}


def seal_at(*closed):
    i = water_entry.seal_index(connected(*closed))
    return None if i is None else float(time[i])


def near(t, expected):
    return t is not None and abs(t - expected) < dt / 2


checks = []
hold = water_entry.SEAL_HOLD
checks.append(("closed from 20 ms on: the seal at 20 ms", near(seal_at((0.02, 1.0)), 0.02), seal_at((0.02, 1.0))))
t = seal_at((0.01, 0.01 + 2 * dt), (0.02, 1.0))
checks.append(("spray bridging it for two measurements at 10 ms is not a seal", near(t, 0.02), t))
t = seal_at((0.005, 0.005 + 0.4 * hold), (0.005 + 0.4 * hold + 2 * dt, 1.0))
checks.append(("a pinch that breaks open for two measurements is not; the closure after it is",
               near(t, 0.005 + 0.4 * hold + 2 * dt), t))
t = seal_at((0.005, 0.005 + 0.4 * hold), (0.005 + 0.4 * hold + dt, 1.0))
checks.append(("a reopening seen in one measurement does not undo the seal", near(t, 0.005), t))
t = seal_at((0.05 - 0.5 * hold, 1.0))
checks.append(("closed within SEAL_HOLD of the end: not yet known", t is None, t))
closed_first = connected((0.02, 1.0))
closed_first["connected"][:] = 0.0
i = water_entry.seal_index(closed_first)
checks.append(("never open to the atmosphere: no seal", i is None, i))
ts = 0.01
tc = water_entry.collapse_time(cavity(0.03, flicker=0.02), ts)
checks.append(("a one-measurement gap at 20 ms is not the collapse; gone from 30 ms is", abs(tc - 0.03) < dt / 2, tc))
tc = water_entry.collapse_time(cavity(0.03, at_seal=0.0), ts)
checks.append(("no bubble at the seal: no collapse", np.isnan(tc), tc))
tc = water_entry.collapse_time(cavity(0.03), float("nan"))
checks.append(("no seal: no collapse", np.isnan(tc), tc))
tc = water_entry.collapse_time(cavity(0.0485), ts)
checks.append(("gone within GONE_WINDOW of the end: not yet known", np.isnan(tc), tc))
p = np.where(time < 2 * dt, 4e4, 1e3)
p[np.argmin(abs(time - 0.03))] = 9e4  # the collapse's pulse
peak, tp = water_entry.entry_peak(time, p, ts)
checks.append(("the entry's peak is the impact's, before the seal", peak == 4e4 and tp == 0.0, (peak, tp)))
peak, tp = water_entry.entry_peak(time, p, float("nan"))
checks.append(("with no seal, the largest of all", peak == 9e4, (peak, tp)))
rise = np.where(time < 0.03, -0.01, -0.01 + (time - 0.03) * 1.0)  # through the surface at 40 ms
noise = 0.004 * np.where(np.arange(len(time)) % 2 == 0, 1.0, -1.0)  # 2-7 spacings' jumps, dx = 1 mm
level = rise + noise
level[np.argmin(abs(time - 0.035))] = 0.02  # one measurement above the surface
level[time < ts] = 0.03  # before the seal: not the jet
tj, height = water_entry.post_seal_jet(time, level, ts)
checks.append(("the jet emerges where the averaged level crosses the surface (40 ms), not at 35 ms",
               abs(tj - 0.04) < 2 * dt, tj))
checks.append(("the jet's height is the averaged level's highest: at the end, 0.0099 m less a quarter window's rise",
               abs(height - (0.0099 - 0.25 * water_entry.JET_WINDOW)) < 2e-4, height))
tj, height = water_entry.post_seal_jet(time, np.where(time < ts, 0.03, -0.01 + noise), ts)
checks.append(("a level that stays below the surface after the seal: no jet", np.isnan(tj) and np.isnan(height), tj))
tp = np.arange(0.0, 0.006, 1e-5)  # steps of 10 us, as at D/40
rng = np.random.default_rng(7)
# The circle's at D/40: the impact's peak decays, then about 1 kPa/ms at 1-3 ms, with a noise of about
# 30 Pa in the 0.2 ms mean.
decay = 4e4 * np.exp(-tp / 1.5e-4) + 6e3 * np.exp(-tp / 2.5e-3) + rng.normal(0.0, 130.0, len(tp))
bump = 800.0 * np.exp(-((tp - 1.5e-3) / 1e-4) ** 2)
rise, t_rise, _, noise = water_entry.pressure_rebound(tp, decay + bump)
checks.append(("an 800 Pa rebound at 1.5 ms on a noisy decay: found there, over 3 x noise",
               abs(t_rise - 1.5e-3) < 3e-4 and 3 * noise < rise < 800.0, (rise, t_rise, noise)))
rise, t_rise, _, noise = water_entry.pressure_rebound(tp, decay)
checks.append(("the same decay without it: no rise above 3 x noise", rise < 3 * noise, (rise, noise)))
# The inflection: a decay at 30 kPa/ms that turns at 0.8 ms to 1.2 kPa/ms, with the same noise. The
# fitted knee within two 10-us steps of it, the slopes within 5 % (the 0.2 ms mean rounds the corner
# symmetrically, so neither moves by more).
knee = np.where(tp < 8e-4, 5e3 - 3e7 * (tp - 8e-4), 5e3 - 1.2e6 * (tp - 8e-4)) + rng.normal(0.0, 130.0, len(tp))
t_knee, before, after = water_entry.pressure_kink(tp, knee)
checks.append(("a decay whose slope falls from 30 to 1.2 kPa/ms at 0.8 ms: its knee and slopes",
               abs(t_knee - 8e-4) <= 2e-5 and abs(before / -3e7 - 1) < 0.05 and abs(after / -1.2e6 - 1) < 0.05,
               (t_knee, before, after)))
ok = True
for text, good, value in checks:
    print(f"{'ok    ' if good else 'FAILED'} {text}: {value}")
    ok = ok and good
sys.exit(0 if ok else 1)
