#!/usr/bin/python3
"""Plots of the cold bubbling bed: the bed pressure drop (inlet - outlet, minus the gas's
own hydrostatic head) against the bed weight per area, and the bed height, over time, in
postProcessing/coldBFB.png; postProcessing/coldBFB_summary.txt has the averages over
the second half, the pressure drop with its 95% interval (bfbTimeAverage).  usage: plotColdBed.py CASE"""
import glob
import math
import os
import re
import sys

import numpy as np

# bfbTimeAverage lives in tutorials/ (this script's parent, or the project's when a copy of
# the case runs it)
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."),
                os.path.join(os.environ.get("BFB_PROJECT_DIR", ""), "tutorials")]
from bfbTimeAverage import time_average  # noqa: E402


def table(pattern):
    files = sorted(glob.glob(pattern))
    if not files:
        raise SystemExit("plotColdBed: no %s" % pattern)
    return np.loadtxt(files[0], comments="#")


def setting(case, key):
    text = open(os.path.join(case, "system", "caseSettings")).read()
    return float(re.search(r"^%s\s+([^;]+);" % key, text, re.M).group(1))


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    pp = os.path.join(case, "postProcessing")
    pin = table(os.path.join(pp, "inletPressure", "*", "surfaceFieldValue.dat"))
    pout = table(os.path.join(pp, "outletPressure", "*", "surfaceFieldValue.dat"))
    bed = table(os.path.join(pp, "bed", "*", "bedStatistics.dat"))
    n = min(len(pin), len(pout))
    t, dp = pin[:n, 0], pin[:n, 1] - pout[:n, 1]
    r, N = setting(case, "radius"), setting(case, "nParticles")
    area = setting(case, "width") * setting(case, "depth")
    # bed weight per area less buoyancy; the gas's own head (rho_g g H) is 0.1% of it.
    # rho_g: the perfect gas of constant/gasProperties (written by ./Allrun) at T0, 1 atm
    M = float(re.search(r"molWeight\s+([-+.eE0-9]+);", open(os.path.join(case, "constant", "gasProperties")).read()).group(1))
    rho_g = 101325 * M * 1e-3 / (8.314462618 * setting(case, "T0"))
    weight = N * 4 / 3 * math.pi * r**3 * (1680 - rho_g) * 9.81 / area
    head = rho_g * 9.81 * setting(case, "height")
    late = t >= t[-1] / 2
    # the mean's 95% interval from the signal's autocorrelation (a slug period is
    # ~10 ms: a 0.2 s window holds only ~30 independent samples)
    avg = time_average(dp[late] - head)
    ratio = avg["mean"] / weight
    lines = ["# coldBFB: averages over t = %.4g .. %.4g s" % (t[late][0], t[-1]),
             "bed pressure drop %.3f +- %.3f Pa (95%%; tau_int %.4f s, %.0f independent samples), "
             "bed weight per area %.3f Pa, ratio %.4f +- %.4f"
             % (avg["mean"], avg["half_width_95"], avg["tau_int"] * (t[1] - t[0]), avg["n_eff"], weight, ratio,
                avg["half_width_95"] / weight),
             "bed height %.5f m (bedStatistics: surface of the particles, gas fraction 0.8)" % bed[bed[:, 0] >= t[-1] / 2, 4].mean()]
    open(os.path.join(pp, "coldBFB_summary.txt"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].plot(t, dp - head, label="inlet - outlet (less gas head)")
    ax[0].axhline(weight, color="k", ls="--", label="bed weight per area")
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel("pressure drop (Pa)")
    ax[0].legend()
    ax[1].plot(bed[:, 0], bed[:, 4] * 1e3)
    ax[1].set_xlabel("time (s)")
    ax[1].set_ylabel("bed height (mm)")
    fig.tight_layout()
    png = os.path.join(pp, "coldBFB.png")
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)
    print("plotColdBed: wrote", png)


if __name__ == "__main__":
    main()
