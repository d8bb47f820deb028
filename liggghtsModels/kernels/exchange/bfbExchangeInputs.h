/* The ranges of fix bfb/exchange's per-atom inputs: what the exact step (bfbRelaxation.h)
 * can integrate without overflow, however the values were set (by the coupling, by
 * 'set ... property/atom', or as the fix's constants).  Each bound is far beyond any
 * physical value; a value beyond it is an overflowed or unset input:
 *
 *   drag coefficient K (kg/s):    finite, K >= 0, K dt/m <= BFB_EXCHANGE_MAX_RATE
 *   gas velocity u (m/s):         each component finite, |u_k| <= BFB_EXCHANGE_MAX_SPEED
 *   pressure force F_p (N):       each component finite, |F_p,k| dt/m <= BFB_EXCHANGE_MAX_SPEED
 *                                 (the velocity it gives in one step)
 *   hA (W/K):                     finite, hA >= 0, hA dt/(m c_p) <= BFB_EXCHANGE_MAX_RATE
 *   gas temperature T_g (K):      finite, 0 <= T_g <= BFB_EXCHANGE_MAX_TEMPERATURE
 *
 * With them every term of the step (z m (u - v), dt F_p/m, hA (T_g - T)) stays finite.
 * Comparisons are written so that NaN fails them. */
#ifndef BFB_EXCHANGE_INPUTS_H
#define BFB_EXCHANGE_INPUTS_H

#include <math.h>

#ifdef __cplusplus
extern "C" {
#endif

/* m/s: the speed of light; no gas or particle velocity comes near it. */
#define BFB_EXCHANGE_MAX_SPEED 299792458.0
/* z = K dt/m or hA dt/(m c_p): e^-z is 0 in double from z = 746 on, so a larger z changes
 * nothing in the step; beyond 1e100 it can only be an overflowed drag or heat law, and
 * its products with the other scales would overflow. */
#define BFB_EXCHANGE_MAX_RATE 1e100
/* K: far above any gas. */
#define BFB_EXCHANGE_MAX_TEMPERATURE 1e6
/* A bound as written above, as a string, for messages. */
#define BFB_EXCHANGE_TEXT_(x) #x
#define BFB_EXCHANGE_TEXT(x) BFB_EXCHANGE_TEXT_(x)

typedef enum {
    BFB_EXCHANGE_INPUT_OK = 0,
    BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT,
    BFB_EXCHANGE_INPUT_GAS_VELOCITY,
    BFB_EXCHANGE_INPUT_PRESSURE_FORCE,
    BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT,
    BFB_EXCHANGE_INPUT_GAS_TEMPERATURE
} bfb_exchange_input;

/* A relaxation coefficient (K or hA) and its z = coefficient * dt_over_inertia
 * (dt/m, or dt/(m c_p)). */
static inline int bfb_exchange_rate_ok(double coefficient, double dt_over_inertia)
{
    return coefficient >= 0.0 && coefficient * dt_over_inertia <= BFB_EXCHANGE_MAX_RATE;
}

/* Index 0..2 of the first component with !(|v_k| scale <= BFB_EXCHANGE_MAX_SPEED), or -1. */
static inline int bfb_exchange_speed_bad(const double v[3], double scale)
{
    for (int k = 0; k < 3; ++k)
        if (!(fabs(v[k]) * scale <= BFB_EXCHANGE_MAX_SPEED)) return k;
    return -1;
}

static inline int bfb_exchange_temperature_ok(double t)
{
    return t >= 0.0 && t <= BFB_EXCHANGE_MAX_TEMPERATURE;
}

/* The momentum inputs of one atom: the first quantity out of range (and in *component
 * the vector component, 0..2, or -1 for a scalar), or BFB_EXCHANGE_INPUT_OK. */
bfb_exchange_input bfb_exchange_check_momentum(double drag_coefficient, const double gas_velocity[3],
                                               const double pressure_force[3], double dt, double mass,
                                               int *component);

/* The heat inputs of one atom; heat_capacity = m c_p (J/K). */
bfb_exchange_input bfb_exchange_check_heat(double hA, double gas_temperature, double dt, double heat_capacity);

/* What the quantity must satisfy, for messages: e.g. "finite, >= 0, with K dt/m <= 1e+100". */
const char *bfb_exchange_input_rule(bfb_exchange_input what);
/* Its symbol and unit: "K", "kg/s" etc. */
const char *bfb_exchange_input_symbol(bfb_exchange_input what);
const char *bfb_exchange_input_unit(bfb_exchange_input what);

#ifdef __cplusplus
}
#endif
#endif
