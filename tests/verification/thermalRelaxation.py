#!/usr/bin/python3
"""Verification case 3 (thermochemistry): gas-particle thermal relaxation, no reaction.

tutorials/verification/thermalRelaxation: a closed 1 mm box, 2 x 2 x 2 cells, one fixed
catalyst particle (0.125 mm, c_p 1000 J/(kg K)) per cell at 600 K, gas at 700 K at rest.
With Re_p = 0, Nu = 2 (Ranz-Marshall) and hA = 2 kappa pi d constant, every cell is the
two-temperature system
    C_g dT_g/dt = -hA (T_g - T_p),   C_p dT_p/dt = hA (T_g - T_p),
so T_g - T_p = dT0 exp(-lambda t), lambda = hA (1/C_g + 1/C_p), around the mixed
temperature T_eq = (C_g T_g0 + C_p T_p0)/(C_g + C_p).  Checks, at CFD steps of 2e-6 s
and 1e-5 s (lambda dt = 0.0048 and 0.024): both temperatures within 1% of dT0 of the
analytic solution at every step, and gas + particle energy conserved to 1e-10 relative.
usage: thermalRelaxation.py [--keep DIR]"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish, gas_properties  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "thermalRelaxation")
GAS = gas_properties(700.0)               # constant/gasProperties (./Allrun: the feed at 700 K)
CP_GAS, MU, PR = GAS.cp, GAS.mu, GAS.Pr
D, RHO_P, CP_P = 1.25e-4, 1680.0, 1000.0  # DEM/in.liggghts
NCELLS, TG0, TP0 = 8, 700.0, 600.0


def parse(log):
    steps, t = [], None
    mass = None
    for line in open(log):
        m = re.match(r"^Time = (\S+)", line)
        if m:
            t = float(m.group(1))
        m = re.match(r"^gas mass in the domain = (\S+) kg", line)
        if m and mass is None:
            mass = float(m.group(1))
        m = re.match(r"^min/max\(T\) = (\S+), (\S+)", line)
        if m:
            Tg = 0.5 * (float(m.group(1)) + float(m.group(2)))
        m = re.match(r"^energy balance: gas H (\S+) J, particles mcT (\S+) J, accumulation (\S+) J", line)
        if m and t is not None:
            steps.append((t, Tg, float(m.group(2)), float(m.group(1)), float(m.group(3))))
    return steps, mass


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_thermalRelaxation_")
    case = os.path.join(work, "thermalRelaxation")
    shutil.copytree(CASE, case, dirs_exist_ok=True)
    m_p = RHO_P * math.pi / 6 * D**3
    C_p = m_p * CP_P
    hA = 2.0 * (CP_GAS * MU / PR) * math.pi * D
    for dt in ("2e-6", "1e-5"):
        t0 = time.time()
        p = subprocess.run(["./Allrun", "-dt", dt], cwd=case)
        wall = time.time() - t0
        if p.returncode != 0:
            check(False, "dt=%s: the case ran" % dt)
            continue
        steps, mass = parse(os.path.join(case, "log.bfbReactingDEMFoam"))
        C_g = mass / NCELLS * CP_GAS
        lam = hA * (1 / C_g + 1 / C_p)
        T_eq = (C_g * TG0 + C_p * TP0) / (C_g + C_p)
        err_g = err_p = 0.0
        H0 = steps[0][2] + steps[0][3] - steps[0][4]
        drift = 0.0
        for t, Tg, Hp, Hg, _ in steps:
            dT = (TG0 - TP0) * math.exp(-lam * t)
            Tg_an = T_eq + C_p / (C_g + C_p) * dT
            Tp_an = T_eq - C_g / (C_g + C_p) * dT
            Tp = Hp / (NCELLS * C_p)
            err_g = max(err_g, abs(Tg - Tg_an) / (TG0 - TP0))
            err_p = max(err_p, abs(Tp - Tp_an) / (TG0 - TP0))
            drift = max(drift, abs(Hp + Hg - H0) / H0)
        print("dt = %s s (lambda dt = %.3g): %d steps, %.1f s wall; max error gas %.3g%%, particles %.3g%% "
              "of dT0; energy drift %.2e" % (dt, lam * float(dt), len(steps), wall, 100 * err_g, 100 * err_p, drift))
        check(err_g < 0.01, "dt=%s: gas temperature within 1%% of dT0 of the two-temperature solution (%.3g%%)"
              % (dt, 100 * err_g))
        check(err_p < 0.01, "dt=%s: particle temperature within 1%% of dT0 (%.3g%%)" % (dt, 100 * err_p))
        check(drift < 1e-10, "dt=%s: gas + particle energy conserved (relative drift %.2e < 1e-10)" % (dt, drift))
    finish()


if __name__ == "__main__":
    main()
