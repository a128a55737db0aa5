"""Shared helpers for the examples/*/compare.py validation scripts: snapshot loading (sorted by
step), scene.resolved.xml parameter look-up, diagnostics.csv / reference CSV reading, a fixed-step
RK4 integrator and a PASS/FAIL line printer. Only numpy, h5py and the standard library."""
import glob
import os
import re
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def snapshot_paths(out_dir):
    """particles_NNNNNN.h5 files of a run directory, sorted by step."""
    paths = glob.glob(os.path.join(out_dir, "particles_*.h5"))
    paths.sort(key=lambda p: int(re.search(r"particles_(\d+)\.h5$", p).group(1)))
    if not paths:
        raise SystemExit(f"{out_dir}: no particles_*.h5 snapshots")
    return paths


def load_snapshot(path):
    """One snapshot as a dict of arrays plus 'time' (float) and 'step' (int)."""
    with h5py.File(path, "r") as f:
        d = {k: f[k][...] for k in f.keys()}
        d["time"] = float(f.attrs["time"])
        d["step"] = int(f.attrs["step"])
    return d


def load_snapshots(out_dir):
    """All snapshots of a run, sorted by step."""
    return [load_snapshot(p) for p in snapshot_paths(out_dir)]


def _convert(kind, text):
    if kind.startswith("Array("):
        items = [s.strip() for s in text.strip().strip("{}").split(",") if s.strip()]
        return np.array([float(s) for s in items]) if "double" in kind or "int" in kind else items
    if kind == "double":
        return float(text)
    if kind == "int":
        return int(text)
    if kind == "bool":
        return text.strip().lower() == "true"
    return text


def read_param(out_dir, name, within=None, default=None):
    """Value of <Parameter name=NAME> in OUT_DIR/scene.resolved.xml, converted by its type.
    WITHIN names a ParameterList (found anywhere) whose direct child is looked up; without it the
    first parameter of that name anywhere is used. DEFAULT is returned when absent (None: error)."""
    path = os.path.join(out_dir, "scene.resolved.xml")
    root = ET.parse(path).getroot()
    scopes = [root] if within is None else [l for l in root.iter("ParameterList")
                                            if l.get("name") == within]
    for scope in scopes:
        items = scope.iter("Parameter") if within is None else scope.findall("Parameter")
        for p in items:
            if p.get("name") == name:
                return _convert(p.get("type", "string"), p.get("value", ""))
    if default is None:
        raise SystemExit(f"{path}: no parameter '{name}'" + (f" in '{within}'" if within else ""))
    return default


def read_csv(path):
    """Comma-separated file with a header row; lines starting with '#' are skipped.
    Returns {column name: float array}."""
    with open(path) as f:
        lines = [l.strip() for l in f if l.strip() and not l.lstrip().startswith("#")]
    names = [s.strip() for s in lines[0].split(",")]
    data = np.array([[float(v) for v in l.split(",")] for l in lines[1:]], ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names)}


def read_diagnostics(out_dir):
    """OUT_DIR/diagnostics.csv as {column: array} (one row per step)."""
    return read_csv(os.path.join(out_dir, "diagnostics.csv"))


def rk4(f, y0, times, h):
    """Integrate dy/dt = f(t, y) from times[0] with classical RK4, steps of at most H that land
    exactly on each of the (increasing) TIMES. Returns an array (len(times), len(y0))."""
    t, y = float(times[0]), np.asarray(y0, dtype=float)
    out = [y.copy()]
    for t1 in times[1:]:
        n = max(1, int(np.ceil((t1 - t) / h - 1e-9)))
        k = (t1 - t) / n
        for _ in range(n):
            k1 = f(t, y)
            k2 = f(t + k / 2, y + k / 2 * k1)
            k3 = f(t + k / 2, y + k / 2 * k2)
            k4 = f(t + k, y + k * k3)
            y = y + k / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += k
        t = float(t1)
        out.append(y.copy())
    return np.array(out)


def check(label, value, limit, strict=False):
    """Print one target line 'PASS/FAIL label: value (target <= limit)' (< when STRICT);
    returns True when the target is met."""
    ok = value < limit if strict else value <= limit
    print(f"{'PASS' if ok else 'FAIL'}  {label}: {value:.4g} (target {'<' if strict else '<='} {limit:.4g})")
    return bool(ok)
