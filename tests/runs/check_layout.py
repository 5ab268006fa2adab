#!/usr/bin/env python3
"""The source tree against doc/architecture.md's layout table.

  check_layout.py SOURCE_DIR

Checks that every path the table lists exists (as include/dcmpm/PATH.h or
source/PATH.cc, or as written when it has an extension), that every header
and source file of the tree is listed, that include/dcmpm/ and source/
mirror each other, and that no file includes a header of a folder
listed below its own (the table's rows run from the lowest layer to the
highest; the physics folders, from material/ on, may include
simulator/step_plugin.h).
Prints one line per check and exits with the number that failed.
"""
import os
import re
import sys

root = sys.argv[1]
text = open(os.path.join(root, "doc", "architecture.md")).read()
section = text[text.index("## Layout"):]
section = section[:section.index("\n## ", 1)]
rows = [l for l in section.splitlines() if l.startswith("| `")]
listed = []  # in the order of the table
for row in rows:
    listed += re.findall(r"`([a-z_0-9]+/[a-z_0-9.]+)`", row.split("|")[1])

failures = 0


def verdict(label, problems):
    global failures
    if problems:
        failures += 1
        print("%s: no (%s)" % (label, "; ".join(problems)))
    else:
        print("%s: yes" % label)


def files_of(path):
    """The files of the tree a listed path stands for."""
    if re.search(r"\.[a-z]+$", path):
        candidates = [os.path.join("include/dcmpm", path), os.path.join("source", path)]
    else:
        candidates = [os.path.join("include/dcmpm", path + ".h"),
                      os.path.join("source", path + ".cc"),
                      os.path.join("source", path + ".h")]
    return [c for c in candidates if os.path.isfile(os.path.join(root, c))]


verdict("every listed path exists",
        [p for p in listed if not files_of(p)])

tree = []
for top in ("include/dcmpm", "source"):
    for directory, _, names in os.walk(os.path.join(root, top)):
        for name in names:
            if name.endswith((".h", ".cc")):
                tree.append(os.path.relpath(os.path.join(directory, name), root))
covered = {f for p in listed for f in files_of(p)}
verdict("every file of include/dcmpm/ and source/ is listed",
        sorted(f for f in tree if f not in covered))


def folders(top):
    base = os.path.join(root, top)
    return {d for d in os.listdir(base) if os.path.isdir(os.path.join(base, d))}


# a folder of headers only (templates) has no source folder
verdict("every folder of source/ has its headers in include/dcmpm/",
        sorted(folders("source") - folders("include/dcmpm")))

rank = {}
for p in listed:
    folder = p.split("/")[0]
    rank.setdefault(folder, len(rank))
upward = []
for f in tree:
    folder = f.split("/")[-2]
    for inc in re.findall(r"#include <dcmpm/([a-z_0-9]+)/([a-z_0-9.]+)>", open(os.path.join(root, f)).read()):
        target = inc[0]
        if target == folder:
            continue
        # physics folders (from material/ on) may add stages to the step
        if inc == ("simulator", "step_plugin.h") and rank.get(folder, 0) >= rank["material"]:
            continue
        if target not in rank or folder not in rank:
            upward.append("%s: %s/%s (folder not listed)" % (f, *inc))
        elif rank[target] > rank[folder]:
            upward.append("%s includes %s/%s" % (f, *inc))
verdict("no include runs up a layer", upward)
sys.exit(failures)
