"""The tank-size check: the same case in tanks of different sizes, against the largest.

    tank_check.py RUN[:label] ... REFERENCE[:label] [--spread RUN RUN ...]

Each RUN is a finished run folder or a kept case (scripts/keep_histories.py); the last one is the
reference (the largest tank). Prints, as Markdown, the reference's penetration and vertical speed at
fixed times and each other tank's difference from it, how far each body has moved off its vertical
line, then the impact's numbers and the seal.
--spread adds the resolution's spread at the same times: (max - min) / mean |value| over the given
runs (the same case at several resolutions), the yardstick README ("The tank") holds the
differences to.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import water_entry as we  # noqa: E402

TIMES = (0.005, 0.01, 0.02, 0.04, 0.06, 0.08, 0.1, 0.15, 0.2, 0.25)


def row(cells):
    return "| " + " | ".join(cells) + " |"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN_DIR[:label], the largest tank last")
    ap.add_argument("--spread", nargs="+", default=[], help="the same case at several resolutions")
    args = ap.parse_args()
    if len(args.runs) < 2:
        ap.error("give at least two tanks")
    runs = []
    for spec in args.runs:
        d, _, label = spec.partition(":")
        runs.append((label or os.path.basename(os.path.normpath(d)), *we.analyse(d)))
    spread = [we.analyse(d)[0] for d in args.spread]
    ref_label, ref, ref_m = runs[-1]
    end = min(h["time"][-1] for _, h, _ in runs)
    ts = [t for t in TIMES if t <= end + 1e-9]
    D = ref_m["D"]
    print(row(["t [ms]"] + [f"{t * 1e3:g}" for t in ts]))
    print(row(["---"] * (len(ts) + 1)))
    for q, name, scale in (("penetration", "penetration", 1.0 / D), ("vy", "speed", -1.0)):
        r = [we.at(t, ref["time"], ref[q]) for t in ts]
        unit = "D" if q == "penetration" else "m/s"
        print(row([f"{name}, {ref_label} [{unit}]"] + [f"{v * scale:.3f}" for v in r]))
        for label, h, _ in runs[:-1]:
            v = [we.at(t, h["time"], h[q]) for t in ts]
            print(row([f"{label}, difference"] + [f"{(abs(a) - abs(b)) / abs(b) * 100:+.1f} %" for a, b in zip(v, r)]))
        if spread:
            cells = []
            for t in ts:
                v = [abs(we.at(t, h["time"], h[q])) for h in spread]
                cells.append(f"{(max(v) - min(v)) / (sum(v) / len(v)) * 100:.1f} %")
            print(row([f"resolution's spread, {name}"] + cells))
    # Off the axis: a distance whose side is chance (the wake's asymmetry), so each tank's own value.
    for label, h, _ in runs[::-1]:
        print(row([f"off the axis, {label} [D]"] + [f"{we.at(t, h['time'], h['sideways']) / D:.2f}" for t in ts]))
    print()
    print(row(["tank", "peak p [kPa]", "p 1 ms [kPa]", "p 5 ms [kPa]", "seal [ms]", "seal depth [D]",
               "seal above the body [D]", "type", "steps' time [s]"]))
    print(row(["---"] * 9))
    for label, _, m in runs:
        print(row([label, f"{m['peak_pressure'] / 1e3:.1f}", f"{m['p_1ms'] / 1e3:.2f}", f"{m['p_5ms'] / 1e3:.2f}",
                   f"{m['seal_time'] * 1e3:.1f}", f"{m['seal_depth'] / D:.2f}", f"{m['seal_to_body'] / D:.2f}",
                   m["seal_type"], f"{m['step_time_s']:.0f}"]))


if __name__ == "__main__":
    main()
