#!/usr/bin/python3
"""No constant-property gas in the tree is typed by hand (unit test, a scan of the sources).

1. Every constant/thermophysicalProperties under tutorials/, benchmarks/ and tests/ whose
   thermoType has 'transport const' or 'thermo hConst' has nothing in its mixture but
   #include "gasProperties", and its case writes constant/gasProperties with
   'bfbChem transport ... --foam --output constant/gasProperties' (its Allrun, the shell
   functions the Allrun sources, or the run.py that sets the case up).  A comment that calls
   the gas the feed needs the feed's -X CO=0.2,H2=0.6,Ar=0.2 in that command.
2. No Python file there assigns a gas property (mu, rho_g, c_p, Pr, kappa, molar mass of a
   gas, ...) from numbers alone, and no script passes bfbBubbles a literal -rhog or -mug:
   they come from 'bfbChem transport' (tests/python/bfbtest.py: gas_properties, FEED_GAS).
usage: gasPropertiesGenerated.py [--root DIR] (default: this checkout)"""
import argparse
import ast
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import FEED_X, check, finish  # noqa: E402

SCANNED = ("tutorials", "benchmarks", "tests")
SKIP_DIRS = re.compile(r"^(build.*|processor\d+|postProcessing|__pycache__|\.git|results)$")
# Names of gas properties (case-insensitive); a class whose name contains GAS has all of them
# plus its molar mass M.
GAS_NAMES = {"mu", "mu_g", "mug", "mu_gas", "rho_g", "rhog", "rho_gas", "cp_g", "cp_gas", "pr", "pr_g",
             "kappa", "kappa_g", "kappa_gas", "lambda_g", "molweight", "mol_weight", "m_gas", "w_gas"}
GAS_CLASS_NAMES = GAS_NAMES | {"m", "rho", "cp"}
GENERATOR = re.compile(r"bfbChem[\"',\s]+transport\b")
FOAM_OUTPUT = re.compile(r"--foam[\"',\s]+--output[\"',\s]+constant/gasProperties")


def files(root, pred):
    for top in SCANNED:
        for d, dirs, names in os.walk(os.path.join(root, top)):
            dirs[:] = [x for x in dirs if not SKIP_DIRS.match(x)]
            for n in names:
                if pred(n):
                    yield os.path.join(d, n)


def strip_comments(text):
    return re.sub(r"/\*.*?\*/", "", re.sub(r"//[^\n]*", "", text), flags=re.S)


def block(text, name):
    """Body of the top-level dictionary 'name { ... }' (None if absent)."""
    m = re.search(r"^%s\s*\{" % name, text, re.M)
    if m is None:
        return None
    depth, i = 1, m.end()
    while depth and i < len(text):
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return text[m.end():i - 1]


def generator_text(case):
    """The scripts that set the case up: its Allrun, what that sources from the project,
    and a run.py beside the case (benchmarks)."""
    text = ""
    allrun = os.path.join(case, "Allrun")
    if os.path.exists(allrun):
        text += open(allrun).read()
        for rel in re.findall(r"\$BFB_PROJECT_DIR/([\w./-]+\.sh)", text):
            path = os.path.join(ROOT, rel)
            if os.path.exists(path):
                text += open(path).read()
    runpy = os.path.join(os.path.dirname(case), "run.py")
    if os.path.exists(runpy):
        text += open(runpy).read()
    return text


def check_foam_gases(root):
    n = 0
    for path in sorted(files(root, lambda n: n == "thermophysicalProperties")):
        raw = open(path).read()
        text = strip_comments(raw)
        thermo = block(text, "thermoType") or ""
        if not re.search(r"\btransport\s+const\s*;|\bthermo\s+hConst\s*;", thermo):
            continue
        n += 1
        rel = os.path.relpath(path, root)
        mixture = (block(text, "mixture") or "").split()
        check(mixture == ["#include", '"gasProperties"'],
              "%s: constant-property gas, mixture is only #include \"gasProperties\" (found: %s)"
              % (rel, " ".join(mixture)[:120]))
        case = os.path.dirname(os.path.dirname(path))
        gen = generator_text(case)
        cmds = [line for line in gen.splitlines() if GENERATOR.search(line) or FOAM_OUTPUT.search(line)]
        check(GENERATOR.search(gen) and FOAM_OUTPUT.search(gen),
              "%s: the case writes constant/gasProperties with bfbChem transport --foam --output (%s)"
              % (rel, "; ".join(c.strip() for c in cmds)[:200] or "no such command"))
        comments = " ".join(re.findall(r"//([^\n]*)", raw))
        if re.search(r"\bfeed\b", comments):
            check(re.search(r"CO=0\.2,H2=0\.6,Ar=0\.2", gen) is not None,
                  "%s: its comment calls the gas the feed, and the command's -X is the feed's %s"
                  % (rel, FEED_X))
    check(n >= 7, "%d constant-property gases found (the verification cases, coldBFB, the benchmark)" % n)


def constant_expr(node):
    """A number, or arithmetic on numbers only."""
    if isinstance(node, ast.Constant):
        return isinstance(node.value, (int, float)) and not isinstance(node.value, bool)
    if isinstance(node, ast.UnaryOp):
        return constant_expr(node.operand)
    if isinstance(node, ast.BinOp):
        return constant_expr(node.left) and constant_expr(node.right)
    return False


def typed_gas_constants(tree):
    """(line, name) of every gas property assigned from numbers alone."""
    hits = []

    def visit(body, names):
        for node in body:
            if isinstance(node, ast.ClassDef):
                visit(node.body, GAS_CLASS_NAMES if "gas" in node.name.lower() else GAS_NAMES)
            elif isinstance(node, (ast.FunctionDef, ast.If, ast.For, ast.While, ast.With, ast.Try)):
                for field in ("body", "orelse", "finalbody"):
                    visit(getattr(node, field, []) or [], names)
                for h in getattr(node, "handlers", []):
                    visit(h.body, names)
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                for t in targets:
                    pairs = [(t, node.value)]
                    if isinstance(t, ast.Tuple) and isinstance(node.value, ast.Tuple):
                        pairs = list(zip(t.elts, node.value.elts))
                    for tt, v in pairs:
                        if isinstance(tt, ast.Name) and tt.id.lower() in names and v is not None and constant_expr(v):
                            hits.append((node.lineno, tt.id))
    visit(tree.body, GAS_NAMES)
    return hits


def check_scripts(root):
    n, bad = 0, []
    for path in sorted(files(root, lambda n: n.endswith(".py"))):
        rel = os.path.relpath(path, root)
        text = open(path).read()
        n += 1
        bad += ["%s:%d %s" % (rel, line, name) for line, name in typed_gas_constants(ast.parse(text, path))]
        bad += ["%s: %s" % (rel, m.group(0)) for m in re.finditer(r"-(rhog|mug)[\"',\s]+[-+.0-9]", text)]
    for path in sorted(files(root, lambda n: n.endswith(".sh") or n.startswith("Allrun"))):
        rel = os.path.relpath(path, root)
        bad += ["%s: %s" % (rel, m.group(0)) for m in re.finditer(r"-(rhog|mug)\s+[-+.0-9]", open(path).read())]
    check(not bad, "no gas property typed by hand in the %d Python files and the shell scripts%s"
          % (n, (": " + ", ".join(bad)) if bad else ""))


def main():
    global ROOT
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    ROOT = os.path.abspath(ap.parse_args().root)
    check_foam_gases(ROOT)
    check_scripts(ROOT)
    finish()


ROOT = None
if __name__ == "__main__":
    main()
