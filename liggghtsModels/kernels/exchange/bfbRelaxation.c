/* Exact exponential integration of the gas-particle relaxations; see bfbRelaxation.h. */
#include "bfbRelaxation.h"

#include "bfbPhi.h"

#include <math.h>

void bfb_relaxation_factors(double z, double *decay, double *phi, double *psi)
{
    *decay = exp(-z);
    *phi = bfb_phi(z);
    *psi = bfb_psi_from_phi(z, *phi);
}

void bfb_exchange_factors(double dt, double mass, double drag_coefficient,
                          double factors[BFB_EXCHANGE_NFACTOR])
{
    const double z = drag_coefficient * dt / mass;
    double e, phi, psi, e_half, phi_half, psi_half;
    bfb_relaxation_factors(z, &e, &phi, &psi);
    bfb_relaxation_factors(0.5 * z, &e_half, &phi_half, &psi_half);
    factors[BFB_EXCHANGE_PHI] = phi;
    factors[BFB_EXCHANGE_C2] = dt * dt / mass * psi;
    factors[BFB_EXCHANGE_E_HALF] = e_half;
    factors[BFB_EXCHANGE_C5] = 0.5 * dt / mass * phi_half;
    factors[BFB_EXCHANGE_E] = e;
    factors[BFB_EXCHANGE_HALF_DT_OVER_M] = 0.5 * dt / mass;
}

void bfb_exchange_coefficients(double dt, double mass, double drag_coefficient,
                               double coef[BFB_EXCHANGE_NCOEF])
{
    double factors[BFB_EXCHANGE_NFACTOR];
    bfb_exchange_factors(dt, mass, drag_coefficient, factors);
    bfb_exchange_coefficients_from_factors(dt, factors, coef);
}

void bfb_exchange_drift(double dt, double mass, double drag_coefficient,
                        const double gas_velocity[3], const double v_start[3],
                        const double f_start[3], double x[3], double v_mid[3])
{
    double coef[BFB_EXCHANGE_NCOEF];
    bfb_exchange_coefficients(dt, mass, drag_coefficient, coef);
    bfb_exchange_drift_coef(coef, gas_velocity, v_start, f_start, x, v_mid);
}

void bfb_exchange_kick(double dt, double mass, double drag_coefficient,
                       const double gas_velocity[3], const double v_start[3],
                       const double f_start[3], const double f_end[3],
                       const double noise[3], double v_end[3], double impulse[3])
{
    double coef[BFB_EXCHANGE_NCOEF];
    bfb_exchange_coefficients(dt, mass, drag_coefficient, coef);
    bfb_exchange_kick_coef(coef, dt, mass, gas_velocity, v_start, f_start, f_end, noise, v_end,
                           impulse);
}

double bfb_ou_amplitude(double velocity_variance, double z)
{
    return sqrt(velocity_variance * -expm1(-2.0 * z));
}

double bfb_exchange_heat_flow(double dt, double heat_capacity, double hA,
                              double particle_temperature, double gas_temperature,
                              double other_heat_flow)
{
    return bfb_exchange_heat_flow_prepared(bfb_phi(hA * dt / heat_capacity), hA,
                                           particle_temperature, gas_temperature,
                                           other_heat_flow);
}

double bfb_exchange_heat_flow_prepared(double phi, double hA, double particle_temperature,
                                       double gas_temperature, double other_heat_flow)
{
    return phi * hA * (gas_temperature - particle_temperature) + (phi - 1.0) * other_heat_flow;
}
