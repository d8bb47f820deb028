#!/usr/bin/python3
"""Restarts that a crash cannot corrupt: the coupled solver marks a write time complete
last (bfbWriteTimes.h), and a 'startFrom latestTime' start uses the latest complete one.

  corrupt  (integration) tutorials/verification/singleParticleSettling on 2 ranks,
           writing every 10 steps: every write time is complete with 2 ranks recorded;
           a cut DEM restart of the last time, then a missing marker of the one before,
           make bfbLatestTime choose the time before; the solver's restart says which
           times it skipped, moves them to incompleteTimes/, continues to its end time
           and leaves that time complete.
  kill     (long) tutorials/coldBFB (quick, 2 ranks) writing every 2 steps, killed with
           SIGKILL (every rank at once) several times in a row, at random moments and,
           every other time, a few milliseconds after a write began: after every kill
           the case restarts from a complete time (the one bfbLatestTime names) and
           runs on.
usage: restartLatestComplete.py corrupt|kill [--trials N] [--seed S] [--keep DIR]"""
import argparse
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, copy_tutorial, finish  # noqa: E402

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")
DECOMPOSE = """FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
simpleCoeffs    { n (1 2 1); delta 0.001; }
"""


def set_control(case, **entries):
    p = os.path.join(case, "system", "controlDict")
    text = open(p).read()
    for key, value in entries.items():
        text, n = re.subn(r"^%s\s+[^;]*;" % key, "%-15s %s;" % (key, value), text, flags=re.M)
        if n == 0:
            text += "%-15s %s;\n" % (key, value)
    open(p, "w").write(text)


def latest(case, *options):
    p = subprocess.run(["bfbLatestTime", "-case", case] + list(options), stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    return p.returncode, p.stdout.strip(), p.stderr


def complete(case, t):
    return subprocess.run(["bfbLatestTime", "-case", case, "-check", t], stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode == 0


def solver(case, log, background=False):
    cmd = ["mpirun", "--oversubscribe", "-np", "2", "bfbReactingDEMFoam", "-parallel"]
    out = open(os.path.join(case, log), "w")
    if background:
        return subprocess.Popen(cmd, cwd=case, stdout=out, stderr=subprocess.STDOUT, env=ENV,
                                start_new_session=True)
    return subprocess.run(cmd, cwd=case, stdout=out, stderr=subprocess.STDOUT, env=ENV,
                          timeout=900).returncode


def check_corrupt(work):
    case = os.path.join(work, "settling")
    copy_tutorial("verification/singleParticleSettling", case)
    set_control(case, startFrom="latestTime", endTime="0.003", writeControl="timeStep",
                writeInterval="10")
    open(os.path.join(case, "system", "decomposeParDict"), "w").write(DECOMPOSE)
    for cmd in (["liggghtsBFB", "-in", "DEM/in.init", "-log", "log.init"], ["blockMesh"],
                ["bfbChem", "transport", "-T", "673", "-p", "101325", "-X", "CO=0.2,H2=0.6,Ar=0.2",
                 "--foam", "--output", "constant/gasProperties"], ["decomposePar", "-force"]):
        subprocess.run(cmd, cwd=case, stdout=subprocess.DEVNULL, check=True, env=ENV)
    rc = solver(case, "log.run1")
    times = ["0.001", "0.002", "0.003"]
    check(rc == 0 and all(complete(case, t) for t in times),
          "2 ranks to 0.003 s: write times %s complete" % times)
    marker = open(os.path.join(case, "0.003", "bfbWriteComplete")).read()
    check("nProcs          2;" in marker and "DEM/restart.0.003" in marker,
          "the marker records 2 ranks and the DEM restart")
    rc, t, report = latest(case)
    check(t == "0.003", "bfbLatestTime: %s" % t)
    restart = os.path.join(case, "DEM", "restart.0.003")
    data = open(restart, "rb").read()
    open(restart, "wb").write(data[:len(data) // 2])
    rc, t, report = latest(case)
    check(t == "0.002" and "restart.0.003 has" in report,
          "a cut DEM restart of 0.003: bfbLatestTime chooses %s (%s)" % (t, report.splitlines()[0]))
    os.remove(os.path.join(case, "0.002", "bfbWriteComplete"))
    rc, t, report = latest(case)
    check(t == "0.001", "the marker of 0.002 missing too: %s" % t)
    set_control(case, endTime="0.004")
    rc = solver(case, "log.run2")
    log = open(os.path.join(case, "log.run2")).read()
    check(rc == 0 and "the latest complete write time is 0.001" in log
          and "0.003: skipped" in log and "0.002: skipped" in log and "moved to" in log,
          "the restart names the time it starts from and the times it skipped")
    moved = os.path.join(case, "incompleteTimes")
    check(os.path.isdir(os.path.join(moved, "0.003", "processor1")) and
          os.path.isfile(os.path.join(moved, "0.003", "restart.0.003")) and
          os.path.isdir(os.path.join(moved, "0.002", "processor0")),
          "the skipped times (both ranks' folders, the cut restart) are in incompleteTimes/")
    check(all(complete(case, t) for t in ("0.002", "0.003", "0.004")),
          "the run continued from 0.001 to 0.004 and wrote complete times again")


def kill_job(proc):
    """SIGKILL to every process of the job at once, as a wall-time limit does: Open MPI
    puts each rank in a process group of its own, so the ranks are killed by pid."""
    ranks = subprocess.run(["pgrep", "-P", str(proc.pid)], stdout=subprocess.PIPE,
                           universal_newlines=True).stdout.split()
    for pid in ranks:
        try:
            os.kill(int(pid), signal.SIGKILL)
        except ProcessLookupError:
            pass
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    while subprocess.run(["pgrep", "-x", "bfbReactingDEMF"], stdout=subprocess.DEVNULL).returncode == 0:
        time.sleep(0.1)


def wait_for_new_time(case, timeout=30.0):
    folder = os.path.join(case, "processor0")
    seen, start = set(os.listdir(folder)), time.time()
    while time.time() - start < timeout:
        if set(os.listdir(folder)) - seen:
            return
        time.sleep(0.002)


def check_kill(work, trials, seed):
    rng = random.Random(seed)
    case = os.path.join(work, "coldBFB")
    copy_tutorial("coldBFB", case)
    p = subprocess.run(["./Allrun", "-np", "2", "-endTime", "0.0004", "-writeInterval", "0.0002",
                        "-noPost"], cwd=case, env=ENV)
    check(p.returncode == 0, "coldBFB settled and ran to 0.0004 s on 2 ranks")
    # writing every other step: most of the run is writing, so kills land in writes
    set_control(case, startFrom="latestTime", endTime="1", writeControl="timeStep", writeInterval="2")
    mid_write = 0
    for trial in range(trials):
        before, delay = time.time(), rng.uniform(4.0, 25.0)
        proc = solver(case, "log.kill%d" % trial, background=True)
        time.sleep(delay)
        if trial % 2:
            # odd trials aim at a write: when rank 0's next time folder appears, a few
            # milliseconds later (fields, DEM restart or marker still being written)
            wait_for_new_time(case)
            time.sleep(rng.uniform(0.0, 0.03))
        kill_job(proc)
        rc, t, report = latest(case)
        skipped = "skipped" in report
        mid_write += skipped
        ok_time = rc == 0 and (t == "0" or complete(case, t))
        check(ok_time, "kill %d after %.1f s: restart time %s%s" % (
            trial + 1, time.time() - before, t,
            " (skipped: %s)" % report.splitlines()[0] if skipped else ""))
        # the restart from it runs on: 20 more steps of the quick variant's 2e-5 s
        set_control(case, endTime=repr(float(t) + 20 * 2e-5))
        rc = solver(case, "log.after%d" % trial)
        log = open(os.path.join(case, "log.after%d" % trial)).read()
        _, end, _ = latest(case)
        check(rc == 0 and ("the latest complete write time is %s" % t) in log
              and abs(float(end) - float(t) - 4e-4) < 1e-9,
              "the case restarts from %s and runs to %s, which is complete" % (t, end))
        set_control(case, endTime="1")
    print("kills: %d, of which %d left an incomplete latest time (a kill while writing)" %
          (trials, mid_write))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mode", choices=["corrupt", "kill"])
    ap.add_argument("--trials", type=int, default=8)
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_restartLatestComplete_")
    os.makedirs(work, exist_ok=True)
    if a.mode == "corrupt":
        check_corrupt(work)
    else:
        check_kill(work, a.trials, a.seed)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    finish()


if __name__ == "__main__":
    main()
