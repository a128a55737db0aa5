#!/usr/bin/python3
"""The 3D dam break (slab3d.xml: the column as a periodic slab, a 2D flow computed by the 3D code;
box3d.xml: the column in a closed box, 2D away from its side walls) against the 2D scene: is the 3D
code's front as close to the 2D code's as the 2D front is to itself at half the spacing?

Usage: compare_slab3d.py DIR_3D DIR_2D DIR_2D_HALF_DX [--plot out.png] [--label "3D box"]
The fronts Z = x_front / L come from compare.py's front_curve() on each run's snapshots, at the 3D run's
snapshot times T = t sqrt(2g/L) <= 3 (the 2D runs interpolated there). Passes (exit 0) when the mean
|Z_3D - Z_2D| / Z_2D is at most the mean |Z_2D - Z_2D(dx/2)| / Z_2D(dx/2): the two codes then agree
within the discretisation error of the spacing they share.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare as dam  # noqa: E402  (its front_curve; it puts scripts/ on the path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("slab3d")
    ap.add_argument("run2d")
    ap.add_argument("run2d_fine")
    ap.add_argument("--plot")
    ap.add_argument("--label", default="3D slab", help="the 3D run's name in the plot")
    args = ap.parse_args()
    T3, Z3, dx3 = dam.front_curve(args.slab3d)
    T2, Z2, dx2 = dam.front_curve(args.run2d)
    Tf, Zf, dxf = dam.front_curve(args.run2d_fine)
    if abs(dx3 - dx2) > 1e-12 or abs(dxf - dx2 / 2) > 1e-12:
        sys.exit(f"compare_slab3d.py: spacings {dx3}, {dx2}, {dxf}: need the 3D and 2D runs at one dx and the third at dx/2")
    keep = (T3 > 0) & (T3 <= dam.T_MAX) & (T3 <= T2.max()) & (T3 <= Tf.max())
    T = T3[keep]
    z3, z2, zf = Z3[keep], np.interp(T, T2, Z2), np.interp(T, Tf, Zf)
    d32 = float(np.mean(np.abs(z3 - z2) / z2))
    dres = float(np.mean(np.abs(z2 - zf) / zf))
    print("      T   Z_3D   Z_2D  Z_2D(dx/2)")
    for row in zip(T, z3, z2, zf):
        print("  %5.3f  %5.3f  %5.3f  %5.3f" % row)
    print(f"dx = {dx3:g} m, {T.size} times T <= {dam.T_MAX:g}")
    print(f"mean |Z_3D - Z_2D| / Z_2D = {100 * d32:.2f} %; the 2D front's own change to dx/2: {100 * dres:.2f} %")
    ok = T.size > 0 and d32 <= dres
    print(("PASS" if ok else "FAIL") + "  3D front within the 2D discretisation error at this spacing")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 5), dpi=110)
        ax.plot(T3, Z3, "-", label=f"{args.label}, dx = {dx3:g}")
        ax.plot(T2, Z2, "--", label=f"2D, dx = {dx2:g}")
        ax.plot(Tf, Zf, ":", label=f"2D, dx = {dxf:g}")
        ax.set(xlabel=r"$T = t\sqrt{2g/L}$", ylabel=r"$Z = x_{front}/L$", xlim=(0, dam.T_MAX * 1.05),
               title=f"3D vs 2D front: {100 * d32:.1f} % (2D dx -> dx/2: {100 * dres:.1f} %)")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.savefig(args.plot)
        print(args.plot)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
