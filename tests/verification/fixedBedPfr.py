#!/usr/bin/python3
"""Verification case 2 (thermochemistry) in the coupled solver: an isothermal fixed
catalyst bed with plug-like flow (tutorials/verification/fixedBedPfr: a 1-D channel,
160 cells of 0.25 mm, a 20 mm bed of 0.125 mm catalyst spheres held fixed by LIGGGHTS,
eps_g = 0.935, feed CO:H2:Ar = 0.2:0.6:0.2 at 673 K and 5 m/s; species on, energy off).
At steady state the outlet mole fractions of CH4 and CO must match `bfbChem pfr` at the
same W/F within 2% (relative), with W = sum of rho_p (1 - eps_g) V over the cells (the
catalyst the reaction source sees) and F the molar feed flow through the inlet.
usage: fixedBedPfr.py [--keep DIR]"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish, read_scalar_field  # noqa: E402
from foamthermo import SPECIES, molar_masses  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "fixedBedPfr")
NCELLS, CELL_VOLUME, RHO_P = 160, 0.5e-3 * 0.25e-3 * 0.5e-3, 1680.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_fixedBedPfr_")
    case = os.path.join(work, "fixedBedPfr")
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    p = subprocess.run(["./Allrun"], cwd=case)
    check(p.returncode == 0, "the case ran")
    if p.returncode != 0:
        finish()
    M = molar_masses(os.path.join(case, "constant"))
    rows = np.loadtxt(glob.glob(os.path.join(case, "postProcessing", "outletComposition", "*",
                                             "surfaceFieldValue.dat"))[0], comments="#")
    Y, Yprev = rows[-1, 1:7], rows[-6, 1:7]
    check(np.abs(Y - Yprev).max() < 1e-9, "steady at the end (max |dY| %.1e over the last 50 steps)"
          % np.abs(Y - Yprev).max())
    n = Y / np.array([M[s] for s in SPECIES])
    X = n / n.sum()
    eps = read_scalar_field(os.path.join(case, "0.03", "voidfraction"), NCELLS)
    W = (RHO_P * (1 - eps) * CELL_VOLUME).sum()
    phi = open(os.path.join(case, "0.03", "phi")).read()
    mass_in = -float(re.search(r"inlet\s*\{[^}]*value\s+uniform\s+([0-9.eE+-]+);", phi).group(1))
    Yf = {"CO": 0.378488, "H2": 0.0817182, "AR": 0.5397938}
    F = mass_in * sum(Yf[s] / M[s] for s in Yf)
    out = subprocess.run(["bfbChem", "pfr", "-T", "673", "-p", "101325", "-X", "CO=0.2,H2=0.6,Ar=0.2",
                          "--W-over-F", repr(W / F), "--json"], capture_output=True, text=True, check=True)
    ref = json.loads(out.stdout)
    get = lambda sp: float(ref["Ar" if sp == "AR" else sp])
    print("W/F = %.6g kg_cat s/mol (W %.4g kg, F %.4g mol/s); outlet X: %s" % (
        W / F, W, F, " ".join("%s %.6f" % (s, x) for s, x in zip(SPECIES, X))))
    print("bfbChem pfr: %s" % out.stdout.strip())
    for k, sp in ((2, "CH4"), (0, "CO")):
        err = X[k] / get(sp) - 1
        check(abs(err) < 0.02, "outlet X_%s %.6f vs bfbChem pfr %.6f: %+.3f%% (< 2%%)" % (sp, X[k], get(sp), 100 * err))
    finish()


if __name__ == "__main__":
    main()
