#!/usr/bin/python3
"""scripts/von_karman.py against what the model must satisfy (Nair & Tomar 2016, Eqs. 17-24), for
the paper's sphere (r = 0.0127 m, neutrally buoyant, V0 = 1.6 m/s):
- the integrated deceleration peaks at the closed form's maximum of decel(y) (two independent
  computations: Heun's method on Eq. 24 against the maximum over y of V0^2 f'(y) / m / (1 + f/m)^3);
- momentum is shared, not lost: V (1 + f(a)/m) = V0 along the whole integration (Eq. 17);
- past the equator (y > r) the added mass is 0.32 of the sphere's (Eq. 20 with a = r): V = V0 / 1.32;
- Heun's error falls with dt (the sqrt(y) start of a(y) lowers its order below 2: at least 1.2).
Exits 1 with the failed check named."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
import von_karman as vk  # noqa: E402

r, rho, V0 = 0.0127, 1000.0, 1.6
m = rho * 4.0 / 3.0 * math.pi * r**3
failures = []
peak, y_peak = vk.peak_deceleration(r, V0, m, rho)
errors = []
for dt in (1e-5, 5e-6):
    t, y, v, decel = vk.integrate(r, V0, m, rho, 0.012, dt)
    momentum = v * (1.0 + vk.added_mass(y, r, rho) / m)
    errors.append(max(abs(momentum - V0)) / V0)
    print(f"dt {dt:g}: peak {decel.max():.4f} m/s^2 (closed form {peak:.4f} at y = {y_peak / r:.4f} r), "
          f"momentum error {errors[-1]:.2e}, V past the equator {v[-1]:.6f} (V0 / 1.32 = {V0 / 1.32:.6f})")
    if abs(decel.max() / peak - 1.0) > 1e-3:
        failures.append(f"integrated peak {decel.max()} differs from the closed form {peak} by more than 0.1 %")
    if errors[-1] > 1e-4:
        failures.append(f"momentum V (1 + f/m) drifts from V0 by {errors[-1]:.2e} (> 1e-4) at dt {dt}")
    if y[-1] <= r or abs(v[-1] * 1.32 / V0 - 1.0) > 1e-4:
        failures.append(f"past the equator V = {v[-1]} instead of V0 / 1.32 = {V0 / 1.32}")
order = math.log(errors[0] / errors[1], 2.0)
print(f"Heun's observed order {order:.2f}")
if order < 1.2:
    failures.append(f"the integration's error falls as dt^{order:.2f} (< 1.2)")
# The model's peak for this sphere: 76.3 m/s^2 (7.8 g) at 0.18 r, as the closed form gives it.
if not (0.15 < y_peak / r < 0.21 and 70.0 < peak < 82.0):
    failures.append(f"peak {peak} m/s^2 at {y_peak / r} r is not the model's (76 m/s^2 near 0.18 r)")
for f in failures:
    print("FAIL:", f)
print("von Karman model checks", "FAILED" if failures else "passed")
sys.exit(1 if failures else 0)
