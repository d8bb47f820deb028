#!/usr/bin/python3
"""Verification case 5 (coupled solver): the gas fraction of a constructed particle
arrangement (tutorials/verification/voidage: 0.2 mm spheres placed by create_atoms in
3 x 2 x 2 cells of 0.5 mm, some inside a cell, some across faces, an edge, a corner, one
through the wall) after one coupled step, for both models, against the value computed
here independently:
  centre:  eps_c = 1 - sum of V_p over the particles whose centre is in c / V_c (Eq. (5));
  divided: each sphere's volume split over its 32 quadrature points (the symmetric
           degree-5 rule of foamCoupling/kernels/include/bfbVoidage.h), each point's share
           to the cell holding it; points outside the mesh give their share to the
           particle's in-mesh points in proportion.
Both to 1e-12 (no point lies on a face).  Then, over three steps (the gas settles into
its hydrostatic pressure gradient), the particles' pressure forces add up to the solids'
share of -grad(p) and the gas receives minus their drag impulse, to round-off, in both
models (the divided model hands forces and exchange over with the weights of its
voidage).  Last, with voidfractionBounds (0.99 1) every cell holding particles is packed
beyond the bound: eps_g sits at the bound there, the particle volume beyond it is reported
(the constructed value), and the same conservation holds; an upper bound below 1 is a
FatalIOError.  usage: voidage.py [--keep DIR]"""
import argparse
import itertools
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, check_momentum, finish, read_scalar_field  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "voidage")
NX, NY, NZ, H = 3, 2, 2, 0.5e-3
D = 2e-4
S, A, B = 0.220939382628604964, 0.301714183441842541, 0.754402341077846383


def quadrature():
    pts = [p for p in itertools.product((-S, S), repeat=3)]
    for signs in itertools.product((-1, 1), repeat=3):
        for perm in set(itertools.permutations((A, A, B))):
            pts.append(tuple(s * v for s, v in zip(signs, perm)))
    return np.array(sorted(set(pts)))


def cell_of(x):
    i, j, k = (int(math.floor(x[0] / H)), int(math.floor(x[1] / H)), int(math.floor(x[2] / H)))
    if not (0 <= i < NX and 0 <= j < NY and 0 <= k < NZ):
        return -1
    for c in x:
        r = c / H - round(c / H)
        assert abs(r) > 1e-9, "a point on a face: the test arrangement is ambiguous"
    return i + NX * (j + NY * k)   # blockMesh order: x fastest, then y, then z


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_voidage_")
    case = os.path.join(work, "voidage")
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    centres = [tuple(float(v) for v in m.groups()) for m in re.finditer(
        r"^create_atoms\s+1\s+single\s+(\S+)\s+(\S+)\s+(\S+)", open(os.path.join(case, "DEM", "in.liggghts")).read(), re.M)]
    q = quadrature()
    check(len(q) == 32, "the quadrature has 32 points")
    Vp, Vc = math.pi / 6 * D**3, H**3
    solid = {"centre": np.zeros(NX * NY * NZ), "divided": np.zeros(NX * NY * NZ)}
    for xc in centres:
        solid["centre"][cell_of(xc)] += Vp
        cells = [cell_of(np.array(xc) + D / 2 * p) for p in q]
        inside = [c for c in cells if c >= 0]
        for c in inside:
            solid["divided"][c] += Vp / len(inside)
    for model in ("centre", "divided"):
        p = subprocess.run(["./Allrun", model], cwd=case)
        if p.returncode != 0:
            check(False, "%s: the case ran" % model)
            continue
        eps = read_scalar_field(os.path.join(case, "1e-05", "voidfraction"), NX * NY * NZ)
        expected = 1 - solid[model] / Vc
        err = np.abs(eps - expected).max()
        print("%s: eps_g per cell %s; expected %s" % (model, np.round(eps, 6), np.round(expected, 6)))
        check(err < 1e-12, "%s: eps_g of every cell equals the constructed value (max error %.1e)" % (model, err))
    d = np.abs(solid["centre"] - solid["divided"]).max() / Vc
    check(d > 1e-3, "the arrangement tells the models apart (max difference %.3g in eps_g)" % d)

    # Three steps: momentum conservation of the exchange and the pressure force
    cd = os.path.join(case, "system", "controlDict")
    control = open(cd).read()
    open(cd, "w").write(control.replace("endTime         1e-5;", "endTime         3e-5;"))
    for model in ("centre", "divided"):
        if subprocess.run(["./Allrun", model], cwd=case).returncode == 0:
            check_momentum(open(os.path.join(case, "log.bfbReactingDEMFoam." + model)).read(),
                           "%s, 3 steps" % model)
    # Every cell with particles packed beyond eps_min = 0.99
    cp = os.path.join(case, "constant", "couplingProperties")
    props = open(cp).read()
    open(cp, "w").write(re.sub(r"voidfractionBounds\s*\([^)]*\);", "voidfractionBounds (0.99 1);", props))
    p = subprocess.run(["./Allrun", "divided"], cwd=case)
    open(cp, "w").write(props)
    open(cd, "w").write(control)
    if p.returncode == 0:
        log = open(os.path.join(case, "log.bfbReactingDEMFoam.divided")).read()
        eps = read_scalar_field(os.path.join(case, "1e-05", "voidfraction"), NX * NY * NZ)
        raw = 1 - solid["divided"] / Vc
        expected = np.where(raw < 0.99, 0.99, raw)
        beyond = np.sum(np.where(raw < 0.99, solid["divided"] - 0.01 * Vc, 0.0))
        reported = [float(v) for v in re.findall(r"cells clipped \((\S+) m3 of particles beyond eps_min\)", log)]
        check(np.abs(eps - expected).max() < 1e-12 and int(np.sum(raw < 0.99)) > 3,
              "clipped: eps_g = 0.99 in the %d cells packed beyond it, the others unchanged"
              % int(np.sum(raw < 0.99)))
        check(len(reported) > 0 and all(abs(v / beyond - 1) < 1e-10 for v in reported),
              "clipped: the particle volume beyond the bound is reported, %.6g m3 (constructed %.6g m3)"
              % (reported[-1] if reported else float("nan"), beyond))
        check_momentum(log, "divided, packed beyond the bound")
    else:
        check(False, "the clipped case ran")
    # An upper bound below 1 would put solids into every particle-free cell: refused
    open(cp, "w").write(re.sub(r"voidfractionBounds\s*\([^)]*\);", "voidfractionBounds (0.3 0.99);", props))
    p = subprocess.run(["./Allrun", "centre"], cwd=case)
    open(cp, "w").write(props)
    log = open(os.path.join(case, "log.bfbReactingDEMFoam.centre"), errors="replace").read()
    check(p.returncode != 0 and "FOAM FATAL IO ERROR" in log and "voidfractionBounds" in log
          and "upper one must be 1" in log,
          "voidfractionBounds (0.3 0.99): a FatalIOError naming the keyword and the allowed upper bound")
    finish()


if __name__ == "__main__":
    main()
