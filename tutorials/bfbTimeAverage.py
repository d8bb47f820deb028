"""Time averages of a bubbling bed's signals over a window, with a 95% confidence interval of
the mean that accounts for their autocorrelation, and the window's default start (the end
of the initial transient).

A bed's pressure drop, outlet composition or height sampled every step is correlated over
a bubble period, so the plain standard error of n samples is far too small.  The variance
of the mean is sigma^2 tau_int / n with the integrated autocorrelation time
tau_int = 1 + 2 sum_k rho_k (in samples); n_eff = n / tau_int.

The estimator is libbfbphysics' (physics/include/bfbTimeAverage.h, through ctypes:
physics/python/bfbphysics.py), the one bfbBubbles' averages use too; this module applies
the minimum effective sample size, names its refusals, and holds the window-start rule.

Method (chosen on coverage measurements, below):
- rho_k from the mean-removed, biased (1/n) autocovariance, by FFT;
- the sum is cut at the window W of U. Wolff's automatic windowing ("Monte Carlo errors with
  less errors", Comput. Phys. Commun. 156 (2004) 143; S = 1.5): W is the first lag where
  the truncation bias estimated from the exponential decay of rho falls below the
  statistical error of the sum.  (The earlier version of this module cut at the first
  W >= 5 tau_int(W), A. D. Sokal, "Monte Carlo methods in statistical mechanics", 1996,
  sec. 3, with the normal quantile: 88-93% coverage at n = 50 tau_int >= 2; with the
  corrections below that window, never shorter than 5 lags, still over-covered (99%)
  nearly uncorrelated signals.)
- tau_int is multiplied by 1 + (2W + 1)/n, Wolff's correction (same paper) of the bias
  that removing the sample mean puts into every rho_k (about -tau_int/n each);
- an estimate below 1 (no positive correlation seen, or an oscillating signal whose
  partial sums dip) is raised to 1: conservative for anticorrelated signals;
- the half-width is t(dof) sqrt(c_0 tau_int / n), with the two-sided 95% Student-t
  quantile on dof = n / (2W + 1): the estimate's relative variance is 2 (2W + 1) / n
  (N. Madras and A. D. Sokal, J. Stat. Phys. 50 (1988) 109; Sokal 1996, sec. 3), which a
  chi-square variance estimate has with that many degrees of freedom (Satterthwaite).
  When tau_int was raised to 1 the variance is the sample variance's: dof = n - 1.
- Below MIN_EFFECTIVE_SAMPLES effective samples no interval is given (window_statistics:
  ci95 None and a reason; strict=True raises TooFewEffectiveSamples, a ValueError).

Measured coverage of the true mean (tutorials/tests/timeAverageCoverage.py, 2000 seeded
AR(1) series per cell, x_k = phi x_{k-1} + e_k, tau_int = (1 + phi)/(1 - phi); 93-97%
required, binomial 1-sigma 0.5%; series refused for n_eff < 20 are left out and counted):
    tau_int (samples)            1     2     5    10    20    50
    n = 50 tau_int   covered %  96.8  95.3  94.6  94.9  95.7  95.2
                     refused %   1.1   0.2   0.1   0.0   0.1   0.1
    n = 200 tau_int  covered %  95.1  95.3  95.3  95.7  95.8  96.0   (none refused)
(tau_int 1, n 50 over 20000 series: 96.0%; its windows that happen to show positive
correlation get a wider interval than needed.)  Minimum effective sample size:
MIN_EFFECTIVE_SAMPLES = 20, see its comment.  Oscillating signals (AR(2) of periods 4-100
samples, 1000 series each): 95.6-100%, as the raised and truncated estimates of tau_int err
on the safe side there (tau_int, hence n_eff's shortfall, overestimated by up to 2x).

Window start: MSER-5 (K. P. White, "An effective truncation heuristic for bias reduction in
simulation output", Simulation 69 (1997) 323; batch means of 5 as in White, Cobb and
Spratt 2000): the truncation d that minimises the naive squared standard error of the
mean of what remains, sum_{j>=d} (z_j - zbar_d)^2 / (k - d)^2 over the k batch means z.
It trades the transient's bias against the samples lost.  A minimum in the last half of
the series means the series drifts or is still settling: refused.  The batches are at
least tau_int long (tau_int of the series' last half, its linear trend removed): the statistic is a naive standard
error, and over batches much shorter than the correlation time a slow wander of a
stationary signal (the outlet CH4 of the quick tutorial: tau_int 0.25 s, 2500 samples)
looks like a drift, its minimum falling at the end.  With batches of tau_int the last
MSER_MIN_TAIL batches hold about as many effective samples.  A series shorter than
2 MSER_MIN_TAIL tau_int gets the longest batches it allows (len/(2 MSER_MIN_TAIL), the
search then covers its first half only), and the caller is told: its start is less
certain (the quick tutorial's outlet CH4 after 1.5 s: batches of 0.0375 s for tau_int
0.14 s).  Measured (the unit
test): on AR(1) series the cut lies where an exponential transient has decayed to about
one standard deviation of the samples (median 0.9 sigma; 0.25-3 sigma in 98% of them); a
slow transient's remainder can still bias the window's mean by more than its interval
(20 sigma decaying over 500 samples, in 5000 samples of tau_int 10: 4 standard errors of
the mean in the worst 5% of the series), so a window that starts there should be long
compared with the decay.

usage as a module:
    window_statistics(samples, quantity, strict=False)
        -> dict(mean, std, ci95, n, n_eff, tau_int, dof, window, reason)
    time_average(samples) -> the same with half_width_95 (= ci95), never refused
    steady_state_start(times, values, quantity) -> (index, time)
    latest_steady_state_start({quantity: (times, values)}) -> (time, quantity, starts)"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "physics", "python"))
import bfbphysics  # noqa: E402

CONFIDENCE = 0.95   # bfbTimeAverage.h's BFB_TA_CONFIDENCE
# No interval below 20 effective samples: there the estimate of tau_int is itself too
# uncertain (timeAverageCoverage.py --table, AR(1), 2000 series per cell).  Of windows
# truly 50 tau_int long 99-100% pass and cover 94.6-95.7%; 30 tau_int: 86-93% pass, cover
# 93.8-95.9%; 20 tau_int: 57-72% pass, cover 91-94%; 15 tau_int: 37-39% pass, cover only
# 85-91%, 10 tau_int: 13-30% pass, cover 72-81% (those that pass are the ones whose tau_int
# came out low).  A higher minimum does not help the windows near it (at 30, windows of 30
# tau_int cover 91.5-95.4%) and refuses 4-7% of those of 50 tau_int.
MIN_EFFECTIVE_SAMPLES = bfbphysics.time_average_min_effective_samples()
MSER_BATCH = 5          # samples per batch mean of MSER-5
# MSER does not consider remainders of fewer batches than this: the statistic of a short
# remainder is noisy, and its minimum fell there by chance (a false 'not stationary') in
# 2.7% of stationary 200-sample AR(1) series with 10 batches, 0.4% with 20.
MSER_MIN_TAIL = 20


class NotJudgeable(ValueError):
    """steady_state_start on a series too short for its own correlation time."""


class TooFewEffectiveSamples(ValueError):
    """window_statistics(strict=True) on a window with n_eff below the minimum."""

    def __init__(self, message, quantity, n, n_eff, minimum):
        super().__init__(message)
        self.quantity, self.n, self.n_eff, self.minimum = quantity, n, n_eff, minimum


def t_quantile(dof, confidence=CONFIDENCE):
    """t with P(|T| <= t) = confidence for Student's T on dof >= 1 degrees of freedom (real,
    scalar or array; libbfbphysics' bfb_t_quantile)."""
    nu = np.asarray(dof, dtype=float)
    t = np.array([bfbphysics.t_quantile(float(v), confidence) for v in nu.ravel()]).reshape(nu.shape)
    return float(t) if t.ndim == 0 else t


def _finite_samples(samples, quantity, least=2):
    """The samples as a float array; a named error unless there are >= least, all finite."""
    x = np.asarray(samples, dtype=float).ravel()
    bad = np.nonzero(~np.isfinite(x))[0]
    if len(bad):
        raise ValueError("%s: %d of %d samples are not finite (NaN or inf; the first is sample %d): "
                         "a time average needs finite samples" % (quantity, len(bad), len(x), bad[0]))
    if len(x) < least:
        raise ValueError("%s: need at least %d finite samples, got %d" % (quantity, least, len(x)))
    return x


def mean_intervals(rows):
    """The statistics of each row of rows (series of equal length, finite: not checked here,
    e.g. replicas) as a dict of arrays: mean, std (ddof 1), ci95 (half-width), n_eff, tau_int
    (samples, bias-corrected), dof of the t-quantile, window W (samples); and n.  No
    minimum n_eff is applied here (window_statistics applies it)."""
    x = np.atleast_2d(np.asarray(rows, dtype=float))
    results = [bfbphysics.time_average(np.ascontiguousarray(row)) for row in x]
    out = {k: np.array([r[k] for r in results]) for k in ("mean", "std", "ci95", "n_eff", "tau_int", "dof")}
    out["window"] = np.array([r["window"] for r in results])
    out["n"] = x.shape[1]
    return out


def window_statistics(samples, quantity="samples", min_n_eff=MIN_EFFECTIVE_SAMPLES, strict=False):
    """The statistics of one window of equally spaced samples of a quantity: dict(mean, std,
    ci95, n, n_eff, tau_int, dof, window, reason).  With fewer than min_n_eff effective samples
    ci95 is None and reason says why (strict: TooFewEffectiveSamples is raised instead);
    otherwise reason is None.  Non-finite samples are refused (ValueError)."""
    x = _finite_samples(samples, quantity)
    r = {k: (v if k == "n" else v[0].item()) for k, v in mean_intervals(x[None, :]).items()}
    r["reason"] = None
    if r["n_eff"] < min_n_eff:
        r["reason"] = ("%s: %.1f effective samples (n %d, tau_int %.3g samples) are fewer than the "
                       "minimum %g: no %g%% confidence interval of the mean (the interval itself would "
                       "be unreliable); average over a longer window"
                       % (quantity, r["n_eff"], r["n"], r["tau_int"], min_n_eff, 100 * CONFIDENCE))
        if strict:
            raise TooFewEffectiveSamples(r["reason"], quantity, r["n"], r["n_eff"], min_n_eff)
        r["ci95"] = None
    return r


def time_average(samples):
    """Mean of equally spaced samples and the half-width of its 95% interval: the statistics
    of window_statistics with half_width_95 = ci95, given whatever n_eff (which the caller
    reports); non-finite samples are refused."""
    r = window_statistics(samples, min_n_eff=0)
    r["half_width_95"] = r["ci95"]
    return r


def _checked_series(times, values, quantity):
    """times and values as float arrays of one length, finite, times increasing."""
    t = _finite_samples(times, quantity + " times", least=1)
    x = _finite_samples(values, quantity, least=1)
    if len(t) != len(x):
        raise ValueError("%s: %d times for %d values" % (quantity, len(t), len(x)))
    if np.any(np.diff(t) <= 0):
        raise ValueError("%s: the times must increase (sample %d does not)"
                         % (quantity, int(np.argmax(np.diff(t) <= 0)) + 1))
    return t, x


def mser_truncation(values, batch=MSER_BATCH, min_tail=MSER_MIN_TAIL):
    """MSER of the batch means (of batch samples each, an incomplete last batch dropped):
    the truncation in samples (a multiple of batch) and the number of batches k.  The
    statistic is searched over truncations that leave at least min_tail batches."""
    x = np.asarray(values, dtype=float)
    k = len(x) // batch
    z = x[:k * batch].reshape(k, batch).mean(axis=1)
    z = z - z.mean()
    tail_sum = np.cumsum(z[::-1])[::-1]           # sums over batches d .. k-1
    tail_squares = np.cumsum((z * z)[::-1])[::-1]
    m = np.arange(k, 0, -1, dtype=float)          # batches left after truncating d
    stat = (tail_squares - tail_sum ** 2 / m) / m ** 2
    d = int(np.argmin(stat[:k - min_tail + 1]))
    return d * batch, k


def mser_batch(values):
    """Samples per MSER batch: MSER_BATCH, or tau_int of the series' last half if longer.
    The half's linear trend is removed first: a drift is MSER's to find, not a correlation
    to batch over (it would make the batches as long as the series)."""
    half = np.asarray(values, dtype=float)[len(values) // 2:]
    if len(half) < 3:
        return MSER_BATCH
    k = np.arange(len(half), dtype=float)
    residual = np.ascontiguousarray(half - np.polyval(np.polyfit(k, half, 1), k))
    return max(MSER_BATCH, int(math.ceil(bfbphysics.time_average(residual)["tau_int"])))


def steady_state_start(times, values, quantity="series", batch=None, min_tail=MSER_MIN_TAIL, info=None):
    """The default start of a time-average window: the MSER truncation of the series over
    batches of max(5, tau_int) samples (mser_batch, unless batch is given), as (sample index,
    time).  A series shorter than 2 min_tail tau_int gets the longest batches it allows,
    len/(2 min_tail), and info (a dict, if given) says so: shortened True, with batch and
    tau_int_samples.  Refused (ValueError) when the start lies in the last half of the series
    (the series drifts or is still settling), and (NotJudgeable) when the series holds
    fewer than 2 min_tail batches of MSER_BATCH."""
    t, x = _checked_series(times, values, quantity)
    if len(x) < 2 * min_tail * MSER_BATCH:
        raise NotJudgeable("%s: %d samples are too few for a steady-state start (MSER needs at least %d)"
                           % (quantity, len(x), 2 * min_tail * MSER_BATCH))
    tau = mser_batch(x) if batch is None else batch
    batch = min(tau, len(x) // (2 * min_tail))
    if info is not None:
        info.update(batch=batch, tau_int_samples=tau, shortened=batch < tau)
    start, k = mser_truncation(x, batch, min_tail)
    if start >= (k * batch) / 2:
        raise ValueError("%s is not stationary: its MSER truncation (batches of %d samples), t = %.6g (sample %d "
                         "of %d), lies in the last half of the series (it drifts, is still settling, or varies "
                         "slowly compared with its length); run longer"
                         % (quantity, batch, t[start], start, len(x)))
    return start, float(t[start])


def latest_steady_state_start(series, notes=None):
    """series: {quantity: (times, values)}.  The latest of their steady-state starts:
    (time, the quantity it is of, {quantity: start time}); refused as steady_state_start.
    notes (a list, if given) gets one line per series whose batches had to be shorter than
    its tau_int (the start is then less certain)."""
    starts = {}
    for q, (t, v) in series.items():
        info = {}
        starts[q] = steady_state_start(t, v, q, info=info)[1]
        if notes is not None and info["shortened"]:
            dt = (t[-1] - t[0]) / (len(t) - 1)
            notes.append("%s: batches of %d samples (%.3g s), shorter than its tau_int %d samples (%.3g s): the run "
                         "is shorter than the %d tau_int a judged start needs" % (
                             q, info["batch"], info["batch"] * dt, info["tau_int_samples"],
                             info["tau_int_samples"] * dt, 2 * MSER_MIN_TAIL))
    if not starts:
        raise ValueError("latest_steady_state_start: no series given")
    latest = max(starts, key=starts.get)
    return starts[latest], latest, starts
