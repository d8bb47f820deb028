/* Linear spring-dashpot contact parameters; see bfbLsd.h for the equations. */
#include "bfbLsd.h"

#include <limits.h>
#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

double bfb_sphere_mass(double radius, double density)
{
    return 4.0 / 3.0 * M_PI * radius * radius * radius * density;
}

double bfb_lsd_effective_mass(double mass_i, double mass_j)
{
    if (isinf(mass_j)) return mass_i;
    if (isinf(mass_i)) return mass_j;
    return mass_i * mass_j / (mass_i + mass_j);
}

static int valid_positive(double x) { return isfinite(x) && x > 0.0; }

int bfb_lsd_damping(double stiffness, double effective_mass, double restitution,
                    double *damping)
{
    if (!valid_positive(stiffness)) return BFB_LSD_BAD_STIFFNESS;
    if (!valid_positive(effective_mass)) return BFB_LSD_BAD_MASS;
    if (!(restitution > 0.0 && restitution <= 1.0)) return BFB_LSD_BAD_RESTITUTION;
    const double log_e = log(restitution); /* <= 0 */
    *damping = 2.0 * sqrt(stiffness * effective_mass) * fabs(log_e)
               / sqrt(M_PI * M_PI + log_e * log_e);
    return BFB_LSD_OK;
}

double bfb_lsd_collision_time(double stiffness, double effective_mass, double damping)
{
    const double omega0_sq = stiffness / effective_mass;
    const double decay = damping / (2.0 * effective_mass);
    const double omega_sq = omega0_sq - decay * decay;
    if (!(omega_sq > 0.0)) return INFINITY;
    return M_PI / sqrt(omega_sq);
}

double bfb_lsd_restitution(double stiffness, double effective_mass, double damping)
{
    const double t_col = bfb_lsd_collision_time(stiffness, effective_mass, damping);
    if (isinf(t_col)) return 0.0;
    return exp(-damping * t_col / (2.0 * effective_mass));
}

int bfb_lsd_pair_compute(const bfb_lsd_parameters *p, double mass_i, double mass_j,
                         bfb_lsd_pair *pair)
{
    if (!(mass_i > 0.0) || !(mass_j > 0.0) || (isinf(mass_i) && isinf(mass_j)))
        return BFB_LSD_BAD_MASS;
    if (!(isfinite(p->friction_coefficient) && p->friction_coefficient >= 0.0))
        return BFB_LSD_BAD_FRICTION;
    if (!valid_positive(p->tangential_stiffness)) return BFB_LSD_BAD_STIFFNESS;
    const double m_eff = bfb_lsd_effective_mass(mass_i, mass_j);
    double eta_n, eta_t;
    int status = bfb_lsd_damping(p->normal_stiffness, m_eff, p->normal_restitution, &eta_n);
    if (status) return status;
    status = bfb_lsd_damping(p->tangential_stiffness, m_eff, p->tangential_restitution, &eta_t);
    if (status) return status;
    pair->effective_mass = m_eff;
    pair->normal_stiffness = p->normal_stiffness;
    pair->tangential_stiffness = p->tangential_stiffness;
    pair->normal_damping = eta_n;
    pair->tangential_damping = eta_t;
    pair->normal_damping_rate = eta_n / m_eff;
    pair->tangential_damping_rate = eta_t / m_eff;
    pair->friction_coefficient = p->friction_coefficient;
    pair->collision_time = bfb_lsd_collision_time(p->normal_stiffness, m_eff, eta_n);
    return BFB_LSD_OK;
}

double bfb_lsd_step_limit(double collision_time, double dt_fraction)
{
    if (!(collision_time > 0.0) || !valid_positive(dt_fraction)) return NAN;
    return collision_time / dt_fraction;
}

int bfb_lsd_substeps(double dt_outer, double collision_time, double dt_fraction)
{
    const double limit = bfb_lsd_step_limit(collision_time, dt_fraction);
    if (!valid_positive(dt_outer) || isnan(limit)) return 0;
    const double n = ceil(dt_outer / limit);
    if (!(n < (double)INT_MAX)) return 0;
    return n < 1.0 ? 1 : (int)n;
}

const char *bfb_lsd_strerror(int status)
{
    switch (status) {
    case BFB_LSD_OK: return "no error";
    case BFB_LSD_BAD_STIFFNESS: return "stiffness must be positive and finite (N/m)";
    case BFB_LSD_BAD_RESTITUTION: return "coefficient of restitution must be in (0, 1]";
    case BFB_LSD_BAD_MASS: return "particle mass must be positive (a wall is infinite)";
    case BFB_LSD_BAD_FRICTION: return "friction coefficient must be >= 0 and finite";
    default: return "unknown status";
    }
}
