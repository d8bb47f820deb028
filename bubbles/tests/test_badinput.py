"""Corrupt input: each case must exit non-zero (not by a signal) with an error
that names the file, the line or byte offset, and what was expected."""
import gzip
import os
import re
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
m = fc.hex_mesh(np.linspace(0, 0.01, 11), np.linspace(0, 0.02, 21), [0, 1e-3])
eps = np.full(m.ncells, 0.4)
eps[50:55] = 0.9


def fresh(name, binary=False, gz=False):
    case = fc.workdir("bad_" + name)
    fc.write_mesh(case, m, binary=binary)
    fc.write_field(case, 0, "voidfraction", eps, m, binary=binary, gz=gz)
    return case


def expect_error(name, case, patterns, extra=()):
    r = fc.run(["-case", case, "-quiet"] + list(extra), expect_ok=False)
    msg = r.stderr.strip().replace("\n", " | ")
    ok = r.returncode > 0 and all(re.search(p, r.stderr) for p in patterns)
    check(ok, "%s: exit %d, message: %s" % (name, r.returncode, msg[:300]))


def path(case, *p):
    return os.path.join(case, *p)


# truncated ASCII field (cut inside the list)
case = fresh("trunc_ascii")
f = path(case, "0", "voidfraction")
data = open(f, "rb").read()
open(f, "wb").write(data[: len(data) // 2])
expect_error("truncated ASCII field", case, [r"0/voidfraction:\d+ \(byte \d+\)", r"expected"])

# truncated binary field
case = fresh("trunc_binary", binary=True)
f = path(case, "0", "voidfraction")
data = open(f, "rb").read()
cut = data.index(b"List<scalar>") + 40
open(f, "wb").write(data[:cut])
expect_error("truncated binary field", case, [r"0/voidfraction", r"byte \d+", r"truncated"])

# truncated gzip stream
case = fresh("trunc_gz", gz=True)
f = path(case, "0", "voidfraction.gz")
data = open(f, "rb").read()
open(f, "wb").write(data[: len(data) - 30])
expect_error("truncated gzip field", case, [r"voidfraction\.gz", r"(truncated|gzip)"])

# truncated mesh file
case = fresh("trunc_faces")
f = path(case, "constant", "polyMesh", "faces")
data = open(f, "rb").read()
open(f, "wb").write(data[: int(len(data) * 0.7)])
expect_error("truncated faces", case, [r"polyMesh/faces:\d+", r"expected"])

# wrong header: a vector field where a scalar field is expected
case = fresh("wrong_class")
fc.write_field(case, 0, "voidfraction", np.zeros((m.ncells, 3)), m, vector=True)
expect_error("wrong class", case, [r"0/voidfraction:\d+", r"class is 'volVectorField', expected volScalarField"])

# no FoamFile header
case = fresh("no_header")
f = path(case, "0", "voidfraction")
t = open(f).read()
open(f, "w").write(t[t.index("dimensions"):])
expect_error("missing header", case, [r"0/voidfraction:\d+", r"expected the 'FoamFile' header"])

# garbage header entry
case = fresh("bad_format")
f = path(case, "0", "voidfraction")
t = open(f).read().replace("format      ascii;", "format      hex;")
open(f, "w").write(t)
expect_error("bad format keyword", case, [r"0/voidfraction:\d+", r"expected format ascii or binary"])

# list length that does not match the mesh
case = fresh("length")
fc.write_field(case, 0, "voidfraction", eps[:-7], m)
expect_error("list length mismatch", case, [r"0/voidfraction:\d+", r"list has %d entries, expected %d" % (m.ncells - 7, m.ncells)])

# owner list length against faces
case = fresh("owner_length")
mm = fc.Mesh(m.points, m.faces, m.owner, m.neighbour, m.patches)
fc.write_mesh(case, mm)
f = path(case, "constant", "polyMesh", "owner")
t = open(f).read()
n = len(m.owner)
t = t.replace("\n%d\n(" % n, "\n%d\n(" % (n - 1), 1)
t = t.rsplit("\n", 3)[0] + "\n)\n"      # drop the last entry
open(f, "w").write(t)
expect_error("owner length mismatch", case, [r"polyMesh/owner:\d+", r"expected %d" % n])

# NaN in ASCII and binary
case = fresh("nan_ascii")
e2 = eps.copy(); e2[17] = np.nan
fc.write_field(case, 0, "voidfraction", e2, m)
expect_error("NaN (ASCII)", case, [r"0/voidfraction:\d+", r"non-finite value 'nan'", r"cell 17", r"allowed range \[0, 1\]"])
case = fresh("nan_binary", binary=True)
fc.write_field(case, 0, "voidfraction", e2, m, binary=True)
expect_error("NaN (binary)", case, [r"0/voidfraction: byte \d+", r"non-finite", r"cell 17", r"allowed range \[0, 1\]"])

# point label out of range
case = fresh("bad_point")
f = path(case, "constant", "polyMesh", "faces")
t = open(f).read()
t = re.sub(r"4\((\d+) ", "4(99999 ", t, count=1)
open(f, "w").write(t)
expect_error("point label out of range", case, [r"polyMesh/faces", r"point label 99999 out of range"])

# missing field in every time and missing mesh
case = fresh("no_field")
expect_error("missing field", case, [r"no selected time directory .* has the field 'alpha.gas'"], ["-field", "alpha.gas"])
case = fc.workdir("bad_no_mesh")
os.makedirs(path(case, "processor0"))
expect_error("decomposed case", case, [r"decomposed", r"reconstructPar"])

# garbage binary bytes in an ASCII file
case = fresh("binary_garbage")
f = path(case, "0", "voidfraction")
t = open(f, "rb").read()
i = t.index(b"(\n") + 2
open(f, "wb").write(t[:i] + bytes(range(1, 200)) + t[i:])
expect_error("binary bytes in ASCII", case, [r"0/voidfraction:\d+", r"(unexpected byte|expected)"])

# option errors
case = fresh("options")
expect_error("threshold out of range", case, [r"-threshold 0.95: outside the allowed range; .* must lie in \[0.6, 0.9\]"], ["-threshold", "0.95"])
expect_error("unknown option", case, [r"unknown option '-frobnicate'"], ["-frobnicate"])
check.done()
