/* bfbHeatTransfer.h -- gas-particle convective heat transfer (paper Table 1).
 *
 *   q_gp,i = h A_p (T_g - T_p,i),   h = Nu kappa_g / d_p,   A_p = pi d_p^2.
 * The paper's Table 1 prints h = Nu d / kappa; that is dimensionally wrong (a
 * misprint, NOTES.md item 1) and h = Nu kappa_g / d_p is implemented.
 * Re_p = eps_g rho_g d_p |u_g - v_p| / mu_g, as for drag (bfb_particle_reynolds,
 * bfbFluidization.h, included).
 * Scalar functions return NaN on invalid input (negative or non-finite
 * arguments, or zero where a division needs a positive value).
 */
#ifndef BFB_HEAT_TRANSFER_H
#define BFB_HEAT_TRANSFER_H

#include "bfbFluidization.h"
#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    /* Ranz & Marshall (1952), Chem. Eng. Prog. 48, 141 & 173 -- the paper's
     * choice:  Nu = 2 + 0.6 Re^(1/2) Pr^(1/3).  Independent of eps_g. */
    BFB_NU_RANZ_MARSHALL = 0,
    /* Gunn (1978), Int. J. Heat Mass Transfer 21, 467, for 0.35 <= eps <= 1:
     *   Nu = (7 - 10 e + 5 e^2)(1 + 0.7 Re^0.2 Pr^(1/3))
     *      + (1.33 - 2.4 e + 1.2 e^2) Re^0.7 Pr^(1/3).
     * At e = 1 and Re = 0 it gives Nu = 2 like Ranz-Marshall. */
    BFB_NU_GUNN,
    BFB_NU_N_MODELS
} bfb_nusselt_model;

/* Names "RanzMarshall", "Gunn"; same contract as bfb_drag_model_from_name. */
int bfb_nusselt_model_from_name(const char *name, bfb_nusselt_model *model,
                                char *errmsg, size_t errlen);
const char *bfb_nusselt_model_name(bfb_nusselt_model model);
const char *bfb_nusselt_model_allowed_names(void);

/* Pr = mu_g c_p,g / kappa_g, - (c_p in J kg^-1 K^-1, kappa in W m^-1 K^-1). */
double bfb_prandtl(double mu_g_Pa_s, double cp_g_J_kgK, double kappa_g_W_mK);
double bfb_nusselt_ranz_marshall(double Re_p, double Pr);
double bfb_nusselt_gunn(double eps_g, double Re_p, double Pr);
/* Dispatch; BFB_EINVAL on invalid input (eps_g must be in (0,1]). */
int bfb_nusselt(bfb_nusselt_model model, double eps_g, double Re_p, double Pr,
                double *Nu);
/* h = Nu kappa_g / d_p, W m^-2 K^-1. */
double bfb_heat_transfer_coefficient(double Nu, double kappa_g_W_mK, double d_p_m);
/* h A_p = Nu kappa_g pi d_p, W/K (A_p = pi d_p^2 of a sphere). */
double bfb_heat_transfer_hA(double Nu, double kappa_g_W_mK, double d_p_m);

#ifdef __cplusplus
}
#endif
#endif /* BFB_HEAT_TRANSFER_H */
