#!/usr/bin/python3
"""Water-entry analysis of one plunge run (bodies.csv, diagnostics.csv, cavity.csv and the resolved
scene): histories, the cavity's seal and its type, the energy transferred to the fluid and the
phases of the entry (Nair & Tomar 2016, section 4.1, figure 2). Used by scripts/study.py; on its
own:
    water_entry.py OUTPUT_DIR [--plot energy.png] [--strip strip.png]   prints the measurements

Conventions: the undisturbed surface is Output/Cavity/Surface Level; t = 0 is first contact (the
body starts touching the surface); penetration = how far the body has moved down since then.

Seal (cavity.csv, core/Cavity.hpp): the first measurement at which the body, after its cavity
opened, no longer touches the atmosphere and stays off it for the next SEAL_HOLD seconds, except
for reopenings seen in a single measurement: the cavity walls have met and held. Spray crossing the
cavity bridges it for a measurement or two and opens again, and a neck that pinched can break open
again (ar0.5 in the 12 D x 10 D tank: closed for 3.7 ms from 71.9 ms, then open but for one
measurement until it closed for good at 78.6 ms); neither is a seal. SEAL_HOLD is longer than any
pinch that broke open in the study, and far shorter than a body takes to come back up to the
surface after its seal (rho500, the slowest, floats up for over 100 ms). Its point is the highest
cell of the air bubble the body carries down, or the body's top where no bubble is left (the walls
met on the body); its depth is measured below the undisturbed surface (negative: above it).

Seal type (the vocabulary of the paper's introduction; Aristoff & Bush 2009, J. Fluid Mech. 619;
Truscott et al. 2014, Annu. Rev. Fluid Mech. 46), from where the cavity closed, with h_s the seal
depth and h_b the depth of the body's top at the seal:
  surface seal       the splash closes over the cavity at or above the surface (h_s <= 0);
  shallow seal       the cavity pinches near the surface, h_s < h_b / 3;
  quasi-static seal  the body has all but stopped when its cavity closes (V < 0.25 sqrt(g D) at
                     the seal): the cavity grew and collapsed in near equilibrium;
  deep seal          otherwise: the walls meet at depth, between a third of the body's depth and
                     the body (about half its depth for spheres; the paper's 2D circle seals close
                     to the body). The distance from the seal to the body's top is reported too.
No seal before the end: "open".

Phases (times, s; NaN where not found), in the order of the paper's figure 2:
  impact      first contact (t = 0);
  jets        the splash (highest fluid above the surface) first reaches half the body's
              equal-area diameter: the jets have left the neck of the impact (the paper's point b);
  separation  the first time the open cavity below the surface exceeds SEPARATION_FRACTION of the
              body's area (volume in 3D): the water has left the body's upper surface (points c-d);
  widest      the largest open cavity (area below the surface) between separation and seal (the
              paper's fluid-KE minimum, d-e);
  seal        above (e);
  collapse    (not the paper's) the first time after the seal that the bubble the body carries down is
              gone, and stays gone in GONE_PERSISTENCE of the measurements of the next GONE_WINDOW.
              With no air in the model its walls meet at once: the water loses the kinetic energy of
              their approach in a few steps, and the pressure pulse reaches the body (collapse_peak:
              the largest probe pressure within COLLAPSE_WINDOW of it);
  post-seal jet  the central jet emerges (the paper's figure 1f): after the seal, the first time the
              axis level (cavity.csv axis_level: the top of the water on the body's axis, above the
              sealed bubble) averaged over JET_WINDOW rises above the undisturbed surface. The level
              is a column a few particles wide: from one measurement to the next it jumps by 2-8
              spacings, so its single highest value (the phase until 2026-12-21) is noise, and it
              came in the run's last 25 ms in every case. post_seal_jet_height is the highest
              averaged level after the seal: the jet still rises at 0.25 s in most cases, so it is
              the run's, a lower bound. Runs without axis_level: the time of the highest fluid
              within a body radius of the axis after the seal.
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation_common as vc  # noqa: E402

SEAL_HOLD = 0.010  # s: how long the walls must stay met for a seal (above)
GONE_WINDOW, GONE_PERSISTENCE = 0.003, 0.8  # the bubble's collapse (above)
COLLAPSE_WINDOW = 0.001  # s: the collapse's pressure pulse is looked for this far either side of it
SEPARATION_FRACTION = 0.05
JET_WINDOW = 0.005  # s: the axis level averaged over this for the post-seal jet (above)
FIXED_TIMES = (0.005, 0.01, 0.02, 0.04)  # s: penetration and velocity reported at these


def scene_values(out_dir):
    """Fluid density, gravity, the first body's block (name -> text) and the cavity settings from
    OUT_DIR/scene.resolved.xml."""
    with vc.open_text(os.path.join(out_dir, "scene.resolved.xml")) as f:
        root = ET.parse(f).getroot()

    def sub(node, name):
        for c in node:
            if c.tag == "ParameterList" and c.get("name") == name:
                return c
        raise SystemExit(f"{out_dir}/scene.resolved.xml: no sublist '{name}'")

    def params(node):
        return {c.get("name"): c.get("value") for c in node if c.tag == "Parameter"}

    def numbers(text):
        return [float(v) for v in text.strip("{} ").split(",") if v.strip()]

    dim = int(params(sub(root, "Domain"))["Dimension"])
    fluid = params(sub(root, "Fluid"))
    blocks = sub(sub(root, "Geometry"), "Blocks")
    body = next(params(b) for b in blocks if b.tag == "ParameterList" and params(b).get("Kind") == "Body")
    cavity = params(sub(sub(root, "Output"), "Cavity"))
    semi = numbers(body["Semi-Axes"])
    return {
        "rho": float(fluid["Density"]),
        "g": math.sqrt(sum(v * v for v in numbers(fluid["Gravity"]))),
        "body_density": float(body["Density"]),
        "dim": dim,
        "semi_axes": semi,
        # the body's area (2D) or volume (3D), and the equal-area circle's (equal-volume sphere's) diameter
        "measure": (math.pi if dim == 2 else 4.0 * math.pi / 3.0) * math.prod(semi)
                   if body.get("Shape", "Box") == "Ellipsoid" else float("nan"),
        "D": 2.0 * math.prod(semi) ** (1.0 / dim),
        "surface": float(cavity.get("Surface Level", 0.0)),
        "dx": float(params(sub(root, "Geometry"))["Particle Spacing"]),
    }


MEAN_WINDOW = 2e-4  # [s] the step-to-step noise of the probe pressure and the force averaged out


def time_mean(values, times, window):
    """Mean of each sample's neighbours within window / 2 before and after it in time (the steps
    are not evenly spaced: a number of samples would span a different time early and late)."""
    values, times = np.asarray(values, float), np.asarray(times, float)
    if len(values) < 2:
        return values
    total = np.concatenate([[0.0], np.cumsum(values)])
    lo = np.searchsorted(times, times - 0.5 * window, side="left")
    hi = np.searchsorted(times, times + 0.5 * window, side="right")
    return (total[hi] - total[lo]) / (hi - lo)


def at(t, times, values):
    """values at time t (linear interpolation), NaN outside the run."""
    if len(times) == 0 or t < times[0] or t > times[-1]:
        return float("nan")
    return float(np.interp(t, times, values))


def widest_window(times, separation, seal):
    """Where the widest cavity is sought: from separation to the seal (to the end if it never seals).
    Empty where the cavity never separated (separation NaN)."""
    return (times >= separation) & (times <= (seal if np.isfinite(seal) else times[-1]))


def seal_type(depth, body_top_depth, speed, g, D):
    if not np.isfinite(depth):
        return "open"
    if depth <= 0.0:
        return "surface"
    if depth < body_top_depth / 3.0:
        return "shallow"
    if speed < 0.25 * math.sqrt(g * D):
        return "quasi-static"
    return "deep"


def entry_peak(t, p, ts):
    """The largest probe pressure P before the seal at TS (all of it when TS is NaN) and its time."""
    i = int(np.argmax(np.where(~(t >= ts), p, -np.inf)))
    return float(p[i]), float(t[i])


REBOUND_WINDOW = (0.0005, 0.003)  # s after contact: where the bottom pressure's rebound is looked for
NOISE_WINDOW = (0.003, 0.010)  # s: where the noise of its MEAN_WINDOW mean is measured


def pressure_rebound(t, p, window=REBOUND_WINDOW):
    """The bottom pressure rising again while it decays after the impact: the paper's inflection
    (figure 10: it "disappears with imparted spin") where it overshoots into a rise, and its minimum
    and slight rise before the curves merge (figure 4). The largest rise of its MEAN_WINDOW mean above
    the lowest value before it within window; a flattening without a rise is not counted.
    Returns (rise, its time, the value it rose from, noise): noise is the rms of the MEAN_WINDOW mean
    about the 1 ms mean within NOISE_WINDOW, the yardstick a rise is read against."""
    mean = time_mean(p, t, MEAN_WINDOW)
    w = (t >= window[0]) & (t <= window[1])
    lowest = np.minimum.accumulate(mean[w])
    i = int(np.argmax(mean[w] - lowest))
    n = (t >= NOISE_WINDOW[0]) & (t <= NOISE_WINDOW[1])
    noise = float(np.sqrt(np.mean((mean[n] - time_mean(p, t, 1e-3)[n]) ** 2)))
    return float(mean[w][i] - lowest[i]), float(t[w][i]), float(lowest[i]), noise


KINK_WINDOW = (0.0003, 0.003)  # s after contact: past the impact's peak, to well after the inflection


def pressure_kink(t, p, window=KINK_WINDOW, step=1e-5):
    """The paper's inflection in the bottom pressure's decay after the impact (figure 4: it "marks a
    sudden decrease in the slope of the curve"): the knee of a broken line, continuous there, fitted
    by least squares to the pressure's MEAN_WINDOW mean within window, the knee tried every step
    (kept 0.2 ms inside the window). Returns (the knee's time, the slope before it, the slope after
    it) [s, Pa/s]."""
    mean = time_mean(p, t, MEAN_WINDOW)
    w = (t >= window[0]) & (t <= window[1])
    tw, pw = t[w], mean[w]
    best = None
    for knee in np.arange(window[0] + 2e-4, window[1] - 2e-4, step):
        a = np.c_[np.ones_like(tw), tw, np.maximum(tw - knee, 0.0)]
        c = np.linalg.lstsq(a, pw, rcond=None)[0]
        r = float(np.sum((a @ c - pw) ** 2))
        if best is None or r < best[0]:
            best = (r, float(knee), float(c[1]), float(c[1] + c[2]))
    return best[1:]


def seal_index(cav):
    """The cavity measurement (index into cav's columns) of the seal, as the module's docstring
    defines it; None where the body's cavity has not sealed for good before the end."""
    time = cav["time"]
    off = cav["connected"] < 0.5
    opened = np.maximum.accumulate(~off)  # the body has touched the atmosphere below the surface
    # A reopening seen in a single measurement: on with both neighbours off.
    single = ~off & np.r_[False, off[:-1]] & np.r_[off[1:], False]
    for i in np.where(off & opened & (time > 0))[0]:
        if time[i] + SEAL_HOLD > time[-1]:
            return None
        hold = (time >= time[i]) & (time <= time[i] + SEAL_HOLD)
        if np.all(off[hold] | single[hold]):
            return int(i)
    return None


def post_seal_jet(times, level, ts):
    """(time, height) of the post-seal jet (above): the first time after the seal ts that the axis
    level above the surface, averaged over JET_WINDOW, is above it, and the highest such average
    after the seal; NaNs where it never rises above the surface."""
    seen = (times > ts) & np.isfinite(level)
    mean = time_mean(level[seen], times[seen], JET_WINDOW)
    if not (mean > 0).any():
        return float("nan"), float("nan")
    return float(times[seen][np.argmax(mean > 0)]), float(mean.max())


def collapse_time(cav, ts):
    """The first cavity measurement after the seal at TS from which the body's bubble (cavity.csv
    attached_volume) stays gone in GONE_PERSISTENCE of the next GONE_WINDOW; NaN if it lasts, or if
    there was none (the walls met on the body)."""
    if not np.isfinite(ts):
        return float("nan")
    time, bubble = cav["time"], cav["attached_volume"]
    after = np.where(time >= ts)[0]
    if not len(after) or bubble[after[0]] <= 0:
        return float("nan")
    gone = bubble <= 0
    for i in after[gone[after]]:
        window = (time >= time[i]) & (time <= time[i] + GONE_WINDOW)
        if time[i] + GONE_WINDOW <= time[-1] and gone[window].mean() >= GONE_PERSISTENCE:
            return float(time[i])
    return float("nan")


def analyse(out_dir):
    """The histories and measurements of one run, as a dict."""
    s = scene_values(out_dir)
    body = vc.read_bodies(out_dir)[0]
    diag = vc.read_csv(os.path.join(out_dir, "diagnostics.csv"))
    cav = vc.read_csv(os.path.join(out_dir, "cavity.csv"))
    t = body["time"]
    mass = s["body_density"] * s["measure"]
    up = "xyz"[s["dim"] - 1]  # the vertical axis: y in 2D, z in 3D
    y0 = body[up][0]
    # Fluid energies from diagnostics.csv (step 1 on), with the step-0 state taken as its first row's
    # potential energy and no kinetic energy (the water starts at rest).
    td = np.concatenate([[0.0], diag["time"]])
    fluid_ke = np.concatenate([[0.0], diag["fluid_ke"]])
    fluid_pe = np.concatenate([[diag["fluid_pe"][0]], diag["fluid_pe"]])
    transferred = fluid_ke + fluid_pe - fluid_pe[0]
    h = {
        "time": t,
        "penetration": y0 - body[up],
        "vy": body["v" + up],  # vertical velocity
        # how far the body has moved off its vertical line (the wake's drift after the seal)
        "sideways": np.sqrt(sum((body[a] - body[a][0]) ** 2 for a in "xyz"[:s["dim"]] if a != up)),
        "omega": body["wz"] if s["dim"] == 2 else np.sqrt(body["wx"] ** 2 + body["wy"] ** 2 + body["wz"] ** 2),
        "angle": body["angle"],  # the body's rotation since the start [rad] (bodies.csv angle)
        "p_probe": body["p_probe"],
        "p_probe_mean": time_mean(body["p_probe"], t, MEAN_WINDOW),  # for plots and fixed-time values
        "drag": body["f" + up],  # the fluid's vertical force on the body [N/m in 2D, N in 3D]
        "drag_mean": time_mean(body["f" + up], t, MEAN_WINDOW),
        "deceleration": (body["f" + up] / mass) / s["g"],  # upward acceleration by the fluid, in g
        "ke_body": body["ke_trans"] + body["ke_rot"],
        "ke_trans": body["ke_trans"],
        "ke_rot": body["ke_rot"],
        "pe_body_lost": body["pe"][0] - body["pe"],  # the body's potential energy given up since contact
        "fluid_time": td,
        "ke_fluid": fluid_ke,
        "pe_fluid_gained": fluid_pe - fluid_pe[0],
        "transferred": transferred,
        "cavity_time": cav["time"],
        "cavity_area": cav["open_volume"],
        "cavity_width": cav["width"],
        "splash": cav["splash"],
        "jet": cav["jet"],
        "axis_level": cav.get("axis_level", np.full(len(cav["time"]), np.nan)),
    }
    m = {"D": s["D"], "dx": s["dx"], "measure": s["measure"], "mass": mass, "ke0": float(h["ke_body"][0])}
    for tf in (0.001, 0.005):
        m[f"p_{tf * 1e3:g}ms"] = at(tf, t, h["p_probe_mean"])
    for tf in FIXED_TIMES:
        m[f"penetration_{tf * 1e3:g}ms"] = at(tf, t, h["penetration"])
        m[f"vy_{tf * 1e3:g}ms"] = at(tf, t, h["vy"])
    m["t_end"] = float(t[-1])
    # The steps' own times (diagnostics.csv's t_* columns, rank 0's on several ranks), summed over
    # every step: the run's cost across resumes from checkpoints, which one process's wall time is not.
    m["step_time_s"] = float(sum(np.sum(v) for k, v in diag.items() if k.startswith("t_")))

    # Seal: the body detached from the atmosphere with an air bubble on it.
    area = s["measure"]
    i = seal_index(cav)
    if i is not None:
        ts = float(cav["time"][i])
        m["seal_time"] = ts
        top = s["surface"] - (at(ts, t, body[up]) + s["semi_axes"][-1])
        if cav["attached_volume"][i] > 0:
            m["seal_x"] = float(cav["seal_x"][i])
            m["seal_depth"] = s["surface"] - float(cav["seal_" + up][i])
        else:
            m["seal_x"], m["seal_depth"] = at(ts, t, body["x"]), top
        m["body_top_depth_at_seal"] = top
        speed = abs(at(ts, t, body["v" + up]))
        m["seal_type"] = seal_type(m["seal_depth"], top, speed, s["g"], s["D"])
        m["seal_to_body"] = top - m["seal_depth"]
        m["vy_at_seal"] = -speed
        m["transferred_at_seal"] = at(ts, td, transferred)
        m["body_ke_at_seal"] = at(ts, t, h["ke_body"])
    else:
        ts = float("nan")
        m.update(seal_time=ts, seal_x=ts, seal_depth=ts, body_top_depth_at_seal=ts, seal_type="open",
                 seal_to_body=ts, vy_at_seal=ts, transferred_at_seal=ts, body_ke_at_seal=ts)
    # The entry's peak probe pressure: before the seal (after it the bubble's collapse can give a
    # larger pulse, reported apart). It comes at the first step (the impact singularity of potential
    # theory: its value there depends on dt and dx), so it is also reported at fixed times, averaged
    # over 0.2 ms.
    m["peak_pressure"], m["t_peak"] = entry_peak(t, h["p_probe"], ts)
    tc = collapse_time(cav, ts)
    m["collapse_peak"] = float("nan")
    if np.isfinite(tc):
        near = np.abs(t - tc) <= COLLAPSE_WINDOW
        m["collapse_peak"] = float(np.max(h["p_probe"][near])) if near.any() else float("nan")

    # Phases.
    phases = {"impact": 0.0}
    jets = cav["splash"] > 0.5 * s["D"]
    phases["jets"] = float(cav["time"][np.argmax(jets)]) if jets.any() else float("nan")
    opened = (cav["open_volume"] > SEPARATION_FRACTION * area) & (cav["time"] > 0)
    phases["separation"] = float(cav["time"][np.argmax(opened)]) if opened.any() else float("nan")
    if np.isfinite(phases["separation"]):
        window = widest_window(cav["time"], phases["separation"], ts)
        phases["widest"] = float(cav["time"][window][np.argmax(cav["open_volume"][window])])
    else:
        phases["widest"] = float("nan")
    phases["seal"] = ts
    phases["collapse"] = tc
    phases["post-seal jet"] = float("nan")
    if np.isfinite(ts) and (cav["time"] > ts).any():
        after = cav["time"] > ts
        level = cav.get("axis_level")
        if level is not None:
            phases["post-seal jet"], m["post_seal_jet_height"] = post_seal_jet(cav["time"], level, ts)
        else:
            phases["post-seal jet"] = float(cav["time"][after][np.argmax(cav["jet"][after])])
    m["phases"] = phases
    return h, m


PHASE_COLOURS = {"impact": "k", "jets": "tab:orange", "separation": "tab:green", "widest": "tab:purple",
                 "seal": "tab:red", "collapse": "tab:cyan", "post-seal jet": "tab:brown"}


def plot_energy(h, m, ax, title=""):
    """The body's kinetic energy (translation, rotation) and the potential energy it gave up, the
    fluid's kinetic energy and the potential energy it gained, the energy transferred to the fluid,
    and what the body gave up that the fluid does not hold (viscosity, the bubble's collapse), with
    the phases marked."""
    ms = 1e3
    tb, tf = h["time"] * ms, h["fluid_time"] * ms
    given = h["ke_body"][0] - h["ke_body"] + h["pe_body_lost"]  # what the body has given up
    ax.plot(tb, h["ke_body"], color="tab:blue", label="body KE (translation + rotation)")
    ax.plot(tb, h["ke_trans"], "--", color="tab:blue", label="body KE, translation")
    ax.plot(tb, h["ke_rot"], "-.", color="tab:cyan", label="body KE, rotation")
    ax.plot(tb, h["pe_body_lost"], "--", color="tab:gray", label="body PE given up")
    ax.plot(tf, h["ke_fluid"], color="tab:green", label="fluid KE")
    ax.plot(tf, h["pe_fluid_gained"], "--", color="tab:olive", label="fluid PE gained")
    ax.plot(tf, h["transferred"], ":", color="tab:red", lw=1.8, label="fluid KE + PE gained (transferred)")
    ax.plot(tb, given - np.interp(h["time"], h["fluid_time"], h["transferred"]), ":", color="k",
            label="given up by the body, not in the fluid")
    for name, tp in m["phases"].items():
        if np.isfinite(tp):
            ax.axvline(tp * ms, color=PHASE_COLOURS[name], lw=0.8, alpha=0.7)
            ax.text(tp * ms, ax.get_ylim()[1] * 0.98, " " + name, rotation=90, va="top", fontsize=7,
                    color=PHASE_COLOURS[name])
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("energy [J/m]")
    ax.set_title(title)


def energy_figure(h, m, path, title=""):
    """plot_energy's figure, its legend beside the axes (clear of the phases' labels), saved to path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(10.5, 5))
    plot_energy(h, m, ax, title)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    vc.save_figure(fig, path, legend=False)
    plt.close(fig)


def strip(case_dir, m, path):
    """Particles at the snapshots nearest to each phase, around the body (in 3D those within a
    spacing of the vertical mid-plane y = body centre: a section through the cavity)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    try:
        paths = vc.snapshot_paths(case_dir)
    except SystemExit:
        return None
    import h5py
    times = []
    for p in paths:
        with h5py.File(p, "r") as f:
            times.append(float(f.attrs["time"]))
    times = np.array(times)
    phases = [(k, v) for k, v in m["phases"].items() if np.isfinite(v)]
    if not phases:
        return None
    fig, axs = plt.subplots(1, len(phases), figsize=(2.6 * len(phases), 3.6), squeeze=False)
    D = m["D"]
    for ax, (label, tp) in zip(axs[0], phases):
        d = vc.load_snapshot(paths[int(np.argmin(abs(times - tp)))])
        x, kind = d["position"], d["kind"]
        up = x.shape[1] - 1  # the vertical axis
        body = x[kind == 2]
        cx, cy = body[:, 0].mean(), body[:, up].mean()
        near = (abs(x[:, 0] - cx) < 3 * D) & (x[:, up] > cy - 2 * D) & (x[:, up] < 3 * D)
        if up == 2:
            near &= abs(x[:, 1] - body[:, 1].mean()) < m["dx"]
        size = max(0.05, 60.0 * (m["dx"] / D) ** 2 * 40)
        for k, colour in ((0, "tab:blue"), (1, "0.5"), (2, "k")):
            sel = near & (kind == k)
            ax.scatter(x[sel, 0] / D, x[sel, up] / D, s=size, c=colour, linewidths=0)
        ax.axhline(0.0, color="0.7", lw=0.5)
        ax.set_xlim((cx - 3 * D) / D, (cx + 3 * D) / D)
        ax.set_ylim(cy / D - 2, 3)
        ax.set_aspect("equal")
        ax.set_title(f"{label}\nt = {round(d['time'] * 1e3):d} ms", fontsize=8)  # round(): never '-0'
        ax.tick_params(labelsize=6)
    axs[0][0].set_ylabel(("y" if up == 1 else "z") + " / D")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir")
    ap.add_argument("--plot", help="PNG of the energy history with the phases")
    ap.add_argument("--strip", help="PNG of the particles at the phases (a section through the body in 3D)")
    a = ap.parse_args()
    h, m = analyse(a.out_dir)
    for k, v in m.items():
        if k != "phases":
            print(f"{k} = {v}")
    for k, v in m["phases"].items():
        print(f"phase {k}: {v * 1e3:.2f} ms")
    if a.plot:
        energy_figure(h, m, a.plot, os.path.basename(a.out_dir.rstrip("/")))
    if a.strip:
        print(strip(a.out_dir, m, a.strip) or f"{a.out_dir}: no snapshots or phases for a strip")


if __name__ == "__main__":
    main()
