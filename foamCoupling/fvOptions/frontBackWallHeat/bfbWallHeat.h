/* bfbWallHeat.h -- the C core of the frontBackWallHeat fvOption, in C11: the heat a
 * one-cell-deep gas layer exchanges with its front and back walls.
 *
 * In the quasi-3-D reactor (one cell across the depth D, front and back `empty` for the
 * gas) the two largest walls are invisible to the gas equations.  Their heat exchange is
 * put back as a sink in the energy equation, per unit TOTAL cell volume (each cell of
 * volume V has two wall faces of area V/D):
 *
 *     S = h_v (T_w - T)                [W/m3],    h_v = 2 h_w / D   [W/(m3 K)]
 *     h_w = Nu kappa / D_h,  D_h = 2 D (the hydraulic diameter of a slot)
 *  => h_v = Nu kappa / D^2.
 *
 * The Nusselt number on D_h (the model):
 *   BFB_WALLHEAT_HALF_DEPTH  Nu = 4: conduction across the half-depth, h_w = kappa/(D/2),
 *       the linear profile from the mid-plane to the wall that a one-cell-deep mesh with
 *       fixedValue front and back would give.  A lower bound: every real profile is
 *       curved and exchanges more.
 *   BFB_WALLHEAT_SLOT_FLOW   Nu = 7.54 by default: fully developed laminar flow between
 *       parallel plates at one uniform wall temperature (Shah and London, "Laminar Flow
 *       Forced Convection in Ducts", 1978; Incropera and DeWitt, Table 8.1, b/a -> inf).
 *       In the reactor Re_Dh = rho u D_h/mu ~ 3 and the thermal entrance length
 *       0.05 Re Pr D_h ~ 0.1 mm is far below the bed height, so the profile is developed.
 *       Other values are accepted (12 for a stagnant slab heated uniformly, pi^2 for the
 *       slowest decay of a stagnant slab's mean temperature).
 *
 * The sink is implicit in the solved enthalpy he: T - T_w = (he - he_w)/c_p with
 * he_w = he(p, T_w, Y) of the cell's gas and c_p at the cell's temperature, so
 *     S = Sp he + Su,   Sp = -h_v/c_p,   Su = h_v he_w/c_p
 * (fvMatrix: diag += Sp V, source -= Su V).  Sp < 0 always: unconditionally stable, and
 * T relaxes to exactly T_w.  Against the secant c_p between T and T_w the error is
 * ~c_p' (T - T_w)/(2 c_p) of S, 1e-3 for tens of K.  SI units throughout. */
#ifndef BFB_WALL_HEAT_H
#define BFB_WALL_HEAT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Return codes */
#define BFB_WALLHEAT_OK 0
#define BFB_WALLHEAT_EARG (-1) /* an argument out of its range; message in wh->msg */

typedef enum {
  BFB_WALLHEAT_HALF_DEPTH = 0, /* conduction across the half-depth, Nu_Dh = 4 */
  BFB_WALLHEAT_SLOT_FLOW = 1   /* developed laminar slot flow, Nu_Dh given (7.54) */
} bfb_wallheat_model_t;

#define BFB_WALLHEAT_NU_HALF_DEPTH 4.0
#define BFB_WALLHEAT_NU_SLOT_ISOTHERMAL 7.54

typedef struct {
  bfb_wallheat_model_t model;
  double nusselt;  /* on D_h = 2 depth */
  double depth_m;  /* D, the gas layer's depth (front to back) */
  double T_wall_K; /* T_w of both walls */
  char msg[256];   /* last failure */
} bfb_wallheat_t;

/* Sets up wh.  nusselt <= 0 (or NaN) takes the model's default; HALF_DEPTH accepts only
 * its own 4 (or the default).  depth_m and T_wall_K must be positive and finite.
 * BFB_WALLHEAT_EARG otherwise, with the reason in wh->msg. */
int bfb_wallheat_init(bfb_wallheat_t *wh, bfb_wallheat_model_t model, double nusselt,
                      double depth_m, double T_wall_K);

/* h_v = Nu kappa/D^2, W/(m3 K), for a gas conductivity kappa (W/(m K)). */
double bfb_wallheat_coefficient(const bfb_wallheat_t *wh, double kappa_W_mK);

/* Per cell (n cells): the implicit sink's Sp [W/m3 per J/kg, i.e. kg/(m3 s)] and Su [W/m3]
 * from kappa, c_p (J/(kg K)) and he_w = he(p, T_w, Y) (J/kg).  kappa must be >= 0 and c_p
 * > 0, both finite; otherwise BFB_WALLHEAT_EARG and *bad (may be NULL) is the cell. */
int bfb_wallheat_linearise(bfb_wallheat_t *wh, size_t n, const double *kappa_W_mK,
                           const double *cp_J_kgK, const double *he_wall_J_kg, double *Sp,
                           double *Su, long *bad);

#ifdef __cplusplus
}
#endif
#endif /* BFB_WALL_HEAT_H */
