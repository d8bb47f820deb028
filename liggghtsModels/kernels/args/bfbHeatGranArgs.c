/* fix heat/gran/bfb's arguments (bfbFixArgs.h; syntax in styles/fix_heat_gran_bfb.h). */
#include "bfbFixArgsShared.h"

#include <math.h>
#include <string.h>

static const char *const allowed = "initial_temperature conduction contact_radius pgp gas_conductivity lens min_gap "
                                   "radiation emissivity tenv every integration q_gp pgp_table simd stiffness_reference";

/* Parameters given for a mode that is off are errors: they would silently do nothing. */
typedef struct {
    int contact_radius, gas, lens, emissivity, tenv, stiffness_reference;
} given_keywords;

static bfb_args_status ranged(const bfb_args_cursor *c, int i, double lo, int lo_open, double hi, const char *unit,
                              double *x)
{
    bfb_args_range r = {lo, hi, lo_open, NULL, ""};
    bfb_args_range_text(&r, unit);
    bfb_args_status s = bfb_args_need(c, i, 1, r.what);
    if (!s) s = bfb_args_number(c, c->arg[i], c->arg[i + 1], &r, x);
    return s;
}

/* The keywords with a yes/no value: their flag in o, or NULL. */
static int *yes_no_flag(const char *key, bfb_heat_gran_args *o)
{
    if (!strcmp(key, "conduction")) return &o->conduction;
    if (!strcmp(key, "pgp")) return &o->pgp;
    if (!strcmp(key, "radiation")) return &o->radiation;
    if (!strcmp(key, "q_gp")) return &o->record_gas_flux;
    if (!strcmp(key, "pgp_table")) return &o->pgp_table;
    if (!strcmp(key, "simd")) return &o->simd;
    return NULL;
}

/* '<keyword> <number> | atom <name> [| mean]' of gas_conductivity and tenv. */
static bfb_args_status number_or_atom(const bfb_args_cursor *c, int *i, int mean_allowed, double *x, char *name,
                                      int *mode)
{
    const char *const *arg = c->arg;
    const char *key = arg[*i];
    const char *forms = mean_allowed ? "a number (K), 'atom <property/atom>' or 'mean'"
                                     : "a number (W/(m K)) or 'atom <property/atom>'";
    bfb_args_status s = bfb_args_need(c, *i, 1, forms);
    if (s) return s;
    name[0] = '\0';
    if (!strcmp(arg[*i + 1], "atom")) {
        if (!(s = bfb_args_need(c, *i, 2, "atom <property/atom>"))) s = bfb_args_name(c, key, arg[*i + 2], name);
        *mode = BFB_ARGS_TENV_ATOM;
        *i += 3;
        return s;
    }
    if (mean_allowed && !strcmp(arg[*i + 1], "mean")) {
        *mode = BFB_ARGS_TENV_MEAN;
        *i += 2;
        return BFB_ARGS_OK;
    }
    *mode = BFB_ARGS_TENV_CONSTANT;
    s = ranged(c, *i, 0.0, 0, HUGE_VAL, mean_allowed ? "K" : "W/(m K)", x);
    *i += 2;
    return s;
}

static bfb_args_status every_word(const bfb_args_cursor *c, int i, int *every)
{
    long n = 0;
    bfb_args_status s = bfb_args_need(c, i, 1, "N >= 1 (steps)");
    if (s) return s;
    if (bfb_args_whole_number(c->arg[i + 1], 1, 1000000000L, &n)) {
        *every = (int)n;
        return BFB_ARGS_OK;
    }
    char shown[BFB_ARGS_SHOWN_SIZE];
    return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword 'every' needs a whole number in 1..1000000000, got '%s'",
                         bfb_args_shown(c->arg[i + 1], shown));
}

static bfb_args_status keyword(const bfb_args_cursor *c, int *i, bfb_heat_gran_args *o, given_keywords *g)
{
    const char *const *arg = c->arg;
    const char *key = arg[*i];
    bfb_args_status s = BFB_ARGS_OK;
    int *flag = yes_no_flag(key, o), which = 0, mode = 0;
    if (flag) {
        if (!(s = bfb_args_need(c, *i, 1, "yes or no"))) s = bfb_args_yes_no(c, key, arg[*i + 1], flag);
    } else if (!strcmp(key, "initial_temperature")) {
        s = ranged(c, *i, 0.0, 1, HUGE_VAL, "K", &o->initial_temperature);
    } else if (!strcmp(key, "contact_radius")) {
        if (!(s = bfb_args_need(c, *i, 1, "paper or liggghts")))
            s = bfb_args_choice(c, key, arg[*i + 1], "paper", "liggghts", &which);
        o->contact_radius = which ? BFB_ARGS_CONTACT_RADIUS_LIGGGHTS : BFB_ARGS_CONTACT_RADIUS_PAPER;
        g->contact_radius = 1;
    } else if (!strcmp(key, "integration")) {
        if (!(s = bfb_args_need(c, *i, 1, "exact or euler"))) s = bfb_args_choice(c, key, arg[*i + 1], "exact", "euler", &which);
        o->exact_pair = !which;
    } else if (!strcmp(key, "lens") || !strcmp(key, "min_gap")) {
        const int lens = key[0] == 'l';
        s = ranged(c, *i, 0.0, 1, lens ? 10.0 : 1.0, "of d_p", lens ? &o->lens : &o->min_gap);
        g->lens = 1;
    } else if (!strcmp(key, "stiffness_reference")) {
        s = ranged(c, *i, 0.0, 1, HUGE_VAL, "N/m", &o->stiffness_reference);
        g->stiffness_reference = 1;
    } else if (!strcmp(key, "emissivity")) {
        s = ranged(c, *i, 0.0, 0, 1.0, NULL, &o->emissivity);
        g->emissivity = 1;
    } else if (!strcmp(key, "every")) {
        s = every_word(c, *i, &o->every);
    } else if (!strcmp(key, "gas_conductivity") || !strcmp(key, "tenv")) {
        const int tenv = key[0] == 't';
        s = tenv ? number_or_atom(c, i, 1, &o->tenv, o->tenv_atom, &o->tenv_mode)
                 : number_or_atom(c, i, 0, &o->gas_conductivity, o->gas_conductivity_atom, &mode);
        *(tenv ? &g->tenv : &g->gas) = 1;
        return s; /* *i moved past its own values */
    } else {
        char shown[BFB_ARGS_SHOWN_SIZE];
        return bfb_args_fail(c, BFB_ARGS_UNKNOWN_KEYWORD, "unknown keyword '%s'; allowed: %s",
                             bfb_args_shown(key, shown), allowed);
    }
    *i += 2;
    return s;
}

static bfb_args_status consistent(const bfb_args_cursor *c, const bfb_heat_gran_args *o, const given_keywords *g)
{
    if (!(o->initial_temperature > 0.0))
        return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD, "keyword 'initial_temperature' (K) is required");
    if (g->contact_radius && !o->conduction)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keyword 'contact_radius' needs 'conduction yes'");
    if (g->stiffness_reference && !o->conduction)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keyword 'stiffness_reference' needs 'conduction yes'");
    if ((g->gas || g->lens) && !o->pgp)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keywords 'gas_conductivity', 'lens', 'min_gap' need 'pgp yes'");
    if (o->pgp && !g->gas)
        return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD,
                             "'pgp yes' needs keyword 'gas_conductivity' (W/(m K), or 'atom <property/atom>')");
    if ((g->emissivity || g->tenv) && !o->radiation)
        return bfb_args_fail(c, BFB_ARGS_CONFLICT, "keywords 'emissivity', 'tenv' need 'radiation yes'");
    if (o->radiation && !g->tenv)
        return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD,
                             "'radiation yes' needs keyword 'tenv' (K, 'atom <property/atom>' or 'mean')");
    return BFB_ARGS_OK;
}

bfb_args_status bfb_heat_gran_args_parse(int narg, const char *const *arg, bfb_heat_gran_args *out, char *message,
                                         size_t size)
{
    const bfb_args_cursor c = {"fix heat/gran/bfb", narg, arg, message, size};
    if (message && size) message[0] = '\0';
    memset(out, 0, sizeof *out);
    out->initial_temperature = -1.0; /* required */
    out->contact_radius = BFB_ARGS_CONTACT_RADIUS_PAPER;
    out->gas_conductivity = -1.0;
    out->lens = 0.2;     /* paper: gas layer of 0.2 d_p (its ref. [35]) */
    out->min_gap = 1e-4; /* minimum conduction distance / d_p */
    out->emissivity = 0.7;
    out->tenv_mode = BFB_ARGS_TENV_CONSTANT;
    out->tenv = -1.0;
    out->every = 1;
    out->exact_pair = 1;
    out->pgp_table = out->simd = 1;
    given_keywords g = {0, 0, 0, 0, 0, 0};
    for (int i = 0; i < narg;) {
        const bfb_args_status s = keyword(&c, &i, out, &g);
        if (s) return s;
    }
    return consistent(&c, out, &g);
}
