#!/usr/bin/python3
"""The methanation tutorial (tutorials/methanationBFB) beyond its base case: Table 3's
cases 2-7 selected with '-case N', and the heat modes switched off per case.

Each run is a short coupled run (2 ranks, -endTime 0.002 s = 100 CFD steps, -noPost) in
one copy of the tutorial, in the order that lets cases share a settled bed (1-5 have the
same particles; 6 and 7 settle their own).  Checked per case:
  - system/caseSettings, the expanded 0/U and 0/T (foamDictionary -expand) and
    <end>/particles.h5 carry the case's T0, U_g and d_p; the particle count is the one the
    case computes; particles start at T0; the outlet gas is at T0;
  - only a change of d_p settles a new bed.
Heat modes off (the edits README.md gives for a case of one's own):
  A. 'conduction no pgp no radiation no' in DEM/in.liggghts and 'Nusselt Gunn' in
     constant/couplingProperties: q_pp = q_pgp = q_rad = 0 exactly, q_gp finite; every
     particle's Nu_p is Gunn's correlation of its Re_p and eps_g for one Prandtl number per
     cell (Pr is a gas property), and not Ranz-Marshall's;
  B. gas-particle convection off ('heat no' in fix bfb/exchange, no heatTransfer): q_gp,
     Re_p, Nu_p = 0 exactly and the log's gas-particle heat is 0; the particle modes still
     work: sum q_pp and sum q_pgp vanish to round-off against their magnitudes.
usage: methanationCases.py [--keep DIR]"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, copy_tutorial, finish, gunn_cbrt_pr, one_prandtl_per_cell, ranz_marshall_cbrt_pr  # noqa: E402

END = "0.002"
# Table 3: T0 (K), U_g (m/s), d_p (m)
TABLE3 = {1: (673, 0.165, 1.25e-4), 2: (623, 0.165, 1.25e-4), 3: (723, 0.165, 1.25e-4),
          4: (673, 0.125, 1.25e-4), 5: (673, 0.205, 1.25e-4), 6: (673, 0.165, 1.0e-4),
          7: (673, 0.165, 1.5e-4)}
HEAT_LINE = re.compile(r"^fix\s+heat\s+all\s+heat/gran/bfb .*$", re.M)


def run(case, *args):
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", END, "-noPost"] + list(args), cwd=case,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(p.stdout, end="")
    ok = check(p.returncode == 0, "./Allrun %s ran" % " ".join(args))
    if not ok:
        for log in ("log.bfbReactingDEMFoam", "log.settle", "log.liggghts"):
            f = os.path.join(case, log)
            if os.path.exists(f):
                print("--- tail of %s" % log)
                print("".join(open(f, errors="replace").readlines()[-30:]))
    return ok, p.stdout


def settings(case):
    return {m.group(1): m.group(2) for m in
            re.finditer(r"^(\w+)\s+([^;]*);", open(os.path.join(case, "system", "caseSettings")).read(), re.M)}


def expanded(case, field):
    return subprocess.run(["foamDictionary", "-expand", os.path.join("0", field)], cwd=case,
                          stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout


def particles(case):
    f = os.path.join(case, END, "particles.h5")
    if not os.path.exists(f):
        check(False, "%s exists" % f)
        return None
    with h5py.File(f, "r") as h:
        return {k: h[k][()] for k in h}


def check_case(case, n, out, settled_expected):
    T0, Ug, dp = TABLE3[n]
    s = settings(case)
    check(float(s["T0"]) == T0 and float(s["Ug"]) == Ug and float(s["radius"]) == dp / 2,
          "case %d: system/caseSettings T0 %s K, Ug %s m/s, radius %s m (Table 3: %g, %g, %g/2)"
          % (n, s["T0"], s["Ug"], s["radius"], T0, Ug, dp))
    U = re.search(r"inlet\s*\{[^}]*value\s+uniform\s+\(\s*0\s+(\S+)\s+0\s*\)", expanded(case, "U"))
    T = expanded(case, "T")
    Ti = re.search(r"internalField\s+uniform\s+(\S+);", T)
    Tin = re.search(r"inlet\s*\{[^}]*value\s+uniform\s+(\S+);", T)
    check(U and float(U.group(1)) == Ug and Ti and float(Ti.group(1)) == T0 and Tin and float(Tin.group(1)) == T0,
          "case %d: 0/U inlet (0 %s 0), 0/T internal %s K and inlet %s K"
          % (n, U and U.group(1), Ti and Ti.group(1), Tin and Tin.group(1)))
    settled = "settling the bed" in out
    check(settled == settled_expected, "case %d: %s" % (n, "settled its own bed" if settled_expected
                                                        else "reused the settled bed (same particles)"))
    P = particles(case)
    if P is None:
        return
    N = len(P["id"])
    check(N == int(s["nParticles"]) and np.all(P["diameter"] == dp) and np.all(P["density"] == 1680.0),
          "case %d: %d particles (caseSettings %s), all d = %g m, rho 1680 kg/m3" % (n, N, s["nParticles"], dp))
    dT = np.abs(P["temperature"] - T0).max()
    check(dT < 0.5, "case %d: particles at T0 after %s s: max |T_p - T0| = %.3g K" % (n, END, dT))
    f = sorted(glob.glob(os.path.join(case, "postProcessing", "outletComposition", "*", "surfaceFieldValue.dat")))
    rows = np.loadtxt(f[-1], comments="#", ndmin=2)
    check(abs(rows[-1, -1] - T0) < 0.5, "case %d: outlet gas at %.3f K" % (n, rows[-1, -1]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_methanationCases_")
    case = os.path.join(work, "methanationBFB")
    if os.path.isdir(case):
        shutil.rmtree(case)
    copy_tutorial("methanationBFB", case)
    dem = os.path.join(case, "DEM", "in.liggghts")
    cp = os.path.join(case, "constant", "couplingProperties")
    dem_orig, cp_orig = open(dem).read(), open(cp).read()
    heat_line = HEAT_LINE.search(dem_orig).group(0)

    # A. convection only, Gunn
    open(dem, "w").write(dem_orig.replace(heat_line, "fix             heat all heat/gran/bfb initial_temperature "
                                          "${T0} conduction no pgp no radiation no every ${heatEvery}"))
    open(cp, "w").write(cp_orig.replace("Nusselt RanzMarshall;", "Nusselt Gunn;"))
    ok, out = run(case, "-case", "1")
    P = particles(case) if ok else None
    # -postOnly takes the case as it ran: another -case is a named error and leaves the
    # mesh and the settled bed alone (they used to be invalidated by the rewritten settings)
    p = subprocess.run(["./Allrun", "-postOnly", "-case", "6"], cwd=case, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    check(p.returncode != 0 and "the case ran with T0 673 K, U_g 0.165 m/s, d_p 0.000125 m" in p.stdout
          and os.path.isfile(os.path.join(case, "constant", "polyMesh", "owner"))
          and os.path.isfile(os.path.join(case, "DEM", "restart.settled")),
          "-postOnly -case 6 on a case 1 run: a named error, mesh and settled bed kept: %s" % p.stdout.strip()[-300:])
    if P is not None:
        zero = all(np.all(P[q] == 0.0) for q in ("q_pp", "q_pgp", "q_rad"))
        check(zero and np.all(np.isfinite(P["q_gp"])) and np.abs(P["q_gp"]).max() > 0,
              "A (convection only): q_pp = q_pgp = q_rad = 0 exactly; max |q_gp| = %.3g W" % np.abs(P["q_gp"]).max())
        g, ng, pr = one_prandtl_per_cell(P, gunn_cbrt_pr)
        r, _, _ = one_prandtl_per_cell(P, ranz_marshall_cbrt_pr)
        print("A: within 1%% of their cell's Pr: %.0f%% of %d particles for Gunn, %.0f%% for Ranz-Marshall; Gunn's Pr %.4f .. %.4f"
              % (100 * g, ng, 100 * r, pr[0], pr[1]))
        check(ng >= 10 and g >= 0.8 and r <= 0.2 and 0.2 < pr[0] and pr[1] < 1.0,
              "A: Nu_p is Gunn's correlation (within 1%% of one Pr per cell: %.0f%% of %d particles; Ranz-Marshall's: %.0f%%), "
              "Pr %.3f .. %.3f" % (100 * g, ng, 100 * r, pr[0], pr[1]))

    # B. no gas-particle convection; the particle modes on.  The in-cell chemistry's
    # 'temperature coupled' needs the exchange's particle fields: the gas alone here
    fv = os.path.join(case, "constant", "fvOptions")
    fv_orig = open(fv).read()
    open(dem, "w").write(dem_orig.replace("bfb/exchange momentum yes heat yes", "bfb/exchange momentum yes heat no"))
    open(cp, "w").write(re.sub(r"\nheatTransfer[^\n]*", "", cp_orig))
    open(fv, "w").write(re.sub(r"\n(\s*temperature\s+)coupled;", r"\n\g<1>adiabatic;", fv_orig))
    ok, out = run(case, "-case", "1")
    P = particles(case) if ok else None
    if P is not None:
        zero = all(np.all(P[q] == 0.0) for q in ("q_gp", "Re_p", "Nu_p"))
        check(zero, "B (convection off): q_gp = Re_p = Nu_p = 0 exactly")
        log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
        gp = [float(v) for v in re.findall(r"gas-particle heat (\S+) J", log)]
        check(len(gp) > 0 and all(v == 0.0 for v in gp), "B: the gas receives no particle heat (%d steps)" % len(gp))
        for q in ("q_pp", "q_pgp"):
            total, scale = abs(P[q].sum()), np.abs(P[q]).sum()
            check(scale > 0 and total <= 1e-12 * scale,
                  "B: sum %s = %.3g W against sum |%s| = %.3g W" % (q, total, q, scale))
        check(np.abs(P["q_rad"]).max() > 0 and np.all(np.isfinite(P["q_rad"])),
              "B: radiation on, max |q_rad| = %.3g W" % np.abs(P["q_rad"]).max())
    open(dem, "w").write(dem_orig)
    open(cp, "w").write(cp_orig)
    open(fv, "w").write(fv_orig)

    # Table 3 cases 2..7 (1 is the main job and the energy balance test)
    for n, settles in ((2, False), (3, False), (4, False), (5, False), (6, True), (7, True)):
        ok, out = run(case, "-case", str(n))
        if ok:
            check_case(case, n, out, settles)
    finish()


if __name__ == "__main__":
    main()
