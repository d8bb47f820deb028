#!/usr/bin/python3
"""The front/back wall sink (fvOption frontBackWallHeat) on a gas at rest.

tutorials/verification/frontBackWalls: a closed 1 x 1 mm layer, 0.5 mm deep, 2 x 2 x 1
cells (front and back `empty`, the side walls adiabatic), one fixed particle per cell
that exchanges no heat; a gas of constant c_p and transport (kappa = mu c_p/Pr) at
683 K, the front and back at T_w = 673 K.  The only heat is the sink
S = h_v (T_w - T), h_v = Nu kappa/D^2, so the gas (mass m, volume V) relaxes as
    T - T_w = (T0 - T_w) exp(-k t),   k = h_v V/(m c_p),
and the solver's implicit Euler step as (T - T_w)_{n+1} = (T - T_w)_n/(1 + k dt).
Checks, for slotFlow (Nu 7.54, the mesh's depth), halfDepthConduction (Nu 4) and slotFlow
with Nusselt 12 and a given depth of 1 mm:
  - the gas temperature at every step equals the implicit Euler recursion (1e-9 of dT0);
  - the decay rate fitted to ln(T - T_w) is k within 1% (the step's own error k dt/2
    is 0.4% at dt = 2e-6 s);
  - the log's energy budget: the front/back heat over the run equals m c_p (T_end - T0)
    (1e-9), and both balances close every step (1e-9 of the wall heat);
and that `active no` is adiabatic (T stays at T0 exactly), and that wrong settings stop
the run with the file, keyword and allowed values.
usage: frontBackWalls.py [--keep DIR]"""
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
from bfbtest import check, finish, gas_properties, solver_log_lines  # noqa: E402

CASE = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "verification", "frontBackWalls")
GAS = gas_properties(673.0)                # constant/gasProperties (./Allrun: the feed at 673 K)
CP = GAS.cp
KAPPA = GAS.mu * GAS.cp / GAS.Pr           # constTransport: kappa = mu c_p/Pr
V_TOTAL = 1e-3 * 1e-3 * 0.5e-3             # m3, system/blockMeshDict
DEPTH = 0.5e-3
T0, TW = 683.0, 673.0                      # 0/T, constant/fvOptions.orig
DT, END = 1e-6, 1e-3                       # k DT ~ 1%: the fitted rate is k within 1%


def options(body):
    return ("FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }\n"
            "frontBackWalls\n{\n    type frontBackWallHeat;\n    selectionMode all;\n%s}\n" % body)


def parse(log):
    """Per step: (t, T mean, T spread, heat to the front/back W, budget imbalance W, balance
    imbalance J); the gas mass; the log text."""
    steps, imb_J, mass = [], None, None
    text = open(log, errors="replace").read()
    for t, a, b, line in solver_log_lines(text):
        m = re.match(r"^gas mass in the domain = (\S+) kg", line)
        if m and mass is None:
            mass = float(m.group(1))
        m = re.match(r"^energy balance: .* imbalance (\S+) J", line)
        if m:
            imb_J = float(m.group(1))
        m = re.match(r"^energy budget: .* front/back (\S+) W\), .* imbalance (\S+) W", line)
        if m:
            steps.append((t, 0.5 * (a + b), b - a, float(m.group(1)), float(m.group(2)), imb_J))
    return steps, mass, text


def run(case, fv):
    with open(os.path.join(case, "constant", "fvOptions.test"), "w") as f:
        f.write(fv)
    p = subprocess.run(["./Allrun", "-dt", repr(DT), "-endTime", repr(END), "-fvOptions",
                        "constant/fvOptions.test"], cwd=case)
    return p.returncode, parse(os.path.join(case, "log.bfbReactingDEMFoam"))


def relaxation(case, tag, body, Nu, depth):
    rc, (steps, mass, text) = run(case, options(body))
    if not check(rc == 0 and "End" in text and len(steps) == round(END / DT) and mass,
                 "%s: the case ran, %d energy-budget lines" % (tag, len(steps))):
        return
    hv = Nu * KAPPA / depth**2
    k = hv * V_TOTAL / (mass * CP)
    t = np.array([s[0] for s in steps])
    T = np.array([s[1] for s in steps])
    e_pred = (T0 - TW) / (1 + k * DT) ** np.arange(1, len(t) + 1)
    err = np.abs(T - TW - e_pred).max() / (T0 - TW)
    spread = max(s[2] for s in steps)
    check(err < 1e-9 and spread < 1e-9,
          "%s: h_v = %.4g W/(m3 K) (Nu %g, kappa %.5g W/(m K), depth %g m), k = %.5g 1/s: T at every step = "
          "the implicit Euler recursion to %.1e of dT0 (uniform to %.1e K)" % (tag, hv, Nu, KAPPA, depth, k, err, spread))
    sel = T - TW > 1e-3 * (T0 - TW)
    rate = -np.polyfit(t[sel], np.log(T[sel] - TW), 1)[0]
    check(abs(rate / k - 1) < 0.01, "%s: fitted decay rate %.5g 1/s = k (1 + %.2e); %.2f time constants run"
          % (tag, rate, rate / k - 1, k * END))
    Qw = DT * sum(s[3] for s in steps)
    dH = mass * CP * (T0 - T[-1])
    worst = max(max(abs(s[4]) * DT, abs(s[5])) for s in steps) / (mass * CP * (T0 - TW) / len(steps))
    check(abs(Qw / dH - 1) < 1e-9 and worst < 1e-9,
          "%s: heat to the front/back %.6e J = m c_p (T0 - T_end) %.6e J (%.1e); both balances close every "
          "step to %.1e of the mean wall heat" % (tag, Qw, dH, Qw / dH - 1, worst))
    return rate


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_frontBackWalls_")
    case = os.path.join(work, "frontBackWalls")
    shutil.copytree(CASE, case, dirs_exist_ok=True)

    relaxation(case, "slotFlow", "    wallTemperature %g;\n" % TW, 7.54, DEPTH)
    relaxation(case, "halfDepthConduction",
                    "    wallTemperature %g;\n    heatTransfer halfDepthConduction;\n" % TW, 4.0, DEPTH)
    relaxation(case, "slotFlow Nu 12, depth 1 mm",
               "    wallTemperature %g;\n    heatTransfer slotFlow;\n    Nusselt 12;\n    depth 1e-3;\n" % TW,
               12.0, 1e-3)

    # Switched off: adiabatic front and back, as without the option
    rc, (steps, _, text) = run(case, options("    active no;\n    wallTemperature %g;\n" % TW))
    drift = max((abs(s[1] - T0) for s in steps), default=1.0)
    check(rc == 0 and len(steps) == round(END / DT) and drift < 1e-9 and all(s[3] == 0 for s in steps),
          "active no: adiabatic, T stays at %g K (max drift %.1e K), no front/back heat" % (T0, drift))

    # Wrong settings: a FatalIOError naming the file, the keyword and what is allowed
    for tag, body, words in [
            ("unknown heatTransfer", "    wallTemperature 673;\n    heatTransfer slot;\n",
             ["fvOptions", "heatTransfer", "halfDepthConduction", "slotFlow"]),
            ("no wallTemperature", "    heatTransfer slotFlow;\n", ["fvOptions", "wallTemperature"]),
            ("Nusselt with halfDepthConduction",
             "    wallTemperature 673;\n    heatTransfer halfDepthConduction;\n    Nusselt 7.54;\n",
             ["fvOptions", "Nusselt", "slotFlow"]),
            ("negative depth", "    wallTemperature 673;\n    depth -1e-3;\n", ["fvOptions", "depth"])]:
        rc, (_, _, text) = run(case, options(body))
        fatal = text[text.find("FOAM FATAL"):]
        check(rc != 0 and "FOAM FATAL IO ERROR" in text and all(w in fatal for w in words),
              "%s: the run stops with a FatalIOError naming %s" % (tag, ", ".join(words)))
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
