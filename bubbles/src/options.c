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

/* The physical range of each real-valued option (SI units). A value outside it would turn
 * into NaN, inf or a pinned height downstream, so it is an error naming the option, the
 * value and the range. Ranges that need the mesh or other options (-H0 below the mesh
 * top, -A0 below the bed area, -U above U_mf, -rhog below -rhop, -bins against the cell
 * rows, a non-empty -average window) are checked once those are known (ranges.c). */
typedef struct { const char *name; double lo, hi; int lo_open, hi_open; const char *meaning; } option_range;
static const option_range option_ranges[] = {
    /* Section 2.3: bubble boundaries are isosurfaces of eps_g = 0.6..0.8 [38,39]; allow up to 0.9. */
    {"-threshold", 0.6, 0.9, 0, 0, "the bubble-gas threshold on eps_g"},
    /* 0 marks every section, 1 none: both pin H_bed to the bottom or the top */
    {"-bedVoidage", 0, 1, 1, 1, "the section-mean voidage of the bed surface"},
    {"-settledTime", -INFINITY, INFINITY, 1, 1, "a time (s)"},
    {"-H0", 0, INFINITY, 0, 1, "the settled bed height (m)"},
    {"-U", 0, INFINITY, 1, 1, "the superficial gas velocity (m/s)"},
    {"-Umf", 0, INFINITY, 1, 1, "the minimum fluidisation velocity (m/s)"},
    /* fluidised particles are below 1e-2 m; 0.1 m also catches a diameter given in mm or um */
    {"-dp", 0, 0.1, 1, 0, "the particle diameter (m)"},
    /* the densest solid (osmium) is 22600 kg/m3 */
    {"-rhop", 0, 25000, 1, 0, "the particle density (kg/m3)"},
    {"-rhog", 0, INFINITY, 1, 1, "the gas density (kg/m3)"},
    /* gases are 1e-6..1e-4 Pa s; 1e-3 (water) also catches a value given in cP */
    {"-mug", 0, 1e-3, 1, 0, "the gas viscosity (Pa s)"},
    {"-T0", 0, INFINITY, 1, 1, "the feed temperature (K)"},
    {"-p", 0, INFINITY, 1, 1, "the gas pressure (Pa)"},
    {"-area", 0, INFINITY, 1, 1, "the bed cross-section (m2)"},
    {"-A0", 0, INFINITY, 0, 1, "the distributor area per orifice (m2, 0: porous plate)"},
};

/* A real option value in its range; 0 or -1 (message printed). */
static int parse_ranged(const char *opt, const char *text, double *dst)
{
    const option_range *r = NULL;
    for (size_t k = 0; k < sizeof option_ranges / sizeof option_ranges[0]; k++)
        if (!strcmp(option_ranges[k].name, opt)) r = &option_ranges[k];
    char range[96] = "";
    if (r) snprintf(range, sizeof range, "; %s must lie in %c%g, %g%c", r->meaning, r->lo_open ? '(' : '[', r->lo,
                    r->hi, r->hi_open ? ')' : ']');
    if (bfb_parse_double(text, dst) < 0) return bfb_bubbles_fail("%s %s: not a finite number%s", opt, text, range);
    double x = *dst;
    if (!r || ((r->lo_open ? x > r->lo : x >= r->lo) && (r->hi_open ? x < r->hi : x <= r->hi))) return 0;
    return bfb_bubbles_fail("%s %s: outside the allowed range%s", opt, text, range);
}

#define NEED() do { if (!v) return bfb_bubbles_fail("option %s needs a value", a); (*i)++; } while (0)
#define NUM(dst) do { NEED(); if (parse_ranged(a, v, &(dst)) < 0) return -1; } while (0)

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
    else if (!strcmp(a, "-threshold")) NUM(o->threshold);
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
    else if (!strcmp(a, "-H0")) NUM(o->H0_given);
    else if (!strcmp(a, "-bins")) {
        NEED();
        double d;
        if (bfb_parse_double(v, &d) < 0 || d < 1 || d > 1e6 || d != floor(d))
            return bfb_bubbles_fail("-bins %s: the number of height sections must be an integer in [1, 1000000]", v);
        o->nbins = (int)d;
    }
    else if (!strcmp(a, "-phaseThresholds")) {
        if (*i + 2 >= argc) return bfb_bubbles_fail("-phaseThresholds needs two values");
        if (bfb_parse_double(argv[*i + 1], &o->es_bp) < 0 || bfb_parse_double(argv[*i + 2], &o->es_ep) < 0)
            return bfb_bubbles_fail("-phaseThresholds %s %s: two finite numbers expected, the solid-holdup limits "
                                    "A B with 0 < A < B < 1", argv[*i + 1], argv[*i + 2]);
        if (!(0 < o->es_bp && o->es_bp < o->es_ep && o->es_ep < 1))
            return bfb_bubbles_fail("-phaseThresholds %s %s: the solid-holdup limits A B need 0 < A < B < 1",
                                    argv[*i + 1], argv[*i + 2]);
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

#define AVERAGE_ALLOWED "; allowed: T0:T1 with finite times (s) T0 <= T1, either empty for no limit"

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
        NEED();
        double d;
        if (bfb_parse_double(v, &d) < 0 || d < 1 || d > 100000 || d != floor(d))
            return bfb_bubbles_fail("-profileBins %s: the number of d_b(h) bins must be an integer in [1, 100000]", v);
        o->profile_bins = (int)d;
    }
    else if (!strcmp(a, "-average")) {
        NEED();
        const char *c = strchr(v, ':');
        if (!c) return bfb_bubbles_fail("-average %s: expected T0:T1%s", v, AVERAGE_ALLOWED);
        char b0[64] = "", b1[64] = "";
        snprintf(b0, sizeof b0, "%.*s", (int)(c - v), v);
        snprintf(b1, sizeof b1, "%s", c + 1);
        if (*b0 && bfb_parse_double(b0, &o->avg_t0) < 0) return bfb_bubbles_fail("-average %s: start '%s' is not a finite time (s)%s", v, b0, AVERAGE_ALLOWED);
        if (*b1 && bfb_parse_double(b1, &o->avg_t1) < 0) return bfb_bubbles_fail("-average %s: end '%s' is not a finite time (s)%s", v, b1, AVERAGE_ALLOWED);
        if (o->avg_t0 > o->avg_t1)
            return bfb_bubbles_fail("-average %s: an empty window, the start must not exceed the end%s", v,
                                    AVERAGE_ALLOWED);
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
    if (bfb_gas_props(o->T0, o->p_gas, o->feed_X, &rho, &mu, err, sizeof err) < 0)
        return bfb_bubbles_fail("%s", err);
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

/* The gas must be lighter than the particles (Wen-Yu's (rho_p - rho_g) g would turn
 * negative: no U_mf, a NaN profile). */
static int check_densities(const bfb_options *o)
{
    if (isnan(o->rho_g) || isnan(o->rho_p) || o->rho_g < o->rho_p) return 0;
    return bfb_bubbles_fail("-rhop %g kg/m3: the particles must be denser than the gas, rho_g = %g kg/m3 (%s); "
                            "allowed: -rhop in (%g, 25000]", o->rho_p, o->rho_g, o->rho_g_source, o->rho_g);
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
    if (resolve_gas(o) < 0) return -1;
    return check_densities(o);
}
