/* bfbHeatTransfer.c -- Nusselt correlations and h, hA (see bfbHeatTransfer.h). */
#include "bfbHeatTransfer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double BFB_PI = 3.14159265358979323846;

static const char *const nu_names[BFB_NU_N_MODELS] = {"RanzMarshall", "Gunn"};
static const char nu_allowed[] = "RanzMarshall Gunn";

int bfb_nusselt_model_from_name(const char *name, bfb_nusselt_model *model, char *errmsg,
                                size_t errlen)
{
    if (errmsg && errlen > 0) errmsg[0] = '\0';
    if (name) {
        for (int m = 0; m < BFB_NU_N_MODELS; ++m) {
            if (strcmp(name, nu_names[m]) == 0) {
                if (model) *model = (bfb_nusselt_model)m;
                return BFB_OK;
            }
        }
    }
    if (errmsg && errlen > 0)
        snprintf(errmsg, errlen, "unknown Nusselt model '%s'; allowed: %s",
                 name ? name : "(null)", nu_allowed);
    return BFB_EUNKNOWN;
}

const char *bfb_nusselt_model_name(bfb_nusselt_model model)
{
    if ((int)model < 0 || model >= BFB_NU_N_MODELS) return NULL;
    return nu_names[model];
}

const char *bfb_nusselt_model_allowed_names(void) { return nu_allowed; }

static int nonneg(double x) { return isfinite(x) && x >= 0.0; }
static int pos(double x) { return isfinite(x) && x > 0.0; }

double bfb_prandtl(double mu, double cp, double kappa)
{
    if (!nonneg(mu) || !nonneg(cp) || !pos(kappa)) return NAN;
    return mu * cp / kappa;
}

double bfb_nusselt_ranz_marshall(double Re, double Pr)
{
    if (!nonneg(Re) || !nonneg(Pr)) return NAN;
    return 2.0 + 0.6 * sqrt(Re) * cbrt(Pr);
}

double bfb_nusselt_gunn(double e, double Re, double Pr)
{
    if (!(pos(e) && e <= 1.0) || !nonneg(Re) || !nonneg(Pr)) return NAN;
    double pr3 = cbrt(Pr);
    return (7.0 - 10.0 * e + 5.0 * e * e) * (1.0 + 0.7 * pow(Re, 0.2) * pr3) +
           (1.33 - 2.4 * e + 1.2 * e * e) * pow(Re, 0.7) * pr3;
}

int bfb_nusselt(bfb_nusselt_model model, double e, double Re, double Pr, double *Nu)
{
    if (!Nu || !(pos(e) && e <= 1.0)) return BFB_EINVAL;
    double v;
    switch (model) {
    case BFB_NU_RANZ_MARSHALL: v = bfb_nusselt_ranz_marshall(Re, Pr); break;
    case BFB_NU_GUNN: v = bfb_nusselt_gunn(e, Re, Pr); break;
    default: return BFB_EINVAL;
    }
    if (isnan(v)) return BFB_EINVAL;
    *Nu = v;
    return BFB_OK;
}

double bfb_heat_transfer_coefficient(double Nu, double kappa, double d)
{
    /* NOTES.md item 1: h = Nu kappa_g / d_p (Table 1's Nu d / kappa is a misprint). */
    if (!nonneg(Nu) || !nonneg(kappa) || !pos(d)) return NAN;
    return Nu * kappa / d;
}

double bfb_heat_transfer_hA(double Nu, double kappa, double d)
{
    /* h pi d^2 = Nu kappa pi d; finite for d -> 0 (no division). */
    if (!nonneg(Nu) || !nonneg(kappa) || !pos(d)) return NAN;
    return Nu * kappa * BFB_PI * d;
}
