#!/usr/bin/python3
"""Structural check: every formula that more than one component needs is defined once, in
libbfbphysics (physics/), and every source file is compiled by the build files of one
component only (another component links its library instead).

usage: check_one_definition.py [ROOT]   (ROOT: the source tree, default this checkout)

For each formula it scans the code (comments removed) of every C, C++ and Python source
for the formula's characteristic patterns; a match outside the formula's home (its header,
source and unit test) fails, unless the file is listed as an independent reference (a
test's expected values, derived on purpose without the code under test).  Then it reads
every CMakeLists.txt and wmake Make/files and fails if a source file is compiled by two
components' build files."""
import io
import os
import re
import subprocess
import sys
import tokenize

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_EXT = (".c", ".h", ".C", ".H", ".cpp", ".hpp", ".py")
SKIP_DIRS = {".git", ".cache", "build", "platforms", "lnInclude", "__pycache__"}
PI = r"(?:M_PI|math\.pi|np\.pi|numpy\.pi)"


class Formula:
    def __init__(self, name, home, patterns, references=None):
        self.name, self.home, self.references = name, home, references or {}
        self.patterns = [re.compile(p, re.IGNORECASE) for p in patterns]


FORMULAS = [
    Formula("phi(z) = (1 - e^-z)/z and psi(z) (exact relaxation factors)",
            ["physics/include/bfbPhi.h", "physics/tests/test_phi.c"],
            [r"expm1[lf]?\s*\((?:[^()]|\([^()]*\))*\)\s*\)?\s*/",   # (1 - e^-z) divided
             r"/\s*24(?:\.0*)?\b(?!\.\d)", r"/\s*120(?:\.0*)?\b(?!\.\d)"]),  # the series
    Formula("Wen-Yu U_mf",
            ["physics/src/bfbFluidization.c", "physics/tests/test_fluidization.c"],
            [r"\b33\.7\b", r"\b0\.0408\b"]),
    Formula("Re_p = eps rho d |u - v| / mu",
            ["physics/src/bfbFluidization.c"],
            [r"\b\w*e(?:ps)?\w*\s*\*\s*\w*rho\w*\s*\*\s*\w+\s*\*\s*\w+\s*/\s*\(?\s*\w*mu\w*"],
            {"tests/verification/singleParticleSettling.py":
             "the expected terminal velocity, solved from the drag law independently"}),
    Formula("LSD damping and contact time t_col",
            ["physics/src/bfbLsd.c", "physics/tests/test_bfbphysics.py"],
            [PI + r"\s*(?:\*\*\s*2\b|\*\s*" + PI + r")",                  # pi^2 of eta, t_col
             PI + r"\s*/\s*(?:math\.|np\.|std::)?sqrt\s*\("],                # pi/omega
            {"liggghtsModels/tests/collisions.py":
             "the expected values of the LIGGGHTS runs, from the damped oscillator"}),
]


def source_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"],
                             capture_output=True, text=True, check=True).stdout
        files = out.split()
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if x not in SKIP_DIRS]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return sorted(f for f in files if os.path.isfile(os.path.join(root, f)))


C_COMMENT_OR_STRING = re.compile(r"/\*.*?\*/|//[^\n]*|\"(?:\\.|[^\"\\\n])*\"", re.S)


def strip_c_comments(text):
    """Blanks /* */ and // comments, not string literals, keeping the line breaks."""
    def blank(m):
        return m.group(0) if m.group(0)[0] == '"' else re.sub(r"[^\n]", " ", m.group(0))
    return C_COMMENT_OR_STRING.sub(blank, text)


def strip_python_comments(text):
    lines = text.split("\n")
    try:
        for tok in tokenize.generate_tokens(io.StringIO(text).readline):
            if tok.type == tokenize.COMMENT:
                row, col = tok.start
                lines[row - 1] = lines[row - 1][:col]
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    return "\n".join(lines)


def code_of(root, path):
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        text = f.read()
    return strip_python_comments(text) if path.endswith(".py") else strip_c_comments(text)


def check_formulas(root, files, me):
    failures = []
    for formula in FORMULAS:
        for f in formula.home + list(formula.references):
            if f not in files:
                failures.append("%s: listed for '%s' but missing" % (f, formula.name))
        home_hits = 0
        for path in files:
            if not path.endswith(SOURCE_EXT) or path == me:
                continue
            code = code_of(root, path)
            lines = {}  # line -> what matched there
            for pattern in formula.patterns:
                for m in pattern.finditer(code):
                    lines.setdefault(code.count("\n", 0, m.start()) + 1, []).append(m.group(0).strip())
            if path in formula.home:
                home_hits += len(lines)
            elif path not in formula.references:
                for line, what in sorted(lines.items()):
                    failures.append("%s:%d: '%s' is a second definition of %s; its one definition "
                                    "is %s (include or link it)"
                                    % (path, line, "', '".join(dict.fromkeys(what)), formula.name,
                                       formula.home[0]))
        if home_hits == 0:
            failures.append("%s: no pattern of '%s' found in its home (moved? update this check)"
                            % (formula.home[0], formula.name))
    return failures


def build_files(files):
    return [f for f in files if os.path.basename(f) == "CMakeLists.txt" or f.endswith("Make/files")]


def component(path):
    return path.split("/")[0] if "/" in path else "."


def check_build(root, files):
    """A source file compiled by the build files of more than one component."""
    by_name = {}
    for f in files:
        if f.endswith((".c", ".C", ".cpp")):
            by_name.setdefault(os.path.basename(f), []).append(f)
    users = {}
    for b in build_files(files):
        with open(os.path.join(root, b)) as fh:
            text = re.sub(r"#[^\n]*", "", fh.read()) if b.endswith(".txt") else fh.read()
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        for token in re.findall(r"[\w${}./+-]+\.(?:c|C|cpp)\b", text):
            candidates = by_name.get(os.path.basename(token), [])
            literal = re.sub(r"^.*\}/?", "", token)  # the part after the last ${...}
            exact = [c for c in candidates if c.endswith("/" + literal) or c == literal]
            # a bare name that several files share is left out: it cannot be resolved
            for source in exact or (candidates if len(candidates) == 1 else []):
                users.setdefault(source, set()).add((component(b), b))
    failures = []
    for source, where in sorted(users.items()):
        components = sorted({c for c, _ in where})
        if len(components) > 1:
            failures.append("%s is compiled by %s (components %s): build it into one library "
                            "that the others link" % (source, ", ".join(sorted(b for _, b in where)),
                                                      ", ".join(components)))
    return failures


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", ".."))
    files = source_files(root)
    me = os.path.relpath(os.path.abspath(__file__), root) if os.path.abspath(__file__).startswith(root) \
        else "physics/tests/check_one_definition.py"
    failures = check_formulas(root, files, me) + check_build(root, files)
    for f in failures:
        print("FAIL " + f)
    print("%d source files, %d formulas, %d build files: %d problem(s)"
          % (len(files), len(FORMULAS), len(build_files(files)), len(failures)))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
