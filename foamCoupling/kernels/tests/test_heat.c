/* test_heat.c -- Nusselt correlations, Pr, h and hA (Re_p: physics/tests). */
#include "bfbHeatTransfer.h"
#include "bfbTestAssert.h"

#include <string.h>

static const double PI = 3.14159265358979323846;

static void test_names(void)
{
    bfb_nusselt_model m = BFB_NU_N_MODELS;
    char msg[128];
    CHECK(bfb_nusselt_model_from_name("RanzMarshall", &m, msg, sizeof msg) == BFB_OK);
    CHECK(m == BFB_NU_RANZ_MARSHALL);
    CHECK(bfb_nusselt_model_from_name("Gunn", &m, msg, sizeof msg) == BFB_OK);
    CHECK(m == BFB_NU_GUNN);
    CHECK(strcmp(bfb_nusselt_model_name(BFB_NU_GUNN), "Gunn") == 0);
    CHECK(bfb_nusselt_model_from_name("Whitaker", &m, msg, sizeof msg) == BFB_EUNKNOWN);
    CHECK(strstr(msg, "allowed: RanzMarshall Gunn") != NULL);
    CHECK(bfb_nusselt_model_name(BFB_NU_N_MODELS) == NULL);
    CHECK(strcmp(bfb_nusselt_model_allowed_names(), "RanzMarshall Gunn") == 0);
}

static void test_values(void)
{
    /* Pr = mu cp / kappa = 1.8e-5*1005/0.0259 = 0.69846 */
    CHECK_REL(bfb_prandtl(1.8e-5, 1005.0, 0.0259), 1.8e-5 * 1005.0 / 0.0259, 1e-15);
    CHECK(isnan(bfb_prandtl(1.8e-5, 1005.0, 0.0)));

    /* Ranz-Marshall, Re = 15, Pr = 0.7:
     *   2 + 0.6 sqrt(15) 0.7^(1/3) = 2 + 0.6*3.8729833*0.8879040 = 2 + 2.0633024 = 4.0633024 */
    CHECK_REL(bfb_nusselt_ranz_marshall(15.0, 0.7), 4.063302447068008, 1e-14);
    /* Stagnant gas: conduction limit Nu = 2. */
    CHECK(bfb_nusselt_ranz_marshall(0.0, 0.7) == 2.0);
    /* Gunn, eps = 0.6, Re = 15, Pr = 0.7:
     *   (7 - 6 + 1.8) (1 + 0.7*15^0.2*0.887904) + (1.33 - 1.44 + 0.432) 15^0.7 0.887904
     *   = 2.8 (1 + 0.7*1.7187719*0.8879040) + 0.322*6.6567751*0.8879040
     *   = 2.8*2.0682731 + 1.9032059 = 5.7911648 + 1.9032059 = 7.6943706 */
    CHECK_REL(bfb_nusselt_gunn(0.6, 15.0, 0.7), 7.694370626895454, 1e-14);
    /* Gunn at eps = 1, Re = 0: (7-10+5)(1) + 0 = 2, the single-sphere limit. */
    CHECK_REL(bfb_nusselt_gunn(1.0, 0.0, 0.7), 2.0, 1e-15);
    CHECK(isnan(bfb_nusselt_gunn(0.0, 1.0, 0.7)));
    CHECK(isnan(bfb_nusselt_ranz_marshall(-1.0, 0.7)));

    double Nu = 0.0;
    CHECK(bfb_nusselt(BFB_NU_RANZ_MARSHALL, 0.6, 15.0, 0.7, &Nu) == BFB_OK);
    CHECK_REL(Nu, 4.063302447068008, 1e-14);
    CHECK(bfb_nusselt(BFB_NU_GUNN, 0.6, 15.0, 0.7, &Nu) == BFB_OK);
    CHECK_REL(Nu, 7.694370626895454, 1e-14);
    CHECK(bfb_nusselt(BFB_NU_GUNN, 1.5, 15.0, 0.7, &Nu) == BFB_EINVAL);
    CHECK(bfb_nusselt(BFB_NU_N_MODELS, 0.6, 15.0, 0.7, &Nu) == BFB_EINVAL);
    CHECK(bfb_nusselt(BFB_NU_GUNN, 0.6, -1.0, 0.7, &Nu) == BFB_EINVAL);

    /* h = Nu kappa / d (NOTES.md item 1; the paper's Nu d/kappa is a misprint):
     *   Nu = 2, kappa = 0.05 W/m/K, d = 5e-4 m -> h = 0.1/5e-4 = 200 W/m2/K.
     * The misprinted form would give 2*5e-4/0.05 = 0.02 -- four orders too small. */
    CHECK_REL(bfb_heat_transfer_coefficient(2.0, 0.05, 5e-4), 200.0, 1e-15);
    /* hA = h pi d^2 = 200*pi*2.5e-7 = 1.5707963e-4 W/K = Nu kappa pi d */
    CHECK_REL(bfb_heat_transfer_hA(2.0, 0.05, 5e-4), 200.0 * PI * 2.5e-7, 1e-15);
    CHECK(isnan(bfb_heat_transfer_coefficient(2.0, 0.05, 0.0)));
    /* Tiny particle: hA -> 2 kappa pi d, finite. */
    CHECK_REL(bfb_heat_transfer_hA(2.0, 0.05, 1e-9), 2.0 * 0.05 * PI * 1e-9, 1e-15);

    /* Gunn and Ranz-Marshall are continuous and increasing in Re. */
    double prev_rm = 0.0, prev_g = 0.0;
    for (double Re = 0.0; Re < 1000.0; Re = Re * 1.5 + 0.01) {
        double rm = bfb_nusselt_ranz_marshall(Re, 0.7), g = bfb_nusselt_gunn(0.5, Re, 0.7);
        CHECK(rm >= prev_rm && g >= prev_g);
        prev_rm = rm;
        prev_g = g;
    }
}

int main(void)
{
    test_names();
    test_values();
    return bfb_test_report("coupling_heat");
}
