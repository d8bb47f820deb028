#!/usr/bin/python3
"""DEM step with pair_style gran/lsd against LIGGGHTS's hooke/stiffness, side by side.

Both under the same fix contact/lsd (Table 2's contact), walls fix wall/gran, gravity,
nve/sphere.  Beds:
  packed     benchmarks/liggghts_heat_cost's bed (52 390 particles, fcc, settled; built here
             by its in.bed if missing), k_n 1000 N/m, dt 5e-8 s;
  fluidized  the quick methanation tutorial's particles (4400) from its coupled run's DEM
             restart at 0.2 s (tutorials/methanationBFB/DEM/restart.0.2, written by
             ./Allrun), k_n 10 N/m, dt 5.714e-7 s, lid on.  Without the gas the bed starts to
             fall back, but over the measured 1e-2 s it keeps the fluidized contact count.
Each configuration runs in one process (in.paired): --rounds pairs of --steps steps with A
then B, after a warm-up; the ratio of each pair's loop times (A/B) and of LIGGGHTS's timer
parts (Pair, Neigh, Comm, Other) are given as medians with their range.  1 and 2 ranks.
--tune adds LIGGGHTS's own settings for gran/lsd (B against A = the tutorials' settings):
neighbour skin, atom sorting interval and bin size, the rebuild check's interval.  Writes benchmarks/results/dem_contact.md
and .json (temporary files, then renamed).

--coupled T runs the quick methanation tutorial as a user does (./Allrun -np 2 -endTime T
-noPost, in a copy, its settling included) with each pair style, one after the other, and
reports the solver's wall time, its DEM phase and LIGGGHTS's timer parts.

usage: run.py --launcher build/bin/liggghtsBFB [--rounds 7] [--steps N] [--ranks 1,2] [--tune]
              [--beds packed,fluidized] [--fluidized RESTART] [--coupled T] [--paired-from JSON]"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
RESULTS = os.path.join(ROOT, "benchmarks", "results")
BED_DIR = os.path.join(ROOT, "benchmarks", "liggghts_heat_cost", "bed")
HOOKE = 'if "1 > 0" then "pair_style gran model hooke/stiffness tangential history absolute_damping on" "pair_coeff * *"'
LSD = 'if "1 > 0" then "pair_style gran/lsd" "pair_coeff * *"'
# The whole DEM step as LIGGGHTS gives it (A) and as the product does (B): B also
# integrates with fix nve/sphere/bfb, gravity in its kicks (bit-identical to fix gravity +
# nve/sphere, liggghts_lsd_integrate).  in.setup defines fix gravity and nve/sphere.
NVE = ('"unfix integrate" "fix gravity all gravity 9.81 vector 0.0 -1.0 0.0" '
       '"fix integrate all nve/sphere"')
NVE_BFB = '"unfix integrate" "unfix gravity" "fix integrate all nve/sphere/bfb gravity 9.81 vector 0.0 -1.0 0.0"'
HOOKE_STEP = HOOKE + " " + NVE
LSD_STEP = LSD + " " + NVE_BFB
LSD_SCALAR = 'if "1 > 0" then "pair_style gran/lsd simd no" "pair_coeff * *"'
PARTS = ["Pair", "Neigh", "Comm", "Outpt", "Other"]
BEDS = {
    "packed": dict(restart=os.path.join(BED_DIR, "restart.bed"), kn=1000, dt=5e-8, lid=0, steps=200, warmup=1100,
                   label="packed bed, 52 390 particles, k_n 1000 N/m, dt 5e-8 s"),
    "fluidized": dict(restart=os.path.join(ROOT, "tutorials", "methanationBFB", "DEM", "restart.0.2"), kn=10,
                      dt=5.714285714e-7, lid=1, steps=2000, warmup=1100,
                      label="fluidized quick bed (coupled run at 0.2 s), 4400 particles, k_n 10 N/m, dt 5.71e-7 s"),
}


def tuning():
    """(label, setup command, A, B): B changes one setting of A (gran/lsd both)."""
    return [("skin 0.12 d (1.5e-5 m)", LSD, "neighbor 2.5e-5 bin", "neighbor 1.5e-5 bin"),
            ("skin 0.32 d (4e-5 m)", LSD, "neighbor 2.5e-5 bin", "neighbor 4e-5 bin"),
            ("sort every 100 steps", LSD, "atom_modify sort 1000 0.0", "atom_modify sort 100 0.0"),
            ("sort bins of 1 d (1.25e-4 m)", LSD, "atom_modify sort 1000 0.0", "atom_modify sort 1000 1.25e-4"),
            ("rebuild check every 5 steps", LSD, "neigh_modify delay 0 every 1 check yes",
             "neigh_modify delay 0 every 5 check yes"),
            ("four contacts at a time (AVX2) against scalar", "print scalar", LSD_SCALAR, LSD),
            ("nve/sphere/bfb with its gravity against fix gravity + nve/sphere", LSD, 'if "1 > 0" then ' + NVE,
             'if "1 > 0" then ' + NVE_BFB)]


def env():
    e = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
             OMPI_MCA_rmaps_base_oversubscribe="1")
    return e


def build_bed(launcher):
    if os.path.exists(BEDS["packed"]["restart"]):
        return
    os.makedirs(BED_DIR, exist_ok=True)
    print("building the packed bed (benchmarks/liggghts_heat_cost/in.bed) ...", flush=True)
    subprocess.run([launcher, "-in", os.path.join(ROOT, "benchmarks", "liggghts_heat_cost", "in.bed"), "-log",
                    "log.bed", "-screen", "none"], cwd=BED_DIR, check=True, env=env())


def blocks(log):
    """[(loop time s, steps, {part: s}), ...] for every run of the log, in order."""
    out = []
    for m in re.finditer(r"^Loop time of ([0-9.e+-]+) on \d+ procs for (\d+) steps", log, re.M):
        rest = log[m.end():m.end() + 1500]
        parts = {}
        for p in PARTS:
            q = re.search(r"^%s\s+time \(%%\) = ([0-9.e+-]+)" % p, rest, re.M)
            parts[p] = float(q.group(1)) if q else 0.0
        out.append((float(m.group(1)), int(m.group(2)), parts))
    return out


def paired(launcher, bed, ranks, rounds, setup, a, b, steps=None):
    spec = BEDS[bed]
    steps = steps or spec["steps"]
    work = tempfile.mkdtemp(prefix="bfb_dem_contact_")
    cmd = [launcher, "-in", os.path.join(HERE, "in.paired"), "-log", "log.liggghts", "-screen", "none"]
    variables = dict(here=HERE, restart=spec["restart"], kn=spec["kn"], dt=spec["dt"], lid=spec["lid"],
                     rounds=rounds, steps=steps, warmup=spec["warmup"], setA=a, setB=b, setup=setup)
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
    t0 = time.time()
    subprocess.run(cmd, cwd=work, check=True, env=env(), stdout=subprocess.DEVNULL)
    log = open(os.path.join(work, "log.liggghts")).read()
    runs = [r for r in blocks(log) if r[1] == steps]
    pairs = [(runs[2 * k], runs[2 * k + 1]) for k in range(len(runs) // 2)]
    if len(pairs) != rounds:
        raise SystemExit("%s: expected %d pairs of %d-step runs, found %d" % (work, rounds, steps, len(pairs)))
    atoms = int(re.findall(r"for \d+ steps with (\d+) atoms", log)[-1])
    neighs = re.findall(r"^Neighs:\s+(\d+)", log, re.M)

    def med(values):
        return dict(median=statistics.median(values), min=min(values), max=max(values))
    res = dict(bed=bed, ranks=ranks, rounds=rounds, steps=steps, atoms=atoms, wall_s=time.time() - t0,
               listed_pairs_per_rank=int(neighs[-1]) if neighs else None,
               loop_ratio=med([p[0][0] / p[1][0] for p in pairs]),
               loop_A_s_per_step=statistics.median(p[0][0] / steps for p in pairs),
               loop_B_s_per_step=statistics.median(p[1][0] / steps for p in pairs))
    for part in PARTS:
        res[part + "_A_s_per_step"] = statistics.median(p[0][2][part] / steps for p in pairs)
        res[part + "_B_s_per_step"] = statistics.median(p[1][2][part] / steps for p in pairs)
        if all(p[1][2][part] > 0 for p in pairs):
            res[part + "_ratio"] = med([p[0][2][part] / p[1][2][part] for p in pairs])
    res["pair_share_A"] = statistics.median(p[0][2]["Pair"] / p[0][0] for p in pairs)
    return res


def coupled_run(end_time, lsd):
    """One run of the quick methanation tutorial with pair style hooke/stiffness (lsd 0) or
    gran/lsd (1), in a fresh copy: its figures."""
    from bfbtest import copy_tutorial
    case = copy_tutorial("methanationBFB", os.path.join(tempfile.mkdtemp(prefix="bfb_dem_contact_coupled_"), "case"))
    for script in ("in.settle", "in.liggghts"):
        path = os.path.join(case, "DEM", script)
        text = open(path).read()
        open(path, "w").write(re.sub(r"^variable        lsd index [01]$", "variable        lsd index %d" % lsd, text,
                                     flags=re.M))
    t0 = time.time()
    subprocess.run(["./Allrun", "-np", "2", "-endTime", repr(end_time), "-noPost"], cwd=case, check=True,
                   env=env(), stdout=subprocess.DEVNULL)
    wall = time.time() - t0
    log = open(os.path.join(case, "log.bfbReactingDEMFoam")).read()
    settle = open(os.path.join(case, "log.settle")).read()

    def seconds(pattern, text=log):
        m = re.findall(pattern, text)
        return float(m[-1]) if m else float("nan")
    out = dict(allrun_s=wall, clock_s=seconds(r"ClockTime = ([0-9.e+-]+) s"),
               dem_s=seconds(r"DEM \(LIGGGHTS\)\s*:\s*([0-9.e+-]+) s"),
               loop_s=seconds(r"LIGGGHTS's loop time ([0-9.e+-]+) s"),
               settle_loop_s=sum(float(x) for x in re.findall(r"^Loop time of ([0-9.e+-]+)", settle, re.M)))
    for part in ("Pair", "Neigh", "Comm", "Other"):
        out[part + "_s"] = seconds(r"%s\s*:\s*([0-9.e+-]+) s \(" % part)
    print("coupled quick tutorial, %s: ./Allrun %.0f s, solver %.0f s, DEM %.1f s, Pair %.1f s" % (
        "gran/lsd" if lsd else "hooke/stiffness", wall, out["clock_s"], out["dem_s"], out["Pair_s"]), flush=True)
    return out


def coupled(end_time, rounds):
    """The quick methanation tutorial with each style, alternating, rounds times:
    {0: medians, 1: medians, "runs": [[hooke figures, lsd figures], ...]}.  A coupled run
    is chaotic and the host shared: one run each says little."""
    sys.path.insert(0, os.path.join(ROOT, "tests", "python"))
    runs = [[coupled_run(end_time, lsd) for lsd in (0, 1)] for _ in range(rounds)]
    out = {"runs": runs}
    for lsd in (0, 1):
        out[lsd] = {k: statistics.median(r[lsd][k] for r in runs) for k in runs[0][lsd]}
    out["solver_ratio"] = [r[0]["clock_s"] / r[1]["clock_s"] for r in runs]
    out["dem_ratio"] = [r[0]["dem_s"] / r[1]["dem_s"] for r in runs]
    return out


def atomic_write(path, text):
    tmp = path + ".tmp.%d" % os.getpid()
    with open(path + ".tmp.%d" % os.getpid(), "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def fmt_range(r):
    return "%.2f (%.2f-%.2f)" % (r["median"], r["min"], r["max"])


def report(results, args, coupled_runs=None, end_time=None):
    lines = ["# DEM contact: pair_style gran/lsd against hooke/stiffness", "",
             "`/usr/bin/python3 benchmarks/dem_contact/run.py %s` on %s; nothing else of ours running unless "
             "said below. Ratios are A/B of each round's two runs (A: Debian's `pair_style gran model hooke/stiffness "
             "tangential history absolute_damping on`, B: `pair_style gran/lsd`; same fix contact/lsd, walls and "
             "steps), medians over the rounds with their range. p, the pair share, is the pair style's fraction of "
             "hooke/stiffness's step: a pair speed-up s gives the whole step 1/(1 - p + p/s), so 1.5x needs "
             "s >= p/(p - 1/3) and is out of reach for p < 1/3. 'Other' is LIGGGHTS's remainder: the fixes (walls, "
             "integration, gravity) and, on 2 ranks, the wait for the slower rank."
             % (" ".join(args), time.strftime("%Y-%m-%d")), ""]
    for bed in BEDS:
        steps = [r for r in results if r["bed"] == bed and r["kind"] == "step"]
        rows = [r for r in results if r["bed"] == bed and r["kind"] == "contact"]
        if steps:
            lines += ["## %s: the whole DEM step" % BEDS[bed]["label"], "",
                      "A: LIGGGHTS's own (hooke/stiffness, fix gravity, fix nve/sphere); B: the product's (gran/lsd, "
                      "fix nve/sphere/bfb with gravity in its kicks). Same fix contact/lsd and walls.", "",
                      "| ranks | rounds x steps | whole step A/B | Pair A/B | Other A/B | ms/step A, B | "
                      "particle-steps/s per core A, B |", "|---|---|---|---|---|---|---|"]
            for r in steps:
                pps = [r["atoms"] / (r[k] * r["ranks"]) for k in ("loop_A_s_per_step", "loop_B_s_per_step")]
                lines.append("| %d | %d x %d | %s | %s | %s | %.3f, %.3f | %.2e, %.2e |" % (
                    r["ranks"], r["rounds"], r["steps"], fmt_range(r["loop_ratio"]), fmt_range(r["Pair_ratio"]),
                    fmt_range(r["Other_ratio"]) if "Other_ratio" in r else "-", 1e3 * r["loop_A_s_per_step"],
                    1e3 * r["loop_B_s_per_step"], pps[0], pps[1]))
            lines.append("")
        if not rows:
            continue
        lines += ["## %s: the contact alone" % BEDS[bed]["label"], "",
                  "| ranks | rounds x steps | whole step A/B | Pair A/B | Pair ms/step A, B | Other A/B | "
                  "pair share p (A) | pair speed-up 1.5x needs | whole step at the measured pair speed-up | "
                  "particle-steps/s per core A, B |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            pps = [r["atoms"] / (r[k] * r["ranks"]) for k in ("loop_A_s_per_step", "loop_B_s_per_step")]
            p, sp = r["pair_share_A"], r["Pair_ratio"]["median"]
            needs = "%.2f" % (p / (p - 1.0 / 3.0)) if p > 1.0 / 3.0 else "unreachable (p < 1/3)"
            lines.append("| %d | %d x %d | %s | %s | %.3f, %.3f | %s | %.2f | %s | %.2f | %.2e, %.2e |" % (
                r["ranks"], r["rounds"], r["steps"], fmt_range(r["loop_ratio"]), fmt_range(r["Pair_ratio"]),
                1e3 * r["Pair_A_s_per_step"], 1e3 * r["Pair_B_s_per_step"],
                fmt_range(r["Other_ratio"]) if "Other_ratio" in r else "-", p, needs, 1.0 / (1.0 - p + p / sp),
                pps[0], pps[1]))
        lines.append("")
    tune = [r for r in results if r["kind"] == "tune"]
    if tune:
        lines += ["## LIGGGHTS's settings with gran/lsd (1 rank; A: the tutorials' settings, skin 2.5e-5 m = 0.2 d, "
                  "sort every 1000 steps in bins of half the cutoff)", "",
                  "| bed | B | whole step A/B | Pair A/B | Neigh ms/step A, B |", "|---|---|---|---|---|"]
        for r in tune:
            lines.append("| %s | %s | %s | %s | %.3f, %.3f |" % (
                r["bed"], r["label"], fmt_range(r["loop_ratio"]),
                fmt_range(r["Pair_ratio"]) if "Pair_ratio" in r else "-",
                1e3 * r["Neigh_A_s_per_step"], 1e3 * r["Neigh_B_s_per_step"]))
        lines.append("")
    if coupled_runs:
        h, l = coupled_runs[0], coupled_runs[1]
        n = len(coupled_runs["runs"])
        lines += ["## The coupled quick methanation tutorial (./Allrun -np 2 -endTime %g -noPost, its settling "
                  "included; %d runs of each, alternating; medians)" % (end_time, n), "",
                  "Per round, hooke/stiffness's over gran/lsd's: solver wall time %s, its DEM phase %s." % (
                      ", ".join("%.2f" % x for x in coupled_runs["solver_ratio"]),
                      ", ".join("%.2f" % x for x in coupled_runs["dem_ratio"])), "",
                  "| | hooke/stiffness | gran/lsd | ratio |", "|---|---|---|---|"]
        for key, label in (("allrun_s", "./Allrun wall time (s)"), ("settle_loop_s", "settling, LIGGGHTS loop (s)"),
                           ("clock_s", "coupled solver wall time (s)"), ("dem_s", "its DEM phase (s)"),
                           ("loop_s", "LIGGGHTS's loop (s)"), ("Pair_s", "  Pair (s)"), ("Neigh_s", "  Neigh (s)"),
                           ("Comm_s", "  Comm (s)"), ("Other_s", "  Other: the fixes (s)")):
            lines.append("| %s | %.1f | %.1f | %.2f |" % (label, h[key], l[key], h[key] / l[key] if l[key] else 0))
        lines.append("")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "bin", "liggghtsBFB"))
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--steps", type=int, default=0, help="steps per run (default: per bed)")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--beds", default="packed,fluidized")
    ap.add_argument("--tune", action="store_true")
    ap.add_argument("--output", default=os.path.join(RESULTS, "dem_contact"))
    ap.add_argument("--fluidized", default=BEDS["fluidized"]["restart"],
                    help="the fluidized bed's DEM restart (default: the quick tutorial's at 0.2 s)")
    ap.add_argument("--coupled-rounds", type=int, default=3, help="alternating runs of each style (medians)")
    ap.add_argument("--paired-from", default="",
                    help="take the paired results of the beds not measured now from this earlier .json")
    ap.add_argument("--coupled", type=float, default=0.0, help="simulated time of the coupled tutorial runs (0: none)")
    a = ap.parse_args()
    BEDS["fluidized"]["restart"] = os.path.abspath(a.fluidized)
    build_bed(a.launcher)
    beds = [b for b in a.beds.split(",") if b]
    if "fluidized" in beds and not os.path.exists(BEDS["fluidized"]["restart"]):
        raise SystemExit("fluidized: no %s; run tutorials/methanationBFB/Allrun first" % BEDS["fluidized"]["restart"])
    for bed in beds:
        if not os.path.exists(BEDS[bed]["restart"]):
            raise SystemExit("%s: no restart %s (the fluidized bed comes from ./Allrun's quick methanation run)"
                             % (bed, BEDS[bed]["restart"]))
    results = []
    for bed in beds:
        for ranks in [int(x) for x in a.ranks.split(",")]:
            for kind, label, ca, cb in (("contact", "hooke/stiffness vs gran/lsd", HOOKE, LSD),
                                        ("step", "LIGGGHTS's step vs the product's", HOOKE_STEP, LSD_STEP)):
                r = paired(a.launcher, bed, ranks, a.rounds, "print " + kind, ca, cb, a.steps or None)
                r.update(kind=kind, label=label)
                results.append(r)
                print("%s, %d rank(s), %s: whole step %s, Pair %s (%.0f s)" % (
                    bed, ranks, label, fmt_range(r["loop_ratio"]), fmt_range(r["Pair_ratio"]), r["wall_s"]),
                    flush=True)
        if a.tune:
            for label, setup, ca, cb in tuning():
                r = paired(a.launcher, bed, 1, a.rounds, setup, ca, cb, a.steps or None)
                r.update(kind="tune", label=label)
                results.append(r)
                print("%s, tune %s: whole step %s" % (bed, label, fmt_range(r["loop_ratio"])), flush=True)
    if a.paired_from:
        with open(a.paired_from) as f:
            results += [r for r in json.load(f)["paired"] if r["bed"] not in beds]
    coupled_runs = coupled(a.coupled, a.coupled_rounds) if a.coupled > 0 else None
    os.makedirs(RESULTS, exist_ok=True)
    atomic_write(a.output + ".json", json.dumps(dict(paired=results, coupled=coupled_runs), indent=1) + "\n")
    atomic_write(a.output + ".md", report(results, sys.argv[1:], coupled_runs, a.coupled))
    print("wrote %s.md" % a.output)


if __name__ == "__main__":
    main()
