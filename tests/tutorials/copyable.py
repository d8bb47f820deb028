#!/usr/bin/python3
"""Every tutorial case works wherever it is copied ('cp -r tutorials/coldBFB ~/run/'):
no case holds a symbolic link (cp -r copies it as a link, which a copy elsewhere leaves
dangling), and no script or dictionary of a case names a path through '..' (a sibling
case or the tree around it); what the tutorials share they reach through BFB_PROJECT_DIR.
Comments may mention neighbours.  The cases themselves run from copies outside the tree
in their own tests (tests/python/bfbtest.py copy_tutorial, fluidizationCurve.py)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish  # noqa: E402

TUTORIALS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials")
# what a run writes: not part of the committed case
WRITTEN = re.compile(r"^(processor\d+|\d[\d.e+-]*|postProcessing|log\..*|polyMesh|incompleteTimes|__pycache__)$")
PARENT = re.compile(r"(^|[\s\"'(=:])\.\./")


def cases():
    """The tutorial folders with an Allrun (tutorials/coldBFB, tutorials/verification/voidage...)."""
    for root, dirs, files in os.walk(TUTORIALS):
        dirs[:] = [d for d in dirs if not WRITTEN.match(d)]
        if "Allrun" in files:
            yield root


def code_lines(path):
    """Lines of a text file without their comments (#, //), or [] for a binary file."""
    try:
        text = open(path, encoding="utf-8").read()
    except (UnicodeDecodeError, OSError):
        return []
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if stripped.startswith("#") and not stripped.startswith("#include"):
            continue
        line = re.sub(r"//.*$", "", line)
        line = re.sub(r"\s#\s.*$", "", line)
        out.append((n, line))
    return out


def main():
    found = list(cases())
    check(len(found) >= 10, "found %d tutorial cases under tutorials/" % len(found))
    for case in found:
        name = os.path.relpath(case, TUTORIALS)
        links, parents = [], []
        for root, dirs, files in os.walk(case):
            dirs[:] = [d for d in dirs if not WRITTEN.match(d)]
            for f in files + [d for d in dirs if os.path.islink(os.path.join(root, d))]:
                path = os.path.join(root, f)
                rel = os.path.relpath(path, case)
                if os.path.islink(path):
                    links.append(rel)
                    continue
                if WRITTEN.match(f) or f.startswith("restart.") or f.endswith((".png", ".h5")):
                    continue
                for n, line in code_lines(path):
                    if PARENT.search(line):
                        parents.append("%s:%d: %s" % (rel, n, line.strip()))
        check(not links, "%s: no symbolic links%s" % (name, (": " + ", ".join(links)) if links else ""))
        check(not parents, "%s: no path through '..'%s" % (name, (": " + "; ".join(parents)) if parents else ""))
    finish()


if __name__ == "__main__":
    main()
