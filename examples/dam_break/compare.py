#!/usr/bin/python3
"""Dam break: compare the simulated surge front Z = x_front/L (L = 0.146 m) against
T = t sqrt(2g/L) with Koshizuka & Oka (1996) and Martin & Moyce (1952, a = 1.125 in column; same
dimensionless form, so compared directly) for T <= 3.

x_front: fluid particles with y < 0.25 L, sorted by x, followed from the back wall up to the first
gap larger than 2.5 dx (dx = Particle Spacing from scene.resolved.xml), plus dx/2. The simulated
Z(T) is interpolated linearly at each reference T <= 3 inside the simulated T range.
Target: mean |Z_sim - Z_ref| / Z_ref <= 5 % (--target) for Koshizuka & Oka; Martin & Moyce is
reported only. Usage: compare.py DIR [--plot out.png] [--target 0.05]
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import validation_common as vc  # noqa: E402

L, G, T_MAX = 0.146, 9.81, 3.0


def front(snap, dx):
    """Surge-front x of the floor-connected water: see the module docstring."""
    pos = snap["position"]
    x = np.sort(pos[(snap["kind"] == 0) & (pos[:, 1] < 0.25 * L), 0])
    if x.size == 0:
        return np.nan
    gaps = np.nonzero(np.diff(x) > 2.5 * dx)[0]
    return (x[gaps[0]] if gaps.size else x[-1]) + dx / 2


def front_curve(run_dir):
    """T = t sqrt(2g/L) and Z = x_front / L at each snapshot of a run, and its spacing dx."""
    dx = vc.read_param(run_dir, "Particle Spacing")
    T, Z = [], []
    for path in vc.snapshot_paths(run_dir):
        snap = vc.load_snapshot(path)
        T.append(snap["time"] * np.sqrt(2 * G / L))
        Z.append(front(snap, dx) / L)
    return np.array(T), np.array(Z), dx


def compare(name, ref, T, Z):
    """Print deviations at the reference points with T <= 3 inside the simulated range;
    return the mean |relative deviation| and the number of points T <= 3 the run did not reach
    (NaN without points)."""
    beyond = ref["T"] > T_MAX
    outside = ~beyond & ((ref["T"] < T.min()) | (ref["T"] > T.max()))
    keep = ~beyond & ~outside
    print(f"\n{name}:")
    for mask, why in ((beyond, f"T > {T_MAX:g}"), (outside, "outside the simulated T range")):
        if mask.any():
            print(f"  skipped ({why}): T = " + ", ".join(f"{t:.3f}" for t in ref["T"][mask]))
    Tr, Zr = ref["T"][keep], ref["Z"][keep]
    Zs = np.interp(Tr, T, Z)
    rel = (Zs - Zr) / Zr
    print("      T    Z_ref    Z_sim   rel.dev")
    for row in zip(Tr, Zr, Zs, rel):
        print("  %5.3f  %7.3f  %7.3f  %+7.2f %%" % (row[0], row[1], row[2], 100 * row[3]))
    mean = float(np.mean(np.abs(rel))) if rel.size else np.nan
    print(f"  mean |relative deviation| = {100 * mean:.2f} % over {rel.size} points")
    return mean, int(outside.sum())


def main():
    args = vc.compare_arguments(__doc__, "dam_break", target=0.05,
                                 target_help="max mean relative deviation from Koshizuka & Oka")

    T, Z, dx = front_curve(args.dir)
    print(f"dx = {dx:g} m, {T.size} snapshots, T in [{T.min():.3f}, {T.max():.3f}]")
    print("simulated Z(T): " + ", ".join(f"{t:.2f}:{z:.3f}" for t, z in zip(T, Z)))

    ref_dir = os.path.join(HERE, "reference")
    ko = vc.read_csv(os.path.join(ref_dir, "koshizuka_oka_1996.csv"))
    mm = vc.read_csv(os.path.join(ref_dir, "martin_moyce_1952_1p125in.csv"))
    ko_mean, ko_missed = compare("Koshizuka & Oka 1996", ko, T, Z)
    mm_mean, _ = compare("Martin & Moyce 1952 (a = 1.125 in, reported only)", mm, T, Z)
    print()
    ok = vc.check("mean |rel. dev.| from Koshizuka & Oka", ko_mean, args.target)  # NaN (no points) fails
    if ko_missed:  # a run that stopped early must not pass on the points it reached
        print(f"FAIL  the run ends at T = {T.max():.3f}: {ko_missed} Koshizuka & Oka point(s) with T <= {T_MAX:g} not reached")
        ok = False
    print(f"INFO  mean |rel. dev.| from Martin & Moyce: {mm_mean:.4g} (not a target)")

    fig, ax = plt.subplots(figsize=(7, 5), dpi=110)
    ax.plot(T, Z, "-", color="C0", label="plunge (SPH)")
    ax.plot(ko["T"], ko["Z"], "s", color="C3", label="Koshizuka & Oka 1996")
    ax.plot(mm["T"], mm["Z"], "o", mfc="none", color="C2", label="Martin & Moyce 1952 (1.125 in)")
    ax.axvline(T_MAX, color="0.7", ls="--", lw=1)
    ax.set_xlabel(r"$T = t\sqrt{2g/L}$")
    ax.set_ylabel(r"$Z = x_{front}/L$")
    ax.set_xlim(0, max(T.max(), T_MAX) * 1.05)
    ax.set_title(f"Dam break surge front: mean dev. from K&O {100 * ko_mean:.1f} %")
    ax.grid(alpha=0.3)
    ax.legend()
    vc.finish(fig, args.plot, ok)


if __name__ == "__main__":
    main()
