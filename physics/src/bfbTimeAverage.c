/* The time average of an autocorrelated signal with its 95% interval (bfbTimeAverage.h). */
#include "bfbTimeAverage.h"

#include <math.h>
#include <stddef.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define GAUSS_POINTS 48

/* Gauss-Legendre nodes and weights on [-1, 1]: Newton on P_n from the asymptotic guess
 * cos(pi (i + 3/4)/(n + 1/2)), with P_n and P_n' from the three-term recurrence. */
static void gauss_legendre(double *node, double *weight)
{
    const int n = GAUSS_POINTS;
    for (int i = 0; i < (n + 1) / 2; i++) {
        double x = cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 1;
        for (int it = 0; it < 100; it++) {
            double p0 = 1, p1 = x;
            for (int k = 2; k <= n; k++) {
                double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            double step = p1 / dp;
            x -= step;
            if (fabs(step) <= 1e-16) break;
        }
        node[i] = -x;
        node[n - 1 - i] = x;
        weight[i] = weight[n - 1 - i] = 2 / ((1 - x * x) * dp * dp);
    }
}

/* cos(u)^e, with cos u = 1 - 2 sin^2(u/2) for precision at small u */
static double cos_power(double u, double e)
{
    double s = sin(u / 2);
    return exp(e * log1p(-2 * s * s));
}

/* With T = sqrt(dof) tan(theta), P(|T| <= t) = K int_0^theta cos(u)^(dof-1) du,
 * K = 2 Gamma((dof+1)/2) / (sqrt(pi) Gamma(dof/2)): a smooth integrand (Gauss-Legendre to
 * round-off) of a function concave in theta, so Newton's iterates from theta = 0 rise
 * monotonically onto the root. */
double bfb_t_quantile(double dof, double confidence)
{
    if (!(dof >= 1) || !isfinite(dof) || !(confidence > 0 && confidence < 1)) return NAN;
    double node[GAUSS_POINTS], weight[GAUSS_POINTS];
    gauss_legendre(node, weight);
    const double k = 2 * exp(lgamma((dof + 1) / 2) - lgamma(dof / 2)) / sqrt(M_PI);
    double theta = 0;
    for (int it = 0; it < 100; it++) {
        double sum = 0;
        for (int j = 0; j < GAUSS_POINTS; j++) sum += weight[j] * cos_power(theta * (node[j] + 1) / 2, dof - 1);
        double prob = k * theta / 2 * sum;
        double step = (confidence - prob) / (k * cos_power(theta, dof - 1));
        theta += step;
        if (fabs(step) <= 1e-14 * theta) break;
    }
    return sqrt(dof) * tan(theta);
}

/* c_k of the mean-removed samples, biased (1/n) */
static double autocovariance(const double *x, long n, double mean, long lag)
{
    double s = 0;
    for (long i = 0; i + lag < n; i++) s += (x[i] - mean) * (x[i + lag] - mean);
    return s / n;
}

int bfb_time_average(const double *x, long n, bfb_ta_result *out)
{
    if (!x || !out) return BFB_TA_BAD_ARGUMENT;
    if (n < 2) return BFB_TA_TOO_FEW;
    /* Neumaier's compensated sum: the mean of a constant signal is the constant, so its
     * deviations are exactly 0 (a rounded mean would make them a perfectly correlated
     * signal of round-off) */
    double sum = 0, carry = 0;
    for (long i = 0; i < n; i++) {
        if (!isfinite(x[i])) return BFB_TA_NOT_FINITE;
        double t = sum + x[i];
        carry += fabs(sum) >= fabs(x[i]) ? (sum - t) + x[i] : (x[i] - t) + sum;
        sum = t;
    }
    const double mean = (sum + carry) / n;
    double squares = 0;
    for (long i = 0; i < n; i++) squares += (x[i] - mean) * (x[i] - mean);
    const double std = sqrt(squares / (n - 1));
    const double c0 = autocovariance(x, n, mean, 0);
    const int flat = !(c0 > 0);
    /* Wolff's window: the first W where exp(-W/tau_W) - tau_W/sqrt(W n) < 0, tau_W the
     * exponential decay time that tau_int(W) implies, S/ln((2 tau + 1)/(2 tau - 1)) in his
     * half-tau convention; a partial sum at or below 1/2 stops it at once.  The lags are
     * summed only up to the window: W is a few tau_int for a stationary signal. */
    double half_tau = 0.5;
    long w = n - 1;
    for (long lag = 1; lag < n; lag++) {
        half_tau += flat ? 0 : autocovariance(x, n, mean, lag) / c0;
        int stop = !(half_tau > 0.5);
        if (!stop) {
            double decay = BFB_TA_WOLFF_S / log((2 * half_tau + 1) / (2 * half_tau - 1));
            stop = exp(-lag / decay) - decay / sqrt((double)lag * n) < 0;
        }
        if (stop) {
            w = lag;
            break;
        }
    }
    const double tau_raw = 2 * half_tau;
    const int uncorrelated = flat || tau_raw <= 1;
    const double tau = uncorrelated ? 1.0 : tau_raw * (1 + (2.0 * w + 1) / n);
    const double var_mean = (uncorrelated ? std * std : c0 * tau) / n;
    const double dof = uncorrelated ? n - 1.0 : fmax(n / (2.0 * w + 1), 1.0);
    out->mean = mean;
    out->std = std;
    out->ci95 = bfb_t_quantile(dof, BFB_TA_CONFIDENCE) * sqrt(var_mean);
    out->n_eff = n / tau;
    out->tau_int = tau;
    out->dof = dof;
    out->window = w;
    out->n = n;
    return BFB_TA_OK;
}

const char *bfb_ta_strerror(int status)
{
    switch (status) {
    case BFB_TA_OK: return "no error";
    case BFB_TA_TOO_FEW: return "a time average needs at least 2 samples";
    case BFB_TA_NOT_FINITE: return "a sample is not finite (NaN or inf)";
    case BFB_TA_BAD_ARGUMENT: return "a NULL pointer, dof < 1 or a confidence outside (0, 1)";
    default: return "unknown status";
    }
}

int bfb_ta_min_effective_samples(void) { return BFB_TA_MIN_EFFECTIVE_SAMPLES; }
