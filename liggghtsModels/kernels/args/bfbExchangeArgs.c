/* fix bfb/exchange's arguments (bfbFixArgs.h; syntax in styles/fix_bfb_exchange.h). */
#include "bfbExchangeInputs.h"
#include "bfbFixArgsShared.h"

#include <math.h>
#include <string.h>

static const char *const allowed =
    "momentum heat integrator drag_coefficient gas_velocity pressure_force gas_temperature hA noise particles gravity";

static const bfb_args_range non_negative_k = {0.0, HUGE_VAL, 0, "a non-negative number (kg/s)", ""};
static const bfb_args_range non_negative_ha = {0.0, HUGE_VAL, 0, "a non-negative number (W/K)", ""};
static const bfb_args_range non_negative_variance = {0.0, HUGE_VAL, 0, "a non-negative number (m2/s2)", ""};
static const bfb_args_range speed = {-BFB_EXCHANGE_MAX_SPEED, BFB_EXCHANGE_MAX_SPEED, 0,
                                     "a number in [-" BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_SPEED) ", " BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_SPEED) "] (m/s)", ""};
static const bfb_args_range force = {-HUGE_VAL, HUGE_VAL, 0, "a number (N)", ""};
static const bfb_args_range temperature = {0.0, BFB_EXCHANGE_MAX_TEMPERATURE, 0, "a number in [0, " BFB_EXCHANGE_TEXT(BFB_EXCHANGE_MAX_TEMPERATURE) "] (K)", ""};

/* The seed word of 'noise <variance> <seed>'. */
static bfb_args_status seed_word(const bfb_args_cursor *c, const char *word, int ranks, int tolerant, int *seed)
{
    if (bfb_park_seed_valid(word, ranks, tolerant, seed)) return BFB_ARGS_OK;
    char rule[96], shown[BFB_ARGS_SHOWN_SIZE];
    bfb_park_seed_rule(ranks, tolerant, rule, sizeof rule);
    return bfb_args_fail(c, BFB_ARGS_BAD_VALUE,
                         "keyword 'noise' needs a seed that is %s (LIGGGHTS's Park-Miller generator; rank r "
                         "draws from seed + r; e.g. 15485863), got '%s'",
                         rule, bfb_args_shown(word, shown));
}

/* One keyword at arg[*i]: its values into o, *i past them. */
static bfb_args_status keyword(const bfb_args_cursor *c, int *i, int ranks, int tolerant, bfb_exchange_args *o)
{
    const char *const *arg = c->arg;
    const char *key = arg[*i];
    bfb_args_status s = BFB_ARGS_OK;
    int which = 0;
    if (!strcmp(key, "momentum") || !strcmp(key, "heat")) {
        if (!(s = bfb_args_need(c, *i, 1, "yes or no")))
            s = bfb_args_yes_no(c, key, arg[*i + 1], key[0] == 'm' ? &o->momentum : &o->heat);
        *i += 2;
    } else if (!strcmp(key, "integrator")) {
        if (!(s = bfb_args_need(c, *i, 1, "exact or explicit")))
            s = bfb_args_choice(c, key, arg[*i + 1], "exact", "explicit", &which);
        o->explicit_integrator = which;
        *i += 2;
    } else if (!strcmp(key, "particles")) {
        if (!(s = bfb_args_need(c, *i, 1, "moving or fixed")))
            s = bfb_args_choice(c, key, arg[*i + 1], "moving", "fixed", &which);
        o->fixed_particles = which;
        *i += 2;
    } else if (!strcmp(key, "drag_coefficient")) {
        if (!(s = bfb_args_need(c, *i, 1, "K (kg/s)"))) s = bfb_args_number(c, key, arg[*i + 1], &non_negative_k, &o->drag_coefficient);
        *i += 2;
    } else if (!strcmp(key, "gas_velocity") || !strcmp(key, "pressure_force")) {
        const int velocity = key[0] == 'g';
        if (!(s = bfb_args_need(c, *i, 3, velocity ? "ux uy uz (m/s)" : "fx fy fz (N)")))
            for (int k = 0; k < 3 && !s; ++k)
                s = velocity ? bfb_args_number(c, key, arg[*i + 1 + k], &speed, &o->gas_velocity[k])
                             : bfb_args_number(c, key, arg[*i + 1 + k], &force, &o->pressure_force[k]);
        *i += 4;
    } else if (!strcmp(key, "gas_temperature")) {
        if (!(s = bfb_args_need(c, *i, 1, "T_g (K)"))) s = bfb_args_number(c, key, arg[*i + 1], &temperature, &o->gas_temperature);
        *i += 2;
    } else if (!strcmp(key, "hA")) {
        if (!(s = bfb_args_need(c, *i, 1, "hA (W/K)")))
            s = bfb_args_number(c, key, arg[*i + 1], &non_negative_ha, &o->heat_transfer_coefficient);
        *i += 2;
    } else if (!strcmp(key, "noise")) {
        if (!(s = bfb_args_need(c, *i, 2, "<velocity variance, m2/s2> <seed>")))
            s = bfb_args_number(c, key, arg[*i + 1], &non_negative_variance, &o->noise_variance);
        if (!s) s = seed_word(c, arg[*i + 2], ranks, tolerant, &o->seed);
        *i += 3;
    } else if (!strcmp(key, "gravity")) {
        if (!(s = bfb_args_gravity(c, *i, 3, o->acceleration))) o->gravity = 1;
        *i += 6;
    } else {
        char shown[BFB_ARGS_SHOWN_SIZE];
        s = bfb_args_fail(c, BFB_ARGS_UNKNOWN_KEYWORD, "unknown keyword '%s'; allowed: %s", bfb_args_shown(key, shown),
                          allowed);
    }
    return s;
}

static bfb_args_status consistent(const bfb_args_cursor *c, const bfb_exchange_args *o)
{
    const int noise = o->noise_variance > 0.0;
    if (!o->momentum && !o->heat)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keywords 'momentum' and 'heat' are both 'no': nothing to exchange");
    if (noise && !o->momentum) return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keyword 'noise' needs 'momentum yes'");
    if (noise && o->explicit_integrator)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keyword 'noise' needs 'integrator exact'");
    if (o->fixed_particles && (o->explicit_integrator || noise))
        return bfb_args_fail(c, BFB_ARGS_CONFLICT,
                             "'particles fixed' takes neither 'integrator explicit' nor 'noise' (with a variance > 0)");
    if (o->gravity && (!o->momentum || o->fixed_particles))
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keyword 'gravity' needs 'momentum yes' and moving particles "
                                                   "(a held bed takes no weight)");
    return BFB_ARGS_OK;
}

bfb_args_status bfb_exchange_args_parse(int narg, const char *const *arg, int ranks, int seed_tolerant,
                                        bfb_exchange_args *out, char *message, size_t size)
{
    const bfb_args_cursor c = {"fix bfb/exchange", narg, arg, message, size};
    if (message && size) message[0] = '\0';
    memset(out, 0, sizeof *out);
    out->momentum = 1;
    for (int i = 0; i < narg;) {
        const bfb_args_status s = keyword(&c, &i, ranks, seed_tolerant, out);
        if (s) return s;
    }
    return consistent(&c, out);
}
