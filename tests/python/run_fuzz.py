"""Run a libFuzzer target: seconds = 0 replays the seed corpus once (a quick
regression check); seconds > 0 fuzzes for that long from the seeds, keeping
the grown corpus in workdir. A crash, sanitizer report or leak fails the test.

    run_fuzz.py FUZZER SEEDS WORKDIR SECONDS [LIBFUZZER_OPTION...]
Options after SECONDS (e.g. -dict=FILE, -max_len=N) go to the fuzzer after
the defaults, so that they override them."""
import os
import shutil
import subprocess
import sys

fuzzer, seeds, work, seconds = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
extra = sys.argv[5:]
os.makedirs(work, exist_ok=True)
files = sorted(os.path.join(seeds, f) for f in os.listdir(seeds))
if seconds == 0:
    r = subprocess.run([fuzzer] + extra + files, cwd=work)
    sys.exit(r.returncode)
corpus = os.path.join(work, "corpus")
os.makedirs(corpus, exist_ok=True)
for f in files:
    shutil.copy(f, corpus)
r = subprocess.run([fuzzer, "-max_total_time=%d" % seconds, "-timeout=20", "-rss_limit_mb=4096",
                    "-max_len=65536", "-print_final_stats=1"] + extra + [corpus], cwd=work)
sys.exit(r.returncode)
