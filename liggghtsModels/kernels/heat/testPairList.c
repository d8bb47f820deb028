/* Unit tests of bfbPairList: the binned build against a brute-force search over all pairs,
 * for dense and sparse sets, mono- and polydisperse radii, with and without ghosts. */
#include "bfbPairList.h"
#include "bfbCheck.h"

#include <stdlib.h>
#include <string.h>

enum { STRIDE = 8 }; /* records of x, y, z, r, then others (the radii read through their own stride) */

static double uniform(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* 1 if (i, j) is in the list's section [from, to) */
static int listed(const bfb_pair_list *l, int from, int to, int i, int j)
{
    for (int k = from; k < to; ++k)
        if (l->pairs[k].i == i && l->pairs[k].j == j) return 1;
    return 0;
}

static void check_against_brute_force(int nlocal, int nall, double extent_m, double rmin, double rmax,
                                      double reach_extra, double skin, unsigned seed)
{
    double *rec = calloc((size_t)nall * STRIDE, sizeof *rec);
    for (int k = 0; k < nall; ++k) {
        for (int d = 0; d < 3; ++d) rec[k * STRIDE + d] = extent_m * uniform(&seed) * (d == 2 ? 0.1 : 1.0);
        /* a spread-out set in close pairs: every odd particle near the one before it */
        if (extent_m > 0.1 && k % 2)
            for (int d = 0; d < 3; ++d) rec[k * STRIDE + d] = rec[(k - 1) * STRIDE + d] + 1e-4 * (uniform(&seed) - 0.5);
        rec[k * STRIDE + 3] = rmin + (rmax - rmin) * uniform(&seed);
    }
    bfb_pair_list l;
    bfb_pair_list_init(&l);
    BFB_CHECK(bfb_pair_list_build(&l, rec, STRIDE, rec + 3, STRIDE, nlocal, nall, reach_extra, skin) == 0);
    int expected_local = 0, expected_all = 0, missing = 0, wrong_section = 0;
    for (int i = 0; i < nlocal; ++i)
        for (int j = 0; j < nall; ++j) {
            if (j == i || (j < nlocal && j < i)) continue;
            const double *a = rec + i * STRIDE, *b = rec + j * STRIDE;
            const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
            const double cut = a[3] + b[3] + reach_extra * fmax(a[3], b[3]) + skin;
            if (dx * dx + dy * dy + dz * dz >= cut * cut) continue;
            ++expected_all;
            if (j < nlocal) {
                ++expected_local;
                if (!listed(&l, 0, l.n_local_pairs, i, j)) ++missing;
            } else if (!listed(&l, l.n_local_pairs, l.n_pairs, i, j)) {
                ++missing;
            }
        }
    for (int k = 0; k < l.n_pairs; ++k)
        if ((k < l.n_local_pairs) != (l.pairs[k].j < nlocal) || l.pairs[k].i >= nlocal) ++wrong_section;
    /* the local pairs in contact first, then those apart */
    int apart_seen = 0, contact_after_apart = 0, in_contact = 0;
    for (int k = 0; k < l.n_local_pairs; ++k) {
        const double *a = rec + l.pairs[k].i * STRIDE, *b = rec + l.pairs[k].j * STRIDE;
        const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2], contact = a[3] + b[3];
        const int touching = dx * dx + dy * dy + dz * dz < contact * contact;
        in_contact += touching;
        contact_after_apart += touching && apart_seen;
        apart_seen |= !touching;
    }
    BFB_CHECK(contact_after_apart == 0);
    BFB_CHECK(l.n_local_pairs == expected_local);
    BFB_CHECK(l.n_pairs == expected_all); /* with none missing: none extra, none twice */
    BFB_CHECK(missing == 0);
    BFB_CHECK(wrong_section == 0);
    printf("pair list: %d local + %d ghost particles, %d pairs (%d local-local, %d of them in contact, first), "
           "brute force %d, missing %d\n",
           nlocal, nall - nlocal, l.n_pairs, l.n_local_pairs, in_contact, expected_all, missing);
    /* a rebuild on the same buffers gives the same list */
    const int n_before = l.n_pairs;
    BFB_CHECK(bfb_pair_list_build(&l, rec, STRIDE, rec + 3, STRIDE, nlocal, nall, reach_extra, skin) == 0);
    BFB_CHECK(l.n_pairs == n_before);
    bfb_pair_list_free(&l);
    free(rec);
}

int main(void)
{
    const double r = 6.25e-5; /* the paper's particles, m */
    /* a dense bed with the lens of 0.2 d_p and the benchmark's skin */
    check_against_brute_force(2000, 2000, 2.5e-3, r, r, 0.4, 2.5e-5, 1u);
    /* ghosts: the last quarter */
    check_against_brute_force(1500, 2000, 2.5e-3, r, r, 0.4, 2.5e-5, 2u);
    /* polydisperse, contact only (reach_extra 0), no skin */
    check_against_brute_force(1000, 1200, 2e-3, 0.3 * r, 2.0 * r, 0.0, 0.0, 3u);
    /* sparse and spread out: the bins grow beyond the cut-off */
    check_against_brute_force(300, 400, 1.0, r, r, 0.4, 2.5e-5, 4u);
    check_against_brute_force(50, 60, 1e-4, r, r, 0.4, 2.5e-5, 5u); /* all in one bin */
    /* nothing local, or nothing at all */
    bfb_pair_list l;
    bfb_pair_list_init(&l);
    double one[STRIDE] = {0.0, 0.0, 0.0, r};
    BFB_CHECK(bfb_pair_list_build(&l, one, STRIDE, one + 3, STRIDE, 0, 1, 0.4, 0.0) == 0 && l.n_pairs == 0);
    BFB_CHECK(bfb_pair_list_build(&l, one, STRIDE, one + 3, STRIDE, 1, 1, 0.4, 0.0) == 0 && l.n_pairs == 0);
    bfb_pair_list_free(&l);
    return bfb_check_summary("testPairList");
}
