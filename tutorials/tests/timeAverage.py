#!/usr/bin/python3
"""bfbTimeAverage apart from its coverage (timeAverageCoverage.py): the Student-t quantile
against tabulated values; tau_int of long AR(1) series (tau_int = (1 + phi)/(1 - phi)
exactly) within 15% for phi = 0 and 0.9 (and 0.98 within 25%); std is numpy's ddof = 1
one; fewer than MIN_EFFECTIVE_SAMPLES effective samples give no interval but a reason (and
TooFewEffectiveSamples with strict), short AR(1) windows are refused; time_average keeps
its keys and never refuses; non-finite samples are refused.  MSER-5: a step's end is found
(to a few batches), an exponential transient on AR(1) series is cut where it has
decayed to 0.25-3 sample standard deviations, stationary series are not refused, drifting ones are, and of
several series the latest start is taken."""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(HERE, ".."))
from autoregressive import ar1, ar1_with_tau  # noqa: E402
from bfbtest import check, finish  # noqa: E402
from bfbTimeAverage import (MIN_EFFECTIVE_SAMPLES, TooFewEffectiveSamples, latest_steady_state_start,  # noqa: E402
                            mean_intervals, steady_state_start, t_quantile,
                            time_average, window_statistics)


def raises(call, words):
    """The message of the ValueError call() raises if it names every one of words, else None."""
    try:
        call()
    except ValueError as e:
        return str(e) if all(w in str(e) for w in words) else None
    return None


def t_quantiles():
    table = {1: 12.706, 2: 4.303, 5: 2.571, 10: 2.228, 30: 2.042}
    got = {d: t_quantile(d) for d in table}
    check(all(abs(got[d] - table[d]) < 5e-4 for d in table),
          "two-sided 95%% t quantile at 1, 2, 5, 10, 30 dof: %s (tables: %s)"
          % (", ".join("%.4f" % got[d] for d in table), ", ".join("%.3f" % table[d] for d in table)))
    big = t_quantile(1e7)
    check(abs(big - 1.959964) < 1e-5 and abs(t_quantile(4, 0.5) - 0.7407) < 1e-4,
          "t quantile at 1e7 dof %.6f (normal 1.959964), the 50%% one at 4 dof %.4f (0.7407)"
          % (big, t_quantile(4, 0.5)))
    check(raises(lambda: t_quantile(0.5), ["dof", ">= 1"]) is not None, "t quantile refuses dof 0.5")


def tau_int_and_std(rng):
    for phi, n, tol in ((0.0, 20000, 0.15), (0.9, 100000, 0.15), (0.98, 200000, 0.25)):
        exact = (1 + phi) / (1 - phi)
        r = time_average(ar1(rng, phi, n)[0])
        check(abs(r["tau_int"] / exact - 1) <= tol,
              "AR(1) phi %g: tau_int %.2f against %.2f samples (within %.0f%%)" % (phi, r["tau_int"], exact, 100 * tol))
    x = ar1_with_tau(rng, 10, 3000, 4)
    rows = mean_intervals(x)
    one = [window_statistics(row, "x") for row in x]
    check(np.allclose(rows["std"], np.std(x, axis=1, ddof=1), rtol=1e-13, atol=0)
          and all(np.isclose(o["std"], np.std(row, ddof=1), rtol=1e-13, atol=0) for o, row in zip(one, x)),
          "std is the sample standard deviation, numpy's ddof=1 (%s)" % ", ".join("%.6f" % o["std"] for o in one))
    same = all(all(np.isclose(o[k], rows[k][i], rtol=1e-14) for k in ("mean", "ci95", "n_eff", "tau_int", "dof"))
               for i, o in enumerate(one))
    check(same, "window_statistics of one series equals mean_intervals' row (the one estimator)")


def refusal(rng):
    x = rng.standard_normal(15)
    r = window_statistics(x, "outlet CH4")
    check(r["ci95"] is None and r["reason"] and all(w in r["reason"] for w in ("outlet CH4", "n 15", "20")),
          "15 samples (n_eff <= 15 < %d): no interval, reason: %s" % (MIN_EFFECTIVE_SAMPLES, r["reason"]))
    try:
        window_statistics(x, "outlet CH4", strict=True)
        check(False, "strict: TooFewEffectiveSamples raised")
    except TooFewEffectiveSamples as e:
        check(isinstance(e, ValueError) and e.quantity == "outlet CH4" and e.n == 15
              and e.n_eff == r["n_eff"] and e.minimum == MIN_EFFECTIVE_SAMPLES
              and "%.1f effective samples" % r["n_eff"] in str(e),
              "strict: TooFewEffectiveSamples, a ValueError naming the quantity, n, n_eff and the minimum: %s" % e)
    ok = window_statistics(rng.standard_normal(400), "bed height", strict=True)
    check(ok["ci95"] is not None and ok["reason"] is None, "400 independent samples: an interval, no reason")
    for length, least in ((5, 0.95), (10, 0.8)):
        refused = np.mean([window_statistics(row, "x")["ci95"] is None
                           for row in ar1_with_tau(rng, 10, 10 * length, 2000)])
        check(refused >= least, "AR(1) tau_int 10, windows of %d tau_int (true n_eff %d): %.1f%% of 2000 refused "
              "(>= %.0f%%)" % (length, length, 100 * refused, 100 * least))
    t = time_average(x)
    check(all(k in t for k in ("mean", "half_width_95", "tau_int", "n_eff")) and t["half_width_95"] == t["ci95"]
          and t["half_width_95"] > 0, "time_average keeps mean, half_width_95, tau_int, n_eff and gives an interval "
          "whatever n_eff (15 samples: +-%.3f)" % t["half_width_95"])
    msg = raises(lambda: window_statistics([1.0, float("nan"), 2.0] * 10, "bed height"), ["bed height", "finite"])
    check(msg is not None, "a NaN sample is refused: %s" % msg)


def transient(rng):
    # AR(1) of tau_int 10 and variance 1 plus A exp(-t/t_d): MSER-5 cuts where the transient
    # has decayed to about one sample standard deviation
    amplitude, decay, n, count = 5.0, 100.0, 5000, 200
    t = np.arange(n) * 1e-3
    x = ar1_with_tau(rng, 10, n, count) + amplitude * np.exp(-np.arange(n) / decay)
    starts = np.array([steady_state_start(t, row, "outlet CH4")[0] for row in x])
    lo, hi = decay * math.log(amplitude / 3), decay * math.log(amplitude / 0.25)
    inside = np.mean((starts >= lo) & (starts <= hi))
    med = np.median(starts)
    check(inside >= 0.95 and decay * math.log(amplitude / 2) <= med <= decay * math.log(amplitude / 0.5),
          "transient %g exp(-k/%g) on AR(1): the MSER-5 start lies where it has decayed to 3-0.25 sigma "
          "(samples %.0f-%.0f) in %.1f%% of %d series (>= 95%%; 5/50/95th percentiles %.0f/%.0f/%.0f), "
          "median at %.2f sigma (0.5-2)" % (amplitude, decay, lo, hi, 100 * inside, count,
                                           *np.percentile(starts, [5, 50, 95]), amplitude * np.exp(-med / decay)))
    steps = np.where(np.arange(1000) < 100, 10.0, 0.0) + 0.1 * rng.standard_normal((count, 1000))
    at = np.array([steady_state_start(np.arange(1000.0), row, "step")[0] for row in steps])
    check(at.min() == 100 and np.median(at) == 100 and np.mean(at <= 150) >= 0.95,
          "a step of 100 sigma ending at sample 100: MSER-5 starts at 100 or later in all %d series, at 100 in "
          "%.0f%%, by 150 in %.1f%% (>= 95%%; the statistic's noise moves it by whole batches)"
          % (count, 100 * np.mean(at == 100), 100 * np.mean(at <= 150)))
    starts, refused = [], []
    for row in ar1_with_tau(rng, 10, 2000, count):
        try:
            starts.append(steady_state_start(np.arange(2000.0), row, "calm")[0])
        except ValueError as e:
            refused.append(str(e))
    check(not refused, "stationary AR(1), tau_int 10, 2000 samples: none of %d refused (latest start: sample %d)%s"
          % (count, max(starts + [0]), "; " + refused[0] if refused else ""))
    drifting = ar1_with_tau(rng, 10, n, 50) + 20.0 * np.arange(n) / n
    messages = [raises(lambda: steady_state_start(t, row, "bed height"), ["bed height", "not stationary", "last half"])
                for row in drifting]
    check(all(messages), "a drift of 20 sigma over the series: refused in all 50 (%s)" % messages[0])
    ch4 = ar1_with_tau(rng, 10, n)[0] + 5.0 * np.exp(-np.arange(n) / 100.0)
    bed = ar1_with_tau(rng, 10, n)[0] + 5.0 * np.exp(-np.arange(n) / 300.0)
    latest, which, each = latest_steady_state_start({"outlet CH4": (t, ch4), "bed height": (t, bed)})
    check(which == "bed height" and latest == steady_state_start(t, bed)[1] and each["outlet CH4"] < latest,
          "of outlet CH4 (start %.3f s) and bed height (%.3f s) the later start is taken: %s at %.3f s"
          % (each["outlet CH4"], each["bed height"], which, latest))
    # tau_int 50: MSER's 20 batches of tau_int in the last half need 2000 samples; 1000
    # get batches of 25, and the caller is told
    slow = ar1_with_tau(rng, 50, 1000)[0]
    info = {}
    steady_state_start(t[:1000], slow, "slow", info=info)
    check(info["shortened"] and info["batch"] == 25 and info["tau_int_samples"] > 25,
          "a series of 1000 samples of tau_int 50: batches of %d (tau_int estimated %d), said so"
          % (info["batch"], info["tau_int_samples"]))
    check(raises(lambda: steady_state_start(t[:150], ch4[:150], "short"), ["short", "150 samples", "200"])
          and raises(lambda: steady_state_start(t[::-1], ch4, "reversed"), ["reversed", "increase"])
          and raises(lambda: steady_state_start(t[:10], ch4, "mismatch"), ["mismatch", "10 times"]),
          "too short a series, decreasing times and a length mismatch are refused by name")


def main():
    rng = np.random.default_rng(20261222)
    t_quantiles()
    tau_int_and_std(rng)
    refusal(rng)
    transient(rng)
    finish()


if __name__ == "__main__":
    main()
