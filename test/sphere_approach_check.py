#!/usr/bin/python3
"""examples/sphere_entry/approach.py on made-up falls: with no fluid force the sphere reaches the
surface at free fall's speed (nothing lost); under a constant upward force k m g from the start its
speed at contact is sqrt(V0^2 + 2 (1 - k) g h0), so it has lost 1 - that / free fall's, and the
force over the weight reads k at every height. Exit status 0 when all hold."""
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "sphere_entry"))
import approach  # noqa: E402

g, r, m, h0, v0, dt = 9.81, 0.0127, 0.0085, 0.00635, 1.5606, 1e-5


def fall(k, out_dir):
    """bodies.csv of a sphere falling from its bottom at h0 above z = 0 under (1 - k) g, to 1 mm below."""
    a = (1.0 - k) * g
    t = np.arange(0.0, 0.006, dt)
    vz = -(v0 + a * t)
    z = r + h0 - v0 * t - 0.5 * a * t**2
    keep = z - r > -1e-3
    cols = ["step", "time", "body", "x", "y", "z", "vx", "vy", "vz", "ke_trans", "fz"]
    with open(os.path.join(out_dir, "bodies.csv"), "w") as f:
        f.write(",".join(cols) + "\n")
        for i in np.nonzero(keep)[0]:
            row = [i, t[i], 0, 0.0, 0.0, z[i], 0.0, 0.0, vz[i], 0.5 * m * vz[i] ** 2, k * m * g]
            f.write(",".join(repr(float(x)) for x in row) + "\n")


checks = []
with tempfile.TemporaryDirectory() as d:
    fall(0.0, d)
    res = approach.approach(d, r, 0.0, g)
    checks.append(("no force: nothing lost", abs(res["lost"]) < 1e-6, res["lost"]))
    k = 0.5
    fall(k, d)
    res = approach.approach(d, r, 0.0, g)
    expected = 1.0 - np.sqrt(v0**2 + 2 * (1 - k) * g * h0) / np.sqrt(v0**2 + 2 * g * h0)
    checks.append((f"force {k} m g: {expected * 100:.4f} % lost", abs(res["lost"] - expected) < 1e-6, res["lost"]))
    checks.append(("force over weight reads k", np.allclose(res["load"], k, rtol=1e-12), res["load"][:3]))
failed = 0
for name, ok, value in checks:
    print(("PASS " if ok else "FAIL ") + name + f": {value}")
    failed += not ok
sys.exit(1 if failed else 0)
