#!/usr/bin/python3
"""Verification case 4 (thermochemistry): the reactor energy balance of the quick
methanation case (tutorials/methanationBFB, 2 ranks, a shortened run from the Ar-filled
start).  Per step the solver logs (energyBalance.H) the accumulation of the gas's
absolute enthalpy (sensible + formation, so that the heat of reaction is inside it) and
the particles' m c_p T, the net enthalpy outflow through the inlet and outlet, the heat
conducted in through the walls (and the inlet/outlet), the radiation the particles
receive from their environment and the heat of the front/back walls (fvOption
frontBackWallHeat, on in the tutorial).  Summed over the run:
    inflow + reaction heat - outflow - wall heat = accumulation,
checked as |accumulation + net outflow - conduction in - radiation in - sources in| within
1% of the heat of reaction released over the run (R1, R2 of the reactionRates function
object times the reaction enthalpies at 298 K from the case's thermo, which is what the
fvOption adds to the sensible enthalpy).  The log's sensible 'energy budget' gives the
same reaction heat (1%: the rates are sampled every 5 steps) and closes with the front/back heat (1%), which takes a
share of the reaction heat.
The same run goes through the tutorial's post-processing and its outputs are checked:
outletComposition (every specie, mass fractions summing to 1), reactionRates,
bedTemperature, methanation_summary.txt, methanation.png, the bubble analysis, and
<end>/particles.h5 (all particles, Ranz-Marshall's Nu_p: one Prandtl number per cell).
usage: methanationEnergyBalance.py [--keep DIR] [--endTime s]"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import h5py  # noqa: E402
from bfbtest import check, copy_tutorial, finish, one_prandtl_per_cell, ranz_marshall_cbrt_pr  # noqa: E402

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
        copy_tutorial("methanationBFB", case)
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", a.endTime], cwd=case)
    check(p.returncode == 0, "the quick methanation case ran with its post-processing (-endTime %s, 2 ranks)"
          % a.endTime)
    if p.returncode != 0:
        finish()
    A = O = C = R = S = 0.0
    n = 0
    pat = re.compile(r"^energy balance: .* accumulation (\S+) J, net outflow (\S+) J, "
                     r"conduction in (\S+) J, radiation in (\S+) J, sources in (\S+) J")
    for line in open(os.path.join(case, "log.bfbReactingDEMFoam")):
        m = pat.match(line)
        if m:
            a_, o_, c_, r_, s_ = (float(v) for v in m.groups())
            A, O, C, R, S = A + a_, O + o_, C + c_, R + r_, S + s_
            n += 1
    f = sorted(glob.glob(os.path.join(case, "postProcessing", "reactionRates", "*", "volFieldValue.dat")))[0]
    rates = np.loadtxt(f, comments="#")
    t = rates[:, 0]
    q = -(DH1 * rates[:, 1] + DH2 * rates[:, 2])   # W released
    Q = float(np.trapz(q, t)) + q[0] * t[0]
    I = A + O - C - R - S
    print("energy balance over %d steps: accumulation %.6e J, net outflow %.6e J, conduction in %.6e J, "
          "radiation in %.6e J, sources in %.6e J; imbalance %.3e J; heat of reaction %.6e J"
          % (n, A, O, C, R, S, I, Q))
    check(n > 0 and Q > 0, "the log has %d energy balance lines and the reaction released %.3e J" % (n, Q))
    check(abs(I) <= 0.01 * Q, "inflow + reaction heat - outflow - wall heat = accumulation within 1%% of the "
          "reaction heat: imbalance %.3e J = %.3g%%" % (I, 100 * abs(I) / Q))
    check_budget(case, Q, S)
    check_outputs(case, a.endTime)
    finish()


def check_budget(case, Q, sources_in):
    """The sensible 'energy budget' lines (W per step) over the run, against the heat of
    reaction Q (J) from the reaction rates and the balance's sources (J)."""
    sys.path.insert(0, os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "methanationBFB"))
    from plotMethanation import read_energy_budget  # noqa: E402  (the summary's reader)
    tb, B = read_energy_budget(os.path.join(case, "log.bfbReactingDEMFoam"))
    if not check(tb is not None and len(tb) > 0, "the log has 'energy budget' lines"):
        return
    dt = 2e-5
    J = {k: float(v.sum()) * dt for k, v in B.items()}
    print("energy budget over %d steps (J): %s" % (len(tb), ", ".join("%s %.6e" % kv for kv in J.items())))
    check(abs(J["reaction"] / Q - 1) < 1e-2,
          "budget: reaction heat %.6e J = the reaction rates' %.6e J (%.1e)" % (J["reaction"], Q, J["reaction"] / Q - 1))
    check(J["frontBack"] > 0 and abs(J["frontBack"] + sources_in) <= 1e-6 * abs(sources_in),
          "budget: the front/back walls take %.4e J (%.1f%% of the reaction heat) = -(the balance's sources in %.4e J)"
          % (J["frontBack"], 100 * J["frontBack"] / J["reaction"], sources_in))
    closing = J["reaction"] + J["other"] + J["radiation"] - J["walls"] - J["outflow"] - J["accumulation"]
    check(abs(closing) <= 0.01 * J["reaction"] and abs(closing - J["imbalance"]) <= 1e-6 * J["reaction"],
          "budget: reaction heat = to the walls + outflow + accumulation within 1%% of it: %.3g%%"
          % (100 * closing / J["reaction"]))


def table(case, fo, name):
    f = sorted(glob.glob(os.path.join(case, "postProcessing", fo, "*", name)))
    if not f:
        return None, None
    header = [line[1:].split() for line in open(f[0]) if line.startswith("# Time")]
    return (header[0] if header else None), np.loadtxt(f[0], comments="#", ndmin=2)


def check_outputs(case, end):
    """The tutorial's outputs (README.md, 'Outputs') after the run and its post-processing."""
    steps = int(round(float(end) / 2e-5))
    h, out = table(case, "outletComposition", "surfaceFieldValue.dat")
    species = ["CO", "H2", "CH4", "H2O", "CO2", "AR"]
    cols = h and [h.index("weightedAverage(%s)" % s) if "weightedAverage(%s)" % s in h else -1 for s in species]
    ok = out is not None and cols and min(cols) >= 0 and len(out) >= steps // 5
    check(ok, "outletComposition: %s rows of the mass-flow averaged %s and T" % (None if out is None else len(out),
                                                                                 " ".join(species)))
    if ok:
        Ysum = out[:, cols].sum(axis=1)
        check(np.all(np.abs(Ysum - 1) < 1e-8) and np.all(out[:, cols] >= 0),
              "outlet mass fractions >= 0, sum 1 within %.1e" % np.abs(Ysum - 1).max())
    _, rates = table(case, "reactionRates", "volFieldValue.dat")
    check(rates is not None and len(rates) >= steps // 5 and rates[-1, 1] > 0 and np.all(np.isfinite(rates)),
          "reactionRates: R1, R2 over the reactor, last R1 %.3e kmol/s" % (rates[-1, 1] if rates is not None else 0))
    _, bedT = table(case, "bedTemperature", "bedTemperature.dat")
    check(bedT is not None and len(bedT) >= steps // 5 and np.all((bedT[:, 1:] > 600) & (bedT[:, 1:] < 800)),
          "bedTemperature: %s rows, particles %.3f K, gas %.3f K at the end"
          % (None if bedT is None else len(bedT), bedT[-1, 1] if bedT is not None else 0,
             bedT[-1, 2] if bedT is not None else 0))
    pp = os.path.join(case, "postProcessing")
    summary = open(os.path.join(pp, "methanation_summary.txt")).read() \
        if os.path.exists(os.path.join(pp, "methanation_summary.txt")) else ""
    m = re.search(r"outlet mole fractions: (.*)", summary)
    X = m and [float(v) for v in m.group(1).split()[1::2]]
    check(X and len(X) == 6 and abs(sum(X) - 1) < 1e-4 and "bed temperature" in summary
          and "total reaction rates" in summary, "methanation_summary.txt: %s" % summary.replace("\n", "; "))
    m = re.search(r"energy budget \(W, .*\): reaction heat (\S+) W = to the walls (\S+) W.*\[side (\S+) W, "
                  r"front/back (\S+) W\] \+ outflow (\S+) W.* \+ accumulation (\S+) W", summary)
    v = m and [float(x) for x in m.groups()]
    check(v and v[0] > 0 and v[3] > 0 and abs(v[1] - v[2] - v[3]) <= 1e-3 * v[0]
          and "thermal steady state: " in summary,
          "methanation_summary.txt: the energy budget (reaction heat %s W, to the walls %s W, front/back %s W, "
          "outflow %s W, accumulation %s W) and the thermal steady state line"
          % tuple(v[i] if v else None for i in (0, 1, 3, 4, 5)))
    png = os.path.join(pp, "methanation.png")
    head = open(png, "rb").read(8) if os.path.exists(png) else b""
    check(head == b"\x89PNG\r\n\x1a\n" and os.path.getsize(png) > 20000,
          "methanation.png written (%d bytes)" % (os.path.getsize(png) if head else 0))
    bub = os.path.join(pp, "bubbles")
    pngs = glob.glob(os.path.join(bub, "*.png"))
    check(os.path.exists(os.path.join(bub, "bubbles.h5")) and os.path.exists(os.path.join(bub, "bubbles_summary.csv"))
          and len(pngs) >= 3, "bubble analysis: bubbles.h5, bubbles_summary.csv and %d plots" % len(pngs))
    f = os.path.join(case, end, "particles.h5")
    if not check(os.path.exists(f), "%s/particles.h5 written" % end):
        return
    with h5py.File(f, "r") as hf:
        P = {k: hf[k][()] for k in hf}
        version = hf.attrs.get("format_version")
    ok = version == 1 and all(np.all(np.isfinite(P[k])) for k in P) and len(P["id"]) == 4400
    check(ok, "particles.h5: format_version 1, %d particles, every dataset finite" % len(P["id"]))
    g, ng, pr = one_prandtl_per_cell(P, ranz_marshall_cbrt_pr)
    check(ng >= 10 and g >= 0.8 and 0.2 < pr[0] and pr[1] < 1.0,
          "particles.h5: Nu_p is Ranz-Marshall's of its Re_p (within 1%% of one Pr per cell: %.0f%% of %d particles), Pr %.3f .. %.3f"
          % (100 * g, ng, pr[0], pr[1]))


if __name__ == "__main__":
    main()
