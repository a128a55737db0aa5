"""The sphere's approach to the water: how hard the fluid pushes it before it touches.

In the continuum nothing acts on the falling sphere before its bottom reaches the surface. In SPH
the water's particles feel the body's particles as soon as they are within the kernel's reach, so
the fluid force starts before contact. This prints, for each run (bodies.csv of a plunge run of
scene.xml), the fluid's force over the weight m g at fixed heights of the sphere's bottom above the
undisturbed surface, and the speed the sphere has lost to the fluid by the time it touches (its
speed at contact against free fall's from its start), and plots the force against that height.

    approach.py RUN[:label] ... [--plot approach.png]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import validation_common as vc  # noqa: E402
import von_karman  # noqa: E402

HEIGHTS = (3.0e-3, 1.6e-3, 0.8e-3, 0.0)  # the bottom's height above the surface [m]


def approach(run_dir, radius, surface, g):
    """Bottom height, force / weight and speed of a run's sphere, and its speed lost by contact."""
    body = vc.read_bodies(run_dir)[0]
    z, vz, fz = body["z"], body["vz"], body["fz"]
    m = von_karman.body_mass(body)
    height = z - radius - surface
    if height[-1] > 0.0:
        raise SystemExit(f"approach.py: {run_dir}: the sphere does not reach the surface z = {surface}")
    k = int(np.nonzero(height <= 0.0)[0][0])
    # Speed at height 0, interpolated between the last step above and the first at or below it.
    w = height[k - 1] / (height[k - 1] - height[k]) if k > 0 else 1.0
    v_contact = -((1 - w) * vz[k - 1] + w * vz[k]) if k > 0 else -vz[0]
    v_free = np.sqrt(vz[0] ** 2 + 2.0 * g * height[0])
    return dict(height=height, load=fz / (m * g), lost=1.0 - v_contact / v_free, v_contact=v_contact)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN_DIR or RUN_DIR:label")
    ap.add_argument("--radius", type=float, default=0.0127, help="the sphere's radius [m]")
    ap.add_argument("--surface", type=float, default=0.0, help="the undisturbed surface's height [m]")
    ap.add_argument("--gravity", type=float, default=9.81, help="g [m/s^2]")
    ap.add_argument("--plot", help="PNG of the force against the bottom's height")
    args = ap.parse_args()
    results = []
    print("| run | " + " | ".join(f"F / mg at {h * 1e3:g} mm" for h in HEIGHTS) +
          " | speed at contact [m/s] | lost to the fluid by then |")
    print("|---" * (len(HEIGHTS) + 3) + "|")
    for spec in args.runs:
        run_dir, _, label = spec.partition(":")
        label = label or os.path.basename(os.path.normpath(run_dir))
        a = approach(run_dir, args.radius, args.surface, args.gravity)
        results.append((label, a))
        # height falls with time: interpolate on the reversed arrays
        loads = np.interp(HEIGHTS, a["height"][::-1], a["load"][::-1])
        print(f"| {label} | " + " | ".join(f"{x:.2f}" for x in loads) +
              f" | {a['v_contact']:.4f} | {a['lost'] * 100:.2f} % |")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        for label, a in results:
            ax.plot(a["height"] * 1e3, a["load"], label=label)
        ax.set_xlim(4.0, -0.8)
        ax.axvline(0.0, color="k", lw=0.8, ls=":")
        ax.set_xlabel("height of the sphere's bottom above the surface [mm] (contact at 0)")
        ax.set_ylabel("fluid force / weight")
        ax.set_title("the fluid's push before contact")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
