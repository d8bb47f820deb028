/* Unit tests of the ranges of fix bfb/exchange's per-atom inputs (bfbExchangeInputs.h). */
#include "bfbCheck.h"
#include "bfbExchangeInputs.h"

#include <math.h>
#include <string.h>

int main(void)
{
    const double u[3] = {0.1, 0.2, -0.05}, f[3] = {1e-8, 0, 0}, m = 1.7e-9, dt = 1e-5;
    int k = 9;
    BFB_CHECK(bfb_exchange_check_momentum(1e-5, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_OK && k == -1);
    BFB_CHECK(bfb_exchange_check_momentum(NAN, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT);
    BFB_CHECK(bfb_exchange_check_momentum(INFINITY, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT);
    BFB_CHECK(bfb_exchange_check_momentum(-1e-5, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT);
    BFB_CHECK(bfb_exchange_check_momentum(1e100 * m / dt * 0.99, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_OK);
    BFB_CHECK(bfb_exchange_check_momentum(1e100 * m / dt * 1.01, u, f, dt, m, &k) == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT);
    const double u_bad[3] = {0.0, 0.0, 3e8}, f_bad[3] = {0.0, NAN, 0.0}, f_big[3] = {3e8 * m / dt * 1.01, 0, 0};
    BFB_CHECK(bfb_exchange_check_momentum(1e-5, u_bad, f, dt, m, &k) == BFB_EXCHANGE_INPUT_GAS_VELOCITY && k == 2);
    BFB_CHECK(bfb_exchange_check_momentum(1e-5, u, f_bad, dt, m, &k) == BFB_EXCHANGE_INPUT_PRESSURE_FORCE && k == 1);
    BFB_CHECK(bfb_exchange_check_momentum(1e-5, u, f_big, dt, m, &k) == BFB_EXCHANGE_INPUT_PRESSURE_FORCE && k == 0);
    BFB_CHECK(bfb_exchange_check_momentum(1e-5, u, f, dt, 0.0, &k) == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT); /* m = 0 */
    BFB_CHECK(bfb_exchange_check_heat(1e-3, 673, dt, 1.7e-6) == BFB_EXCHANGE_INPUT_OK);
    BFB_CHECK(bfb_exchange_check_heat(NAN, 673, dt, 1.7e-6) == BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT);
    BFB_CHECK(bfb_exchange_check_heat(1e-3, -1, dt, 1.7e-6) == BFB_EXCHANGE_INPUT_GAS_TEMPERATURE);
    BFB_CHECK(bfb_exchange_check_heat(1e-3, INFINITY, dt, 1.7e-6) == BFB_EXCHANGE_INPUT_GAS_TEMPERATURE);
    BFB_CHECK(strstr(bfb_exchange_input_rule(BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT), "1e100") != NULL);
    BFB_CHECK(!strcmp(bfb_exchange_input_unit(BFB_EXCHANGE_INPUT_PRESSURE_FORCE), "N"));
    return bfb_check_summary("testExchangeInputs");
}
