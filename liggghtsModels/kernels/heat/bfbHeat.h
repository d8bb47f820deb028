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

/* Exact two-body factor phi(x) = (1 - exp(-x))/x, x = lambda h >= 0 (phi(0) = 1).
 * Two bodies of heat capacities C_i, C_j joined by a conductance H relax as
 * dT/dt = -lambda dT with lambda = H (1/C_i + 1/C_j); the heat passed over a time h is
 * exactly H dT_0 h phi(lambda h).  Used so that a pair's exchange over a sub-cycle of
 * N steps is exact for an isolated pair and never overshoots its equilibrium. */
double bfb_heat_exchange_factor(double x);

/* One pair: what particle i receives (W); particle j receives the negative, so the sum
 * over all pairs is zero to round-off. */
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

/* Radiation of Table 1, q_rad = e sigma A (T_env^4 - T^4), A = 4 pi r^2 (W). */
double bfb_heat_radiation(double emissivity, double radius, double temperature, double t_env);

/* Explicit update of one particle over h: T + h (q_total)/(m c_p). */
double bfb_heat_advance(double temperature, double q_total, double heat_capacity, double h);

#ifdef __cplusplus
}
#endif
#endif
