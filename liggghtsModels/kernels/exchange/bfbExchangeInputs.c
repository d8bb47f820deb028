/* The ranges of fix bfb/exchange's per-atom inputs; see bfbExchangeInputs.h. */
#include "bfbExchangeInputs.h"

#define MAX_RATE BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_RATE)
#define MAX_SPEED BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_SPEED) " m/s"

bfb_exchange_input bfb_exchange_check_momentum(double drag_coefficient, const double gas_velocity[3],
                                               const double pressure_force[3], double dt, double mass,
                                               int *component)
{
    const double dt_over_mass = dt / mass;
    *component = -1;
    if (!bfb_exchange_rate_ok(drag_coefficient, dt_over_mass)) return BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT;
    int k = bfb_exchange_speed_bad(gas_velocity, 1.0);
    if (k >= 0) {
        *component = k;
        return BFB_EXCHANGE_INPUT_GAS_VELOCITY;
    }
    k = bfb_exchange_speed_bad(pressure_force, dt_over_mass);
    if (k >= 0) {
        *component = k;
        return BFB_EXCHANGE_INPUT_PRESSURE_FORCE;
    }
    return BFB_EXCHANGE_INPUT_OK;
}

bfb_exchange_input bfb_exchange_check_heat(double hA, double gas_temperature, double dt, double heat_capacity)
{
    if (!bfb_exchange_rate_ok(hA, dt / heat_capacity)) return BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT;
    if (!bfb_exchange_temperature_ok(gas_temperature)) return BFB_EXCHANGE_INPUT_GAS_TEMPERATURE;
    return BFB_EXCHANGE_INPUT_OK;
}

const char *bfb_exchange_input_rule(bfb_exchange_input what)
{
    switch (what) {
    case BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT: return "finite, >= 0, with K dt/m <= " MAX_RATE;
    case BFB_EXCHANGE_INPUT_GAS_VELOCITY: return "finite, with |u| <= " MAX_SPEED " in each component";
    case BFB_EXCHANGE_INPUT_PRESSURE_FORCE:
        return "finite, with |F_p| dt/m <= " MAX_SPEED " in each component (the velocity it gives in a step)";
    case BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT: return "finite, >= 0, with hA dt/(m c_p) <= " MAX_RATE;
    case BFB_EXCHANGE_INPUT_GAS_TEMPERATURE: return "finite, in [0, " BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_TEMPERATURE) "] K";
    default: return "";
    }
}

const char *bfb_exchange_input_symbol(bfb_exchange_input what)
{
    switch (what) {
    case BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT: return "drag coefficient K";
    case BFB_EXCHANGE_INPUT_GAS_VELOCITY: return "gas velocity u";
    case BFB_EXCHANGE_INPUT_PRESSURE_FORCE: return "pressure force F_p";
    case BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT: return "heat transfer coefficient hA";
    case BFB_EXCHANGE_INPUT_GAS_TEMPERATURE: return "gas temperature T_g";
    default: return "";
    }
}

const char *bfb_exchange_input_unit(bfb_exchange_input what)
{
    switch (what) {
    case BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT: return "kg/s";
    case BFB_EXCHANGE_INPUT_GAS_VELOCITY: return "m/s";
    case BFB_EXCHANGE_INPUT_PRESSURE_FORCE: return "N";
    case BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT: return "W/K";
    case BFB_EXCHANGE_INPUT_GAS_TEMPERATURE: return "K";
    default: return "";
    }
}
