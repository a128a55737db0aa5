"""Shared helpers for the examples/*/compare.py validation scripts: snapshot loading (sorted by
step), scene.resolved.xml parameter look-up, diagnostics.csv / reference CSV reading, a fixed-step
RK4 integrator and a PASS/FAIL line printer. Only numpy, h5py and the standard library."""
import argparse
import glob
import gzip
import os
import re
import sys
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


def open_text(path):
    """PATH opened for reading text, or PATH.gz where only that exists (a run's histories kept in
    the repository, scripts/keep_histories.py)."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        return gzip.open(path + ".gz", "rt")
    return open(path)


def read_param(out_dir, name, within=None, default=None):
    """Value of <Parameter name=NAME> in OUT_DIR/scene.resolved.xml, converted by its type.
    WITHIN names a ParameterList (found anywhere) whose direct child is looked up; without it the
    first parameter of that name anywhere is used. DEFAULT is returned when absent (None: error)."""
    path = os.path.join(out_dir, "scene.resolved.xml")
    with open_text(path) as f:
        root = ET.parse(f).getroot()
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
    with open_text(path) as f:
        lines = [l.strip() for l in f if l.strip() and not l.lstrip().startswith("#")]
    names = [s.strip() for s in lines[0].split(",")]
    # Rows of the header's width only: the last line of a run still writing may be cut off.
    rows = [l.split(",") for l in lines[1:]]
    data = np.array([[float(v) for v in r] for r in rows if len(r) == len(names)], ndmin=2)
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


# ---- running plunge (benchmarks/*.py) --------------------------------------------------------
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
_FIRST = re.compile(r"^plunge: .*?(\d+) particles:.*?;\s*(\d+) threads?")
_FINISHED = re.compile(r"run finished: (\d+) steps to t = (\S+) s in (\S+) s wall")
_FAILED = re.compile(r"run failed at step (\d+) \(t = ([^\s)]+) s")
_FALLBACK = re.compile(r"(\d+) steps solved by the fallback solver")


def parse_run_log(out, err=""):
    """Numbers of a plunge run's printed output (OUT: stdout, ERR: stderr): particles and threads
    (first line), steps, t_end and wall_s (final 'run finished' line; None when absent) and the
    first error line of ERR (one mentioning fail/error/unknown/terminate/abort), if any; a
    'run failed at step N (t = T s)' line gives steps and t_end; fallback_steps: the steps whose
    PPE the Linear Solver's Fallback solved (the summary's count, 0 without one)."""
    info = {"particles": None, "threads": None, "steps": None, "t_end": None, "wall_s": None,
            "error": None, "fallback_steps": 0}
    for line in (out + "\n" + err).splitlines():
        m = _FIRST.search(line)
        if m and info["particles"] is None:
            info["particles"], info["threads"] = int(m.group(1)), int(m.group(2))
        m = _FINISHED.search(line)
        if m:
            info["steps"], info["t_end"], info["wall_s"] = int(m.group(1)), float(m.group(2)), float(m.group(3))
        m = _FALLBACK.search(line)
        if m:
            info["fallback_steps"] = int(m.group(1))
    lines = err.splitlines()
    for i, line in enumerate(lines):
        if re.search(r"fail|error|unknown|terminate|abort", line, re.I):
            info["error"] = line.strip()
            if line.startswith("terminate called") and i + 1 < len(lines):
                info["error"] += " " + lines[i + 1].strip()  # the what(): line
            m = _FAILED.search(line)
            if m:
                info["steps"], info["t_end"] = int(m.group(1)), float(m.group(2))
            break
    return info


def run_plunge(scene, out_dir, sets=(), plunge=None, threads=None, timeout=None):
    """plunge run SCENE --output OUT_DIR [--set S]... (OUT_DIR emptied first; THREADS, when
    given, goes in OMP_NUM_THREADS: the CLI's --threads N is also handed to Kokkos::initialize,
    which aborts on it); its stdout + stderr are kept in OUT_DIR.log. Returns parse_run_log's
    dict plus 'rc' (None on a timeout, when 'error' says so), 'ok' (exit 0 with a 'run finished'
    line), 'cmd', 'log', 'elapsed_s' (wall clock around the process) and 'cpu_s' (its user +
    system CPU time)."""
    import resource
    import shlex
    import shutil
    import subprocess
    import time
    plunge = plunge or os.path.join(ROOT, "build", "plunge")
    if os.path.isdir(out_dir):
        shutil.rmtree(out_dir)
    os.makedirs(os.path.dirname(os.path.abspath(out_dir)), exist_ok=True)
    cmd = [plunge, "run", scene, "--output", out_dir]
    for s in sets:
        cmd += ["--set", s]
    env = dict(os.environ)
    if threads:
        env["OMP_NUM_THREADS"] = str(threads)
    t0 = time.time()
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        proc = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, timeout=timeout, env=env)
        rc, out, err = proc.returncode, proc.stdout, proc.stderr
    except subprocess.TimeoutExpired as e:
        rc = None
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        err = e.stderr.decode() if isinstance(e.stderr, bytes) else (e.stderr or "")
    elapsed = time.time() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    log = out_dir.rstrip("/") + ".log"
    with open(log, "w") as f:
        f.write("$ " + " ".join(shlex.quote(c) for c in cmd) + "\n" + out + "\n--- stderr ---\n" + err)
    info = parse_run_log(out, err)
    if rc is None:
        info["error"] = f"timeout after {timeout:g} s (killed)"
    elif rc != 0 and info["error"] is None:
        lines = [l.strip() for l in err.splitlines() if l.strip()]
        info["error"] = lines[-1] if lines else f"exit status {rc}"
    info.update(rc=rc, ok=(rc == 0 and info["wall_s"] is not None), cmd=cmd, log=log,
                elapsed_s=elapsed, cpu_s=cpu)
    return info


def run_compare(script, run_dir, args=(), save=None):
    """/usr/bin/python3 SCRIPT RUN_DIR [ARGS]... (a compare.py; it exits non-zero on a missed
    target, which is not an error here). Returns (exit status, stdout + stderr); the text is also
    written to SAVE when given."""
    import subprocess
    proc = subprocess.run(["/usr/bin/python3", script, run_dir, *args], cwd=ROOT,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if save:
        with open(save, "w") as f:
            f.write(proc.stdout)
    return proc.returncode, proc.stdout


def grab_float(pattern, text, default=float("nan")):
    """float(group 1) of the first match of the regex PATTERN in TEXT, DEFAULT without one."""
    m = re.search(pattern, text)
    if not m:
        return default
    try:
        return float(m.group(1))
    except ValueError:
        return default


def compare_arguments(doc, case, target=None, target_help=""):
    """The command line of every examples/*/compare.py: DIR, --plot (default DIR/CASE_compare.png)
    and, for a case with a tunable target, --target. Returns the parsed arguments, args.plot filled in."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--plot", help=f"PNG to write (default DIR/{case}_compare.png)")
    if target is not None:
        ap.add_argument("--target", type=float, default=target, help=f"{target_help} (default {target:g})")
    args = ap.parse_args()
    args.plot = args.plot or os.path.join(args.dir, f"{case}_compare.png")
    return args


def finish(fig, png, ok):
    """Saves the comparison plot, says where, and exits 0 if every target was met, 1 otherwise."""
    fig.tight_layout()
    fig.savefig(png)
    print(f"plot: {png}")
    sys.exit(0 if ok else 1)


def save_figure(fig, path, dpi=130, legend=True):
    """Grid and (unless the caller placed its own) legend on every axis of FIG, tight layout, saved
    to PATH (printed)."""
    for ax in fig.axes:
        ax.grid(alpha=0.3)
        if legend:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    print(f"plot: {path}")


def read_bodies(out_dir):
    """OUT_DIR/bodies.csv as a list (one entry per body index) of {column: array}, one row per step."""
    rows = read_csv(os.path.join(out_dir, "bodies.csv"))
    index = rows["body"].astype(int)
    return [{k: v[index == i] for k, v in rows.items()} for i in range(index.max() + 1)]
