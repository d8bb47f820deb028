/* bfbDrag.h -- gas-particle drag kernels and fluidization helpers.
 *
 * Conventions (paper: Kong et al., Eq. (9)):
 *   eps_g   gas volume fraction in (0, 1]
 *   slip    |u_g - v_p|, magnitude of the interstitial slip velocity, m/s
 *   Re_p    = eps_g rho_g d_p |u_g - v_p| / mu_g   (superficial-slip Reynolds number,
 *             the one all correlations below are written in)
 *   beta    momentum exchange coefficient of the two-fluid form, kg m^-3 s^-1:
 *             force per unit bed volume on the solids = beta (u_g - v_p)
 *   K       per-particle coefficient K = beta V_p / (1 - eps_g), kg/s:
 *             drag force on one particle f = K (u_g - v_p)      (Eq. (9))
 * K is computed directly (not as beta/(1-eps_g)), so it stays finite at
 * eps_g = 1, where it tends to 3 pi mu d (Stokes) for Re_p -> 0.
 * The pressure-gradient force -grad(p) V_p of Eq. (9) is not part of K
 * ("model A": the gas sees -eps_g grad(p), the particle -V_p grad(p)).
 * Every correlation is evaluated through C_d Re_p (never C_d alone), so
 * slip = 0 gives the finite viscous limit rather than 0/0.
 */
#ifndef BFB_DRAG_H
#define BFB_DRAG_H

#include "bfbFluidization.h"
#include "bfbKernels.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    /* The paper's model (Gidaspow 1994, "Multiphase Flow and Fluidization"):
     * Ergun (1952) for eps_g <= 0.8, Wen & Yu (1966) with eps^-2.65 above,
     * with the sharp switch at eps_g = 0.8 exactly as printed (NOTES.md).  beta
     * jumps at 0.8 (by a few tens of per cent for typical BFB conditions). */
    BFB_DRAG_GIDASPOW = 0,
    /* Same two branches, blended smoothly across eps_g = 0.8 with the
     * arctan switch of Huilin & Gidaspow (2003), Ind. Eng. Chem. Res. 42, 2390:
     *   phi = 1/2 + atan(262.5 (eps_s - 0.2)) / pi,  eps_s = 1 - eps_g,
     *   beta = phi beta_Ergun + (1 - phi) beta_WenYu.
     * Continuous in eps_g; differs from the sharp switch only near 0.8 (and by
     * the arctan tail elsewhere: 0.4 % at eps_g = 0.5, and at eps_g = 1 it
     * gives 0.994 of Stokes drag since 1 - phi = 0.994 there). */
    BFB_DRAG_GIDASPOW_BLENDED,
    /* Wen & Yu (1966), Chem. Eng. Prog. Symp. Ser. 62, 100, at all eps_g:
     *   beta = 3/4 C_d eps (1-eps) rho |u-v| eps^-2.65 / d,
     *   C_d = 24/Re (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 above
     *   (Schiller-Naumann single-sphere drag). */
    BFB_DRAG_WENYU,
    /* Di Felice (1994), Int. J. Multiphase Flow 20, 153:
     *   f = 1/8 C_d0 rho pi d^2 eps^2 |u-v| (u-v) eps^-chi,
     *   C_d0 = (0.63 + 4.8 / sqrt(Re))^2 (Dallavalle),
     *   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2),
     * i.e. beta = 3/4 C_d0 rho |u-v| (1-eps) eps^(2-chi) / d.  With chi = 3.65
     * and Schiller-Naumann C_d this is exactly Wen-Yu.  Note that the
     * Dallavalle C_d0 gives 0.96 of Stokes drag as Re -> 0. */
    BFB_DRAG_DIFELICE,
    /* Beetstra, van der Hoef & Kuipers (2007), AIChE J. 53, 489, monodisperse
     * form (no polydispersity correction), phi = 1 - eps:
     *   F = 10 phi/(1-phi)^2 + (1-phi)^2 (1 + 1.5 sqrt(phi))
     *     + 0.413 Re / (24 (1-phi)^2) * [1/(1-phi) + 3 phi (1-phi) + 8.4 Re^-0.343]
     *                                 / [1 + 10^(3 phi) Re^-(1+4 phi)/2],
     * F normalised by the Stokes drag at the superficial slip, so
     *   f = 3 pi mu d eps F (u-v),  beta = 18 mu eps (1-eps) F / d^2. */
    BFB_DRAG_BEETSTRA,
    BFB_DRAG_N_MODELS
} bfb_drag_model;

/* Output of one drag evaluation. */
typedef struct {
    double beta; /* kg m^-3 s^-1 */
    double K;    /* kg s^-1, force on the particle per unit slip */
    double Re_p; /* - */
} bfb_drag_result;

/* Run-time selection.  Names are case-sensitive, as OpenFOAM dictionary
 * keywords: "Gidaspow", "GidaspowBlended", "WenYu", "DiFelice", "Beetstra".
 * On an unknown name returns BFB_EUNKNOWN and, if errmsg != NULL, writes
 * "unknown drag model 'X'; allowed: Gidaspow GidaspowBlended ..." into errmsg
 * (truncated to errlen, always NUL-terminated). */
int bfb_drag_model_from_name(const char *name, bfb_drag_model *model,
                             char *errmsg, size_t errlen);
/* Name of a model (NULL for an invalid value). */
const char *bfb_drag_model_name(bfb_drag_model model);
/* Space-separated list of the allowed names. */
const char *bfb_drag_model_allowed_names(void);

/* Evaluate beta, K and Re_p for one particle.
 * eps_g in (0,1], rho_g_kg_m3 > 0, mu_g_Pa_s > 0, d_p_m > 0, slip_m_s >= 0,
 * all finite; otherwise BFB_EINVAL and *out untouched. */
int bfb_drag(bfb_drag_model model, double eps_g, double rho_g_kg_m3,
             double mu_g_Pa_s, double d_p_m, double slip_m_s,
             bfb_drag_result *out);

/* Per-particle K for n particles with common gas properties per particle
 * (arrays of length n; any input array may be shared).  Stops at the first
 * invalid particle, returns BFB_EINVAL and its index in *bad (if non-NULL). */
int bfb_drag_K_array(bfb_drag_model model, size_t n, const double *eps_g,
                     const double *rho_g, const double *mu_g, const double *d_p,
                     const double *slip, double *K_kg_s, size_t *bad);

/* Schiller-Naumann single-sphere drag in the form C_d * Re (Re >= 0):
 * 24 (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 Re above. */
double bfb_cd_re_schiller_naumann(double Re);
/* Stokes drag coefficient of an isolated sphere, 3 pi mu d, kg/s. */
double bfb_stokes_K(double mu_g_Pa_s, double d_p_m);

/* ---- Fluidization helpers (verification cases of issue 4) --------------
 * Scalar functions; they return NaN on invalid (non-positive or non-finite)
 * input. */

/* Ergun (1952), Chem. Eng. Prog. 48, 89: pressure drop per bed length of a
 * fixed bed of spheres at superficial velocity U (m/s), Pa/m:
 *   dP/L = 150 (1-eps)^2 mu U / (eps^3 d^2) + 1.75 (1-eps) rho U^2 / (eps^3 d).
 * Consistent with the Ergun branch of Gidaspow: dP/L = beta U / eps^2 with
 * slip U/eps. */
double bfb_ergun_dpdl(double U_m_s, double eps, double d_p_m, double mu_g_Pa_s,
                      double rho_g_kg_m3);
/* Re_p, the Archimedes number and the Wen-Yu U_mf: bfbFluidization.h (included). */
/* Minimum fluidization velocity from Ergun at a given eps_mf: the U where
 * the Ergun dP/L equals the buoyant bed weight (1-eps_mf)(rho_p-rho_g) g,
 * the positive root of the quadratic, written in the cancellation-free form
 * U = 2c / (b + sqrt(b^2 + 4ac)). */
double bfb_umf_ergun(double d_p_m, double rho_g_kg_m3, double rho_p_kg_m3,
                     double mu_g_Pa_s, double g_m_s2, double eps_mf);

#ifdef __cplusplus
}
#endif
#endif /* BFB_DRAG_H */
