/* bfbDrag.c -- drag correlations (see bfbDrag.h for the formulas and sources).
 *
 * Internally each model computes b = beta / (1 - eps_g), "beta per unit solids
 * fraction"; then beta = (1 - eps_g) b and K = V_p b.  This keeps K exact at
 * eps_g = 1 (where beta = 0 and beta/(1-eps_g) would be 0/0).
 */
#include "bfbDrag.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double BFB_PI = 3.14159265358979323846;

/* Gidaspow's switch voidage (Gidaspow 1994; NOTES.md). */
static const double EPS_SWITCH = 0.8;

static const char *const drag_names[BFB_DRAG_N_MODELS] = {
    "Gidaspow", "GidaspowBlended", "WenYu", "DiFelice", "Beetstra"};

static const char allowed_names[] = "Gidaspow GidaspowBlended WenYu DiFelice Beetstra";

int bfb_drag_model_from_name(const char *name, bfb_drag_model *model, char *errmsg,
                             size_t errlen)
{
    if (errmsg && errlen > 0) errmsg[0] = '\0';
    if (name) {
        for (int m = 0; m < BFB_DRAG_N_MODELS; ++m) {
            if (strcmp(name, drag_names[m]) == 0) {
                if (model) *model = (bfb_drag_model)m;
                return BFB_OK;
            }
        }
    }
    if (errmsg && errlen > 0)
        snprintf(errmsg, errlen, "unknown drag model '%s'; allowed: %s",
                 name ? name : "(null)", allowed_names);
    return BFB_EUNKNOWN;
}

const char *bfb_drag_model_name(bfb_drag_model model)
{
    if ((int)model < 0 || model >= BFB_DRAG_N_MODELS) return NULL;
    return drag_names[model];
}

const char *bfb_drag_model_allowed_names(void) { return allowed_names; }

double bfb_cd_re_schiller_naumann(double Re)
{
    /* Schiller & Naumann (1933) as used by Wen & Yu (1966) and Gidaspow
     * (1994): C_d = 24/Re (1 + 0.15 Re^0.687), Newton regime 0.44 above
     * Re = 1000 (the two differ by 0.4 % there, so C_d Re is continuous to
     * that level). */
    if (Re <= 1000.0) return 24.0 * (1.0 + 0.15 * pow(Re, 0.687));
    return 0.44 * Re;
}

double bfb_stokes_K(double mu, double d) { return 3.0 * BFB_PI * mu * d; }

/* ---- beta/(1-eps) of each branch, kg m^-3 s^-1 ---- */

/* Ergun (1952) branch of Gidaspow: beta = 150 (1-e)^2 mu/(e d^2) + 1.75 (1-e) rho s/d. */
static double b_ergun(double e, double rho, double mu, double d, double s)
{
    return 150.0 * (1.0 - e) * mu / (e * d * d) + 1.75 * rho * s / d;
}

/* Wen-Yu: beta = 3/4 C_d e (1-e) rho s e^-2.65 / d.  With C_d rho s =
 * (C_d Re) mu / (e d): beta/(1-e) = 3/4 (C_d Re) mu e^-2.65 / d^2. */
static double b_wenyu(double e, double mu, double d, double Re)
{
    return 0.75 * bfb_cd_re_schiller_naumann(Re) * mu * pow(e, -2.65) / (d * d);
}

/* Di Felice: beta/(1-e) = 3/4 (C_d0 Re) mu e^(1-chi) / d^2 with
 * C_d0 Re = (0.63 sqrt(Re) + 4.8)^2. */
static double b_difelice(double e, double mu, double d, double Re)
{
    double sr = sqrt(Re);
    double cdre = (0.63 * sr + 4.8) * (0.63 * sr + 4.8);
    /* chi -> 3.7 as Re -> 0 (the exponential underflows to 0); guard log10(0). */
    double chi = 3.7;
    if (Re > 0.0) {
        double t = 1.5 - log10(Re);
        chi = 3.7 - 0.65 * exp(-0.5 * t * t);
    }
    return 0.75 * cdre * mu * pow(e, 1.0 - chi) / (d * d);
}

/* Beetstra et al. (2007) dimensionless drag F(phi, Re).  The Re-dependent
 * term is rewritten, multiplying numerator and denominator by
 * Re^((1+4 phi)/2), as
 *   0.413/(24 (1-phi)^2) [A Re + 8.4 Re^0.657] Re^p / (Re^p + 10^(3 phi)),
 * p = (1 + 4 phi)/2, which is finite (zero) at Re = 0. */
static double beetstra_F(double e, double Re)
{
    double phi = 1.0 - e;
    double F0 = 10.0 * phi / (e * e) + e * e * (1.0 + 1.5 * sqrt(phi));
    double F1 = 0.0;
    if (Re > 0.0) {
        double A = 1.0 / e + 3.0 * phi * e;
        double p = 0.5 * (1.0 + 4.0 * phi);
        double Rp = pow(Re, p);
        F1 = 0.413 / (24.0 * e * e) * (A * Re + 8.4 * pow(Re, 0.657)) * Rp /
             (Rp + pow(10.0, 3.0 * phi));
    }
    return F0 + F1;
}

/* Beetstra: beta = 18 mu e (1-e) F / d^2. */
static double b_beetstra(double e, double mu, double d, double Re)
{
    return 18.0 * mu * e * beetstra_F(e, Re) / (d * d);
}

static int finite_pos(double x) { return isfinite(x) && x > 0.0; }

int bfb_drag(bfb_drag_model model, double e, double rho, double mu, double d, double s,
             bfb_drag_result *out)
{
    if (!out || !(isfinite(e) && e > 0.0 && e <= 1.0) || !finite_pos(rho) ||
        !finite_pos(mu) || !finite_pos(d) || !(isfinite(s) && s >= 0.0))
        return BFB_EINVAL;
    const double Re = bfb_particle_reynolds(e, rho, d, s, mu);
    double b;
    switch (model) {
    case BFB_DRAG_GIDASPOW:
        b = (e <= EPS_SWITCH) ? b_ergun(e, rho, mu, d, s) : b_wenyu(e, mu, d, Re);
        break;
    case BFB_DRAG_GIDASPOW_BLENDED: {
        double phi = 0.5 + atan(262.5 * ((1.0 - e) - (1.0 - EPS_SWITCH))) / BFB_PI;
        b = phi * b_ergun(e, rho, mu, d, s) + (1.0 - phi) * b_wenyu(e, mu, d, Re);
        break;
    }
    case BFB_DRAG_WENYU: b = b_wenyu(e, mu, d, Re); break;
    case BFB_DRAG_DIFELICE: b = b_difelice(e, mu, d, Re); break;
    case BFB_DRAG_BEETSTRA: b = b_beetstra(e, mu, d, Re); break;
    default: return BFB_EINVAL;
    }
    out->beta = (1.0 - e) * b;
    out->K = (BFB_PI / 6.0) * d * d * d * b;
    out->Re_p = Re;
    return BFB_OK;
}

int bfb_drag_K_array(bfb_drag_model model, size_t n, const double *eps_g, const double *rho_g,
                     const double *mu_g, const double *d_p, const double *slip, double *K,
                     size_t *bad)
{
    if (n > 0 && (!eps_g || !rho_g || !mu_g || !d_p || !slip || !K)) return BFB_EINVAL;
    for (size_t i = 0; i < n; ++i) {
        bfb_drag_result r;
        int st = bfb_drag(model, eps_g[i], rho_g[i], mu_g[i], d_p[i], slip[i], &r);
        if (st != BFB_OK) {
            if (bad) *bad = i;
            return st;
        }
        K[i] = r.K;
    }
    return BFB_OK;
}

/* ---- fluidization helpers ---- */

double bfb_ergun_dpdl(double U, double e, double d, double mu, double rho)
{
    if (!(isfinite(U) && U >= 0.0) || !(isfinite(e) && e > 0.0 && e <= 1.0) ||
        !finite_pos(d) || !finite_pos(mu) || !finite_pos(rho))
        return NAN;
    double e3 = e * e * e;
    return 150.0 * (1.0 - e) * (1.0 - e) * mu * U / (e3 * d * d) +
           1.75 * (1.0 - e) * rho * U * U / (e3 * d);
}

double bfb_umf_ergun(double d, double rho_g, double rho_p, double mu, double g, double eps_mf)
{
    if (isnan(bfb_archimedes(d, rho_g, rho_p, mu, g)) ||
        !(isfinite(eps_mf) && eps_mf > 0.0 && eps_mf < 1.0))
        return NAN;
    double e3 = eps_mf * eps_mf * eps_mf;
    double a = 1.75 * (1.0 - eps_mf) * rho_g / (e3 * d);
    double b = 150.0 * (1.0 - eps_mf) * (1.0 - eps_mf) * mu / (e3 * d * d);
    double c = (1.0 - eps_mf) * (rho_p - rho_g) * g;
    return 2.0 * c / (b + sqrt(b * b + 4.0 * a * c));
}
