"""Plot of the libbfbchem work-precision benchmark (benchmarks/chemistry_work_precision).

usage: plot.py results.csv out.png

One panel per cell state and step length: relative error of the step's composition change
against CPU time per cell-step, for the Rosenbrock (RODAS4) and CVODE backends, each point
one rtol (1e-3 ... 1e-10). The title gives the cost ratio CVODE/Rosenbrock at error 1e-6,
interpolated log-log along each curve (the same rule as the benchmark's summary).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def cost_at(pts, target=1e-6):
    """Cost at error `target`, log-log interpolation between consecutive tolerances."""
    best = None
    le = math.log(target)
    for (e0, c0), (e1, c1) in zip(pts, pts[1:]):
        a, b = math.log(e0), math.log(e1)
        if (a - le) * (b - le) <= 0 and a != b:
            w = (le - a) / (b - a)
            c = math.exp((1 - w) * math.log(c0) + w * math.log(c1))
            best = c if best is None else min(best, c)
    if best is None:
        ok = [c for e, c in pts if e <= target]
        best = min(ok) if ok else None
    return best


def main():
    src, png = sys.argv[1], sys.argv[2]
    data = {}
    with open(src) as f:
        for row in csv.DictReader(f):
            key = (row["case"], float(row["dt_s"]))
            data.setdefault(key, {}).setdefault(row["backend"], []).append(
                (float(row["rtol"]), max(float(row["rel_error"]), 1e-16), float(row["cpu_s_per_cell_step"]) * 1e6))
    cases = []
    for c, _ in data:
        if c not in cases:
            cases.append(c)
    dts = sorted({dt for _, dt in data})
    fig, axes = plt.subplots(len(dts), len(cases), figsize=(4.2 * len(cases), 3.8 * len(dts)), squeeze=False)
    style = {"rosenbrock": ("o-", "tab:blue", "Rosenbrock (RODAS4)"), "cvode": ("s--", "tab:red", "CVODE (BDF)")}
    ratios = []
    for i, dt in enumerate(dts):
        for j, c in enumerate(cases):
            ax = axes[i][j]
            costs = {}
            for b, pts in sorted(data[(c, dt)].items()):
                pts.sort(key=lambda p: -p[0])
                fmt, col, lab = style.get(b, ("x-", "k", b))
                ax.loglog([p[1] for p in pts], [p[2] for p in pts], fmt, color=col, label=lab, ms=4)
                costs[b] = cost_at([(p[1], p[2]) for p in pts])
            ax.axvline(1e-6, color="0.6", lw=0.8, ls=":")
            r = None
            if costs.get("rosenbrock") and costs.get("cvode"):
                r = costs["cvode"] / costs["rosenbrock"]
                ratios.append(r)
            ax.set_title("%s, dt = %g s%s" % (c, dt, "" if r is None else "\nCVODE/Rosenbrock at 1e-6: %.1fx" % r), fontsize=9)
            ax.set_xlabel("relative error of the step's change")
            ax.set_ylabel("CPU time per cell-step [us]")
            ax.grid(True, which="both", lw=0.3)
            if i == 0 and j == 0:
                ax.legend(fontsize=8)
    gm = math.exp(sum(math.log(r) for r in ratios) / len(ratios)) if ratios else float("nan")
    fig.suptitle("libbfbchem cell integrators, 673 K, 1 atm, 2520 kg_cat/m3 gas: work-precision "
                 "(geometric-mean ratio at 1e-6: %.1fx)" % gm, fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(png, dpi=110)
    print("plot: %s (geometric-mean ratio %.2f)" % (png, gm))


if __name__ == "__main__":
    main()
