#include "bfbLsdContacts.h"

#include <math.h>
#include <stddef.h>

#define BFB_INLINE static inline __attribute__((always_inline))

/* LIGGGHTS's neighbour lists keep special-bond bits in the top two bits of j.
 */
enum { NEIGHBOR_INDEX_MASK = 0x3FFFFFFF };

/* The contact law of one touching pair: bfbLsdContacts.h gives the equations.
 * Same operations, same order as LIGGGHTS 3.8's surface model 'default', normal
 * model 'hooke/stiffness' (absolute damping, tangential damping on) and
 * tangential model 'history'; the Coulomb branch is a select, so the loop has
 * no data-dependent branch. 'slip' is false when |xi| = 0 (then k_t|xi| = 0 is
 * never > mu|F_n|), so the ratio's denominator is never 0 and no lane raises a
 * floating-point exception. */
BFB_INLINE void contact_law(double dx, double dy, double dz, double rsq, double radi, double radj,
                            const double *vi, const double *vj, const double *wi, const double *wj, double kn,
                            double kt, double eta_n, double eta_t, double mu, double dt, int update_history,
                            double *shear, double *F, double *Ti, double *Tj)
{
    const double radsum = radi + radj;
    const double r = sqrt(rsq);
    const double rinv = r > 0.0 ? 1.0 / r : 0.0; /* coincident centres: no direction, no force */
    const double enx = dx * rinv, eny = dy * rinv, enz = dz * rinv;

    /* relative velocity, its normal and tangential parts */
    const double vr1 = vi[0] - vj[0], vr2 = vi[1] - vj[1], vr3 = vi[2] - vj[2];
    const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
    const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny, vt3 = vr3 - vn * enz;

    /* rotation at the contact point: lever arms R - delta_n/2 */
    const double deltan = radsum - r;
    const double cri = radi - 0.5 * deltan, crj = radj - 0.5 * deltan;
    const double wr1 = (cri * wi[0] + crj * wj[0]) * rinv;
    const double wr2 = (cri * wi[1] + crj * wj[1]) * rinv;
    const double wr3 = (cri * wi[2] + crj * wj[2]) * rinv;
    const double vtr1 = vt1 - (dz * wr2 - dy * wr3);
    const double vtr2 = vt2 - (dx * wr3 - dz * wr1);
    const double vtr3 = vt3 - (dy * wr1 - dx * wr2);

    /* normal force, Eqs. (10) and (12) */
    const double Fn = -eta_n * vn + kn * (radsum - r);

    /* tangential spring: integrate, keep it in the tangent plane */
    double s1 = shear[0], s2 = shear[1], s3 = shear[2];
    if (update_history) { /* a constant of the call: hoisted out of the loop */
        s1 += vtr1 * dt;
        s2 += vtr2 * dt;
        s3 += vtr3 * dt;
        const double rsht = s1 * enx + s2 * eny + s3 * enz;
        s1 -= rsht * enx;
        s2 -= rsht * eny;
        s3 -= rsht * enz;
    }
    const double shrmag = sqrt(s1 * s1 + s2 * s2 + s3 * s3);
    double Ft1 = -(kt * s1), Ft2 = -(kt * s2), Ft3 = -(kt * s3);
    const double Ft_shear = kt * shrmag;
    const double Ft_friction = mu * fabs(Fn);

    /* Coulomb limit, Eq. (11): sliding keeps the spring at the limit, no dashpot
     */
    const int slip = Ft_shear > Ft_friction;
    const double ratio = Ft_friction / (slip ? Ft_shear : 1.0);
    const double Fs1 = Ft1 * ratio, Fs2 = Ft2 * ratio, Fs3 = Ft3 * ratio;
    Ft1 = slip ? Fs1 : Ft1 - eta_t * vtr1;
    Ft2 = slip ? Fs2 : Ft2 - eta_t * vtr2;
    Ft3 = slip ? Fs3 : Ft3 - eta_t * vtr3;
    shear[0] = slip ? -Fs1 / kt : s1;
    shear[1] = slip ? -Fs2 / kt : s2;
    shear[2] = slip ? -Fs3 / kt : s3;

    F[0] = Fn * enx + Ft1;
    F[1] = Fn * eny + Ft2;
    F[2] = Fn * enz + Ft3;

    /* torque, Eq. (15): lever arm times n x F_t */
    const double tor1 = eny * Ft3 - enz * Ft2;
    const double tor2 = enz * Ft1 - enx * Ft3;
    const double tor3 = enx * Ft2 - eny * Ft1;
    Ti[0] = -cri * tor1;
    Ti[1] = -cri * tor2;
    Ti[2] = -cri * tor3;
    Tj[0] = -crj * tor1;
    Tj[1] = -crj * tor2;
    Tj[2] = -crj * tor3;
}

void bfb_lsd_contact_force_one(const double delta[3], double radius_i, double radius_j, const double v_i[3],
                               const double v_j[3], const double omega_i[3], const double omega_j[3],
                               double kn, double kt, double eta_n, double eta_t, double mu, double dt,
                               int update_history, double shear[3], double force_i[3], double torque_i[3],
                               double torque_j[3])
{
    const double rsq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
    contact_law(delta[0], delta[1], delta[2], rsq, radius_i, radius_j, v_i, v_j, omega_i, omega_j, kn, kt,
                eta_n, eta_t, mu, dt, update_history, shear, force_i, torque_i, torque_j);
}

/* Contacts are evaluated in batches of up to BATCH touching pairs, gathered across atoms
 * i in list order, so that the four-at-a-time path is rarely left with a remainder. */
enum { BATCH = 128, SCAN = 64 };

typedef struct {
    int n;
    int i[BATCH], j[BATCH], p[BATCH]; /* atoms, type-pair index */
    double *shear[BATCH];             /* the pair's history */
    double dx[BATCH], dy[BATCH], dz[BATCH], rsq[BATCH], radi[BATCH], radj[BATCH];
    double F[3][BATCH], Ti[3][BATCH], Tj[3][BATCH]; /* results: N on i, N m on i and j */
} batch;

/* Parameters of one type pair, when all pairs have the same (one size class): read once. */
typedef struct {
    int uniform;
    double kn, kt, eta_n, eta_t, mu;
} uniform_parameters;

BFB_INLINE void parameters(const bfb_lsd_contact_table *T, const uniform_parameters *U, int p, double *kn, double *kt,
                           double *eta_n, double *eta_t, double *mu)
{
    if (U->uniform) {
        *kn = U->kn;
        *kt = U->kt;
        *eta_n = U->eta_n;
        *eta_t = U->eta_t;
        *mu = U->mu;
        return;
    }
    *kn = T->kn[p];
    *kt = T->kt[p];
    *eta_n = T->eta_n[p];
    *eta_t = T->eta_t[p];
    *mu = T->mu[p];
}

BFB_INLINE void evaluate_scalar(const bfb_lsd_contact_table *T, const uniform_parameters *U, const bfb_lsd_atoms *A,
                                batch *b, int from, double dt, int update_history)
{
    for (int k = from; k < b->n; ++k) {
        const int i = b->i[k], j = b->j[k];
        double kn, kt, eta_n, eta_t, mu, F[3], Ti[3], Tj[3];
        parameters(T, U, b->p[k], &kn, &kt, &eta_n, &eta_t, &mu);
        contact_law(b->dx[k], b->dy[k], b->dz[k], b->rsq[k], b->radi[k], b->radj[k], A->v + 3 * i, A->v + 3 * j,
                    A->omega + 3 * i, A->omega + 3 * j, kn, kt, eta_n, eta_t, mu, dt, update_history, b->shear[k], F, Ti,
                    Tj);
        for (int d = 0; d < 3; ++d) {
            b->F[d][k] = F[d];
            b->Ti[d][k] = Ti[d];
            b->Tj[d][k] = Tj[d];
        }
    }
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define BFB_LSD_AVX2 1
#define BFB_AVX2 __attribute__((target("avx2")))

/* Four 3-vectors as rows into x, y, z columns (a 4 x 4 transpose with a zero row). */
BFB_AVX2 BFB_INLINE void load3_transposed(const double *p0, const double *p1, const double *p2, const double *p3,
                                          __m256d *x, __m256d *y, __m256d *z)
{
    /* masked loads read the three doubles alone: nothing past an array's end */
    const __m256i m = _mm256_setr_epi64x(-1, -1, -1, 0);
    const __m256d a = _mm256_maskload_pd(p0, m), b = _mm256_maskload_pd(p1, m);
    const __m256d c = _mm256_maskload_pd(p2, m), d = _mm256_maskload_pd(p3, m);
    const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
    const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
    *x = _mm256_permute2f128_pd(t0, t2, 0x20);
    *y = _mm256_permute2f128_pd(t1, t3, 0x20);
    *z = _mm256_permute2f128_pd(t0, t2, 0x31);
}

BFB_AVX2 BFB_INLINE __m256d select(__m256d mask, __m256d if_true, __m256d if_false)
{
    return _mm256_blendv_pd(if_false, if_true, mask);
}

BFB_AVX2 BFB_INLINE __m256d gather_or_broadcast(const double *table, __m128i p, int uniform, double value)
{
    return uniform ? _mm256_set1_pd(value) : _mm256_i32gather_pd(table, p, 8);
}

/* contact_law for four contacts at once: the same operations in the same order, no fused
 * multiply-add, so that every lane is bit-identical to the scalar law (tested).  Returns
 * how many contacts it did (a multiple of 4). */
BFB_AVX2 BFB_INLINE int evaluate_avx2_body(const bfb_lsd_contact_table *T, const uniform_parameters *U,
                                           const bfb_lsd_atoms *A, batch *b, double dt_s, int update_history)
{
    const __m256d half = _mm256_set1_pd(0.5), zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    const __m256d dt = _mm256_set1_pd(dt_s), sign = _mm256_set1_pd(-0.0);
    int k = 0;
    for (; k + 4 <= b->n; k += 4) {
        const int *i = b->i + k, *j = b->j + k;
        __m256d vi0, vi1, vi2, wi0, wi1, wi2, vj0, vj1, vj2, wj0, wj1, wj2, s1, s2, s3;
        load3_transposed(A->v + 3 * i[0], A->v + 3 * i[1], A->v + 3 * i[2], A->v + 3 * i[3], &vi0, &vi1, &vi2);
        load3_transposed(A->omega + 3 * i[0], A->omega + 3 * i[1], A->omega + 3 * i[2], A->omega + 3 * i[3], &wi0, &wi1,
                         &wi2);
        load3_transposed(A->v + 3 * j[0], A->v + 3 * j[1], A->v + 3 * j[2], A->v + 3 * j[3], &vj0, &vj1, &vj2);
        load3_transposed(A->omega + 3 * j[0], A->omega + 3 * j[1], A->omega + 3 * j[2], A->omega + 3 * j[3], &wj0, &wj1,
                         &wj2);
        load3_transposed(b->shear[k], b->shear[k + 1], b->shear[k + 2], b->shear[k + 3], &s1, &s2, &s3);
        const __m128i pv = _mm_loadu_si128((const __m128i *)(b->p + k));
        const __m256d kn = gather_or_broadcast(T->kn, pv, U->uniform, U->kn);
        const __m256d kt = gather_or_broadcast(T->kt, pv, U->uniform, U->kt);
        const __m256d eta_n = gather_or_broadcast(T->eta_n, pv, U->uniform, U->eta_n);
        const __m256d eta_t = gather_or_broadcast(T->eta_t, pv, U->uniform, U->eta_t);
        const __m256d mu = gather_or_broadcast(T->mu, pv, U->uniform, U->mu);
        const __m256d dx = _mm256_loadu_pd(b->dx + k), dy = _mm256_loadu_pd(b->dy + k), dz = _mm256_loadu_pd(b->dz + k);
        const __m256d rsq = _mm256_loadu_pd(b->rsq + k);
        const __m256d radi = _mm256_loadu_pd(b->radi + k), radj = _mm256_loadu_pd(b->radj + k);

        const __m256d radsum = _mm256_add_pd(radi, radj);
        const __m256d r = _mm256_sqrt_pd(rsq);
        const __m256d positive = _mm256_cmp_pd(r, zero, _CMP_GT_OQ);
        const __m256d rinv = select(positive, _mm256_div_pd(one, select(positive, r, one)), zero);
        const __m256d enx = _mm256_mul_pd(dx, rinv), eny = _mm256_mul_pd(dy, rinv), enz = _mm256_mul_pd(dz, rinv);

        const __m256d vr1 = _mm256_sub_pd(vi0, vj0), vr2 = _mm256_sub_pd(vi1, vj1), vr3 = _mm256_sub_pd(vi2, vj2);
        const __m256d vn =
            _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vr1, enx), _mm256_mul_pd(vr2, eny)), _mm256_mul_pd(vr3, enz));
        const __m256d vt1 = _mm256_sub_pd(vr1, _mm256_mul_pd(vn, enx));
        const __m256d vt2 = _mm256_sub_pd(vr2, _mm256_mul_pd(vn, eny));
        const __m256d vt3 = _mm256_sub_pd(vr3, _mm256_mul_pd(vn, enz));

        const __m256d deltan = _mm256_sub_pd(radsum, r);
        const __m256d cri = _mm256_sub_pd(radi, _mm256_mul_pd(half, deltan));
        const __m256d crj = _mm256_sub_pd(radj, _mm256_mul_pd(half, deltan));
        const __m256d wr1 = _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(cri, wi0), _mm256_mul_pd(crj, wj0)), rinv);
        const __m256d wr2 = _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(cri, wi1), _mm256_mul_pd(crj, wj1)), rinv);
        const __m256d wr3 = _mm256_mul_pd(_mm256_add_pd(_mm256_mul_pd(cri, wi2), _mm256_mul_pd(crj, wj2)), rinv);
        const __m256d vtr1 = _mm256_sub_pd(vt1, _mm256_sub_pd(_mm256_mul_pd(dz, wr2), _mm256_mul_pd(dy, wr3)));
        const __m256d vtr2 = _mm256_sub_pd(vt2, _mm256_sub_pd(_mm256_mul_pd(dx, wr3), _mm256_mul_pd(dz, wr1)));
        const __m256d vtr3 = _mm256_sub_pd(vt3, _mm256_sub_pd(_mm256_mul_pd(dy, wr1), _mm256_mul_pd(dx, wr2)));

        const __m256d Fn =
            _mm256_add_pd(_mm256_mul_pd(_mm256_xor_pd(eta_n, sign), vn), _mm256_mul_pd(kn, _mm256_sub_pd(radsum, r)));

        if (update_history) {
            s1 = _mm256_add_pd(s1, _mm256_mul_pd(vtr1, dt));
            s2 = _mm256_add_pd(s2, _mm256_mul_pd(vtr2, dt));
            s3 = _mm256_add_pd(s3, _mm256_mul_pd(vtr3, dt));
            const __m256d rsht =
                _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(s1, enx), _mm256_mul_pd(s2, eny)), _mm256_mul_pd(s3, enz));
            s1 = _mm256_sub_pd(s1, _mm256_mul_pd(rsht, enx));
            s2 = _mm256_sub_pd(s2, _mm256_mul_pd(rsht, eny));
            s3 = _mm256_sub_pd(s3, _mm256_mul_pd(rsht, enz));
        }
        const __m256d shrmag =
            _mm256_sqrt_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(s1, s1), _mm256_mul_pd(s2, s2)), _mm256_mul_pd(s3, s3)));
        __m256d Ft1 = _mm256_xor_pd(_mm256_mul_pd(kt, s1), sign);
        __m256d Ft2 = _mm256_xor_pd(_mm256_mul_pd(kt, s2), sign);
        __m256d Ft3 = _mm256_xor_pd(_mm256_mul_pd(kt, s3), sign);
        const __m256d Ft_shear = _mm256_mul_pd(kt, shrmag);
        const __m256d Ft_friction = _mm256_mul_pd(mu, _mm256_andnot_pd(sign, Fn));
        const __m256d slip = _mm256_cmp_pd(Ft_shear, Ft_friction, _CMP_GT_OQ);
        const __m256d ratio = _mm256_div_pd(Ft_friction, select(slip, Ft_shear, one));
        const __m256d Fs1 = _mm256_mul_pd(Ft1, ratio), Fs2 = _mm256_mul_pd(Ft2, ratio), Fs3 = _mm256_mul_pd(Ft3, ratio);
        Ft1 = select(slip, Fs1, _mm256_sub_pd(Ft1, _mm256_mul_pd(eta_t, vtr1)));
        Ft2 = select(slip, Fs2, _mm256_sub_pd(Ft2, _mm256_mul_pd(eta_t, vtr2)));
        Ft3 = select(slip, Fs3, _mm256_sub_pd(Ft3, _mm256_mul_pd(eta_t, vtr3)));
        s1 = select(slip, _mm256_div_pd(_mm256_xor_pd(Fs1, sign), kt), s1);
        s2 = select(slip, _mm256_div_pd(_mm256_xor_pd(Fs2, sign), kt), s2);
        s3 = select(slip, _mm256_div_pd(_mm256_xor_pd(Fs3, sign), kt), s3);

        _mm256_storeu_pd(&b->F[0][k], _mm256_add_pd(_mm256_mul_pd(Fn, enx), Ft1));
        _mm256_storeu_pd(&b->F[1][k], _mm256_add_pd(_mm256_mul_pd(Fn, eny), Ft2));
        _mm256_storeu_pd(&b->F[2][k], _mm256_add_pd(_mm256_mul_pd(Fn, enz), Ft3));
        const __m256d tor1 = _mm256_sub_pd(_mm256_mul_pd(eny, Ft3), _mm256_mul_pd(enz, Ft2));
        const __m256d tor2 = _mm256_sub_pd(_mm256_mul_pd(enz, Ft1), _mm256_mul_pd(enx, Ft3));
        const __m256d tor3 = _mm256_sub_pd(_mm256_mul_pd(enx, Ft2), _mm256_mul_pd(eny, Ft1));
        const __m256d ncri = _mm256_xor_pd(cri, sign), ncrj = _mm256_xor_pd(crj, sign);
        _mm256_storeu_pd(&b->Ti[0][k], _mm256_mul_pd(ncri, tor1));
        _mm256_storeu_pd(&b->Ti[1][k], _mm256_mul_pd(ncri, tor2));
        _mm256_storeu_pd(&b->Ti[2][k], _mm256_mul_pd(ncri, tor3));
        _mm256_storeu_pd(&b->Tj[0][k], _mm256_mul_pd(ncrj, tor1));
        _mm256_storeu_pd(&b->Tj[1][k], _mm256_mul_pd(ncrj, tor2));
        _mm256_storeu_pd(&b->Tj[2][k], _mm256_mul_pd(ncrj, tor3));
        double h[3][4];
        _mm256_storeu_pd(h[0], s1);
        _mm256_storeu_pd(h[1], s2);
        _mm256_storeu_pd(h[2], s3);
        for (int l = 0; l < 4; ++l) {
            double *s = b->shear[k + l];
            s[0] = h[0][l];
            s[1] = h[1][l];
            s[2] = h[2][l];
        }
    }
    return k;
}

BFB_AVX2 static int evaluate_avx2(const bfb_lsd_contact_table *T, const uniform_parameters *U, const bfb_lsd_atoms *A,
                                  batch *b, double dt, int update_history)
{
    return update_history ? evaluate_avx2_body(T, U, A, b, dt, 1) : evaluate_avx2_body(T, U, A, b, dt, 0);
}

int bfb_lsd_contacts_simd_available(void)
{
    static int known = -1;
    if (known < 0) {
        __builtin_cpu_init();
        known = __builtin_cpu_supports("avx2") ? 1 : 0;
    }
    return known;
}
#else
int bfb_lsd_contacts_simd_available(void) { return 0; }
#endif

/* What stays the same over one call. */
typedef struct {
    const bfb_lsd_contact_table *table;
    uniform_parameters uniform;
    const bfb_lsd_atoms *atoms;
    double dt;
    int update_history, simd;
    double scratch[6]; /* the forces on ghosts */
    bfb_lsd_contact_force *records;
    long max_records, recorded;
} call_state;

/* The batch's law (four at a time where the CPU allows), then its forces added in list
 * order, each contact's to f[i], torque[i] and (if j is local) f[j], torque[j] as LIGGGHTS's
 * pair loop adds them, so that the sums round as there. */
static void flush(call_state *c, batch *b)
{
    const bfb_lsd_atoms *A = c->atoms;
    int done = 0;
#ifdef BFB_LSD_AVX2
    if (c->simd) done = evaluate_avx2(c->table, &c->uniform, A, b, c->dt, c->update_history);
#endif
    if (c->update_history) evaluate_scalar(c->table, &c->uniform, A, b, done, c->dt, 1);
    else evaluate_scalar(c->table, &c->uniform, A, b, done, c->dt, 0);

    for (int k = 0; k < b->n; ++k) {
        const int i = b->i[k], j = b->j[k];
        double *fi = A->f + 3 * i, *ti = A->torque + 3 * i;
        /* a ghost's force belongs to its owner (newton off): written to a scratch record */
        double *fj = j < A->nlocal ? A->f + 3 * j : c->scratch;
        double *tj = j < A->nlocal ? A->torque + 3 * j : c->scratch + 3;
        for (int d = 0; d < 3; ++d) {
            fi[d] += b->F[d][k];
            ti[d] += b->Ti[d][k];
        }
        for (int d = 0; d < 3; ++d) {
            fj[d] -= b->F[d][k];
            tj[d] += b->Tj[d][k];
        }
    }
    if (c->records)
        for (int k = 0; k < b->n; ++k, ++c->recorded) {
            if (c->recorded >= c->max_records) continue;
            bfb_lsd_contact_force *r = c->records + c->recorded;
            r->i = b->i[k];
            r->j = b->j[k];
            for (int d = 0; d < 3; ++d) r->f[d] = b->F[d][k];
            r->delta[0] = b->dx[k];
            r->delta[1] = b->dy[k];
            r->delta[2] = b->dz[k];
        }
    b->n = 0;
}

/* One atom i's neighbours: pass 1 (the scan) and the batch's filling.  'uniform': every atom
 * has radius R (a constant of the call: no radius is read). */
BFB_INLINE long scan_atom(call_state *c, batch *b, const bfb_lsd_neighbors *N, int ii, int uniform, double R)
{
    const bfb_lsd_atoms *A = c->atoms;
    long touching = 0;
    const int i = N->ilist[ii];
    const int *jlist = N->firstneigh[i];
    int *touch = N->first_touch[i];
    double *history = N->first_history[i];
    const int jnum = N->numneigh[i], stride = N->history_stride;
    const double xi = A->x[3 * i], yi = A->x[3 * i + 1], zi = A->x[3 * i + 2], radi = uniform ? R : A->radius[i];
    const int row = A->type[i] * c->table->ntypes1;
    const int reset = !c->table->keep_history_until_reneighbour;
    for (int start = 0; start < jnum; start += SCAN) {
        const int end = jnum - start > SCAN ? start + SCAN : jnum;
        /* Pass 1, without a branch on touching (about half of a dense bed's listed
         * neighbours touch, a fluidized bed's fewer: it would mispredict at every other
         * pair): the touch flags, the touching neighbours' positions in the list, and the
         * history of those that stopped touching cleared (a new contact starts with no
         * tangential displacement). */
        int touching_index[SCAN], n = 0;
        for (int jj = start; jj < end; ++jj) {
            const int j = jlist[jj] & NEIGHBOR_INDEX_MASK;
            const double dx = xi - A->x[3 * j], dy = yi - A->x[3 * j + 1], dz = zi - A->x[3 * j + 2];
            const double radsum = radi + (uniform ? R : A->radius[j]);
            const int t = dx * dx + dy * dy + dz * dz < radsum * radsum;
            /* only a pair that was touching and parts has a history to clear: a rare
             * event (a few per thousand pairs and step), so a branch that is almost
             * never taken, and the history pages of the others stay clean */
            const int parted = reset & touch[jj] & !t;
            touch[jj] = reset ? t : (touch[jj] | t);
            if (__builtin_expect(parted, 0)) {
                double *s = history + (size_t)stride * jj;
                s[0] = 0.0;
                s[1] = 0.0;
                s[2] = 0.0;
            }
            touching_index[n] = jj;
            n += t;
        }
        touching += n;
        /* the touching ones into the batch (their atoms' data now in the L1 cache) */
        for (int q = 0; q < n; ++q) {
            if (b->n == BATCH) flush(c, b);
            const int jj = touching_index[q];
            const int j = jlist[jj] & NEIGHBOR_INDEX_MASK;
            const int k = b->n++;
            b->i[k] = i;
            b->j[k] = j;
            b->p[k] = row + A->type[j];
            b->shear[k] = history + (size_t)stride * jj;
            b->dx[k] = xi - A->x[3 * j];
            b->dy[k] = yi - A->x[3 * j + 1];
            b->dz[k] = zi - A->x[3 * j + 2];
            b->rsq[k] = b->dx[k] * b->dx[k] + b->dy[k] * b->dy[k] + b->dz[k] * b->dz[k];
            b->radi[k] = radi;
            b->radj[k] = uniform ? R : A->radius[j];
        }
    }
    return touching;
}

long bfb_lsd_contacts_compute(const bfb_lsd_contact_table *table, const bfb_lsd_atoms *atoms,
                              const bfb_lsd_neighbors *neighbors, double dt, int update_history,
                              bfb_lsd_contact_force *records, long max_records)
{
    call_state c = {table, {1, 0, 0, 0, 0, 0}, atoms, dt, update_history != 0,
                    table->simd && bfb_lsd_contacts_simd_available(), {0, 0, 0, 0, 0, 0}, records, max_records, 0};
    /* one size class (or every pair alike): the parameters are constants of the loop */
    const int n1 = table->ntypes1;
    int first = 0; /* the first particle type, whose parameters the others are compared with */
    for (int a = 1; a < n1 && !first; ++a)
        if (!(table->wall_type && table->wall_type[a])) first = a;
    const int q = first * n1 + first;
    for (int a = 1; a < n1; ++a)
        for (int bt = 1; bt < n1; ++bt) {
            const int t = a * n1 + bt;
            if (table->wall_type && (table->wall_type[a] || table->wall_type[bt])) continue;
            if (table->kn[t] != table->kn[q] || table->kt[t] != table->kt[q] || table->eta_n[t] != table->eta_n[q]
                || table->eta_t[t] != table->eta_t[q] || table->mu[t] != table->mu[q])
                c.uniform.uniform = 0;
        }
    if (!first) c.uniform.uniform = 0;
    if (c.uniform.uniform) {
        c.uniform.kn = table->kn[q];
        c.uniform.kt = table->kt[q];
        c.uniform.eta_n = table->eta_n[q];
        c.uniform.eta_t = table->eta_t[q];
        c.uniform.mu = table->mu[q];
    }

    batch b; /* 20 kB on the stack: a thread-local one costs an address lookup per use in a
              * shared library */
    b.n = 0;
    long touching = 0;
    const double R = atoms->uniform_radius;
    if (R > 0.0)
        for (int ii = 0; ii < neighbors->inum; ++ii) touching += scan_atom(&c, &b, neighbors, ii, 1, R);
    else
        for (int ii = 0; ii < neighbors->inum; ++ii) touching += scan_atom(&c, &b, neighbors, ii, 0, 0.0);
    flush(&c, &b);
    return touching;
}
