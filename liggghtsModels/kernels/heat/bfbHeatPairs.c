#include "bfbHeatPairs.h"

#include "bfbPhi.h"

#include <math.h>
#include <stddef.h>

#define BFB_INLINE static inline __attribute__((always_inline))

typedef struct {
    const bfb_heat_pgp_table *table;
    double ri, rj; /* the size pair it is for */
} table_cache;

/* One pair: its fluxes into the first atom in evaluation order (i, or with 'across' the
 * lower ID), or 0 if it is beyond reach.  The operations and their order are those of
 * the four-pair path below: change both together. */
BFB_INLINE int pair_flux(const bfb_heat_pairs_model *m, int cond, int pgp, int across, const bfb_heat_particles *P,
                         int i, int j, table_cache *cache, double *q_pp, double *q_pgp, int *touching, int *i_first)
{
    const bfb_heat_state *xi = P->state + i, *xj = P->state + j;
    const bfb_heat_atom *ai = P->atom + i, *aj = P->atom + j;
    const double dx = xi->x - xj->x, dy = xi->y - xj->y, dz = xi->z - xj->z;
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double contact = ai->r + aj->r;
    const double reach = pgp ? contact + 2.0 * m->lens.lens * (ai->r > aj->r ? ai->r : aj->r) : contact;
    if (!(rsq < reach * reach)) return 0;
    const int first = across ? ai->tag < aj->tag : 1;
    const int f = first ? i : j, s = first ? j : i;
    const bfb_heat_atom *af = P->atom + f, *as = P->atom + s;
    const double l = sqrt(rsq);
    const int t = rsq < contact * contact;
    double h_pp = 0.0, h_pgp = 0.0; /* conductances, W/K */
    if (cond && t)
        h_pp = bfb_heat_contact_conductance_rc_inline(m->contact_factor[af->type * m->ntypes1 + as->type],
                                                      bfb_heat_contact_radius_rsq_inline(af->r, as->r, l, rsq),
                                                      m->contact_mode);
    if (pgp) {
        const bfb_heat_pgp_table *table = m->table;
        if (!table && m->lookup) {
            if (ai->r != cache->ri || aj->r != cache->rj) {
                cache->table = m->lookup(m->lookup_context, ai->r, aj->r);
                cache->ri = ai->r;
                cache->rj = aj->r;
            }
            table = cache->table;
        }
        const double I = table ? bfb_heat_pgp_table_w_inline(table, rsq - table->sum_sq, l)
                               : bfb_heat_pgp_integral(af->r, as->r, l, &m->lens);
        const double kf = P->kg ? P->kg[f] : m->kg, ks = P->kg ? P->kg[s] : m->kg;
        h_pgp = 0.5 * (kf + ks) * I;
    }
    const double phi = m->exact ? bfb_phi((h_pp + h_pgp) * ((af->inv_c + as->inv_c) * m->h)) : 1.0;
    const double phi_dT = phi * (P->state[s].T - P->state[f].T);
    *q_pp = h_pp * phi_dT;
    *q_pgp = h_pgp * phi_dT;
    *touching = t;
    *i_first = first;
    return 1;
}

/* The scalar loop; i's sums stay in registers while a run of its pairs lasts. */
BFB_INLINE void sum_scalar(const bfb_heat_pairs_model *m, int cond, int pgp, int across, const bfb_heat_particles *P,
                           const bfb_pair *pairs, int n, bfb_heat_sums *sums)
{
    table_cache cache = {NULL, -1.0, -1.0};
    int current = -1;
    double sum_pp = 0.0, sum_pgp = 0.0, sum_contacts = 0.0;
    for (int p = 0; p < n; ++p) {
        const int i = pairs[p].i, j = pairs[p].j;
        if (i != current) {
            if (current >= 0) {
                sums[current].pp = sum_pp;
                sums[current].pgp = sum_pgp;
                sums[current].contacts = sum_contacts;
            }
            current = i;
            sum_pp = sums[i].pp;
            sum_pgp = sums[i].pgp;
            sum_contacts = sums[i].contacts;
        }
        if (m->group_only && (P->atom[i].type | P->atom[j].type) < 0) continue; /* either not in the group */
        double q_pp, q_pgp;
        int touching, first;
        if (!pair_flux(m, cond, pgp, across, P, i, j, &cache, &q_pp, &q_pgp, &touching, &first)) continue;
        if (across) {
            const double sign = first ? 1.0 : -1.0;
            if (cond) sum_pp += sign * q_pp;
            if (pgp) sum_pgp += sign * q_pgp;
            if (touching) sum_contacts += 1.0;
        } else {
            if (cond) {
                sum_pp += q_pp;
                sums[j].pp -= q_pp;
            }
            if (pgp) {
                sum_pgp += q_pgp;
                sums[j].pgp -= q_pgp;
            }
            if (touching) {
                sum_contacts += 1.0;
                sums[j].contacts += 1.0;
            }
        }
    }
    if (current >= 0) {
        sums[current].pp = sum_pp;
        sums[current].pgp = sum_pgp;
        sums[current].contacts = sum_contacts;
    }
}

static void sum_scalar_dispatch(const bfb_heat_pairs_model *m, int across, const bfb_heat_particles *P,
                                const bfb_pair *pairs, int n, bfb_heat_sums *sums)
{
    /* one compiled loop per mode combination */
    const int cond = m->conduction != 0, pgp = m->pgp != 0;
    if (across) {
        if (cond && pgp) sum_scalar(m, 1, 1, 1, P, pairs, n, sums);
        else if (cond) sum_scalar(m, 1, 0, 1, P, pairs, n, sums);
        else if (pgp) sum_scalar(m, 0, 1, 1, P, pairs, n, sums);
    } else {
        if (cond && pgp) sum_scalar(m, 1, 1, 0, P, pairs, n, sums);
        else if (cond) sum_scalar(m, 1, 0, 0, P, pairs, n, sums);
        else if (pgp) sum_scalar(m, 0, 1, 0, P, pairs, n, sums);
    }
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define BFB_HEAT_PAIRS_AVX2 1

/* The 4 x 4 transpose: rows a..d (one atom's or one cell's four numbers each) into
 * columns (one number of the four). */
__attribute__((target("avx2"))) static inline void transpose4(__m256d a, __m256d b, __m256d c, __m256d d, __m256d *c0,
                                                              __m256d *c1, __m256d *c2, __m256d *c3)
{
    const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
    const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
    *c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
    *c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
    *c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
    *c3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

#define BFB_AVX2 __attribute__((target("avx2")))

/* Four pairs' differences of their per-step records, i's less j's: (dx, dy, dz, T_i - T_j)
 * as one 32-byte subtraction per pair, transposed once into four vectors (fewer
 * instructions than transposing both sides' records and subtracting).  'oi', 'oj': the
 * atoms' byte offsets, 32 per index, the same in the sums (computed once per lane: they
 * are integer work on the ports the vectors use).  Unaligned loads: the caller's records
 * need no particular alignment (the fix's are 64-byte aligned, where these cost the same
 * as aligned ones). */
typedef struct {
    __m256d dx, dy, dz, dT;
} diff4;

BFB_AVX2 static inline void load_differences4(const bfb_heat_state *s, const size_t oi[4], const size_t oj[4], diff4 *out)
{
    const char *base = (const char *)s;
    __m256d d[4];
    for (int k = 0; k < 4; ++k)
        d[k] = _mm256_sub_pd(_mm256_loadu_pd((const double *)(base + oi[k])), _mm256_loadu_pd((const double *)(base + oj[k])));
    transpose4(d[0], d[1], d[2], d[3], &out->dx, &out->dy, &out->dz, &out->dT);
}

typedef struct {
    __m256d r, inv_c;
    __m128i type;
} atom4;

BFB_AVX2 static inline void load_atom4(const bfb_heat_atom *a, int a0, int a1, int a2, int a3, atom4 *out)
{
    __m256d ids, unused;
    transpose4(_mm256_loadu_pd(&a[a0].r), _mm256_loadu_pd(&a[a1].r), _mm256_loadu_pd(&a[a2].r),
               _mm256_loadu_pd(&a[a3].r), &out->r, &out->inv_c, &ids, &unused);
    /* the low 32 bits of each 64-bit lane: the type (the tag is the high half) */
    out->type = _mm256_castsi256_si128(
        _mm256_permutevar8x32_epi32(_mm256_castpd_si256(ids), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

/* A cell's polynomial at v: t = (v - centre)/half-width, then a0 + a1 t + ... + a7 t^7 by
 * Estrin's scheme, as bfb_heat_pgp_table_integral_inline. */
BFB_AVX2 static inline __m256d cell_polynomial(__m256d v, __m256d centre, __m256d inv_half_width, __m256d a0, __m256d a1,
                                               __m256d a2, __m256d a3, __m256d a4, __m256d a5, __m256d a6, __m256d a7)
{
    const __m256d u = _mm256_mul_pd(_mm256_sub_pd(v, centre), inv_half_width);
    const __m256d u2 = _mm256_mul_pd(u, u), u4 = _mm256_mul_pd(u2, u2);
    const __m256d p01 = _mm256_add_pd(a0, _mm256_mul_pd(a1, u)), p23 = _mm256_add_pd(a2, _mm256_mul_pd(a3, u));
    const __m256d p45 = _mm256_add_pd(a4, _mm256_mul_pd(a5, u)), p67 = _mm256_add_pd(a6, _mm256_mul_pd(a7, u));
    return _mm256_add_pd(_mm256_add_pd(p01, _mm256_mul_pd(p23, u2)), _mm256_mul_pd(_mm256_add_pd(p45, _mm256_mul_pd(p67, u2)), u4));
}

/* The four-pair loop, compiled once per mode combination and per kind of bed: 'uniform'
 * (one radius, one 1/(m c_p), one conductivity factor: the radii, masses and types are
 * constants, and only the per-step records are read) or not (they are read per lane).
 * All atoms in the group, local pairs; pgp only with one size class (m->table).  Returns
 * how many pairs it did (a multiple of 4); the caller does the rest.  The lanes repeat
 * pair_flux's operations in its order; the rare lanes that leave its common path (phi
 * beyond the series, an overlap deeper than the table) are finished by the scalar
 * functions themselves. */
BFB_AVX2 BFB_INLINE int sum_avx2_body(const bfb_heat_pairs_model *m, const bfb_heat_particles *P,
                                      const bfb_pair *pairs, int n, bfb_heat_sums *sums, int uniform_factor,
                                      const int cond, const int pgp, const int uniform)
{
    _Static_assert(sizeof(bfb_heat_state) == 32 && sizeof(bfb_heat_atom) == 32 && offsetof(bfb_heat_atom, type) == 16,
                   "the record layouts the loads read");
    _Static_assert(sizeof(bfb_heat_sums) == sizeof(bfb_heat_state) && offsetof(bfb_heat_sums, contacts) == 16,
                   "the sums' row, at the records' offsets");
    const bfb_heat_pgp_table *t = m->table;
    const bfb_heat_state *const state = P->state;
    const bfb_heat_atom *const atom = P->atom;
    const double *const kg = P->kg;
    const __m256d factor_all = _mm256_set1_pd(m->contact_factor[m->ntypes1 + 1]);
    const __m256d reach_extra = _mm256_set1_pd(2.0 * m->lens.lens), zero = _mm256_setzero_pd();
    const __m256d four = _mm256_set1_pd(4.0), pi = _mm256_set1_pd(3.14159265358979323846);
    const __m256d half = _mm256_set1_pd(0.5), quarter = _mm256_set1_pd(0.25), h = _mm256_set1_pd(m->h);
    const __m256d one = _mm256_set1_pd(1.0);
    /* bfb_phi_series (bfbPhi.h): its coefficients, evaluated in its order */
    const __m256d c1 = _mm256_set1_pd(BFB_PHI_C1), c2 = _mm256_set1_pd(BFB_PHI_C2), c3 = _mm256_set1_pd(BFB_PHI_C3);
    const __m256d limit = _mm256_set1_pd(BFB_PHI_SERIES_LIMIT);
    const __m256d flip = _mm256_setr_pd(-0.0, -0.0, 0.0, 0.0); /* j receives -q, and the contact */
    /* the constants of a uniform bed, computed as pair_flux computes them per pair */
    const double r_one = m->uniform_r, contact_one = r_one + r_one;
    const double reach_one = pgp ? contact_one + 2.0 * m->lens.lens * r_one : contact_one;
    const __m256d r_u = _mm256_set1_pd(r_one), r_sq_u = _mm256_set1_pd(r_one * r_one);
    const __m256d contact_u = _mm256_set1_pd(contact_one);
    const __m256d contact_sq_u = _mm256_set1_pd(contact_one * contact_one);
    const __m256d reach_sq_u = _mm256_set1_pd(reach_one * reach_one);
    const __m256d lambda_u = _mm256_set1_pd((m->uniform_inv_c + m->uniform_inv_c) * m->h);
    const __m256d kg_half_u = _mm256_set1_pd(0.5 * (m->kg + m->kg));
    /* pgp: the table's home cell (bfb_heat_pgp_table) and the overlap term's slope */
    __m256d home[BFB_PGP_TABLE_STRIDE], home_lo = zero, home_hi = zero, overlap_quarter = zero;
    for (int k = 0; k < BFB_PGP_TABLE_STRIDE; ++k) home[k] = pgp ? _mm256_set1_pd(t->home[k]) : zero;
    if (pgp) {
        home_lo = _mm256_set1_pd(t->home_lo);
        home_hi = _mm256_set1_pd(t->home_hi);
        overlap_quarter = _mm256_set1_pd(0.25 * t->overlap_slope); /* pi/(4 s), 1/m */
    }
    /* read once: the compiler cannot keep them across the sums' stores (they might alias) */
    const int exact = m->exact, liggghts_length = m->contact_mode == BFB_HEAT_CONTACT_LIGGGHTS;
    /* The exchange factor's series serves x = lambda H below BFB_PHI_SERIES_LIMIT (bfb_phi).
     * In a bed of one size, one material and one k_g, H is at most factor r (sqrt(pi) r for
     * LIGGGHTS's length) + k_g max_integral: when lambda times that is below the limit,
     * every lane's x is, and no lane needs the range check. */
    int phi_checked = 1;
    if (uniform && !kg) {
        const double length_max = liggghts_length ? sqrt(3.14159265358979323846) * r_one : r_one;
        const double h_max = (cond ? m->contact_factor[m->ntypes1 + 1] * length_max : 0.0)
                             + (pgp ? 0.5 * (m->kg + m->kg) * t->max_integral : 0.0);
        phi_checked = !((m->uniform_inv_c + m->uniform_inv_c) * m->h * h_max < BFB_PHI_SERIES_LIMIT);
    }
    const int done = n & ~3;
    for (int p = 0; p < done; p += 4) {
        const bfb_pair *q = pairs + p;
        diff4 D;
        size_t oi[4], oj[4]; /* bytes */
        for (int k = 0; k < 4; ++k) {
            oi[k] = (size_t)(unsigned)q[k].i * sizeof(bfb_heat_state);
            oj[k] = (size_t)(unsigned)q[k].j * sizeof(bfb_heat_state);
        }
        load_differences4(state, oi, oj, &D);
        const __m256d dx = D.dx, dy = D.dy, dz = D.dz;
        const __m256d rsq = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
        atom4 AA, BB;
        __m256d ri = r_u, rj = r_u, contact = contact_u, reach_sq = reach_sq_u;
        if (!uniform) {
            load_atom4(atom, q[0].i, q[1].i, q[2].i, q[3].i, &AA);
            load_atom4(atom, q[0].j, q[1].j, q[2].j, q[3].j, &BB);
            ri = AA.r;
            rj = BB.r;
            contact = _mm256_add_pd(ri, rj);
            const __m256d reach = pgp ? _mm256_add_pd(contact, _mm256_mul_pd(reach_extra, _mm256_max_pd(ri, rj))) : contact;
            reach_sq = _mm256_mul_pd(reach, reach);
        }
        const __m256d in = _mm256_cmp_pd(rsq, reach_sq, _CMP_LT_OQ);
        if (!_mm256_movemask_pd(in)) continue;
        /* the distance itself only for the contact radius of unequal spheres */
        const __m256d l = !uniform && cond ? _mm256_sqrt_pd(rsq) : zero;
        const __m256d touch = _mm256_and_pd(_mm256_cmp_pd(rsq, uniform ? contact_sq_u : _mm256_mul_pd(contact, contact), _CMP_LT_OQ), in);
        __m256d h_pp = zero, h_pgp = zero;
        if (cond && _mm256_movemask_pd(touch)) {
            /* bfb_heat_contact_radius_rsq_inline and bfb_heat_contact_conductance_rc_inline.
             * No lane may raise a floating-point exception (OpenFOAM traps them): where a
             * centre lies inside the other sphere (the scalar code returns min(a, b) before
             * dividing; l may be 0) divide by 1, and take no square root of a negative. */
            __m256d rc;
            if (uniform) {
                const __m256d rc2 = _mm256_mul_pd(quarter, _mm256_sub_pd(contact_sq_u, rsq));
                rc = _mm256_sqrt_pd(_mm256_max_pd(rc2, zero)); /* rc2 > 0 ? sqrt(rc2) : 0 */
                rc = _mm256_blendv_pd(rc, r_u, _mm256_cmp_pd(rsq, r_sq_u, _CMP_LT_OQ));
                rc = _mm256_and_pd(rc, touch);
            } else {
                const __m256d a = ri, b = rj;
                const __m256d num = _mm256_mul_pd(
                    _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(_mm256_add_pd(a, b), l), _mm256_sub_pd(_mm256_add_pd(l, a), b)),
                                  _mm256_add_pd(_mm256_sub_pd(l, a), b)),
                    _mm256_add_pd(_mm256_add_pd(l, a), b));
                /* equal radii: bfb_heat_contact_radius_rsq_inline's tests on rsq; else
                 * bfb_heat_contact_radius_inline's on l */
                const __m256d eq = _mm256_cmp_pd(a, b, _CMP_EQ_OQ);
                const __m256d inside = _mm256_blendv_pd(_mm256_cmp_pd(l, _mm256_max_pd(a, b), _CMP_LT_OQ),
                                                        _mm256_cmp_pd(rsq, _mm256_mul_pd(a, a), _CMP_LT_OQ), eq);
                const __m256d within = _mm256_blendv_pd(_mm256_cmp_pd(l, contact, _CMP_LT_OQ), touch, eq);
                const __m256d general = _mm256_div_pd(num, _mm256_blendv_pd(_mm256_mul_pd(_mm256_mul_pd(four, l), l), one, inside));
                const __m256d equal = _mm256_mul_pd(quarter, _mm256_sub_pd(_mm256_mul_pd(contact, contact), rsq));
                const __m256d rc2 = _mm256_blendv_pd(general, equal, eq);
                rc = _mm256_sqrt_pd(_mm256_max_pd(rc2, zero));
                rc = _mm256_blendv_pd(rc, _mm256_min_pd(a, b), inside);
                rc = _mm256_and_pd(rc, _mm256_and_pd(within, in));
            }
            const __m256d length = liggghts_length
                                       ? _mm256_sqrt_pd(_mm256_mul_pd(_mm256_mul_pd(pi, rc), rc))
                                       : rc;
            __m256d factor = factor_all;
            if (!uniform && !uniform_factor) {
                const __m128i pair_type = _mm_add_epi32(_mm_mullo_epi32(AA.type, _mm_set1_epi32(m->ntypes1)), BB.type);
                factor = _mm256_i32gather_pd(m->contact_factor, pair_type, 8);
            }
            /* factor 0 or R_c 0 (every lane not touching) give 0, as the scalar early
             * returns do */
            h_pp = _mm256_mul_pd(factor, length);
        }
        if (pgp) {
            /* bfb_heat_pgp_table_w_inline from w = rsq - (ri + rj)^2 */
            const __m256d w = _mm256_sub_pd(rsq, _mm256_set1_pd(t->sum_sq));
            const __m256d end = _mm256_and_pd(_mm256_cmp_pd(w, _mm256_set1_pd(t->w_end), _CMP_LT_OQ), in);
            /* A packed bed's pairs are all within a small fraction of s of contact, on either
             * side: in the table's home cell, whose numbers the loop holds. */
            const __m256d at_home = _mm256_and_pd(_mm256_cmp_pd(w, home_lo, _CMP_GE_OQ), _mm256_cmp_pd(w, home_hi, _CMP_LT_OQ));
            int fallback_bits = 0; /* lanes for the closed form */
            __m256d poly;
            if (!_mm256_movemask_pd(_mm256_andnot_pd(at_home, end))) {
                poly = cell_polynomial(w, home[0], home[1], home[2], home[3], home[4], home[5], home[6], home[7], home[8], home[9]);
            } else {
                const __m256d near = _mm256_and_pd(_mm256_cmp_pd(w, _mm256_set1_pd(t->w_lo), _CMP_GE_OQ),
                                                   _mm256_cmp_pd(w, _mm256_set1_pd(t->w_s), _CMP_LT_OQ));
                const __m256d open = _mm256_cmp_pd(w, _mm256_set1_pd(t->w_s), _CMP_GE_OQ);
                /* the near cells as bfb_heat_pgp_table_near_cell finds them, converted within
                 * int range in every lane (no invalid-conversion exception); lanes beyond
                 * the lens or in the other segments read cell 0, unused */
                const __m256d f = _mm256_mul_pd(_mm256_sub_pd(w, _mm256_set1_pd(t->w_lo)), _mm256_set1_pd(t->inv_h_near));
                const __m128i k_near = _mm_min_epi32(_mm256_cvttpd_epi32(_mm256_and_pd(_mm256_min_pd(f, _mm256_set1_pd(1e9)), near)),
                                                     _mm_set1_epi32(t->n_near - 1));
                __m256d v = w; /* the cell variable: w, or in the open gaps w/w_s */
                int cells[4];  /* offsets of the lanes' cells, doubles */
                const double *shared = NULL;
                if (!_mm256_movemask_pd(_mm256_andnot_pd(near, end))) {
                    /* every lane in the lens near contact: one cell is common still */
                    if (_mm_movemask_epi8(_mm_cmpeq_epi32(k_near, _mm_shuffle_epi32(k_near, 0))) == 0xffff)
                        shared = t->cell + _mm_cvtsi128_si32(k_near) * BFB_PGP_TABLE_STRIDE;
                    else
                        _mm_storeu_si128((__m128i *)cells, _mm_mullo_epi32(k_near, _mm_set1_epi32(BFB_PGP_TABLE_STRIDE)));
                } else {
                    fallback_bits = _mm256_movemask_pd(_mm256_andnot_pd(_mm256_or_pd(near, open), end));
                    const __m256d y = _mm256_mul_pd(w, _mm256_set1_pd(t->inv_w_s));
                    __m256i k_open = _mm256_sub_epi64(_mm256_srl_epi64(_mm256_castpd_si256(y), _mm_cvtsi32_si128(t->shift)),
                                                      _mm256_set1_epi64x(t->base));
                    const __m256i last = _mm256_set1_epi64x(t->n_open - 1);
                    k_open = _mm256_blendv_epi8(k_open, last, _mm256_cmpgt_epi64(k_open, last));
                    k_open = _mm256_blendv_epi8(k_open, _mm256_setzero_si256(), _mm256_cmpgt_epi64(_mm256_setzero_si256(), k_open));
                    k_open = _mm256_add_epi64(k_open, _mm256_set1_epi64x(t->n_near));
                    __m256i row = _mm256_blendv_epi8(_mm256_cvtepi32_epi64(k_near), k_open, _mm256_castpd_si256(open));
                    row = _mm256_and_si256(row, _mm256_castpd_si256(end));
                    /* the 64-bit cell numbers' low halves (below n_near + n_open), times the stride */
                    const __m128i row32 = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(row, _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
                    _mm_storeu_si128((__m128i *)cells, _mm_mullo_epi32(row32, _mm_set1_epi32(BFB_PGP_TABLE_STRIDE)));
                    v = _mm256_blendv_pd(w, y, open);
                }
                if (shared) {
                    poly = cell_polynomial(v, _mm256_broadcast_sd(shared), _mm256_broadcast_sd(shared + 1),
                                           _mm256_broadcast_sd(shared + 2), _mm256_broadcast_sd(shared + 3),
                                           _mm256_broadcast_sd(shared + 4), _mm256_broadcast_sd(shared + 5),
                                           _mm256_broadcast_sd(shared + 6), _mm256_broadcast_sd(shared + 7),
                                           _mm256_broadcast_sd(shared + 8), _mm256_broadcast_sd(shared + 9));
                } else {
                    /* each lane's cell: its ten numbers in three loads, transposed */
                    const double *c0p = t->cell + cells[0], *c1p = t->cell + cells[1];
                    const double *c2p = t->cell + cells[2], *c3p = t->cell + cells[3];
                    __m256d centre, inv_half_width, a0, a1, a2, a3, a4, a5;
                    transpose4(_mm256_loadu_pd(c0p), _mm256_loadu_pd(c1p), _mm256_loadu_pd(c2p), _mm256_loadu_pd(c3p),
                               &centre, &inv_half_width, &a0, &a1);
                    transpose4(_mm256_loadu_pd(c0p + 4), _mm256_loadu_pd(c1p + 4), _mm256_loadu_pd(c2p + 4),
                               _mm256_loadu_pd(c3p + 4), &a2, &a3, &a4, &a5);
                    const __m256d tail02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c0p + 8)), _mm_loadu_pd(c2p + 8), 1);
                    const __m256d tail13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c1p + 8)), _mm_loadu_pd(c3p + 8), 1);
                    poly = cell_polynomial(v, centre, inv_half_width, a0, a1, a2, a3, a4, a5, _mm256_unpacklo_pd(tail02, tail13),
                                           _mm256_unpackhi_pd(tail02, tail13));
                }
            }
            /* G (w_end - w) less the overlap term -(pi/(4 s)) min(w, 0) of equal spheres
             * (bfb_heat_pgp_table_overlap_term; the other lanes add 0) */
            __m256d integral = _mm256_add_pd(_mm256_mul_pd(poly, _mm256_sub_pd(_mm256_set1_pd(t->w_end), w)),
                                             _mm256_mul_pd(overlap_quarter, _mm256_min_pd(w, zero)));
            integral = _mm256_and_pd(integral, end);
            if (fallback_bits) {
                double integral_lane[4], rsq_lane[4];
                _mm256_storeu_pd(integral_lane, integral);
                _mm256_storeu_pd(rsq_lane, rsq);
                for (int k = 0; k < 4; ++k)
                    if (fallback_bits >> k & 1)
                        integral_lane[k] = bfb_heat_pgp_integral(t->ri, t->rj, sqrt(rsq_lane[k]), &t->lens);
                integral = _mm256_loadu_pd(integral_lane);
            }
            __m256d kg_half = kg_half_u;
            if (kg) {
                const __m256d kA = _mm256_setr_pd(kg[q[0].i], kg[q[1].i], kg[q[2].i], kg[q[3].i]);
                const __m256d kB = _mm256_setr_pd(kg[q[0].j], kg[q[1].j], kg[q[2].j], kg[q[3].j]);
                kg_half = _mm256_mul_pd(half, _mm256_add_pd(kA, kB));
            }
            h_pgp = _mm256_mul_pd(kg_half, integral);
        }
        __m256d phi = one;
        if (exact) {
            const __m256d lambda = uniform ? lambda_u : _mm256_mul_pd(_mm256_add_pd(AA.inv_c, BB.inv_c), h);
            const __m256d xx = _mm256_mul_pd(_mm256_add_pd(h_pp, h_pgp), lambda);
            phi = _mm256_add_pd(one, _mm256_mul_pd(xx, _mm256_add_pd(c1, _mm256_mul_pd(xx, _mm256_add_pd(c2, _mm256_mul_pd(xx, c3))))));
            int other = 0; /* lanes beyond the series */
            if (phi_checked) {
                const __m256d series = _mm256_and_pd(_mm256_cmp_pd(xx, limit, _CMP_LT_OQ), _mm256_cmp_pd(xx, zero, _CMP_GE_OQ));
                other = _mm256_movemask_pd(_mm256_andnot_pd(series, in));
            }
            if (other) {
                double x_lane[4], phi_lane[4];
                _mm256_storeu_pd(x_lane, xx);
                _mm256_storeu_pd(phi_lane, phi);
                for (int k = 0; k < 4; ++k)
                    if (other >> k & 1) phi_lane[k] = bfb_phi(x_lane[k]);
                phi = _mm256_loadu_pd(phi_lane);
            }
        }
        /* T_j - T_i = -(T_i - T_j) exactly: the sign bit flipped.  Lanes out of reach have
         * h = 0, so q = +-0: adding it changes no sum (no sum is ever -0). */
        const __m256d phi_dT = _mm256_mul_pd(phi, _mm256_xor_pd(D.dT, _mm256_set1_pd(-0.0)));
        const __m256d qpp = _mm256_mul_pd(h_pp, phi_dT), qpgp = _mm256_mul_pd(h_pgp, phi_dT);
        const __m256d touched = _mm256_and_pd(touch, one); /* 1 or 0 */
        /* Each lane's (q_pp, q_pgp, contacts, 0) is one row of the transpose: every atom's
         * sums are one 32-byte read-modify-write per lane (six scalar ones would cost more
         * stores).  No branch on the data: a mispredicted one would stall the overlap of
         * consecutive blocks.  The lanes in pair order, i before j, and j's flux subtracted
         * as the negated row added (a - q == a + (-q)): the same additions in the same
         * order as sum_scalar's, so bit-identical sums.  Modes that are off add zeros. */
        __m256d row[4];
        transpose4(cond ? qpp : zero, pgp ? qpgp : zero, touched, zero, &row[0], &row[1], &row[2], &row[3]);
        for (int k = 0; k < 4; ++k) {
            double *si = (double *)((char *)sums + oi[k]), *sj = (double *)((char *)sums + oj[k]);
            _mm256_storeu_pd(si, _mm256_add_pd(_mm256_loadu_pd(si), row[k]));
            _mm256_storeu_pd(sj, _mm256_add_pd(_mm256_loadu_pd(sj), _mm256_xor_pd(row[k], flip)));
        }
    }
    return done;
}

BFB_AVX2 static int sum_avx2(const bfb_heat_pairs_model *m, const bfb_heat_particles *P, const bfb_pair *pairs, int n,
                             bfb_heat_sums *sums)
{
    /* one conductivity factor for every type pair (one material): no lookup per lane */
    int uniform_factor = 1;
    for (int k = m->ntypes1 + 1; k < m->ntypes1 * m->ntypes1; ++k)
        if (k % m->ntypes1 && m->contact_factor[k] != m->contact_factor[m->ntypes1 + 1]) uniform_factor = 0;
    const int cond = m->conduction != 0, pgp = m->pgp != 0;
    const int uniform = m->uniform_r > 0.0 && m->uniform_inv_c > 0.0 && (uniform_factor || !cond);
    if (uniform) {
        if (cond && pgp) return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 1, 1, 1);
        if (cond) return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 1, 0, 1);
        return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 0, 1, 1);
    }
    if (cond && pgp) return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 1, 1, 0);
    if (cond) return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 1, 0, 0);
    return sum_avx2_body(m, P, pairs, n, sums, uniform_factor, 0, 1, 0);
}

#endif

int bfb_heat_pairs_simd_available(void)
{
#ifdef BFB_HEAT_PAIRS_AVX2
    return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
    return 0;
#endif
}

void bfb_heat_pairs_sum(const bfb_heat_pairs_model *model, const bfb_heat_particles *particles,
                        const bfb_pair *pairs, int n, int across, bfb_heat_sums *sums)
{
    if (n <= 0 || !(model->conduction || model->pgp)) return;
    int done = 0;
#ifdef BFB_HEAT_PAIRS_AVX2
    static int available = -1;
    if (available < 0) available = bfb_heat_pairs_simd_available();
    if (model->simd && available && !across && !model->group_only && (!model->pgp || (model->table && model->table->equal)))
        done = sum_avx2(model, particles, pairs, n, sums);
#endif
    sum_scalar_dispatch(model, across, particles, pairs + done, n - done, sums);
}
