#!/usr/bin/python3
"""Coverage of bfbTimeAverage's 95% interval of the mean on seeded AR(1) series of known
mean (0) and tau_int = (1 + phi)/(1 - phi): for tau_int = 1, 2, 5, 10, 20, 50 samples and
windows of n = 50 and 200 tau_int, 2000 series each, the interval covers the true mean in
93-97% of the series it is given for (binomial 1-sigma 0.5%), and it is refused (fewer than
MIN_EFFECTIVE_SAMPLES effective samples) for at most 2% of the 50 tau_int ones and none of
the 200 tau_int ones.  Oscillating AR(2) series (a bubbling bed's signals) are covered in at
least 93%.  With --table: also n = 5 .. 100 tau_int and the pass rate at several minima
(the numbers of the module docstring; about a minute)."""
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(HERE, ".."))
from autoregressive import ar1_with_tau, ar2_oscillating  # noqa: E402
from bfbtest import check, finish  # noqa: E402
from bfbTimeAverage import MIN_EFFECTIVE_SAMPLES, mean_intervals  # noqa: E402

SERIES = 2000
CHUNK = 200    # series generated and analysed at a time (memory)
TAUS = (1, 2, 5, 10, 20, 50)


def statistics(make, count):
    """mean_intervals of count series from make(count), in chunks; one dict of arrays."""
    parts = [mean_intervals(make(min(CHUNK, count - i))) for i in range(0, count, CHUNK)]
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0] if k != "n"}


def coverage(r, minimum=MIN_EFFECTIVE_SAMPLES):
    """(fraction given an interval, fraction of those covering the true mean 0)."""
    given = r["n_eff"] >= minimum
    covered = np.abs(r["mean"]) <= r["ci95"]
    return given.mean(), (covered[given].mean() if given.any() else float("nan"))


def ar1_coverage(rng, lengths, table):
    for length in lengths:
        row = []
        for tau in TAUS:
            r = statistics(lambda c: ar1_with_tau(rng, tau, length * tau, c), SERIES)
            given, cover = coverage(r)
            row.append("%5.1f" % (100 * cover))
            if table:
                print("  n = %3d tau_int, tau_int %2d: all %.1f%%; pass%% / cover%% at minimum n_eff %s"
                      % (length, tau, 100 * np.mean(np.abs(r["mean"]) <= r["ci95"]),
                         ", ".join("%d: %.0f/%.1f" % ((m,) + tuple(100 * v for v in coverage(r, m)))
                                   for m in (10, 15, 20, 25, 30, 40))))
            if length in (50, 200):
                most_refused = 0.02 if length == 50 else 0.0
                check(0.93 <= cover <= 0.97 and 1 - given <= most_refused,
                      "AR(1) tau_int %d, n = %d tau_int = %d samples, %d series: the 95%% interval covers "
                      "the true mean in %.1f%% (93-97%%), %.1f%% refused (<= %.0f%%), median n_eff %.1f"
                      % (tau, length, length * tau, SERIES, 100 * cover, 100 * (1 - given),
                         100 * most_refused, np.median(r["n_eff"])))
        print("coverage %% at n = %3d tau_int for tau_int %s: %s" % (length, TAUS, " ".join(row)))


def ar2_coverage(rng):
    for period, decay, n in ((20, 0.9, 500), (50, 0.97, 1666)):
        made = []

        def make(c):
            x, tau = ar2_oscillating(rng, period, decay, n, c)
            made.append(tau)
            return x
        r = statistics(make, 1000)
        given, cover = coverage(r)
        check(cover >= 0.93 and given >= 0.98,
              "oscillating AR(2), period %d samples, envelope %g^k, n %d (tau_int %.2f): covered in %.1f%% "
              "(>= 93%%, conservative allowed), %.1f%% given, median tau_int estimate %.2f"
              % (period, decay, n, made[0], 100 * cover, 100 * given, np.median(r["tau_int"])))


def main():
    table = "--table" in sys.argv[1:]
    start = time.time()
    rng = np.random.default_rng(20270105)
    ar1_coverage(rng, (5, 10, 15, 20, 30, 50, 100, 200) if table else (50, 200), table)
    ar2_coverage(rng)
    print("run time %.1f s" % (time.time() - start))
    finish()


if __name__ == "__main__":
    main()
