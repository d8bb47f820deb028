#define _POSIX_C_SOURCE 200809L
#include "options.h"

#include "bfbchem.h"
#include "gas.h"
#include "util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

_Static_assert(BFBCHEM_NSP == 6, "bfb_options.feed_X holds libbfbchem's six species");

static const char *default_species[] = {"CO", "H2", "CH4", "H2O", "CO2", "Ar"};

void bfb_usage(FILE *f)
{
    fprintf(f,
"Usage: bfbBubbles [options]\n"
"Identify bubbles (eps_g > threshold, connected cells) in the time directories of an\n"
"OpenFOAM case and write postProcessing/bubbles/bubbles.h5 and bubbles_summary.csv.\n"
"\n"
"Input\n"
"  -case DIR            case directory (default .)\n"
"  -field NAME          gas-fraction field (default voidfraction)\n"
"  -solidField NAME     read a solid fraction instead; eps_g = 1 - value\n"
"  -T NAME              gas temperature field (default T; skipped if absent)\n"
"  -species A,B,...     mass-fraction fields (default CO,H2,CH4,H2O,CO2,Ar), matched to the\n"
"                       case's thermo species list ignoring case (Ar finds AR)\n"
"  -time LIST           times and ranges, e.g. 0.5:1.5 or 0.1,0.2,1: or :0.3\n"
"  -latestTime          only the latest time\n"
"  -noZero              exclude time 0\n"
"Identification\n"
"  -threshold X         bubble gas where eps_g > X (0.6..0.9, default 0.8)\n"
"  -vertexConnectivity  join cells that share a point (Fig. 1 stencil); default: share a face\n"
"  -freeboard RULE      outlet (default): drop gas regions touching the outlet patch(es);\n"
"                       height: drop regions whose centre (Eq. 26) is at or above the bed\n"
"                       expansion height; none: keep all\n"
"  -outletPatch A,B     outlet patch names (default outlet)\n"
"Bed expansion height (Eq. 31; both rules are written per time)\n"
"  -bedVoidage X        section-mean voidage that marks the bed surface (default 0.8)\n"
"  -bins N              height bins for the section-mean voidage (default: one per cell row)\n"
"  -bedSurface first|top  rule of H_bed (the phases and -freeboard height use it): where the\n"
"                       section-mean voidage first reaches -bedVoidage going up (first, the\n"
"                       paper's rule, default), or the lowest height above which it stays\n"
"                       there (top: gas slugs inside the bed do not stop the scan)\n"
"  -settledTime T       time of the settled bed for H_0 (default: the earliest time with the\n"
"                       field, selected or not)\n"
"  -H0 H                settled bed height (m) instead (e.g. bedStatistics' H0)\n"
"  -phaseThresholds A B solid holdup limits: bubble phase < A <= intermediate <= B < emulsion\n"
"                       (default 0.2 0.4)\n"
"  -vertical x|y|z|-x|-y|-z  upward direction (default: opposite to constant/g, else y)\n"
"Correlations (d_b(h) profile)\n"
"  -U U                 superficial gas velocity (m/s)\n"
"  -Umf U               minimum fluidisation velocity (m/s); or Wen-Yu from:\n"
"  -dp D -rhop R        particle diameter (m) and density (kg/m3), and the gas:\n"
"  -T0 K -feed X        the feed gas at T0 (K): mole fractions, e.g. CO=0.2,H2=0.6,Ar=0.2;\n"
"                       rho_g and mu_g from libbfbchem (ideal gas, Chapman-Enskog)\n"
"  -p P                 gas pressure for -T0/-feed (Pa, default 101325)\n"
"  -rhog R -mug M       gas density (kg/m3) and viscosity (Pa s), overriding libbfbchem's\n"
"  -area A              bed cross-section (m2; default: mesh volume / mesh height)\n"
"  -A0 A                distributor area per orifice for Darton (m2, default 0: porous plate)\n"
"  -profileBins N       height bins of the d_b(h) profile (default 20)\n"
"Statistics and output\n"
"  -average T0:T1       time window of the averages (Eqs. 29-30; default all selected times)\n"
"  -output DIR          output directory (default CASE/postProcessing/bubbles)\n"
"  -writeLabels         write a bubbleLabel field into every time directory\n"
"                       (bubble index, -1 no bubble gas, -2 excluded freeboard gas)\n"
"  -plot                run the plot script on the results (PNG files in the output directory)\n"
"  -quiet               no progress line (notes and errors are still printed)\n"
"  -help                this text\n");
}

static void set_defaults(bfb_options *o, bfb_time_sel *ts)
{
    memset(o, 0, sizeof *o);
    memset(ts, 0, sizeof *ts);
    snprintf(o->case_dir, sizeof o->case_dir, ".");
    snprintf(o->field, sizeof o->field, "voidfraction");
    snprintf(o->Tname, sizeof o->Tname, "T");
    o->nspecies = 6;
    for (int i = 0; i < 6; i++) snprintf(o->species[i], sizeof o->species[i], "%s", default_species[i]);
    o->threshold = 0.8;
    o->freeboard = FB_OUTLET;
    o->noutlets = 1;
    snprintf(o->outlets[0], sizeof o->outlets[0], "outlet");
    o->bed_voidage = 0.8;
    o->settled_time = o->H0_given = NAN;
    o->es_bp = 0.2; o->es_ep = 0.4;
    o->up_axis = -1;
    o->U = o->Umf = o->dp = o->rho_p = o->rho_g = o->mu_g = o->area = NAN;
    o->T0 = NAN;
    o->p_gas = 101325;
    o->A0 = 0;
    o->profile_bins = 20;
    o->avg_t0 = -INFINITY; o->avg_t1 = INFINITY;
}

/* A comma/space separated list into fixed-size names; -1 when there are too many. */
static int split_names(const char *v, char *dst, size_t width, int max, int *n)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", v);
    *n = 0;
    char *save = NULL;
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        if (*n == max) return -1;
        snprintf(dst + width * (size_t)(*n)++, width, "%s", tok);
    }
    return 0;
}

#define NEED() do { if (!v) return bfb_bubbles_fail("option %s needs a value", a); (*i)++; } while (0)
#define NUM(dst) do { NEED(); if (bfb_parse_double(v, &(dst)) < 0) return bfb_bubbles_fail("option %s: '%s' is not a number", a, v); } while (0)

/* Input, identification and bed-height options; 1: not one of them. */
static int parse_identification(int argc, char **argv, int *i, bfb_options *o, bfb_time_sel *ts)
{
    const char *a = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    if (!strcmp(a, "-case")) { NEED(); snprintf(o->case_dir, sizeof o->case_dir, "%s", v); }
    else if (!strcmp(a, "-field")) { NEED(); snprintf(o->field, sizeof o->field, "%s", v); o->solid = 0; }
    else if (!strcmp(a, "-solidField")) { NEED(); snprintf(o->field, sizeof o->field, "%s", v); o->solid = 1; }
    else if (!strcmp(a, "-T")) { NEED(); snprintf(o->Tname, sizeof o->Tname, "%s", v); }
    else if (!strcmp(a, "-species")) {
        NEED();
        if (split_names(v, o->species[0], sizeof o->species[0], BFB_MAX_SPECIES, &o->nspecies) < 0)
            return bfb_bubbles_fail("-species: at most %d fields", BFB_MAX_SPECIES);
        o->species_given = 1;
    }
    else if (!strcmp(a, "-time")) { NEED(); ts->spec = v; }
    else if (!strcmp(a, "-latestTime")) ts->latest = 1;
    else if (!strcmp(a, "-noZero")) ts->nozero = 1;
    else if (!strcmp(a, "-threshold")) {
        NUM(o->threshold);
        /* Section 2.3: bubble boundaries are isosurfaces of eps_g = 0.6..0.8 [38,39]; allow up to 0.9. */
        if (o->threshold < 0.6 || o->threshold > 0.9) return bfb_bubbles_fail("-threshold %g outside 0.6..0.9", o->threshold);
    }
    else if (!strcmp(a, "-vertexConnectivity")) o->vertex = 1;
    else if (!strcmp(a, "-freeboard")) {
        NEED();
        if (!strcmp(v, "outlet")) o->freeboard = FB_OUTLET;
        else if (!strcmp(v, "height")) o->freeboard = FB_HEIGHT;
        else if (!strcmp(v, "none")) o->freeboard = FB_NONE;
        else return bfb_bubbles_fail("-freeboard %s: expected outlet, height or none", v);
    }
    else if (!strcmp(a, "-outletPatch")) {
        NEED();
        if (split_names(v, o->outlets[0], sizeof o->outlets[0], 8, &o->noutlets) < 0)
            return bfb_bubbles_fail("-outletPatch: at most 8 patches");
    }
    else if (!strcmp(a, "-bedVoidage")) NUM(o->bed_voidage);
    else if (!strcmp(a, "-bedSurface")) {
        NEED();
        if (!strcmp(v, "first")) o->bed_from_top = 0;
        else if (!strcmp(v, "top")) o->bed_from_top = 1;
        else return bfb_bubbles_fail("-bedSurface %s: expected first or top", v);
    }
    else if (!strcmp(a, "-settledTime")) NUM(o->settled_time);
    else if (!strcmp(a, "-H0")) {
        NUM(o->H0_given);
        if (o->H0_given < 0) return bfb_bubbles_fail("-H0 %g: a height (m) >= 0", o->H0_given);
    }
    else if (!strcmp(a, "-bins")) {
        double d; NUM(d);
        if (d < 1 || d > 1e6 || d != floor(d)) return bfb_bubbles_fail("-bins: a positive integer, not %s", v);
        o->nbins = (int)d;
    }
    else if (!strcmp(a, "-phaseThresholds")) {
        if (*i + 2 >= argc) return bfb_bubbles_fail("-phaseThresholds needs two values");
        if (bfb_parse_double(argv[*i + 1], &o->es_bp) < 0 || bfb_parse_double(argv[*i + 2], &o->es_ep) < 0)
            return bfb_bubbles_fail("-phaseThresholds: two numbers expected");
        if (!(0 < o->es_bp && o->es_bp < o->es_ep && o->es_ep < 1)) return bfb_bubbles_fail("-phaseThresholds: need 0 < A < B < 1");
        *i += 2;
    }
    else if (!strcmp(a, "-vertical")) {
        NEED();
        const char *p = v; o->up_sign = 1;
        if (*p == '-') { o->up_sign = -1; p++; } else if (*p == '+') p++;
        if (!strcmp(p, "x")) o->up_axis = 0; else if (!strcmp(p, "y")) o->up_axis = 1;
        else if (!strcmp(p, "z")) o->up_axis = 2; else return bfb_bubbles_fail("-vertical %s: expected x, y or z", v);
    }
    else return 1;
    return 0;
}

/* Correlation, statistics and output options; 1: not one of them. */
static int parse_correlations(int argc, char **argv, int *i, bfb_options *o)
{
    const char *a = argv[*i], *v = *i + 1 < argc ? argv[*i + 1] : NULL;
    char err[512];
    if (!strcmp(a, "-U")) NUM(o->U);
    else if (!strcmp(a, "-Umf")) NUM(o->Umf);
    else if (!strcmp(a, "-dp")) NUM(o->dp);
    else if (!strcmp(a, "-rhop")) NUM(o->rho_p);
    else if (!strcmp(a, "-rhog")) NUM(o->rho_g);
    else if (!strcmp(a, "-mug")) NUM(o->mu_g);
    else if (!strcmp(a, "-T0")) NUM(o->T0);
    else if (!strcmp(a, "-p")) { NUM(o->p_gas); o->p_given = 1; }
    else if (!strcmp(a, "-feed")) {
        NEED();
        if (bfb_gas_parse_feed(v, o->feed_X, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
        o->have_feed = 1;
    }
    else if (!strcmp(a, "-area")) NUM(o->area);
    else if (!strcmp(a, "-A0")) NUM(o->A0);
    else if (!strcmp(a, "-profileBins")) {
        double d; NUM(d);
        if (d < 1 || d > 100000 || d != floor(d)) return bfb_bubbles_fail("-profileBins: a positive integer, not %s", v);
        o->profile_bins = (int)d;
    }
    else if (!strcmp(a, "-average")) {
        NEED();
        const char *c = strchr(v, ':');
        if (!c) return bfb_bubbles_fail("-average %s: expected T0:T1", v);
        char b0[64] = "", b1[64] = "";
        snprintf(b0, sizeof b0, "%.*s", (int)(c - v), v);
        snprintf(b1, sizeof b1, "%s", c + 1);
        if (*b0 && bfb_parse_double(b0, &o->avg_t0) < 0) return bfb_bubbles_fail("-average: bad start '%s'", b0);
        if (*b1 && bfb_parse_double(b1, &o->avg_t1) < 0) return bfb_bubbles_fail("-average: bad end '%s'", b1);
    }
    else if (!strcmp(a, "-output")) { NEED(); snprintf(o->out_dir, sizeof o->out_dir, "%s", v); }
    else if (!strcmp(a, "-writeLabels")) o->write_labels = 1;
    else if (!strcmp(a, "-plot")) o->plot = 1;
    else if (!strcmp(a, "-quiet")) o->quiet = 1;
    else return 1;
    return 0;
}

#undef NEED
#undef NUM

/* rho_g, mu_g: libbfbchem's values of the feed at T0 and p, each overridden by -rhog/-mug. */
static int resolve_gas(bfb_options *o)
{
    int given_rho = !isnan(o->rho_g), given_mu = !isnan(o->mu_g);
    snprintf(o->rho_g_source, sizeof o->rho_g_source, given_rho ? "given (-rhog)" : "not available");
    snprintf(o->mu_g_source, sizeof o->mu_g_source, given_mu ? "given (-mug)" : "not available");
    if ((!isnan(o->T0)) != (o->have_feed != 0))
        return bfb_bubbles_fail("%s: the gas properties from libbfbchem need both -T0 (K) and -feed "
                        "(mole fractions, e.g. CO=0.2,H2=0.6,Ar=0.2)", o->have_feed ? "-feed without -T0" : "-T0 without -feed");
    if (!o->have_feed) return o->p_given ? bfb_bubbles_fail("-p is the pressure of the -T0/-feed gas; give those too") : 0;
    double rho, mu;
    char err[1024], feed[256];
    if (bfb_gas_props(o->T0, o->p_gas, o->feed_X, &rho, &mu, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
    bfb_gas_format_feed(o->feed_X, feed, sizeof feed);
    if (!given_rho) {
        o->rho_g = rho;
        snprintf(o->rho_g_source, sizeof o->rho_g_source,
                 "libbfbchem: ideal gas, feed %s at T0 %g K, p %g Pa", feed, o->T0, o->p_gas);
    }
    if (!given_mu) {
        o->mu_g = mu;
        snprintf(o->mu_g_source, sizeof o->mu_g_source,
                 "libbfbchem: Chapman-Enskog, rigorous mixture rule, feed %s at T0 %g K", feed, o->T0);
    }
    return 0;
}

int bfb_options_parse(int argc, char **argv, bfb_options *o, bfb_time_sel *ts)
{
    set_defaults(o, ts);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-help") || !strcmp(a, "--help") || !strcmp(a, "-h")) { bfb_usage(stdout); exit(0); }
        int r = parse_identification(argc, argv, &i, o, ts);
        if (r == 1) r = parse_correlations(argc, argv, &i, o);
        if (r < 0) return -1;
        if (r == 1) { bfb_usage(stderr); return bfb_bubbles_fail("unknown option '%s'", a); }
    }
    if (!o->out_dir[0]) snprintf(o->out_dir, sizeof o->out_dir, "%s/postProcessing/bubbles", o->case_dir);
    return resolve_gas(o);
}
