/* Particle heat transfer kernels (bfbHeat.h): Eq. (8) and Table 1 of the model paper. */
#include "bfbHeat.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* (a+b-l)(l+a-b)(l-a+b)(l+a+b)/(4 l^2): the squared radius of the circle where spheres of
 * radii a, b at centre distance l meet (Heron-like product form: no cancellation). */
static double circle_radius_sq(double a, double b, double l)
{
    return (a + b - l) * (l + a - b) * (l - a + b) * (l + a + b) / (4.0 * l * l);
}

double bfb_heat_contact_radius(double ri, double rj, double l)
{
    if (!(l < ri + rj)) return 0.0;
    /* One centre inside the other sphere: the intersection is no longer a cap boundary;
     * take the smaller sphere's radius, as LIGGGHTS's heat/gran/conduction does. */
    if (l < fmax(ri, rj)) return fmin(ri, rj);
    const double rc2 = circle_radius_sq(ri, rj, l);
    return rc2 > 0.0 ? sqrt(rc2) : 0.0;
}

double bfb_heat_contact_conductance(double ki, double kj, double ri, double rj, double l, int mode)
{
    if (!(ki > 0.0) || !(kj > 0.0)) return 0.0;
    const double rc = bfb_heat_contact_radius(ri, rj, l);
    if (rc == 0.0) return 0.0;
    /* Table 1 (Batchelor & O'Brien): 4 k_i k_j/(k_i+k_j) R_c.  LIGGGHTS uses sqrt(pi R_c^2). */
    const double length = mode == BFB_HEAT_CONTACT_LIGGGHTS ? sqrt(M_PI * rc * rc) : rc;
    return 4.0 * ki * kj / (ki + kj) * length;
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

double bfb_heat_exchange_factor(double x)
{
    if (!(x > 0.0)) return 1.0;
    /* 1 - x/2 + x^2/6 - x^3/24; the truncation x^4/120 is below 1e-14 here. */
    if (x < 1e-3) return 1.0 - 0.5 * x * (1.0 - x / 3.0 * (1.0 - 0.25 * x));
    return -expm1(-x) / x;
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
        phi = bfb_heat_exchange_factor(lambda * h);
    }
    const double dt = pj->temperature - pi->temperature;
    out->q_pp = h_pp * phi * dt;
    out->q_pgp = h_pgp * phi * dt;
    out->touching = touching;
}

double bfb_heat_radiation(double emissivity, double radius, double temperature, double t_env)
{
    const double area = 4.0 * M_PI * radius * radius;
    /* T_env^4 - T^4 factored, exact near equilibrium. */
    const double t2 = temperature * temperature, e2 = t_env * t_env;
    const double diff4 = (t_env - temperature) * (t_env + temperature) * (e2 + t2);
    return emissivity * BFB_STEFAN_BOLTZMANN * area * diff4;
}

double bfb_heat_advance(double temperature, double q_total, double heat_capacity, double h)
{
    return temperature + h * q_total / heat_capacity;
}
