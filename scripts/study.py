#!/usr/bin/python3
"""Run a study: a set of plunge cases from one study file, then compare them.

    study.py STUDY.xml [--output DIR] [--jobs N] [--set PATH=VALUE]... [--only NAME,...] [--ranks N]
                       [--threads N] [--force] [--retry-failed] [--analyse-only] [--list] [--plunge BINARY]
                       [--keep ARCHIVE] [--stall-minutes M]

The study file (NAME.study.xml) is a Teuchos XML ParameterList (examples/cylinder_entry/paper.study.xml):
    Output             folder of the study (relative to the current directory; --output wins)
    Sets               sublist of "PATH=VALUE" strings applied to every case (--set adds more)
    Set Groups/NAME    sublist of "PATH=VALUE" strings that cases name in Uses (a tank, say)
    Cases/NAME         Scene (relative to the study file), optional Uses (Set Groups' names, space
                       separated: their sets, in that order, come before the case's own) and an
                       optional Sets sublist
    Sweeps/NAME        Scene, Parameter (a scene path), Values (space separated) and optional
                       Labels: one case NAME_LABEL per value; Uses and Sets as for a case
    Groups/NAME        Cases (space separated): the comparison plots are drawn per group too
                       (figures/NAME_QUANTITY.png), like the paper's figures per family of cases
Every case runs `plunge run SCENE --output DIR/cases/NAME --set ...` with OMP_NUM_THREADS set so
that the jobs share the machine's cores (the pressure solve is serial: N one-thread cases at once
use N cores best). --ranks N runs each case on N MPI ranks (mpirun; the pressure solve then uses N
cores too: fewer, larger cases at once, each sooner done); a case's results do not depend on its
ranks (to the solver's tolerance), so the ranks are not part of its command. A case that finished
(ok or failed) is skipped when the study runs again with the same command (kept in
cases/NAME/study_case.json: a case is known by its command, so after editing a scene file run it
again with --force --only NAME; --retry-failed runs the failed ones again); an interrupted one
continues from its last checkpoint (every case writes one every 200 steps, and one when the driver
is interrupted: Ctrl-C or SIGINT/SIGTERM hands each running case, under mpirun each rank, a SIGINT,
and plunge stops after its step with a checkpoint). A case that fails is
reported in the summary with its message while the others go on; so is one that prints nothing for
--stall-minutes (default 30: a hung run, e.g. a deadlock between MPI ranks), which the driver then
stops. Progress: one line per running case every 20 s (simulated time, %, ETA). --keep ARCHIVE keeps
each case that finishes ok in ARCHIVE at once (scripts/keep_histories.py: its histories, gzipped,
and its summary row), for studies longer than the life of their run folders.

Writes into DIR: summary.csv (one row per case, scripts/water_entry.py's measurements: peak probe
pressure before the seal and its time, the probe pressure at 1 and 5 ms, penetration and velocity at
fixed times, seal time/depth/type, energy transferred at the seal, the phases' times, the bubble's
collapse and its pressure pulse; run_time_s, the wall time of the case's last
run, and step_time_s, its steps' own times summed over every step, also those run before a resume),
figures/QUANTITY.png (one curve per case), figures/energy_NAME.png (energies with the entry's
phases marked) and figures/strip_NAME.png (particles at the phases); and into each 2D case's folder
cavity_wall.csv (scripts/cavity_wall.py: the cavity wall's undulation and break-up per snapshot).
"""
import argparse
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validation_common as vc  # noqa: E402
import cavity_wall  # noqa: E402
import keep_histories  # noqa: E402
import water_entry  # noqa: E402

CHECKPOINT_EVERY = 200
STALL_MINUTES = 30.0  # --stall-minutes' default


class StudyError(SystemExit):
    pass


def read_study(path):
    """The study file as (output folder, common sets, [(name, scene, sets)], {group: [case names]})."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise StudyError(f"{path}: cannot read the study file: {e}")
    base = os.path.dirname(os.path.abspath(path))

    def params(node):
        return {c.get("name"): c.get("value") for c in node if c.tag == "Parameter"}

    def sublists(node):
        return [c for c in node if c.tag == "ParameterList"]

    def sub(node, name):
        return next((c for c in sublists(node) if c.get("name") == name), None)

    def assignments(node, where):
        out = list(params(node).values()) if node is not None else []
        for v in out:
            if "=" not in v:
                raise StudyError(f"{path}: {where}: '{v}' is not PATH=VALUE")
        return out

    set_groups = {g.get("name"): assignments(g, "Set Groups/" + g.get("name"))
                  for g in (sublists(sub(root, "Set Groups")) if sub(root, "Set Groups") is not None else [])}

    def sets_of(node, where):
        used = []
        for name in params(node).get("Uses", "").split():
            if name not in set_groups:
                raise StudyError(f"{path}: {where}/Uses: no Set Group '{name}' (the study has: "
                                 f"{', '.join(set_groups) or 'none'})")
            used += set_groups[name]
        return used + assignments(sub(node, "Sets"), where + "/Sets")

    def scene_of(node, where):
        p = params(node)
        if "Scene" not in p:
            raise StudyError(f"{path}: {where} needs a Scene")
        scene = os.path.join(base, p["Scene"])
        if not os.path.isfile(scene):
            raise StudyError(f"{path}: {where}/Scene = '{p['Scene']}' not found ({scene})")
        return scene

    top = params(root)
    cases = []
    for c in sublists(sub(root, "Cases")) if sub(root, "Cases") is not None else []:
        where = "Cases/" + c.get("name")
        cases.append((c.get("name"), scene_of(c, where), sets_of(c, where)))
    for s in sublists(sub(root, "Sweeps")) if sub(root, "Sweeps") is not None else []:
        where = "Sweeps/" + s.get("name")
        p = params(s)
        for key in ("Parameter", "Values"):
            if key not in p:
                raise StudyError(f"{path}: {where} needs {key}")
        values = p["Values"].split()
        labels = p.get("Labels", "").split() or values
        if len(labels) != len(values):
            raise StudyError(f"{path}: {where}: {len(labels)} Labels for {len(values)} Values")
        for v, label in zip(values, labels):
            cases.append((f"{s.get('name')}_{label}", scene_of(s, where),
                          sets_of(s, where) + [f"{p['Parameter']}={v}"]))
    names = [c[0] for c in cases]
    if not cases:
        raise StudyError(f"{path}: no Cases and no Sweeps")
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise StudyError(f"{path}: case names used twice: {', '.join(sorted(dup))}")
    groups = {}
    for g in sublists(sub(root, "Groups")) if sub(root, "Groups") is not None else []:
        members = params(g).get("Cases", "").split()
        unknown = [m for m in members if m not in names]
        if unknown or not members:
            raise StudyError(f"{path}: Groups/{g.get('name')}/Cases: " +
                             (f"unknown case(s) {', '.join(unknown)}" if unknown else "empty"))
        groups[g.get("name")] = members
    return top.get("Output", "output/study"), sets_of(root, "Study"), cases, groups


def failure_message(tail, rc):
    """What a failed run says, from the last lines of its output: "plunge: run failed at step N (t =
    ...): <where>" and the exception's last line (before "last good state written ..."), plunge's
    one-line error, or on MPI ranks the first rank's "plunge: rank R of N: <what>" (the step's failure
    on every rank is the same collective one). mpirun's own report of the failed rank (after a line of
    dashes) and Open MPI's log lines ("[host:pid] [[job,vpid],rank] ...") are left out."""
    banner = next((i for i, l in enumerate(tail) if l.startswith("-" * 20)), len(tail))
    msgs = [l.strip() for l in tail[:banner]
            if l.strip() and not l.startswith("t = ") and not re.match(r"\[[^\]]*\] \[\[", l)]
    failed = next((l for l in msgs if "run failed" in l or l.startswith("plunge: error")
                   or l.startswith("plunge: rank ")), "")
    last = [l for l in msgs if "last good state" not in l and not l.startswith("plunge: rank ")]
    reason = last[-1] if last and not failed.startswith("plunge: rank ") else ""
    return " ".join(dict.fromkeys(p for p in (failed, reason) if p)) + f" (exit status {rc})"


def session_members(sid):
    """The pids of the processes in session SID (Linux /proc: field 6 of /proc/PID/stat)."""
    pids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()  # after "(comm)", which may hold spaces
            except OSError:  # gone meanwhile
                continue
            if int(fields[3]) == sid:
                pids.append(int(entry))
    return pids


class Case:
    def __init__(self, name, scene, sets, out, plunge):
        self.name, self.scene, self.sets = name, scene, sets
        self.dir = os.path.join(out, "cases", name)
        self.log = self.dir + ".log"
        self.marker = os.path.join(self.dir, "study_case.json")
        self.cmd = [plunge, "run", scene, "--output", self.dir] + [a for s in sets for a in ("--set", s)]
        self.status, self.error, self.wall_s, self.progress = "pending", "", float("nan"), ""
        self.fallback_steps = 0  # steps whose PPE the Linear Solver's Fallback solved (On Failure = Fallback)
        self.proc = None
        self.ranks = 1
        self.stalled = ""  # why the driver stopped it (stop_stalled)

    def finished(self):
        try:
            with open(self.marker) as f:
                m = json.load(f)
        except (OSError, ValueError):
            return False
        if m.get("cmd") != self.cmd:
            return False
        self.status, self.error, self.wall_s = m["status"], m.get("error", ""), m.get("wall_s", float("nan"))
        self.fallback_steps = m.get("fallback_steps", 0)
        return True

    def start(self, threads, ranks=1):
        os.makedirs(self.dir, exist_ok=True)
        self.ranks = ranks
        cmd = list(self.cmd)
        if ranks > 1:
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-np", str(ranks)] + cmd
        checkpoint = os.path.join(self.dir, "checkpoint.h5")
        resumed = os.path.isfile(checkpoint) and self._same_command()
        if resumed:
            cmd += ["--restart", checkpoint]
        with open(os.path.join(self.dir, "study_command.json"), "w") as f:
            json.dump({"cmd": self.cmd}, f)
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        self.logfile = open(self.log, "a" if resumed else "w")
        self.t0 = self.last_output = time.time()
        # Its own session: a Ctrl-C reaches the driver only, which hands each case one SIGINT (a second
        # would kill plunge before its checkpoint).
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                     start_new_session=True)
        self.status = "running (resumed)" if resumed else "running"
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _same_command(self):
        try:
            with open(os.path.join(self.dir, "study_command.json")) as f:
                return json.load(f).get("cmd") == self.cmd
        except (OSError, ValueError):
            return False

    def _read(self):
        self.tail = []
        for line in self.proc.stdout:
            self.last_output = time.time()
            self.logfile.write(line)
            self.logfile.flush()
            if line.startswith("t = "):
                self.progress = line.strip()
            self.tail = (self.tail + [line.rstrip()])[-20:]

    def interrupt(self):
        """Asks the case to stop after its step with a checkpoint: SIGINT to plunge, or under mpirun
        to its ranks (the processes of mpirun's session but mpirun). mpirun ends a job on SIGINT with
        SIGTERM and then SIGKILL 1 s later, which stops the ranks before their checkpoint is written;
        the ranks agree on a signal one of them got (io/Run.cpp), so each stops after the same step."""
        pids = [self.proc.pid]
        if self.ranks > 1:
            pids = [pid for pid in session_members(self.proc.pid) if pid != self.proc.pid] or pids
        for pid in pids:
            try:
                os.kill(pid, signal.SIGINT)
            except ProcessLookupError:
                pass

    def stop_stalled(self, stall_s):
        """Stops a case silent for stall_s: SIGTERM to its process group (mpirun and its ranks: a
        deadlocked rank never reaches the check of plunge's SIGINT), SIGKILL 10 s later."""
        self.stalled = (f"stalled: no output for {stall_s / 60:.3g} min after "
                        f"'{self.progress or 'the start'}', stopped by the study driver")
        for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, None)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                self.proc.wait(timeout=wait)
                return
            except subprocess.TimeoutExpired:
                pass

    def poll(self):
        if self.proc is None or self.proc.poll() is None:
            return False
        self.reader.join()
        self.logfile.close()
        rc = self.proc.returncode
        self.wall_s = time.time() - self.t0
        ok = rc == 0 and any("run finished" in l for l in self.tail)
        self.status = "ok" if ok else "failed"
        self.fallback_steps = vc.parse_run_log("\n".join(self.tail))["fallback_steps"]
        if not ok:
            self.error = self.stalled or failure_message(self.tail, rc)
        with open(self.marker, "w") as f:
            json.dump({"cmd": self.cmd, "status": self.status, "error": self.error, "wall_s": self.wall_s,
                       "fallback_steps": self.fallback_steps}, f)
        self.proc = None
        return True


def measured_fields(case_dir):
    """scripts/water_entry.py's measurements of a finished case as summary.csv's columns, and its
    (histories, measurements)."""
    h, m = water_entry.analyse(case_dir)
    fields = dict(m)
    for k, v in m["phases"].items():
        fields["t_" + k.replace("-", "_").replace(" ", "_")] = v
    return {k: v for k, v in fields.items() if k in SUMMARY_COLUMNS}, (h, m)


def as_written(row):
    """A summary row's values as summary.csv holds them (floats to 6 digits)."""
    return {k: (f"{v:.6g}" if isinstance(v, float) else str(v)) for k, v in row.items()}


def summary_row(c):
    """A case's row of summary.csv (as written) and, when it finished ok and its output could be
    analysed, scripts/water_entry.py's (histories, measurements)."""
    row = {"case": c.name, "status": c.status, "error": c.error, "run_time_s": c.wall_s,
           "fallback_steps": c.fallback_steps}
    analysed = None
    if c.status == "ok":
        try:
            cavity_wall.history(c.dir)  # the snapshots' cavity wall, into cavity_wall.csv (2D)
            fields, analysed = measured_fields(c.dir)
            row.update(fields)
        except Exception as e:  # a broken output is reported like a failed run
            row.update(status="failed", error=f"analysis: {e}")
    return as_written(row), analysed


def run_cases(cases, jobs, cores, threads_per_case=0, ranks=1, on_finished=None, stall_s=60.0 * STALL_MINUTES):
    pending = [c for c in cases if c.status == "pending"]
    running = []
    last = 0.0
    while pending or running:
        while pending and len(running) < jobs:
            c = pending.pop(0)
            threads = threads_per_case or max(1, cores // (ranks * min(jobs, len(pending) + len(running) + 1)))
            c.start(threads, ranks)
            where = f"{ranks} ranks x " if ranks > 1 else ""
            print(f"[study] {c.name}: {c.status} ({where}{threads} thread{'s' if threads > 1 else ''}): "
                  f"{' '.join(c.cmd[2:])}", flush=True)
            running.append(c)
        for c in list(running):
            if time.time() - c.last_output > stall_s:
                c.stop_stalled(stall_s)
            if c.poll():
                running.remove(c)
                print(f"[study] {c.name}: {c.status} in {c.wall_s:.0f} s{': ' + c.error if c.error else ''}", flush=True)
                if on_finished:
                    on_finished(c)
        if running and time.time() - last > 20:
            last = time.time()
            done = sum(1 for c in cases if c.status in ("ok", "failed"))
            print(f"[study] {done}/{len(cases)} done; " +
                  "; ".join(f"{c.name}: {c.progress or 'starting'}" for c in running), flush=True)
        time.sleep(0.5)


# The comparison plots: (file, history key, time key, y label, scale); ZOOMED: also drawn over the
# first 20 ms with a log scale (the impact's decay), as figures/[GROUP_]FILE_early.png.
ZOOMED = ("probe_pressure", "deceleration", "drag")
QUANTITIES = [
    ("probe_pressure", "p_probe_mean", "time", "bottom (probe) pressure, 0.2 ms mean [kPa]", 1e-3),
    ("penetration", "penetration", "time", "penetration / D", None),
    ("vertical_velocity", "vy", "time", "vertical velocity [m/s]", 1.0),
    ("deceleration", "deceleration", "time", "fluid force / (M g)", 1.0),
    ("drag", "drag", "time", "vertical fluid force [N/m]", 1.0),
    ("angular_velocity", "omega", "time", "angular velocity [rad/s]", 1.0),
    ("body_energy", "ke_body", "time", "body kinetic energy [J/m]", 1.0),
    ("fluid_energy", "ke_fluid", "fluid_time", "fluid kinetic energy [J/m]", 1.0),
    ("energy_transferred", "transferred", "fluid_time", "fluid KE + PE gained [J/m]", 1.0),
    ("cavity_area", "cavity_area", "cavity_time", "open cavity area / body area", None),
    ("splash_height", "splash", "cavity_time", "splash height / D", None),
    ("axis_level", "axis_level", "cavity_time", "water level on the body's axis / D", None),
]


def comparison_plots(results, fig_dir, groups):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(fig_dir, exist_ok=True)
    files = []
    sets = [("", list(results))] + [(g + "_", [c for c in members if c in results]) for g, members in groups.items()]
    quantities = QUANTITIES + [(f + "_early",) + q[1:] for q in QUANTITIES for f in [q[0]] if f in ZOOMED]
    for (prefix, members), (fname, key, tkey, label, scale) in [(s, q) for s in sets for q in quantities]:
        if not members:
            continue
        fig, ax = plt.subplots(figsize=(7.5, 4.5))
        for name in members:
            h, m = results[name]
            if scale is None:
                norm = m["D"] if key in ("penetration", "splash", "axis_level") else m["measure"]
            else:
                norm = 1.0 / scale
            ax.plot(h[tkey] * 1e3, h[key] / norm, label=name, lw=1.2)
        ax.set_xlabel("t [ms]")
        ax.set_ylabel(label)
        if fname.endswith("_early"):
            ax.set_xlim(0, 20)
            ax.set_yscale("log")
        ax.legend(fontsize=7, ncol=2)
        path = os.path.join(fig_dir, prefix + fname + ".png")
        vc.save_figure(fig, path)
        plt.close(fig)
        files.append(path)
    for name, (h, m) in results.items():
        path = os.path.join(fig_dir, f"energy_{name}.png")
        water_entry.energy_figure(h, m, path, name)
        files.append(path)
    return files


SUMMARY_COLUMNS = [
    "case", "status", "error", "run_time_s", "step_time_s", "fallback_steps", "D", "dx", "peak_pressure", "t_peak", "p_1ms", "p_5ms",
    "penetration_5ms", "penetration_10ms", "penetration_20ms", "penetration_40ms",
    "vy_5ms", "vy_10ms", "vy_20ms", "vy_40ms", "seal_time", "seal_depth", "seal_x", "seal_type",
    "seal_to_body", "vy_at_seal", "body_top_depth_at_seal", "transferred_at_seal", "body_ke_at_seal", "ke0",
    "t_jets", "t_separation", "t_widest", "t_collapse", "collapse_peak", "t_post_seal_jet", "t_end",
]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study")
    ap.add_argument("--output")
    ap.add_argument("--jobs", type=int, default=0, help="cases at once (default: the cores)")
    ap.add_argument("--threads", type=int, default=0,
                    help="OpenMP threads per case (default: the cores shared among the running cases)")
    ap.add_argument("--set", action="append", default=[], help="PATH=VALUE for every case (after the file's)")
    ap.add_argument("--only", help="comma-separated case names")
    ap.add_argument("--force", action="store_true", help="run every case again from scratch")
    ap.add_argument("--retry-failed", action="store_true", help="run the cases that failed again (the others are kept)")
    ap.add_argument("--analyse-only", action="store_true", help="do not run; compare what has finished")
    ap.add_argument("--list", action="store_true", help="read the study file, list its cases and stop")
    ap.add_argument("--ranks", type=int, default=1, help="MPI ranks per case (default 1: no mpirun)")
    ap.add_argument("--plunge", default=os.path.join(vc.ROOT, "build", "plunge"))
    ap.add_argument("--keep", help="archive folder: each case that finishes ok is kept there at once "
                    "(scripts/keep_histories.py: its histories, gzipped, and its summary row)")
    ap.add_argument("--stall-minutes", type=float, default=STALL_MINUTES,
                    help=f"stop a case that prints nothing for this long and report it failed (default {STALL_MINUTES:g})")
    a = ap.parse_args()
    if not a.stall_minutes > 0:
        raise StudyError(f"--stall-minutes {a.stall_minutes}: must be positive")
    if a.ranks < 1:
        raise StudyError(f"--ranks {a.ranks}: at least 1")
    out, common, specs, groups = read_study(a.study)
    out = a.output or out
    if a.list:
        for n, sc, s in specs:
            print(f"{n}: {os.path.relpath(sc)} " + " ".join(f"--set '{v}'" for v in common + s))
        print(f"{a.study}: {len(specs)} cases, output {out}")
        return 0
    wanted = a.only.split(",") if a.only else [s[0] for s in specs]
    unknown = [w for w in wanted if w not in [s[0] for s in specs]]
    if unknown:
        raise StudyError(f"--only: unknown case(s) {', '.join(unknown)}; the study has {', '.join(s[0] for s in specs)}")
    if not os.path.isfile(a.plunge):
        raise StudyError(f"{a.plunge}: no plunge binary (build it, or give --plunge)")
    sets_all = common + a.set + [f"Output/Checkpoint Every Steps={CHECKPOINT_EVERY}"]
    every = [Case(n, sc, sets_all + s, os.path.abspath(out), a.plunge) for n, sc, s in specs]
    for c in every:
        c.finished()  # the status of what has run (the summary holds every case of the study)
    cases = [c for c in every if c.name in wanted]  # those this invocation runs
    cores = os.cpu_count() or 1
    jobs = a.jobs or max(1, cores // a.ranks)
    for c in cases:
        if a.force and not a.analyse_only:
            if os.path.isdir(c.dir):
                shutil.rmtree(c.dir)  # from scratch: no skip, no resume
            c.status, c.error = "pending", ""
        elif c.status != "pending":
            if c.status == "failed" and a.retry_failed and not a.analyse_only:
                shutil.rmtree(c.dir)
                c.status, c.error = "pending", ""
            else:
                print(f"[study] {c.name}: already {c.status}, skipped", flush=True)
    summaries = {}  # case name -> summary_row, for the cases analysed as they finished

    def keep_finished(c):
        # --keep: the case's histories and summary row go to the archive as soon as it has finished
        # ok, so a session that ends before the study does keeps what it ran.
        row, analysed = summaries[c.name] = summary_row(c)
        if analysed:
            try:
                keep_histories.keep_case(c.dir, row, SUMMARY_COLUMNS, a.keep, order=[s[0] for s in specs])
            except (SystemExit, OSError) as e:  # the other cases go on; the run folder still holds it
                print(f"[study] {c.name}: not kept in {a.keep}: {e}", flush=True)

    if a.keep:  # refused before anything runs: an archive of another summary layout
        keep_histories.require_columns(a.keep, SUMMARY_COLUMNS)
    if not a.analyse_only:
        def interrupt(signum, frame):
            raise KeyboardInterrupt
        signal.signal(signal.SIGINT, interrupt)  # also when started in the background (SIGINT ignored)
        signal.signal(signal.SIGTERM, interrupt)
        try:
            run_cases(cases, jobs, cores, a.threads, a.ranks, keep_finished if a.keep else None,
                      60.0 * a.stall_minutes)
        except KeyboardInterrupt:
            # Each running case finishes its step, writes its checkpoint and stops (exit status 130,
            # io/Run.hpp); one that does not resumes from its last periodic checkpoint.
            running = [c for c in cases if c.proc is not None and c.proc.poll() is None]
            for c in running:
                c.interrupt()
            status = {c.name: c.proc.wait() for c in running}
            unclean = [f"{name} (exit status {rc})" for name, rc in status.items() if rc != 130]
            if unclean:
                print(f"[study] interrupted; not stopped at a checkpoint: {', '.join(unclean)}: they resume from "
                      "their last periodic checkpoint; run the same command again to continue", flush=True)
            else:
                print("[study] interrupted: the running cases wrote their checkpoints; run the same command again "
                      "to continue", flush=True)
            return 130

    results, rows = {}, []
    for c in every:
        row, analysed = summaries.get(c.name) or summary_row(c)
        if analysed:
            results[c.name] = analysed
        rows.append(row)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    print(f"[study] summary: {os.path.join(out, 'summary.csv')}")
    if results:
        files = comparison_plots(results, os.path.join(out, "figures"), groups)
        for name, (h, m) in results.items():
            p = water_entry.strip(os.path.join(out, "cases", name), m, os.path.join(out, "figures", f"strip_{name}.png"))
            if p:
                files.append(p)
        print(f"[study] {len(files)} figures in {os.path.join(out, 'figures')}")
    failed = [r["case"] for r in rows if r["status"] != "ok"]
    if failed:
        print(f"[study] not ok: {', '.join(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
