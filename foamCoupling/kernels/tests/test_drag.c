/* test_drag.c -- drag kernels against hand-computed values and limits.
 * Reference gas/particle unless stated: rho_g = 1.2 kg/m3, mu_g = 1.8e-5 Pa s,
 * d_p = 5e-4 m, so V_p = pi d^3/6 = 6.5449846949787e-11 m3. */
#include "bfbDrag.h"
#include "bfbTestAssert.h"

#include <float.h>
#include <string.h>

static const double PI = 3.14159265358979323846;
static const double RHO = 1.2, MU = 1.8e-5, D = 5e-4;

static bfb_drag_result drag(bfb_drag_model m, double e, double s)
{
    bfb_drag_result r = {NAN, NAN, NAN};
    int st = bfb_drag(m, e, RHO, MU, D, s, &r);
    CHECK(st == BFB_OK);
    return r;
}

static void test_names(void)
{
    bfb_drag_model m = BFB_DRAG_N_MODELS;
    char msg[200];
    const char *names[] = {"Gidaspow", "GidaspowBlended", "WenYu", "DiFelice", "Beetstra"};
    for (int i = 0; i < 5; ++i) {
        CHECK(bfb_drag_model_from_name(names[i], &m, msg, sizeof msg) == BFB_OK);
        CHECK((int)m == i);
        CHECK(strcmp(bfb_drag_model_name(m), names[i]) == 0);
        CHECK(msg[0] == '\0');
    }
    CHECK(bfb_drag_model_from_name("gidaspow", &m, msg, sizeof msg) == BFB_EUNKNOWN);
    CHECK(strstr(msg, "'gidaspow'") != NULL);
    CHECK(strstr(msg, "Gidaspow GidaspowBlended WenYu DiFelice Beetstra") != NULL);
    CHECK(bfb_drag_model_from_name(NULL, &m, msg, sizeof msg) == BFB_EUNKNOWN);
    /* Truncation keeps the message NUL-terminated. */
    char small[8];
    CHECK(bfb_drag_model_from_name("Stokes", &m, small, sizeof small) == BFB_EUNKNOWN);
    CHECK(strlen(small) == 7);
    CHECK(bfb_drag_model_name(BFB_DRAG_N_MODELS) == NULL);
    CHECK(strcmp(bfb_drag_model_allowed_names(), "Gidaspow GidaspowBlended WenYu DiFelice Beetstra") == 0);
}

static void test_invalid(void)
{
    bfb_drag_result r = {1, 2, 3};
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.0, RHO, MU, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 1.0000001, RHO, MU, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, -1, MU, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, RHO, 0, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, RHO, MU, 0, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, RHO, MU, D, -1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, NAN, RHO, MU, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, RHO, MU, D, INFINITY, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_N_MODELS, 0.5, RHO, MU, D, 1, &r) == BFB_EINVAL);
    CHECK(bfb_drag(BFB_DRAG_WENYU, 0.5, RHO, MU, D, 1, NULL) == BFB_EINVAL);
    CHECK(r.beta == 1 && r.K == 2 && r.Re_p == 3); /* untouched on error */
}

static void test_hand_values(void)
{
    const double Vp = PI / 6.0 * D * D * D;

    /* Gidaspow, Ergun branch, eps = 0.5, slip = 0.5 m/s:
     *   150 (1-e)^2 mu/(e d^2) = 150*0.25*1.8e-5/(0.5*2.5e-7) = 6.75e-4/1.25e-7 = 5400
     *   1.75 (1-e) rho s / d   = 1.75*0.5*1.2*0.5/5e-4       = 0.525/5e-4     = 1050
     *   beta = 6450;  K = beta V_p/(1-e) = 6450*6.5449846949787e-11/0.5 = 8.4430302565226e-7
     *   Re = 0.5*1.2*5e-4*0.5/1.8e-5 = 8.3333 */
    bfb_drag_result r = drag(BFB_DRAG_GIDASPOW, 0.5, 0.5);
    CHECK_REL(r.beta, 6450.0, 1e-13);
    CHECK_REL(r.K, 8.443030256522569e-7, 1e-13);
    CHECK_REL(r.K, r.beta * Vp / 0.5, 1e-13);
    CHECK_REL(r.Re_p, 0.5 * 1.2 * 5e-4 * 0.5 / 1.8e-5, 1e-14);

    /* Wen-Yu, eps = 0.9, slip = 0.5:
     *   Re = 0.9*1.2*5e-4*0.5/1.8e-5 = 15
     *   Re^0.687 = exp(0.687 ln 15) = exp(0.687*2.7080502) = exp(1.8604305) = 6.4269
     *   C_d Re = 24 (1 + 0.15*6.4269) = 24*1.964034 = 47.135410
     *   0.9^-2.65 = exp(2.65*0.1053605) = exp(0.2792054) = 1.3220788
     *   beta = 3/4 * 47.135410 * 1.8e-5 * 0.1 * 1.3220788 / 2.5e-7 = 336.51033
     *   K = beta V_p / 0.1 = 2.2024549e-7 */
    r = drag(BFB_DRAG_WENYU, 0.9, 0.5);
    CHECK_REL(r.Re_p, 15.0, 1e-14);
    CHECK(r.Re_p == bfb_particle_reynolds(0.9, RHO, D, 0.5, MU)); /* the one Re_p */
    CHECK_REL(r.beta, 336.5103270007956, 1e-12);
    CHECK_REL(r.K, 2.202454939922497e-7, 1e-12);
    /* Gidaspow above 0.8 is Wen-Yu. */
    bfb_drag_result g = drag(BFB_DRAG_GIDASPOW, 0.9, 0.5);
    CHECK_REL(g.beta, r.beta, 1e-15);

    /* Newton regime, eps = 0.9, slip = 50: Re = 1500 > 1000, C_d = 0.44,
     *   C_d Re = 660;  beta = 0.75*660*1.8e-5*0.1*1.3220788/2.5e-7 = 4711.8889 */
    r = drag(BFB_DRAG_WENYU, 0.9, 50.0);
    CHECK_REL(r.Re_p, 1500.0, 1e-14);
    CHECK_REL(r.beta, 4711.888938302741, 1e-12);

    /* Di Felice, eps = 0.6, slip = 0.5: Re = 0.6*1.2*5e-4*0.5/1.8e-5 = 10
     *   C_d0 Re = (0.63 sqrt(10) + 4.8)^2 = (1.9922349 + 4.8)^2 = 6.7922349^2 = 46.134455
     *   chi = 3.7 - 0.65 exp(-(1.5 - 1)^2/2) = 3.7 - 0.65*0.8824969 = 3.1263770
     *   0.6^(1-chi) = 0.6^-2.1263770 = exp(2.1263770*0.5108256) = 2.9630166
     *   beta = 0.75*46.134455*1.8e-5*0.4*2.9630166/2.5e-7 = 2952.6586
     *   K = beta V_p/0.4 = 4.8312763e-7 */
    r = drag(BFB_DRAG_DIFELICE, 0.6, 0.5);
    CHECK_REL(r.Re_p, 10.0, 1e-14);
    CHECK_REL(r.beta, 2952.658567889306, 1e-12);
    CHECK_REL(r.K, 4.831276284083334e-7, 1e-12);

    /* Beetstra, eps = 0.6 (phi = 0.4), Re = 10:
     *   F0 = 10*0.4/0.36 + 0.36 (1 + 1.5 sqrt(0.4)) = 11.111111 + 0.36*1.9486833 = 11.812637
     *   F1 = 0.413*10/(24*0.36) * (1/0.6 + 3*0.4*0.6 + 8.4*10^-0.343)
     *                           / (1 + 10^1.2 * 10^-1.3)
     *      = 0.47800926 * (1.6666667 + 0.72 + 3.8131096) / (1 + 0.7943282)
     *      = 0.47800926 * 6.1997763 / 1.7943282 = 1.6516211
     *   beta = 18 mu e (1-e) (F0+F1)/d^2 = 18*1.8e-5*0.24*13.464259/2.5e-7 = 4187.9229
     *   K = beta V_p/0.4 = 6.8524728e-7 */
    r = drag(BFB_DRAG_BEETSTRA, 0.6, 0.5);
    CHECK_REL(r.beta, 4187.922883620069, 1e-12);
    CHECK_REL(r.K, 6.852472794261142e-7, 1e-12);
    /* Beetstra, eps = 0.7, slip = 3: Re = 0.7*1.2*5e-4*3/1.8e-5 = 70;
     *   F0 = 7.0150251, F1 = 9.1878944 (same formula), beta = 18*1.8e-5*0.21*16.20292/2.5e-7 */
    r = drag(BFB_DRAG_BEETSTRA, 0.7, 3.0);
    CHECK_REL(r.Re_p, 70.0, 1e-14);
    CHECK_REL(r.beta, 4409.786549726108, 1e-12);

    /* Blended Gidaspow at eps = 0.8 exactly: phi = 1/2 + atan(0)/pi = 1/2.
     *   Ergun: 150*0.04*1.8e-5/(0.8*2.5e-7) + 1.75*0.2*1.2*0.5/5e-4 = 540 + 420 = 960
     *   Wen-Yu (Re = 13.333): 884.48208;  mean = 922.24104 */
    r = drag(BFB_DRAG_GIDASPOW_BLENDED, 0.8, 0.5);
    CHECK_REL(r.beta, 922.2410380082327, 1e-12);
    /* The sharp paper switch: eps = 0.8 is still Ergun (<=). */
    r = drag(BFB_DRAG_GIDASPOW, 0.8, 0.5);
    CHECK_REL(r.beta, 960.0, 1e-13);
    /* Blended at eps = 0.75: phi = 1/2 + atan(262.5*0.05)/pi = 0.97579458,
     *   beta = phi Ergun + (1-phi) WenYu = 1421.6124 */
    r = drag(BFB_DRAG_GIDASPOW_BLENDED, 0.75, 0.5);
    CHECK_REL(r.beta, 1421.612381975429, 1e-12);
}

static void test_single_particle_limit(void)
{
    /* eps -> 1, Re -> 0: K -> 3 pi mu d for the laws built on 24/Re
     * (Gidaspow above 0.8, Wen-Yu, Beetstra); Di Felice's Dallavalle C_d0
     * gives (4.8^2/24) = 0.96 of it. */
    const double Ks = bfb_stokes_K(MU, D);
    CHECK_REL(Ks, 3.0 * PI * 1.8e-5 * 5e-4, 1e-15);
    bfb_drag_model ms[] = {BFB_DRAG_GIDASPOW, BFB_DRAG_WENYU, BFB_DRAG_BEETSTRA};
    for (int k = 0; k < 3; ++k) {
        bfb_drag_result r = drag(ms[k], 1.0, 0.0);
        CHECK_REL(r.K, Ks, 1e-14);
        CHECK(r.beta == 0.0);
        CHECK(r.Re_p == 0.0);
        /* Tiny slip: Re = 1.2*5e-4*1e-9/1.8e-5 = 3.3e-8; correction 0.15 Re^0.687 ~ 1e-6. */
        r = drag(ms[k], 1.0, 1e-9);
        CHECK_REL(r.K, Ks, 2e-6);
    }
    bfb_drag_result r = drag(BFB_DRAG_DIFELICE, 1.0, 0.0);
    CHECK_REL(r.K, 0.96 * Ks, 1e-14);
    /* The Huilin-Gidaspow arctan never quite switches Ergun off: at eps = 1,
     * phi = 1/2 + atan(262.5*(0 - 0.2))/pi = 1/2 - atan(52.5)/pi = 0.0060623,
     * and the Ergun part vanishes there (its terms carry (1-e) or the slip),
     * so K = (1 - phi) 3 pi mu d = 0.99394 of Stokes -- a documented 0.6 %
     * deficit of the blended variant in the dilute limit. */
    r = drag(BFB_DRAG_GIDASPOW_BLENDED, 1.0, 0.0);
    CHECK_REL(r.K, (0.5 + atan(52.5) / PI) * Ks, 1e-14);
    CHECK_REL(r.K, 0.9939377 * Ks, 1e-6);
    /* Near eps = 1 the K is continuous: eps = 1 - 1e-12.  (Beetstra's
     * 1.5 sqrt(phi) term makes it go as sqrt(1 - eps): 1e-6 here.) */
    for (int m = 0; m < BFB_DRAG_N_MODELS; ++m) {
        bfb_drag_result a = drag((bfb_drag_model)m, 1.0, 0.3);
        bfb_drag_result b = drag((bfb_drag_model)m, 1.0 - 1e-12, 0.3);
        CHECK_REL(b.K, a.K, m == BFB_DRAG_BEETSTRA ? 3e-6 : 1e-9);
    }
}

static void test_zero_slip_and_extremes(void)
{
    /* |u-v| = 0 must give finite, positive K (viscous limit), never NaN. */
    double eps[] = {0.3, 0.4, 0.6, 0.8, 0.8000001, 0.95, 1.0};
    for (int m = 0; m < BFB_DRAG_N_MODELS; ++m)
        for (int k = 0; k < 7; ++k) {
            bfb_drag_result r = drag((bfb_drag_model)m, eps[k], 0.0);
            CHECK(isfinite(r.K) && r.K > 0.0);
            CHECK(isfinite(r.beta) && r.beta >= 0.0);
            /* and agrees with a vanishing slip */
            bfb_drag_result q = drag((bfb_drag_model)m, eps[k], 1e-12);
            CHECK_REL(q.K, r.K, 1e-5);
        }
    /* Ergun viscous limit, eps = 0.4, s = 0: beta = 150*0.36*1.8e-5/(0.4*2.5e-7) = 9720 */
    CHECK_REL(drag(BFB_DRAG_GIDASPOW, 0.4, 0.0).beta, 9720.0, 1e-13);
    /* Beetstra Re -> 0 at eps = 0.4 (phi = 0.6): F = 10*0.6/0.16 + 0.16 (1 + 1.5 sqrt(0.6))
     *   = 37.5 + 0.16*2.1618950 = 37.845903; beta = 18*1.8e-5*0.4*0.6*F/2.5e-7 */
    CHECK_REL(drag(BFB_DRAG_BEETSTRA, 0.4, 0.0).beta,
              18 * 1.8e-5 * 0.24 * (37.5 + 0.16 * (1 + 1.5 * sqrt(0.6))) / 2.5e-7, 1e-13);

    /* Dense packing (eps = 0.05) and tiny particles (1 um): finite and positive. */
    for (int m = 0; m < BFB_DRAG_N_MODELS; ++m) {
        bfb_drag_result r;
        CHECK(bfb_drag((bfb_drag_model)m, 0.05, RHO, MU, D, 1.0, &r) == BFB_OK);
        CHECK(isfinite(r.K) && r.K > 0.0 && isfinite(r.beta));
        CHECK(bfb_drag((bfb_drag_model)m, 0.999, RHO, MU, 1e-6, 1e-3, &r) == BFB_OK);
        /* 1 um at 1 mm/s: Re ~ 7e-5, essentially Stokes: K ~ 3 pi mu d eps^-n (n <= 2.7). */
        double Ks = bfb_stokes_K(MU, 1e-6);
        CHECK(r.K > 0.9 * Ks && r.K < 1.1 * Ks);
        CHECK(bfb_drag((bfb_drag_model)m, 1e-6, RHO, MU, 1e-6, 100.0, &r) == BFB_OK);
        CHECK(isfinite(r.K) && r.K > 0.0);
        /* Very large slip. */
        CHECK(bfb_drag((bfb_drag_model)m, 0.5, RHO, MU, D, 1e4, &r) == BFB_OK);
        CHECK(isfinite(r.K) && r.K > 0.0);
    }
    /* Drag grows with solids fraction at fixed slip (monotone hindrance). */
    for (int m = 0; m < BFB_DRAG_N_MODELS; ++m) {
        double prev = INFINITY;
        for (double e = 0.35; e <= 1.0 + 1e-12; e += 0.05) {
            double K = drag((bfb_drag_model)m, e > 1.0 ? 1.0 : e, 0.5).K;
            if (m != BFB_DRAG_GIDASPOW) CHECK(K < prev); /* sharp switch may jump up */
            prev = K;
        }
    }
}

static void test_continuity(void)
{
    /* Wen-Yu, Di Felice, Beetstra and the blended Gidaspow are continuous in
     * eps and in slip; check across the Gidaspow switch, at Re = 1000 and
     * at arbitrary points. */
    const double h = 1e-9;
    bfb_drag_model cont[] = {BFB_DRAG_GIDASPOW_BLENDED, BFB_DRAG_WENYU, BFB_DRAG_DIFELICE,
                             BFB_DRAG_BEETSTRA};
    double eps[] = {0.4, 0.8, 0.9};
    for (int k = 0; k < 4; ++k)
        for (int j = 0; j < 3; ++j) {
            double a = drag(cont[k], eps[j] - h, 0.5).beta;
            double b = drag(cont[k], eps[j] + h, 0.5).beta;
            CHECK_REL(a, b, 1e-6);
        }
    /* The paper's sharp switch jumps at 0.8 (Ergun 960 vs Wen-Yu 884.48 for
     * this case, 8 %): documented, kept as the default. */
    double lo = drag(BFB_DRAG_GIDASPOW, 0.8, 0.5).beta;
    double hi = drag(BFB_DRAG_GIDASPOW, 0.8 + 1e-12, 0.5).beta;
    CHECK_REL(lo, 960.0, 1e-13);
    CHECK_REL(hi, 884.4820760164654, 1e-9);
    /* Blended equals the sharp switch away from 0.8 to within the arctan tail:
     * at eps = 0.5, 1 - phi = 1/2 - atan(262.5*0.3)/pi = 0.00404. */
    double sh = drag(BFB_DRAG_GIDASPOW, 0.5, 0.5).beta;
    double bl = drag(BFB_DRAG_GIDASPOW_BLENDED, 0.5, 0.5).beta;
    CHECK(fabs(bl - sh) / sh < 0.005);
    /* C_d Re at Re = 1000: 24 (1 + 0.15*1000^0.687) = 24 (1 + 0.15*115.08) = 438.3
     * vs 0.44*1000 = 440: a 0.4 % jump, inherent in the published switch. */
    double below = bfb_cd_re_schiller_naumann(1000.0);
    double above = bfb_cd_re_schiller_naumann(1000.0 + 1e-9);
    CHECK_REL(below, 24.0 * (1.0 + 0.15 * pow(1000.0, 0.687)), 1e-15);
    CHECK_REL(above, 440.0, 1e-11);
    CHECK(fabs(above - below) / above < 0.005);
    /* Continuity in slip around Re = 1 for every model. */
    for (int m = 0; m < BFB_DRAG_N_MODELS; ++m) {
        double s1 = 1.8e-5 / (0.7 * 1.2 * 5e-4); /* Re = 1 at eps = 0.7 */
        double a = drag((bfb_drag_model)m, 0.7, s1 * (1 - 1e-9)).beta;
        double b = drag((bfb_drag_model)m, 0.7, s1 * (1 + 1e-9)).beta;
        CHECK_REL(a, b, 1e-7);
    }
}

static void test_array(void)
{
    double e[3] = {0.5, 0.9, 0.6}, rho[3] = {RHO, RHO, RHO}, mu[3] = {MU, MU, MU},
           d[3] = {D, D, D}, s[3] = {0.5, 0.5, 0.5}, K[3];
    size_t bad = 99;
    CHECK(bfb_drag_K_array(BFB_DRAG_GIDASPOW, 3, e, rho, mu, d, s, K, &bad) == BFB_OK);
    CHECK_REL(K[0], 8.443030256522569e-7, 1e-13);
    CHECK_REL(K[1], 2.202454939922497e-7, 1e-12);
    e[2] = 1.5;
    CHECK(bfb_drag_K_array(BFB_DRAG_GIDASPOW, 3, e, rho, mu, d, s, K, &bad) == BFB_EINVAL);
    CHECK(bad == 2);
}

static void test_fluidization(void)
{
    /* Ergun dP/L equals beta(Ergun) U/eps^2 with slip U/eps (consistency of
     * the fixed-bed balance 0 = -eps dp/dx - beta (u - v), u = U/eps). */
    double U = 0.1, e = 0.45;
    double dpdl = bfb_ergun_dpdl(U, e, D, MU, RHO);
    /* 150*0.3025*1.8e-5*0.1/(0.091125*2.5e-7) + 1.75*0.55*1.2*0.01/(0.091125*5e-4)
     *   = 8.1675e-5/2.278125e-8 + 0.01155/4.55625e-5 = 3585.185 + 253.498 = 3838.683 Pa/m */
    CHECK_REL(dpdl, 8.1675e-5 / 2.278125e-8 + 0.01155 / 4.55625e-5, 1e-13);
    bfb_drag_result r = drag(BFB_DRAG_GIDASPOW, e, U / e);
    CHECK_REL(dpdl, r.beta * U / (e * e), 1e-13);
    CHECK(isnan(bfb_ergun_dpdl(-1, e, D, MU, RHO)));
    CHECK(bfb_ergun_dpdl(0.0, e, D, MU, RHO) == 0.0);

    /* Ergun U_mf at eps_mf = 0.45: the positive root of
     *   a U^2 + b U = c, a = 1.75*0.55*1.2/(0.091125*5e-4), b = 150*0.3025*1.8e-5/(0.091125*2.5e-7),
     *   c = 0.55*2498.8*9.81  ->  U = 0.30868219 m/s, and dP/L(U_mf) = c. */
    double Umf = bfb_umf_ergun(D, RHO, 2500, MU, 9.81, 0.45);
    CHECK_REL(Umf, 0.3086821872251709, 1e-12);
    CHECK_REL(bfb_ergun_dpdl(Umf, 0.45, D, MU, RHO), 0.55 * 2498.8 * 9.81, 1e-12);
    CHECK(isnan(bfb_umf_ergun(D, 2500, RHO, MU, 9.81, 0.45))); /* rho_p < rho_g */
    CHECK(isnan(bfb_umf_ergun(D, RHO, 2500, MU, 9.81, 1.0)));
}

int main(void)
{
    test_names();
    test_invalid();
    test_hand_values();
    test_single_particle_limit();
    test_zero_slip_and_extremes();
    test_continuity();
    test_array();
    test_fluidization();
    return bfb_test_report("coupling_drag");
}
