/* Unit test of the bed surface of Eq. (31) (bfbBedProfile.h; bedStatistics, bfbBubbles). */
#include "bfbBedProfile.h"
#include "bfbCheck.h"

int main(void)
{
    /* 10 sections of 1 mm: dense (0.4) below 6 mm, 0.7 at 6-7 mm, freeboard (1) above. */
    double h[10], v[10], eps[10], bin_v[10] = {0}, bin_g[10] = {0}, mean[10], height;
    for (int i = 0; i < 10; ++i) {
        h[i] = (i + 0.5) * 1e-3;
        v[i] = 1e-9;
        eps[i] = i < 6 ? 0.4 : (i == 6 ? 0.7 : 1.0);
    }
    BFB_CHECK(bfb_bed_profile_accumulate(10, h, v, eps, 0.0, 0.01, 10, bin_v, bin_g) == BFB_BED_OK);
    BFB_CHECK(bfb_bed_expansion_height(10, 0.0, 0.01, bin_v, bin_g, 0.8, mean, &height) == BFB_BED_OK);
    BFB_CHECK_CLOSE(mean[6], 0.7, 1e-14);
    /* crossing between the centres 6.5 mm (0.7) and 7.5 mm (1.0): 6.5 + 0.1/0.3 mm */
    BFB_CHECK_CLOSE(height, (6.5 + 0.1 / 0.3) * 1e-3, 1e-12);

    /* the same profile from the top: the same crossing */
    double top_height;
    BFB_CHECK(bfb_bed_surface_from_top(10, 0.0, 0.01, bin_v, bin_g, 0.8, &top_height) == BFB_BED_OK);
    BFB_CHECK_CLOSE(top_height, height, 1e-12);

    /* a slug: dense 0-1 mm, gas 1-4 mm across the whole section, the lifted bed 4-7 mm
     * (0.45), freeboard above.  "first" stops in the slug, "top" finds the surface
     * between the centres 6.5 mm (0.45) and 7.5 mm (1.0) */
    {
        double hs[10], vs[10], es[10], sv[10] = {0}, sg[10] = {0}, first, top;
        for (int i = 0; i < 10; ++i) {
            hs[i] = (i + 0.5) * 1e-3;
            vs[i] = 1e-9;
            es[i] = i < 1 ? 0.4 : (i < 4 ? 0.95 : (i < 7 ? 0.45 : 1.0));
        }
        BFB_CHECK(bfb_bed_profile_accumulate(10, hs, vs, es, 0.0, 0.01, 10, sv, sg) == BFB_BED_OK);
        BFB_CHECK(bfb_bed_expansion_height(10, 0.0, 0.01, sv, sg, 0.8, NULL, &first) == BFB_BED_OK);
        BFB_CHECK_CLOSE(first, (0.5 + 0.4 / 0.55) * 1e-3, 1e-12);
        BFB_CHECK(bfb_bed_surface_from_top(10, 0.0, 0.01, sv, sg, 0.8, &top) == BFB_BED_OK);
        BFB_CHECK_CLOSE(top, (6.5 + 0.35 / 0.55) * 1e-3, 1e-12);
        /* all dilute: the bottom; dense at the top: the top and "not reached" */
        for (int i = 0; i < 10; ++i) sg[i] = 0.9 * sv[i];
        BFB_CHECK(bfb_bed_surface_from_top(10, 0.0, 0.01, sv, sg, 0.8, &top) == BFB_BED_OK && top == 0.0);
        sg[9] = 0.5 * sv[9];
        BFB_CHECK(bfb_bed_surface_from_top(10, 0.0, 0.01, sv, sg, 0.8, &top) == BFB_BED_NOT_REACHED &&
                  top == 0.01);
        /* empty top sections are skipped */
        sv[9] = sg[9] = 0.0;
        BFB_CHECK(bfb_bed_surface_from_top(10, 0.0, 0.01, sv, sg, 0.8, &top) == BFB_BED_OK && top == 0.0);
        BFB_CHECK(bfb_bed_surface_from_top(0, 0.0, 0.01, sv, sg, 0.8, &top) == BFB_BED_BAD_INPUT);
    }

    /* never reaching the threshold: the top of the range, and a status that says so */
    for (int i = 0; i < 10; ++i) bin_g[i] = 0.5 * bin_v[i];
    BFB_CHECK(bfb_bed_expansion_height(10, 0.0, 0.01, bin_v, bin_g, 0.8, NULL, &height) == BFB_BED_NOT_REACHED);
    BFB_CHECK(height == 0.01);

    /* out-of-range cells are left out (a gas layer under the range); empty sections
     * are skipped */
    double b2v[4] = {0}, b2g[4] = {0};
    double h2[4] = {-1.0, 0.5, 3.5, 5.0}, v2[4] = {1.0, 1.0, 1.0, 1.0}, e2[4] = {1.0, 0.4, 1.0, 1.0};
    BFB_CHECK(bfb_bed_profile_accumulate(4, h2, v2, e2, 0.0, 4.0, 4, b2v, b2g) == BFB_BED_OK);
    BFB_CHECK(b2v[0] == 1.0 && b2v[3] == 1.0 && b2v[1] == 0.0 && b2g[0] == 0.4);
    BFB_CHECK(bfb_bed_expansion_height(4, 0.0, 4.0, b2v, b2g, 0.8, NULL, &height) == BFB_BED_OK);
    BFB_CHECK_CLOSE(height, 0.5 + 3.0 * 0.4 / 0.6, 1e-12);

    /* one section per cell row: 60 rows of 0.5 mm in 30 mm, 30 rows of 2/3 mm in 20 mm;
     * rounding to the nearest row count; degenerate input gives one section */
    BFB_CHECK(bfb_bed_profile_rows(0.0, 0.03, 0.0005) == 60);
    BFB_CHECK(bfb_bed_profile_rows(0.0, 0.02, 0.02 / 30) == 30);
    BFB_CHECK(bfb_bed_profile_rows(1.0, 1.0106, 0.001) == 11);
    BFB_CHECK(bfb_bed_profile_rows(0.0, 1.0, 1e-9) == 100000);
    BFB_CHECK(bfb_bed_profile_rows(0.0, 0.01, 0.0) == 1 && bfb_bed_profile_rows(0.01, 0.0, 0.001) == 1);
    BFB_CHECK(bfb_bed_profile_rows(0.0, 0.01, NAN) == 1);

    /* the bin of a height: the ends belong to the end bins, outside or NaN is -1 */
    BFB_CHECK(bfb_bed_profile_bin(0.0, 0.0, 0.01, 10) == 0 && bfb_bed_profile_bin(0.01, 0.0, 0.01, 10) == 9);
    BFB_CHECK(bfb_bed_profile_bin(0.00549, 0.0, 0.01, 10) == 5 && bfb_bed_profile_bin(1.0055, 1.0, 1.01, 10) == 5);
    BFB_CHECK(bfb_bed_profile_bin(-1e-9, 0.0, 0.01, 10) == -1 && bfb_bed_profile_bin(0.0100001, 0.0, 0.01, 10) == -1);
    BFB_CHECK(bfb_bed_profile_bin(NAN, 0.0, 0.01, 10) == -1 && bfb_bed_profile_bin(0.005, 0.0, 0.01, 0) == -1);

    /* bad input */
    double bad = NAN;
    BFB_CHECK(bfb_bed_profile_accumulate(1, h, v, &bad, 0.0, 0.01, 10, bin_v, bin_g) == BFB_BED_BAD_INPUT);
    BFB_CHECK(bfb_bed_expansion_height(0, 0.0, 0.01, bin_v, bin_g, 0.8, NULL, &height) == BFB_BED_BAD_INPUT);
    return bfb_check_summary("physics_bedProfile");
}
