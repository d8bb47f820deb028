/* Exact exponential integration of the gas-particle relaxations; see bfbRelaxation.h. */
#include "bfbRelaxation.h"

#include <math.h>

void bfb_relaxation_factors(double z, double *decay, double *phi, double *psi)
{
    if (z < 1e-4) {
        /* Taylor series: the closed forms cancel catastrophically here. */
        *decay = exp(-z);
        *phi = 1.0 - z / 2.0 + z * z / 6.0 - z * z * z / 24.0;
        *psi = 0.5 - z / 6.0 + z * z / 24.0 - z * z * z / 120.0;
        return;
    }
    const double one_minus_e = -expm1(-z); /* 1 - e^-z without cancellation */
    *decay = 1.0 - one_minus_e;
    *phi = one_minus_e / z;
    *psi = (1.0 - *phi) / z;
}

void bfb_exchange_drift(double dt, double mass, double drag_coefficient,
                        const double gas_velocity[3], const double v_start[3],
                        const double f_start[3], double x[3], double v_mid[3])
{
    double e, phi, psi, e_half, phi_half, psi_half;
    const double z = drag_coefficient * dt / mass;
    bfb_relaxation_factors(z, &e, &phi, &psi);
    bfb_relaxation_factors(0.5 * z, &e_half, &phi_half, &psi_half);
    for (int k = 0; k < 3; ++k) {
        x[k] += dt * phi * v_start[k] + dt * (1.0 - phi) * gas_velocity[k]
                + dt * dt / mass * psi * f_start[k];
        v_mid[k] = e_half * v_start[k] + (1.0 - e_half) * gas_velocity[k]
                   + 0.5 * dt / mass * phi_half * f_start[k];
    }
}

void bfb_exchange_kick(double dt, double mass, double drag_coefficient,
                       const double gas_velocity[3], const double v_start[3],
                       const double f_start[3], const double f_end[3],
                       const double noise[3], double v_end[3], double impulse[3])
{
    double e, phi, psi;
    bfb_relaxation_factors(drag_coefficient * dt / mass, &e, &phi, &psi);
    for (int k = 0; k < 3; ++k) {
        const double f_mean = 0.5 * (f_start[k] + f_end[k]);
        v_end[k] = e * v_start[k] + (1.0 - e) * gas_velocity[k] + dt / mass * phi * f_mean
                   + noise[k];
        impulse[k] = mass * (v_end[k] - v_start[k]) - dt * f_mean;
    }
}

double bfb_ou_amplitude(double velocity_variance, double z)
{
    return sqrt(velocity_variance * -expm1(-2.0 * z));
}

double bfb_exchange_heat_flow(double dt, double heat_capacity, double hA,
                              double particle_temperature, double gas_temperature,
                              double other_heat_flow)
{
    double e, phi, psi;
    bfb_relaxation_factors(hA * dt / heat_capacity, &e, &phi, &psi);
    return phi * hA * (gas_temperature - particle_temperature) + (phi - 1.0) * other_heat_flow;
}
