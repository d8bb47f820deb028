#!/usr/bin/python3
"""Verification case 5 (thermochemistry): stiff and extreme cases stay stable.

Copies of tutorials/methanationBFB (quick variant, serial), each run for a few
milliseconds from the same settled bed:
  base      the tutorial itself: the reactor starts filled with argon, the feed
            CO:H2:Ar = 0.2:0.6:0.2 enters at 673 K (Eq. (16)'s p_CO, p_H2 -> 0 limit in
            every cell at the start, NOTES item 6);
  T900      feed, walls, initial gas and bed at 900 K (T0 of system/caseSettings);
  p10bar    10 bar: the outlet pressure and the initial pressure 1e6 Pa;
  cat100    catalyst density x100 in the reaction source only (fvOptions
            particleDensity 168000 kg/m3; the DEM keeps 1680): a 100x stiffer chemistry;
  dt10      the CFD step x10 (2e-4 s, 350 DEM sub-steps of the unchanged DEM step).
Checks per variant, at every written time (every 0.8 ms) and the end: T, p, U and the
Y_i finite; 0 <= Y_i <= 1 (to 1e-12) and |sum Y - 1| <= 1e-10; p > 0; and, at every
step (the log's min/max(T)), T > 0 and within [T0 - 5 K, T_ad + 5 K], T_ad being
bfbChem's adiabatic (h, p) equilibrium temperature of the feed at T0 (the hottest the
reaction can make the gas; all inflow, walls and the bed start at T0; measured: the gas
dips at most 0.06 K below T0, by the endothermic reverse of R1 (R1 < 0) in bed cells at
900 K and where H2 diffuses ahead of the feed into the argon); the log reports 'End'
and no 'FOAM FATAL'.  The settling (LIGGGHTS, 30-60 s) runs once, in the base variant's
Allrun; the others start bfbReactingDEMFoam directly on its DEM/restart.settled (editing
system/caseSettings before Allrun would make it settle again).  About 2 minutes.
usage: stiffExtremes.py [--keep DIR] [--endTime s]"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import bfbfoam, check, finish, read_scalar_field  # noqa: E402

TUTORIAL = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "methanationBFB")
SPECIES = ["CO", "H2", "CH4", "H2O", "CO2", "AR"]
N_CELLS = 10 * 60           # the quick variant's mesh (system/caseSettings)
WRITE_INTERVAL = 8e-4       # s: a multiple of both CFD steps (2e-5 and 2e-4 s)
FEED_X = "CO=0.2,H2=0.6,Ar=0.2"


def copy_sources(src, dst):
    """The case without results, logs, mesh, settled bed or generated files."""
    top_skip = re.compile(r"^(0|[0-9.eE+-]+|processor\d+|postProcessing|log\..*|time\.Allrun)$")

    def ignore(d, names):
        rel = os.path.relpath(d, src)
        skip = []
        for n in names:
            if rel == "." and top_skip.match(n) and n != "0.orig":
                skip.append(n)
            elif rel == "DEM" and n.startswith("restart."):
                skip.append(n)
            elif rel == "constant" and n in ("polyMesh", "thermo", "reactions", "transportProperties.chemkin"):
                skip.append(n)
            elif rel == "system" and n in ("caseSettings", "caseSettings.new", "decomposeParDict"):
                skip.append(n)
        return skip
    shutil.copytree(src, dst, ignore=ignore)


def sub(path, pattern, repl, count=1):
    """Replaces a regex in a file; stops the test if it does not match (the tutorial changed)."""
    text = open(path).read()
    new, n = re.subn(pattern, repl, text, count=count, flags=re.M)
    if n == 0:
        raise SystemExit("FAIL: %s: no match for %r (has the tutorial changed?)" % (path, pattern))
    open(path, "w").write(new)


def setting(case, key):
    return float(re.search(r"^%s\s+([^;]+);" % key, open(os.path.join(case, "system", "caseSettings")).read(),
                           re.M).group(1))


def read_vector_field(path, n_cells):
    return bfbfoam.read_field_file(path, n_cells)


def time_dirs(case):
    return sorted((d for d in os.listdir(case) if re.match(r"^[0-9.eE+-]+$", d) and float(d) > 0), key=float)


def run_solver(case):
    """The coupled run of Allrun, serially, from the settled bed already in the case."""
    for d in time_dirs(case) + ["0", "postProcessing"]:
        shutil.rmtree(os.path.join(case, d), ignore_errors=True)
    for f in os.listdir(os.path.join(case, "DEM")):
        if re.match(r"^restart\.[0-9]", f):
            os.remove(os.path.join(case, "DEM", f))
    shutil.copytree(os.path.join(case, "0.orig"), os.path.join(case, "0"))


def examine(name, case, wall, T0, p0):
    log = open(os.path.join(case, "log.bfbReactingDEMFoam"), errors="replace").read()
    ok_log = re.search(r"^End\s*$", log, re.M) is not None and "FOAM FATAL" not in log
    check(ok_log, "%s: the log reports 'End' and no 'FOAM FATAL'" % name)
    times = time_dirs(case)
    endTime = setting(case, "endTime")
    check(len(times) >= 2 and abs(float(times[-1]) - endTime) < 1e-9,
          "%s: %d written times, the last at t = %s s" % (name, len(times), times[-1] if times else "-"))
    # Every written time: finite fields, bounded and normalised Y, p > 0
    finite, ymin, ymax, ysum, pmin, pmax, Tf = True, 1.0, 0.0, 0.0, np.inf, 0.0, []
    for t in times:
        d = os.path.join(case, t)
        Y = {s: read_scalar_field(os.path.join(d, s), N_CELLS) for s in SPECIES}
        T = read_scalar_field(os.path.join(d, "T"), N_CELLS)
        p = read_scalar_field(os.path.join(d, "p"), N_CELLS)
        U = read_vector_field(os.path.join(d, "U"), N_CELLS)
        finite &= all(np.all(np.isfinite(a)) for a in list(Y.values()) + [T, p, U])
        ymin = min(ymin, min(Y[s].min() for s in SPECIES))
        ymax = max(ymax, max(Y[s].max() for s in SPECIES))
        ysum = max(ysum, np.abs(sum(Y[s] for s in SPECIES) - 1).max())
        pmin, pmax = min(pmin, p.min()), max(pmax, p.max())
        Tf += [T.min(), T.max()]
    check(finite, "%s: T, p, U, Y finite at all %d written times" % (name, len(times)))
    check(ymin >= -1e-12 and ymax <= 1 + 1e-12 and ysum <= 1e-10,
          "%s: 0 <= Y <= 1 (min %.3g, max %.12g) and |sum Y - 1| = %.2e (<= 1e-10)" % (name, ymin, ymax, ysum))
    check(pmin > 0, "%s: p > 0: %.6g .. %.6g Pa" % (name, pmin, pmax))
    # Every step: the log's min/max(T)
    mm = np.array(re.findall(r"^min/max\(T\) = (\S+), (\S+)", log, re.M), dtype=float)
    T_ad = json.loads(subprocess.run(["bfbChem", "equilibrium", "--adiabatic", "-T", repr(T0), "-p", repr(p0),
                                      "-X", FEED_X, "--json"], stdout=subprocess.PIPE,
                                     universal_newlines=True, check=True).stdout)["T_K"]
    Tmin = min(mm[:, 0].min(), min(Tf)) if len(mm) else float("nan")
    Tmax = max(mm[:, 1].max(), max(Tf)) if len(mm) else float("nan")
    check(len(mm) > 0 and np.all(np.isfinite(mm)) and Tmin > 0 and Tmin > T0 - 5 and Tmax < T_ad + 5,
          "%s: T within [T0 - 5, T_ad + 5] = [%.0f, %.1f] K at all %d steps: %.4f .. %.4f K"
          % (name, T0 - 5, T_ad + 5, len(mm), Tmin, Tmax))
    steps = len(re.findall(r"^Time = ", log, re.M))
    last = times[-1] if times else None
    co = read_scalar_field(os.path.join(case, last, "CO"), N_CELLS) if last else np.zeros(1)
    ch4 = read_scalar_field(os.path.join(case, last, "CH4"), N_CELLS) if last else np.zeros(1)
    print("SUMMARY %-7s T %.2f .. %.2f K, min Y %.3g, max |sum Y - 1| %.2e, p %.6g .. %.6g Pa, "
          "max Y_CO %.3g, max Y_CH4 %.3g, %d steps, %.1f s wall"
          % (name, Tmin, Tmax, ymin, ysum, pmin, pmax, co.max(), ch4.max(), steps, wall))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    ap.add_argument("--endTime", type=float, default=0.004)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_stiffExtremes_")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")

    # Base: Allrun settles the bed and runs; ASCII output at full precision, written every
    # WRITE_INTERVAL (the controlDict is not generated by Allrun, so edits made before it stay)
    base = os.path.join(work, "base")
    shutil.rmtree(base, ignore_errors=True)
    copy_sources(TUTORIAL, base)
    cd = os.path.join(base, "system", "controlDict")
    sub(cd, r"^writeFormat\s+\S+;", "writeFormat     ascii;")
    sub(cd, r"^writePrecision\s+\S+;", "writePrecision  17;")
    sub(cd, r"^writeInterval\s+\S+;", "writeInterval   %.10g;" % WRITE_INTERVAL)
    sub(cd, r"^timePrecision\s+\S+;", "timePrecision   10;")
    t0 = time.time()
    p = subprocess.run(["./Allrun", "-np", "1", "-endTime", repr(a.endTime), "-noPost"], cwd=base, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    wall = time.time() - t0
    print(p.stdout.strip())
    if not check(p.returncode == 0 and os.path.isfile(os.path.join(base, "DEM", "restart.settled")),
                 "base: Allrun settled the bed and ran (%.1f s wall, settling included)" % wall):
        finish()
    T0 = setting(base, "T0")
    dtCfd, dtDem = setting(base, "dtCfd"), setting(base, "dtDem")
    # the solver's own wall time, without the settling
    ex = re.findall(r"^ExecutionTime = (\S+) s", open(os.path.join(base, "log.bfbReactingDEMFoam")).read(), re.M)
    examine("base", base, float(ex[-1]) if ex else wall, T0, 101325.0)

    def variant(name, edit, p0=101325.0):
        case = os.path.join(work, name)
        shutil.rmtree(case, ignore_errors=True)
        # the base's generated files come along: caseSettings, mesh, thermo, settled bed
        shutil.copytree(base, case, ignore=lambda d, names: [
            n for n in names if d == base and (re.match(r"^([0-9.eE+-]+|processor\d+|postProcessing|log\..*)$", n)
                                               and n != "0.orig")])
        run_solver(case)
        edit(case)
        t1 = time.time()
        with open(os.path.join(case, "log.bfbReactingDEMFoam"), "w") as log:
            rc = subprocess.run(["bfbReactingDEMFoam"], cwd=case, env=env, stdout=log,
                                stderr=subprocess.STDOUT).returncode
        wall = time.time() - t1
        check(rc == 0, "%s: bfbReactingDEMFoam exited with %d (%.1f s wall)" % (name, rc, wall))
        examine(name, case, wall, setting(case, "T0"), p0)

    cs = lambda c: os.path.join(c, "system", "caseSettings")   # noqa: E731

    def hot(c):
        # 0/T (initial gas, walls, inlet) and the DEM's initial and environment
        # temperatures read T0 from caseSettings when the run starts
        sub(cs(c), r"^T0\s+\S+;", "T0             900;")

    def high_pressure(c):
        pf = os.path.join(c, "0", "p")
        sub(pf, r"^internalField\s+uniform\s+\S+;", "internalField   uniform 1e6;")
        sub(pf, r"(outlet\s*\{[^}]*value\s+uniform\s+)[^;]+;", r"\g<1>1e6;")

    def dense_catalyst(c):
        sub(os.path.join(c, "constant", "fvOptions"), r"^(\s*particleDensity\s+)\S+;", r"\g<1>168000;")

    def big_step(c):
        # the CFD step x10 with the DEM step unchanged: 10x the sub-steps, still an integer
        n = round(10 * dtCfd / dtDem)
        check(abs(10 * dtCfd / dtDem - n) < 1e-6 * n, "dt10: CFD step %.3g s = %d DEM steps" % (10 * dtCfd, n))
        sub(cs(c), r"^dtCfd\s+\S+;", "dtCfd          %.10g;" % (10 * dtCfd))

    variant("T900", hot)
    variant("p10bar", high_pressure, p0=1e6)
    variant("cat100", dense_catalyst)
    variant("dt10", big_step)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
