#!/usr/bin/python3
"""The tutorials' switch from LIGGGHTS's hooke/stiffness to pair_style gran/lsd changes
nothing a study measures: beds of each contact style agree within their spread.

usage: contactSwitch.py settled|soft|fluidized [--workdir DIR] [--jobs 2]

settled    tutorials/settlingBed as a user runs it (4000 particles, 0.03 s, 1 rank), with
           three insertion seeds per style: the settled bed's height, its core solid
           fraction, the contacts per particle and the normal contact forces (k_n delta of
           the touching pairs: mean, median, 90th percentile).  A pour is chaotic, so each
           style's three seeds give its mean and spread; the styles agree when their
           difference is inside the 95% interval of the difference (Welch, t with 4
           degrees of freedom: 2.78).
soft       the methanation tutorials' DEM/in.settle (which the full variant settles with) on
           the full variant's box and contact (k_n 1000 N/m, dt t_col/50) with 4000
           particles, three seeds each: poured at k_n 1000 N/m for 0.03 s (as before)
           against poured at 100 N/m for 0.025 s (3.2 times the step) and relaxed at
           1000 N/m for 0.005 s; the same figures and the same test as 'settled'.  (A pour
           at 10 N/m packs denser: solid fraction 0.557 against 0.550, 2.8 contacts per
           particle against 3.4, outside the spread.)
fluidized  tutorials/coldBFB's quick variant as a user runs it (./Allrun -np 1, 0.4 s),
           once per style (the settling too): time averages over 0.2-0.4 s of the bed
           height (bedStatistics' surface rule) and of the pressure drop over the bed
           weight, with 95% intervals that account for the autocorrelation
           (tutorials/bfbTimeAverage.py); the styles agree when the difference is inside
           the interval of the difference, sqrt(h_1^2 + h_2^2)."""
import argparse
import concurrent.futures
import glob
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials"))
from bfbtest import check, copy_tutorial, finish  # noqa: E402
from bfbTimeAverage import time_average  # noqa: E402
sys.path.insert(0, os.path.join(HERE, "..", "..", "tutorials", "settlingBed"))
from plotBed import read_dump  # noqa: E402  (the tutorial's own reader of its dump)

STYLES = {0: "hooke/stiffness", 1: "gran/lsd"}
SEEDS = (49979687, 67867967, 86028121)  # primes, unlike the template's and the distribution's
T_95_DF4 = 2.776  # two-sided 95% Student t, 4 degrees of freedom (3 + 3 runs)
WIDTH, DEPTH, KN = 0.015, 0.0005, 1000.0


def env():
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def settled_bed_figures(dump):
    b = read_dump(dump)
    x, y, z, r = b["x"], b["y"], b["z"], b["radius"]
    dy = 2 * r.max()
    edges = np.arange(0.0, y.max() + 2 * dy, dy)
    vol, _ = np.histogram(y, bins=edges, weights=4.0 / 3.0 * np.pi * r**3)
    solid = vol / (WIDTH * DEPTH * dy)
    core = solid[: max(1, len(solid) // 2)]
    eps_s = core[1:].mean() if len(core) > 2 else core.mean()   # as tutorials/settlingBed/plotBed.py
    height = vol.sum() / (eps_s * WIDTH * DEPTH)
    # touching pairs: sort by y, compare within a window of one diameter
    order = np.argsort(y)
    p = np.stack([x, y, z], axis=1)[order]
    rr = r[order]
    forces = []
    for k in range(len(p)):
        hi = np.searchsorted(p[:, 1], p[k, 1] + 2 * rr.max(), side="right")
        d = np.linalg.norm(p[k + 1:hi] - p[k], axis=1)
        overlap = rr[k] + rr[k + 1:hi] - d
        forces.extend(KN * overlap[overlap > 0])
    forces = np.array(forces)
    return dict(height_mm=1e3 * height, solid_fraction=eps_s, contacts_per_particle=2.0 * len(forces) / len(p),
                force_mean_uN=1e6 * forces.mean(), force_median_uN=1e6 * np.median(forces),
                force_p90_uN=1e6 * np.percentile(forces, 90))


def settle(workdir, lsd, seed):
    case = copy_tutorial("settlingBed", os.path.join(tempfile.mkdtemp(dir=workdir, prefix="settle_%d_%d_" % (lsd, seed)), "case"))
    os.makedirs(os.path.join(case, "DEM", "post"), exist_ok=True)
    cmd = ["liggghtsBFB", "-in", "DEM/in.settle", "-var", "nParticles", "4000", "-var", "settleTime", "0.03",
           "-var", "lsd", str(lsd), "-var", "insertSeed", str(seed), "-log", "log.liggghts", "-screen", "none"]
    subprocess.run(cmd, cwd=case, check=True, env=env())
    log = open(os.path.join(case, "log.liggghts")).read()
    loop = sum(float(t) for t in re.findall(r"^Loop time of ([0-9.e+-]+)", log, re.M))
    figures = settled_bed_figures(os.path.join(case, "DEM", "post", "bed.settled"))
    figures["loop_s"] = loop
    return figures


def settled(a):
    runs = {}
    with concurrent.futures.ProcessPoolExecutor(a.jobs) as pool:
        futures = {(lsd, seed): pool.submit(settle, a.workdir, lsd, seed) for lsd in STYLES for seed in SEEDS}
        for key, fut in futures.items():
            runs[key] = fut.result()
    for key in sorted(runs):
        print("%-16s seed %d: %s" % (STYLES[key[0]], key[1], ", ".join("%s %.4g" % kv for kv in runs[key].items())))
    compare_groups("settled bed", runs, STYLES, ("height_mm", "solid_fraction", "contacts_per_particle",
                                                 "force_mean_uN", "force_median_uN", "force_p90_uN"))
    loops = {lsd: [runs[(lsd, s)]["loop_s"] for s in SEEDS] for lsd in STYLES}
    print("settling loop time (s, 2 runs at a time on 2 cores): hooke/stiffness %s, gran/lsd %s"
          % (" ".join("%.1f" % t for t in loops[0]), " ".join("%.1f" % t for t in loops[1])))


FULL_BOX = dict(width=0.015, height=0.09, depth=0.0005, radius=6.25e-5, nParticles=4000, kn=1000,
                dtDem=2.91338544e-06 / 50, settleTime=0.03)


def settle_methanation(workdir, soft, seed, soft_kn=100.0):
    case = copy_tutorial("methanationBFB", os.path.join(tempfile.mkdtemp(dir=workdir, prefix="soft_%d_%d_" % (soft, seed)),
                                                        "case"))
    cmd = ["liggghtsBFB", "-in", "DEM/in.settle", "-log", "log.settle", "-screen", "none", "-var", "insertSeed", str(seed),
           "-var", "lsd", "1"]
    variables = dict(FULL_BOX, settleKn=soft_kn, relaxTime=0.005) if soft else dict(FULL_BOX)
    for k, v in variables.items():
        cmd += ["-var", k, repr(v)]
    subprocess.run(cmd, cwd=case, check=True, env=env())
    log = open(os.path.join(case, "log.settle")).read()
    figures = settled_bed_figures(os.path.join(case, "DEM", "bed.settled"))
    figures["loop_s"] = sum(float(t) for t in re.findall(r"^Loop time of ([0-9.e+-]+)", log, re.M))
    figures["steps"] = sum(int(n) for n in re.findall(r"^Loop time of \S+ on \d+ procs for (\d+) steps", log, re.M))
    return figures


def compare_groups(what, runs, labels, quantities):
    for q in quantities:
        v = {g: np.array([runs[(g, s)][q] for s in SEEDS]) for g in labels}
        diff = v[1].mean() - v[0].mean()
        half = T_95_DF4 * math.sqrt(v[0].var(ddof=1) / len(SEEDS) + v[1].var(ddof=1) / len(SEEDS))
        check(abs(diff) <= half, "%s, %s: %s %.4g (seeds %s), %s %.4g (seeds %s); difference %.3g inside +-%.3g"
              % (what, q, labels[0], v[0].mean(), " ".join("%.4g" % x for x in v[0]), labels[1], v[1].mean(),
                 " ".join("%.4g" % x for x in v[1]), diff, half))


def soft(a):
    runs = {}
    with concurrent.futures.ProcessPoolExecutor(a.jobs) as pool:
        futures = {(g, seed): pool.submit(settle_methanation, a.workdir, g, seed) for g in (0, 1) for seed in SEEDS}
        for key, fut in futures.items():
            runs[key] = fut.result()
    labels = {0: "k_n 1000 N/m throughout", 1: "100 N/m, then 0.005 s at 1000 N/m"}
    for key in sorted(runs):
        print("%-34s seed %d: %s" % (labels[key[0]], key[1], ", ".join("%s %.4g" % kv for kv in runs[key].items())))
    compare_groups("settling", runs, labels, ("height_mm", "solid_fraction", "contacts_per_particle",
                                              "force_mean_uN", "force_median_uN", "force_p90_uN"))
    steps = {g: np.mean([runs[(g, s)]["steps"] for s in SEEDS]) for g in (0, 1)}
    loop = {g: np.mean([runs[(g, s)]["loop_s"] for s in SEEDS]) for g in (0, 1)}
    print("settling cost: %s %.0f steps, %.1f s; %s %.0f steps, %.1f s (x%.1f fewer steps, x%.1f less loop time; "
          "2 runs at a time on 2 cores)" % (labels[0], steps[0], loop[0], labels[1], steps[1], loop[1],
                                            steps[0] / steps[1], loop[0] / loop[1]))


def table(pattern):
    rows = []
    for path in sorted(glob.glob(pattern)):
        rows += [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith("#")]
    return np.array(rows)


def cold_run(workdir, lsd):
    case = copy_tutorial("coldBFB", os.path.join(tempfile.mkdtemp(dir=workdir, prefix="cold_%d_" % lsd), "case"))
    for script in glob.glob(os.path.join(case, "DEM", "in.*")):
        text = open(script).read()
        if re.search(r"^variable        lsd index [01]$", text, re.M):
            open(script, "w").write(re.sub(r"^variable        lsd index [01]$", "variable        lsd index %d" % lsd,
                                           text, flags=re.M))
    p = subprocess.run(["./Allrun", "-np", "1", "-noPost", "-endTime", "0.4"], cwd=case, env=env(),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0:
        print(p.stdout[-3000:])
        raise SystemExit("FAIL: coldBFB with lsd %d" % lsd)
    pp = os.path.join(case, "postProcessing")
    bed = table(os.path.join(pp, "bed", "*", "bedStatistics.dat"))
    pin = table(os.path.join(pp, "inletPressure", "*", "surfaceFieldValue.dat"))
    pout = table(os.path.join(pp, "outletPressure", "*", "surfaceFieldValue.dat"))
    n = min(len(pin), len(pout))
    settings = open(os.path.join(case, "system", "caseSettings")).read()

    def setting(key):
        return float(re.search(r"^%s\s+([^;]+);" % key, settings, re.M).group(1))
    m = 4.0 / 3.0 * math.pi * setting("radius") ** 3 * 1680.0 * setting("nParticles")
    weight = m * 9.81 / (setting("width") * setting("depth"))
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    pair = re.findall(r"Pair\s*:\s*([0-9.e+-]+) s", log)
    dem = re.findall(r"DEM \(LIGGGHTS\)\s*:?\s*([0-9.e+-]+) s", log)
    clock = re.findall(r"ClockTime = ([0-9.e+-]+) s", log)
    return dict(t_bed=bed[:, 0], height=bed[:, 4], t_p=pin[:n, 0], dp_weight=(pin[:n, 1] - pout[:n, 1]) / weight,
                pair_s=float(pair[-1]) if pair else float("nan"), dem_s=float(dem[-1]) if dem else float("nan"),
                clock_s=float(clock[-1]) if clock else float("nan"))


def fluidized(a):
    with concurrent.futures.ProcessPoolExecutor(a.jobs) as pool:
        futures = {lsd: pool.submit(cold_run, a.workdir, lsd) for lsd in STYLES}
        runs = {lsd: f.result() for lsd, f in futures.items()}
    for name, t_key, v_key, scale, unit in (("bed height", "t_bed", "height", 1e3, "mm"),
                                            ("pressure drop / bed weight", "t_p", "dp_weight", 1.0, "")):
        avg = {}
        for lsd, r in runs.items():
            sel = (r[t_key] >= 0.2) & (r[t_key] <= 0.4)
            avg[lsd] = time_average(r[v_key][sel] * scale)
        diff = avg[1]["mean"] - avg[0]["mean"]
        half = math.hypot(avg[0]["half_width_95"], avg[1]["half_width_95"])
        check(abs(diff) <= half, "fluidized coldBFB over 0.2-0.4 s, %s: hooke/stiffness %.4g +- %.2g %s "
              "(n_eff %.0f), gran/lsd %.4g +- %.2g %s (n_eff %.0f); difference %.3g inside +-%.3g"
              % (name, avg[0]["mean"], avg[0]["half_width_95"], unit, avg[0]["n_eff"], avg[1]["mean"],
                 avg[1]["half_width_95"], unit, avg[1]["n_eff"], diff, half))
    for lsd, r in runs.items():
        print("%s: solver clock %.0f s, DEM %.1f s, LIGGGHTS Pair %.1f s (2 runs at a time on 2 cores)"
              % (STYLES[lsd], r["clock_s"], r["dem_s"], r["pair_s"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("check", choices=["settled", "soft", "fluidized"])
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    a.workdir = a.workdir or tempfile.mkdtemp(prefix="bfb_contact_switch_")
    os.makedirs(a.workdir, exist_ok=True)
    {"settled": settled, "soft": soft, "fluidized": fluidized}[a.check](a)
    finish()


if __name__ == "__main__":
    main()
