#!/usr/bin/python3
"""Verification case 4 (thermochemistry): the reactor energy balance of the quick
methanation case (tutorials/methanationBFB, 2 ranks, a shortened run from the Ar-filled
start).  Per step the solver logs (energyBalance.H) the accumulation of the gas's
absolute enthalpy (sensible + formation, so that the heat of reaction is inside it) and
the particles' m c_p T, the net enthalpy outflow through the inlet and outlet, the heat
conducted in through the walls (and the inlet/outlet), and the radiation the particles
receive from their environment.  Summed over the run:
    inflow + reaction heat - outflow - wall heat = accumulation,
checked as |accumulation + net outflow - conduction in - radiation in| within 1% of the
heat of reaction released over the run (R1, R2 of the reactionRates function object
times the reaction enthalpies at 298 K from the case's thermo, which is what the fvOption
adds to the sensible enthalpy).  usage: methanationEnergyBalance.py [--keep DIR] [--endTime s]"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish  # noqa: E402

TUTORIAL = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "methanationBFB")
# Reaction enthalpies at 298.15 K, J/kmol (GRI-Mech 3.0 heats of formation, as in the
# thermo): R1 CO + 3 H2 -> CH4 + H2O, R2 CO + H2O -> CO2 + H2
DH1, DH2 = -206.1e6, -41.2e6


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--endTime", default="0.02")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_energyBalance_")
    case = os.path.join(work, "methanationBFB")
    if not os.path.isdir(case):
        shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
            "processor*", "[1-9]*", "0.[0-9]*", "postProcessing", "log.*", "time.*"))
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", a.endTime, "-noPost"], cwd=case)
    check(p.returncode == 0, "the quick methanation case ran (-endTime %s, 2 ranks)" % a.endTime)
    if p.returncode != 0:
        finish()
    A = O = C = R = 0.0
    n = 0
    pat = re.compile(r"^energy balance: .* accumulation (\S+) J, net outflow (\S+) J, "
                     r"conduction in (\S+) J, radiation in (\S+) J")
    for line in open(os.path.join(case, "log.bfbReactingDEMFoam")):
        m = pat.match(line)
        if m:
            a_, o_, c_, r_ = (float(v) for v in m.groups())
            A, O, C, R = A + a_, O + o_, C + c_, R + r_
            n += 1
    f = sorted(glob.glob(os.path.join(case, "postProcessing", "reactionRates", "*", "volFieldValue.dat")))[0]
    rates = np.loadtxt(f, comments="#")
    t = rates[:, 0]
    q = -(DH1 * rates[:, 1] + DH2 * rates[:, 2])   # W released
    Q = float(np.trapz(q, t)) + q[0] * t[0]
    I = A + O - C - R
    print("energy balance over %d steps: accumulation %.6e J, net outflow %.6e J, conduction in %.6e J, "
          "radiation in %.6e J; imbalance %.3e J; heat of reaction %.6e J" % (n, A, O, C, R, I, Q))
    check(n > 0 and Q > 0, "the log has %d energy balance lines and the reaction released %.3e J" % (n, Q))
    check(abs(I) <= 0.01 * Q, "inflow + reaction heat - outflow - wall heat = accumulation within 1%% of the "
          "reaction heat: imbalance %.3e J = %.3g%%" % (I, 100 * abs(I) / Q))
    finish()


if __name__ == "__main__":
    main()
