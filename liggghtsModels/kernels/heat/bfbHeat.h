/* Particle heat transfer of the model paper: the conductive and radiative terms of Eq. (8),
 *     m_i c_p,i dT_i/dt = q_gp,i + q_pp,i + q_pgp,i + q_rad,i,
 * with the expressions of Table 1 (the misprints corrected as in shared/reference/NOTES.md
 * items 3 and 4).  q_gp (convection) belongs to the gas-particle exchange fix.
 *
 * All SI: lengths m, temperatures K, conductivities W/(m K), conductances W/K, heat
 * capacities J/K, fluxes W, times s.  No LIGGGHTS dependency; unit-tested on its own. */
#ifndef BFB_HEAT_H
#define BFB_HEAT_H

#ifdef __cplusplus
extern "C" {
#endif

/* Stefan-Boltzmann constant, W/(m^2 K^4) (CODATA 2018, exact). */
#define BFB_STEFAN_BOLTZMANN 5.670374419e-8

/* How the contact conduction q_pp = 4 k_i k_j/(k_i+k_j) L (T_j - T_i) takes its length L. */
enum bfb_heat_contact_mode {
    BFB_HEAT_CONTACT_PAPER = 0,   /* L = R_c, the contact radius (Table 1, Batchelor-O'Brien) */
    BFB_HEAT_CONTACT_LIGGGHTS = 1 /* L = sqrt(A) = sqrt(pi) R_c, as LIGGGHTS's heat/gran/conduction */
};

/* Radius of the circle where spheres of radii ri, rj at centre distance l intersect
 * (NOTES.md item 3): R_c = sqrt(R_j^2 - ((R_j^2 - R_i^2 + l^2)/(2 l))^2), evaluated in the
 * product form R_c^2 = (ri+rj-l)(l+ri-rj)(l-ri+rj)(l+ri+rj)/(4 l^2), which has no
 * cancellation at small overlaps.  0 if l >= ri+rj; min(ri, rj) if one centre lies inside
 * the other sphere (l < max(ri, rj)), as LIGGGHTS does. */
double bfb_heat_contact_radius(double ri, double rj, double l);

/* Contact conductance H_pp (W/K) of Table 1: 4 k_i k_j/(k_i+k_j) L with L from 'mode';
 * 0 if not touching or if either conductivity is 0. */
double bfb_heat_contact_conductance(double ki, double kj, double ri, double rj, double l, int mode);

/* Particle-gas-particle lens model (Table 1; NOTES.md item 4; Rong & Horio 1999, Cheng et
 * al. 1999, as in MFiX's DES_CONDUCTION):
 *     q_pgp = k_g (T_j - T_i) * I,   I = int_{R_in}^{R_out} 2 pi r / max(s, g(r)) dr,
 *     g(r) = l - sqrt(ri^2 - r^2) - sqrt(rj^2 - r^2)   (the axial gas gap at radius r)
 * - the lens: the larger particle b is wrapped by a gas layer of thickness lens*d_b
 *   (the paper: 0.2 d_p, its ref. [35]); R_out is the radius of the circle where that
 *   layer's outer sphere (radius R_L = r_b + lens d_b) cuts the smaller sphere, at most
 *   min(ri, rj); beyond l = R_L + r_s the lens does not reach and I = 0;
 * - R_in = R_c (the contact circle, where q_pp takes over) when overlapping, else 0;
 * - s = min_gap * d_b is the minimum conduction distance (MFiX's DES_MIN_COND_DIST): the
 *   gap is never taken below s.  This bounds the logarithmic singularity of the touching
 *   lens, and because R_in = R_c -> 0 and g(0) = l - ri - rj -> 0 together, I is finite and
 *   continuous through the moment of contact (a kink, not a jump).
 * I (m) is evaluated in closed form: along the lens g(u = r^2) is monotone and invertible,
 * du/dg = (S^4 - D^2)/(2 S^3) with S = l - g, D = ri^2 - rj^2, so
 *     I = pi [ (u_s - u_in)/s + int_{max(s, g_in)}^{g_out} (S/(2g) - D^2/(2 g S^3)) dg ],
 * which integrates to logarithms and powers (see bfbHeat.c). */
typedef struct {
    double lens;    /* gas layer thickness / d_b, default 0.2 */
    double min_gap; /* minimum conduction distance s / d_b, default 1e-4 */
} bfb_heat_lens;

double bfb_heat_pgp_integral(double ri, double rj, double l, const bfb_heat_lens *lens);

/* The largest centre distance at which the lens conducts: R_L + r_s (m). */
double bfb_heat_pgp_range(double ri, double rj, const bfb_heat_lens *lens);

/* Tabulated lens integral for one size pair: the fast path of fix heat/gran/bfb (the
 * closed form above costs a logarithm, two square roots and several divisions per pair).
 * The table's variable is w = l^2 - (ri + rj)^2 (m^2), which a pair loop has from the
 * squared distance without a square root; w_end = l_end^2 - (ri + rj)^2 at the end of the
 * lens, l_end = R_L + r_s.  With x = l - (ri + rj) the signed gap, two segments end at
 * the kinks of I:
 * - near contact, x in [x_lo, s), x_lo = -0.1 r_s (deeper overlaps use the closed form):
 *   wherever the gap is below s, including the contact itself.  There I has a kink at
 *   contact, where R_in jumps from 0 to R_c: I = G - (pi/s) u_in, u_in = R_c^2 when
 *   overlapping, 0 apart, and G = pi [u_s/s + the integral from s] is smooth through
 *   contact (u_s, where the gap is s, and the integral above s do not depend on R_in).
 *   The table holds G, and the evaluation subtracts (pi/s) R_c^2, for equal spheres
 *   -(pi/(4 s)) w exactly.  Cells uniform in w, one of them centred on w = 0: a packed
 *   bed's pairs, all within a small fraction of s of contact, lie in that one cell
 *   (home_lo <= w < home_hi) on both sides of contact;
 * - the open gaps [s, x_end): cells uniform in log2(w/w_s) (2^k per octave, found from
 *   the bits of w/w_s: no logarithm; w_s is w at x = s).
 * In each cell the table holds f = G/(w_end - w) (smooth and non-zero up to the end of
 * the lens), as a polynomial of degree BFB_PGP_TABLE_DEGREE (a Chebyshev interpolant,
 * stored as monomials in the cell variable t in [-1, 1]).
 * Build doubles the resolution until the table matches the closed form within 'tol'
 * relative to max(I, 1e-3 I(contact)) (I -> 0 at the end of the lens) at 9 points per
 * cell (none of them an interpolation node) and at both cell ends, and returns 0 (no
 * table: use the closed form) if it cannot, or if a kink of I would fall inside a
 * segment (size ratios r_s/r_b below about 0.5 at lens 0.2).  The measured worst relative
 * difference is kept in max_rel_error.  The table gives exactly 0 beyond the lens
 * (w >= w_end), as the closed form does. */
enum { BFB_PGP_TABLE_DEGREE = 7, BFB_PGP_TABLE_STRIDE = BFB_PGP_TABLE_DEGREE + 3 };
/* the evaluation (bfb_heat_pgp_table_w_inline, bfbHeatPairs.c) is written for degree 7 */
typedef char bfb_heat_pgp_table_degree_is_7[BFB_PGP_TABLE_DEGREE == 7 ? 1 : -1];
typedef struct {
    double ri, rj;       /* the size pair, as given */
    int equal;           /* ri == rj: R_c^2 = -w/4 */
    bfb_heat_lens lens;
    double sum, sum_sq;  /* ri + rj (m), its square (m^2) */
    double l_end;        /* R_L + r_s (m) */
    double x_end, x_lo, s; /* m */
    double w_end, w_lo, w_s, inv_w_s; /* m^2, 1/m^2 */
    double overlap_slope; /* pi/s, 1/m */
    int n_near, n_open;  /* cells per segment */
    double inv_h_near;   /* 1/m^2 */
    int shift;           /* open gaps: cell = (bits(w/w_s) >> shift) - base */
    long long base;
    double *cell;        /* (n_near + n_open) x STRIDE: centre, 1/half-width, coefficients a0..aD */
    double home_lo, home_hi; /* m^2: the w the evaluation finds in the near cell that holds w = 0 */
    const double *home;  /* that cell */
    double floor;        /* 1e-3 I(contact): the error scale near the end of the lens */
    double max_integral; /* m: twice the largest I over all l (sampled through both kinks and
                          * the deep overlaps): a bound, so that a pair loop may know that
                          * the exchange factor's argument stays small */
    double max_rel_error;
} bfb_heat_pgp_table;

int bfb_heat_pgp_table_build(bfb_heat_pgp_table *table, double ri, double rj, const bfb_heat_lens *lens,
                             double tol);
void bfb_heat_pgp_table_free(bfb_heat_pgp_table *table);
/* I (m) from the table at centre distance l (m); the closed form for overlaps deeper than
 * x_lo. */
double bfb_heat_pgp_table_integral(const bfb_heat_pgp_table *table, double l);

/* One pair: what particle i receives (W); particle j receives the negative, so the sum
 * over all pairs is zero to round-off.
 * The exact pair exchange: two bodies of heat capacities C_i, C_j joined by a
 * conductance H relax as dT/dt = -lambda dT with lambda = H (1/C_i + 1/C_j); the heat
 * passed over a time h is exactly H dT_0 h phi(lambda h), phi(x) = (1 - e^-x)/x
 * (bfbPhi.h).  So a pair's exchange over a sub-cycle of N steps is exact for an
 * isolated pair and never overshoots its equilibrium. */
typedef struct {
    double radius;           /* m */
    double temperature;      /* K */
    double conductivity;     /* particle k_p, W/(m K) */
    double gas_conductivity; /* k_g at the particle, W/(m K) (the pair uses the mean) */
    double heat_capacity;    /* m c_p, J/K */
} bfb_heat_particle;

typedef struct {
    int conduction;        /* q_pp on */
    int contact_mode;      /* enum bfb_heat_contact_mode */
    int pgp;               /* q_pgp on */
    bfb_heat_lens lens;
    int exact_pair;        /* 1: fluxes times phi(lambda h); 0: explicit Euler (phi = 1) */
} bfb_heat_pair_model;

typedef struct {
    double q_pp;  /* W into i */
    double q_pgp; /* W into i */
    int touching; /* 1 if the spheres overlap */
} bfb_heat_pair_flux;

/* h: the time (s) the flux is applied for (N dt with 'every N'); only used if exact_pair. */
void bfb_heat_pair(const bfb_heat_pair_model *model, const bfb_heat_particle *pi,
                   const bfb_heat_particle *pj, double l, double h, bfb_heat_pair_flux *out);

/* Inline forms of the pair kernels above, for the pair loops of the styles; the exported
 * functions are these, so both give bit-identical results. */
static inline double bfb_heat_circle_radius_sq_inline(double a, double b, double l)
{
    return (a + b - l) * (l + a - b) * (l - a + b) * (l + a + b) / (4.0 * l * l);
}

static inline double bfb_heat_contact_radius_inline(double ri, double rj, double l)
{
    if (!(l < ri + rj)) return 0.0;
    if (l < (ri > rj ? ri : rj)) return ri < rj ? ri : rj;
    const double rc2 = bfb_heat_circle_radius_sq_inline(ri, rj, l);
    return rc2 > 0.0 ? __builtin_sqrt(rc2) : 0.0;
}

/* 4 k_i k_j/(k_i + k_j), or 0 if either is not > 0: the conductivity factor of H_pp. */
static inline double bfb_heat_contact_factor(double ki, double kj)
{
    if (!(ki > 0.0) || !(kj > 0.0)) return 0.0;
    return 4.0 * ki * kj / (ki + kj);
}

/* The contact radius of a softened contact scaled to a reference stiffness: R_c' =
 * R_c (k_n/k_ref)^(1/2).  A linear spring under a load F holds the overlap F/k_n, and
 * R_c^2 = R* delta - delta^2/4 ~ R* delta (R* = r_i r_j/(r_i + r_j), equal spheres
 * R* = r/2, small overlaps), so R_c ~ k_n^(-1/2) for the enduring contacts of a
 * packed bed, where the load is the weight above, not the impact (under impact the
 * peak overlap goes as v sqrt(m/k_n) and R_c ~ k_n^(-1/4); not this correction).
 * LIGGGHTS's heat/gran/conduction 'area_correction' does the same for Hertz contacts
 * with Young's modulus.  H_pp is linear in R_c in both length modes, so the factor
 * scales the conductance; 1 when k_ref <= 0 (off) or k_n is not > 0. */
static inline double bfb_heat_stiffness_correction(double kn, double k_ref)
{
    if (!(k_ref > 0.0) || !(kn > 0.0)) return 1.0;
    return __builtin_sqrt(kn / k_ref);
}

/* H_pp = factor * L(R_c) from the contact radius. */
static inline double bfb_heat_contact_conductance_rc_inline(double factor, double rc, int mode)
{
    if (factor == 0.0 || rc == 0.0) return 0.0;
    const double length = mode == BFB_HEAT_CONTACT_LIGGGHTS ? __builtin_sqrt(3.14159265358979323846 * rc * rc) : rc;
    return factor * length;
}

/* H_pp = factor * L(R_c), factor = bfb_heat_contact_factor(k_i, k_j). */
static inline double bfb_heat_contact_conductance_inline(double factor, double ri, double rj, double l, int mode)
{
    return bfb_heat_contact_conductance_rc_inline(factor, bfb_heat_contact_radius_inline(ri, rj, l), mode);
}

/* R_c for the pair loops, which have the squared distance rsq = l^2 as well: for equal
 * radii R_c^2 = ((ri + rj)^2 - l^2)/4 exactly, taken from rsq alone (no square root, no
 * division; touching where rsq < (ri + rj)^2).  The difference of squares loses nothing
 * the product form keeps: rsq itself carries a rounding of about eps l^2, as does l. */
static inline double bfb_heat_contact_radius_rsq_inline(double ri, double rj, double l, double rsq)
{
    if (ri != rj) return bfb_heat_contact_radius_inline(ri, rj, l);
    const double sum = ri + rj;
    if (!(rsq < sum * sum)) return 0.0;
    if (rsq < ri * ri) return ri;
    const double rc2 = 0.25 * (sum * sum - rsq);
    return rc2 > 0.0 ? __builtin_sqrt(rc2) : 0.0;
}

/* The table's near-contact cell for w (m^2) in [w_lo, w_s) (bfb_heat_pgp_table). */
static inline const double *bfb_heat_pgp_table_near_cell(const bfb_heat_pgp_table *t, double w)
{
    int k = (int)((w - t->w_lo) * t->inv_h_near);
    if (k >= t->n_near) k = t->n_near - 1;
    return t->cell + (long long)k * BFB_PGP_TABLE_STRIDE;
}

/* (pi/s) u_in, what the near-contact segment subtracts from G (bfb_heat_pgp_table): 0
 * apart; overlapping, pi R_c^2/s, for equal spheres -(pi/(4 s)) w exactly (as the pair
 * loops' R_c^2 = ((ri + rj)^2 - l^2)/4), else from the product form at l. */
static inline double bfb_heat_pgp_table_overlap_term(const bfb_heat_pgp_table *t, double w, double l)
{
    if (!(w < 0.0)) return 0.0;
    /* R_c^2 = -w/4 of equal spheres; the quarter is exact, so the four-pair path's
     * (pi/(4 s)) w is the same number */
    return t->overlap_slope * (t->equal ? -0.25 * w : bfb_heat_circle_radius_sq_inline(t->ri, t->rj, l));
}

/* I (m) from the table at w (m^2); l (m) is used by the overlap term of unequal spheres
 * and by the closed form of the overlaps deeper than the table. */
static inline double bfb_heat_pgp_table_w_inline(const bfb_heat_pgp_table *t, double w, double l)
{
    if (!(w < t->w_end)) return 0.0;
    const double *c;
    double v;
    if (w >= t->w_s) {
        const double y = w * t->inv_w_s;
        unsigned long long bits;
        __builtin_memcpy(&bits, &y, sizeof bits);
        long long k = (long long)(bits >> t->shift) - t->base;
        if (k >= t->n_open) k = t->n_open - 1;
        if (k < 0) k = 0;
        c = t->cell + (long long)(t->n_near + k) * BFB_PGP_TABLE_STRIDE;
        v = y;
    } else if (w >= t->w_lo) {
        c = bfb_heat_pgp_table_near_cell(t, w);
        v = w;
    } else {
        return bfb_heat_pgp_integral(t->ri, t->rj, l, &t->lens);
    }
    const double u = (v - c[0]) * c[1];
    /* Estrin's scheme for a0 + a1 u + ... + a7 u^7: three dependent multiply-adds deep
     * instead of Horner's seven (the pair loops wait on this latency); bfbHeatPairs.c's
     * four-pair path evaluates it in the same order. */
    const double *a = c + 2, u2 = u * u, u4 = u2 * u2;
    const double p01 = a[0] + a[1] * u, p23 = a[2] + a[3] * u, p45 = a[4] + a[5] * u, p67 = a[6] + a[7] * u;
    const double p = (p01 + p23 * u2) + (p45 + p67 * u2) * u4;
    /* the four-pair path adds -(pi/(4 s)) min(w, 0), the same: + 0 changes no I >= 0 */
    return p * (t->w_end - w) - bfb_heat_pgp_table_overlap_term(t, w, l);
}

/* w at the centre distance l, as the difference of squares factored (exact to rounding
 * at any gap; a pair loop takes rsq - sum_sq instead, as accurate as its rsq). */
static inline double bfb_heat_pgp_table_w_of_l(const bfb_heat_pgp_table *t, double l)
{
    return (l - t->sum) * (l + t->sum);
}

static inline double bfb_heat_pgp_table_integral_inline(const bfb_heat_pgp_table *t, double l)
{
    return bfb_heat_pgp_table_w_inline(t, bfb_heat_pgp_table_w_of_l(t, l), l);
}

/* Radiation of Table 1, q_rad = e sigma A (T_env^4 - T^4), A = 4 pi r^2 (W). */
double bfb_heat_radiation(double emissivity, double radius, double temperature, double t_env);

/* The same inline, for the per-atom loops (bit-identical: the exported one is this). */
static inline double bfb_heat_radiation_inline(double emissivity, double radius, double temperature, double t_env)
{
    const double area = 4.0 * 3.14159265358979323846 * radius * radius;
    /* T_env^4 - T^4 factored, exact near equilibrium. */
    const double t2 = temperature * temperature, e2 = t_env * t_env;
    const double diff4 = (t_env - temperature) * (t_env + temperature) * (e2 + t2);
    return emissivity * BFB_STEFAN_BOLTZMANN * area * diff4;
}

/* Explicit update of one particle over h: T + h q_total/(m c_p), with 1/(m c_p) given (K/J):
 * the per-atom loops keep the inverse, a product instead of a division per atom.  Inline:
 * a DEM code calls it for every atom at every step. */
static inline double bfb_heat_advance(double temperature, double q_total, double inverse_capacity, double h)
{
    return temperature + h * q_total * inverse_capacity;
}

#ifdef __cplusplus
}
#endif
#endif
