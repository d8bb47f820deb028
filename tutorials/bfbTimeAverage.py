"""Time averages of a bubbling bed's signals with a confidence interval that accounts for
their autocorrelation.

A bed's pressure drop, outlet composition or temperature sampled every step is strongly
correlated over a bubble period, so the plain standard error of N samples is far too
small. The variance of the mean is sigma^2 tau_int / N with the integrated
autocorrelation time tau_int = 1 + 2 sum_k rho_k (in samples), estimated with Sokal's
automatic window (the sum to the first M >= c tau_int(M), c = 5; A. D. Sokal, "Monte
Carlo methods in statistical mechanics", 1996, sec. 3). N / tau_int is the number of
effectively independent samples; with fewer than about 10 the interval is itself
uncertain and the result says so.
usage as a module: time_average(samples) -> dict(mean, half_width_95, tau_int, n_eff)"""
import numpy as np

Z_95 = 1.959963984540054   # two-sided 95% quantile of the standard normal
SOKAL_WINDOW = 5.0


def autocorrelation(x):
    """rho_k for k = 0 .. N-1 of the samples x (mean removed, biased estimator via FFT)."""
    x = np.asarray(x, dtype=float) - np.mean(x)
    n = len(x)
    f = np.fft.rfft(x, 2 * n)
    acov = np.fft.irfft(f * np.conj(f))[:n] / n
    return acov / acov[0] if acov[0] > 0 else np.zeros(n)


def integrated_autocorrelation_time(x, window=SOKAL_WINDOW):
    """tau_int in samples (>= 1 for positively correlated data), Sokal's window."""
    taus = 1.0 + 2.0 * np.cumsum(autocorrelation(x)[1:])   # tau_int(M), M = 1 .. N-1
    if len(taus) == 0:
        return 1.0
    m = np.arange(1, len(taus) + 1)
    stop = np.nonzero(m >= window * taus)[0]
    return max(float(taus[stop[0]] if len(stop) else taus[-1]), 1.0)


def time_average(samples):
    """Mean of equally spaced samples and the half-width of its 95% interval."""
    x = np.asarray(samples, dtype=float)
    if len(x) < 2 or not np.all(np.isfinite(x)):
        raise ValueError("time_average: need at least 2 finite samples, got %d" % len(x))
    tau = integrated_autocorrelation_time(x)
    n_eff = len(x) / tau
    half = Z_95 * np.sqrt(np.var(x) * tau / len(x))
    return dict(mean=float(np.mean(x)), half_width_95=float(half), tau_int=float(tau), n_eff=float(n_eff))
