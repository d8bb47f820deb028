"""Seeded autoregressive test series of known statistics for the time-average tests:
rows of independent series, generated step by step across all rows at once (numpy)."""
import numpy as np


def ar1(rng, phi, n, count=1):
    """count series of x_k = phi x_{k-1} + e_k started in their stationary distribution:
    mean 0, variance 1, tau_int = (1 + phi)/(1 - phi) samples.  Shape (count, n)."""
    x = np.empty((count, n))
    e = rng.standard_normal((count, n)) * np.sqrt(1 - phi * phi)
    x[:, 0] = rng.standard_normal(count)
    for k in range(1, n):
        x[:, k] = phi * x[:, k - 1] + e[:, k]
    return x


def ar1_with_tau(rng, tau_int, n, count=1):
    """ar1 with phi = (tau_int - 1)/(tau_int + 1)."""
    return ar1(rng, (tau_int - 1) / (tau_int + 1), n, count)


def ar2_oscillating(rng, period, decay, n, count=1):
    """count series of x_k = a1 x_{k-1} + a2 x_{k-2} + e_k whose autocorrelation oscillates
    with the period (samples) under the envelope decay^k, like a bubbling bed's signals: a1 =
    2 decay cos(2 pi/period), a2 = -decay^2; mean 0.  After a burn-in of 20 envelope decay
    times (from 0).  Returns (series, tau_int), tau_int = S(0)/gamma_0 of the process."""
    a1, a2 = 2 * decay * np.cos(2 * np.pi / period), -decay * decay
    burn = int(20 / (1 - decay))
    x = np.zeros((count, n + burn))
    e = rng.standard_normal((count, n + burn))
    for k in range(2, n + burn):
        x[:, k] = a1 * x[:, k - 1] + a2 * x[:, k - 2] + e[:, k]
    tau = (1 + a2) * ((1 - a2) ** 2 - a1 ** 2) / ((1 - a2) * (1 - a1 - a2) ** 2)
    return x[:, burn:], tau
