#!/usr/bin/python3
"""Plots of the methanation tutorial against time, in postProcessing/methanation.png:
the outlet composition as mass fractions (the mass-flow-averaged ones of the
outletComposition function object, as the paper's Fig. 5a) and as mole fractions beside
them, the bed temperatures and the total reaction rates; and
postProcessing/methanation_summary.txt with the averages over the last third (from the
thermal steady state on, if it starts later), the thermal steady state, the bed heights
and the energy budget (the solver log's 'energy budget' lines).
usage: plotMethanation.py CASE"""
import glob
import os
import re
import sys

import numpy as np

SPECIES = ["CO", "H2", "CH4", "H2O", "CO2", "AR"]
# g/mol, GRI-Mech 3.0 element masses (the thermo of the case)
MOLAR_MASS = {"CO": 28.0104, "H2": 2.01588, "CH4": 16.04246, "H2O": 18.01528, "CO2": 44.0098, "AR": 39.948}


def read_table(pattern):
    """The newest file of a function object (all start times concatenated)."""
    files = sorted(glob.glob(pattern), key=lambda f: float(f.split(os.sep)[-2]))
    if not files:
        return None, None
    header, rows = None, []
    for f in files:
        for line in open(f):
            if line.startswith("#"):
                cols = line[1:].split()
                if cols and cols[0] == "Time":
                    header = cols
                continue
            if line.strip():
                rows.append([float(v) for v in line.split()])
    return header, np.array(rows)


# The solver's per-step budget (energyBalance.H), W
BUDGET = re.compile(r"^energy budget: reaction heat (\S+) W, other sources (\S+) W, radiation in (\S+) W, "
                    r"to walls (\S+) W \(side (\S+) W, front/back (\S+) W\), outflow (\S+) W, "
                    r"accumulation (\S+) W \(gas (\S+) W, particles (\S+) W\), imbalance (\S+) W")
BUDGET_TERMS = ["reaction", "other", "radiation", "walls", "side", "frontBack", "outflow",
                "accumulation", "gas", "particles", "imbalance"]
# Thermal steady state: the bed temperature varies by less than STEADY_DRIFT within every
# STEADY_WINDOW from then on
STEADY_WINDOW, STEADY_DRIFT = 0.2, 1.0      # s, K


def read_energy_budget(log):
    """(times, {term: array in W}) of the log's 'energy budget' lines, or (None, None)."""
    if not os.path.exists(log):
        return None, None
    t, rows, now = [], [], None
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("Time = "):
                now = float(line.split()[2])
            elif line.startswith("energy budget: ") and now is not None:
                m = BUDGET.match(line)
                if m:
                    t.append(now)
                    rows.append([float(v) for v in m.groups()])
    if not rows:
        return None, None
    rows = np.array(rows)
    return np.array(t), {k: rows[:, i] for i, k in enumerate(BUDGET_TERMS)}


def thermal_steady_state(t, T, window=STEADY_WINDOW, drift=STEADY_DRIFT):
    """(t_s, span): t_s the earliest sample from which T varies by less than drift (K)
    within every window (s) up to the end of the record, None if the last window varies
    more or the record is shorter than a window; span the range of T in the last window."""
    t, T = np.asarray(t), np.asarray(T)
    if len(t) < 2 or t[-1] - t[0] < window * (1 - 1e-9):
        return None, None
    starts = np.nonzero(t <= t[-1] - window * (1 - 1e-9))[0]
    ends = np.searchsorted(t, t[starts] + window * (1 + 1e-9), side="right")
    t_s, last = None, None
    for i, j in zip(starts[::-1], ends[::-1]):
        span = float(np.ptp(T[i:j]))
        last = span if last is None else last
        if span >= drift:
            break
        t_s = float(t[i])
    return t_s, last


def budget_lines(case, t0, t1):
    """The summary's energy budget, means over [t0, t1] of the log's per-step lines."""
    tb, B = read_energy_budget(os.path.join(case, "log.bfbReactingDEMFoam"))
    if tb is None:
        return ["energy budget: no 'energy budget' lines in log.bfbReactingDEMFoam"]
    w = (tb >= t0) & (tb <= t1)
    if not w.any():
        return ["energy budget: no 'energy budget' lines in t = %.4g .. %.4g s" % (t0, t1)]
    M = {k: B[k][w].mean() for k in BUDGET_TERMS}
    Q = M["reaction"]

    def share(v):
        return " (%.1f%%)" % (100 * v / Q) if Q > 0 else ""
    return ["energy budget (W, means over the same window): reaction heat %.4g W = to the walls %.4g W%s "
            "[side %.4g W, front/back %.4g W] + outflow %.4g W%s + accumulation %.4g W%s [gas %.4g W, "
            "particles %.4g W] - radiation in %.4g W - other sources %.4g W; imbalance %.3g W%s"
            % (Q, M["walls"], share(M["walls"]), M["side"], M["frontBack"], M["outflow"], share(M["outflow"]),
               M["accumulation"], share(M["accumulation"]), M["gas"], M["particles"], M["radiation"],
               M["other"], M["imbalance"], share(M["imbalance"]))]


def bed_height_lines(pp, t_from):
    """bedStatistics' bed expansion height averaged from t_from on: the bedHeight column
    (its 'surface' rule, named in the file's header), both rules, H0 and deltaH."""
    files = sorted(glob.glob(os.path.join(pp, "bed", "*", "bedStatistics.dat")))
    if not files:
        return []
    rule = "?"
    for line in open(files[0]):
        if line.startswith("# surface"):
            rule = line.split(":", 1)[1].strip()
    _, bed = read_table(os.path.join(pp, "bed", "*", "bedStatistics.dat"))
    if bed is None or len(bed) == 0 or bed.shape[1] < 9:
        return []
    b = bed[bed[:, 0] >= t_from].mean(axis=0) * 1e3
    return ["bed expansion height (bedStatistics, mm): %.3f by its surface rule '%s'; first crossing %.3f, "
            "top %.3f; settled H0 %.3f, deltaH %.3f" % (b[4], rule, b[5], b[6], b[7], b[8])]


def make_figure(t, Y, X, bedT, rates):
    """The four panels: outlet mass fractions (Fig. 5a), outlet mole fractions, bed
    temperatures, reaction rates. Y, X: (species, time) in SPECIES order."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    ax = axes.ravel()
    for panel, F, what in ((0, Y, "mass"), (1, X, "mole")):
        for k, s in enumerate(SPECIES):
            ax[panel].plot(t, F[k], label=s if s != "AR" else "Ar")
        ax[panel].set_xlabel("time (s)")
        ax[panel].set_ylabel("outlet %s fraction (mass-flow averaged)" % what)
        ax[panel].set_title("Outlet composition, %s fractions%s" % (what, " (cf. Fig. 5a)" if what == "mass" else ""))
        ax[panel].legend()
    if bedT is not None and len(bedT):
        ax[2].plot(bedT[:, 0], bedT[:, 1], label="particles (mean)")
        ax[2].plot(bedT[:, 0], bedT[:, 2], label="gas (bed average)")
        ax[2].legend()
    ax[2].set_xlabel("time (s)")
    ax[2].set_ylabel("temperature (K)")
    ax[2].set_title("Bed temperatures")
    if rates is not None and len(rates):
        ax[3].plot(rates[:, 0], rates[:, 1] * 1e3, label="R1 methanation")
        ax[3].plot(rates[:, 0], rates[:, 2] * 1e3, label="R2 water-gas shift")
        ax[3].legend()
    ax[3].set_xlabel("time (s)")
    ax[3].set_ylabel("total reaction rate (mol/s)")
    ax[3].set_title("Reaction rates over the reactor")
    fig.tight_layout()
    return fig


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    pp = os.path.join(case, "postProcessing")
    header, out = read_table(os.path.join(pp, "outletComposition", "*", "surfaceFieldValue.dat"))
    if out is None or len(out) == 0:
        raise SystemExit("plotMethanation: no postProcessing/outletComposition data in %s" % case)
    col = {name: i for i, name in enumerate(header)}
    t = out[:, 0]
    Y = np.array([out[:, col["weightedAverage(%s)" % s]] for s in SPECIES])
    n = Y / np.array([MOLAR_MASS[s] for s in SPECIES])[:, None]
    X = n / n.sum(axis=0)
    _, bedT = read_table(os.path.join(pp, "bedTemperature", "*", "bedTemperature.dat"))
    _, rates = read_table(os.path.join(pp, "reactionRates", "*", "volFieldValue.dat"))

    # The window: the last third, or from the thermal steady state on if that starts later
    t_ss, span = (None, None) if bedT is None or not len(bedT) else thermal_steady_state(bedT[:, 0], bedT[:, 1])
    t_from = max(t[-1] * 2 / 3, t_ss) if t_ss is not None else t[-1] * 2 / 3
    last = t >= t_from
    lines = ["# methanationBFB: averages over t = %.4g .. %.4g s (%s)"
             % (t[last][0], t[-1], "after the thermal steady state" if t_ss is not None
                else "no thermal steady state yet"),
             "outlet mole fractions: " + " ".join("%s %.5f" % (s, X[k][last].mean()) for k, s in enumerate(SPECIES)),
             "outlet mass fractions: " + " ".join("%s %.5f" % (s, Y[k][last].mean()) for k, s in enumerate(SPECIES))]
    if bedT is not None and len(bedT):
        lb = bedT[:, 0] >= t_from
        lines.append("bed temperature: particles %.3f K, gas %.3f K" % (bedT[lb, 1].mean(), bedT[lb, 2].mean()))
        if t_ss is not None:
            ls = bedT[:, 0] >= t_ss
            lines.append("thermal steady state: from t = %.4g s the mean particle temperature varies by < %g K "
                         "within every %g s (last window %.3f K); mean from then on: particles %.3f K, gas %.3f K"
                         % (t_ss, STEADY_DRIFT, STEADY_WINDOW, span, bedT[ls, 1].mean(), bedT[ls, 2].mean()))
        else:
            lines.append("thermal steady state: not reached by t = %.4g s (the last %g s window of the mean particle "
                         "temperature spans %s K, steady means < %g K)"
                         % (bedT[-1, 0], STEADY_WINDOW, "%.3f" % span if span is not None else "(shorter run)",
                            STEADY_DRIFT))
    if rates is not None and len(rates):
        lr = rates[:, 0] >= t_from
        lines.append("total reaction rates: R1 %.4e kmol/s, R2 %.4e kmol/s" % (rates[lr, 1].mean(), rates[lr, 2].mean()))
    lines += bed_height_lines(pp, t[last][0])
    lines += budget_lines(case, t[last][0], t[-1])
    summary = os.path.join(pp, "methanation_summary.txt")
    open(summary + ".tmp", "w").write("\n".join(lines) + "\n")
    os.replace(summary + ".tmp", summary)
    print("\n".join(lines))

    fig = make_figure(t, Y, X, bedT, rates)
    png = os.path.join(pp, "methanation.png")
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)
    print("plotMethanation: wrote", png)


if __name__ == "__main__":
    main()
