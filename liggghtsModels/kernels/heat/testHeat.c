/* Unit tests of the particle heat kernels (bfbHeat.h).
 *
 * The particle-gas-particle integral is checked against an independent reference: adaptive
 * Gauss-Kronrod (7/15) quadrature in long double of the integrand as printed in Table 1,
 * 2 pi r / max(s, l - sqrt(ri^2-r^2) - sqrt(rj^2-r^2)), over r (not the kernel's closed form
 * in the gap variable), with break points where the integrand has kinks. */
#include "bfbHeat.h"
#include "bfbCheck.h"

#include <math.h>
#include <stdio.h>

/* ---- reference quadrature ------------------------------------------------------------ */
typedef struct {
    long double ri, rj, l, s;
} pgp_integrand;

static long double gap_at(const pgp_integrand *p, long double r)
{
    /* l - sqrt(ri^2-r^2) - sqrt(rj^2-r^2), written without the cancellation at small gaps
     * (ri - sqrt(ri^2-r^2) = r^2/(ri + sqrt(ri^2-r^2))), so the reference is smooth to
     * long-double round-off even at gaps of 1e-6 d */
    const long double r2 = r * r;
    return (p->l - p->ri - p->rj) + r2 / (p->ri + sqrtl(p->ri * p->ri - r2)) + r2 / (p->rj + sqrtl(p->rj * p->rj - r2));
}

static long double f_pgp(const pgp_integrand *p, long double r)
{
    const long double g = gap_at(p, r);
    return 2.0L * (long double)M_PI * r / (g > p->s ? g : p->s);
}

/* QUADPACK's qk15 nodes and weights. */
static const long double xgk[8] = {
    0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
    0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
    0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
    0.207784955007898467600689403773245L, 0.000000000000000000000000000000000L};
static const long double wgk[8] = {
    0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
    0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
    0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
    0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
static const long double wg[4] = {
    0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
    0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};

typedef long double (*integrand_fn)(const void *, long double);

static long double gk15(integrand_fn f, const void *p, long double a, long double b, long double *err)
{
    const long double c = 0.5L * (a + b), h = 0.5L * (b - a);
    const long double fc = f(p, c);
    long double k = fc * wgk[7], g = fc * wg[3];
    for (int j = 0; j < 7; ++j) {
        const long double x = h * xgk[j];
        const long double f1 = f(p, c - x), f2 = f(p, c + x);
        k += wgk[j] * (f1 + f2);
        if (j % 2 == 1) g += wg[j / 2] * (f1 + f2);
    }
    *err = fabsl((k - g) * h);
    return k * h;
}

static long double adapt(integrand_fn f, const void *p, long double a, long double b, long double tol, int depth)
{
    long double err;
    const long double v = gk15(f, p, a, b, &err);
    /* converged, or at the noise floor of the integrand (near the contact circle of an
     * overlap, g is a difference of nearly equal terms) */
    if (err <= tol || err <= 1e-13L * fabsl(v) || depth > 50) return v;
    const long double m = 0.5L * (a + b);
    return adapt(f, p, a, m, 0.5L * tol, depth + 1) + adapt(f, p, m, b, 0.5L * tol, depth + 1);
}

static long double f_pgp_void(const void *p, long double r) { return f_pgp((const pgp_integrand *)p, r); }

static long double f_exp(const void *p, long double x) { (void)p; return expl(x); }
static long double f_pow20(const void *p, long double x) { (void)p; return powl(x, 20); }

/* Reference I with break points at R_in, where g = s (bisection), and R_out. */
static double reference_pgp(double ri, double rj, double l, double lens, double min_gap)
{
    const long double rb = ri > rj ? ri : rj, rs = ri > rj ? rj : ri;
    const long double rl = rb + lens * 2.0L * rb, s = min_gap * 2.0L * rb;
    const long double L = l;
    if (!(L < rl + rs)) return 0.0;
    long double r_out;
    if (L <= rl - rs) r_out = rs;
    else {
        /* circle where the sphere of radius rl about b meets the sphere rs: x along the axis */
        const long double x = (L * L + rs * rs - rl * rl) / (2.0L * L); /* from the small centre */
        r_out = sqrtl(rs * rs - x * x);
    }
    long double r_in = 0.0L;
    if (L < ri + rj) {
        const long double x = (L * L + (long double)ri * ri - (long double)rj * rj) / (2.0L * L);
        r_in = sqrtl((long double)ri * ri - x * x);
    }
    if (!(r_out > r_in)) return 0.0;
    pgp_integrand p = {ri, rj, L, s};
    long double breaks[3] = {r_in, r_out, r_out};
    int nb = 2;
    if (gap_at(&p, r_in) < s && gap_at(&p, r_out) > s) {
        long double lo = r_in, hi = r_out;
        for (int it = 0; it < 200; ++it) {
            const long double mid = 0.5L * (lo + hi);
            if (gap_at(&p, mid) < s) lo = mid; else hi = mid;
        }
        breaks[1] = 0.5L * (lo + hi);
        breaks[2] = r_out;
        nb = 3;
    }
    long double total = 0.0L;
    for (int k = 0; k + 1 < nb; ++k) {
        /* near-contact peaks are narrow: a first split geometric towards the lower end */
        const long double a = breaks[k], b = breaks[k + 1];
        long double est_err;
        const long double rough = gk15(f_pgp_void, &p, a, b, &est_err);
        total += adapt(f_pgp_void, &p, a, b, 1e-15L * fabsl(rough) + 1e-30L, 0);
    }
    return (double)total;
}

/* ---- tests --------------------------------------------------------------------------- */
static const double R = 0.0625e-3; /* the paper's particle, d = 0.125 mm (Table 2) */

static void test_quadrature_itself(void)
{
    long double v = adapt(f_exp, NULL, 0.0L, 1.0L, 1e-17L, 0);
    BFB_CHECK_CLOSE((double)v, exp(1.0) - 1.0, 1e-15);
    v = adapt(f_pow20, NULL, 0.0L, 1.0L, 1e-17L, 0);
    BFB_CHECK_CLOSE((double)v, 1.0 / 21.0, 1e-15);
}

static void test_contact_radius(void)
{
    /* NOTES.md item 3 as printed (fine at moderate overlaps) */
    const double radii[3][2] = {{R, R}, {R, 0.8 * R}, {0.5 * R, R}};
    const double overlaps[4] = {1e-3, 1e-2, 0.05, 0.2};
    for (int k = 0; k < 3; ++k)
        for (int m = 0; m < 4; ++m) {
            const double ri = radii[k][0], rj = radii[k][1];
            const double l = (ri + rj) * (1.0 - overlaps[m]);
            const double x = (rj * rj - ri * ri + l * l) / (2.0 * l);
            const double notes = sqrt(rj * rj - x * x);
            BFB_CHECK_CLOSE(bfb_heat_contact_radius(ri, rj, l), notes, 1e-11);
            BFB_CHECK_CLOSE(bfb_heat_contact_radius(rj, ri, l), notes, 1e-11);
            /* LIGGGHTS: A = -pi/4 (r-ri-rj)(r+ri-rj)(r-ri+rj)(r+ri+rj)/r^2, conductance uses sqrt(A) */
            const double area = -M_PI / 4.0 * ((l - ri - rj) * (l + ri - rj) * (l - ri + rj) * (l + ri + rj)) / (l * l);
            const double h_lig = bfb_heat_contact_conductance(10.0, 5.0, ri, rj, l, BFB_HEAT_CONTACT_LIGGGHTS);
            BFB_CHECK_CLOSE(h_lig, 4.0 * 10.0 * 5.0 / 15.0 * sqrt(area), 1e-12); /* the printed form loses digits */
            const double h_paper = bfb_heat_contact_conductance(10.0, 5.0, ri, rj, l, BFB_HEAT_CONTACT_PAPER);
            BFB_CHECK_CLOSE(h_lig / h_paper, sqrt(M_PI), 1e-14);
        }
    /* tiny overlap: R_c^2 = R delta - delta^2/4 for equal spheres (delta = overlap) */
    const double ov = 1e-12;
    BFB_CHECK_CLOSE(bfb_heat_contact_radius(R, R, 2 * R - ov), sqrt(R * ov - ov * ov / 4), 1e-6);
    BFB_CHECK(bfb_heat_contact_radius(R, R, 2 * R) == 0.0);
    BFB_CHECK(bfb_heat_contact_radius(R, R, 2.1 * R) == 0.0);
    BFB_CHECK(bfb_heat_contact_radius(R, 0.5 * R, 0.9 * R) == 0.5 * R);
    BFB_CHECK(bfb_heat_contact_conductance(0.0, 10.0, R, R, 1.9 * R, 0) == 0.0);
}

/* 'stiffness_reference': a static linear contact under a load F overlaps F/k_n; the
 * corrected conductance at k_n equals the conductance at k_ref up to the small-overlap
 * form of R_c (R_c^2 = R delta - delta^2/4), i.e. within delta/(8 R) relative. */
static void test_stiffness_correction(void)
{
    const double k_ref = 1000.0, load = 1.72e-8; /* N: the weight of about one 125 um particle */
    const double stiff[4] = {10.0, 30.0, 100.0, 300.0};
    for (int m = 0; m < 4; ++m) {
        const double kn = stiff[m];
        const double corr = bfb_heat_stiffness_correction(kn, k_ref);
        BFB_CHECK(corr == sqrt(kn / k_ref)); /* the formula itself, to the bit */
        const double soft = bfb_heat_contact_conductance(10.0, 10.0, R, R, 2 * R - load / kn, 0) * corr;
        const double ref = bfb_heat_contact_conductance(10.0, 10.0, R, R, 2 * R - load / k_ref, 0);
        BFB_CHECK_CLOSE(soft, ref, load / kn / (8 * R) * 1.01 + 1e-14);
        BFB_CHECK(fabs(soft / ref - 1.0) < 1e-3); /* these overlaps: 1.7e-9 to 1.7e-11 m */
    }
    BFB_CHECK(bfb_heat_stiffness_correction(10.0, 0.0) == 1.0);  /* off */
    BFB_CHECK(bfb_heat_stiffness_correction(0.0, 1000.0) == 1.0); /* no k_n: nothing to scale */
    BFB_CHECK(bfb_heat_stiffness_correction(1000.0, 1000.0) == 1.0);
}

static void test_pgp_against_quadrature(void)
{
    const bfb_heat_lens lens = {0.2, 1e-4};
    const double radii[4][2] = {{R, R}, {R, 0.8 * R}, {0.5 * R, R}, {R, 0.3 * R}};
    /* gaps in units of d_b (the larger diameter); negative: overlaps */
    const double gaps[] = {1e-6, 3e-6, 1e-5, 5e-5, 9.9e-5, 1e-4, 1.01e-4, 3e-4, 1e-3, 3e-3,
                           1e-2, 0.03, 0.05, 0.1, 0.15, 0.19, 0.199,
                           -1e-9, -1e-7, -1e-6, -1e-5, -1e-4, -1e-3, -1e-2, -0.03};
    double worst = 0.0;
    for (int k = 0; k < 4; ++k)
        for (size_t m = 0; m < sizeof gaps / sizeof gaps[0]; ++m) {
            const double ri = radii[k][0], rj = radii[k][1], db = 2.0 * fmax(ri, rj);
            const double l = ri + rj + gaps[m] * db;
            if (l >= bfb_heat_pgp_range(ri, rj, &lens)) continue; /* ratio 0.3: lens ends earlier */
            const double got = bfb_heat_pgp_integral(ri, rj, l, &lens);
            const double ref = reference_pgp(ri, rj, l, lens.lens, lens.min_gap);
            BFB_CHECK(got > 0.0);
            BFB_CHECK_CLOSE(got, ref, 1e-8);
            worst = fmax(worst, fabs(got - ref) / ref);
        }
    printf("pgp closed form vs adaptive quadrature: worst relative difference %.2e (gaps 1e-6 d .. 0.199 d, overlaps 1e-9 d .. 0.03 d)\n", worst);
    /* a smaller minimum conduction distance and a thicker lens */
    const bfb_heat_lens lens2 = {0.5, 1e-7};
    for (size_t m = 0; m < sizeof gaps / sizeof gaps[0]; ++m) {
        const double l = 2 * R + gaps[m] * 2 * R;
        const double ref = reference_pgp(R, 0.7 * R, l - 0.3 * R, lens2.lens, lens2.min_gap);
        BFB_CHECK_CLOSE(bfb_heat_pgp_integral(R, 0.7 * R, l - 0.3 * R, &lens2), ref, 1e-8);
    }
}

/* The tabulated lens integral (fix heat/gran/bfb's fast path): within 1e-12 of the closed
 * form (relative to max(I, 1e-3 I(contact))) on a dense sweep through every segment, within 1e-8 of the quadrature where the
 * closed form is checked above, exactly 0 beyond the lens, and continuous at contact. */
static void test_pgp_table(void)
{
    const bfb_heat_lens lenses[3] = {{0.2, 1e-4}, {0.5, 1e-7}, {0.2, 1e-3}};
    /* at min_gap 1e-7 the closed form itself has round-off of about 1e-11 (its clamped
     * part is a difference over s = 1e-7 d): the table is checked to 1e-10 there */
    const double tols[3] = {1e-12, 1e-10, 1e-12};
    const double radii[4][2] = {{R, R}, {R, 0.8 * R}, {0.6 * R, R}, {R, 0.3 * R}};
    const double gaps[] = {1e-6, 3e-6, 1e-5, 5e-5, 9.9e-5, 1e-4, 1.01e-4, 3e-4, 1e-3, 3e-3,
                           1e-2, 0.03, 0.05, 0.1, 0.15, 0.19, 0.199,
                           -1e-9, -1e-7, -1e-6, -1e-5, -1e-4, -1e-3, -1e-2, -0.03};
    bfb_heat_pgp_table none;
    BFB_CHECK(!bfb_heat_pgp_table_build(&none, R, 0.3 * R, &lenses[0], 1e-12)); /* kink in the gaps */
    for (int m = 0; m < 3; ++m)
        for (int k = 0; k < 3; ++k) {
            const double ri = radii[k][0], rj = radii[k][1], db = 2.0 * fmax(ri, rj);
            bfb_heat_pgp_table t;
            const int built = bfb_heat_pgp_table_build(&t, ri, rj, &lenses[m], tols[m]);
            if (m == 1 && k > 0) { /* lens 0.5: the equator kink lies in the gaps (closed form) */
                BFB_CHECK(!built);
                continue;
            }
            BFB_CHECK(built);
            if (!built) continue;
            BFB_CHECK(t.max_rel_error <= tols[m]);
            /* the home cell holds w = 0, and [home_lo, home_hi) is exactly where the
             * evaluation finds it (the four-pair path tests these bounds instead) */
            BFB_CHECK(t.home == bfb_heat_pgp_table_near_cell(&t, 0.0));
            BFB_CHECK(t.home_lo < 0.0 && t.home_hi > 0.0 && t.home_hi <= t.w_s && t.home_lo >= t.w_lo);
            BFB_CHECK(bfb_heat_pgp_table_near_cell(&t, t.home_lo) == t.home);
            BFB_CHECK(bfb_heat_pgp_table_near_cell(&t, nextafter(t.home_hi, 0.0)) == t.home);
            BFB_CHECK(t.home_lo == t.w_lo || bfb_heat_pgp_table_near_cell(&t, nextafter(t.home_lo, -1.0)) != t.home);
            BFB_CHECK(t.home_hi == t.w_s || bfb_heat_pgp_table_near_cell(&t, t.home_hi) != t.home);
            double worst = 0.0, largest = 0.0;
            const double lo = ri + rj - 0.2 * fmin(ri, rj), hi = bfb_heat_pgp_range(ri, rj, &lenses[m]) * 1.01;
            for (int n = 0; n <= 200000; ++n) {
                /* uniform in l, and geometric in the gap (the cells near s are small) */
                const double l = n % 2 ? lo + (hi - lo) * n / 200000.0
                                       : ri + rj + t.s * pow(1.0 + t.x_end / t.s, n / 200000.0) - t.s * 0.5;
                const double exact = bfb_heat_pgp_integral(ri, rj, l, &lenses[m]);
                const double got = bfb_heat_pgp_table_integral(&t, l);
                largest = fmax(largest, exact);
                if (exact == 0.0) { BFB_CHECK(got == 0.0); continue; }
                worst = fmax(worst, fabs(got - exact) / fmax(exact, t.floor));
            }
            BFB_CHECK(worst <= tols[m]);
            /* max_integral bounds I (twice its sampled maximum; the sweep finds no more) */
            BFB_CHECK(largest <= 0.5 * t.max_integral * (1.0 + 1e-9));
            if (m == 0) {
                for (size_t g = 0; g < sizeof gaps / sizeof gaps[0]; ++g) {
                    const double l = ri + rj + gaps[g] * db;
                    if (l >= bfb_heat_pgp_range(ri, rj, &lenses[m])) continue;
                    BFB_CHECK_CLOSE(bfb_heat_pgp_table_integral(&t, l), reference_pgp(ri, rj, l, 0.2, 1e-4), 1e-8);
                }
                BFB_CHECK(bfb_heat_pgp_table_integral(&t, bfb_heat_pgp_range(ri, rj, &lenses[m])) == 0.0);
                const double at = bfb_heat_pgp_table_integral(&t, ri + rj);
                BFB_CHECK_CLOSE(bfb_heat_pgp_table_integral(&t, (ri + rj) * (1 - 1e-12)), at, 1e-6);
                BFB_CHECK_CLOSE(bfb_heat_pgp_table_integral(&t, (ri + rj) * (1 + 1e-12)), at, 1e-6);
            }
            printf("pgp table r %.2f/%.2f lens %.1f min_gap %.0e: %d+%d cells, build check %.1e, sweep %.1e\n",
                   ri / R, rj / R, lenses[m].lens, lenses[m].min_gap, t.n_near, t.n_open, t.max_rel_error, worst);
            bfb_heat_pgp_table_free(&t);
        }
}

static void test_pgp_beyond_lens_and_continuity(void)
{
    const bfb_heat_lens lens = {0.2, 1e-4};
    /* beyond the lens (gap 0.2 d .. 0.4 d for equal spheres): exactly zero */
    const double range = bfb_heat_pgp_range(R, R, &lens);
    BFB_CHECK_CLOSE(range, 2.4 * R, 1e-15);
    for (double g = 0.2; g <= 0.4 + 1e-12; g += 0.02)
        BFB_CHECK(bfb_heat_pgp_integral(R, R, 2 * R + g * 2 * R, &lens) == 0.0);
    BFB_CHECK(bfb_heat_pgp_integral(R, 0.5 * R, 10 * R, &lens) == 0.0);
    /* and it goes to zero continuously at the lens edge */
    const double near_edge = bfb_heat_pgp_integral(R, R, range * (1 - 1e-9), &lens);
    BFB_CHECK(near_edge >= 0.0 && near_edge < 1e-8 * bfb_heat_pgp_integral(R, R, 2 * R, &lens));

    /* continuous through contact: the values just apart and just overlapping agree */
    const double radii[3][2] = {{R, R}, {R, 0.8 * R}, {0.5 * R, R}};
    for (int k = 0; k < 3; ++k) {
        const double ri = radii[k][0], rj = radii[k][1], db = 2 * fmax(ri, rj);
        const double at = bfb_heat_pgp_integral(ri, rj, ri + rj, &lens);
        for (double eps = 1e-6; eps >= 1e-12; eps *= 0.01) {
            const double apart = bfb_heat_pgp_integral(ri, rj, ri + rj + eps * db, &lens);
            const double over = bfb_heat_pgp_integral(ri, rj, ri + rj - eps * db, &lens);
            /* the jump across contact is O(eps/min_gap) */
            BFB_CHECK(fabs(apart - at) <= 2.0 * eps / lens.min_gap * at);
            BFB_CHECK(fabs(over - at) <= 2.0 * eps / lens.min_gap * at);
        }
        /* and across the clamp at gap = s */
        const double s = lens.min_gap * db;
        const double lo = bfb_heat_pgp_integral(ri, rj, ri + rj + s * (1 - 1e-9), &lens);
        const double hi = bfb_heat_pgp_integral(ri, rj, ri + rj + s * (1 + 1e-9), &lens);
        BFB_CHECK_CLOSE(lo, hi, 1e-8);
        /* monotone: closer conducts more */
        BFB_CHECK(bfb_heat_pgp_integral(ri, rj, ri + rj + 0.01 * db, &lens) <
                  bfb_heat_pgp_integral(ri, rj, ri + rj + 0.001 * db, &lens));
    }
    /* equal spheres: the closed form reduces to pi [ (l/2) ln(g_out/g_in) - (g_out - g_in)/2 ] */
    const double l = 2 * R + 0.01 * 2 * R;
    const double u_out = (2.4 * R - l) * (l + 0.4 * R) * (l - 0.4 * R) * (l + 2.4 * R) / (4 * l * l);
    const double g_out = l - 2 * sqrt(R * R - u_out), g_in = l - 2 * R;
    BFB_CHECK_CLOSE(bfb_heat_pgp_integral(R, R, l, &lens), M_PI * (0.5 * l * log(g_out / g_in) - 0.5 * (g_out - g_in)), 1e-10);
}

static void test_pair_and_exchange(void)
{
    /* antisymmetry and the exact two-body relaxation */
    const double m = 4.0 / 3.0 * M_PI * R * R * R * 1680.0, c = 1000.0;
    bfb_heat_particle a = {R, 900.0, 10.0, 0.05, m * c}, b = {0.8 * R, 300.0, 20.0, 0.07, 2.0 * m * c};
    bfb_heat_pair_model model = {1, BFB_HEAT_CONTACT_PAPER, 1, {0.2, 1e-4}, 1};
    const double l = 1.79 * R;
    bfb_heat_pair_flux ab, ba;
    bfb_heat_pair(&model, &a, &b, l, 1e-4, &ab);
    bfb_heat_pair(&model, &b, &a, l, 1e-4, &ba);
    BFB_CHECK(ab.touching && ba.touching);
    BFB_CHECK(ab.q_pp < 0.0 && ab.q_pgp < 0.0); /* a is hotter: it loses heat */
    BFB_CHECK_CLOSE(ab.q_pp, -ba.q_pp, 1e-14);
    BFB_CHECK_CLOSE(ab.q_pgp, -ba.q_pgp, 1e-14);
    const double h_pp = bfb_heat_contact_conductance(10.0, 20.0, R, 0.8 * R, l, 0);
    const double h_pgp = 0.06 * bfb_heat_pgp_integral(R, 0.8 * R, l, &model.lens);
    const double lambda = (h_pp + h_pgp) * (1 / a.heat_capacity + 1 / b.heat_capacity);
    /* steps of h = 0.3/lambda: dT follows exp(-lambda t) exactly */
    const double h = 0.3 / lambda;
    double ta = a.temperature, tb = b.temperature;
    for (int k = 0; k < 20; ++k) {
        a.temperature = ta; b.temperature = tb;
        bfb_heat_pair_flux f;
        bfb_heat_pair(&model, &a, &b, l, h, &f);
        const double q = f.q_pp + f.q_pgp;
        ta = bfb_heat_advance(ta, q, 1.0 / a.heat_capacity, h);
        tb = bfb_heat_advance(tb, -q, 1.0 / b.heat_capacity, h);
    }
    BFB_CHECK_CLOSE(ta - tb, 600.0 * exp(-lambda * 20 * h), 1e-12);
    BFB_CHECK_CLOSE(ta * a.heat_capacity + tb * b.heat_capacity, 900.0 * a.heat_capacity + 300.0 * b.heat_capacity, 1e-15);
    /* Euler (exact_pair 0) gives (1 - lambda h)^k */
    model.exact_pair = 0;
    ta = 900.0; tb = 300.0;
    const double h2 = 0.01 / lambda;
    for (int k = 0; k < 50; ++k) {
        a.temperature = ta; b.temperature = tb;
        bfb_heat_pair_flux f;
        bfb_heat_pair(&model, &a, &b, l, h2, &f);
        ta = bfb_heat_advance(ta, f.q_pp + f.q_pgp, 1.0 / a.heat_capacity, h2);
        tb = bfb_heat_advance(tb, -(f.q_pp + f.q_pgp), 1.0 / b.heat_capacity, h2);
    }
    BFB_CHECK_CLOSE(ta - tb, 600.0 * pow(1 - 0.01, 50), 1e-12);
    /* modes off: nothing */
    bfb_heat_pair_model off = {0, 0, 0, {0.2, 1e-4}, 1};
    bfb_heat_pair(&off, &a, &b, l, h, &ab);
    BFB_CHECK(ab.q_pp == 0.0 && ab.q_pgp == 0.0);
    /* apart but inside the lens: pgp only */
    bfb_heat_pair(&model, &a, &b, 1.9 * R, h, &ab);
    BFB_CHECK(!ab.touching && ab.q_pp == 0.0 && ab.q_pgp < 0.0);
}

static void test_radiation(void)
{
    const double e = 0.7, t = 1000.0, te = 673.0;
    const double q = bfb_heat_radiation(e, R, t, te);
    BFB_CHECK_CLOSE(q, e * 5.670374419e-8 * 4 * M_PI * R * R * (pow(te, 4) - pow(t, 4)), 1e-14);
    BFB_CHECK(bfb_heat_radiation(e, R, te, te) == 0.0);
    BFB_CHECK(bfb_heat_radiation(e, R, 300.0, te) > 0.0);
    BFB_CHECK(bfb_heat_radiation(0.0, R, 300.0, te) == 0.0);
}

int main(void)
{
    test_quadrature_itself();
    test_contact_radius();
    test_stiffness_correction();
    test_pgp_against_quadrature();
    test_pgp_beyond_lens_and_continuity();
    test_pgp_table();
    test_pair_and_exchange();
    test_radiation();
    return bfb_check_summary("testHeat");
}
