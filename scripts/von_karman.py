#!/usr/bin/python3
"""The paper's von Karman model of a sphere's water entry (Nair & Tomar 2016, Eqs. 17-24), and its
comparison with plunge runs.

A sphere of radius r and mass m meets still water at V0. Momentum is shared with the added mass of
the disc where sphere and surface intersect (Eq. 17-21):
    m V0 = (m + f(a)) V,  f(a) = 0.32 rho (4/3) pi a^3,  a^2 = 2 r y - y^2,
y the immersion depth, so that (Eq. 24)
    d2y/dt2 = -(V0 / m) 1.28 rho pi a (r - y) dy/dt / (1 + 1.28 pi rho a^3 / (3 m))^2.
As the paper does, y(t) is integrated with second-order explicit Runge-Kutta (Heun). The model
holds while the intersection disc grows (y <= r); beyond, a stays r (no more added mass, no
deceleration). Gravity and buoyancy are not in it.

The deceleration depends on y alone: with V = V0 / (1 + f/m) and dV/dt = V dV/dy,
    decel(y) = V0^2 (df/dy) / m / (1 + f/m)^3,  df/dy = 1.28 rho pi a (r - y),
so its peak is a one-dimensional maximum (peak_deceleration), the check on the integration.

Usage (a run of examples/sphere_entry):
  von_karman.py RUN_DIR[:label] [...] [--radius 0.0127] [--surface 0] [--plot FILE]
prints, per run, the simulated entry peak of the deceleration (the fluid's vertical force over the
body's mass, after the impact transient of the first steps: entry_peak) and the model's with the
same V0, m and r, and their ratio; --plot draws both against time
from first contact (the paper's figure 19) with the velocity (figure 18) and bottom pressure
(figure 17).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def disc_radius(y, r):
    """a of Eq. 23, a^2 = 2 r y - y^2, at immersion y (a = r beyond the equator)."""
    yc = np.minimum(y, r)
    return np.sqrt(np.maximum(2.0 * r * yc - yc * yc, 0.0))


def added_mass(y, r, rho):
    """f(a) of Eq. 20 at immersion y."""
    return 0.32 * rho * 4.0 / 3.0 * math.pi * disc_radius(y, r) ** 3


def added_mass_slope(y, r, rho):
    """df/dy = 1.28 rho pi a (r - y) (a da/dy = r - y), 0 beyond the equator."""
    return np.where(y < r, 1.28 * rho * math.pi * disc_radius(y, r) * (r - np.minimum(y, r)), 0.0)


def deceleration(y, r, V0, m, rho):
    """decel(y) = V0^2 (df/dy) / m / (1 + f/m)^3 (> 0 while the sphere slows), from Eq. 24."""
    return V0**2 * added_mass_slope(y, r, rho) / m / (1.0 + added_mass(y, r, rho) / m) ** 3


def peak_deceleration(r, V0, m, rho, samples=200001):
    """(peak deceleration, immersion y at the peak, both from decel(y) on a fine grid of [0, r])."""
    y = np.linspace(0.0, r, samples)
    d = deceleration(y, r, V0, m, rho)
    i = int(np.argmax(d))
    return float(d[i]), float(y[i])


def integrate(r, V0, m, rho, t_end, dt):
    """Eq. 24 by Heun's method from y = 0, dy/dt = V0: arrays t, y, V (= dy/dt), deceleration."""
    def rhs(y, v):  # Eq. 24: d2y/dt2 = -(V0 / m) (df/dy) dy/dt / (1 + f/m)^2
        f_over_m = float(added_mass(y, r, rho)) / m
        return v, -(V0 / m) * float(added_mass_slope(y, r, rho)) * v / (1.0 + f_over_m) ** 2

    n = int(round(t_end / dt))
    t = np.arange(n + 1) * dt
    y = np.zeros(n + 1)
    v = np.zeros(n + 1)
    acc = np.zeros(n + 1)
    v[0] = V0
    for k in range(n):
        dy1, dv1 = rhs(y[k], v[k])
        dy2, dv2 = rhs(y[k] + dt * dy1, v[k] + dt * dv1)
        y[k + 1] = y[k] + 0.5 * dt * (dy1 + dy2)
        v[k + 1] = v[k] + 0.5 * dt * (dv1 + dv2)
        acc[k] = dv1
    acc[n] = rhs(y[n], v[n])[1]
    return t, y, v, -acc


def entry_peak(decel):
    """Index of the deceleration's peak after the impact transient, and the transient's end.

    The first step after contact meets the water with the body's whole bottom layer at once: an
    impulsive pressure whose size is set by dt and dx (the singular start of potential theory),
    not by the entry. The transient ends at the first local minimum after the first local maximum
    of the deceleration (3-sample running mean); the entry peak is the largest value after it.
    Without such a minimum (a curve that rises to one peak and falls) the transient is empty."""
    smooth = np.convolve(decel, np.ones(3) / 3.0, mode="same")
    k = 1
    while k + 1 < len(smooth) and smooth[k + 1] >= smooth[k]:
        k += 1
    first_max = k
    while k + 1 < len(smooth) and smooth[k + 1] <= smooth[k]:
        k += 1
    end = k if k + 1 < len(smooth) and first_max <= len(smooth) // 2 else 0
    return end + int(np.argmax(decel[end:])), end


def body_mass(body):
    """A body's mass from its bodies.csv history: 2 KE / |V|^2 over the steps it moves."""
    speed2 = body["vx"] ** 2 + body["vy"] ** 2 + body["vz"] ** 2
    moving = speed2 > 0
    return float(np.median(2.0 * body["ke_trans"][moving] / speed2[moving]))


def run_entry(run_dir, radius, surface):
    """A plunge run's sphere from first contact: dict of t, decel (fz / m), vz, p_probe, m, V0."""
    import validation_common as vc
    body = vc.read_bodies(run_dir)[0]
    t, z, vz, fz = body["time"], body["z"], body["vz"], body["fz"]
    m = body_mass(body)
    touching = np.nonzero(z - radius <= surface + 1e-12)[0]
    if len(touching) == 0:
        raise SystemExit(f"von_karman.py: {run_dir}: the sphere never reaches the surface z = {surface}")
    k0 = touching[0]
    return dict(t=t[k0:] - t[k0], decel=fz[k0:] / m, vz=vz[k0:], p=body["p_probe"][k0:], m=m,
                V0=float(-vz[k0]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN_DIR or RUN_DIR:label (plunge output folders)")
    ap.add_argument("--radius", type=float, default=0.0127, help="the sphere's radius [m]")
    ap.add_argument("--surface", type=float, default=0.0, help="the undisturbed surface's z [m]")
    ap.add_argument("--rho", type=float, default=1000.0, help="the water's density [kg/m^3]")
    ap.add_argument("--plot", help="figure file: deceleration, velocity and bottom pressure against time")
    ap.add_argument("--tolerance", type=float,
                    help="exit 1 when a run's entry peak differs from the model's by more than this fraction")
    args = ap.parse_args()

    runs, missed = [], []
    for spec in args.runs:
        path, _, label = spec.partition(":")
        runs.append((label or os.path.basename(os.path.normpath(path)), run_entry(path, args.radius, args.surface)))
    for label, r in runs:
        peak, y_peak = peak_deceleration(args.radius, r["V0"], r["m"], args.rho)
        i, end = entry_peak(r["decel"])
        first = int(np.argmax(r["decel"][:max(end, 1)]))
        print(f"{label}: entry peak deceleration {r['decel'][i]:.1f} m/s^2 ({r['decel'][i] / 9.81:.2f} g) at "
              f"{1e3 * r['t'][i]:.2f} ms, von Karman {peak:.1f} m/s^2 ({peak / 9.81:.2f} g) at y = "
              f"{y_peak / args.radius:.3f} r, ratio {r['decel'][i] / peak:.3f}; impact transient to "
              f"{1e3 * r['t'][end]:.2f} ms (its largest {r['decel'][first] / 9.81:.1f} g at {1e3 * r['t'][first]:.2f} ms); "
              f"V0 {r['V0']:.3f} m/s, m {r['m']:.5g} kg")
        if args.tolerance is not None and abs(r["decel"][i] / peak - 1.0) > args.tolerance:
            missed.append(f"{label}: entry peak {r['decel'][i] / peak:.3f} x the model's (tolerance {args.tolerance})")

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax_a, ax_v, ax_p) = plt.subplots(1, 3, figsize=(15, 4.5))
        for label, r in runs:
            ax_a.plot(1e3 * r["t"], r["decel"] / 9.81, label=label)
            ax_v.plot(1e3 * r["t"], -r["vz"], label=label)
            ax_p.plot(1e3 * r["t"], 1e-3 * r["p"], label=label)
        label, r = runs[0]
        t_end = max(r["t"][-1], 1e-3)
        tm, _, vm, am = integrate(args.radius, r["V0"], r["m"], args.rho, t_end, t_end / 20000)
        ax_a.plot(1e3 * tm, am / 9.81, "k--", label="von Karman (Eq. 24)")
        ax_v.plot(1e3 * tm, vm, "k--", label="von Karman")
        ax_a.set(xlabel="t from first contact [ms]", ylabel="deceleration [g]", title="deceleration (figure 19)")
        ax_v.set(xlabel="t from first contact [ms]", ylabel="downward velocity [m/s]", title="velocity (figure 18)")
        ax_p.set(xlabel="t from first contact [ms]", ylabel="bottom pressure [kPa]", title="bottom pressure (figure 17)")
        for ax in (ax_a, ax_v, ax_p):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print(args.plot)
    for m in missed:
        print("MISSED:", m)
    if args.tolerance is not None:
        print("entry peak within", args.tolerance, "of the von Karman model:", "no" if missed else "yes")
    sys.exit(1 if missed else 0)


if __name__ == "__main__":
    main()
