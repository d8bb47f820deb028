#!/usr/bin/python3
"""The tutorials' post-processing follows the paper's definitions, checked without a
coupled run (constructed results in a scratch case):
  - bfb_bubbles (tutorials/bfbBedCase.sh) runs bfbBubbles with the paper's connectivity
    (cells sharing a point, Fig. 1), the case's T0 and feed for the correlations' gas
    (libbfbchem, no fixed rho_g, mu_g), H_bed by 'top' with both rules written, and H_0
    from bedStatistics' H0; the real bfbBubbles accepts the call;
  - both tutorials' 'bed' function objects keep the default sections (one per cell row)
    and say which rule their bedHeight column uses;
  - plotMethanation.py plots the outlet mass fractions (the paper's Fig. 5a) next to the
    mole fractions, and its summary gives the bed height by both rules, H0 and deltaH.
usage: postProcessingDefaults.py BFBBUBBLES"""
import importlib.util
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, os.path.join(PROJECT, "bubbles", "tests"))
from bfbtest import check, finish  # noqa: E402
import foamcase as fc  # noqa: E402

DX = 0.5e-3
SPECIES = ["CO", "H2", "CH4", "H2O", "CO2", "AR"]
H0 = 0.0032


def bed_statistics(case, rows):
    d = os.path.join(case, "postProcessing", "bed", "0")
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "bedStatistics.dat"), "w") as f:
        f.write("# Bed statistics of voidfraction\n# threshold       : 8.0000000000e-01\n# surface         : top\n"
                "# nBins           : 60\n# Time\tmin\tmax\tvolMean\tbedHeight\tbedHeightFirst\tbedHeightTop\tH0\tdeltaH\n")
        for r in rows:
            f.write("\t".join("%.10g" % v for v in r) + "\n")


def methanation_case(work):
    """The quick mesh, two written times with a bubble, the species as chemkinToFoam names them."""
    case = os.path.join(work, "methanationBFB")
    m = fc.hex_mesh(np.linspace(0, 0.005, 11), np.linspace(0, 0.03, 61), [0, DX])
    ctr, _ = m.geometry()
    fc.write_mesh(case, m)
    for i, t in enumerate(("0.02", "0.04")):
        eps = np.where(ctr[:, 1] < 0.006, 0.45, 1.0)
        eps[(ctr[:, 0] - 0.0025) ** 2 + (ctr[:, 1] - 0.002 - 0.001 * i) ** 2 < 0.0012 ** 2] = 0.95
        fc.write_field(case, t, "voidfraction", eps, m)
        for k, s in enumerate(SPECIES):
            fc.write_field(case, t, s, None, m, uniform=(0.1, 0.05, 0.2, 0.15, 0.05, 0.45)[k])
    with open(os.path.join(case, "constant", "thermophysicalProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
                "inertSpecie AR;\nfoamChemistryFile \"<constant>/reactions\";\n")
    with open(os.path.join(case, "constant", "reactions"), "w") as f:
        f.write("species 6(CO H2 CH4 H2O CO2 AR);\nreactions {}\n")
    return case


def run_bfb_bubbles(case, wrapper_dir):
    """bfb_bubbles as the Allrun scripts call it (case 1: T0 673 K, U_g 0.165 m/s)."""
    script = ('name=methanationBFB T0=673 Ug=0.165 dp=1.25e-4; . "%s/tutorials/bfbBedCase.sh"; set -e; bfb_bubbles'
              % PROJECT)
    env = dict(os.environ, PATH=wrapper_dir + os.pathsep + os.environ["PATH"], BFB_PROJECT_DIR=PROJECT)
    p = subprocess.run(["bash", "-c", script], cwd=case, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    args = open(os.path.join(case, "bfbBubbles.args")).read().split() if os.path.exists(
        os.path.join(case, "bfbBubbles.args")) else []
    log = open(os.path.join(case, "log.bfbBubbles")).read() if os.path.exists(os.path.join(case, "log.bfbBubbles")) else ""
    return p, args, log


def value_after(args, opt):
    return args[args.index(opt) + 1] if opt in args and args.index(opt) + 1 < len(args) else None


def check_invocation(work, bubbles):
    wrapper_dir = os.path.join(work, "bin")
    os.makedirs(wrapper_dir)
    wrapper = os.path.join(wrapper_dir, "bfbBubbles")
    with open(wrapper, "w") as f:
        f.write('#!/bin/bash\necho "$@" > bfbBubbles.args\nexec "%s" "$@"\n' % bubbles)
    os.chmod(wrapper, os.stat(wrapper).st_mode | stat.S_IEXEC)
    case = methanation_case(work)
    bed_statistics(case, [[0.0005, 0.41, 1, 0.94, 0.00345, 0.00345, 0.00345, H0, 0.00025],
                          [0.02, 0.45, 1, 0.94, 0.0064, 0.0031, 0.0064, H0, 0.0032]])
    p, args, log = run_bfb_bubbles(case, wrapper_dir)
    print(p.stdout, end="")
    check(p.returncode == 0 and args and "bfbBubbles failed" not in p.stdout, "bfb_bubbles ran bfbBubbles: %s" % " ".join(args))
    check("-vertexConnectivity" in args, "the paper's connectivity (Fig. 1: cells sharing a point)")
    check(value_after(args, "-T0") == "673" and value_after(args, "-feed") == "CO=0.2,H2=0.6,Ar=0.2"
          and "-rhog" not in args and "-mug" not in args, "the correlations' gas from the case's T0 and feed, not fixed")
    check(value_after(args, "-bedSurface") == "top" and value_after(args, "-H0") == "%.10g" % H0,
          "H_bed by 'top' as bedStatistics; H_0 = bedStatistics' H0 (%s)" % value_after(args, "-H0"))
    check("connectivity: vertex" in log and "rho_g = 0.268" in log and "H_0 = 0.0032 m" in log
          and "A = 2.5e-06 m2" in log and "exceeds D_bM" in log,
          "log.bfbBubbles states the connectivity, rho_g, H_0, A and the Horio-Nonaka reading")
    h5 = os.path.join(case, "postProcessing", "bubbles", "bubbles.h5")
    with h5py.File(h5, "r") as f:
        conn = f.attrs["connectivity"]
        conn = conn.decode() if isinstance(conn, bytes) else str(conn)
        ok_y = all(np.all(np.isfinite(f["bubbles/Y_%s" % s][()])) for s in ("CO", "H2", "CH4", "H2O", "CO2", "Ar"))
        n_b = len(f["bubbles/d_b"][()])
        per = {k: f["perTime"][k][()] for k in ("H_bed", "H_bed_first", "H_bed_top", "dH")}
    check(conn == "vertex" and n_b == 2 and ok_y, "bubbles.h5: vertex connectivity, %d bubbles, every Y_* finite (Ar from AR)" % n_b)
    check(np.allclose(per["dH"], per["H_bed"] - H0, rtol=0, atol=1e-15) and np.array_equal(per["H_bed"], per["H_bed_top"]),
          "bubbles.h5: dH = H_bed - H_0 with H_bed by 'top', H_bed_first beside it")
    check(os.path.exists(os.path.join(case, "postProcessing", "bubbles", "bubbles_db_profile.png")), "plots written")
    # without bedStatistics' file, bfbBubbles takes H_0 from the earliest written field (and says so)
    os.remove(os.path.join(case, "postProcessing", "bed", "0", "bedStatistics.dat"))
    p, args, log = run_bfb_bubbles(case, wrapper_dir)
    check(p.returncode == 0 and "-H0" not in args and "H_0 from the voidfraction of time 0.02" in log,
          "no bedStatistics.dat: no -H0, bfbBubbles notes where its H_0 comes from")


def check_control_dicts():
    for tut in ("methanationBFB", "coldBFB"):
        text = open(os.path.join(PROJECT, "tutorials", tut, "system", "controlDict")).read()
        m = re.search(r"^    bed\s*\{(.*?)^    \}", text, re.S | re.M)
        body = m.group(1) if m else ""
        check(m and "type            bedStatistics;" in body and re.search(r"^\s*surface\s+top;", body, re.M)
              and "nBins" not in body, "%s: bed function object, surface top, one section per cell row" % tut)


def check_plot(work):
    case = os.path.join(work, "plotcase")
    pp = os.path.join(case, "postProcessing")
    t = np.linspace(0.001, 0.4, 40)
    M = np.array([28.0104, 2.01588, 16.04246, 18.01528, 44.0098, 39.948])
    X = np.array([0.05 + 0.1 * np.exp(-t / 0.1), 0.4 + 0 * t, 0.1 * (1 - np.exp(-t / 0.1)), 0.1 * (1 - np.exp(-t / 0.1)),
                  0.02 + 0 * t, 0 * t])
    X[5] = 1 - X[:5].sum(axis=0)
    Y = X * M[:, None] / (X * M[:, None]).sum(axis=0)
    os.makedirs(os.path.join(pp, "outletComposition", "0"))
    with open(os.path.join(pp, "outletComposition", "0", "surfaceFieldValue.dat"), "w") as f:
        f.write("# Region type : patch outlet\n# Time\t" + "\t".join("weightedAverage(%s)" % s for s in SPECIES + ["T"]) + "\n")
        for i in range(len(t)):
            f.write("%g\t" % t[i] + "\t".join("%.12g" % Y[k, i] for k in range(6)) + "\t673\n")
    os.makedirs(os.path.join(pp, "reactionRates", "0"))
    with open(os.path.join(pp, "reactionRates", "0", "volFieldValue.dat"), "w") as f:
        f.write("# Time\tvolIntegrate(R1)\tvolIntegrate(R2)\n" + "".join("%g\t1e-9\t2e-10\n" % x for x in t))
    bed_statistics(case, [[x, 0.45, 1, 0.94, 0.006, 0.004, 0.006, 0.0035, 0.0025] for x in t])
    p = subprocess.run([sys.executable, os.path.join(PROJECT, "tutorials", "methanationBFB", "plotMethanation.py"), case],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(p.stdout, end="")
    png = os.path.join(pp, "methanation.png")
    check(p.returncode == 0 and os.path.exists(png) and open(png, "rb").read(4) == b"\x89PNG", "plotMethanation.py wrote the PNG")
    summary = open(os.path.join(pp, "methanation_summary.txt")).read()
    check("outlet mass fractions:" in summary and "outlet mole fractions:" in summary
          and "6.000 by its surface rule 'top'; first crossing 4.000, top 6.000; settled H0 3.500, deltaH 2.500" in summary,
          "summary: both compositions, the bed height by both rules, H0 and deltaH")
    spec = importlib.util.spec_from_file_location("plotMethanation",
                                                  os.path.join(PROJECT, "tutorials", "methanationBFB", "plotMethanation.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    fig = mod.make_figure(t, Y, X, None, None)
    axes = fig.get_axes()
    labels = ["CO", "H2", "CH4", "H2O", "CO2", "Ar"]
    mass = [a for a in axes if "mass fraction" in a.get_ylabel()]
    mole = [a for a in axes if "mole fraction" in a.get_ylabel()]
    check(len(mass) == 1 and len(mole) == 1 and axes.index(mass[0]) < axes.index(mole[0]),
          "figure: an outlet mass-fraction panel (Fig. 5a) before the mole-fraction one")
    for a, F, what in ((mass[0] if mass else None, Y, "mass"), (mole[0] if mole else None, X, "mole")):
        lines = a.get_lines() if a else []
        check([ln.get_label() for ln in lines] == labels
              and all(np.allclose(ln.get_ydata(), F[k]) and np.allclose(ln.get_xdata(), t) for k, ln in enumerate(lines)),
              "%s-fraction panel: one curve per species (%s), the %s fractions against time" % (what, ", ".join(labels), what))


def main():
    bubbles = os.path.abspath(sys.argv[1])
    work = tempfile.mkdtemp(prefix="bfb_postproc_")
    check_invocation(work, bubbles)
    check_control_dicts()
    check_plot(work)
    shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
