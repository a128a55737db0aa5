#!/usr/bin/python3
"""The paper's statements (Nair & Tomar 2016, section 4) against a finished study of
paper.study.xml (scripts/study.py), each AGREE or DISAGREE with the numbers behind it, and the
summary as a Markdown table:
    compare.py STUDY_DIR [--table results.md] [--figures DIR]
A statement whose cases are missing or failed is SKIPPED; so is one that reads the histories
(bodies.csv, diagnostics.csv, cavity.csv) when a case has only its summary row (kept by
scripts/keep_histories.py without the case's files), and the cavity wall's when a case has no
cavity_wall.csv (scripts/cavity_wall.py). The others read only the summary rows. A
statement the measurement cannot decide is UNRESOLVED: cases are ordered by a number only where they
differ by more than the resolution's spread in it (RELATIVE_SPREAD), and the time of the widest cavity is
known only to the band where the open cavity is within 1 % of its largest (WIDEST_BAND). The exit status is 0
(disagreeing with the paper is a finding, not an error) unless no statement could be checked.
--figures draws the study's comparison plots (scripts/study.py) from the cases' histories, per family
(shapes_, spin_, density_) and each case's energies: from a kept folder too, whose cases ran on
different machines.
"""
import argparse
import csv
import functools
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import cavity_wall  # noqa: E402
import keep_histories  # noqa: E402
import study  # noqa: E402
import water_entry  # noqa: E402

SHAPES = ["ar0.5", "ar0.8", "circle", "ar1.2", "ar1.5"]
# The widest cavity's time is the band where the open cavity is within this fraction of its largest,
# between separation and seal: about twice the open area's sample-to-sample noise (0.3-0.7 % rms at
# D/40). Its top is flat: the circle at D/40 is within 1 % of it over 80.7-83.3 ms, within 3 % over
# 76.4-91.1 ms.
WIDEST_BAND = 0.01
# Two cases are ordered by a summary number only where they differ by more than what the resolution
# leaves in it: the circle's spread (max - min) / mean over D/20, D/28 and D/40 on the hexagonal
# lattice (README.md, the convergence table), none of them moving in one direction with dx.
RELATIVE_SPREAD = {"peak_pressure": 0.026, "penetration_20ms": 0.007, "seal_time": 0.017,
                   "cavity_width_20ms": 0.056}  # the open cavity's width, 2 ms mean: 1.500, 1.587, 1.579 D
# The seal point moves along the closing neck above the body: 0.60, 0.82 and 0.07 D above it at the
# three resolutions, so its spread is in D.
SEAL_TO_BODY_SPREAD_D = 0.75
# The inflection after the impact (water_entry.pressure_rebound): the bottom pressure rises again by
# more than this many times its noise. On the decay after the impact (about 1 kPa/ms at 1-3 ms
# against a noise of 20-50 Pa in the 0.2 ms mean at D/40) noise alone rises by under 1 x (the spinning
# cases: 0.0-0.1 x; test/water_entry_phases_check.py, 40 noise samples).
REBOUND_NOISE = 3.0
# How many times the bottom pressure's decay slows at its inflection (water_entry.pressure_kink): the
# circle's 47.9, 40.4 and 22.3-fold at D/20, 28, 40 (the slope before the knee follows the impact's
# peak, whose width is set by the spacing: 88, 74, 30 kPa/ms), so it is known to 0.69 of its mean.
KNEE_FOLD_SPREAD = 0.69
# The fluid's kinetic-energy minimum between separation and seal, as a fraction of its peak before it:
# the circle's is 0.310, 0.281 and 0.257 at D/20, 28, 40 (falling with dx), so it is known to 0.053.
KE_DIP_SPREAD = 0.053
# How far a body that should not turn turns up to its seal by the flow's small asymmetries: the
# circle's largest |angle| was 0.17-0.52 degrees (D/20, 28, 40; both tanks). A body turns when it
# turns by more than 3 x this.
ROTATION_FLOOR_DEG = 0.52
# The cavity wall (scripts/cavity_wall.py, from the snapshots): its undulation [D] and the pieces of
# water it has shed, each a mean over WALL_WINDOW: after the wall has grown (D high by 40-55 ms at D/40),
# before any case seals. Known to the circle's spread (max - min) / mean over D/20, 28 and 40 in the
# 12 D x 10 D tank (cavity_wall.study.xml, results/cavity_wall): undulation 0.080, 0.093, 0.081 D;
# pieces 1.2, 6.5, 12.5, rising with the resolution (a piece is at least 3 particles).
WALL_WINDOW = (0.040, 0.090)
WALL_SPREAD = {"undulation_D": 0.151, "pieces": 1.68}


def rising(values, relative=0.0, absolute=0.0):
    """Whether the values rise along the list, as "in general" reads: True where none falls below the
    one before by more than the spread between them and the last exceeds the first by more than it;
    False where one falls by more; None (the measurement cannot tell) otherwise. The spread between a
    and b: absolute + relative * (|a| + |b|) / 2."""
    def apart(a, b):
        return absolute + relative * 0.5 * (abs(a) + abs(b))
    v = [float(x) for x in values]
    if any(b < a - apart(a, b) for a, b in zip(v[:-1], v[1:])):
        return False
    return True if v[-1] > v[0] + apart(v[0], v[-1]) else None


def wall_means(case_dir):
    """The cavity wall's undulation [D] and the pieces it shed (scripts/cavity_wall.py), their means over
    the snapshots of WALL_WINDOW (every 5 ms, each written at the first step past its time); the
    undulation over those where the wall was D high (NaN where it never was), and how many."""
    inside = [r for r in cavity_wall.history(case_dir) if WALL_WINDOW[0] - 1e-3 <= r["time"] <= WALL_WINDOW[1] + 1e-3]
    waves = [r["undulation_D"] for r in inside if np.isfinite(r["undulation_D"])]
    return (np.mean(waves) if waves else math.nan, np.mean([r["pieces"] for r in inside]) if inside else math.nan,
            len(waves))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir")
    ap.add_argument("--table", help="write the summary and the statements as Markdown")
    ap.add_argument("--figures", help="folder for the comparison plots of the cases with histories")
    a = ap.parse_args()
    rows = {r["case"]: r for r in csv.DictReader(open(os.path.join(a.study_dir, "summary.csv")))}
    runs = {}
    for name, r in rows.items():
        case = os.path.join(a.study_dir, "cases", name)
        # A summary row without its histories (a case whose run folder was not kept,
        # scripts/keep_histories.py) is in the table but in no statement.
        if r["status"] == "ok" and keep_histories.has_histories(case):
            runs[name] = water_entry.analyse(case)
    lines = []

    def statement(text, cases, test, histories=False, measured=None):
        """measured: a file each case's folder must hold (plain or gzipped), besides its histories."""
        ok = {c for c, r in rows.items() if r["status"] == "ok"}
        missing = [c for c in cases if c not in ok]
        unkept = [c for c in cases if c in ok and c not in runs] if histories else []
        unmeasured = [c for c in cases if c in ok and measured and not any(
            os.path.exists(os.path.join(a.study_dir, "cases", c, measured + z)) for z in ("", ".gz"))]
        if missing or unkept or unmeasured:
            why = ([f"cases missing: {', '.join(missing)}"] if missing else []) + (
                [f"histories missing (summary row only): {', '.join(unkept)}"] if unkept else []) + (
                [f"{measured} missing: {', '.join(unmeasured)}"] if unmeasured else [])
            lines.append(("SKIPPED", text, "; ".join(why)))
            return
        agree, numbers = test()  # agree: True, False, or None (the measurement cannot tell)
        lines.append(({True: "AGREE", False: "DISAGREE", None: "UNRESOLVED"}[agree], text, numbers))

    def at(name, key, t, tkey="time"):
        h = runs[name][0]
        return water_entry.at(t, h[tkey], h[key])

    def smooth_p(name, t):
        return at(name, "p_probe_mean", t)

    def ar05_slower():
        ke = {c: at(c, "ke_body", 0.005) / runs[c][1]["ke0"] for c in SHAPES}
        return max(ke, key=ke.get) == "ar0.5", "body KE / entry KE at 5 ms: " + ", ".join(
            f"{c} {v:.3f}" for c, v in ke.items())
    statement("AR 0.5 loses its kinetic energy more slowly at the start of the entry (figure 3)", SHAPES, ar05_slower,
              histories=True)

    def merge():
        # Where the shapes' bottom pressures are closest, (max - min) / mean over 0.5 ... 15 ms.
        times = np.arange(0.0005, 0.015, 0.00025)
        spread = np.array([np.ptp(v) / np.mean(v) for v in ([smooth_p(c, t) for c in SHAPES] for t in times)])
        i = int(np.argmin(spread))
        at7 = [smooth_p(c, 0.007) for c in SHAPES]

        def force_spread(t):  # the fluid's vertical force on the body, averaged as the pressure is
            f = [at(c, "drag_mean", t) for c in SHAPES]
            return np.ptp(f) / np.mean(f)
        return 0.005 <= times[i] <= 0.009, (
            f"closest at {times[i] * 1e3:.2f} ms (spread (max - min) / mean {spread[i]:.2f}); at 7 ms the spread is "
            f"{np.ptp(at7) / np.mean(at7):.2f} ({', '.join(f'{c} {p / 1e3:.2f}' for c, p in zip(SHAPES, at7))} kPa); "
            f"the vertical forces' spread is {force_spread(0.001):.2f} at 1 ms and {force_spread(0.007):.2f} at 7 ms")
    statement("The bottom pressures of all shapes merge near 7 ms (figure 4)", SHAPES, merge, histories=True)

    def wider():
        # The open cavity's widest row at 20 ms (before any seal), averaged over 2 ms as its cells flicker.
        w = {}
        for c in SHAPES:
            h, m = runs[c]
            w[c] = water_entry.at(0.02, h["cavity_time"], water_entry.time_mean(h["cavity_width"], h["cavity_time"],
                                                                                 0.002)) / m["D"]
        return rising(w.values(), RELATIVE_SPREAD["cavity_width_20ms"]), "open cavity's width / D at 20 ms: " + ", ".join(
            f"{c} {v:.2f}" for c, v in w.items()) + f" (spread {RELATIVE_SPREAD['cavity_width_20ms']:.1%})"
    statement("The cavity becomes wider with the aspect ratio (figures 6-9)", SHAPES, wider, histories=True)

    def prolate_turns():
        turn = {}
        for c in SHAPES:  # up to the seal (the run's end where it has not sealed)
            h, m = runs[c]
            before = ~(h["time"] > m["phases"]["seal"])
            turn[c] = float(np.degrees(np.abs(h["angle"][before]).max()))
        largest = max(turn, key=turn.get)
        turns = turn["ar0.5"] > 3 * ROTATION_FLOOR_DEG  # beyond what asymmetry alone turns a body
        agree = (True if largest == "ar0.5" else None) if turns else False
        return agree, "largest rotation (either way) up to the seal: " + ", ".join(
            f"{c} {v:.2f} deg" for c, v in turn.items()) + f" (the circle's by asymmetry alone: up to {ROTATION_FLOOR_DEG} deg)"
    statement("The prolate cylinder (AR 0.5) shows small rotations (figure 6)", SHAPES, prolate_turns, histories=True)

    @functools.lru_cache(maxsize=None)  # each statement asks for a case's rebound more than once
    def rebound(name, window=water_entry.REBOUND_WINDOW):
        h = runs[name][0]
        return water_entry.pressure_rebound(h["time"], h["p_probe"], window)

    def rebound_text(cases, window=water_entry.REBOUND_WINDOW):
        parts = []
        for c in cases:
            rise, t, base, noise = rebound(c, window)
            parts.append(f"{c} {rise:.0f} Pa at {t * 1e3:.2f} ms ({rise / base:.1%} of it, {rise / noise:.1f} x noise)")
        return (f"the bottom pressure's largest rise while it decays, {window[0] * 1e3:g}-{window[1] * 1e3:g} ms: "
                + ", ".join(parts) + f" (a rebound: over {REBOUND_NOISE:g} x noise)")

    def minimum_above_1():
        # The paper's minimum and slight rise of the bottom pressure before the curves merge (7 ms), for
        # aspect ratios above 1 only: a rebound over REBOUND_NOISE x noise within 0.5-7 ms.
        seen = {c: rebound(c, (0.0005, 0.007))[0] > REBOUND_NOISE * rebound(c)[3] for c in SHAPES}
        return all(seen[c] == (c in ("ar1.2", "ar1.5")) for c in SHAPES), rebound_text(SHAPES, (0.0005, 0.007))
    statement("The bottom pressure passes a minimum and rises again for aspect ratios above 1 (figure 4)", SHAPES,
              minimum_above_1, histories=True)

    def sharper_knee_low_ar():
        # How many times the decay's slope falls at the inflection (water_entry.pressure_kink); "more
        # remarkable for low aspect ratios": this falls along the aspect ratio. A slope that rises
        # after the knee has fallen without bound.
        fold, parts = {}, []
        for c in SHAPES:
            knee, before, after = water_entry.pressure_kink(runs[c][0]["time"], runs[c][0]["p_probe"])
            fold[c] = before / after if after < 0 else math.inf
            parts.append(f"{c} {-before / 1e6:.1f} -> {-after / 1e6:.2f} kPa/ms at {knee * 1e3:.2f} ms ({fold[c]:.1f}-fold)")
        return rising([fold[c] for c in reversed(SHAPES)], KNEE_FOLD_SPREAD), (
            "the bottom pressure's decay, its slope before and after the knee of a broken line fitted over "
            f"{water_entry.KINK_WINDOW[0] * 1e3:g}-{water_entry.KINK_WINDOW[1] * 1e3:g} ms: " + ", ".join(parts)
            + f" (spread {KNEE_FOLD_SPREAD:.0%})")
    statement("The inflection after the impact is more remarkable for low aspect ratios (figure 4)", SHAPES,
              sharper_knee_low_ar, histories=True)

    spins = ["spin200", "spin157", "circle"]  # the fastest spin first: the numbers below rise along it

    def spin_lowers():
        peaks = {c: float(rows[c]["peak_pressure"]) for c in spins}
        return rising(peaks.values(), RELATIVE_SPREAD["peak_pressure"]), "peak bottom pressure: " + ", ".join(
            f"{c} {p / 1e3:.1f} kPa" for c, p in reversed(peaks.items())) + f" (spread {RELATIVE_SPREAD['peak_pressure']:.1%})"
    statement("Spin lowers the impact pressure (figure 10)", spins, spin_lowers)

    def spin_no_rebound():
        seen = {c: rebound(c)[0] > REBOUND_NOISE * rebound(c)[3] for c in spins}
        agree = None if not seen["circle"] else not (seen["spin157"] or seen["spin200"])
        return agree, rebound_text(reversed(spins))
    statement("The inflection after the impact disappears with spin (figure 10)", spins, spin_no_rebound,
              histories=True)

    def spin_slower():
        pen = {c: float(rows[c]["penetration_20ms"]) / float(rows[c]["D"]) for c in spins}
        return rising(pen.values(), RELATIVE_SPREAD["penetration_20ms"]), "penetration / D at 20 ms: " + ", ".join(
            f"{c} {v:.3f}" for c, v in reversed(pen.items())) + f" (spread {RELATIVE_SPREAD['penetration_20ms']:.1%})"
    statement("More spin, slower penetration (figure 11)", spins, spin_slower)

    def spin_transfer():
        e = {c: at(c, "transferred", 0.04, "fluid_time") / runs[c][1]["ke0"] for c in ("circle", "spin157", "spin200")}
        return e["spin200"] == min(e.values()), "fluid energy gained / entry KE at 40 ms: " + ", ".join(
            f"{c} {v:.3f}" for c, v in e.items())
    statement("The fastest spin gives the fluid the least energy (figure 12)", ["circle", "spin157", "spin200"],
              spin_transfer, histories=True)

    @functools.lru_cache(maxsize=None)
    def ke_dip(name):
        """The fluid's kinetic energy / entry KE: its peak before its minimum between separation and
        seal (the run's end where it has not sealed), the minimum, and its highest from there to 30 ms
        after the seal (figure 12b)."""
        h, m = runs[name]
        t, k, ph = h["fluid_time"], h["ke_fluid"] / m["ke0"], m["phases"]
        seal = ph["seal"] if np.isfinite(ph["seal"]) else t[-1]
        i = int(np.argmin(np.where((t > ph["separation"]) & (t <= seal), k, np.inf)))
        return k[:i + 1].max(), k[i], k[i:][t[i:] <= seal + 0.03].max()
    spin_order = ["circle", "spin157", "spin200"]

    def dip_text():
        return "fluid KE / entry KE, peak, minimum (their ratio), highest after it: " + ", ".join(
            f"{c} {p:.3f}, {lo:.3f} ({lo / p:.2f}), {hi:.3f}" for c, (p, lo, hi) in ((c, ke_dip(c)) for c in spin_order))

    def spin_deeper_dip():
        depth = [ke_dip(c)[1] / ke_dip(c)[0] for c in spin_order]  # the smaller, the more pronounced
        agree = True if rising(depth[::-1], absolute=KE_DIP_SPREAD) else False if rising(
            depth, absolute=KE_DIP_SPREAD) else None
        return agree, dip_text() + f" (spread of the ratio {KE_DIP_SPREAD})"
    statement("With spin the fluid's kinetic-energy minimum is more pronounced (figure 12b)", spin_order,
              spin_deeper_dip, histories=True)

    def spin_catches_up():
        circle = ke_dip("circle")
        gap = {c: (ke_dip(c)[0] / circle[0], ke_dip(c)[2] / circle[2]) for c in spin_order[1:]}
        agree = all(after > before + KE_DIP_SPREAD for before, after in gap.values())
        return agree, dip_text() + "; against the circle's, " + ", ".join(
            f"{c} {before:.2f} at the peak, {after:.2f} after the minimum" for c, (before, after) in gap.items())
    statement("After that minimum the fluid's kinetic energy with spin approaches the circle's (figure 12b)", spin_order,
              spin_catches_up, histories=True)

    def widest_band(name):
        h, m = runs[name]
        t, a, ph = h["cavity_time"], h["cavity_area"], m["phases"]
        window = water_entry.widest_window(t, ph["separation"], ph["seal"])
        if not window.any():
            return float("nan"), float("nan")
        near = t[window][a[window] >= (1.0 - WIDEST_BAND) * a[window].max()]
        return near.min(), near.max()

    def spin_delay():
        # AGREE where both spins' bands lie wholly after the circle's, DISAGREE where one lies wholly
        # before it; otherwise the bands overlap and the measurement cannot tell.
        band = {c: widest_band(c) for c in ("circle", "spin157", "spin200")}
        circle = band["circle"]
        later = all(band[s][0] > circle[1] for s in ("spin157", "spin200"))
        earlier = any(band[s][1] < circle[0] for s in ("spin157", "spin200"))
        return True if later else False if earlier else None, (
            f"largest open cavity at (within {WIDEST_BAND * 100:g} % of it over): " + ", ".join(
                f"{c} {runs[c][1]['phases']['widest'] * 1e3:.1f} ms ({lo * 1e3:.1f}-{hi * 1e3:.1f})"
                for c, (lo, hi) in band.items()))
    statement("With spin the widest cavity (fluid-KE minimum) comes later (figure 12b)",
              ["circle", "spin157", "spin200"], spin_delay, histories=True)

    def deep():
        r = rows["circle"]
        D = float(r["D"])
        return r["seal_type"] == "deep", (f"seal {r['seal_type']} at {float(r['seal_time']) * 1e3:.1f} ms, "
                                          f"{float(r['seal_depth']) / D:.2f} D deep, "
                                          f"{float(r['seal_to_body']) / D:.2f} D above the body")
    statement("The circle at Fr 4.6 seals deep, close to the cylinder (figure 1e)", ["circle"], deep)

    densities = ["rho500", "circle", "rho2000", "rho4000"]

    def density_later():
        # Both must rise with the density (rising()): DISAGREE where either falls, UNRESOLVED where
        # either cannot be told (or a case has not sealed).
        t = [float(rows[c]["seal_time"]) for c in densities]
        d = [float(rows[c]["seal_to_body"]) / float(rows[c]["D"]) for c in densities]
        numbers = "seal time, seal point above the body / D: " + ", ".join(
            f"{c} {ti * 1e3:.1f} ms {di:.2f}" for c, ti, di in zip(densities, t, d)) + (
            f" (spreads {RELATIVE_SPREAD['seal_time']:.1%} and {SEAL_TO_BODY_SPREAD_D:g} D)")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(d))):
            return None, numbers
        later, farther = rising(t, RELATIVE_SPREAD["seal_time"]), rising(d, absolute=SEAL_TO_BODY_SPREAD_D)
        if later is False or farther is False:
            return False, numbers
        return (True if later and farther else None), numbers
    statement("Denser cylinders pinch off later and farther from the body (figure 15)", densities, density_later)

    def density_wall():
        # Both the undulation and the pieces must rise with the density (rising()), as for the seal; the
        # undulation over the cases whose wall was D high in the window (at least three).
        means = {c: wall_means(os.path.join(a.study_dir, "cases", c)) for c in densities}
        numbers = (f"means over {WALL_WINDOW[0] * 1e3:.0f}-{WALL_WINDOW[1] * 1e3:.0f} ms of the wall's undulation / D "
                   "(over the snapshots where it was D high) and of the pieces it shed: " + ", ".join(
                       (f"{c} {u:.3f} ({k} snapshots)" if k else f"{c} no wall D high") + f" and {n:.1f}"
                       for c, (u, n, k) in means.items())
                   + f" (spreads {WALL_SPREAD['undulation_D']:.0%} and {WALL_SPREAD['pieces']:.0%})")
        u = [means[c][0] for c in densities if np.isfinite(means[c][0])]
        n = [means[c][1] for c in densities]
        if len(u) < 3 or not np.all(np.isfinite(n)):
            return None, numbers
        more, shed = rising(u, WALL_SPREAD["undulation_D"]), rising(n, WALL_SPREAD["pieces"])
        if more is False or shed is False:
            return False, numbers
        return (True if more and shed else None), numbers
    statement("Denser cylinders' cavity walls undulate more and break up into filaments (figures 13-15)", densities,
              density_wall, measured=cavity_wall.HISTORY)

    for verdict, text, numbers in lines:
        print(f"{verdict:10s} {text}: {numbers}")
    if a.figures:
        families = {"shapes": SHAPES, "spin": spin_order, "density": densities}
        print(f"figures: {len(study.comparison_plots(runs, a.figures, families))} in {a.figures}")
    if a.table:
        # (summary column, heading, scale: a factor, "D" or "KE0" for the row's own scales, "" for text; format)
        cols = [("case", "case", "", ""), ("peak_pressure", "peak p [kPa]", 1e-3, ".1f"), ("t_peak", "at [ms]", 1e3, ".2f"),
                ("p_1ms", "p 1 ms [kPa]", 1e-3, ".2f"), ("p_5ms", "p 5 ms [kPa]", 1e-3, ".2f"),
                ("penetration_20ms", "pen. 20 ms [D]", "D", ".3f"), ("penetration_40ms", "pen. 40 ms [D]", "D", ".3f"),
                ("vy_20ms", "vy 20 ms [m/s]", 1, ".3f"), ("seal_time", "seal [ms]", 1e3, ".1f"),
                ("seal_depth", "seal depth [D]", "D", ".2f"), ("seal_type", "type", "", ""),
                ("transferred_at_seal", "to fluid at seal / KE0", "KE0", ".2f"),
                ("t_collapse", "bubble gone [ms]", 1e3, ".1f"), ("collapse_peak", "p then [kPa]", 1e-3, ".1f"),
                ("t_end", "end [ms]", 1e3, ".0f"),
                ("step_time_s", "steps' time [s]", 1, ",.0f")]
        with open(a.table, "w") as f:
            f.write("| " + " | ".join(c[1] for c in cols) + " |\n|" + "---|" * len(cols) + "\n")
            for name, r in rows.items():
                cells = []
                for key, _, scale, fmt in cols:
                    v = r.get(key, "")
                    if scale in ("", None) or v in ("", "nan"):
                        cells.append(v if r["status"] == "ok" or key == "case" else (r["status"] if key == "peak_pressure" else ""))
                        continue
                    x = float(v)
                    if scale == "D":
                        x /= float(r["D"])  # the row's own scales: a row kept without histories too
                    elif scale == "KE0":
                        x /= float(r["ke0"])
                    else:
                        x *= scale
                    cells.append(format(x, fmt).replace(",", " "))
                f.write("| " + " | ".join(cells) + " |\n")
            f.write("\n| verdict | the paper says | measured |\n|---|---|---|\n")
            for verdict, text, numbers in lines:
                f.write(f"| {verdict} | {text} | {numbers} |\n")
        print(f"table: {a.table}")
    return 0 if any(v != "SKIPPED" for v, _, _ in lines) else 1


if __name__ == "__main__":
    sys.exit(main())
