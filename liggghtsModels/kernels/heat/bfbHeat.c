/* Particle heat transfer kernels (bfbHeat.h): Eq. (8) and Table 1 of the model paper. */
#include "bfbHeat.h"

#include "bfbPhi.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* (a+b-l)(l+a-b)(l-a+b)(l+a+b)/(4 l^2): the squared radius of the circle where spheres of
 * radii a, b at centre distance l meet (Heron-like product form: no cancellation). */
static double circle_radius_sq(double a, double b, double l) { return bfb_heat_circle_radius_sq_inline(a, b, l); }

double bfb_heat_contact_radius(double ri, double rj, double l)
{
    /* One centre inside the other sphere: the intersection is no longer a cap boundary;
     * take the smaller sphere's radius, as LIGGGHTS's heat/gran/conduction does. */
    return bfb_heat_contact_radius_inline(ri, rj, l);
}

double bfb_heat_contact_conductance(double ki, double kj, double ri, double rj, double l, int mode)
{
    /* Table 1 (Batchelor & O'Brien): 4 k_i k_j/(k_i+k_j) R_c.  LIGGGHTS uses sqrt(pi R_c^2). */
    return bfb_heat_contact_conductance_inline(bfb_heat_contact_factor(ki, kj), ri, rj, l, mode);
}

double bfb_heat_pgp_range(double ri, double rj, const bfb_heat_lens *lens)
{
    const double rb = fmax(ri, rj), rs = fmin(ri, rj);
    return rb + lens->lens * 2.0 * rb + rs;
}

double bfb_heat_pgp_integral(double ri, double rj, double l, const bfb_heat_lens *lens)
{
    const double rb = fmax(ri, rj), rs = fmin(ri, rj);
    const double db = 2.0 * rb;
    const double rl = rb + lens->lens * db; /* outer radius of the gas layer around b */
    const double s = lens->min_gap * db;    /* minimum conduction distance */
    if (!(l < rl + rs) || !(l > 0.0) || !(s > 0.0)) return 0.0; /* beyond the lens */

    /* u = r^2 throughout: g(u) = l - a(u) - b(u), a = sqrt(ri^2-u), b = sqrt(rj^2-u). */
    double u_out;
    if (l <= rl - rs) u_out = rs * rs; /* the smaller sphere lies wholly inside the layer */
    else u_out = fmin(circle_radius_sq(rl, rs, l), rs * rs);

    const double delta = l - (ri + rj); /* signed surface gap: < 0 overlapping */
    double u_in, g_in;
    if (delta < 0.0) {
        const double rc = bfb_heat_contact_radius(ri, rj, l);
        u_in = rc * rc; /* R_in = R_c: inside the contact circle q_pp conducts */
        g_in = 0.0;
    } else {
        u_in = 0.0;
        g_in = delta;
    }
    if (!(u_out > u_in)) return 0.0;

    /* Equal spheres (one size class: the common case) share a = b and have D = 0. */
    const int equal = ri == rj;
    const double a_out = sqrt(ri * ri - u_out), b_out = equal ? a_out : sqrt(rj * rj - u_out);
    /* g - delta = (ri - a) + (rj - b) = u/(ri + a) + u/(rj + b): no cancellation. */
    const double g_out = delta + (equal ? 2.0 * u_out / (ri + a_out) : u_out / (ri + a_out) + u_out / (rj + b_out));
    const double s_out = a_out + b_out; /* S = a + b = l - g */
    const double d = (ri - rj) * (ri + rj); /* D = a^2 - b^2 = ri^2 - rj^2, constant */

    double clamp = 0.0, g_lo, s_lo, dg;
    if (g_in < s) {
        /* Where the gap is below s, the integrand is 2 pi r/s: pi (u_s - u_in)/s. */
        if (!(g_out > s)) return M_PI * (u_out - u_in) / s;
        /* u at g = s from the inverse map: S = l - s, a = (S^2 + D)/(2S) and
         * ri - a = (g - delta)(rj - ri + S)/(2S), so u = (ri - a)(ri + a). */
        const double sl = l - s;
        const double a_s = (sl * sl + d) / (2.0 * sl);
        const double u_s = (s - delta) * (rj - ri + sl) / (2.0 * sl) * (ri + a_s);
        clamp = M_PI * (u_s - u_in) / s;
        g_lo = s;
        s_lo = sl;
        dg = g_out - s;
    } else {
        g_lo = g_in; /* = delta, at u = 0 where S = ri + rj */
        s_lo = ri + rj;
        dg = g_out - delta;
    }

    /* pi int_{g_lo}^{g_out} [S/(2g) - D^2/(2 g S^3)] dg with S = l - g, from
     * 1/(g S^3) = 1/(l^3 g) + 1/(l^3 S) + 1/(l^2 S^2) + 1/(l S^3). */
    const double log_g = log1p(dg / g_lo); /* ln(g_out/g_lo) */
    const double smooth = 0.5 * l * log_g - 0.5 * dg;
    if (d == 0.0) return clamp + M_PI * smooth;
    const double log_s = log1p(-dg / s_lo);                                      /* ln(S_out/S_lo) */
    const double inv_s1 = dg / (s_lo * s_out);                                   /* 1/S_out - 1/S_lo */
    const double inv_s2 = dg * (s_lo + s_out) / (s_lo * s_lo * s_out * s_out);  /* 1/S_out^2 - 1/S_lo^2 */
    const double l2 = l * l;
    const double correction = 0.5 * d * d * ((log_g - log_s) / (l2 * l) + inv_s1 / l2 + 0.5 * inv_s2 / l);
    return clamp + M_PI * (smooth - correction);
}

void bfb_heat_pair(const bfb_heat_pair_model *model, const bfb_heat_particle *pi,
                   const bfb_heat_particle *pj, double l, double h, bfb_heat_pair_flux *out)
{
    const int touching = l < pi->radius + pj->radius;
    double h_pp = 0.0, h_pgp = 0.0; /* conductances, W/K */
    if (model->conduction && touching)
        h_pp = bfb_heat_contact_conductance(pi->conductivity, pj->conductivity, pi->radius,
                                            pj->radius, l, model->contact_mode);
    if (model->pgp) {
        /* The lens is shared: the mean of the gas conductivities at the two particles. */
        const double kg = 0.5 * (pi->gas_conductivity + pj->gas_conductivity);
        if (kg > 0.0) h_pgp = kg * bfb_heat_pgp_integral(pi->radius, pj->radius, l, &model->lens);
    }
    double phi = 1.0;
    if (model->exact_pair && (h_pp > 0.0 || h_pgp > 0.0)) {
        const double lambda = (h_pp + h_pgp) * (1.0 / pi->heat_capacity + 1.0 / pj->heat_capacity);
        phi = bfb_phi(lambda * h);
    }
    const double dt = pj->temperature - pi->temperature;
    out->q_pp = h_pp * phi * dt;
    out->q_pgp = h_pgp * phi * dt;
    out->touching = touching;
}

double bfb_heat_radiation(double emissivity, double radius, double temperature, double t_env)
{
    return bfb_heat_radiation_inline(emissivity, radius, temperature, t_env);
}


/* ---- tabulated lens integral (bfbHeat.h) ------------------------------------------------ */
#include <stdlib.h>
#include <string.h>

/* Interpolant of f = G/(w_end - w) (bfbHeat.h) on [a, b] in the variable v (w, or w/w_s
 * if scaled: the open gaps, where G = I) through 8
 * points at the Chebyshev nodes, each moved to the v that the table computes from the l
 * there (bfb_heat_pgp_table_w_of_l, or that times 1/w_s), so that the table reproduces
 * the closed form at the l it is evaluated at; solved for the monomial coefficients in
 * t = (v - centre)/half in long double: cell = {centre, 1/half, a0..aD}. */
static void fit_cell(const bfb_heat_pgp_table *t, double a, double b, int scaled, double *cell)
{
    enum { N = BFB_PGP_TABLE_DEGREE + 1 };
    const double centre = 0.5 * (a + b), inv_half = 2.0 / (b - a);
    long double m[N][N + 1];
    for (int k = 0; k < N; ++k) {
        const long double node = cosl(3.14159265358979323846264338327950288L * (k + 0.5L) / N);
        const double v0 = (double)(centre + node / inv_half);
        const double l = sqrt(t->sum_sq + (scaled ? v0 * t->w_s : v0));
        const double w = bfb_heat_pgp_table_w_of_l(t, l);
        const double v = scaled ? w * t->inv_w_s : w;
        const double span = t->w_end - w;
        const long double tk = ((long double)v - centre) * inv_half;
        long double p = 1.0L;
        for (int d = 0; d < N; ++d, p *= tk) m[k][d] = p;
        /* near contact the table holds G = I + (pi/s) u_in, smooth through contact */
        const double g = bfb_heat_pgp_integral(t->ri, t->rj, l, &t->lens) + (scaled ? 0.0 : bfb_heat_pgp_table_overlap_term(t, w, l));
        m[k][N] = span > 0.0 ? g / (long double)span : 0.0L;
    }
    for (int col = 0; col < N; ++col) { /* Gaussian elimination, partial pivoting */
        int piv = col;
        for (int r = col + 1; r < N; ++r)
            if (fabsl(m[r][col]) > fabsl(m[piv][col])) piv = r;
        for (int d = 0; d <= N; ++d) {
            const long double tmp = m[col][d];
            m[col][d] = m[piv][d];
            m[piv][d] = tmp;
        }
        for (int r = col + 1; r < N; ++r) {
            const long double f = m[r][col] / m[col][col];
            for (int d = col; d <= N; ++d) m[r][d] -= f * m[col][d];
        }
    }
    long double coef[N];
    for (int r = N - 1; r >= 0; --r) {
        long double sum = m[r][N];
        for (int d = r + 1; d < N; ++d) sum -= m[r][d] * coef[d];
        coef[r] = sum / m[r][r];
    }
    cell[0] = centre;
    cell[1] = inv_half;
    for (int d = 0; d < N; ++d) cell[2 + d] = (double)coef[d];
}

/* worst difference of the table against the closed form over one cell's range, relative
 * to max(|I|, 1e-3 I(contact)) (I -> 0 at the end of the lens) */
static double check_cell(const bfb_heat_pgp_table *t, double a, double b, int scaled)
{
    static const double where[11] = {0.0, 0.037, 0.13, 0.21, 0.33, 0.5, 0.61, 0.77, 0.86, 0.97, 1.0};
    double worst = 0.0;
    for (int k = 0; k < 11; ++k) {
        double v = a + where[k] * (b - a);
        if (k == 10) v = nextafter(b, a); /* the cell's end belongs to the next cell */
        const double l = sqrt(t->sum_sq + (scaled ? v * t->w_s : v));
        if (!(l < t->l_end)) continue;
        const double exact = bfb_heat_pgp_integral(t->ri, t->rj, l, &t->lens);
        const double got = bfb_heat_pgp_table_integral_inline(t, l);
        const double scale = fmax(fmax(fabs(exact), fabs(got)), t->floor);
        if (scale > 0.0) worst = fmax(worst, fabs(got - exact) / scale);
        else if (got != exact) worst = INFINITY;
    }
    return worst;
}

void bfb_heat_pgp_table_free(bfb_heat_pgp_table *table)
{
    free(table->cell);
    table->cell = NULL;
    table->home = NULL;
    table->n_near = table->n_open = 0;
}

static double bits_to_double(unsigned long long b)
{
    double v;
    memcpy(&v, &b, sizeof v);
    return v;
}

static unsigned long long double_to_bits(double v)
{
    unsigned long long b;
    memcpy(&b, &v, sizeof b);
    return b;
}

/* The smallest w in (a, b] at which the near-contact cell index reaches 'cell' (it is
 * below at a, at or above at b): the index is a monotone function of w in floating point,
 * so bisection down to neighbouring doubles finds the exact boundary the evaluation has. */
static double near_cell_start(const bfb_heat_pgp_table *t, double a, double b, const double *cell)
{
    while (nextafter(a, b) < b) {
        double mid = a + 0.5 * (b - a);
        if (!(mid > a && mid < b)) mid = nextafter(a, b);
        if (bfb_heat_pgp_table_near_cell(t, mid) >= cell) b = mid;
        else a = mid;
    }
    return b;
}

int bfb_heat_pgp_table_build(bfb_heat_pgp_table *t, double ri, double rj, const bfb_heat_lens *lens, double tol)
{
    memset(t, 0, sizeof *t);
    t->max_rel_error = INFINITY;
    if (!(ri > 0.0) || !(rj > 0.0) || !(lens->lens > 0.0) || !(lens->min_gap > 0.0)) return 0;
    const double rb = fmax(ri, rj), rs = fmin(ri, rj);
    const double rl = rb + lens->lens * 2.0 * rb;
    t->ri = ri;
    t->rj = rj;
    t->equal = ri == rj;
    t->lens = *lens;
    t->sum = ri + rj;
    t->sum_sq = t->sum * t->sum;
    t->l_end = rl + rs; /* as bfb_heat_pgp_integral: I = 0 for l >= rl + rs */
    t->s = lens->min_gap * 2.0 * rb;
    t->x_end = t->l_end - t->sum;
    t->x_lo = -0.1 * rs;
    t->w_end = bfb_heat_pgp_table_w_of_l(t, t->l_end);
    t->w_lo = bfb_heat_pgp_table_w_of_l(t, t->sum + t->x_lo);
    t->w_s = bfb_heat_pgp_table_w_of_l(t, t->sum + t->s);
    t->inv_w_s = 1.0 / t->w_s;
    t->overlap_slope = M_PI / t->s;
    /* the segments must not contain the kinks of the deep-overlap branches (the smaller
     * sphere wholly inside the layer, l <= rl - rs) and must have open gaps past s */
    if (!(rl - rs < t->sum + t->x_lo) || !(t->x_end > 4.0 * t->s)) return 0;
    /* nor the kink where the layer's circle passes the smaller sphere's equator (R_out =
     * r_s, at l^2 = R_L^2 - r_s^2): for r_s/r_b below about 0.5 it lies in the open gaps */
    if (!(rl * rl - rs * rs < (t->sum + t->x_lo) * (t->sum + t->x_lo))) return 0;
    t->floor = 1e-3 * bfb_heat_pgp_integral(ri, rj, t->sum, lens);
    const double y_end = t->w_end * t->inv_w_s;
    for (int level = 0; level < 7; ++level) {
        /* near contact: cells of width h from w_lo, w = 0 in the middle of cell m - 1 */
        const int m = 4 << level, k = 1 + level; /* 2^k cells per octave in the open gaps */
        const double w_lo = t->w_lo, h = -w_lo / (m - 0.5);
        const int n_near = (int)ceil((t->w_s - w_lo) / h);
        t->shift = 52 - k;
        t->base = (long long)(double_to_bits(1.0) >> t->shift);
        const int n_open = (int)((long long)(double_to_bits(y_end) >> t->shift) - t->base) + 1;
        free(t->cell);
        t->cell = (double *)malloc(sizeof(double) * BFB_PGP_TABLE_STRIDE * (size_t)(n_near + n_open));
        if (!t->cell) return 0;
        t->n_near = n_near;
        t->n_open = n_open;
        t->inv_h_near = 1.0 / h;
        double worst = 0.0;
        for (int pass = 0; pass < 2; ++pass) { /* fit every cell, then check every cell */
            for (int c = 0; c < n_near; ++c) {
                const double a = w_lo + c * h, b = c + 1 == n_near ? t->w_s : w_lo + (c + 1) * h;
                if (pass == 0) fit_cell(t, a, b, 0, t->cell + (size_t)c * BFB_PGP_TABLE_STRIDE);
                else worst = fmax(worst, check_cell(t, a, b, 0));
            }
            for (int c = 0; c < n_open; ++c) {
                const double a = bits_to_double((unsigned long long)(t->base + c) << t->shift);
                const double b = fmin(bits_to_double((unsigned long long)(t->base + c + 1) << t->shift), y_end);
                if (pass == 0) fit_cell(t, a, b, 1, t->cell + (size_t)(n_near + c) * BFB_PGP_TABLE_STRIDE);
                else worst = fmax(worst, check_cell(t, a, b, 1));
            }
        }
        t->max_rel_error = worst;
        if (worst <= tol) {
            /* the home cell, the one that holds w = 0, and the exact range of w the
             * evaluation finds in it (within the segment, [w_lo, w_s)) */
            t->home = bfb_heat_pgp_table_near_cell(t, 0.0);
            const double *next = t->home + BFB_PGP_TABLE_STRIDE;
            t->home_lo = t->home == t->cell ? w_lo : near_cell_start(t, w_lo, 0.0, t->home);
            t->home_hi = next == t->cell + (size_t)n_near * BFB_PGP_TABLE_STRIDE ? t->w_s
                                                                                : near_cell_start(t, 0.0, t->w_s, next);
            if (t->home_lo < w_lo) t->home_lo = w_lo;
            /* I is largest about contact: sampled uniformly in l from one centre inside the
             * other sphere (I = 0) to the end of the lens, and geometrically in the gap on
             * both sides of contact and of s; twice that is the bound */
            double largest = 0.0;
            for (int k = 0; k <= 4000; ++k) {
                const double l = rb + (t->l_end - rb) * k / 4000.0;
                largest = fmax(largest, bfb_heat_pgp_integral(ri, rj, l, lens));
            }
            for (int k = -60; k <= 8; ++k)
                for (int side = -1; side <= 1; side += 2) {
                    const double gap = side * t->s * ldexp(1.0, k);
                    largest = fmax(largest, bfb_heat_pgp_integral(ri, rj, t->sum + gap, lens));
                    largest = fmax(largest, bfb_heat_pgp_integral(ri, rj, t->sum + t->s + gap, lens));
                }
            t->max_integral = 2.0 * largest;
            return 1;
        }
    }
    bfb_heat_pgp_table_free(t);
    return 0;
}

double bfb_heat_pgp_table_integral(const bfb_heat_pgp_table *table, double l)
{
    return bfb_heat_pgp_table_integral_inline(table, l);
}
