#!/usr/bin/python3
"""Park unfinished study cases where they outlive the machine, and put them back to resume.

    park_cases.py park STUDY_DIR CASE [CASE ...] --into PARK_DIR
    park_cases.py unpark PARK_DIR CASE [CASE ...] --into STUDY_DIR [--force]

A dense case of the paper's study in the 12 D x 18 D tank takes about 4 h on one core: longer than
a sitting, and its run folder does not outlive the machine it ran on. scripts/study.py resumes a case
from STUDY_DIR/cases/NAME/checkpoint.h5 when the case's study_command.json holds the command the
study would run now. `park` copies what that resume needs into PARK_DIR/NAME/ (a folder that can
be committed):
  - checkpoint.h5, rewritten with HDF5's shuffle and deflate filters: the same datasets and
    attributes, value for value (checked after writing), which plunge reads as they are;
  - study_command.json, and the case's histories (diagnostics.csv, bodies.csv, cavity.csv), its
    scene.resolved.xml, particles.xmf and log (STUDY_DIR/cases/NAME.log), gzipped;
  - parked.json: the checkpoint's step, time and particle count, when it was parked, and the
    checkout whose plunge ran it: its commit (git HEAD) and the hash of its C++ sources' changes
    against that commit.
Snapshots are not parked (GBs): what scripts/cavity_wall.py measures of them is, in the case's
cavity_wall.csv (brought up to date first); the resumed run's particles.xmf lists those written
after it.
The checkpoint is copied first, so a case parked while it runs is consistent too: its histories
reach at least the checkpoint's step, and plunge drops the rows past it when it resumes.

`unpark` puts them back into STUDY_DIR/cases/NAME/; run the study's command again (from the same
checkout path: the command names the binary and the output folder by their full paths) and it says
"running (resumed)". It refuses a case whose folder there holds a checkpoint at the parked step or
later, a finished case, and a checkout whose C++ sources (core, physics, solvers, io) differ from
those that ran it, since the resumed steps would be another plunge's (--force does it anyway).
Exits non-zero, naming the case and the file, when a case cannot be parked or put back; the others
are still done.
"""
import argparse
import datetime
import gzip
import hashlib
import json
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cavity_wall  # noqa: E402
from keep_histories import gzip_copy  # noqa: E402

GZIPPED = ("diagnostics.csv", "bodies.csv", "cavity.csv", "scene.resolved.xml", "particles.xmf", cavity_wall.HISTORY)
CHECKPOINT, COMMAND, MANIFEST = "checkpoint.h5", "study_command.json", "parked.json"
SOURCES = ("core", "physics", "solvers", "io")  # what plunge is built from
REPO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def git(*args):
    return subprocess.run(["git", "-C", REPO] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, check=True).stdout.strip()


def sources_patch(commit):
    """How the C++ sources of this checkout (its working tree) differ from COMMIT's: its hash and
    the files."""
    patch = git("diff", commit, "--", *SOURCES)
    return hashlib.sha256(patch.encode()).hexdigest(), git("diff", "--name-only", commit, "--", *SOURCES).split()


def checkpoint_info(path):
    with h5py.File(path, "r") as f:
        return {k: f.attrs[k].item() for k in ("step", "time", "particles")}


def _copy_attrs(src, dst):
    for name in src.attrs:
        dst.attrs.create(name, src.attrs[name], dtype=src.attrs.get_id(name).dtype)


def _copy_tree(src, dst):
    _copy_attrs(src, dst)
    for name, obj in src.items():
        if isinstance(obj, h5py.Group):
            _copy_tree(obj, dst.create_group(name))
            continue
        filters = dict(chunks=True, shuffle=True, compression="gzip", compression_opts=9) if obj.shape else {}
        _copy_attrs(obj, dst.create_dataset(name, data=obj[()], dtype=obj.dtype, **filters))


def _same_tree(a, b):
    """Whether the HDF5 groups A and B hold the same names, attributes and values (dtypes too)."""
    if sorted(a.attrs) != sorted(b.attrs) or sorted(a) != sorted(b):
        return False
    if any(a.attrs.get_id(k).dtype != b.attrs.get_id(k).dtype or not np.array_equal(a.attrs[k], b.attrs[k])
           for k in a.attrs):
        return False
    for name, obj in a.items():
        other = b[name]
        if isinstance(obj, h5py.Group):
            if not isinstance(other, h5py.Group) or not _same_tree(obj, other):
                return False
        elif not isinstance(other, h5py.Dataset) or obj.dtype != other.dtype or obj.shape != other.shape \
                or not np.array_equal(obj[()], other[()]):
            return False
    return True


def compress_checkpoint(src, dst):
    """Writes DST with SRC's contents, compressed; refuses (nothing left at DST) if they differ. SRC
    stays open throughout: a checkpoint that the run renames onto it meanwhile is not read."""
    tmp = dst + ".tmp"
    with h5py.File(src, "r") as f:
        with h5py.File(tmp, "w") as g:
            _copy_tree(f, g)
        with h5py.File(tmp, "r") as g:
            same = _same_tree(f, g)
    if not same:
        os.remove(tmp)
        raise RuntimeError(f"{dst}: the compressed copy of {src} differs from it")
    os.replace(tmp, dst)


def _gunzip(src, dst):
    with gzip.open(src, "rb") as f, open(dst, "wb") as g:
        shutil.copyfileobj(f, g)


def park(study_dir, name, park_dir):
    case = os.path.join(study_dir, "cases", name)
    for f in (CHECKPOINT, COMMAND):
        if not os.path.isfile(os.path.join(case, f)):
            raise RuntimeError(f"{os.path.join(case, f)} is missing: nothing to resume {name} from")
    if os.path.exists(os.path.join(case, "study_case.json")):
        raise RuntimeError(f"{name} has finished ({os.path.join(case, 'study_case.json')}): keep it with "
                           "scripts/keep_histories.py instead")
    cavity_wall.history(case)  # its snapshots measured: they are not parked
    into = os.path.join(park_dir, name)
    tmp = into + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    compress_checkpoint(os.path.join(case, CHECKPOINT), os.path.join(tmp, CHECKPOINT))  # first: see above
    shutil.copy2(os.path.join(case, COMMAND), tmp)
    for f in GZIPPED:
        if os.path.isfile(os.path.join(case, f)):
            gzip_copy(os.path.join(case, f), os.path.join(tmp, f + ".gz"))
    if os.path.isfile(case + ".log"):
        gzip_copy(case + ".log", os.path.join(tmp, name + ".log.gz"))
    info = checkpoint_info(os.path.join(tmp, CHECKPOINT))
    info["parked"] = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    info["commit"] = git("rev-parse", "HEAD")
    info["sources_patch"], info["sources_changed"] = sources_patch(info["commit"])
    with open(os.path.join(tmp, MANIFEST), "w") as f:
        json.dump(info, f, indent=1)
    shutil.rmtree(into, ignore_errors=True)
    os.replace(tmp, into)
    mb = lambda p: os.path.getsize(p) / 2**20  # noqa: E731
    return (f"{name}: parked at step {info['step']}, t = {info['time']:.6g} s in {into} (checkpoint "
            f"{mb(os.path.join(case, CHECKPOINT)):.1f} -> {mb(os.path.join(into, CHECKPOINT)):.1f} MB)")


def unpark(park_dir, name, study_dir, force=False):
    parked = os.path.join(park_dir, name)
    if not os.path.isfile(os.path.join(parked, CHECKPOINT)):
        raise RuntimeError(f"{os.path.join(parked, CHECKPOINT)} is missing: {name} is not parked in {park_dir}")
    info = checkpoint_info(os.path.join(parked, CHECKPOINT))
    with open(os.path.join(parked, MANIFEST)) as f:
        manifest = json.load(f)
    case = os.path.join(study_dir, "cases", name)
    if not force:
        patch, changed = sources_patch(manifest["commit"])
        if patch != manifest["sources_patch"]:
            was = f" and {' '.join(manifest['sources_changed'])} changed" if manifest["sources_changed"] else ""
            raise RuntimeError(f"it ran on the plunge of commit {manifest['commit'][:10]}{was}; this checkout's "
                               f"C++ sources differ from those ({' '.join(changed) or 'none changed'} against the "
                               "commit; --force resumes it with this checkout's plunge)")
        if os.path.exists(os.path.join(case, "study_case.json")):
            raise RuntimeError(f"{name} has finished in {case} (study_case.json); --force replaces it")
        here = os.path.join(case, CHECKPOINT)
        if os.path.isfile(here) and checkpoint_info(here)["step"] >= info["step"]:
            raise RuntimeError(f"{here} is at step {checkpoint_info(here)['step']}, the parked one at step "
                               f"{info['step']}: not replaced (--force replaces it)")
    shutil.rmtree(case, ignore_errors=True)
    os.makedirs(case)
    for f in os.listdir(parked):
        if f == MANIFEST:
            continue
        if f == name + ".log.gz":
            _gunzip(os.path.join(parked, f), case + ".log")
        elif f.endswith(".gz"):
            _gunzip(os.path.join(parked, f), os.path.join(case, f[:-3]))
        else:
            shutil.copy2(os.path.join(parked, f), case)
    return f"{name}: put back at step {info['step']}, t = {info['time']:.6g} s in {case}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("action", choices=("park", "unpark"))
    ap.add_argument("source", help="park: the study folder; unpark: the park folder")
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--into", required=True, help="park: the park folder; unpark: the study folder")
    ap.add_argument("--force", action="store_true", help="unpark: replace a newer or finished case")
    a = ap.parse_args()
    failed = False
    for name in a.cases:
        try:
            print(park(a.source, name, a.into) if a.action == "park" else unpark(a.source, name, a.into, a.force))
        except (OSError, RuntimeError, subprocess.CalledProcessError) as e:
            print(f"{name}: not {a.action}ed: {e}", file=sys.stderr)
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
