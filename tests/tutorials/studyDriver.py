#!/usr/bin/python3
"""tutorials/methanationBFB/Allrun-study, the parametric study's driver, on short runs:
  - bad options (an unknown case, a window outside the run, too few written times in it
    for an interval, more ranks than cores) stop with a named error before anything runs;
  - cases 1 and 4 (the same particles: one settled bed), 0.01 s each, two at once on one
    rank each: study.json holds format_version 1, the variant, and for every case its
    settings, window, cost and every schema quantity (those not computed yet listed in
    not_available), with finite mean, std, n and n_eff, and ci95 finite or a reason;
    report.md holds Tables 4 and 5 and the figures across cases;
    case 4 reused case 1's settled bed;
  - the same command again runs nothing and writes the same statistics, also in a new
    study folder that holds only the case summaries (DIR/cases: a study carried over);
  - a study of case 1 killed (SIGKILL of the driver and its runs) after its first written
    times resumes from the latest complete one when run again, and ends with the
    statistics of the uninterrupted run within the restart's tolerance (the reacting
    restart is not yet exact: within 1%, or a quarter of the samples' standard deviation);
  - the killed case's state saved (-saveState: an archive of its latest complete time and
    the analysis of the times before it), restored in a new study folder (-state) as on
    another machine, resumes and ends within the same tolerance; a state of other
    settings is a named error, as is a second driver on a case in use, and folders of the
    other contact style (-contact).
usage: studyDriver.py [--keep DIR]"""
import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, finish  # noqa: E402

DRIVER = os.path.join(os.environ["BFB_PROJECT_DIR"], "tutorials", "methanationBFB", "Allrun-study")
SHORT = ["-endTime", "0.01", "-writeInterval", "0.0005", "-average", "0:0.01", "-np", "1"]
SCHEMA = ["H_bed_m", "dH_m", "N_b", "V_b_m3", "d_b_m", "frac_BP", "frac_IP", "frac_EP", "Re_BP", "Re_IP", "Re_EP",
          "Nu_BP", "Nu_IP", "Nu_EP", "Re_mean", "Nu_mean", "BE_ratio", "T_diff_K", "q_particle_W"] + \
    ["%s_%s" % (p, s) for p in ("Y", "X") for s in ("CO", "H2", "CH4", "H2O", "CO2", "Ar")]


def driver(args, **kw):
    return subprocess.run([DRIVER] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True, **kw)


def bad_options(work):
    out = os.path.join(work, "bad")
    for args, named in ((["-cases", "1,8"], "-cases"), (["-average", "0.3:0.5"], "-average"),
                        (["-average", "0.3:0.35"], "-writeInterval"), (["-jobs", "4", "-np", "2"], "-jobs"),
                        (["-contact", "hertz"], "-contact")):
        p = driver(args + ["-out", out])
        check(p.returncode == 2 and named in p.stdout and not os.path.exists(out),
              "Allrun-study %s: a named error (%s) before anything runs: %s"
              % (" ".join(args), named, p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "no output"))


def stats_of(study):
    return json.load(open(os.path.join(study, "study.json")))


def check_schema(d, cases):
    check(d.get("format_version") == 1 and d.get("variant") == "quick" and sorted(d["cases"]) == sorted(cases),
          "study.json: format_version 1, variant quick, cases %s" % ",".join(sorted(d["cases"])))
    for case, c in sorted(d["cases"].items()):
        keys = ("T0_K", "U_g_m_s", "d_p_m", "window_s", "cost_core_s", "stats")
        check(all(k in c for k in keys) and c["cost_core_s"] > 0 and len(c["window_s"]) == 2,
              "case %s: %s (cost %.0f core s)" % (case, ", ".join(keys), c.get("cost_core_s", 0)))
        missing = [n for n in SCHEMA if n not in c["stats"] and n not in c.get("not_available", [])]
        check(not missing, "case %s: every schema quantity, or listed in not_available (%d there)%s"
              % (case, len(c.get("not_available", [])), ": missing " + ",".join(missing) if missing else ""))
        bad = []
        for name, s in c["stats"].items():
            finite = all(s[k] is not None and math.isfinite(s[k]) for k in ("mean", "std", "n", "n_eff"))
            interval = (s["ci95"] is not None and math.isfinite(s["ci95"])) or bool(s.get("reason"))
            if not (finite and interval):
                bad.append(name)
        check(not bad, "case %s: %d quantities with finite mean, std, n, n_eff and ci95 or a reason%s"
              % (case, len(c["stats"]), ": not " + ",".join(bad) if bad else ""))


def run_two_cases(work):
    study = os.path.join(work, "study")
    t = time.time()
    p = driver(["-cases", "1,4", "-jobs", "2"] + SHORT + ["-out", study])
    check(p.returncode == 0, "cases 1 and 4 ran in %.0f s" % (time.time() - t))
    if p.returncode != 0:
        print(p.stdout[-3000:])
        return None
    check("ETA" in p.stdout and "case 4: t = 0.01 of 0.01 s" in p.stdout, "progress lines with an ETA")
    check_schema(stats_of(study), ["1", "4"])
    figures = sorted(f for f in os.listdir(study) if f.startswith("study_") and f.endswith(".png"))
    report = open(os.path.join(study, "report.md")).read()
    check(len(figures) == 8 and all(f in report for f in figures) and "Table 4" in report and "Table 5" in report
          and "## Precision" in report,
          "report.md with Tables 4 and 5 and the %d figures across cases (%s)" % (len(figures), ", ".join(figures)))
    log4 = open(os.path.join(study, "case4", "log.study")).read()
    same = open(os.path.join(study, "case1", "DEM", "restart.settled"), "rb").read() == \
        open(os.path.join(study, "case4", "DEM", "restart.settled"), "rb").read()
    check("settling the bed" not in log4 and same, "case 4 ran on case 1's settled bed, not settling its own")
    first = stats_of(study)
    p = driver(["-cases", "1,4", "-jobs", "2"] + SHORT + ["-out", study])
    check(p.returncode == 0 and p.stdout.count("not run again") == 2 and stats_of(study) == first,
          "run again: both cases finished earlier, not run again; the same statistics")
    # the other contact style on these folders: a named error, nothing run again or lost
    p = driver(["-cases", "1,4", "-jobs", "2", "-contact", "hooke/stiffness"] + SHORT + ["-out", study])
    check(p.returncode == 2 and "runs the contact gran/lsd" in p.stdout and stats_of(study) == first,
          "-contact hooke/stiffness on folders that ran gran/lsd: a named error (%s)"
          % (p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "no output"))
    settings = json.load(open(os.path.join(study, "case1", "study.finished")))
    check(settings.get("contact") == "gran/lsd", "a case's settings name its contact (%s)" % settings.get("contact"))
    # carried over: only DIR/cases/ (the summaries) in a new study folder
    carried = os.path.join(work, "carried")
    shutil.copytree(os.path.join(study, "cases"), os.path.join(carried, "cases"))
    p = driver(["-cases", "1,4", "-jobs", "2"] + SHORT + ["-out", carried])
    check(p.returncode == 0 and p.stdout.count("its summary") == 2 and stats_of(carried) == first
          and not os.path.exists(os.path.join(carried, "case1")),
          "a study carried over as its case summaries (DIR/cases, %d kB) runs nothing and writes the same "
          "study.json" % (sum(os.path.getsize(os.path.join(carried, "cases", f))
                                for f in os.listdir(os.path.join(carried, "cases"))) // 1024))
    return first


def compare_means(uninterrupted, study, what):
    a, b = uninterrupted["cases"]["1"]["stats"], stats_of(study)["cases"]["1"]["stats"]
    worst, off = (0.0, ""), []
    for name in sorted(a):
        ma, mb, sd = a[name]["mean"], b[name]["mean"], a[name]["std"]
        # the outlet still holds almost only argon at 0.01 s: fractions below 1e-9 are none
        if (name[:2] in ("X_", "Y_") and max(abs(ma), abs(mb)) < 1e-9) or ma == mb:
            continue
        allowed = max(0.01 * abs(ma), 0.25 * sd)
        if abs(ma - mb) > allowed:
            off.append("%s %.4g vs %.4g" % (name, ma, mb))
        share = abs(ma - mb) / allowed
        if share > worst[0]:
            worst = (share, "%s: %.4g vs %.4g" % (name, ma, mb))
    check(not off, "%s study's means against the uninterrupted one: within 1%% or a quarter of the "
          "samples' standard deviation (the largest share of that: %.2f, %s)%s"
          % (what, worst[0], worst[1], ": " + "; ".join(off) if off else ""))


def kill_and_resume(work, uninterrupted):
    study = os.path.join(work, "killed")
    proc = subprocess.Popen([DRIVER, "-cases", "1"] + SHORT + ["-out", study], stdout=subprocess.DEVNULL,
                            stderr=subprocess.STDOUT, start_new_session=True)
    case = os.path.join(study, "case1")
    deadline = time.time() + 600
    while time.time() < deadline and proc.poll() is None:
        times = [d for d in (os.listdir(case) if os.path.isdir(case) else []) if d.startswith("0.00")]
        if any(float(d) >= 0.004 for d in times):
            break
        time.sleep(0.2)
    # a second driver on the study folder in use
    p = driver(["-cases", "1"] + SHORT + ["-out", study])
    check(p.returncode == 2 and "case 1 is in the hands of another Allrun-study" in p.stdout,
          "a second driver on the same case: a named error (%s)" % p.stdout.strip().splitlines()[-1:])
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    saved = os.path.join(work, "state")
    p = driver(["-cases", "1"] + SHORT + ["-out", study, "-saveState", saved])
    line = [x for x in p.stdout.splitlines() if x.startswith("case 1: state at")]
    size = os.path.getsize(os.path.join(saved, "case1.tar.xz")) if os.path.exists(
        os.path.join(saved, "case1.tar.xz")) else 0
    check(p.returncode == 0 and line and size > 0, "-saveState after the kill: %s"
          % (line[0] if line else p.stdout[-1500:]))
    p = driver(["-cases", "1"] + SHORT + ["-out", study])
    resumed = [line for line in p.stdout.splitlines() if "resuming from" in line]
    check(p.returncode == 0 and resumed, "killed after t = 0.004 s and run again: %s"
          % (resumed[0] if resumed else "did not resume (exit %d)" % p.returncode))
    if p.returncode != 0:
        print(p.stdout[-3000:])
        return
    compare_means(uninterrupted, study, "the resumed")
    # the state on "another machine": a new study folder
    other = SHORT[:2] + ["-writeInterval", "0.00025"] + SHORT[4:]
    p = driver(["-cases", "1"] + other + ["-out", os.path.join(work, "wrong"), "-state", saved])
    check(p.returncode == 2 and "state was saved with" in p.stdout and not os.path.exists(os.path.join(work, "wrong")),
          "a state of other settings (-writeInterval 0.00025): a named error before anything runs")
    p = driver(["-cases", "1", "-contact", "hooke/stiffness"] + SHORT + ["-out", os.path.join(work, "wrong"),
                                                                         "-state", saved])
    check(p.returncode == 2 and "hooke/stiffness" in p.stdout and not os.path.exists(os.path.join(work, "wrong")),
          "a state of the other contact style: a named error before anything runs")
    restored = os.path.join(work, "restored")
    p = driver(["-cases", "1"] + SHORT + ["-out", restored, "-state", saved])
    lines = [x for x in p.stdout.splitlines() if "restored from" in x or "resuming from" in x]
    check(p.returncode == 0 and len(lines) == 2, "a new study folder with -state: %s"
          % ("; ".join(lines) if p.returncode == 0 else p.stdout[-3000:]))
    if p.returncode == 0:
        compare_means(uninterrupted, restored, "the restored")
        cost = stats_of(restored)["cases"]["1"]["cost_core_s"], stats_of(study)["cases"]["1"]["cost_core_s"]
        check(0.5 * cost[1] < cost[0] < 2 * cost[1],
              "the restored case's cost carries the runs before its state: %.0f core s (resumed in place: %.0f)"
              % cost)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_studyDriver_")
    os.makedirs(work, exist_ok=True)
    bad_options(work)
    first = run_two_cases(work)
    if first:
        kill_and_resume(work, first)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
