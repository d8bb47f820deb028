/* Unit tests of the time-average estimator (bfbTimeAverage.h): Student-t quantiles against
 * tables, the independent-samples interval of an uncorrelated signal by hand, tau_int of a
 * long AR(1) series against (1 + phi)/(1 - phi), and the refusals. */
#include "bfbTimeAverage.h"
#include "bfbCheck.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

/* a seeded standard normal (Box-Muller over a 64-bit LCG): reproducible on every machine */
static uint64_t lcg_state = 12345;
static double uniform01(void)
{
    lcg_state = lcg_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((lcg_state >> 11) + 0.5) / 9007199254740992.0;
}
static double normal(void) { return sqrt(-2 * log(uniform01())) * cos(2 * M_PI * uniform01()); }

int main(void)
{
    /* two-sided 95% quantiles (any statistics table) and the normal limit */
    BFB_CHECK_CLOSE(bfb_t_quantile(1, 0.95), 12.706204736, 1e-9);
    BFB_CHECK_CLOSE(bfb_t_quantile(2, 0.95), 4.302652730, 1e-9);
    BFB_CHECK_CLOSE(bfb_t_quantile(5, 0.95), 2.570581836, 1e-9);
    BFB_CHECK_CLOSE(bfb_t_quantile(10, 0.95), 2.228138852, 1e-9);
    BFB_CHECK_CLOSE(bfb_t_quantile(30, 0.95), 2.042272456, 1e-9);
    BFB_CHECK_CLOSE(bfb_t_quantile(1e7, 0.95), 1.959963985, 1e-6);
    BFB_CHECK_CLOSE(bfb_t_quantile(4, 0.5), 0.740697, 1e-5);
    BFB_CHECK(isnan(bfb_t_quantile(0.5, 0.95)) && isnan(bfb_t_quantile(NAN, 0.95)));
    BFB_CHECK(isnan(bfb_t_quantile(3, 1.0)) && isnan(bfb_t_quantile(3, 0.0)));

    /* an alternating signal shows no positive correlation: the independent samples'
     * interval, t(n-1) s/sqrt(n); x = 1, 3, 1, 3, ... (n = 40): mean 2, s^2 = 40/39 */
    double alt[40];
    for (int i = 0; i < 40; i++) alt[i] = i % 2 ? 3 : 1;
    bfb_ta_result r;
    BFB_CHECK(bfb_time_average(alt, 40, &r) == BFB_TA_OK);
    BFB_CHECK_CLOSE(r.mean, 2.0, 1e-15);
    BFB_CHECK_CLOSE(r.std, sqrt(40.0 / 39.0), 1e-14);
    BFB_CHECK(r.tau_int == 1.0 && r.n_eff == 40.0 && r.dof == 39.0 && r.window == 1 && r.n == 40);
    BFB_CHECK_CLOSE(r.ci95, bfb_t_quantile(39, 0.95) * sqrt(40.0 / 39.0 / 40.0), 1e-14);

    /* a constant signal: interval 0, no NaN */
    double flat[25];
    for (int i = 0; i < 25; i++) flat[i] = 0.7;
    BFB_CHECK(bfb_time_average(flat, 25, &r) == BFB_TA_OK && r.ci95 == 0 && r.std == 0 && r.n_eff == 25);

    /* AR(1), phi = 0.8: tau_int = (1 + phi)/(1 - phi) = 9; 2e5 samples: within 5% */
    const long n = 200000;
    double *ar = malloc(n * sizeof *ar);
    double prev = 0;
    for (long i = 0; i < n; i++) ar[i] = prev = 0.8 * prev + normal();
    BFB_CHECK(bfb_time_average(ar, n, &r) == BFB_TA_OK);
    BFB_CHECK_CLOSE(r.tau_int, 9.0, 0.05);
    BFB_CHECK(r.window > 9 && r.window < 100);
    /* the true mean 0 within the interval (a 95% event for this seed) */
    BFB_CHECK(fabs(r.mean) < r.ci95);
    /* the stationary variance 1/(1 - phi^2) */
    BFB_CHECK_CLOSE(r.std * r.std, 1 / (1 - 0.64), 0.03);
    free(ar);

    /* refusals */
    double bad[3] = {1, NAN, 2};
    BFB_CHECK(bfb_time_average(bad, 3, &r) == BFB_TA_NOT_FINITE);
    BFB_CHECK(bfb_time_average(alt, 1, &r) == BFB_TA_TOO_FEW);
    BFB_CHECK(bfb_time_average(NULL, 3, &r) == BFB_TA_BAD_ARGUMENT);
    BFB_CHECK(bfb_ta_strerror(BFB_TA_NOT_FINITE)[0] != 0);
    return bfb_check_summary("physics_timeAverage");
}
