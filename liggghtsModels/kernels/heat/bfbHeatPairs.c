#include "bfbHeatPairs.h"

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
BFB_INLINE int pair_flux(const bfb_heat_pairs_model *m, int cond, int pgp, int across, const bfb_heat_atom *ai,
                         const bfb_heat_atom *aj, table_cache *cache, double *q_pp, double *q_pgp, int *touching,
                         int *i_first)
{
    const double dx = ai->x - aj->x, dy = ai->y - aj->y, dz = ai->z - aj->z;
    const double rsq = dx * dx + dy * dy + dz * dz;
    const double contact = ai->r + aj->r;
    const double reach = pgp ? contact + 2.0 * m->lens.lens * (ai->r > aj->r ? ai->r : aj->r) : contact;
    if (!(rsq < reach * reach)) return 0;
    const int first = across ? ai->tag < aj->tag : 1;
    const bfb_heat_atom *f = first ? ai : aj, *s = first ? aj : ai;
    const double l = sqrt(rsq);
    const int t = l < contact;
    double h_pp = 0.0, h_pgp = 0.0; /* conductances, W/K */
    if (cond && t)
        h_pp = bfb_heat_contact_conductance_inline(m->contact_factor[f->type * m->ntypes1 + s->type], f->r, s->r, l,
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
        const double I = table ? bfb_heat_pgp_table_integral_inline(table, l) : bfb_heat_pgp_integral(f->r, s->r, l, &m->lens);
        h_pgp = 0.5 * (f->kg + s->kg) * I;
    }
    const double phi = m->exact ? bfb_heat_exchange_factor_inline((h_pp + h_pgp) * (f->inv_c + s->inv_c) * m->h) : 1.0;
    const double dT = s->T - f->T;
    *q_pp = h_pp * phi * dT;
    *q_pgp = h_pgp * phi * dT;
    *touching = t;
    *i_first = first;
    return 1;
}

/* The scalar loop; i's sums stay in registers while its pairs run (pairs grouped by i). */
BFB_INLINE void sum_scalar(const bfb_heat_pairs_model *m, int cond, int pgp, int across, const bfb_heat_atom *atoms,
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
        const bfb_heat_atom *ai = atoms + i, *aj = atoms + j;
        if (m->group_only && (ai->type | aj->type) < 0) continue; /* either not in the group */
        double q_pp, q_pgp;
        int touching, first;
        if (!pair_flux(m, cond, pgp, across, ai, aj, &cache, &q_pp, &q_pgp, &touching, &first)) continue;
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

static void sum_scalar_dispatch(const bfb_heat_pairs_model *m, int across, const bfb_heat_atom *atoms,
                                const bfb_pair *pairs, int n, bfb_heat_sums *sums)
{
    /* one compiled loop per mode combination */
    const int cond = m->conduction != 0, pgp = m->pgp != 0;
    if (across) {
        if (cond && pgp) sum_scalar(m, 1, 1, 1, atoms, pairs, n, sums);
        else if (cond) sum_scalar(m, 1, 0, 1, atoms, pairs, n, sums);
        else if (pgp) sum_scalar(m, 0, 1, 1, atoms, pairs, n, sums);
    } else {
        if (cond && pgp) sum_scalar(m, 1, 1, 0, atoms, pairs, n, sums);
        else if (cond) sum_scalar(m, 1, 0, 0, atoms, pairs, n, sums);
        else if (pgp) sum_scalar(m, 0, 1, 0, atoms, pairs, n, sums);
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

typedef struct {
    __m256d x, y, z, r, T, inv_c, kg;
    __m128i type;
} atoms4;

/* Four atoms' records: two 32-byte loads each (not eight gathers), transposed.  Unaligned
 * loads: the caller's records need no particular alignment (the fix's are 64-byte aligned,
 * where these cost the same as aligned ones). */
__attribute__((target("avx2"))) static inline void load4(const bfb_heat_atom *atoms, int a0, int a1, int a2, int a3,
                                                         atoms4 *out)
{
    const double *p0 = &atoms[a0].x, *p1 = &atoms[a1].x, *p2 = &atoms[a2].x, *p3 = &atoms[a3].x;
    transpose4(_mm256_loadu_pd(p0), _mm256_loadu_pd(p1), _mm256_loadu_pd(p2), _mm256_loadu_pd(p3), &out->x, &out->y,
               &out->z, &out->r);
    __m256d ids;
    transpose4(_mm256_loadu_pd(p0 + 4), _mm256_loadu_pd(p1 + 4), _mm256_loadu_pd(p2 + 4), _mm256_loadu_pd(p3 + 4),
               &out->T, &out->inv_c, &out->kg, &ids);
    /* the low 32 bits of each 64-bit lane: the type (the tag is the high half) */
    out->type = _mm256_castsi256_si128(
        _mm256_permutevar8x32_epi32(_mm256_castpd_si256(ids), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7)));
}

/* Four local pairs at a time, one size class (m->table, or no pgp), all atoms in the group.
 * Returns how many pairs it did (a multiple of 4); the caller does the rest.  The lanes
 * repeat pair_flux's operations in its order; the rare lanes that leave its common path
 * (phi beyond the series, an overlap deeper than the table) are finished by the scalar
 * functions themselves.  The sums are added lane by lane, in pair order, as sum_scalar
 * adds them. */
__attribute__((target("avx2"))) static int sum_avx2(const bfb_heat_pairs_model *m, const bfb_heat_atom *atoms,
                                                    const bfb_pair *pairs, int n, bfb_heat_sums *sums)
{
    _Static_assert(sizeof(bfb_heat_atom) == 64 && offsetof(bfb_heat_atom, type) == 56, "the record layout load4 reads");
    const int cond = m->conduction != 0, pgp = m->pgp != 0;
    const bfb_heat_pgp_table *t = m->table;
    /* one conductivity factor for every type pair (one material): no lookup per lane */
    int uniform_factor = 1;
    for (int k = m->ntypes1 + 1; k < m->ntypes1 * m->ntypes1; ++k)
        if (k % m->ntypes1 && m->contact_factor[k] != m->contact_factor[m->ntypes1 + 1]) uniform_factor = 0;
    const __m256d factor_all = _mm256_set1_pd(m->contact_factor[m->ntypes1 + 1]);
    const __m256d reach_extra = _mm256_set1_pd(2.0 * m->lens.lens), zero = _mm256_setzero_pd();
    const __m256d four = _mm256_set1_pd(4.0), pi = _mm256_set1_pd(3.14159265358979323846);
    const __m256d half = _mm256_set1_pd(0.5), h = _mm256_set1_pd(m->h), one = _mm256_set1_pd(1.0);
    const __m256d s1 = _mm256_set1_pd(-0.5), s2 = _mm256_set1_pd(1.0 / 6.0), s3 = _mm256_set1_pd(1.0 / 24.0);
    const __m256d limit = _mm256_set1_pd(1e-3);
    const int done = n & ~3;
    for (int p = 0; p < done; p += 4) {
        const bfb_pair *q = pairs + p;
        atoms4 A, B;
        load4(atoms, q[0].i, q[1].i, q[2].i, q[3].i, &A);
        load4(atoms, q[0].j, q[1].j, q[2].j, q[3].j, &B);
        const __m256d ri = A.r, rj = B.r;
        const __m256d dx = _mm256_sub_pd(A.x, B.x), dy = _mm256_sub_pd(A.y, B.y), dz = _mm256_sub_pd(A.z, B.z);
        const __m256d rsq = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
        const __m256d contact = _mm256_add_pd(ri, rj);
        const __m256d reach = pgp ? _mm256_add_pd(contact, _mm256_mul_pd(reach_extra, _mm256_max_pd(ri, rj))) : contact;
        const __m256d in = _mm256_cmp_pd(rsq, _mm256_mul_pd(reach, reach), _CMP_LT_OQ);
        const int in_bits = _mm256_movemask_pd(in);
        if (!in_bits) continue;
        const __m256d l = _mm256_sqrt_pd(rsq);
        const __m256d touch = _mm256_and_pd(_mm256_cmp_pd(l, contact, _CMP_LT_OQ), in);
        const int touch_bits = _mm256_movemask_pd(touch);
        __m256d h_pp = zero, h_pgp = zero;
        if (cond && touch_bits) {
            /* bfb_heat_contact_radius_inline and bfb_heat_contact_conductance_inline */
            const __m256d a = ri, b = rj;
            const __m256d num = _mm256_mul_pd(
                _mm256_mul_pd(_mm256_mul_pd(_mm256_sub_pd(_mm256_add_pd(a, b), l), _mm256_sub_pd(_mm256_add_pd(l, a), b)),
                              _mm256_add_pd(_mm256_sub_pd(l, a), b)),
                _mm256_add_pd(_mm256_add_pd(l, a), b));
            /* No lane may raise a floating-point exception (OpenFOAM traps them): where a
             * centre lies inside the other sphere (the scalar code returns min(a, b) before
             * dividing; l may be 0) divide by 1, and take no square root of a negative. */
            const __m256d inside = _mm256_cmp_pd(l, _mm256_max_pd(a, b), _CMP_LT_OQ);
            const __m256d rc2 = _mm256_div_pd(num, _mm256_blendv_pd(_mm256_mul_pd(_mm256_mul_pd(four, l), l), one, inside));
            __m256d rc = _mm256_sqrt_pd(_mm256_max_pd(rc2, zero)); /* rc2 > 0 ? sqrt(rc2) : 0 */
            rc = _mm256_blendv_pd(rc, _mm256_min_pd(a, b), inside);
            rc = _mm256_and_pd(rc, touch);
            const __m256d length = m->contact_mode == BFB_HEAT_CONTACT_LIGGGHTS
                                       ? _mm256_sqrt_pd(_mm256_mul_pd(_mm256_mul_pd(pi, rc), rc))
                                       : rc;
            __m256d factor = factor_all;
            if (!uniform_factor) {
                const __m128i pair_type = _mm_add_epi32(_mm_mullo_epi32(A.type, _mm_set1_epi32(m->ntypes1)), B.type);
                factor = _mm256_i32gather_pd(m->contact_factor, pair_type, 8);
            }
            /* factor 0 or R_c 0 give 0, as the scalar early returns do */
            h_pp = _mm256_and_pd(_mm256_mul_pd(factor, length), touch);
        }
        int fallback_bits = 0;
        __m256d integral = zero;
        if (pgp) {
            const __m256d x = _mm256_sub_pd(l, _mm256_set1_pd(t->sum));
            const __m256d end = _mm256_and_pd(_mm256_cmp_pd(l, _mm256_set1_pd(t->l_end), _CMP_LT_OQ), in);
            const __m256d r3 = _mm256_cmp_pd(x, _mm256_set1_pd(t->s), _CMP_GE_OQ);
            const __m256d r2 = _mm256_andnot_pd(r3, _mm256_cmp_pd(x, zero, _CMP_GE_OQ));
            const __m256d r1 = _mm256_andnot_pd(_mm256_or_pd(r3, r2), _mm256_cmp_pd(x, _mm256_set1_pd(t->x_lo), _CMP_GE_OQ));
            fallback_bits = _mm256_movemask_pd(_mm256_andnot_pd(_mm256_or_pd(_mm256_or_pd(r1, r2), r3), end));
            /* the cell of each segment, as bfb_heat_pgp_table_integral_inline finds it */
            const __m256d y = _mm256_mul_pd(x, _mm256_set1_pd(t->inv_s));
            __m256i k3 = _mm256_sub_epi64(_mm256_srl_epi64(_mm256_castpd_si256(y), _mm_cvtsi32_si128(t->shift)),
                                          _mm256_set1_epi64x(t->base));
            const __m256i n3 = _mm256_set1_epi64x(t->n3 - 1);
            k3 = _mm256_blendv_epi8(k3, n3, _mm256_cmpgt_epi64(k3, n3));
            k3 = _mm256_blendv_epi8(k3, _mm256_setzero_si256(), _mm256_cmpgt_epi64(_mm256_setzero_si256(), k3));
            k3 = _mm256_add_epi64(k3, _mm256_set1_epi64x(t->n1 + t->n2));
            /* converted within int range in every lane (no invalid-conversion exception) */
            const __m256d big = _mm256_set1_pd(1e9), small = _mm256_set1_pd(-1e9);
            const __m256d f2 = _mm256_mul_pd(x, _mm256_set1_pd(t->inv_h2));
            const __m256d f1 = _mm256_mul_pd(_mm256_sub_pd(x, _mm256_set1_pd(t->x_lo)), _mm256_set1_pd(t->inv_h1));
            const __m128i k2 = _mm_min_epi32(_mm256_cvttpd_epi32(_mm256_min_pd(_mm256_max_pd(f2, small), big)), _mm_set1_epi32(t->n2 - 1));
            const __m128i k1 = _mm_min_epi32(_mm256_cvttpd_epi32(_mm256_min_pd(_mm256_max_pd(f1, small), big)), _mm_set1_epi32(t->n1 - 1));
            const __m256i c2 = _mm256_add_epi64(_mm256_cvtepi32_epi64(k2), _mm256_set1_epi64x(t->n1));
            const __m256i c1 = _mm256_cvtepi32_epi64(k1);
            __m256i row = _mm256_and_si256(c1, _mm256_castpd_si256(r1));
            row = _mm256_blendv_epi8(row, c2, _mm256_castpd_si256(r2));
            row = _mm256_blendv_epi8(row, k3, _mm256_castpd_si256(r3));
            row = _mm256_and_si256(row, _mm256_castpd_si256(end)); /* other lanes read cell 0, unused */
            long long rows[4];
            _mm256_storeu_si256((__m256i *)rows, row);
            /* each lane's cell: its ten numbers in three loads, transposed */
            const double *c0p = t->cell + rows[0] * BFB_PGP_TABLE_STRIDE, *c1p = t->cell + rows[1] * BFB_PGP_TABLE_STRIDE;
            const double *c2p = t->cell + rows[2] * BFB_PGP_TABLE_STRIDE, *c3p = t->cell + rows[3] * BFB_PGP_TABLE_STRIDE;
            __m256d centre, inv_half_width, a0, a1, a2, a3, a4, a5;
            transpose4(_mm256_loadu_pd(c0p), _mm256_loadu_pd(c1p), _mm256_loadu_pd(c2p), _mm256_loadu_pd(c3p), &centre,
                       &inv_half_width, &a0, &a1);
            transpose4(_mm256_loadu_pd(c0p + 4), _mm256_loadu_pd(c1p + 4), _mm256_loadu_pd(c2p + 4),
                       _mm256_loadu_pd(c3p + 4), &a2, &a3, &a4, &a5);
            const __m256d tail02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c0p + 8)), _mm_loadu_pd(c2p + 8), 1);
            const __m256d tail13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(c1p + 8)), _mm_loadu_pd(c3p + 8), 1);
            const __m256d a6 = _mm256_unpacklo_pd(tail02, tail13), a7 = _mm256_unpackhi_pd(tail02, tail13);
            const __m256d v = _mm256_blendv_pd(x, y, r3);
            const __m256d u = _mm256_mul_pd(_mm256_sub_pd(v, centre), inv_half_width);
            /* Estrin, as bfb_heat_pgp_table_integral_inline */
            const __m256d u2 = _mm256_mul_pd(u, u), u4 = _mm256_mul_pd(u2, u2);
            const __m256d p01 = _mm256_add_pd(a0, _mm256_mul_pd(a1, u)), p23 = _mm256_add_pd(a2, _mm256_mul_pd(a3, u));
            const __m256d p45 = _mm256_add_pd(a4, _mm256_mul_pd(a5, u)), p67 = _mm256_add_pd(a6, _mm256_mul_pd(a7, u));
            const __m256d poly = _mm256_add_pd(_mm256_add_pd(p01, _mm256_mul_pd(p23, u2)),
                                               _mm256_mul_pd(_mm256_add_pd(p45, _mm256_mul_pd(p67, u2)), u4));
            integral = _mm256_and_pd(_mm256_mul_pd(poly, _mm256_sub_pd(_mm256_set1_pd(t->x_end), x)), end);
            if (fallback_bits) {
                double integral_lane[4], l_lane[4];
                _mm256_storeu_pd(integral_lane, integral);
                _mm256_storeu_pd(l_lane, l);
                for (int k = 0; k < 4; ++k)
                    if (fallback_bits >> k & 1) integral_lane[k] = bfb_heat_pgp_integral(t->ri, t->rj, l_lane[k], &t->lens);
                integral = _mm256_loadu_pd(integral_lane);
            }
            h_pgp = _mm256_mul_pd(_mm256_mul_pd(half, _mm256_add_pd(A.kg, B.kg)), integral);
        }
        __m256d phi = one;
        if (m->exact) {
            const __m256d xx = _mm256_mul_pd(_mm256_mul_pd(_mm256_add_pd(h_pp, h_pgp), _mm256_add_pd(A.inv_c, B.inv_c)), h);
            phi = _mm256_add_pd(one, _mm256_mul_pd(xx, _mm256_add_pd(s1, _mm256_mul_pd(xx, _mm256_sub_pd(s2, _mm256_mul_pd(xx, s3))))));
            const __m256d series = _mm256_and_pd(_mm256_cmp_pd(xx, limit, _CMP_LT_OQ), _mm256_cmp_pd(xx, zero, _CMP_GE_OQ));
            const int other = _mm256_movemask_pd(_mm256_andnot_pd(series, in));
            if (other) {
                double x_lane[4], phi_lane[4];
                _mm256_storeu_pd(x_lane, xx);
                _mm256_storeu_pd(phi_lane, phi);
                for (int k = 0; k < 4; ++k)
                    if (other >> k & 1) phi_lane[k] = bfb_heat_exchange_factor_inline(x_lane[k]);
                phi = _mm256_loadu_pd(phi_lane);
            }
        }
        const __m256d dT = _mm256_sub_pd(B.T, A.T);
        double qpp[4], qpgp[4], touched[4];
        _mm256_storeu_pd(qpp, _mm256_mul_pd(_mm256_mul_pd(h_pp, phi), dT));
        _mm256_storeu_pd(qpgp, _mm256_mul_pd(_mm256_mul_pd(h_pgp, phi), dT));
        _mm256_storeu_pd(touched, _mm256_and_pd(touch, one)); /* 1 or 0 */
        /* No branch on the data (touching or not, a new i or not): a mispredicted branch
         * would stall the overlap of consecutive blocks, whose latency chains (division,
         * square roots, the polynomial) set the cost.  The same additions, in the same order,
         * as sum_scalar's: bit-identical sums. */
        for (int k = 0; k < 4; ++k) {
            if (!(in_bits >> k & 1)) continue; /* predictable: in a bed almost every listed pair is in reach */
            bfb_heat_sums *si = sums + q[k].i, *sj = sums + q[k].j;
            if (cond) {
                si->pp += qpp[k];
                sj->pp -= qpp[k];
            }
            if (pgp) {
                si->pgp += qpgp[k];
                sj->pgp -= qpgp[k];
            }
            si->contacts += touched[k];
            sj->contacts += touched[k];
        }
    }
    return done;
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

void bfb_heat_pairs_sum(const bfb_heat_pairs_model *model, const bfb_heat_atom *atoms, const bfb_pair *pairs,
                        int n, int across, bfb_heat_sums *sums)
{
    if (n <= 0 || !(model->conduction || model->pgp)) return;
    int done = 0;
#ifdef BFB_HEAT_PAIRS_AVX2
    static int available = -1;
    if (available < 0) available = bfb_heat_pairs_simd_available();
    if (model->simd && available && !across && !model->group_only && (!model->pgp || model->table))
        done = sum_avx2(model, atoms, pairs, n, sums);
#endif
    sum_scalar_dispatch(model, across, atoms, pairs + done, n - done, sums);
}
