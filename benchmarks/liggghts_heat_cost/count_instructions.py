#!/usr/bin/env python3
"""Instruction counts of benchmarks/liggghts_heat_cost's configurations, as ratios to plain
LIGGGHTS: valgrind --tool=callgrind over the 'run' command alone (setup excluded), 200 steps
of the bed's bottom 3 mm (in.cost with yCut).  Deterministic for one binary and input,
whatever else the shared host is doing, and blind to cache misses and latency: the step
times of run_benchmark.py are the measure that counts; these explain them.

    /usr/bin/python3 benchmarks/liggghts_heat_cost/count_instructions.py --launcher build/bin/liggghtsBFB \
        [--jobs 2] [--only "all every 1,all every 10"]

Needs the bed (run_benchmark.py builds it) and valgrind.  Writes
benchmarks/results/liggghts_heat_instructions.json (a temporary file, then renamed)."""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from run_benchmark import ALL, BASE, EXCHANGE, MODES, env  # noqa: E402  (the same configurations)


def configurations():
    configs = {"plain": None, "no mode": BASE}
    for every in (1, 10):
        for name, words in MODES.items():
            configs["%s every %d" % (name, every)] = "%s %s every %d" % (BASE, words, every)
        configs["all every %d" % every] = "%s %s every %d" % (BASE, ALL, every)
    configs["exchange"] = EXCHANGE
    return configs


def count(launcher, name, fix, steps, ycut):
    work = tempfile.mkdtemp(prefix="instr_%s_" % name.replace(" ", "_"))
    variables = {"here": HERE, "restart": os.path.join(HERE, "bed", "restart.bed"), "steps": steps, "yCut": ycut}
    if fix is None:
        variables.update(hasTemp=0, heatFix="")
    elif fix == EXCHANGE:
        variables.update(hasTemp=0, heatFix="", integrator=fix)
    else:
        variables.update(heatFix=fix)
    out = os.path.join(work, "callgrind.out")
    cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, "--toggle-collect=LAMMPS_NS::Run::command*",
           launcher, "-in", os.path.join(HERE, "in.cost"), "-log", "log.liggghts", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                       errors="replace", env=env())
    m = re.search(r"Collected : (\d+)", p.stdout)
    if p.returncode != 0 or not m:
        sys.exit("%s: callgrind failed (%d):\n%s" % (name, p.returncode, p.stdout[-2000:]))
    return int(m.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--launcher", required=True)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--ycut", type=float, default=0.003, help="m: the slab of the bed below it")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default=None, help="comma-separated configurations (plain is always counted)")
    a = ap.parse_args()
    launcher = os.path.abspath(a.launcher)
    configs = configurations()
    if a.only:
        wanted = ["plain"] + [w.strip() for w in a.only.split(",")]
        unknown = [w for w in wanted if w not in configs]
        if unknown:
            sys.exit("unknown configuration(s) %s; known: %s" % (", ".join(unknown), ", ".join(configs)))
        configs = {k: configs[k] for k in wanted}
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        jobs = {name: pool.submit(count, launcher, name, fix, a.steps, a.ycut) for name, fix in configs.items()}
        counts = {name: job.result() for name, job in jobs.items()}
    plain = counts["plain"]
    for name, n in counts.items():
        print("%-22s %15d instructions  ratio %.3f" % (name, n, n / plain), flush=True)
    target = os.path.join(HERE, "..", "results", "liggghts_heat_instructions.json")
    # --only updates the configurations it counted (the counts are deterministic)
    earlier = json.load(open(target)) if os.path.exists(target) else {}
    if earlier.get("steps") == a.steps and earlier.get("ycut_m") == a.ycut:
        counts = dict(earlier.get("instructions", {}), **counts)
    result = {"steps": a.steps, "ycut_m": a.ycut, "instructions": counts,
              "ratio": {k: v / plain for k, v in counts.items()}}
    tmp = target + ".tmp"
    with open(tmp, "w") as f:
        json.dump(result, f, indent=1)
    os.replace(tmp, target)


if __name__ == "__main__":
    main()
