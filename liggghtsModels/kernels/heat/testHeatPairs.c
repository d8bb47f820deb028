/* Unit tests of bfbHeatPairs: the pair sums against bfb_heat_pair pair by pair, the
 * four-pair (AVX2) path bit-identical to the scalar one, and the cross-rank order.
 * Run with the floating-point traps OpenFOAM sets (division by zero, invalid, overflow):
 * the vector lanes of pairs a path does not use must not raise them either. */
#define _GNU_SOURCE /* feenableexcept */
#include <fenv.h>

#include "bfbHeatPairs.h"
#include "bfbCheck.h"

#include <stdlib.h>
#include <string.h>

static double uniform(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

enum { N = 3000 };
static const double R = 6.25e-5; /* m */

static const double INV_C = 1.0 / (1680.0 * 4.0 / 3.0 * M_PI * R * R * R * 1000.0); /* 1/(m c_p), K/J */

typedef struct {
    bfb_heat_state x[N];
    bfb_heat_atom a[N];
    double kg[N]; /* W/(m K) */
} bed;

/* A bed: particles on a jittered grid of spacing about d, so that pairs overlap, touch,
 * sit in the lens and beyond it; a few deep overlaps; temperatures 300-900 K.  A negative
 * jitter: a grid of spacing 0.999 d jittered by |jitter| d, every neighbour overlapping (a
 * packed bed). */
static void make_bed(bed *b, unsigned seed, double jitter)
{
    const int side = 15;
    const double d = 2.0 * R * (jitter < 0.0 ? 0.999 : 1.0);
    jitter = fabs(jitter);
    for (int k = 0; k < N; ++k) {
        const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
        b->x[k].x = ix * d + jitter * d * (uniform(&seed) - 0.5);
        b->x[k].y = iy * d + jitter * d * (uniform(&seed) - 0.5);
        b->x[k].z = iz * d + jitter * d * (uniform(&seed) - 0.5);
        if (k % 97 == 1) b->x[k].x = b->x[k - 1].x + 0.3 * R; /* deep overlap, beyond the table */
        b->a[k].r = R;
        b->x[k].T = 300.0 + 600.0 * uniform(&seed);
        b->a[k].inv_c = INV_C;
        b->kg[k] = 0.05 + 0.1 * uniform(&seed);
        b->a[k].type = 1 + (k % 2);
        b->a[k].tag = N - k; /* IDs not in index order */
    }
}

static int build_list(bfb_pair_list *list, const bed *b, double reach_extra, double skin)
{
    bfb_pair_list_init(list);
    return bfb_pair_list_build(list, &b->x[0].x, 4, &b->a[0].r, 4, N, N, reach_extra, skin);
}

/* Several sizes: the tables per size pair, built on first use (as the fix's pgpTable). */
typedef struct {
    bfb_heat_pgp_table tables[4];
    int n, lookups;
} table_set;

static const bfb_heat_pgp_table *lookup(void *context, double ri, double rj)
{
    table_set *set = context;
    const double rb = fmax(ri, rj), rs = fmin(ri, rj);
    ++set->lookups;
    for (int k = 0; k < set->n; ++k)
        if (set->tables[k].ri == rb && set->tables[k].rj == rs) return &set->tables[k];
    const bfb_heat_lens lens = {0.2, 1e-4};
    if (set->n == 4 || !bfb_heat_pgp_table_build(&set->tables[set->n], rb, rs, &lens, 1e-10)) return NULL;
    return &set->tables[set->n++];
}

/* Two sizes (r and 0.8 r): lens integrals from the tables per size pair, looked up once per
 * change of size pair, against bfb_heat_pair's closed form. */
static void test_several_sizes(void)
{
    static bed b;
    static bfb_heat_sums sums[N], reference[N];
    make_bed(&b, 5u, 0.3);
    for (int k = 0; k < N; k += 3) b.a[k].r = 0.8 * R;
    const bfb_heat_state *x = b.x;
    const bfb_heat_atom *a = b.a;
    const bfb_heat_lens lens = {0.2, 1e-4};
    double factor[9];
    for (int k = 0; k < 9; ++k) factor[k] = bfb_heat_contact_factor(10.0, 10.0);
    table_set set = {.n = 0, .lookups = 0};
    const bfb_heat_pairs_model m = {1, 1, 1, BFB_HEAT_CONTACT_PAPER, factor, 3, lens, 5e-8, 0, NULL, lookup, &set,
                                    0.0, 0.0, 0.0, 1};
    const bfb_heat_particles particles = {b.x, b.a, b.kg};
    bfb_pair_list list;
    BFB_CHECK(build_list(&list, &b, 0.4, 0.0) == 0);
    memset(sums, 0, sizeof sums);
    memset(reference, 0, sizeof reference);
    bfb_heat_pairs_sum(&m, &particles, list.pairs, list.n_local_pairs, 0, sums);
    const bfb_heat_pair_model pm = {1, BFB_HEAT_CONTACT_PAPER, 1, lens, 1};
    for (int p = 0; p < list.n_local_pairs; ++p) {
        const int i = list.pairs[p].i, j = list.pairs[p].j;
        const double dx = x[i].x - x[j].x, dy = x[i].y - x[j].y, dz = x[i].z - x[j].z;
        const bfb_heat_particle pi = {a[i].r, x[i].T, 10.0, b.kg[i], 1.0 / a[i].inv_c};
        const bfb_heat_particle pj = {a[j].r, x[j].T, 10.0, b.kg[j], 1.0 / a[j].inv_c};
        bfb_heat_pair_flux q;
        bfb_heat_pair(&pm, &pi, &pj, sqrt(dx * dx + dy * dy + dz * dz), 5e-8, &q);
        reference[i].pgp += q.q_pgp;
        reference[j].pgp -= q.q_pgp;
        reference[i].pp += q.q_pp;
        reference[j].pp -= q.q_pp;
    }
    double worst = 0.0, scale = 0.0;
    for (int i = 0; i < N; ++i) {
        worst = fmax(worst, fabs(sums[i].pp + sums[i].pgp - reference[i].pp - reference[i].pgp));
        scale = fmax(scale, fabs(reference[i].pp + reference[i].pgp));
    }
    printf("two sizes: %d tables, %d lookups for %d pairs, max |q - bfb_heat_pair| / max|q| %.2e\n", set.n,
           set.lookups, list.n_local_pairs, worst / scale);
    BFB_CHECK(set.n == 3); /* (r, r), (r, 0.8 r), (0.8 r, 0.8 r) */
    BFB_CHECK(set.lookups < list.n_local_pairs);
    BFB_CHECK(worst <= 1e-9 * scale);
    for (int k = 0; k < set.n; ++k) bfb_heat_pgp_table_free(&set.tables[k]);
    bfb_pair_list_free(&list);
}

static int same(double a, double b) { return a == b || (a != a && b != b); }

/* uniform: tell the kernel the bed has one radius and one 1/(m c_p) (its fast path) */
static void run(const bfb_heat_pairs_model *m, const bfb_heat_particles *particles, const bfb_pair_list *list,
                int simd, int uniform, bfb_heat_sums *sums)
{
    bfb_heat_pairs_model model = *m;
    model.simd = simd;
    model.uniform_r = uniform ? R : 0.0;
    model.uniform_inv_c = uniform ? INV_C : 0.0;
    memset(sums, 0, sizeof(bfb_heat_sums) * N);
    bfb_heat_pairs_sum(&model, particles, list->pairs, list->n_local_pairs, 0, sums);
}

/* kg_atom: the gas conductivity per particle (else the constant 0.1 W/(m K)); two_sizes:
 * every third particle 0.8 R (conduction only: the lens tables are per size pair).  The
 * scalar loop, the four-pair loop told the bed is uniform (where it is) and the four-pair
 * loop reading every particle's radius and mass must agree bit for bit. */
static void test_against_pair_kernel_and_simd(int cond, int pgp, int exact, double h, int mode, double jitter,
                                              double k_type2, int kg_atom, int two_sizes)
{
    static bed b;
    static bfb_heat_sums scalar[N], simd[N], simd_general[N], reference[N];
    make_bed(&b, 7u + (unsigned)(cond + 2 * pgp), jitter);
    if (two_sizes)
        for (int k = 0; k < N; k += 3) b.a[k].r = 0.8 * R;
    const bfb_heat_state *x = b.x;
    const bfb_heat_atom *a = b.a;
    const double kg_constant = 0.1; /* W/(m K) */
    const bfb_heat_lens lens = {0.2, 1e-4};
    bfb_heat_pgp_table table;
    BFB_CHECK(bfb_heat_pgp_table_build(&table, R, R, &lens, 1e-10));
    const double k[3] = {0.0, 10.0, k_type2}; /* W/(m K); k_type2 10: one factor for all pairs */
    double factor[9];
    for (int s = 0; s < 3; ++s)
        for (int t = 0; t < 3; ++t) factor[s * 3 + t] = bfb_heat_contact_factor(k[s], k[t]);
    const bfb_heat_pairs_model m = {cond, pgp, exact, mode, factor, 3, lens, h, 0, &table, NULL, NULL,
                                    kg_constant, 0.0, 0.0, 1};
    const bfb_heat_particles particles = {b.x, b.a, kg_atom ? b.kg : NULL};
    bfb_pair_list list;
    BFB_CHECK(build_list(&list, &b, pgp ? 0.4 : 0.0, 1e-5) == 0);
    run(&m, &particles, &list, 0, !two_sizes, scalar);
    run(&m, &particles, &list, 1, !two_sizes, simd);
    run(&m, &particles, &list, 1, 0, simd_general);

    /* reference: bfb_heat_pair (closed-form lens) for every listed pair */
    memset(reference, 0, sizeof reference);
    const bfb_heat_pair_model pm = {cond, mode, pgp, lens, exact};
    int in_reach = 0, touching = 0, deep = 0, unequal = 0;
    for (int p = 0; p < list.n_local_pairs; ++p) {
        const int i = list.pairs[p].i, j = list.pairs[p].j;
        const double dx = x[i].x - x[j].x, dy = x[i].y - x[j].y, dz = x[i].z - x[j].z;
        const double l = sqrt(dx * dx + dy * dy + dz * dz), contact = a[i].r + a[j].r;
        if (!(l < (pgp ? bfb_heat_pgp_range(R, R, &lens) : contact))) continue;
        ++in_reach;
        touching += l < contact;
        deep += l < contact - 0.1 * R;
        unequal += l < contact && a[i].r != a[j].r;
        const double kg_i = kg_atom ? b.kg[i] : kg_constant, kg_j = kg_atom ? b.kg[j] : kg_constant;
        const bfb_heat_particle pi = {a[i].r, x[i].T, k[a[i].type], kg_i, 1.0 / a[i].inv_c};
        const bfb_heat_particle pj = {a[j].r, x[j].T, k[a[j].type], kg_j, 1.0 / a[j].inv_c};
        bfb_heat_pair_flux q;
        bfb_heat_pair(&pm, &pi, &pj, l, h, &q);
        reference[i].pp += q.q_pp;
        reference[j].pp -= q.q_pp;
        reference[i].pgp += q.q_pgp;
        reference[j].pgp -= q.q_pgp;
        reference[i].contacts += q.touching;
        reference[j].contacts += q.touching;
    }
    int identical = 1, contacts_equal = 1;
    double worst = 0.0, scale = 0.0, sum_pp = 0.0, sum_pgp = 0.0, abs_sum = 0.0;
    for (int i = 0; i < N; ++i) {
        identical &= same(scalar[i].pp, simd[i].pp) && same(scalar[i].pgp, simd[i].pgp)
                     && scalar[i].contacts == simd[i].contacts;
        identical &= same(scalar[i].pp, simd_general[i].pp) && same(scalar[i].pgp, simd_general[i].pgp)
                     && scalar[i].contacts == simd_general[i].contacts;
        contacts_equal &= scalar[i].contacts == reference[i].contacts;
        const double got = scalar[i].pp + scalar[i].pgp, want = reference[i].pp + reference[i].pgp;
        worst = fmax(worst, fabs(got - want));
        scale = fmax(scale, fabs(want));
        sum_pp += scalar[i].pp;
        sum_pgp += scalar[i].pgp;
        abs_sum += fabs(scalar[i].pp) + fabs(scalar[i].pgp);
    }
    printf("cond %d pgp %d exact %d h %g mode %d k2 %g kg_atom %d sizes %d: %d pairs in reach (%d touching, %d deep, "
           "%d of unequal sizes), simd bit-identical %d (available %d), max |q - bfb_heat_pair| / max|q| %.2e, "
           "sum q / sum |q| %.1e\n",
           cond, pgp, exact, h, mode, k_type2, kg_atom, two_sizes ? 2 : 1, in_reach, touching, deep, unequal,
           identical, bfb_heat_pairs_simd_available(), worst / scale, fabs(sum_pp + sum_pgp) / abs_sum);
    BFB_CHECK(in_reach > 1000 && touching > 100 && (deep > 0 || jitter < 0.0));
    BFB_CHECK(jitter > 0.0 || touching > 0.95 * in_reach);
    BFB_CHECK(!two_sizes || unequal > 100);
    BFB_CHECK(identical);
    BFB_CHECK(contacts_equal);
    BFB_CHECK(worst <= 1e-9 * scale); /* the table is within 1e-10 of the closed form */
    BFB_CHECK(fabs(sum_pp + sum_pgp) <= 1e-13 * abs_sum);
    bfb_pair_list_free(&list);
    bfb_heat_pgp_table_free(&table);
}

/* A pair across ranks: the rank holding i and the rank holding j each evaluate it from
 * their side (across = 1); the two fluxes must be exact negatives. */
static void test_across_ranks(void)
{
    static bed b;
    make_bed(&b, 11u, 0.3);
    const bfb_heat_lens lens = {0.2, 1e-4};
    double factor[9];
    for (int k = 0; k < 9; ++k) factor[k] = bfb_heat_contact_factor(10.0, 10.0 + k);
    const bfb_heat_pairs_model m = {1, 1, 1, BFB_HEAT_CONTACT_PAPER, factor, 3, lens, 1e-6, 0, NULL, NULL, NULL,
                                    0.0, 0.0, 0.0, 1};
    const bfb_heat_particles particles = {b.x, b.a, b.kg};
    bfb_pair_list list;
    BFB_CHECK(build_list(&list, &b, 0.4, 0.0) == 0);
    int opposite = 1, counted = 0;
    for (int p = 0; p < list.n_local_pairs && p < 2000; ++p) {
        bfb_pair forward = list.pairs[p], backward = {forward.j, forward.i};
        bfb_heat_sums s[N];
        s[forward.i] = (bfb_heat_sums){0, 0, 0, 0};
        s[forward.j] = (bfb_heat_sums){0, 0, 0, 0};
        bfb_heat_pairs_sum(&m, &particles, &forward, 1, 1, s);
        bfb_heat_pairs_sum(&m, &particles, &backward, 1, 1, s);
        opposite &= s[forward.i].pp == -s[forward.j].pp && s[forward.i].pgp == -s[forward.j].pgp
                    && s[forward.i].contacts == s[forward.j].contacts;
        counted += s[forward.i].pgp != 0.0;
    }
    printf("across ranks: %d pairs with a lens flux, each side the exact negative of the other: %d\n", counted, opposite);
    BFB_CHECK(opposite && counted > 100);
    bfb_pair_list_free(&list);
}

int main(void)
{
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW); /* as OpenFOAM's FOAM_SIGFPE */
    /* every 1 (h = dt), every 1000 (phi beyond its series), the LIGGGHTS contact length */
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.3, 20.0, 1, 0);
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.3, 10.0, 1, 0);
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.3, 10.0, 0, 0); /* uniform */
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-5, BFB_HEAT_CONTACT_PAPER, 0.3, 20.0, 1, 0);
    /* uniform with one k_g: every 1 is within the bound that spares the series' range
     * check (above), every 1000 is not */
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-5, BFB_HEAT_CONTACT_PAPER, 0.3, 10.0, 0, 0);
    test_against_pair_kernel_and_simd(1, 0, 1, 5e-8, BFB_HEAT_CONTACT_LIGGGHTS, 0.3, 20.0, 0, 0);
    test_against_pair_kernel_and_simd(1, 0, 1, 5e-8, BFB_HEAT_CONTACT_LIGGGHTS, 0.3, 10.0, 0, 0);
    test_against_pair_kernel_and_simd(1, 0, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.3, 10.0, 0, 1); /* two sizes */
    test_against_pair_kernel_and_simd(0, 1, 0, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.3, 20.0, 0, 0);
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.05, 10.0, 0, 0); /* dense: all touching */
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 0.05, 10.0, 1, 0);
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, -2e-4, 10.0, 0, 0); /* packed */
    test_against_pair_kernel_and_simd(1, 1, 1, 5e-8, BFB_HEAT_CONTACT_PAPER, 2e-4, 10.0, 0, 0); /* touching, just */
    test_several_sizes();
    test_across_ranks();
    return bfb_check_summary("testHeatPairs");
}
