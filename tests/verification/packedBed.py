#!/usr/bin/python3
"""Verification case 2: gas through a packed bed held fixed, below U_mf.

Runs tutorials/verification/packedBed (a random bed settled by LIGGGHTS, periodic
sideways) at several superficial velocities with bfbReactingDEMFoam, and compares the
pressure gradient inside the bed with Ergun's equation (Ergun 1952),
    dP/L = 150 mu U (1-eps)^2/(eps^3 d^2) + 1.75 rho U^2 (1-eps)/(eps^3 d),
at the bed voidage measured in the run (the gas fraction of the cells between the two
pressure rows).  The bed rests on the inlet face (the distributor), as in the
tutorials; at every CFD step of every run the inlet mass flow must be rho_b U A (the
feed enters from a particle-free plenum: gas fraction 1 on the inlet faces, whatever
the first cell row holds).  usage: packedBed.py [--keep DIR]"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import (CATALYST, FEED_GAS, check, check_feed, check_momentum, ergun_gradient, finish,  # noqa: E402
                     read_scalar_field)

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "packedBed")
NX, NY, NZ, DY = 2, 16, 2, 0.5e-3
ROWS = (1, 4)   # pressure rows: centres at 0.75 and 2.25 mm, inside the bed (0 .. ~3.2 mm)
AREA = 1e-6     # m2, the inlet (1 x 1 mm)
def rows(field):
    # blockMesh order: x fastest, then y, then z
    return field.reshape(NZ, NY, NX).mean(axis=(0, 2))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_packedBed_")
    case = os.path.join(work, "packedBed")
    # A kept case keeps its settled bed (DEM/restart.settled); the rest is refreshed.
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    for U in (0.001, 0.002, 0.004):
        p = subprocess.run(["./Allrun", "-U", str(U)], cwd=case)
        if p.returncode != 0:
            raise SystemExit("FAIL: the case did not run at U = %g m/s" % U)
        check_feed(open(os.path.join(case, "log.bfbReactingDEMFoam.U%s" % U)).read(),
                   "U=%g m/s, serial" % U, U, AREA, FEED_GAS.M)
        times = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and d != "0"), key=float)
        last, before = times[-1], times[-2]
        p_last = rows(read_scalar_field(os.path.join(case, last, "p"), NX * NY * NZ))
        p_before = rows(read_scalar_field(os.path.join(case, before, "p")))
        eps = rows(read_scalar_field(os.path.join(case, last, "voidfraction")))
        j0, j1 = ROWS
        dpdl = (p_last[j0] - p_last[j1]) / ((j1 - j0) * DY)
        dpdl_before = (p_before[j0] - p_before[j1]) / ((j1 - j0) * DY)
        # voidage of the gas between the two rows' centres
        eps_bed = (0.5 * eps[j0] + eps[j0 + 1:j1].sum() + 0.5 * eps[j1]) / (j1 - j0)
        ref = ergun_gradient(U, eps_bed)
        check(abs(dpdl / dpdl_before - 1) < 1e-3, "U=%g: steady (dP/L changed %.1e between t=%s and %s)"
              % (U, abs(dpdl / dpdl_before - 1), before, last))
        check(abs(dpdl / ref - 1) < 0.05, "U=%g m/s: dP/L = %.1f Pa/m vs Ergun %.1f Pa/m at eps = %.4f, error %.2f%% (< 5%%)"
              % (U, dpdl, ref, eps_bed, 100 * (dpdl / ref - 1)))
        if U == 0.002:
            serial_dp, serial_eps = p_last[j0] - p_last[j1], eps

    # The 'divided' voidage model (particle volume split over the cells it overlaps)
    cp = os.path.join(case, "constant", "couplingProperties")
    props = open(cp).read()
    open(cp, "w").write(props.replace("voidage         centre;", "voidage         divided;"))
    subprocess.run(["./Allrun", "-U", "0.002"], cwd=case, check=True)
    open(cp, "w").write(props)
    # the divided model assembles the exchange and hands over the pressure force with the
    # weights of its voidage: momentum is conserved to round-off
    check_momentum(open(os.path.join(case, "log.bfbReactingDEMFoam.U0.002")).read(), "voidage divided")
    last = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and d != "0"), key=float)[-1]
    p_div = rows(read_scalar_field(os.path.join(case, last, "p"), NX * NY * NZ))
    eps_div = rows(read_scalar_field(os.path.join(case, last, "voidfraction")))
    j0, j1 = ROWS
    dpdl = (p_div[j0] - p_div[j1]) / ((j1 - j0) * DY)
    eps_bed = (0.5 * eps_div[j0] + eps_div[j0 + 1:j1].sum() + 0.5 * eps_div[j1]) / (j1 - j0)
    ref = ergun_gradient(0.002, eps_bed)
    check(abs(dpdl / ref - 1) < 0.05, "voidage divided, U=0.002 m/s: dP/L = %.1f Pa/m vs Ergun %.1f Pa/m at "
          "eps = %.4f, error %.2f%% (< 5%%)" % (dpdl, ref, eps_bed, 100 * (dpdl / ref - 1)))

    # The same bed on 2 ranks (gas decomposed across the bed, LIGGGHTS on the same
    # ranks): the pressure drop equals the serial one.
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 2 1); }\n")
    subprocess.run(["./Allrun", "-U", "0.002", "-np", "2"], cwd=case, env=env, check=True)
    check_feed(open(os.path.join(case, "log.bfbReactingDEMFoam.U0.002.np2")).read(),
               "U=0.002 m/s, 2 ranks", 0.002, AREA, FEED_GAS.M)
    last = sorted((d for d in os.listdir(case) if re.match(r"^[0-9.]+$", d) and d != "0"), key=float)[-1]
    p_par = rows(read_scalar_field(os.path.join(case, last, "p"), NX * NY * NZ))
    eps_par = rows(read_scalar_field(os.path.join(case, last, "voidfraction")))
    j0, j1 = ROWS
    rel = abs((p_par[j0] - p_par[j1]) / serial_dp - 1)
    check(rel < 1e-6 and np.max(np.abs(eps_par - serial_eps)) < 1e-12,
          "2 ranks: bed pressure drop equals the serial one, relative difference %.1e (< 1e-6)" % rel)

    # Restart: stop at a write time, restart from it; the same pressure drop.
    subprocess.run(["./Allrun", "-U", "0.002"], cwd=case, check=True)
    dp_whole = rows(read_scalar_field(os.path.join(case, last, "p"), NX * NY * NZ))
    dp_whole = dp_whole[j0] - dp_whole[j1]
    shutil.rmtree(os.path.join(case, last))
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    open(cd, "w").write(text.replace("startFrom       startTime;", "startFrom       latestTime;"))
    p = subprocess.run("bfbReactingDEMFoam > log.restart 2>&1", cwd=case, shell=True)
    open(cd, "w").write(text)
    p_restart = rows(read_scalar_field(os.path.join(case, last, "p"), NX * NY * NZ))
    rel = abs((p_restart[j0] - p_restart[j1]) / dp_whole - 1)
    check(p.returncode == 0 and rel < 1e-10,
          "restart from a write time: bed pressure drop as uninterrupted, relative difference %.1e (< 1e-10)" % rel)

    if not a.keep:
        shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
