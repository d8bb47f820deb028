#!/usr/bin/python3
"""Coupling overhead: bfbReactingDEMFoam against LIGGGHTS alone, side by side.

The paper's mesh (30 x 180 x 1 cells) and a bed of 52800 catalyst spheres (0.125 mm)
with gas (the paper's feed at 673 K: case/constant/gasProperties, written here by bfbChem
transport) at 0.6 U_mf (the bed stays packed, so both runs see the same contacts),
10 CFD steps of 1e-5 s = 2000 DEM steps of 5e-8 s.  Reference: liggghtsBFB on the same
particles, the same DEM steps and fix bfb/exchange fed constant values (the coupled run's
K of the packed bed, from bfb_drag with that gas, and its interstitial velocity), run in one
'run' and, like the coupled solver drives it, in 'run 200 pre no post no' chunks.
Each is run --repeats times, alternately; medians are reported, with the coupled run's
breakdown (from its log).  Writes benchmarks/results/coupling_overhead.md.
With --np N the coupled run is decomposed (decomposePar, split across x as LIGGGHTS's
'processors * 1 1') and both runs use N MPI ranks: the gather-based particle exchange's
cost at this particle count is the 'particle gather (MPI)' phase of the breakdown.
Writes benchmarks/results/coupling_overhead_np<N>.md then.
--contact lsd (the default) runs both with pair_style gran/lsd, hooke with LIGGGHTS's
hooke/stiffness (the case as it was before gran/lsd); the results file then has the
suffix _hooke.
usage: run.py [--repeats N] [--steps N] [--np N] [--contact lsd|hooke]"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import CATALYST, drag_K, gas_properties  # noqa: E402
RESULTS = os.path.join(HERE, "..", "results")
# LIGGGHTS's own timer: its end-of-run lines ("Pair  time (%) = ...") for the run alone,
# the coupled solver's sum over its runs ("Pair  : ... s") in its timing report
TIMER_PARTS = ["Pair", "Neigh", "Comm", "Outpt", "Other"]
PHASES = ["DEM (LIGGGHTS)", "CFD solve and rest", "particle gather (MPI)", "locate", "voidage",
          "drag and hand-over", "exchange assembly"]


def timed(cmd, cwd):
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, shell=True, check=True)
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, default=10, help="CFD steps")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks")
    ap.add_argument("--contact", choices=["lsd", "hooke"], default="lsd")
    a = ap.parse_args()
    mpi = "mpirun --oversubscribe -np %d " % a.np if a.np > 1 else ""
    if os.getuid() == 0:
        os.environ.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    work = tempfile.mkdtemp(prefix="bfb_overhead_")
    case = os.path.join(work, "case")
    shutil.copytree(os.path.join(HERE, "case"), case)
    if a.contact == "hooke":
        common = os.path.join(case, "DEM", "in.common")
        text = open(common).read()
        assert "pair_style      gran/lsd\n" in text
        open(common, "w").write(text.replace("pair_style      gran/lsd\n", "pair_style      gran model hooke/stiffness "
                                             "tangential history absolute_damping on\n"))
    cd = os.path.join(case, "system", "controlDict")
    text = open(cd).read().replace("endTime         1e-4;", "endTime         %g;" % (a.steps * 1e-5))
    open(cd, "w").write(text)
    feed = ["-T", "673", "-p", "101325", "-X", "CO=0.2,H2=0.6,Ar=0.2"]   # the paper's feed
    subprocess.run(["bfbChem", "transport"] + feed + ["--foam", "--output", "constant/gasProperties"],
                   cwd=case, check=True)
    subprocess.run("liggghtsBFB -in DEM/in.init -log log.init > /dev/null && blockMesh > log.blockMesh",
                   cwd=case, shell=True, check=True)
    # LIGGGHTS alone is fed the coupled run's K in the packed bed (Gidaspow's Ergun branch at
    # the bed's eps_g) at the interstitial velocity of the inlet's superficial one.
    gas = gas_properties(float(feed[1]), float(feed[3]), feed[5])
    U = float(re.search(r"inlet\s*\{ type fixedValue; value uniform \(0 ([-0-9.e]+) 0\); \}",
                        open(os.path.join(case, "0", "U")).read()).group(1))
    eps_bed = 0.48
    exchange = "-var dragK %.10g -var uGas %.10g" % (
        drag_K("Gidaspow", eps_bed, gas.rho, gas.mu, CATALYST.d, U / eps_bed), U / eps_bed)
    if a.np > 1:
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                    "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%d 1 1); }\n" % (a.np, a.np))
        subprocess.run("decomposePar -force > log.decomposePar 2>&1", cwd=case, shell=True, check=True)
    dem_steps = a.steps * 200
    coupled, alone, chunked, plain, breakdowns = [], [], [], [], []
    timers_coupled, timers_alone = [], []
    for r in range(a.repeats):
        # The time loop only (setup excluded), as the coupling reports it; LIGGGHTS's
        # own 'Loop time' likewise.
        par = " -parallel" if a.np > 1 else ""
        subprocess.run("rm -rf [1-9]* 0.0* processor*/[1-9]* processor*/0.0* && %sbfbReactingDEMFoam%s "
                       "> log.coupled.%d 2>&1" % (mpi, par, r), cwd=case, shell=True, check=True)
        log = open(os.path.join(case, "log.coupled.%d" % r)).read()
        coupled.append(float(re.search(r"coupling steps, of ([0-9.e+-]+) s in all", log).group(1)))
        breakdowns.append({p: float(re.search(re.escape(p) + r"\s*: ([0-9.e+-]+) s", log).group(1))
                           for p in PHASES})
        parts = {k: float(re.search(r"^\s+%s\s*: ([0-9.e+-]+) s" % k, log, re.M).group(1))
                 for k in ("Pair", "Neigh", "Comm", "Output", "Other", "Modify")}
        parts["Outpt"] = parts.pop("Output")
        parts["Other"] += parts.pop("Modify")   # LIGGGHTS's own 'Other' holds the fixes
        timers_coupled.append(parts)
        subprocess.run(mpi + "liggghtsBFB -in DEM/in.plain -var demRestart DEM/restart.settled -var steps %d "
                       "-log log.plain.%d > /dev/null" % (dem_steps, r), cwd=case, shell=True, check=True)
        log = open(os.path.join(case, "log.plain.%d" % r)).read()
        plain.append(float(re.findall(r"Loop time of ([0-9.e+-]+) on", log)[-1]))
        for chunk, store in ((dem_steps, alone), (200, chunked)):
            subprocess.run(mpi + "liggghtsBFB -in DEM/in.alone -var demRestart DEM/restart.settled -var steps %d "
                           "-var chunk %d -var post %s %s -log log.alone.%d > /dev/null"
                           % (dem_steps, chunk, "yes" if chunk == dem_steps else "no", exchange, r),
                           cwd=case, shell=True, check=True)
            log = open(os.path.join(case, "log.alone.%d" % r)).read()
            store.append(sum(float(x) for x in re.findall(r"Loop time of ([0-9.e+-]+) on", log)))
            if chunk == dem_steps:
                # the last breakdown: the first is the script's 'run 0'
                timers_alone.append({k: float(re.findall(r"^%s\s+time \(%%\) = ([0-9.e+-]+)" % k, log,
                                                         re.M)[-1]) for k in TIMER_PARTS})
    n = int(re.search(r"LIGGGHTS with (\d+) particles", open(os.path.join(case, "log.coupled.0")).read()).group(1))
    c, l, lc = statistics.median(coupled), statistics.median(alone), statistics.median(chunked)
    lp = statistics.median(plain)
    med = {p: statistics.median(b[p] for b in breakdowns) for p in PHASES}
    rate = n * dem_steps / l
    lines = [
        "# Coupling overhead (benchmarks/coupling_overhead/run.py)",
        "",
        "%d particles, mesh 30 x 180 x 1, %d CFD steps = %d DEM steps; medians of %d runs each, "
        "alternating; %d MPI rank(s) on %d cores; pair style %s; %s"
        % (n, a.steps, dem_steps, a.repeats, a.np, os.cpu_count(),
           "gran/lsd" if a.contact == "lsd" else "hooke/stiffness", time.strftime("%Y-%m-%d")),
        "",
        "| run | wall time of the time loop (s) |",
        "|---|---|",
        "| plain LIGGGHTS (nve/sphere, no exchange fix) | %.3f |" % lp,
        "| LIGGGHTS alone (liggghtsBFB, exchange fix fed constants) | %.3f |" % l,
        "| LIGGGHTS alone, in the coupled run's chunks of 200 steps | %.3f |" % lc,
        "| coupled (bfbReactingDEMFoam) | %.3f |" % c,
        "| **ratio coupled / LIGGGHTS alone** | **%.3f** (target <= 1.25) |" % (c / l),
        "| ratio coupled / LIGGGHTS alone in chunks | %.3f |" % (c / lc),
        "| ratio LIGGGHTS with the exchange fix / plain (the fix's cost) | %.3f (target <= 1.10) |" % (l / lp),
        "",
        "Breakdown of the coupled run (median per phase):",
        "",
        "| phase | s | share |",
        "|---|---|---|",
    ]
    for p in PHASES:
        lines.append("| %s | %.3f | %.1f%% |" % (p, med[p], 100 * med[p] / c))
    tc = {k: statistics.median(t[k] for t in timers_coupled) for k in TIMER_PARTS}
    ta = {k: statistics.median(t[k] for t in timers_alone) for k in TIMER_PARTS}
    lines += [
        "",
        "Inside the DEM: LIGGGHTS's timer (rank 0, median per part; 'Other' holds the fixes: "
        "bfb/exchange's integration, walls, gravity):",
        "",
        "| part | alone, one run (s) | coupled, sum over its runs (s) | coupled / alone |",
        "|---|---|---|---|",
    ]
    for k in TIMER_PARTS:
        lines.append("| %s | %.3f | %.3f | %.2f |" % (k, ta[k], tc[k], tc[k] / max(ta[k], 1e-12)))
    lines.append("| loop | %.3f | %.3f | %.2f |" % (sum(ta.values()), sum(tc.values()),
                                                   sum(tc.values()) / sum(ta.values())))
    sim_seconds = a.steps * 1e-5
    per_sim_second = c / sim_seconds
    lines += [
        "",
        "LIGGGHTS alone: %.3g particle-steps per second." % rate,
        "Cost per simulated second, coupled: %.3g s of wall time (%.1f days); the paper: 7 days on 16 "
        "cores for 15 s, i.e. %.3g core-s per simulated second." % (per_sim_second, per_sim_second / 86400,
                                                                     7 * 86400 * 16 / 15),
        "",
        "All runs (s): coupled %s; alone %s; alone in chunks %s; plain %s" % (
            ["%.3f" % x for x in coupled], ["%.3f" % x for x in alone], ["%.3f" % x for x in chunked],
            ["%.3f" % x for x in plain]),
    ]
    report = "\n".join(lines) + "\n"
    print(report)
    os.makedirs(RESULTS, exist_ok=True)
    out = os.path.join(RESULTS, ("coupling_overhead" if a.np == 1 else "coupling_overhead_np%d" % a.np)
                       + ("_hooke" if a.contact == "hooke" else "") + ".md")
    with open(out + ".tmp", "w") as f:
        f.write(report)
    os.replace(out + ".tmp", out)
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
