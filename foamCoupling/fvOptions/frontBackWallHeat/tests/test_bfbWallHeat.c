/* Unit test of the C core of the frontBackWallHeat fvOption (bfbWallHeat.c):
 *  - h_v = Nu kappa/D^2; halfDepthConduction = two walls of kappa/(D/2) per depth;
 *  - the implicit sink is h_v (T_w - T) exactly for a gas of constant c_p, zero at T_w;
 *  - its implicit Euler step takes T - T_w down by 1/(1 + h_v dt/(rho c_p)), for any dt;
 *  - bad settings and cell data are refused with a message and the cell. */
#include "bfbCheck.h"
#include "bfbWallHeat.h"

#include <string.h>

int main(void) {
  bfb_wallheat_t wh;
  const double D = 5e-4, Tw = 673.0, kappa = 0.2;

  /* the coefficients */
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 0.0, D, Tw) == BFB_WALLHEAT_OK);
  BFB_CHECK(wh.nusselt == 7.54);
  BFB_CHECK_CLOSE(bfb_wallheat_coefficient(&wh, kappa), 7.54 * kappa / (D * D), 1e-15);
  /* per wall h_w = Nu kappa/(2 D), two walls per depth D */
  BFB_CHECK_CLOSE(bfb_wallheat_coefficient(&wh, kappa), 2.0 * (7.54 * kappa / (2.0 * D)) / D, 1e-15);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 12.0, D, Tw) == BFB_WALLHEAT_OK);
  BFB_CHECK(wh.nusselt == 12.0);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_HALF_DEPTH, 0.0, D, Tw) == BFB_WALLHEAT_OK);
  BFB_CHECK(wh.nusselt == 4.0);
  BFB_CHECK_CLOSE(bfb_wallheat_coefficient(&wh, kappa), 2.0 * (kappa / (D / 2.0)) / D, 1e-15);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_HALF_DEPTH, 4.0, D, Tw) == BFB_WALLHEAT_OK);

  /* the linearised sink on a gas of constant c_p: he = c_p (T - 298.15) */
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 0.0, D, Tw) == BFB_WALLHEAT_OK);
  const double cp = 2180.0, rho = 0.27;
  const double T[3] = {700.0, 673.0, 600.0}, k3[3] = {kappa, kappa, 0.0};
  double cp3[3], hw[3], Sp[3], Su[3];
  for (int c = 0; c < 3; ++c) {
    cp3[c] = cp;
    hw[c] = cp * (Tw - 298.15);
  }
  long bad = 0;
  BFB_CHECK(bfb_wallheat_linearise(&wh, 3, k3, cp3, hw, Sp, Su, &bad) == BFB_WALLHEAT_OK);
  BFB_CHECK(bad == -1);
  const double hv = bfb_wallheat_coefficient(&wh, kappa);
  for (int c = 0; c < 2; ++c) {
    const double he = cp * (T[c] - 298.15);
    BFB_CHECK(Sp[c] < 0.0);
    BFB_CHECK_CLOSE(Sp[c] * he + Su[c] + 1.0, hv * (Tw - T[c]) + 1.0, 1e-12);
  }
  BFB_CHECK(Sp[2] == 0.0 && Su[2] == 0.0); /* no conductivity, no exchange */

  /* implicit Euler: rho (he1 - he0)/dt = Sp he1 + Su, any dt, monotone, no overshoot */
  const double dts[3] = {1e-6, 1e-4, 1.0};
  for (int i = 0; i < 3; ++i) {
    const double dt = dts[i], he0 = cp * (T[0] - 298.15);
    const double he1 = (rho * he0 / dt + Su[0]) / (rho / dt - Sp[0]);
    const double T1 = he1 / cp + 298.15;
    BFB_CHECK_CLOSE(T1 - Tw, (T[0] - Tw) / (1.0 + hv * dt / (rho * cp)), 1e-10);
    BFB_CHECK(T1 > Tw && T1 < T[0]);
  }

  /* refused */
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 0.0, 0.0, Tw) == BFB_WALLHEAT_EARG);
  BFB_CHECK(strstr(wh.msg, "depth") != NULL);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 0.0, D, NAN) == BFB_WALLHEAT_EARG);
  BFB_CHECK(strstr(wh.msg, "wall temperature") != NULL);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, INFINITY, D, Tw) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_HALF_DEPTH, 7.54, D, Tw) == BFB_WALLHEAT_EARG);
  BFB_CHECK(strstr(wh.msg, "slotFlow") != NULL);
  BFB_CHECK(bfb_wallheat_init(&wh, (bfb_wallheat_model_t)7, 0.0, D, Tw) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bfb_wallheat_init(NULL, BFB_WALLHEAT_SLOT_FLOW, 0.0, D, Tw) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bfb_wallheat_init(&wh, BFB_WALLHEAT_SLOT_FLOW, 0.0, D, Tw) == BFB_WALLHEAT_OK);
  const double kbad[3] = {kappa, -0.1, kappa}, cpbad[3] = {cp, cp, 0.0}, hwnan[3] = {0.0, 0.0, NAN};
  BFB_CHECK(bfb_wallheat_linearise(&wh, 3, kbad, cp3, hw, Sp, Su, &bad) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bad == 1 && strstr(wh.msg, "conductivity") != NULL);
  BFB_CHECK(bfb_wallheat_linearise(&wh, 3, k3, cpbad, hw, Sp, Su, &bad) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bad == 2);
  BFB_CHECK(bfb_wallheat_linearise(&wh, 3, k3, cp3, hwnan, Sp, Su, &bad) == BFB_WALLHEAT_EARG);
  BFB_CHECK(bad == 2);
  BFB_CHECK(bfb_wallheat_linearise(&wh, 0, NULL, NULL, NULL, NULL, NULL, &bad) == BFB_WALLHEAT_OK);
  return bfb_check_summary("frontBackWallHeat_core");
}
