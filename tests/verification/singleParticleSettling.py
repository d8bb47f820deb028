#!/usr/bin/python3
"""Verification case 1: a single particle settling in the paper's feed gas at 673 K.

Runs tutorials/verification/singleParticleSettling with bfbReactingDEMFoam and checks
the particle against the Gidaspow drag law (dilute branch, NOTES.md), the ODE solved here:
    m dv/dt = -(m - rho_g V_p) g + K(eps, |v|) (0 - v),
    K = 3/4 C_d rho_g |v| eps^-1.65 V_p / d,  C_d = 24/Re (1 + 0.15 Re^0.687),
    Re = eps rho_g d |v| / mu,
with eps the gas fraction of the particle's cell (1 - V_p/V_c).  K is bfb_drag's (the one
definition of the law, checked against hand values by coupling_drag; here through ctypes),
rho_g and mu those of constant/gasProperties (bfbChem transport: the feed at 673 K), so
the reference follows the gas: a terminal velocity of about 0.4 m/s.
usage: singleParticleSettling.py [--keep DIR]
       singleParticleSettling.py --stiff [--keep DIR]
--stiff: verification case 6, a 20 um particle with the CFD and DEM steps 100 times
its response time: the exact (Langevin) exchange is stable and reaches the terminal
velocity; the explicit drag force ('integrator explicit') blows up."""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import CATALYST, FEED_GAS, check, drag_K, finish  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "singleParticleSettling")
MU, RHO_P, G = FEED_GAS.mu, CATALYST.rho, 9.81
D = CATALYST.d
RHO_G = FEED_GAS.rho
VP = math.pi / 6 * D**3
MP = RHO_P * VP
EPS = 1.0 - VP / (5e-3) ** 3          # one particle in a 5 mm cell
def K_gidaspow(speed):
    return drag_K("Gidaspow", EPS, RHO_G, MU, D, speed)


def edit(path, old, new):
    text = open(path).read()
    assert old in text, (path, old)
    open(path, "w").write(text.replace(old, new))


def stiff(a):
    """20 um: tau = rho_p d^2/(18 mu) ~ 1.4 ms; CFD step = DEM step = 100 tau."""
    global D, VP, MP, EPS
    D = 2e-5
    VP = math.pi / 6 * D**3
    MP = RHO_P * VP
    EPS = 1.0 - VP / (5e-3) ** 3
    weight = (MP - RHO_G * VP) * G
    v_t = brentq(lambda s: K_gidaspow(s) * s - weight, 1e-9, 10.0)
    tau = MP / K_gidaspow(v_t)
    dt = 100 * tau
    results = {}
    for integrator in ("exact", "explicit"):
        work = tempfile.mkdtemp(prefix="bfb_stiff_", dir=a.keep)
        case = os.path.join(work, "singleParticleSettling")
        shutil.copytree(CASE, case)
        subprocess.run(["./Allclean"], cwd=case, check=True)
        edit(os.path.join(case, "DEM", "in.init"), "diameter 1.25e-4", "diameter %.17g" % D)
        edit(os.path.join(case, "DEM", "in.liggghts"), "timestep        1e-5", "timestep        %.17g" % dt)
        # The explicit force needs LIGGGHTS's own integrator; the exact exchange is one.
        edit(os.path.join(case, "DEM", "in.liggghts"), "fix             exchange all bfb/exchange",
             ("fix             integrate all nve/sphere\n" if integrator == "explicit" else "")
             + "fix             exchange all bfb/exchange integrator %s" % integrator)
        edit(os.path.join(case, "DEM", "in.liggghts"), 'print 10 "', 'print 1 "')
        edit(os.path.join(case, "system", "controlDict"), "deltaT          1e-4;", "deltaT          %.17g;" % dt)
        edit(os.path.join(case, "system", "controlDict"), "endTime         0.4;", "endTime         %.17g;" % (30 * dt))
        edit(os.path.join(case, "system", "controlDict"), "writeInterval   0.1;", "writeInterval   %.17g;" % (30 * dt))
        p = subprocess.run(["./Allrun"], cwd=case)
        traj = os.path.join(case, "DEM", "trajectory.txt")
        d = np.atleast_2d(np.loadtxt(traj)) if os.path.exists(traj) and os.path.getsize(traj) else np.zeros((0, 3))
        results[integrator] = (p.returncode, d)
        if not a.keep:
            shutil.rmtree(work)
    rc, d = results["exact"]
    ok = rc == 0 and len(d) == 30 and np.all(np.isfinite(d))
    err = abs(-d[-1, 2] / v_t - 1) if ok else float("inf")
    check(ok and err < 0.01, "stiff, exact exchange, dt = 100 tau = %.3g s: stable, terminal velocity %.5g m/s "
          "vs %.5g m/s, error %.2f%% (< 1%%)" % (dt, -d[-1, 2] if ok else float("nan"), v_t, 100 * err))
    rc, d = results["explicit"]
    blew_up = rc != 0 or len(d) == 0 or not np.all(np.isfinite(d)) or np.max(np.abs(d[:, 2])) > 100 * v_t
    check(blew_up, "stiff, explicit drag force at dt = 100 tau: blows up (max |v| = %.3g m/s, %d steps, exit %d)"
          % (np.max(np.abs(d[:, 2])) if len(d) else float("nan"), len(d), rc))
    finish()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--stiff", action="store_true")
    a = ap.parse_args()
    if a.stiff:
        stiff(a)
    work = a.keep or tempfile.mkdtemp(prefix="bfb_settling_")
    case = os.path.join(work, "singleParticleSettling")
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(CASE, case)
    subprocess.run(["./Allclean"], cwd=case, check=True)
    p = subprocess.run(["./Allrun"], cwd=case)
    if p.returncode != 0:
        print(open(os.path.join(case, "log.bfbReactingDEMFoam")).read()[-3000:])
        raise SystemExit("FAIL: the case did not run")
    d = np.loadtxt(os.path.join(case, "DEM", "trajectory.txt"))
    t, vy = d[:, 0], d[:, 2]

    weight = (MP - RHO_G * VP) * G
    v_t = brentq(lambda s: K_gidaspow(s) * s - weight, 1e-6, 10.0)
    ode = solve_ivp(lambda tt, v: [(-weight + K_gidaspow(abs(v[0])) * (-v[0])) / MP],
                    (0, t[-1]), [0.0], t_eval=t, rtol=1e-10, atol=1e-14)
    v_ode = ode.y[0]
    err_terminal = abs(-vy[-1] / v_t - 1)
    check(err_terminal < 0.01, "terminal velocity %.5f m/s vs %.5f m/s from the drag law, error %.2f%% (< 1%%)"
          % (-vy[-1], v_t, 100 * err_terminal))
    err_transient = np.max(np.abs(vy - v_ode)) / v_t
    check(err_transient < 0.01, "transient: max |v - v_ODE| / v_t = %.2f%% over %.2f s (< 1%%)"
          % (100 * err_transient, t[-1]))
    # Conservation, every coupling step (verification case 4): the momentum the gas
    # received (at the velocity the particles saw) is minus the particles' impulse;
    # the gas mass balance closes.
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    vec = r"\(([-0-9.e+]+) ([-0-9.e+]+) ([-0-9.e+]+)\)"
    pairs = re.findall("particles received " + vec + " N s, gas received " + vec, log)
    mism = [np.linalg.norm(np.add(list(map(float, q[:3])), list(map(float, q[3:])))) /
            max(np.linalg.norm(list(map(float, q[:3]))), 1e-300) for q in pairs[1:]]
    check(len(mism) > 1000 and max(mism) < 1e-12,
          "momentum: gas source = -particle impulse every step, worst relative mismatch %.1e over %d steps (< 1e-12)"
          % (max(mism), len(mism)))
    imb = [abs(float(x)) for x in re.findall(r"imbalance/mass ([-0-9.e+]+)", log)]
    check(len(imb) > 1000 and max(imb) < 1e-6,
          "gas mass balance (in - out - accumulation)/mass, worst step %.1e (< 1e-6)" % max(imb))

    tau = MP / K_gidaspow(v_t)
    check(t[-1] > 4 * tau, "ran %.1f response times (tau = %.4f s)" % (t[-1] / tau, tau))
    # Restart from the write time 0.2 s: the particle continues as if never stopped
    # (fields are written with 17 digits: doubles round-trip exactly).
    v_whole = vy[-1]
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read()
    for d in os.listdir(case):
        if d in ("0.3", "0.4"):
            shutil.rmtree(os.path.join(case, d))
    open(cd, "w").write(text.replace("startFrom       startTime;", "startFrom       latestTime;"))
    subprocess.run("rm -f DEM/trajectory.txt && bfbReactingDEMFoam > log.restart 2>&1", cwd=case, shell=True, check=True)
    open(cd, "w").write(text)
    d2 = np.loadtxt(os.path.join(case, "DEM", "trajectory.txt"))
    rel = abs(d2[-1, 2] / v_whole - 1)
    # LIGGGHTS counts its time from the restart: the rows are the second half's.
    check(len(d2) == len(t) // 2 and rel < 1e-6,
          "restart from 0.2 s: velocity at %.2f s as uninterrupted, relative difference %.1e (< 1e-6)"
          % (t[-1], rel))
    if not a.keep:
        shutil.rmtree(work)
    finish()


if __name__ == "__main__":
    main()
