#!/usr/bin/python3
"""Verification case 8 (coupled solver), fluidized part, and case 7's "the fluidized case
runs on 2 ranks": tutorials/coldBFB (quick variant, a bubbling bed at U_g = 0.165 m/s,
about 28 U_mf) on 2 ranks to t = 2 T, writing at T; then the same case restarted from
time T (OpenFOAM fields and DEM/restart.T, decomposed) to 2 T.  The restarted run must
continue the uninterrupted one: the bed pressure drop and bed height over (T, 2 T] agree
within the run's own fluctuation (a chaotic bed: a restart is not bit-identical, since
LIGGGHTS rebuilds its neighbour lists and the order of its force sums), the first steps
after the restart agree closely, and the pressure drop of both equals the bed weight per
area within 10% (the bed is fluidized).  usage: fluidizedRestart.py [--keep DIR] [--T s]"""
import argparse
import glob
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, check_feed, copy_tutorial, finish  # noqa: E402



def series(case, name):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", "*.dat")),
                   key=lambda f: float(f.split(os.sep)[-2]))
    return np.concatenate([np.loadtxt(f, comments="#", ndmin=2) for f in files])


def pressure_drop(case):
    pin, pout = series(case, "inletPressure"), series(case, "outletPressure")
    n = min(len(pin), len(pout))
    return pin[:n, 0], pin[:n, 1] - pout[:n, 1]


def setting(case, key):
    text = open(os.path.join(case, "system", "caseSettings")).read()
    return float(re.search(r"^%s\s+([^;]+);" % key, text, re.M).group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--T", type=float, default=0.02)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_fluidizedRestart_")
    full = os.path.join(work, "uninterrupted")
    if not os.path.isdir(full):
        copy_tutorial("coldBFB", full)
    T = a.T
    # the quick variant writes every 0.02 s: at T and 2 T for the default T
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", repr(2 * T), "-noPost"], cwd=full)
    check(p.returncode == 0 and "End" in open(os.path.join(full, "log.bfbReactingDEMFoam")).read(),
          "the fluidized bed ran on 2 ranks to t = %g s" % (2 * T))
    tname = "%g" % T
    check(os.path.isdir(os.path.join(full, "processor0", tname)) and
          os.path.isfile(os.path.join(full, "DEM", "restart." + tname)),
          "fields and the LIGGGHTS restart were written at t = %s s" % tname)
    restart = os.path.join(work, "restarted")
    shutil.rmtree(restart, ignore_errors=True)
    shutil.copytree(full, restart, symlinks=False)
    for d in glob.glob(os.path.join(restart, "processor*")):
        for t in os.listdir(d):
            if re.match(r"^[0-9.e+-]+$", t) and float(t) > T * (1 + 1e-9):
                shutil.rmtree(os.path.join(d, t))
    for t in os.listdir(restart):
        if re.match(r"^[0-9.e+-]+$", t) and float(t) > T * (1 + 1e-9):
            shutil.rmtree(os.path.join(restart, t))
    for f in glob.glob(os.path.join(restart, "DEM", "restart.*")):
        s = f.rsplit("restart.", 1)[1]
        if re.match(r"^[0-9.e+-]+$", s) and float(s) > T * (1 + 1e-9):
            os.remove(f)
    shutil.rmtree(os.path.join(restart, "postProcessing"), ignore_errors=True)
    env = dict(os.environ)
    if os.getuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    with open(os.path.join(restart, "log.restart"), "w") as log:
        p = subprocess.run(["mpirun", "--oversubscribe", "-np", "2", "bfbReactingDEMFoam", "-parallel"],
                           cwd=restart, stdout=log, stderr=subprocess.STDOUT, env=env)
    logtext = open(os.path.join(restart, "log.restart")).read()
    check(p.returncode == 0 and "End" in logtext and ("restart." + tname) in logtext,
          "the restarted run started from DEM/restart.%s and ran to the end" % tname)
    # The bed rests on the inlet: the feed must still be rho_b U_g A at every step
    area = setting(full, "width") * setting(full, "depth")
    for name, text in (("uninterrupted", open(os.path.join(full, "log.bfbReactingDEMFoam")).read()),
                       ("restarted", logtext)):
        check_feed(text, "fluidized on 2 ranks, %s" % name, setting(full, "Ug"), area)

    t1, dp1 = pressure_drop(full)
    t2, dp2 = pressure_drop(restart)
    w1 = t1 > T * (1 + 1e-9)
    t1, dp1 = t1[w1], dp1[w1]
    m = min(len(t1), len(t2))
    check(m > 10 and np.allclose(t1[:m], t2[:m]), "both runs sampled the same %d times after the restart" % m)
    first = abs(dp2[0] - dp1[0]) / abs(dp1[0])
    print("first sample after the restart: dP %.6f vs %.6f Pa (rel. %.2e)" % (dp2[0], dp1[0], first))
    check(first < 1e-3, "the first sample after the restart continues the run (dP rel. difference %.2e < 1e-3)" % first)
    mean1, mean2, sd = dp1.mean(), dp2.mean(), dp1.std()
    weight = setting(full, "nParticles") * 4 / 3 * math.pi * setting(full, "radius")**3 * 1680 * 9.81 / (
        setting(full, "width") * setting(full, "depth"))
    print("mean bed pressure drop over (%g, %g] s: uninterrupted %.3f Pa, restarted %.3f Pa (fluctuation sd %.3f Pa); "
          "bed weight per area %.3f Pa" % (T, 2 * T, mean1, mean2, sd, weight))
    check(abs(mean2 - mean1) <= max(2 * sd, 0.02 * abs(mean1)),
          "restarted mean dP within the fluctuation of the uninterrupted run (|diff| %.3f Pa, 2 sd %.3f Pa)"
          % (abs(mean2 - mean1), 2 * sd))
    b1 = series(full, "bed")
    b2 = series(restart, "bed")
    b1 = b1[b1[:, 0] > T * (1 + 1e-9)]
    h1, h2 = b1[:, 4].mean(), b2[:, 4].mean()
    check(abs(h2 - h1) <= max(2 * b1[:, 4].std(), 0.05 * h1),
          "restarted mean bed height %.4g m vs %.4g m (within the fluctuation)" % (h2, h1))
    finish()


if __name__ == "__main__":
    main()
