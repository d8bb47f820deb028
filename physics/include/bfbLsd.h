/* Linear spring-dashpot (LSD) contact parameters, Eqs. (10)-(15) of the model paper.
 *
 * The paper prints Eqs. (13)-(15) inconsistently (a sqrt(2 k m) and a missing /4 in
 * t_col; shared/reference/NOTES.md item 2).  This is the consistent damped-oscillator
 * form: with m_eff x'' + eta x' + k x = 0 during contact,
 *     t_col = pi / sqrt(k/m_eff - eta^2/(4 m_eff^2))          (half a damped period)
 *     e     = exp(-eta t_col / (2 m_eff))
 * and inverting,
 *     eta   = 2 sqrt(k m_eff) |ln e| / sqrt(pi^2 + ln^2 e).
 * The tangential damping is the same expression with k_t and e_t.
 *
 * All quantities SI: k in N/m, masses in kg, eta in kg/s, times in s. */
#ifndef BFB_LSD_H
#define BFB_LSD_H

#ifdef __cplusplus
extern "C" {
#endif

enum bfb_lsd_status {
    BFB_LSD_OK = 0,
    BFB_LSD_BAD_STIFFNESS = 1,   /* k <= 0 or not finite */
    BFB_LSD_BAD_RESTITUTION = 2, /* e outside (0, 1] */
    BFB_LSD_BAD_MASS = 3,        /* m <= 0 or NaN (a wall's mass is INFINITY) */
    BFB_LSD_BAD_FRICTION = 4     /* mu < 0 or not finite */
};

/* What a user gives: the paper's parameters. */
typedef struct {
    double normal_stiffness;       /* k_n, N/m */
    double tangential_stiffness;   /* k_t, N/m */
    double normal_restitution;     /* e_n, in (0, 1] */
    double tangential_restitution; /* e_t, in (0, 1] */
    double friction_coefficient;   /* mu, >= 0 */
} bfb_lsd_parameters;

/* What LIGGGHTS's hooke/stiffness needs for one pair of atom types. */
typedef struct {
    double effective_mass;          /* m_eff = m_i m_j/(m_i+m_j), kg; m_i for a wall */
    double normal_stiffness;        /* k_n, N/m */
    double tangential_stiffness;    /* k_t, N/m */
    double normal_damping;          /* eta_n, kg/s ('gamman_abs') */
    double tangential_damping;      /* eta_t, kg/s ('gammat_abs') */
    double normal_damping_rate;     /* eta_n/m_eff, 1/s ('gamman') */
    double tangential_damping_rate; /* eta_t/m_eff, 1/s ('gammat') */
    double friction_coefficient;    /* mu */
    double collision_time;          /* normal t_col, s */
} bfb_lsd_pair;

/* Mass of a sphere, kg, from its radius (m) and density (kg/m^3). */
double bfb_sphere_mass(double radius, double density);

/* m_i m_j/(m_i+m_j); a wall is m_j = INFINITY and gives m_i. */
double bfb_lsd_effective_mass(double mass_i, double mass_j);

/* eta (kg/s) giving restitution e for stiffness k and effective mass m_eff. */
int bfb_lsd_damping(double stiffness, double effective_mass, double restitution,
                    double *damping);

/* t_col (s) of the damped linear contact; +INFINITY if it is overdamped. */
double bfb_lsd_collision_time(double stiffness, double effective_mass, double damping);

/* e of the damped linear contact (the inverse of bfb_lsd_damping). */
double bfb_lsd_restitution(double stiffness, double effective_mass, double damping);

/* All per-pair values for particles of masses m_i, m_j (m_j = INFINITY: a wall). */
int bfb_lsd_pair_compute(const bfb_lsd_parameters *parameters, double mass_i,
                         double mass_j, bfb_lsd_pair *pair);

/* The largest time step (s) the contact resolves: t_col/dt_fraction (fix contact/lsd's
 * 'dt_fraction', 50 by default).  NaN unless t_col > 0 and dt_fraction > 0. */
double bfb_lsd_step_limit(double collision_time, double dt_fraction);

/* The fewest equal sub-steps of an outer step dt_outer (s; the CFD step) that are at
 * most bfb_lsd_step_limit: ceil(dt_outer/limit), at least 1.  0 on invalid input
 * (dt_outer not > 0, or the limit NaN) or if the count would not fit an int. */
int bfb_lsd_substeps(double dt_outer, double collision_time, double dt_fraction);

/* A short English explanation of a status code. */
const char *bfb_lsd_strerror(int status);

#ifdef __cplusplus
}
#endif
#endif
