#!/usr/bin/python3
"""bfbTimeAverage on autoregressive AR(1) series, whose integrated autocorrelation time is
known exactly: tau_int = (1 + phi)/(1 - phi) samples.  Checks tau_int within 15% for
phi = 0 and 0.9 (and 0.98 within 25%), and that the 95% interval covers the true mean 0 in
92-98% of 400 independent series of 20000 samples at phi = 0.9 (the plain standard
error, tau_int = 1, covers it in about 40%).  Non-finite samples are refused."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "python"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from bfbtest import check, finish  # noqa: E402
from bfbTimeAverage import time_average  # noqa: E402


def ar1(rng, phi, n):
    """x_k = phi x_{k-1} + e_k, started in its stationary distribution (var 1)."""
    e = rng.standard_normal(n) * np.sqrt(1 - phi * phi)
    x = np.empty(n)
    x[0] = rng.standard_normal()
    for k in range(1, n):
        x[k] = phi * x[k - 1] + e[k]
    return x


def main():
    rng = np.random.default_rng(20261222)
    for phi, n, tol in ((0.0, 20000, 0.15), (0.9, 100000, 0.15), (0.98, 200000, 0.25)):
        exact = (1 + phi) / (1 - phi)
        r = time_average(ar1(rng, phi, n))
        check(abs(r["tau_int"] / exact - 1) <= tol,
              "AR(1) phi %g: tau_int %.2f against %.2f samples (within %.0f%%)" % (phi, r["tau_int"], exact, 100 * tol))
    covered = plain = 0
    runs = 400
    for _ in range(runs):
        x = ar1(rng, 0.9, 20000)
        r = time_average(x)
        covered += abs(r["mean"]) <= r["half_width_95"]
        plain += abs(r["mean"]) <= 1.96 * np.std(x) / np.sqrt(len(x))
    check(0.92 <= covered / runs <= 0.98,
          "phi 0.9: the 95%% interval covers the true mean in %.1f%% of %d series (plain standard error: %.1f%%)"
          % (100 * covered / runs, runs, 100 * plain / runs))
    try:
        time_average([1.0, float("nan"), 2.0])
        check(False, "a NaN sample is refused")
    except ValueError as e:
        check("finite" in str(e), "a NaN sample is refused: %s" % e)
    finish()


if __name__ == "__main__":
    main()
