/* bfbWallHeat.c -- see bfbWallHeat.h. */
#include "bfbWallHeat.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int bfb_wallheat_init(bfb_wallheat_t *wh, bfb_wallheat_model_t model, double nusselt,
                      double depth_m, double T_wall_K) {
  if (!wh) return BFB_WALLHEAT_EARG;
  memset(wh, 0, sizeof *wh);
  const int given = nusselt > 0.0; /* false for NaN too */
  if (model == BFB_WALLHEAT_HALF_DEPTH) {
    if (given && nusselt != BFB_WALLHEAT_NU_HALF_DEPTH) {
      snprintf(wh->msg, sizeof wh->msg,
               "halfDepthConduction has Nu_Dh = 4 (h_w = kappa/(depth/2)); Nusselt %g is for "
               "slotFlow", nusselt);
      return BFB_WALLHEAT_EARG;
    }
    nusselt = BFB_WALLHEAT_NU_HALF_DEPTH;
  } else if (model == BFB_WALLHEAT_SLOT_FLOW) {
    if (!given) nusselt = BFB_WALLHEAT_NU_SLOT_ISOTHERMAL;
  } else {
    snprintf(wh->msg, sizeof wh->msg, "unknown wall heat model %d", (int)model);
    return BFB_WALLHEAT_EARG;
  }
  if (!isfinite(nusselt)) {
    snprintf(wh->msg, sizeof wh->msg, "Nusselt number %g must be positive and finite", nusselt);
    return BFB_WALLHEAT_EARG;
  }
  if (!(depth_m > 0.0) || !isfinite(depth_m)) {
    snprintf(wh->msg, sizeof wh->msg, "depth %g m must be positive and finite", depth_m);
    return BFB_WALLHEAT_EARG;
  }
  if (!(T_wall_K > 0.0) || !isfinite(T_wall_K)) {
    snprintf(wh->msg, sizeof wh->msg, "wall temperature %g K must be positive and finite",
             T_wall_K);
    return BFB_WALLHEAT_EARG;
  }
  wh->model = model;
  wh->nusselt = nusselt;
  wh->depth_m = depth_m;
  wh->T_wall_K = T_wall_K;
  return BFB_WALLHEAT_OK;
}

double bfb_wallheat_coefficient(const bfb_wallheat_t *wh, double kappa_W_mK) {
  return wh->nusselt * kappa_W_mK / (wh->depth_m * wh->depth_m);
}

int bfb_wallheat_linearise(bfb_wallheat_t *wh, size_t n, const double *kappa_W_mK,
                           const double *cp_J_kgK, const double *he_wall_J_kg, double *Sp,
                           double *Su, long *bad) {
  if (bad) *bad = -1;
  if (!wh || (n && (!kappa_W_mK || !cp_J_kgK || !he_wall_J_kg || !Sp || !Su)))
    return BFB_WALLHEAT_EARG;
  for (size_t c = 0; c < n; ++c) {
    const double k = kappa_W_mK[c], cp = cp_J_kgK[c], hw = he_wall_J_kg[c];
    if (!(k >= 0.0) || !isfinite(k) || !(cp > 0.0) || !isfinite(cp) || !isfinite(hw)) {
      snprintf(wh->msg, sizeof wh->msg,
               "gas conductivity %g W/(m K) must be >= 0, c_p %g J/(kg K) > 0 and the enthalpy "
               "at the wall temperature %g J/kg finite", k, cp, hw);
      if (bad) *bad = (long)c;
      return BFB_WALLHEAT_EARG;
    }
    const double a = bfb_wallheat_coefficient(wh, k) / cp;
    Sp[c] = -a;
    Su[c] = a * hw;
  }
  return BFB_WALLHEAT_OK;
}
