#!/usr/bin/python3
"""benchmarks/liggghts_heat_cost: DEM step cost of fix heat/gran/bfb, and its sub-cycling error.

usage: run_benchmark.py --launcher PATH [--repeat 9] [--steps 100] [--heat-steps 200000]
                        [--error-ycut 1.0] [--skip-bed] [--skip-cost] [--skip-error]

1. bed: in.bed packs the paper's bed (5.2e4 particles of 0.125 mm, 15 x 11 x 0.5 mm, fcc
   of touching spheres, then 2000 steps of settling under gravity) into bed/restart.bed (cached;
   --skip-bed reuses it).
2. cost: in.cost from that restart, 'steps' DEM steps per measurement, serial, for plain
   LIGGGHTS (no heat fix) and each heat mode / all modes at every 1 and every 10, and
   'exchange': fix bfb/exchange (momentum, constant K and u_g) in place of nve/sphere, no
   heat fix.  Each configuration in one process (in.paired): 'repeat' pairs of 'steps'
   plain steps and 'steps' steps with the configuration; the cost is the median over the
   pairs of the ratio of their LIGGGHTS loop times (the host is shared: drifts slower
   than a pair cancel).
3. error: all modes at every 1, 10 and 100 for 'heat-steps' steps (0.01 s at dt = 5e-8 s),
   side by side, on the slab y < error-ycut of the bed (default: all of it); Temp dumped
   every heat-steps/4; the every-10 and every-100 temperatures against every 1.
Writes ../results/liggghts_heat_cost.json and .md.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "results")
BASE = "fix heat all heat/gran/bfb initial_temperature 300"
MODES = {
    "conduction": "conduction yes",
    "pgp": "pgp yes gas_conductivity 0.1",
    "radiation": "radiation yes emissivity 0.7 tenv 673",
}
ALL = " ".join(MODES.values())
EXCHANGE = "fix exchange all bfb/exchange drag_coefficient 2.87e-7 gas_velocity 0 0.00625 0"


def env():
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                OMPI_MCA_rmaps_base_oversubscribe="1")


def liggghts(launcher, infile, workdir, variables, ranks=1):
    cmd = [launcher, "-in", os.path.join(HERE, infile), "-log", "log.liggghts", "-screen", "none", "-var", "here", HERE]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if ranks > 1:
        cmd = ["mpirun", "--oversubscribe", "-np", str(ranks)] + cmd
    os.makedirs(workdir, exist_ok=True)
    p = subprocess.run(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, errors="replace", env=env())
    log = open(os.path.join(workdir, "log.liggghts")).read() if os.path.exists(os.path.join(workdir, "log.liggghts")) else ""
    if p.returncode != 0:
        sys.exit("run failed in %s:\n%s\n%s" % (workdir, p.stdout[-2000:], log[-2000:]))
    return log


def loop_times(log):
    """(seconds per step, steps) of every run in a LIGGGHTS log, in order"""
    return [(float(t) / int(n) if int(n) else 0.0, int(n))
            for t, n in re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps", log)]


def pair_times(log):
    """seconds per step in the pair style (LIGGGHTS's 'Pair time') of every run, in order"""
    return [float(t) for t in re.findall(r"^Pair  time \(%\) = (\S+)", log, re.M)]


def loop_time(log):
    return loop_times(log)[-1][0]


def read_dump(path):
    frames, lines, k = {}, open(path).read().split("\n"), 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step, n = int(lines[k + 1]), int(lines[k + 3])
            d = np.array([list(map(float, l.split())) for l in lines[k + 9:k + 9 + n]])
            frames[step] = d[np.argsort(d[:, 0])]
            k += 9 + n
        else:
            k += 1
    return frames


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--launcher", required=True)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--heat-steps", type=int, default=200000)
    ap.add_argument("--error-ycut", type=float, default=1.0, help="m; error runs on the slab below it")
    ap.add_argument("--skip-bed", action="store_true")
    ap.add_argument("--skip-cost", action="store_true")
    ap.add_argument("--skip-error", action="store_true")
    ap.add_argument("--only", default=None,
                    help="comma-separated configurations (e.g. 'exchange,all every 10'): a closer look at a "
                         "few, kept beside the full table as 'cost_focus'")
    a = ap.parse_args()
    a.launcher = os.path.abspath(a.launcher)  # the runs start in their own folders
    os.makedirs(RESULTS, exist_ok=True)
    out_json = os.path.join(RESULTS, "liggghts_heat_cost.json")
    result = json.load(open(out_json)) if os.path.exists(out_json) else {}
    restart = os.path.join(HERE, "bed", "restart.bed")
    if not (a.skip_bed and os.path.exists(restart)):
        t0 = time.time()
        liggghts(a.launcher, "in.bed", os.path.join(HERE, "bed"), {}, ranks=2)
        print("bed: %.0f s" % (time.time() - t0), flush=True)
    logs = [os.path.join(HERE, "bed", f) for f in ("log.liggghts", "log.bed")]
    log = "".join(open(f).read() for f in logs if os.path.exists(f))
    result["bed"] = {"restart": os.path.relpath(restart, os.path.join(HERE, "..", "..")),
                     "atoms": int(re.findall(r"Created (\d+) atoms", log)[-1]) if log else None}

    if not a.skip_cost:
        configs = {}
        for every in (1, 10):
            for name, words in MODES.items():
                configs["%s every %d" % (name, every)] = "%s %s every %d" % (BASE, words, every)
            configs["all every %d" % every] = "%s %s every %d" % (BASE, ALL, every)
        # fix bfb/exchange in place of nve/sphere (it integrates the particles itself), fed
        # the constants of benchmarks/coupling_overhead (K of the packed bed, half U_mf)
        configs["exchange"] = EXCHANGE
        # The host is shared (other tenants: plain LIGGGHTS's step time was seen to vary by
        # 9-18 ms between runs a minute apart on a machine otherwise idle), so each
        # configuration is measured in one process against plain steps seconds apart
        # (in.paired: 'repeat' pairs of 'steps' plain steps, then 'steps' with the
        # configuration): the ratio of each pair's LIGGGHTS loop times (setup excluded),
        # median over the pairs.
        def paired(name, fix):
            if fix == EXCHANGE:
                test = 'if "1 > 0" then "unfix integrate" "%s"' % fix
                undo = 'if "1 > 0" then "unfix exchange" "fix integrate all nve/sphere"'
            else:
                test = 'if "1 > 0" then "%s" "run 0" "set region hot property/atom Temp 673"' % fix
                undo = "unfix heat"
            v = dict(restart=restart, steps=a.steps, rounds=a.repeat, dumpEvery=0, hasTemp=0,
                     heatFix='print "paired measurement: %s"' % name, testFix=test, undoFix=undo)
            log = liggghts(a.launcher, "in.paired", os.path.join(HERE, "runs", "cost", name.replace(" ", "_")), v)
            runs = [(t, p / n if n else 0.0) for (t, n), p in zip(loop_times(log), pair_times(log)) if n == a.steps]
            if len(runs) != 2 * a.repeat:
                sys.exit("%s: expected %d measured runs, found %d" % (name, 2 * a.repeat, len(runs)))
            return runs[0::2], runs[1::2]

        names = list(configs)
        if a.only:
            wanted = [w.strip() for w in a.only.split(",")]
            unknown = [w for w in wanted if w not in names]
            if unknown:
                sys.exit("--only: unknown configuration(s) %s; allowed: %s" % (unknown, ", ".join(names)))
            names = wanted
        # Beside the ratio of loop times, LIGGGHTS's own breakdown: the fixes add nothing to
        # the pair style's time (its ratio is reported), so the time outside the pair style
        # that a configuration adds, over plain's loop time, estimates the same ratio without
        # the pair style's share of the host's noise (most of a step).
        ratios, times, plains, pair_ratios, outside_ratios = {}, {}, {}, {}, {}
        for name in names:
            plain_runs, test_runs = paired(name, configs[name])
            plain_t, test_t = [t for t, _ in plain_runs], [t for t, _ in test_runs]
            ratios[name] = [t / p for t, p in zip(test_t, plain_t)]
            pair_ratios[name] = [tp / pp for (_, tp), (_, pp) in zip(test_runs, plain_runs)]
            outside_ratios[name] = [1.0 + ((t - tp) - (p - pp)) / p for (t, tp), (p, pp) in zip(test_runs, plain_runs)]
            times[name], plains[name] = test_t, plain_t
            print("%-22s ratio median %.3f (pairs %s); pair style %.3f; outside it %.3f; plain %.3e .. %.3e s/step"
                  % (name, statistics.median(ratios[name]), " ".join("%.3f" % r for r in ratios[name]),
                     statistics.median(pair_ratios[name]), statistics.median(outside_ratios[name]),
                     min(plain_t), max(plain_t)), flush=True)
        result["cost_focus" if a.only else "cost"] = {"steps": a.steps, "repeat": a.repeat, "method": "paired in one process (in.paired)",
                          "seconds_per_step": times, "plain_seconds_per_step": plains, "ratios": ratios,
                          "median_ratio": {k: statistics.median(v) for k, v in ratios.items()},
                          "pair_style_ratios": pair_ratios, "outside_pair_style_ratios": outside_ratios}
        json.dump(result, open(out_json, "w"), indent=1)

    if not a.skip_error:
        # The three runs go side by side (one rank each), on the bottom slab of the bed
        # (y < y_cut) when --error-ycut is given: the error is an intensive quantity.
        procs, t0 = {}, time.time()
        for every in (1, 10, 100):
            wd = os.path.join(HERE, "runs", "error", "every_%d" % every)
            os.makedirs(wd, exist_ok=True)
            v = dict(restart=restart, steps=a.heat_steps, dumpEvery=a.heat_steps // 4, hasTemp=1, yCut=a.error_ycut,
                     heatFix="%s %s every %d" % (BASE, ALL, every))
            cmd = [a.launcher, "-in", os.path.join(HERE, "in.cost"), "-log", "log.liggghts", "-screen", "none",
                   "-var", "here", HERE]
            for k, val in v.items():
                cmd += ["-var", k, str(val)]
            procs[every] = (wd, subprocess.Popen(cmd, cwd=wd, env=env(), stdout=subprocess.DEVNULL,
                                                 stderr=subprocess.STDOUT))
        temps, cost = {}, {}
        for every, (wd, p) in procs.items():
            if p.wait() != 0:
                sys.exit("error run every %d failed in %s" % (every, wd))
            log = open(os.path.join(wd, "log.liggghts")).read()
            temps[every] = read_dump(os.path.join(wd, "temps.dump"))
            cost[str(every)] = loop_time(log)
            atoms = int(re.findall(r"with (\d+) atoms", log)[-1])
            print("error run every %d: %.4e s/step, %d atoms" % (every, cost[str(every)], atoms), flush=True)
        print("error runs: %.0f s wall" % (time.time() - t0), flush=True)
        ref = temps[1]
        steps = sorted(ref)  # the first frame is the initial state (dump_modify first yes)
        t_start = ref[steps[0]][:, 1]
        err = {}
        for every in (10, 100):
            rows = []
            for s in steps[1:]:
                d = temps[every][s][:, 1] - ref[s][:, 1]
                change = ref[s][:, 1] - t_start
                rows.append({"time_s": s * 5e-8, "max_abs_K": float(np.max(np.abs(d))),
                             "rms_K": float(np.sqrt(np.mean(d * d))),
                             "max_change_K": float(np.max(np.abs(change))),
                             "rms_change_K": float(np.sqrt(np.mean(change * change)))})
            err[str(every)] = rows
        result["error"] = {"steps": a.heat_steps, "atoms": atoms, "y_cut_m": a.error_ycut,
                           "seconds_per_step": cost, "vs_every_1": err}
        json.dump(result, open(out_json, "w"), indent=1)

    # Markdown summary
    md = ["# liggghts_heat_cost", "",
          "Bed: %s atoms (in.bed: fcc of touching spheres, settled 2000 steps = 0.1 ms), 15 x 11 x 0.5 mm." % result["bed"]["atoms"],
          ""]
    for key in ("cost", "cost_focus"):
        if key not in result:
            continue
        c = result[key]
        md += ["## %sDEM step cost, serial, %d pairs of %d steps per configuration (ratio to plain LIGGGHTS)"
               % ("A closer look: " if key == "cost_focus" else "", c["repeat"], c["steps"]),
               "", "In one process per configuration (in.paired): %d steps of plain LIGGGHTS, then %d with the "
               "configuration, %d times; ratio of each pair's loop times (setup excluded). Median and range over "
               "the pairs. From LIGGGHTS's timer breakdown of the same runs: the pair style's time, configuration "
               "over plain (the fixes leave it alone), and 1 + (the time the configuration adds outside the pair "
               "style) / (plain's loop time): the same ratio without the noise of the pair style's share of the "
               "step." % (c["steps"], c["steps"], c["repeat"]), "",
               "| configuration | plain s/step (median) | s/step (median) | ratio (median) | ratio range "
               "| pair style's time ratio | added outside the pair style, as a ratio |",
               "|---|---|---|---|---|---|---|"]
        for k, v in c["ratios"].items():
            extra = ""
            if "outside_pair_style_ratios" in c:
                o = c["outside_pair_style_ratios"][k]
                extra = "%.3f | %.3f (%.3f-%.3f)" % (statistics.median(c["pair_style_ratios"][k]), statistics.median(o),
                                                    min(o), max(o))
            else:
                extra = "- | -"
            md.append("| %s | %.4e | %.4e | %.3f | %.3f-%.3f | %s |" % (
                k, statistics.median(c["plain_seconds_per_step"][k]), statistics.median(c["seconds_per_step"][k]),
                c["median_ratio"][k], min(v), max(v), extra))
        md.append("")
    if "error" in result:
        e = result["error"]
        md += ["## Temperature error of sub-cycling against every 1 (all modes, %d atoms, %d steps)" % (e["atoms"], e["steps"]),
               "", "DEM step cost of these runs (run side by side, so only their ratios mean anything): "
               + ", ".join("every %s: %.3e s/step" % (k, v) for k, v in e["seconds_per_step"].items()), "",
               "| every | time (s) | max abs (K) | rms (K) | max change of T (K) | rms change (K) |", "|---|---|---|---|---|---|"]
        for every, rows in result["error"]["vs_every_1"].items():
            for r in rows:
                md.append("| %s | %.4f | %.3e | %.3e | %.3f | %.3f |" % (every, r["time_s"], r["max_abs_K"], r["rms_K"],
                                                                  r["max_change_K"], r["rms_change_K"]))
        md.append("")
    open(os.path.join(RESULTS, "liggghts_heat_cost.md"), "w").write("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
