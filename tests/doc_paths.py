#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The repository stands on its own. Every file of it that the README, the
docs or a comment in the code names exists, no file points outside the
repository, and every relative link of the Markdown resolves: paths that
start with one of the repository's folders are checked against the tree,
Markdown links against the file that holds them. With --licence: LICENSE is
the GPL version 3, and every source file (C, Python, shell, Octave, CMake,
the scenario files) says GPL-3.0-or-later in an SPDX line at its top.

    doc_paths.py SOURCE_DIR [--licence]"""
import os
import re
import subprocess
import sys

FOLDERS = ("core", "reduced_model", "multibody_model", "compare", "animate", "runner",
           "experiment", "lib", "include", "app", "python", "examples", "scenarios",
           "reference", "bench", "scripts", "tests", "results", "docs")
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w./-]*[\w])" % "|".join(FOLDERS))
LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)]*)?\)")
OUTSIDE = "../" + "shared"  # the developers' folder beside the clone, which users do not have
C_COMMENT = re.compile(r"/\*.*?\*/|//[^\n]*", re.S)
HASH_COMMENT = re.compile(r"#[^\n]*")


def tracked(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True)
        files = out.stdout.split() if out.returncode == 0 else []
    except OSError:  # no git on this machine
        files = []
    if not files:  # not a checkout (a tarball) or no git: every file under the root but builds
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x != ".git" and
                       not (d == root and x.startswith("build"))]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return files


def comments(path, text):
    if path.endswith((".c", ".h")):
        return "\n".join(C_COMMENT.findall(text))
    if path.endswith((".sh", ".py", ".txt", ".cmake", ".sbatch", ".bash", ".supp")) or \
            os.path.basename(path) == "CMakeLists.txt":
        return "\n".join(HASH_COMMENT.findall(text))
    return ""


SPDX = "SPDX-License-Identifier: GPL-3.0-or-later"
SOURCE = re.compile(r"\.(c|h|py|sh|bash|m|cmake|supp|sbatch|in)$|(^|/)CMakeLists\.txt$|"
                    r"^scenarios/.*\.ini$|^\.ci/run$")


def licence(root):
    bad = []
    text = open(os.path.join(root, "LICENSE"), encoding="utf-8").read()
    if "GNU GENERAL PUBLIC LICENSE" not in text or "Version 3, 29 June 2007" not in text:
        bad.append("LICENSE: not the GNU GPL version 3")
    sources = [rel for rel in tracked(root) if SOURCE.search(rel) and
               not rel.startswith(("build/", "tests/fuzz/corpus/"))]
    for rel in sources:
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            head = [f.readline() for _ in range(3)]
        if not any(SPDX in line for line in head):
            bad.append("%s: no SPDX line (%s) in its first lines" % (rel, SPDX))
    for line in bad:
        print("licence:", line)
    print("licence: %d source files, %d without the licence" % (len(sources), len(bad)))
    return 1 if bad else 0


def main():
    root = sys.argv[1]
    if sys.argv[2:] == ["--licence"]:
        return licence(root)
    missing = []
    for rel in tracked(root):
        path = os.path.join(root, rel)
        if rel.startswith("results/") and not rel.endswith(".md"):
            continue
        try:
            text = open(path, encoding="utf-8").read()
        except (UnicodeDecodeError, OSError):
            continue
        if OUTSIDE in text:
            missing.append("%s: points outside the repository (%s)" % (rel, OUTSIDE))
        doc = rel.endswith(".md")
        scan = text if doc else comments(rel, text)
        for m in PATH.finditer(scan):
            name = m.group(1).rstrip(".")
            if "*" in name or "{" in name:
                continue
            # a program built from a source of that name (tests/multibody/mb_free_string)
            if not any(os.path.exists(os.path.join(root, name + ext)) for ext in ("", ".c")):
                missing.append("%s: names %s" % (rel, name))
        if doc:
            for m in LINK.finditer(text):
                target = m.group(1)
                if re.match(r"[a-z]+:", target):
                    continue
                if not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(path), target))):
                    missing.append("%s: links %s" % (rel, target))
    for line in sorted(set(missing)):
        print("missing:", line)
    print("doc_paths: %d names or links that lead nowhere" % len(set(missing)))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
