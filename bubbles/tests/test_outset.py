"""Crash safety of the output set (src/outset.h): bubbles.h5, bubbles_summary.csv and
bubbles_averages.csv are replaced as one set, committed by bubbles_manifest.txt.
(a) A run killed (SIGKILL, through the BFB_BUBBLES_TEST_KILL_AT hook) at every step of
    writing and committing leaves the previous complete set (killed before the commit)
    or, once the next run has completed the renames, the new complete set (killed after
    it); a reader can tell the state at once by the manifest; never a mix. Real kill -9
    at spread moments of a longer run give the same.
(b) Stale "<name>.tmp.<pid>" files of our outputs whose process is gone (or whose pid now
    runs another program) are removed by the next run; other files, and those of a
    running bfbBubbles, are left alone.
(c) A run that fails on bad input leaves the previous set untouched."""
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import foamcase as fc  # noqa: E402

check = fc.Checker()
SET = fc.OUTPUT_SET
STAGES_BEFORE = ["staged:bubbles.h5", "staged:bubbles_summary.csv", "staged:bubbles_averages.csv", "manifest-staged"]
STAGES_AFTER = ["committed", "renamed:bubbles.h5", "renamed:bubbles_summary.csv", "renamed:bubbles_averages.csv"]


def make_case(name, nx=10, ny=20, times=("0.1", "0.2", "0.3")):
    case = fc.workdir(name)
    m = fc.hex_mesh(np.linspace(0, 0.01, nx + 1), np.linspace(0, 0.02, ny + 1), [0, 1e-3])
    ctr, _ = m.geometry()
    for k, t in enumerate(times):
        e = np.where(ctr[:, 1] < 0.012, 0.45, 1.0)
        yc = 0.003 + 0.0005 * k
        e[(ctr[:, 0] - 0.005) ** 2 + (ctr[:, 1] - yc) ** 2 < 0.002 ** 2] = 0.9
        e[(ctr[:, 0] - 0.005) ** 2 + (ctr[:, 1] - yc) ** 2 < 0.0015 ** 2] = 0.75
        fc.write_field(case, t, "voidfraction", e, m)
    fc.write_mesh(case, m)
    return case


OLD = ["-threshold", "0.8"]
NEW = ["-threshold", "0.7", "-bedVoidage", "0.7"]   # other bubbles, other bed heights: other files


def run(case, out, args, kill_at=None):
    env = dict(os.environ)
    env.pop("BFB_BUBBLES_TEST_KILL_AT", None)
    if kill_at:
        env["BFB_BUBBLES_TEST_KILL_AT"] = kill_at
    return fc.run_timed(["-case", case, "-quiet", "-output", out] + args, 60, env=env)


def contents(out):
    return {n: open(os.path.join(out, n), "rb").read() if os.path.exists(os.path.join(out, n)) else None for n in SET}


def leftovers(out):
    return sorted(f for f in os.listdir(out) if ".tmp." in f)


def recover(out):
    """A run that fails after its start (no mesh): it completes an interrupted commit and
    removes stale temporary files, and writes nothing."""
    empty = fc.workdir("outset_no_case")
    return run(empty, out, [])


case = make_case("outset")
ref_new = os.path.join(case, "ref_new")
run(case, ref_new, NEW)
ref = contents(ref_new)          # the CSVs of a complete NEW run (bubbles.h5 differs by run id and timings)


def which_set(out, old, old_id):
    """'previous' (the old run's files, byte for byte, and its manifest), 'new' (a complete
    set of the NEW run), or what it is not."""
    state, rid = fc.output_set_state(out)
    cur = contents(out)
    if state == "complete" and rid == old_id and cur == old:
        return "previous"
    if state == "complete" and rid != old_id and all(cur[n] == ref[n] for n in SET if n.endswith(".csv")):
        return "new"
    return "%s (%s)" % (state, rid)


# ------------------------------------------------------------ (a) kill at each step
for stage in STAGES_BEFORE + STAGES_AFTER:
    out = os.path.join(case, "out_" + stage.replace(":", "_"))
    r = run(case, out, OLD)
    old, (state, old_id) = contents(out), fc.output_set_state(out)
    r = run(case, out, NEW, kill_at=stage)
    killed = r is not None and r.returncode == -signal.SIGKILL
    seen = which_set(out, old, old_id)
    after_commit = stage in STAGES_AFTER
    # what a reader sees right after the kill: the previous set intact before the commit;
    # after it the manifest names the new set, and files not yet renamed fail its check
    reader_ok = seen == "previous" if not after_commit else (seen == "new" or seen.startswith("incomplete"))
    rr = recover(out)
    final = which_set(out, old, old_id)
    expect = "new" if after_commit else "previous"
    check(killed and state == "complete" and reader_ok and final == expect and not leftovers(out)
          and rr is not None and rr.returncode == 1,
          "killed at %-28s: right after the kill a reader finds %s; after the next run's start: %s "
          "(expected %s), temporary files left %s" % (stage, seen, final, expect, leftovers(out)))
    if after_commit and stage != STAGES_AFTER[-1]:
        check("completed the output set of the interrupted run" in rr.stderr,
              "  the next run said it completed the commit: %s" % rr.stderr.strip().splitlines()[0])

# ------------------------------------------------------------ (a) real kill -9 of a longer run
big = make_case("outset_big", nx=100, ny=200, times=tuple("%.2f" % (0.01 * k) for k in range(1, 61)))
out = os.path.join(big, "out")
run(big, out, OLD)
t0 = time.time()
run(big, os.path.join(big, "timing"), NEW)
duration = time.time() - t0
ref_big = contents(os.path.join(big, "timing"))
seen_states = []
for frac in (0.1, 0.3, 0.5, 0.7, 0.9, 0.97, 1.0, 1.05):
    old, (_, old_id) = contents(out), fc.output_set_state(out)
    p = subprocess.Popen([fc.tool(), "-case", big, "-quiet", "-output", out] + NEW, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    time.sleep(frac * duration)
    p.send_signal(signal.SIGKILL)
    p.wait()
    recover(out)
    state, rid = fc.output_set_state(out)
    cur = contents(out)
    verdict = ("previous" if rid == old_id and cur == old else
               "new" if state == "complete" and all(cur[n] == ref_big[n] for n in SET if n.endswith(".csv"))
               else "mix: %s %s" % (state, rid))
    seen_states.append(verdict)
    check(verdict in ("previous", "new") and not leftovers(out),
          "kill -9 at %.0f%% of a %.2f s run: %s, temporary files left %s" % (100 * frac, duration, verdict,
                                                                              leftovers(out)))
    if verdict == "new":                # next kill again replaces an OLD-option set
        run(big, out, OLD)
print("real kills: %s" % ", ".join(seen_states))
if not check.fails:
    shutil.rmtree(big)                  # 20 MB of case; kept for a look when something failed

# ------------------------------------------------------------ (b) stale temporary files
out = os.path.join(case, "out_stale")
run(case, out, OLD)
dead = subprocess.Popen(["true"])
dead.wait()
# a running process of the tool's name (comm "bfbBubbles": a sleep started through a link of
# that name) stands for a concurrent run writing into the same directory
tool_dir = fc.workdir("outset_running")
os.symlink(shutil.which("sleep"), os.path.join(tool_dir, os.path.basename(fc.tool())))
running = subprocess.Popen([os.path.join(tool_dir, os.path.basename(fc.tool())), "60"])
stale = ["bubbles.h5.tmp.%d" % dead.pid, "bubbles_summary.csv.tmp.%d" % dead.pid,
         "bubbles_averages.csv.tmp.999999999", fc.MANIFEST + ".tmp.%d" % dead.pid,
         "bubbles_summary.csv.tmp.%d" % os.getpid()]   # pid reused by another program (this test)
keep = ["bubbles.h5.tmp.%d" % running.pid,          # a running bfbBubbles's
        "bubbles.h5.tmp.12a", "bubbles.h5.tmpx.5", "notes.tmp.%d" % dead.pid, "my_bubbles.h5.tmp.%d" % dead.pid,
        "user.csv"]
for f in stale + keep:
    open(os.path.join(out, f), "wb").write(b"partial")
label_tmp = os.path.join(case, "0.2", "bubbleLabel.tmp.%d" % dead.pid)
open(label_tmp, "w").write("partial")
r = run(case, out, OLD + ["-writeLabels"])
running.kill()
running.wait()
shutil.rmtree(tool_dir)
present = set(os.listdir(out))
check(r.returncode == 0 and not (set(stale) & present) and set(keep) <= present,
      "stale temporary files removed: %s gone; kept: %s" % (not (set(stale) & present), sorted(set(keep) & present)))
check("removed 5 stale temporary file(s) of an interrupted earlier run" in r.stderr
      and "belong to a running process and are left alone" in r.stderr, "the removal is reported: %s"
      % [l for l in r.stderr.splitlines() if "temporary" in l])
check(not os.path.exists(label_tmp) and os.path.exists(os.path.join(case, "0.2", "bubbleLabel")),
      "-writeLabels: a stale bubbleLabel.tmp.<pid> in the time directory removed")
check(fc.output_set_state(out)[0] == "complete", "the set is complete after the cleaning run")

# ------------------------------------------------------------ (c) a failing run changes nothing
old, (_, old_id) = contents(out), fc.output_set_state(out)
# the concurrent run has ended meanwhile (killed): its file is stale now, the others are not ours
was_running = "bubbles.h5.tmp.%d" % running.pid
before = [f for f in leftovers(out) if f != was_running]
bad = os.path.join(case, "0.3", "voidfraction")
keep_field = open(bad).read()
open(bad, "w").write(keep_field.replace("0.45000000000000001", "1.45", 1))
r = run(case, out, NEW)
open(bad, "w").write(keep_field)
check(r.returncode == 1 and which_set(out, old, old_id) == "previous" and leftovers(out) == before,
      "a run failing on a bad field (exit %d) leaves the previous set: %s; it removed the ended run's %s: %s"
      % (r.returncode, which_set(out, old, old_id), was_running, was_running not in leftovers(out)))
if not check.fails:
    shutil.rmtree(case)
check.done()
