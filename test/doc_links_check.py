#!/usr/bin/python3
"""Every relative link and image of the project's Markdown files points to a file that git tracks,
so a clean clone shows every figure the READMEs cite (a figure written by a study but never added,
or a section moved to another folder, breaks one). Code blocks and web addresses are not links
here; a link's '#anchor' is not checked. First a planted broken link must be found, so the check
itself can fail.
Usage: doc_links_check.py [REPOSITORY]. Exit status 0 when every link resolves."""
import os
import re
import subprocess
import sys


def tracked(root):
    out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True, check=True)
    files = set(out.stdout.split("\n")) - {""}
    return files | {os.path.dirname(f) for f in files}


def broken_links(root, markdown, files):
    """(target, resolved path) of each relative link in `markdown` (a path under root) that no
    tracked file or folder answers."""
    with open(os.path.join(root, markdown), encoding="utf-8") as f:
        text = re.sub(r"```.*?```", "", f.read(), flags=re.S)
    bad = []
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        path = target.split("#")[0]
        if not path or re.match(r"[a-z]+:", path):
            continue
        resolved = os.path.normpath(os.path.join(os.path.dirname(markdown), path))
        if resolved not in files:
            bad.append((target, resolved))
    return bad


root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
files = tracked(root)
planted = "examples/cylinder_entry/README.md"
if not broken_links(root, planted, files - {"examples/cylinder_entry/figures"}
                    - {f for f in files if f.startswith("examples/cylinder_entry/figures/")}):
    sys.exit(f"the check finds no broken link in {planted} with its figures untracked: it cannot fail")
documents = sorted(f for f in files if f.endswith(".md"))
failures = [(doc, target, resolved) for doc in documents for target, resolved in broken_links(root, doc, files)]
for doc, target, resolved in failures:
    print(f"{doc}: link '{target}' -> {resolved}: not a tracked file")
print(f"{len(documents)} Markdown files, {len(failures)} broken links")
sys.exit(1 if failures else 0)
