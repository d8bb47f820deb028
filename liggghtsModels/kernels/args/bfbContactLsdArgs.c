/* fix contact/lsd's arguments (bfbFixArgs.h; syntax in styles/fix_contact_lsd.h). */
#include "bfbFixArgsShared.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const allowed = "kn kt kt_ratio en et mu dt_fraction type wall_type";

static const bfb_args_range positive = {0.0, HUGE_VAL, 1, "a positive number", ""};
static const bfb_args_range stiffness = {0.0, HUGE_VAL, 1, "a positive number (N/m)", ""};
static const bfb_args_range restitution = {0.0, 1.0, 1, "a number in (0, 1]", ""};
static const bfb_args_range friction = {0.0, HUGE_VAL, 0, "a non-negative number", ""};
static const bfb_args_range length = {0.0, HUGE_VAL, 1, "a positive number (m)", ""};
static const bfb_args_range mass_density = {0.0, HUGE_VAL, 1, "a positive number (kg/m3)", ""};

typedef struct {
    int kt, kt_ratio, et; /* given */
    double kt_ratio_value;
} given_keywords;

static bfb_args_status type_number(const bfb_args_cursor *c, const char *key, const char *word, int ntypes, int *t)
{
    long v = 0;
    if (bfb_args_whole_number(word, 1, ntypes, &v)) {
        *t = (int)v;
        return BFB_ARGS_OK;
    }
    char shown[BFB_ARGS_SHOWN_SIZE];
    return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword '%s' needs an atom type 1..%d, got '%s'", key, ntypes,
                         bfb_args_shown(word, shown));
}

/* 'type <t> radius <m> density <kg/m3>' at arg[i]. */
static bfb_args_status size_class(const bfb_args_cursor *c, int i, bfb_contact_lsd_args *o)
{
    const char *const *arg = c->arg;
    bfb_args_status s = bfb_args_need(c, i, 5, "<t> radius <m> density <kg/m3>");
    int t = 0;
    if (!s) s = type_number(c, "type", arg[i + 1], o->ntypes, &t);
    if (!s && (strcmp(arg[i + 2], "radius") || strcmp(arg[i + 4], "density")))
        s = bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "use 'type <t> radius <m> density <kg/m3>' (keyword 'type')");
    if (!s) s = bfb_args_number(c, "radius", arg[i + 3], &length, &o->radius[t]);
    if (!s) s = bfb_args_number(c, "density", arg[i + 5], &mass_density, &o->density[t]);
    if (!s) o->size_given[t] = 1;
    return s;
}

static bfb_args_status keyword(const bfb_args_cursor *c, int *i, bfb_contact_lsd_args *o, given_keywords *g)
{
    const char *const *arg = c->arg;
    const char *key = arg[*i];
    bfb_args_status s = BFB_ARGS_OK;
    if (!strcmp(key, "type")) {
        s = size_class(c, *i, o);
        *i += 6;
        return s;
    }
    if (!strcmp(key, "wall_type")) {
        int t = 0;
        if (!(s = bfb_args_need(c, *i, 1, "<t>")) && !(s = type_number(c, key, arg[*i + 1], o->ntypes, &t)))
            o->is_wall[t] = 1;
        *i += 2;
        return s;
    }
    const bfb_args_range *range = NULL;
    double *target = NULL;
    if (!strcmp(key, "kn")) range = &stiffness, target = &o->kn;
    else if (!strcmp(key, "kt")) range = &stiffness, target = &o->kt, g->kt = 1;
    else if (!strcmp(key, "kt_ratio")) range = &positive, target = &g->kt_ratio_value, g->kt_ratio = 1;
    else if (!strcmp(key, "en")) range = &restitution, target = &o->en;
    else if (!strcmp(key, "et")) range = &restitution, target = &o->et, g->et = 1;
    else if (!strcmp(key, "mu")) range = &friction, target = &o->mu;
    else if (!strcmp(key, "dt_fraction")) range = &positive, target = &o->dt_fraction;
    else {
        char shown[BFB_ARGS_SHOWN_SIZE];
        return bfb_args_fail(c, BFB_ARGS_UNKNOWN_KEYWORD, "unknown keyword '%s'; allowed: %s",
                             bfb_args_shown(key, shown), allowed);
    }
    if (!(s = bfb_args_need(c, *i, 1, range->what))) s = bfb_args_number(c, key, arg[*i + 1], range, target);
    *i += 2;
    return s;
}

static bfb_args_status complete(const bfb_args_cursor *c, bfb_contact_lsd_args *o, const given_keywords *g)
{
    if (o->kn < 0.0) return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD, "keyword 'kn' (N/m) is required");
    if (o->en < 0.0) return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD, "keyword 'en' (in (0, 1]) is required");
    if (o->mu < 0.0) return bfb_args_fail(c, BFB_ARGS_MISSING_KEYWORD, "keyword 'mu' (>= 0) is required");
    if (g->kt && g->kt_ratio) return bfb_args_fail(c, BFB_ARGS_CONFLICT, "give 'kt' or 'kt_ratio', not both");
    for (int t = 1; t <= o->ntypes; ++t)
        if (o->is_wall[t] && o->size_given[t])
            return bfb_args_fail(c, BFB_ARGS_CONFLICT,
                                 "atom type %d is given both 'wall_type %d' and 'type %d radius ... density ...': "
                                 "a wall type has no particle size",
                                 t, t, t);
    if (!g->kt) o->kt = g->kt_ratio_value * o->kn;
    if (!g->et) o->et = o->en;
    return BFB_ARGS_OK;
}

bfb_args_status bfb_contact_lsd_args_parse(int narg, const char *const *arg, int ntypes, bfb_contact_lsd_args *out,
                                           char *message, size_t size)
{
    const bfb_args_cursor c = {"fix contact/lsd", narg, arg, message, size};
    if (message && size) message[0] = '\0';
    memset(out, 0, sizeof *out);
    if (ntypes < 1) return bfb_args_fail(&c, BFB_ARGS_BAD_VALUE, "define it after create_box (there are no atom types yet)");
    out->ntypes = ntypes;
    out->kn = out->en = out->mu = -1.0; /* required: not given yet */
    out->dt_fraction = 50.0;
    const size_t n = (size_t)ntypes + 1;
    out->radius = calloc(n, sizeof *out->radius);
    out->density = calloc(n, sizeof *out->density);
    out->size_given = calloc(n, 1);
    out->is_wall = calloc(n, 1);
    if (!out->radius || !out->density || !out->size_given || !out->is_wall)
        return bfb_args_fail(&c, BFB_ARGS_NO_MEMORY, "out of memory for %d atom types", ntypes);
    given_keywords g = {0, 0, 0, 2.0 / 7.0};
    for (int i = 0; i < narg;) {
        const bfb_args_status s = keyword(&c, &i, out, &g);
        if (s) return s;
    }
    return complete(&c, out, &g);
}

void bfb_contact_lsd_args_free(bfb_contact_lsd_args *args)
{
    free(args->radius);
    free(args->density);
    free(args->size_given);
    free(args->is_wall);
    args->radius = args->density = NULL;
    args->size_given = args->is_wall = NULL;
}
