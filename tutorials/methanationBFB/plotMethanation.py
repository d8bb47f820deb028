#!/usr/bin/python3
"""Plots of the methanation tutorial: outlet composition (mole fractions, from the
mass-flow-averaged mass fractions of the outletComposition function object), bed
temperatures and total reaction rates against time, in postProcessing/methanation.png;
and postProcessing/methanation_summary.txt with the averages over the last third.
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
    rh, rates = read_table(os.path.join(pp, "reactionRates", "*", "volFieldValue.dat"))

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
    open(os.path.join(pp, "methanation_summary.txt"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for k, s in enumerate(SPECIES):
        ax[0].plot(t, X[k], label=s if s != "AR" else "Ar")
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel("outlet mole fraction (mass-flow averaged)")
    ax[0].set_title("Outlet composition")
    ax[0].legend()
    if bedT is not None and len(bedT):
        ax[1].plot(bedT[:, 0], bedT[:, 1], label="particles (mean)")
        ax[1].plot(bedT[:, 0], bedT[:, 2], label="gas (bed average)")
        ax[1].legend()
    ax[1].set_xlabel("time (s)")
    ax[1].set_ylabel("temperature (K)")
    ax[1].set_title("Bed temperatures")
    if rates is not None and len(rates):
        ax[2].plot(rates[:, 0], rates[:, 1] * 1e3, label="R1 methanation")
        ax[2].plot(rates[:, 0], rates[:, 2] * 1e3, label="R2 water-gas shift")
        ax[2].legend()
    ax[2].set_xlabel("time (s)")
    ax[2].set_ylabel("total reaction rate (mol/s)")
    ax[2].set_title("Reaction rates over the reactor")
    fig.tight_layout()
    png = os.path.join(pp, "methanation.png")
    fig.savefig(png + ".tmp.png", dpi=110)
    os.replace(png + ".tmp.png", png)
    print("plotMethanation: wrote", png)


if __name__ == "__main__":
    main()
