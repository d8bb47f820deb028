#!/usr/bin/python3
"""The quick methanation tutorial reaches a thermal steady state (long label).

tutorials/methanationBFB, quick variant, 2 ranks, Table 3's T0 = 623, 673 and 723 K
(cases 2, 1, 3: one settled bed), each run for --endTime s (default 0.8) with the
tutorial's walls: side walls and, through the fvOption frontBackWallHeat, front and back
at T_w = T0.  The thermal steady state is plotMethanation.thermal_steady_state: from t_s
on, the mean particle temperature varies by less than 1 K within every 0.2 s window.
Checks per T0: the run ends; the steady state is reached; over it (t_s .. end) the
log's energy budget closes within 1% of the reaction heat and the accumulation is below
10% of it (the 1 K per 0.2 s allows the bed's 7.6e-3 J/K to store 5 K/s x that, ~10%);
the steady bed is above T0 (the heat of reaction leaves through a temperature rise).
Reports, per T0: t_s, the steady mean particle and gas temperatures, the budget's shares;
with --results FILE also as a Markdown table (benchmarks/results/); with --keep DIR each
run's postProcessing, log and caseSettings in DIR/T0_<T0>/.  Each run costs about
16 minutes of 2 cores per simulated second.
usage: methanationSteadyState.py [--endTime s] [--T0 K,K,..] [--keep DIR] [--results FILE]"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "methanationBFB"))
from bfbtest import check, copy_tutorial, finish  # noqa: E402
from plotMethanation import (STEADY_DRIFT, STEADY_WINDOW, read_energy_budget, read_table,  # noqa: E402
                             thermal_steady_state)

CASE_OF_T0 = {623.0: 2, 673.0: 1, 723.0: 3}     # Table 3, U_g 0.165 m/s, d_p 0.125 mm


def measure(case, T0):
    """The steady state of one finished run: a dict of what the report needs, or None."""
    _, bedT = read_table(os.path.join(case, "postProcessing", "bedTemperature", "*", "bedTemperature.dat"))
    if bedT is None or not len(bedT):
        return None
    t_s, span = thermal_steady_state(bedT[:, 0], bedT[:, 1])
    r = dict(T0=T0, end=float(bedT[-1, 0]), t_s=t_s, span=span)
    # the heating rate over the last 0.1 s, K/s
    r["last_rate"] = float(np.polyfit(bedT[bedT[:, 0] >= r["end"] - 0.1, 0], bedT[bedT[:, 0] >= r["end"] - 0.1, 1], 1)[0])
    if t_s is None:
        return r
    s = bedT[:, 0] >= t_s
    r["Tp"], r["Tg"] = float(bedT[s, 1].mean()), float(bedT[s, 2].mean())
    tb, B = read_energy_budget(os.path.join(case, "log.bfbReactingDEMFoam"))
    if tb is not None:
        w = tb >= t_s
        r["budget"] = {k: float(v[w].mean()) for k, v in B.items()}
    return r


def keep_outputs(case, dest):
    """The run's postProcessing, log and caseSettings, before the next T0 overwrites them."""
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(os.path.join(case, "postProcessing"), os.path.join(dest, "postProcessing"))
    for f in ("log.bfbReactingDEMFoam", os.path.join("system", "caseSettings")):
        shutil.copy(os.path.join(case, f), os.path.join(dest, os.path.basename(f)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--endTime", type=float, default=0.8)
    ap.add_argument("--T0", default="623,673,723")
    ap.add_argument("--keep", default=None)
    ap.add_argument("--results", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_steadyState_")
    case = os.path.join(work, "methanationBFB")
    if not os.path.isdir(case):
        copy_tutorial("methanationBFB", case)
    rows = []
    for T0 in (float(v) for v in a.T0.split(",")):
        n = CASE_OF_T0.get(T0)
        if not check(n is not None, "T0 = %g K is a Table 3 case (623, 673, 723 K)" % T0):
            continue
        load0, t0 = os.getloadavg()[0], time.time()
        p = subprocess.run(["./Allrun", "-case", str(n), "-endTime", repr(a.endTime), "-np", "2", "-noPost"],
                           cwd=case)
        wall, load1 = time.time() - t0, os.getloadavg()[0]
        if not check(p.returncode == 0, "T0 = %g K (case %d): ran to %g s in %.0f s wall (load %.1f -> %.1f)"
                     % (T0, n, a.endTime, wall, load0, load1)):
            continue
        if a.keep:
            keep_outputs(case, os.path.join(work, "T0_%g" % T0))
        r = measure(case, T0)
        if not check(r is not None and r["end"] >= a.endTime * (1 - 1e-6), "T0 = %g K: bedTemperature to the end" % T0):
            continue
        r["wall"], r["load"] = wall, (load0, load1)
        rows.append(r)
        if not check(r["t_s"] is not None,
                     "T0 = %g K: thermal steady state (< %g K within every %g s to the end) %s"
                     % (T0, STEADY_DRIFT, STEADY_WINDOW,
                        "from t = %.3f s, at %.2f K (particles), %.2f K (gas)" % (r["t_s"], r["Tp"], r["Tg"])
                        if r["t_s"] is not None else "not reached: the last window spans %.3f K, %.1f K/s at the end"
                        % (r["span"], r["last_rate"]))):
            continue
        check(r["Tp"] > T0, "T0 = %g K: the steady bed is %.2f K above T0" % (T0, r["Tp"] - T0))
        B = r.get("budget")
        if check(B is not None and B["reaction"] > 0, "T0 = %g K: the energy budget over the steady state" % T0):
            Q = B["reaction"]
            check(abs(B["imbalance"]) < 0.01 * Q and abs(B["accumulation"]) < 0.1 * Q,
                  "T0 = %g K: reaction heat %.4g W = to the walls %.4g W (side %.4g, front/back %.4g) + outflow %.4g W "
                  "+ accumulation %.4g W (%.1f%%); imbalance %.2g%%"
                  % (T0, Q, B["walls"], B["side"], B["frontBack"], B["outflow"], B["accumulation"],
                     100 * B["accumulation"] / Q, 100 * B["imbalance"] / Q))
    if a.results and rows:
        write_results(a.results, rows, a.endTime)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


def write_results(path, rows, end):
    lines = ["# Thermal steady state of the quick methanation tutorial",
             "",
             "tests/tutorials/methanationSteadyState.py (ctest `tutorial_methanation_steady_state`, label long):",
             "tutorials/methanationBFB quick variant, 2 ranks, %g s each, walls at T_w = T0 (side walls and" % end,
             "the fvOption frontBackWallHeat, slotFlow Nu_Dh 7.54). Steady: from t_s on, the mean particle",
             "temperature varies by less than %g K within every %g s window. Means over t_s .. end." % (STEADY_DRIFT,
                                                                                                   STEADY_WINDOW),
             "",
             "| T0 (K) | t_s (s) | particles (K) | gas in the bed (K) | T - T0 (K) | reaction heat (W) | to the walls: side, front/back (W) | outflow (W) | accumulation (W) | imbalance | wall time (s), load |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        B = r.get("budget")
        if r["t_s"] is None or B is None:
            lines.append("| %g | not reached (last window %.2f K) | | | | | | | | | %.0f, %.1f-%.1f |"
                         % (r["T0"], r["span"] or 0, r["wall"], *r["load"]))
            continue
        lines.append("| %g | %.3f | %.2f | %.2f | %.2f | %.4g | %.3g, %.3g | %.3g | %.2g | %.1g%% | %.0f, %.1f-%.1f |"
                     % (r["T0"], r["t_s"], r["Tp"], r["Tg"], r["Tp"] - r["T0"], B["reaction"], B["side"],
                        B["frontBack"], B["outflow"], B["accumulation"], 100 * B["imbalance"] / B["reaction"],
                        r["wall"], *r["load"]))
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    print("methanationSteadyState: wrote", path)


if __name__ == "__main__":
    main()
