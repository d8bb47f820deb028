#!/usr/bin/python3
"""read_restart and write_restart of liggghtsBFB (bfbRestartCommands.h): real runs.

usage: restarts.py <check> --launcher PATH [--workdir DIR]
checks:
  write     the file appears whole at once: no temporary left, stale temporaries of a
            killed write removed, read back with all atoms, serial and 2 ranks; 'restart.*'
            patterns on both sides;
  cut       a cut or empty restart (200 bytes, every 10 % of the file, the last 8 bytes,
            0 bytes, a text file) ends with an error naming the file within seconds and
            less than 1 MB of output, serial and 2 ranks (Debian's liggghts itself hangs
            on a header cut: 'Restart file version does not match' forever);
  messages  errors reach a redirected standard output with the script and line, from
            rank 0 and under mpirun."""
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "inputs")
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
from bfbtest import check, run_check_from_command_line, run_liggghts  # noqa: E402

def atoms_read(p, what="read"):
    for line in p.stdout.splitlines():
        if line.startswith("atoms %s:" % what):
            return int(line.split()[2])
    return None


def write_one(a, wd, name, ranks=1):
    return run_liggghts(a.launcher, os.path.join(INPUTS, "in.restartWrite"), wd,
                        {"file": name}, np_ranks=ranks, timeout=300)


def check_write(a):
    for ranks in (1, 2):
        wd = tempfile.mkdtemp(dir=a.workdir, prefix="write%d_" % ranks)
        stale = os.path.join(wd, "restart.bed.tmp.12345")
        open(stale, "w").write("left by a killed write")
        n_atoms = atoms_read(write_one(a, wd, "restart.bed", ranks), "written")
        left = glob.glob(os.path.join(wd, "*.tmp.*"))
        check(os.path.isfile(os.path.join(wd, "restart.bed")) and not left,
              "%d rank(s): restart.bed written, no temporary left (stale one removed): %s"
              % (ranks, left))
        for read_ranks in (1, 2):
            p = run_liggghts(a.launcher, os.path.join(INPUTS, "in.restartRead"), wd,
                             {"file": "restart.bed"}, np_ranks=read_ranks, timeout=300)
            check(n_atoms and atoms_read(p) == n_atoms, "written on %d, read on %d rank(s): %s of "
                  "%s atoms" % (ranks, read_ranks, atoms_read(p), n_atoms))
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="star_")
    n_atoms = atoms_read(write_one(a, wd, "restart.*"), "written")
    names = sorted(os.path.basename(f) for f in glob.glob(os.path.join(wd, "restart.*")))
    check(names == ["restart.100"], "'restart.*' is written as the step's file: %s" % names)
    shutil.copy(os.path.join(wd, "restart.100"), os.path.join(wd, "restart.20"))
    open(os.path.join(wd, "restart.300"), "wb").write(b"")
    p = run_liggghts(a.launcher, os.path.join(INPUTS, "in.restartRead"), wd,
                     {"file": "restart.*"}, expect_ok=False, timeout=60)
    check(p.returncode != 0 and "restart.300" in p.stdout and "empty" in p.stdout,
          "'restart.*' checks the file it resolves to (the highest step, an empty one)")
    os.remove(os.path.join(wd, "restart.300"))
    p = run_liggghts(a.launcher, os.path.join(INPUTS, "in.restartRead"), wd, {"file": "restart.*"})
    check(n_atoms and atoms_read(p) == n_atoms, "'restart.*' reads the highest step's whole file")


def check_cut(a):
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="cut_")
    write_one(a, wd, "restart.whole")
    data = open(os.path.join(wd, "restart.whole"), "rb").read()
    sizes = sorted({0, 200, len(data) - 8} | {len(data) * k // 10 for k in range(1, 10)})
    cases = [("cut to %d of %d bytes" % (n, len(data)), data[:n]) for n in sizes]
    cases.append(("a text file", b"# not a restart\nread_restart x\n"))
    worst_time, worst_bytes, failures = 0.0, 0, 0
    for ranks in (1, 2):
        for what, content in cases:
            if ranks == 2 and what != cases[1][0] and what != cases[-2][0]:
                continue   # under mpirun: the header cut and the atom-data cut
            name = "restart.bad"
            open(os.path.join(wd, name), "wb").write(content)
            start = time.time()
            try:
                p = run_liggghts(a.launcher, os.path.join(INPUTS, "in.restartRead"), wd,
                                 {"file": name}, np_ranks=ranks, expect_ok=False, timeout=30)
                rc, out = p.returncode, p.stdout
            except Exception as e:   # a timeout: the hang this guards against
                rc, out = None, str(e)
            seconds = time.time() - start
            log = os.path.getsize(os.path.join(wd, "log.liggghts"))
            ok = (rc not in (None, 0) and "restart file restart.bad" in out
                  and "in.restartRead, line" in out and len(out) + log < 1 << 20)
            failures += not ok
            worst_time, worst_bytes = max(worst_time, seconds), max(worst_bytes, len(out) + log)
            check(ok, "%d rank(s), %s: exit %s in %.1f s, %d bytes of output and log"
                  % (ranks, what, rc, seconds, len(out) + log))
            if not ok:
                print(out[-2000:])
    print("cut restarts: %d tried, slowest %.1f s, largest output %d bytes" %
          (len(cases) + 2, worst_time, worst_bytes))


def check_messages(a):
    wd = tempfile.mkdtemp(dir=a.workdir, prefix="messages_")
    text = open(os.path.join(INPUTS, "in.restartWrite")).read().replace(
        "fix             integrate all nve/sphere", "fix             integrate all nve/spheer")
    path = os.path.join(wd, "in.bad")
    open(path, "w").write(text)
    line = next(i + 1 for i, s in enumerate(text.splitlines()) if "nve/spheer" in s)
    for ranks in (1, 2):
        out_file = os.path.join(wd, "out%d.txt" % ranks)
        cmd = "%s%s -in %s -var file r > %s 2>&1" % (
            "mpirun --oversubscribe -np 2 " if ranks == 2 else "", a.launcher, path, out_file)
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        rc = subprocess.run(cmd, shell=True, cwd=wd, env=env, timeout=120).returncode
        out = open(out_file, errors="replace").read()
        check(rc != 0 and "ERROR" in out and "nve/spheer" in out and
              ("in.bad, line %d:" % line) in out,
              "%d rank(s), output redirected to a file: the error with its script line %d "
              "(exit %d)" % (ranks, line, rc))


if __name__ == "__main__":
    run_check_from_command_line({"write": check_write, "cut": check_cut,
                                 "messages": check_messages}, "bfb_restarts_")
