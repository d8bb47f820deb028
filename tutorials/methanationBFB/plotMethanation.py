#!/usr/bin/python3
"""Plots of the methanation tutorial against time, in postProcessing/methanation.png:
the outlet composition as mass fractions (the mass-flow-averaged ones of the
outletComposition function object, as the paper's Fig. 5a) and as mole fractions beside
them, the bed temperatures and the total reaction rates; and
postProcessing/methanation_summary.txt with the averages over the last third.
usage: plotMethanation.py CASE"""
import glob
import os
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

    last = t >= t[-1] * 2 / 3
    lines = ["# methanationBFB: averages over t = %.4g .. %.4g s" % (t[last][0], t[-1]),
             "outlet mole fractions: " + " ".join("%s %.5f" % (s, X[k][last].mean()) for k, s in enumerate(SPECIES)),
             "outlet mass fractions: " + " ".join("%s %.5f" % (s, Y[k][last].mean()) for k, s in enumerate(SPECIES))]
    if bedT is not None and len(bedT):
        lb = bedT[:, 0] >= t[-1] * 2 / 3
        lines.append("bed temperature: particles %.3f K, gas %.3f K" % (bedT[lb, 1].mean(), bedT[lb, 2].mean()))
    if rates is not None and len(rates):
        lr = rates[:, 0] >= t[-1] * 2 / 3
        lines.append("total reaction rates: R1 %.4e kmol/s, R2 %.4e kmol/s" % (rates[lr, 1].mean(), rates[lr, 2].mean()))
    lines += bed_height_lines(pp, t[-1] * 2 / 3)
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
