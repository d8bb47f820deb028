#!/usr/bin/python3
"""bfbReactingDEMFoam given bad input, as a new user would: every case must stop within
seconds with a non-zero exit status and the reason in the solver's own output (not only
in log.liggghts), naming the file or keyword, and write less than 1 MB of log.

Classes covered (each with several inputs):
  hang        truncated or empty DEM restarts (the initial one and a time's restart);
  lost        LIGGGHTS errors while the solver runs it: a missing script, bad script
              lines (with the script's line number), a style refusing its input during
              the run (the collision-time guard of fix contact/lsd), a missing restart;
  garbage     values outside their range or unknown words: no 'timestep' in the DEM
              script, negative/zero particleDensity, unknown couplingProperties keywords
              (a typo in a top-level key or in heatTransfer), a voidfraction bound.
The case is tutorials/verification/singleParticleSettling (one particle, seconds), run
the way the tutorial runs; its unchanged run must still succeed.  Prints the tally.
usage: solverBadInput.py [--keep DIR]"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
from bfbtest import check, copy_tutorial, finish  # noqa: E402

LOG_LIMIT = 1 << 20      # bytes of solver output and DEM log together
TIME_LIMIT = 60.0        # s: a hang is a run still going after this


def edit(path, old, new, count=1):
    text = open(path).read()
    if old not in text:
        raise SystemExit("test setup: '%s' not in %s" % (old, path))
    open(path, "w").write(text.replace(old, new, count))


def cut(path, size):
    data = open(path, "rb").read()
    open(path, "wb").write(data[:size] if size >= 0 else data[:len(data) + size])


def settle_script_with_lsd(case, dt):
    """The DEM script with the paper's LSD contact (fix contact/lsd + hooke/stiffness)."""
    p = os.path.join(case, "DEM", "in.liggghts")
    text = open(p).read()
    text = re.sub(r"fix\s+m1 .*\n(fix\s+m[2-4] .*\n)*pair_style .*\npair_coeff .*\n",
                  "fix             lsd all contact/lsd kn 1000 en 0.9 mu 0.3\n"
                  "pair_style      gran model hooke/stiffness tangential history absolute_damping on\n"
                  "pair_coeff      * *\n", text)
    text = re.sub(r"^timestep .*$", "timestep        %g" % dt, text, flags=re.M)
    open(p, "w").write(text)


FV_OPTIONS = """FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
walls
{
    type            frontBackWallHeat;
    selectionMode   all;
    wallTemprature  673;
    depth           0.01;
}
"""
BED_STATISTICS = """
libs            ("libbfbFunctionObjects.so");
functions
{
    bed { type bedStatistics; treshold 0.7; }
}
"""


def variants():
    """(name, class, setup(case), words that must all be in the solver's output)"""
    restart = lambda c: os.path.join(c, "DEM", "restart.settled")
    script = lambda c: os.path.join(c, "DEM", "in.liggghts")
    props = lambda c: os.path.join(c, "constant", "couplingProperties")
    return [
        ("initial restart cut to 200 bytes", "hang", lambda c: cut(restart(c), 200),
         ["restart.settled", "ends inside its header", "demInitialRestart"]),
        ("initial restart empty", "hang", lambda c: cut(restart(c), 0),
         ["restart.settled", "empty"]),
        ("initial restart cut in its atom data", "hang", lambda c: cut(restart(c), -40),
         ["restart.settled", "atom data do not end"]),
        ("initial restart replaced by a text file", "hang",
         lambda c: open(restart(c), "w").write("read_restart x\n"),
         ["restart.settled", "not a restart file"]),
        ("the start time's DEM restart cut (DEM/restart.0)", "hang",
         lambda c: open(os.path.join(c, "DEM", "restart.0"), "wb").write(
             open(restart(c), "rb").read()[:300]),
         ["DEM/restart.0", "ends inside its header", "the DEM restart of start time 0",
          "bfbLatestTime"]),
        ("missing initial restart", "lost",
         lambda c: os.remove(restart(c)), ["no LIGGGHTS restart", "restart.settled"]),
        ("missing demInputScript", "lost",
         lambda c: edit(props(c), '"DEM/in.liggghts"', '"DEM/in.missing"'),
         ["demInputScript", "DEM/in.missing", "no such file"]),
        ("unknown DEM command", "lost",
         lambda c: edit(script(c), "neighbor", "neighbour"),
         ["LIGGGHTS ERROR", "Unknown command", "{line:neighbour}"]),
        ("unknown keyword of fix bfb/exchange", "lost",
         lambda c: edit(script(c), "all bfb/exchange", "all bfb/exchange bogus 1"),
         ["LIGGGHTS ERROR", "unknown keyword 'bogus'", "{line:bogus}"]),
        ("undefined script variable", "lost",
         lambda c: edit(script(c), "timestep        1e-5", "timestep        ${dtUndefined}"),
         ["LIGGGHTS ERROR", "dtUndefined", "{line:dtUndefined}"]),
        ("DEM step above the collision-time guard (raised while running)", "lost",
         lambda c: settle_script_with_lsd(c, 1e-4),
         ["LIGGGHTS ERROR", "contact/lsd"]),
        ("DEM script without timestep", "garbage",
         lambda c: edit(script(c), "timestep        1e-5\n", ""),
         ["sets no 'timestep'", "DEM/in.liggghts"]),
        ("negative particleDensity", "garbage",
         lambda c: edit(props(c), "particleDensity 1680;", "particleDensity -1680;"),
         ["particleDensity", "-1680", "positive"]),
        ("zero particleDensity", "garbage",
         lambda c: edit(props(c), "particleDensity 1680;", "particleDensity 0;"),
         ["particleDensity", "positive"]),
        ("typo in a couplingProperties keyword", "garbage",
         lambda c: edit(props(c), "drag            Gidaspow;", "drag Gidaspow;\ndragg WenYu;"),
         ["unknown keyword 'dragg'", "did you mean 'drag'", "couplingProperties"]),
        ("typo in heatTransfer", "garbage",
         lambda c: edit(props(c), "particleDensity 1680;",
                        "particleDensity 1680;\nheatTransfer { Nuselt Gunn; }"),
         ["unknown keyword 'Nuselt'", "Nusselt"]),
        ("unknown drag law", "garbage",
         lambda c: edit(props(c), "drag            Gidaspow;", "drag            Gidaspov;"),
         ["Gidaspov"]),
        ("voidfraction upper bound below 1", "garbage",
         lambda c: edit(props(c), "voidfractionBounds (0.3 1);", "voidfractionBounds (0.3 0.9);"),
         ["voidfractionBounds", "must be 1"]),
        ("typo in an fvOption (frontBackWallHeat)", "garbage",
         lambda c: (open(os.path.join(c, "constant", "fvOptions"), "w").write(FV_OPTIONS),
                    open(os.path.join(c, "system", "controlDict"), "a").write(
                        'libs ("libbfbFrontBackWallHeat.so");\n')),
         ["frontBackWallHeat walls", "unknown keyword 'wallTemprature'",
          "did you mean 'wallTemperature'"]),
        ("typo in a function object (bedStatistics)", "garbage",
         lambda c: open(os.path.join(c, "system", "controlDict"), "a").write(BED_STATISTICS),
         ["bedStatistics bed", "unknown keyword 'treshold'", "did you mean 'threshold'"]),
        ("CFD step not a multiple of the DEM step", "garbage",
         lambda c: edit(script(c), "timestep        1e-5", "timestep        3e-5"),
         ["not an integer multiple"]),
    ]


def resolve(case, word):
    """'{line:TEXT}' stands for 'DEM/in.liggghts, line N', N the script line holding TEXT."""
    m = re.match(r"^\{line:(.*)\}$", word)
    if not m:
        return word
    lines = open(os.path.join(case, "DEM", "in.liggghts")).read().splitlines()
    n = next(i + 1 for i, line in enumerate(lines) if m.group(1) in line)
    return "DEM/in.liggghts, line %d:" % n


def run_solver(case):
    start = time.time()
    with open(os.path.join(case, "log.solver"), "wb") as out:
        try:
            p = subprocess.run(["bfbReactingDEMFoam"], cwd=case, stdout=out,
                               stderr=subprocess.STDOUT, timeout=TIME_LIMIT)
            rc = p.returncode
        except subprocess.TimeoutExpired:
            rc = None
    text = open(os.path.join(case, "log.solver"), errors="replace").read()
    dem = os.path.join(case, "log.liggghts")
    log_bytes = len(text) + (os.path.getsize(dem) if os.path.exists(dem) else 0)
    return rc, text, log_bytes, time.time() - start


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", default=None)
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="bfb_solverBadInput_")
    base = os.path.join(work, "base")
    if os.path.isdir(base):
        shutil.rmtree(base)
    copy_tutorial("verification/singleParticleSettling", base)
    edit(os.path.join(base, "system", "controlDict"), "endTime         0.4;", "endTime         0.002;")
    p = subprocess.run(["./Allrun"], cwd=base)
    log = open(os.path.join(base, "log.bfbReactingDEMFoam")).read()
    check(p.returncode == 0 and "End" in log, "the unchanged case runs (0.002 s)")
    for d in os.listdir(base):
        if re.match(r"^0\.\d+$", d):
            shutil.rmtree(os.path.join(base, d))
    tally = {"tried": 0, "named": 0, "no message": 0, "silent": 0, "hang": 0}
    for name, kind, setup, words in variants():
        case = os.path.join(work, re.sub(r"[^A-Za-z0-9]+", "_", name))
        if os.path.isdir(case):
            shutil.rmtree(case)
        shutil.copytree(base, case)
        for f in ("log.liggghts", "log.bfbReactingDEMFoam"):
            if os.path.exists(os.path.join(case, f)):
                os.remove(os.path.join(case, f))
        setup(case)
        words = [resolve(case, w) for w in words]
        rc, text, log_bytes, seconds = run_solver(case)
        tally["tried"] += 1
        missing = [w for w in words if w not in text]
        if rc is None:
            tally["hang"] += 1
        elif rc == 0:
            tally["silent"] += 1
        elif missing:
            tally["no message"] += 1
        else:
            tally["named"] += 1
        ok = rc not in (None, 0) and not missing and log_bytes < LOG_LIMIT
        check(ok, "[%s] %s: exit %s after %.1f s, %d bytes of log%s" % (
            kind, name, rc, seconds, log_bytes,
            "" if not missing else "; output lacks %s" % missing))
        if not ok:
            print("\n".join(text.splitlines()[-25:]))
    print("tally: %(tried)d bad inputs, %(named)d named errors, %(no message)d without message, "
          "%(silent)d silent results, %(hang)d hangs" % tally)
    check(tally["named"] == tally["tried"], "every bad input gets a named error")
    finish()


if __name__ == "__main__":
    main()
