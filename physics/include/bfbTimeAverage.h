/* The time average of an autocorrelated signal and the 95% confidence interval of its mean:
 * one estimator for bfbBubbles' averages, the study's statistics (through ctypes,
 * tutorials/bfbTimeAverage.py) and every other caller.
 *
 * Method (the coverage it gives on AR(1) series is measured by the tutorials' unit tests):
 * - the autocovariance c_k of the mean-removed samples, biased (1/n);
 * - the integrated autocorrelation time tau_int = 1 + 2 sum_{k<=W} rho_k (samples), cut at
 *   U. Wolff's automatic window W ("Monte Carlo errors with less errors", Comput. Phys.
 *   Commun. 156 (2004) 143, S = 1.5), multiplied by 1 + (2W + 1)/n (Wolff's correction of
 *   the bias the removed sample mean puts into every rho_k);
 * - no positive correlation seen (tau_int <= 1, or a constant signal): the independent
 *   samples' s^2/n on n - 1 degrees of freedom;
 * - half-width t(dof) sqrt(c_0 tau_int / n), the two-sided Student-t quantile on
 *   dof = n/(2W + 1), the variance estimate's degrees of freedom (N. Madras and
 *   A. D. Sokal, J. Stat. Phys. 50 (1988) 109).
 * No interval is meaningful below BFB_TA_MIN_EFFECTIVE_SAMPLES effective samples: the
 * caller reports n_eff and withholds ci95 there (the estimate of tau_int is itself too
 * uncertain; the coverage measurements behind the figure are in tutorials/bfbTimeAverage.py).
 *
 * Return codes: 0, or one of bfb_ta_status (bfb_ta_strerror names it). */
#ifndef BFB_TIME_AVERAGE_H
#define BFB_TIME_AVERAGE_H

#ifdef __cplusplus
extern "C" {
#endif

#define BFB_TA_CONFIDENCE 0.95
#define BFB_TA_WOLFF_S 1.5
#define BFB_TA_MIN_EFFECTIVE_SAMPLES 20

typedef enum {
    BFB_TA_OK = 0,
    BFB_TA_TOO_FEW = 1,     /* fewer than 2 samples */
    BFB_TA_NOT_FINITE = 2,  /* a NaN or infinite sample */
    BFB_TA_BAD_ARGUMENT = 3 /* NULL pointer, dof < 1 or confidence outside (0, 1) */
} bfb_ta_status;

typedef struct {
    double mean;     /* of the samples */
    double std;      /* sample standard deviation (n - 1) */
    double ci95;     /* half-width of the 95% interval of the mean */
    double n_eff;    /* n / tau_int */
    double tau_int;  /* integrated autocorrelation time, samples */
    double dof;      /* degrees of freedom of the t quantile */
    long window;     /* Wolff's window W, samples */
    long n;          /* samples */
} bfb_ta_result;

/* The statistics of n equally spaced samples x (all finite, n >= 2). */
int bfb_time_average(const double *x, long n, bfb_ta_result *out);

/* t with P(|T| <= t) = confidence for Student's T on dof >= 1 degrees of freedom (real);
 * NaN for dof < 1, a non-finite dof, or confidence outside (0, 1). */
double bfb_t_quantile(double dof, double confidence);

const char *bfb_ta_strerror(int status);

/* BFB_TA_MIN_EFFECTIVE_SAMPLES, for callers that cannot read the macro (ctypes) */
int bfb_ta_min_effective_samples(void);

#ifdef __cplusplus
}
#endif
#endif
