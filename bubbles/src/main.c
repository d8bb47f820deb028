/* bfbBubbles: bubble identification and phase analysis of OpenFOAM time
 * directories (Kong et al., section 2.3; statistics Eqs. (24)-(32)).
 * See bubbles/README.md for options, rules and the output format. */
#define _POSIX_C_SOURCE 200809L
#include "bfbBedProfile.h"
#include "bubbles.h"
#include "correlations.h"
#include "foamio.h"
#include "h5out.h"
#include "label.h"
#include "mesh.h"
#include "particles.h"

#include <dirent.h>
#include <stddef.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#ifndef BFB_PYTHON_EXE
#define BFB_PYTHON_EXE "/usr/bin/python3"
#endif
#ifndef BFB_PLOT_SCRIPT
#define BFB_PLOT_SCRIPT "plot_bubbles.py"
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define NQBINS 20 /* solid-holdup bins of width 0.05 for the heat-transfer profile */

static const char *default_species[] = {"CO", "H2", "CH4", "H2O", "CO2", "Ar"};

static int fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "bfbBubbles: error: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return -1;
}

/* Notes (skipped inputs, files written) are printed even with -quiet, which
 * only silences the progress line. */
static void note(const bfb_options *o, const char *fmt, ...)
{
    (void)o;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "bfbBubbles: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
}

static void *xcalloc(size_t n, size_t s)
{
    void *p = calloc(n ? n : 1, s);
    if (!p) { fprintf(stderr, "bfbBubbles: error: out of memory (%zu x %zu bytes)\n", n, s); exit(2); }
    return p;
}

static void *xrealloc(void *p, size_t s)
{
    void *q = realloc(p, s ? s : 1);
    if (!q) { fprintf(stderr, "bfbBubbles: error: out of memory (%zu bytes)\n", s); exit(2); }
    return q;
}

/* ------------------------------------------------------------------ options */

static void usage(FILE *f)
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
"  -species A,B,...     mass-fraction fields (default CO,H2,CH4,H2O,CO2,Ar; absent ones skipped)\n"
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
"  -bedVoidage X        section-mean voidage that marks the bed surface (default 0.8)\n"
"  -bins N              height bins for the section-mean voidage (default: one per cell height)\n"
"  -bedSurface first|top  bed surface where the section-mean voidage first reaches -bedVoidage\n"
"                       going up (first, the paper's rule, default), or the lowest height above\n"
"                       which it stays there (top: gas slugs inside the bed do not stop the scan)\n"
"  -phaseThresholds A B solid holdup limits: bubble phase < A <= intermediate <= B < emulsion\n"
"                       (default 0.2 0.4)\n"
"  -vertical x|y|z|-x|-y|-z  upward direction (default: opposite to constant/g, else y)\n"
"Correlations (d_b(h) profile)\n"
"  -U U                 superficial gas velocity (m/s)\n"
"  -Umf U               minimum fluidisation velocity (m/s); or Wen-Yu from:\n"
"  -dp D -rhop R -rhog R -mug M   particle diameter (m) and densities (kg/m3), gas viscosity (Pa s)\n"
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

typedef struct {
    const char *spec;
    int latest, nozero;
} time_sel;

static int parse_double(const char *s, double *v)
{
    char *e;
    errno = 0;
    *v = strtod(s, &e);
    return (e != s && *e == 0 && errno == 0 && isfinite(*v)) ? 0 : -1;
}

static int parse_args(int argc, char **argv, bfb_options *o, time_sel *ts)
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
    o->es_bp = 0.2; o->es_ep = 0.4;
    o->up_axis = -1;
    o->U = o->Umf = o->dp = o->rho_p = o->rho_g = o->mu_g = o->area = NAN;
    o->A0 = 0;
    o->profile_bins = 20;
    o->avg_t0 = -INFINITY; o->avg_t1 = INFINITY;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED() do { if (!v) return fail("option %s needs a value", a); i++; } while (0)
#define NUM(dst) do { NEED(); if (parse_double(v, &(dst)) < 0) return fail("option %s: '%s' is not a number", a, v); } while (0)
        if (!strcmp(a, "-help") || !strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); exit(0); }
        else if (!strcmp(a, "-case")) { NEED(); snprintf(o->case_dir, sizeof o->case_dir, "%s", v); }
        else if (!strcmp(a, "-field")) { NEED(); snprintf(o->field, sizeof o->field, "%s", v); o->solid = 0; }
        else if (!strcmp(a, "-solidField")) { NEED(); snprintf(o->field, sizeof o->field, "%s", v); o->solid = 1; }
        else if (!strcmp(a, "-T")) { NEED(); snprintf(o->Tname, sizeof o->Tname, "%s", v); }
        else if (!strcmp(a, "-species")) {
            NEED();
            o->nspecies = 0;
            char buf[1024]; snprintf(buf, sizeof buf, "%s", v);
            for (char *tok = strtok(buf, ", "); tok; tok = strtok(NULL, ", ")) {
                if (o->nspecies == BFB_MAX_SPECIES) return fail("-species: at most %d fields", BFB_MAX_SPECIES);
                snprintf(o->species[o->nspecies++], 32, "%s", tok);
            }
        }
        else if (!strcmp(a, "-time")) { NEED(); ts->spec = v; }
        else if (!strcmp(a, "-latestTime")) ts->latest = 1;
        else if (!strcmp(a, "-noZero")) ts->nozero = 1;
        else if (!strcmp(a, "-threshold")) {
            NUM(o->threshold);
            /* Section 2.3: bubble boundaries are isosurfaces of eps_g = 0.6..0.8 [38,39]; allow up to 0.9. */
            if (o->threshold < 0.6 || o->threshold > 0.9) return fail("-threshold %g outside 0.6..0.9", o->threshold);
        }
        else if (!strcmp(a, "-vertexConnectivity")) o->vertex = 1;
        else if (!strcmp(a, "-freeboard")) {
            NEED();
            if (!strcmp(v, "outlet")) o->freeboard = FB_OUTLET;
            else if (!strcmp(v, "height")) o->freeboard = FB_HEIGHT;
            else if (!strcmp(v, "none")) o->freeboard = FB_NONE;
            else return fail("-freeboard %s: expected outlet, height or none", v);
        }
        else if (!strcmp(a, "-outletPatch")) {
            NEED();
            o->noutlets = 0;
            char buf[1024]; snprintf(buf, sizeof buf, "%s", v);
            for (char *tok = strtok(buf, ", "); tok; tok = strtok(NULL, ", ")) {
                if (o->noutlets == 8) return fail("-outletPatch: at most 8 patches");
                snprintf(o->outlets[o->noutlets++], 128, "%s", tok);
            }
        }
        else if (!strcmp(a, "-bedVoidage")) NUM(o->bed_voidage);
        else if (!strcmp(a, "-bedSurface")) {
            NEED();
            if (!strcmp(v, "first")) o->bed_from_top = 0;
            else if (!strcmp(v, "top")) o->bed_from_top = 1;
            else return fail("-bedSurface %s: expected first or top", v);
        }
        else if (!strcmp(a, "-bins")) {
            double d; NUM(d);
            if (d < 1 || d > 1e6 || d != floor(d)) return fail("-bins: a positive integer, not %s", v);
            o->nbins = (int)d;
        }
        else if (!strcmp(a, "-phaseThresholds")) {
            if (i + 2 >= argc) return fail("-phaseThresholds needs two values");
            if (parse_double(argv[i + 1], &o->es_bp) < 0 || parse_double(argv[i + 2], &o->es_ep) < 0)
                return fail("-phaseThresholds: two numbers expected");
            if (!(0 < o->es_bp && o->es_bp < o->es_ep && o->es_ep < 1)) return fail("-phaseThresholds: need 0 < A < B < 1");
            i += 2;
        }
        else if (!strcmp(a, "-vertical")) {
            NEED();
            const char *p = v; o->up_sign = 1;
            if (*p == '-') { o->up_sign = -1; p++; } else if (*p == '+') p++;
            if (!strcmp(p, "x")) o->up_axis = 0; else if (!strcmp(p, "y")) o->up_axis = 1;
            else if (!strcmp(p, "z")) o->up_axis = 2; else return fail("-vertical %s: expected x, y or z", v);
        }
        else if (!strcmp(a, "-U")) NUM(o->U);
        else if (!strcmp(a, "-Umf")) NUM(o->Umf);
        else if (!strcmp(a, "-dp")) NUM(o->dp);
        else if (!strcmp(a, "-rhop")) NUM(o->rho_p);
        else if (!strcmp(a, "-rhog")) NUM(o->rho_g);
        else if (!strcmp(a, "-mug")) NUM(o->mu_g);
        else if (!strcmp(a, "-area")) NUM(o->area);
        else if (!strcmp(a, "-A0")) NUM(o->A0);
        else if (!strcmp(a, "-profileBins")) {
            double d; NUM(d);
            if (d < 1 || d > 100000 || d != floor(d)) return fail("-profileBins: a positive integer, not %s", v);
            o->profile_bins = (int)d;
        }
        else if (!strcmp(a, "-average")) {
            NEED();
            const char *c = strchr(v, ':');
            if (!c) return fail("-average %s: expected T0:T1", v);
            char b0[64] = "", b1[64] = "";
            snprintf(b0, sizeof b0, "%.*s", (int)(c - v), v);
            snprintf(b1, sizeof b1, "%s", c + 1);
            if (*b0 && parse_double(b0, &o->avg_t0) < 0) return fail("-average: bad start '%s'", b0);
            if (*b1 && parse_double(b1, &o->avg_t1) < 0) return fail("-average: bad end '%s'", b1);
        }
        else if (!strcmp(a, "-output")) { NEED(); snprintf(o->out_dir, sizeof o->out_dir, "%s", v); }
        else if (!strcmp(a, "-writeLabels")) o->write_labels = 1;
        else if (!strcmp(a, "-plot")) o->plot = 1;
        else if (!strcmp(a, "-quiet")) o->quiet = 1;
        else { usage(stderr); return fail("unknown option '%s'", a); }
#undef NEED
#undef NUM
    }
    if (!o->out_dir[0]) snprintf(o->out_dir, sizeof o->out_dir, "%s/postProcessing/bubbles", o->case_dir);
    return 0;
}

/* -------------------------------------------------------------------- times */

typedef struct { double t; char name[64]; } time_dir;

static int cmp_time(const void *a, const void *b)
{
    double x = ((const time_dir *)a)->t, y = ((const time_dir *)b)->t;
    return (x > y) - (x < y);
}

/* OpenFOAM's timeSelector matches values within a relative tolerance. */
static int time_eq(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b))); }

static int time_in_spec(double t, const char *spec, int *ok)
{
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", spec);
    *ok = 0;
    char *save = NULL;
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
        char *c = strchr(tok, ':');
        if (c) {
            *c = 0;
            double lo = -INFINITY, hi = INFINITY;
            if (*tok && parse_double(tok, &lo) < 0) return fail("-time: bad range start '%s'", tok);
            if (c[1] && parse_double(c + 1, &hi) < 0) return fail("-time: bad range end '%s'", c + 1);
            if ((t >= lo || time_eq(t, lo)) && (t <= hi || time_eq(t, hi))) *ok = 1;
        } else {
            double v;
            if (parse_double(tok, &v) < 0) return fail("-time: bad time '%s'", tok);
            if (time_eq(t, v)) *ok = 1;
        }
    }
    return 0;
}

static int list_times(const char *case_dir, const time_sel *ts, time_dir **out, int *nout)
{
    DIR *d = opendir(case_dir);
    if (!d) return fail("cannot open case directory %s: %s", case_dir, strerror(errno));
    time_dir *v = NULL;
    int n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        double t;
        if (strlen(e->d_name) >= 64 || parse_double(e->d_name, &t) < 0) continue;
        char p[1200];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", case_dir, e->d_name);
        if (stat(p, &st) != 0 || !S_ISDIR(st.st_mode)) continue;
        if (n == cap) { cap = cap ? cap * 2 : 64; v = xrealloc(v, sizeof *v * (size_t)cap); }
        v[n].t = t;
        snprintf(v[n].name, sizeof v[n].name, "%s", e->d_name);
        n++;
    }
    closedir(d);
    qsort(v, (size_t)n, sizeof *v, cmp_time);
    int m = 0;
    for (int i = 0; i < n; i++) {
        int ok = 1;
        if (ts->nozero && time_eq(v[i].t, 0)) ok = 0;
        if (ok && ts->spec && time_in_spec(v[i].t, ts->spec, &ok) < 0) { free(v); return -1; }
        if (ok) v[m++] = v[i];
    }
    if (ts->latest && m > 1) { v[0] = v[m - 1]; m = 1; }
    *out = v;
    *nout = m;
    return 0;
}

/* ------------------------------------------------------------------ context */

typedef struct {
    bfb_options *o;
    bfb_mesh m;
    double *h;            /* cell-centre height above the bottom */
    double *acell;        /* cell area in the x-y plane, Eq. (25): V / (z extent) */
    int32_t *bin;         /* Eq. (31) section of each cell */
    uint8_t *wallc, *outc;
    double hmin, hmax, htop; /* htop = hmax - hmin */
    int nbins;
    double *bin_vol;
    /* per time scratch */
    uint8_t *mask;
    int32_t *label, *work, *prev_label;
    int32_t *lo_off, *lo_adj, *lo_dom; /* lower adjacency for the chosen connectivity, built once */
    bfb_grid grid;        /* n[0] > 0: the mesh is a raster-ordered structured grid, labelled by runs */
    long prev_nb, prev_first;
    double prev_time;
    int next_track;
    /* results */
    bfb_bubble_vec all;
    bfb_event_vec ev;
    bfb_time_stats *ts;
    int nt;
    double *eps_prof_sum; /* nbins: sum over times of the section-mean voidage */
    int nprof_times;
    /* particles */
    int have_particles, missing_particles;
    long outside_particles;         /* cell -1 in particles.h5, summed over the times */
    long q_count[NQBINS];
    double q_sum[5][NQBINS];
    double setup_s;       /* mesh reading and topology preparation (s) */
} ctx;

static double height_of(const ctx *C, const double *x)
{
    return C->o->up_sign * x[C->o->up_axis] - C->hmin;
}

/* constant/g (uniformDimensionedVectorField): "value (gx gy gz);" */
static int read_gravity(const char *case_dir, double g[3], int *found)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/constant/g", case_dir);
    *found = 0;
    if (!foam_file_exists(path)) return 0;
    foam_stream s;
    if (foam_open(&s, path) < 0) return fail("%s", s.err);
    int r = foam_read_header(&s, "uniformDimensionedVectorField");
    foam_token t;
    while (r == 0) {
        if ((r = foam_next(&s, &t)) < 0) break;
        if (t.type == FT_EOF) break;
        if (t.type == FT_WORD && !strcmp(t.text, "value")) {
            if ((r = foam_expect(&s, '(')) < 0) break;
            for (int k = 0; k < 3 && r == 0; k++) {
                if ((r = foam_next(&s, &t)) < 0) break;
                if (t.type != FT_NUMBER || !isfinite(t.num)) r = foam_fail(&s, &t, "a number");
                else g[k] = t.num;
            }
            if (r == 0) r = foam_expect(&s, ')');
            if (r == 0) r = foam_expect(&s, ';');
            if (r == 0) *found = 1;
        } else if (t.type == FT_WORD) r = foam_skip_value(&s);
        else r = foam_fail(&s, &t, "a keyword");
    }
    if (r < 0) fail("%s", s.err);
    foam_close(&s);
    return r;
}

static int setup(ctx *C)
{
    bfb_options *o = C->o;
    bfb_mesh *m = &C->m;
    char err[FOAM_ERRLEN + 256], path[1200];
    snprintf(path, sizeof path, "%s/constant/polyMesh", o->case_dir);
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(path, sizeof path, "%s/processor0", o->case_dir);
        if (stat(path, &st) == 0)
            return fail("%s is decomposed and has no constant/polyMesh: run reconstructPar (and "
                        "reconstructParMesh if needed) first", o->case_dir);
        return fail("%s/constant/polyMesh: not found (is -case an OpenFOAM case?)", o->case_dir);
    }
    if (bfb_mesh_read(o->case_dir, m, err, sizeof err) < 0) return fail("%s", err);
    if (o->vertex && bfb_mesh_build_cell_points(m, err, sizeof err) < 0) return fail("%s", err);

    double g[3] = {0, -9.81, 0};
    int gfound;
    if (read_gravity(o->case_dir, g, &gfound) < 0) return -1;
    o->g = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(o->g > 0)) o->g = 9.81;
    if (o->up_axis < 0) {
        if (gfound && (g[0] != 0 || g[1] != 0 || g[2] != 0)) {
            int k = 0;
            for (int j = 1; j < 3; j++) if (fabs(g[j]) > fabs(g[k])) k = j;
            o->up_axis = k;
            o->up_sign = g[k] < 0 ? 1 : -1;
        } else { o->up_axis = 1; o->up_sign = 1; }
    }
    /* Eq. (25) uses the cell's extent in X and Y: the paper's x-y plane is the
     * plane of the quasi-2D bed, which always contains the height (y). */
    o->plane_axis[0] = 0; o->plane_axis[1] = 1;

    long nc = m->ncells;
    C->hmin = INFINITY; C->hmax = -INFINITY;
    for (long p = 0; p < m->npoints; p++) {
        double z = o->up_sign * m->points[3 * p + o->up_axis];
        if (z < C->hmin) C->hmin = z;
        if (z > C->hmax) C->hmax = z;
    }
    C->htop = C->hmax - C->hmin;
    C->h = xcalloc((size_t)nc, sizeof(double));
    C->acell = xcalloc((size_t)nc, sizeof(double));
    C->bin = xcalloc((size_t)nc, sizeof(int32_t));
    C->wallc = xcalloc((size_t)nc, 1);
    C->outc = xcalloc((size_t)nc, 1);
    double hsum = 0;
    for (long c = 0; c < nc; c++) {
        C->h[c] = height_of(C, m->cell_ctr + 3 * c);
        double dz = m->cell_max[3 * c + 2] - m->cell_min[3 * c + 2];
        C->acell[c] = dz > 0 ? m->cell_vol[c] / dz : 0;
        hsum += m->cell_max[3 * c + o->up_axis] - m->cell_min[3 * c + o->up_axis];
    }
    C->nbins = o->nbins;
    if (C->nbins <= 0) {
        double mh = hsum / (double)nc;
        C->nbins = mh > 0 ? (int)floor(C->htop / mh + 0.5) : 1;
        if (C->nbins < 1) C->nbins = 1;
        if (C->nbins > 100000) C->nbins = 100000;
    }
    C->bin_vol = xcalloc((size_t)C->nbins, sizeof(double));
    C->eps_prof_sum = xcalloc((size_t)C->nbins, sizeof(double));
    for (long c = 0; c < nc; c++) {
        int b = (int)floor(C->h[c] / C->htop * C->nbins);
        if (b < 0) b = 0;
        if (b >= C->nbins) b = C->nbins - 1;
        C->bin[c] = b;
        C->bin_vol[b] += m->cell_vol[c];
    }
    int nout = 0;
    for (int p = 0; p < m->npatches; p++) {
        bfb_patch *q = &m->patches[p];
        int is_out = 0;
        for (int k = 0; k < o->noutlets; k++) if (!strcmp(q->name, o->outlets[k])) { is_out = 1; nout++; }
        int is_wall = !strcmp(q->type, "wall");
        for (int32_t f = q->start; f < q->start + q->size; f++) {
            if (is_wall) C->wallc[m->owner[f]] = 1;
            if (is_out) C->outc[m->owner[f]] = 1;
        }
    }
    if (o->freeboard == FB_OUTLET && nout != o->noutlets) {
        char names[1024] = "";
        for (int p = 0; p < m->npatches; p++) {
            strncat(names, " ", sizeof names - strlen(names) - 1);
            strncat(names, m->patches[p].name, sizeof names - strlen(names) - 1);
        }
        return fail("outlet patch '%s' not found; the mesh has:%s (use -outletPatch, or -freeboard height)",
                    o->outlets[0], names);
    }
    C->mask = xcalloc((size_t)nc, 1);
    C->label = xcalloc((size_t)nc, sizeof(int32_t));
    C->work = xcalloc((size_t)nc, sizeof(int32_t));
    C->prev_label = xcalloc((size_t)nc, sizeof(int32_t));
    if ((o->vertex ? bfb_lower_from_points(nc, m->npoints, m->cp_off, m->cp_pts, &C->lo_off, &C->lo_adj, &C->lo_dom)
                   : bfb_lower_from_faces(nc, m->ninternal, m->owner, m->neighbour, &C->lo_off, &C->lo_adj)) < 0)
        return fail("out of memory building the cell adjacency");
    if (bfb_grid_detect(nc, C->lo_off, C->lo_adj, C->lo_dom, &C->grid) < 0)
        return fail("out of memory building the cell adjacency");
    C->prev_nb = -1;
    return 0;
}

/* ---------------------------------------------------------------- per time */

static int read_optional(const char *path, int ncomp, long n, double **out)
{
    char err[FOAM_ERRLEN + 64];
    *out = NULL;
    if (!foam_file_exists(path)) return 0;
    if (foam_read_field(path, ncomp, n, out, err, sizeof err) < 0) return fail("%s", err);
    return 1;
}

static int write_atomic_text(const char *path, const char *text, size_t len)
{
    char tmp[1300];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    if (!f) return fail("cannot write %s: %s", tmp, strerror(errno));
    int ok = fwrite(text, 1, len, f) == len;
    ok &= fflush(f) == 0;
    ok &= fclose(f) == 0;
    if (!ok || rename(tmp, path) != 0) { unlink(tmp); return fail("cannot write %s: %s", path, strerror(errno)); }
    return 0;
}

typedef struct { char *s; size_t n, cap; } sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int k = vsnprintf(b->s ? b->s + b->n : NULL, b->s ? b->cap - b->n : 0, fmt, ap);
        va_end(ap);
        if (k < 0) return;
        if (b->s && b->n + (size_t)k < b->cap) { b->n += (size_t)k; return; }
        b->cap = (b->cap + (size_t)k + 1) * 2;
        b->s = xrealloc(b->s, b->cap);
    }
}

static int write_label_field(ctx *C, const char *tdir, const char *tname, const int32_t *lab)
{
    bfb_mesh *m = &C->m;
    sbuf b = {0};
    sb_printf(&b, "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       volScalarField;\n"
                  "    location    \"%s\";\n    object      bubbleLabel;\n}\n"
                  "// written by bfbBubbles: bubble index, -1 no bubble gas, -2 gas excluded as freeboard\n\n"
                  "dimensions      [0 0 0 0 0 0 0];\n\ninternalField   nonuniform List<scalar>\n%ld\n(\n",
              tname, m->ncells);
    for (long c = 0; c < m->ncells; c++) sb_printf(&b, "%d\n", lab[c]);
    sb_printf(&b, ")\n;\n\nboundaryField\n{\n");
    for (int p = 0; p < m->npatches; p++) {
        const char *ty = m->patches[p].type;
        if (!strcmp(ty, "empty") || !strcmp(ty, "wedge") || !strcmp(ty, "symmetryPlane") || !strcmp(ty, "cyclic")
            || !strcmp(ty, "symmetry") || !strcmp(ty, "processor"))
            sb_printf(&b, "    %s\n    {\n        type            %s;\n    }\n", m->patches[p].name, ty);
        else
            sb_printf(&b, "    %s\n    {\n        type            calculated;\n        value           uniform -1;\n    }\n",
                      m->patches[p].name);
    }
    sb_printf(&b, "}\n");
    char path[1300];
    snprintf(path, sizeof path, "%s/bubbleLabel", tdir);
    int r = write_atomic_text(path, b.s, b.n);
    free(b.s);
    return r;
}

typedef struct { int64_t key; double w; } pair_t;

static int cmp_pair(const void *a, const void *b)
{
    int64_t x = ((const pair_t *)a)->key, y = ((const pair_t *)b)->key;
    return (x > y) - (x < y);
}

/* Bubbles of consecutive times are matched by overlap (shared cells weighted by
 * their current gas volume); a one-to-one match continues a track and gives
 * the rise velocity; several parents mark a coalescence, several children a
 * split. The largest overlap inherits the track. */
static void track(ctx *C, int ti, double t, long first, long nb)
{
    bfb_mesh *m = &C->m;
    bfb_bubble *cur = C->all.v + first;
    if (C->prev_nb < 0) {
        for (long j = 0; j < nb; j++) cur[j].track = C->next_track++;
        return;
    }
    bfb_bubble *prev = C->all.v + C->prev_first;
    long np = C->prev_nb;
    long npairs = 0, cap = 1024;
    pair_t *pr = xcalloc((size_t)cap, sizeof *pr);
    for (long c = 0; c < m->ncells; c++) {
        int32_t a = C->prev_label[c], b = C->label[c];
        if (a < 0 || b < 0) continue;
        if (npairs == cap) { cap *= 2; pr = xrealloc(pr, sizeof *pr * (size_t)cap); }
        pr[npairs].key = (int64_t)a * nb + b;
        pr[npairs].w = m->cell_vol[c];
        npairs++;
    }
    qsort(pr, (size_t)npairs, sizeof *pr, cmp_pair);
    long u = 0;
    for (long k = 0; k < npairs; k++) {
        if (u > 0 && pr[u - 1].key == pr[k].key) pr[u - 1].w += pr[k].w;
        else pr[u++] = pr[k];
    }
    int32_t *best_succ = xcalloc((size_t)(np ? np : 1), sizeof(int32_t));
    double *best_succ_w = xcalloc((size_t)(np ? np : 1), sizeof(double));
    int32_t *best_pred = xcalloc((size_t)(nb ? nb : 1), sizeof(int32_t));
    double *best_pred_w = xcalloc((size_t)(nb ? nb : 1), sizeof(double));
    for (long i = 0; i < np; i++) { best_succ[i] = -1; prev[i].nsucc = 0; }
    for (long j = 0; j < nb; j++) { best_pred[j] = -1; cur[j].npred = 0; }
    for (long k = 0; k < u; k++) {
        long a = (long)(pr[k].key / nb), b = (long)(pr[k].key % nb);
        prev[a].nsucc++;
        cur[b].npred++;
        if (pr[k].w > best_succ_w[a]) { best_succ_w[a] = pr[k].w; best_succ[a] = (int32_t)b; }
        if (pr[k].w > best_pred_w[b]) { best_pred_w[b] = pr[k].w; best_pred[b] = (int32_t)a; }
    }
    double dt = t - C->prev_time;
    int coal = 0, split = 0;
    for (long j = 0; j < nb; j++) {
        int32_t a = best_pred[j];
        if (a >= 0 && best_succ[a] == j) {
            cur[j].track = prev[a].track;
            if (cur[j].npred == 1 && prev[a].nsucc == 1 && dt > 0)
                cur[j].u_rise = (cur[j].height - prev[a].height) / dt;
        } else cur[j].track = C->next_track++;
        if (cur[j].npred >= 2) {
            coal++;
            if (C->ev.n == C->ev.cap) { C->ev.cap = C->ev.cap ? 2 * C->ev.cap : 64; C->ev.v = xrealloc(C->ev.v, sizeof(bfb_event) * (size_t)C->ev.cap); }
            C->ev.v[C->ev.n++] = (bfb_event){ti, 1, (int)j, cur[j].npred};
        }
    }
    for (long i = 0; i < np; i++)
        if (prev[i].nsucc >= 2) {
            split++;
            if (C->ev.n == C->ev.cap) { C->ev.cap = C->ev.cap ? 2 * C->ev.cap : 64; C->ev.v = xrealloc(C->ev.v, sizeof(bfb_event) * (size_t)C->ev.cap); }
            C->ev.v[C->ev.n++] = (bfb_event){ti, 2, (int)i, prev[i].nsucc};
        }
    C->ts[ti].coalescences = coal;
    C->ts[ti].splits = split;
    free(pr); free(best_succ); free(best_succ_w); free(best_pred); free(best_pred_w);
}

static int phase_of(const bfb_options *o, double es)
{
    return es < o->es_bp ? 0 : (es <= o->es_ep ? 1 : 2);
}

static int analyse_particles(ctx *C, int ti, const char *tdir, const double *eps)
{
    bfb_time_stats *S = &C->ts[ti];
    char path[1300], err[1024];
    snprintf(path, sizeof path, "%s/particles.h5", tdir);
    bfb_particles p;
    int r = bfb_particles_read(path, C->m.ncells, &p, err, sizeof err);
    S->np = -1;
    S->np_outside = -1;
    for (int k = 0; k < 3; k++) { S->np_phase[k] = 0; S->re_phase[k] = S->nu_phase[k] = NAN; }
    if (r == 1) { C->missing_particles++; return 0; }
    if (r < 0) return fail("%s", err);
    C->have_particles = 1;
    S->np = p.n;
    S->np_outside = p.n_outside;
    C->outside_particles += p.n_outside;
    double re[3] = {0, 0, 0}, nu[3] = {0, 0, 0};
    for (long i = 0; i < p.n; i++) {
        double es = 1 - eps[p.cell[i]];
        int ph = phase_of(C->o, es);
        S->np_phase[ph]++;
        re[ph] += p.Re[i];
        nu[ph] += p.Nu[i];
        int b = (int)floor(es / (1.0 / NQBINS));
        if (b < 0) b = 0;
        if (b >= NQBINS) b = NQBINS - 1;
        C->q_count[b]++;
        C->q_sum[0][b] += p.q_gp[i];
        C->q_sum[1][b] += p.q_pp[i];
        C->q_sum[2][b] += p.q_pgp[i];
        C->q_sum[3][b] += p.q_rad[i];
        C->q_sum[4][b] += p.q_gp[i] + p.q_pp[i] + p.q_pgp[i] + p.q_rad[i];
    }
    for (int k = 0; k < 3; k++)
        if (S->np_phase[k] > 0) { S->re_phase[k] = re[k] / S->np_phase[k]; S->nu_phase[k] = nu[k] / S->np_phase[k]; }
    bfb_particles_free(&p);
    return 0;
}

static int analyse_time(ctx *C, int ti, const time_dir *td)
{
    bfb_options *o = C->o;
    bfb_mesh *m = &C->m;
    long nc = m->ncells;
    char tdir[1200], path[1400];
    snprintf(tdir, sizeof tdir, "%s/%s", o->case_dir, td->name);
    snprintf(path, sizeof path, "%s/%s", tdir, o->field);
    double *eps = NULL, *T = NULL, *Y[BFB_MAX_SPECIES] = {0};
    char err[FOAM_ERRLEN + 64];
    if (foam_read_field(path, 1, nc, &eps, err, sizeof err) < 0) return fail("%s", err);
    if (o->solid) for (long c = 0; c < nc; c++) eps[c] = 1 - eps[c];
    snprintf(path, sizeof path, "%s/%s", tdir, o->Tname);
    if (read_optional(path, 1, nc, &T) < 0) { free(eps); return -1; }
    for (int k = 0; k < o->nspecies; k++) {
        snprintf(path, sizeof path, "%s/%s", tdir, o->species[k]);
        if (read_optional(path, 1, nc, &Y[k]) < 0) {
            free(eps); free(T);
            for (int j = 0; j < k; j++) free(Y[j]);
            return -1;
        }
    }
    bfb_time_stats *S = &C->ts[ti];
    memset(S, 0, sizeof *S);
    S->time = td->t;

    /* Eq. (31): section-mean voidage per height bin and the bed surface by the -bedSurface
     * rule (bfbBedProfile.h, shared with bedStatistics; linear between bin centres). */
    double *gas = xcalloc((size_t)C->nbins, sizeof(double)), *sec = xcalloc((size_t)C->nbins, sizeof(double));
    for (long c = 0; c < nc; c++) gas[C->bin[c]] += m->cell_vol[c] * eps[c];
    bfb_bed_expansion_height(C->nbins, 0.0, C->htop, C->bin_vol, gas, o->bed_voidage, sec, &S->hbed);
    if (o->bed_from_top) bfb_bed_surface_from_top(C->nbins, 0.0, C->htop, C->bin_vol, gas, o->bed_voidage, &S->hbed);
    for (int b = 0; b < C->nbins; b++) C->eps_prof_sum[b] += sec[b];
    C->nprof_times++;
    free(gas);
    free(sec);

    /* Labelling. */
    long ncomp = C->grid.n[0] ? bfb_label_grid(&C->grid, eps, o->threshold, NULL, C->label, C->work)
                              : bfb_label_lower(nc, C->lo_off, C->lo_adj, C->lo_dom, eps, o->threshold, C->mask, C->label,
                                                C->work);

    /* Per-component sums over the gas cells. */
    bfb_bubble *B = xcalloc((size_t)(ncomp ? ncomp : 1), sizeof *B);
    uint8_t *touches_out = xcalloc((size_t)(ncomp ? ncomp : 1), 1);
    double *Tw = xcalloc((size_t)(ncomp ? ncomp : 1), sizeof(double));
    for (long k = 0; k < ncomp; k++) {
        B[k].eps_min = INFINITY;
        for (int j = 0; j < 3; j++) { B[k].bmin[j] = INFINITY; B[k].bmax[j] = -INFINITY; }
    }
    for (long c = 0; c < nc; c++) {
        int32_t k = C->label[c];
        if (k < 0) continue;
        bfb_bubble *b = &B[k];
        double V = m->cell_vol[c], Vg = V * eps[c];
        b->ncells++;
        b->vcell += V;
        b->vgas += Vg;
        b->Ab += C->acell[c] * eps[c];               /* Eq. (25) */
        for (int j = 0; j < 3; j++) {
            b->ctr[j] += m->cell_ctr[3 * c + j];       /* Eq. (26) */
            b->ctr_gas[j] += Vg * m->cell_ctr[3 * c + j];
            if (m->cell_min[3 * c + j] < b->bmin[j]) b->bmin[j] = m->cell_min[3 * c + j];
            if (m->cell_max[3 * c + j] > b->bmax[j]) b->bmax[j] = m->cell_max[3 * c + j];
        }
        b->eps_mean += eps[c];
        if (eps[c] < b->eps_min) b->eps_min = eps[c];
        if (T) b->T += Vg * T[c];
        for (int s = 0; s < o->nspecies; s++) if (Y[s]) b->Y[s] += Vg * Y[s][c];
        if (C->wallc[c]) b->wall = 1;
        if (C->outc[c]) touches_out[k] = 1;
        Tw[k] += Vg;
    }
    /* Finish properties and decide the freeboard exclusion. */
    int32_t *newid = xcalloc((size_t)(ncomp ? ncomp : 1), sizeof(int32_t));
    long nb = 0;
    for (long k = 0; k < ncomp; k++) {
        bfb_bubble *b = &B[k];
        for (int j = 0; j < 3; j++) { b->ctr[j] /= b->ncells; b->ctr_gas[j] /= b->vgas; }
        b->height = height_of(C, b->ctr);
        b->db = sqrt(4 * b->Ab / M_PI);                 /* Eq. (24) */
        b->deq = cbrt(6 * b->vgas / M_PI);
        b->eps_mean /= b->ncells;
        b->T = T ? b->T / Tw[k] : NAN;
        for (int s = 0; s < o->nspecies; s++) b->Y[s] = Y[s] ? b->Y[s] / Tw[k] : NAN;
        int ua = o->up_axis;
        double hext = b->bmax[ua] - b->bmin[ua], wext = 0;
        for (int j = 0; j < 3; j++) {
            if (j == ua) continue;
            /* the horizontal extent in the x-y plane (both horizontal axes in a 3-D bed with z up) */
            if ((j == o->plane_axis[0] || j == o->plane_axis[1] || ua == 2) && b->bmax[j] - b->bmin[j] > wext)
                wext = b->bmax[j] - b->bmin[j];
        }
        b->aspect = wext > 0 ? hext / wext : NAN;
        b->u_rise = NAN;
        int excl = 0;
        if (o->freeboard == FB_OUTLET && touches_out[k]) excl = 1;
        if (o->freeboard == FB_HEIGHT && b->height >= S->hbed) excl = 1;
        if (excl) { newid[k] = -2; S->n_excluded++; S->v_freeboard += b->vgas; }
        else newid[k] = (int32_t)nb++;
    }
    for (long c = 0; c < nc; c++) if (C->label[c] >= 0) C->label[c] = newid[C->label[c]];

    long first = C->all.n;
    if (C->all.n + nb > C->all.cap) {
        while (C->all.n + nb > C->all.cap) C->all.cap = C->all.cap ? 2 * C->all.cap : 1024;
        C->all.v = xrealloc(C->all.v, sizeof(bfb_bubble) * (size_t)C->all.cap);
    }
    double vsum = 0, dsum = 0;
    for (long k = 0; k < ncomp; k++) {
        if (newid[k] < 0) continue;
        bfb_bubble *b = &C->all.v[C->all.n++];
        *b = B[k];
        b->time_index = ti;
        b->id = newid[k];
        vsum += b->vgas;
        dsum += b->db;
    }
    S->nb = nb;
    S->vb_mean = nb ? vsum / nb : NAN;                  /* Eq. (32) */
    S->db_mean = nb ? dsum / nb : NAN;
    free(B); free(touches_out); free(Tw); free(newid);

    /* Phases by solid holdup, inside the bed (cell centre below H_bed). */
    double tw[3] = {0, 0, 0}, tv[3] = {0, 0, 0}, vol[3] = {0, 0, 0};
    for (long c = 0; c < nc; c++) {
        if (C->h[c] >= S->hbed) continue;
        int ph = phase_of(o, 1 - eps[c]);
        vol[ph] += m->cell_vol[c];
        if (T) { double Vg = m->cell_vol[c] * eps[c]; tw[ph] += Vg; tv[ph] += Vg * T[c]; }
    }
    S->v_bp = vol[0]; S->v_ip = vol[1]; S->v_ep = vol[2];
    S->be_ratio = vol[2] > 0 ? vol[0] / vol[2] : NAN;
    S->t_bp = T && tw[0] > 0 ? tv[0] / tw[0] : NAN;
    S->t_ep = T && tw[2] > 0 ? tv[2] / tw[2] : NAN;
    S->t_diff = S->t_bp - S->t_ep;

    track(C, ti, td->t, first, nb);
    int r = analyse_particles(C, ti, tdir, eps);
    if (r == 0 && o->write_labels) {
        /* excluded gas is -2 in the written field */
        int32_t *lab = C->work;
        for (long c = 0; c < nc; c++) lab[c] = C->label[c] == -2 ? -2 : C->label[c];
        r = write_label_field(C, tdir, td->name, lab);
    }
    memcpy(C->prev_label, C->label, sizeof(int32_t) * (size_t)nc);
    C->prev_nb = nb;
    C->prev_first = first;
    C->prev_time = td->t;
    free(eps); free(T);
    for (int k = 0; k < o->nspecies; k++) free(Y[k]);
    return r;
}

/* ------------------------------------------------------------------ output */

static void mean_std(const double *x, int n, double *mean, double *sd)
{
    /* Eqs. (29)-(30): arithmetic mean over the window and the population
     * standard deviation; times where a quantity is undefined (NaN) are skipped. */
    double s = 0; int k = 0;
    for (int i = 0; i < n; i++) if (!isnan(x[i])) { s += x[i]; k++; }
    *mean = k ? s / k : NAN;
    double q = 0;
    for (int i = 0; i < n; i++) if (!isnan(x[i])) q += (x[i] - *mean) * (x[i] - *mean);
    *sd = k ? sqrt(q / k) : NAN;
}

typedef struct { const char *name, *units; size_t off; } stat_col;
#define COL(n, u, f) {n, u, offsetof(bfb_time_stats, f)}
static const stat_col stat_cols[] = {
    COL("V_b", "m^3", vb_mean), COL("d_b_mean", "m", db_mean), COL("H_bed", "m", hbed),
    COL("V_BP", "m^3", v_bp), COL("V_IP", "m^3", v_ip), COL("V_EP", "m^3", v_ep),
    COL("BE_ratio", "1", be_ratio), COL("T_BP", "K", t_bp), COL("T_EP", "K", t_ep), COL("T_diff", "K", t_diff),
    COL("V_freeboard", "m^3", v_freeboard),
};
#define NSTAT ((int)(sizeof stat_cols / sizeof stat_cols[0]))

static double stat_get(const bfb_time_stats *s, int k) { return *(const double *)((const char *)s + stat_cols[k].off); }

static int mkdirs(const char *dir)
{
    char p[1100];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; s++) {
        if (*s != '/') continue;
        *s = 0;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) return fail("cannot create %s: %s", p, strerror(errno));
        *s = '/';
    }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return fail("cannot create %s: %s", p, strerror(errno));
    return 0;
}

static int in_window(const bfb_options *o, double t) { return t >= o->avg_t0 - 1e-12 && t <= o->avg_t1 + 1e-12; }

static int write_outputs(ctx *C)
{
    bfb_options *o = C->o;
    int nt = C->nt;
    if (mkdirs(o->out_dir) < 0) return -1;
    char path[1200], tmp[1300];
    snprintf(path, sizeof path, "%s/bubbles.h5", o->out_dir);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) return fail("cannot create %s", tmp);
    int r = 0;
    r |= h5o_attr_str(f, "case", o->case_dir);
    r |= h5o_attr_str(f, "field", o->field);
    r |= h5o_attr_str(f, "field_kind", o->solid ? "solid fraction (eps_g = 1 - value)" : "gas fraction");
    r |= h5o_attr_double(f, "threshold", o->threshold);
    r |= h5o_attr_str(f, "connectivity", o->vertex ? "vertex" : "face");
    char lpath[96] = "general (lower-neighbour union-find)";
    if (C->grid.n[0])
        snprintf(lpath, sizeof lpath, "structured %ldx%ldx%ld (row runs)", C->grid.n[0], C->grid.n[1], C->grid.n[2]);
    r |= h5o_attr_str(f, "labelling", lpath);
    r |= h5o_attr_str(f, "freeboard_rule", o->freeboard == FB_OUTLET ? "outlet" : o->freeboard == FB_HEIGHT ? "height" : "none");
    r |= h5o_attr_double(f, "bed_voidage", o->bed_voidage);
    r |= h5o_attr_str(f, "bed_surface_rule", o->bed_from_top ? "top" : "first");
    r |= h5o_attr_double(f, "phase_threshold_BP", o->es_bp);
    r |= h5o_attr_double(f, "phase_threshold_EP", o->es_ep);
    r |= h5o_attr_double(f, "g", o->g);
    r |= h5o_attr_double(f, "format_version", 1);
    const char *axes = "xyz";
    char up[4] = {o->up_sign < 0 ? '-' : '+', axes[o->up_axis], 0};
    r |= h5o_attr_str(f, "vertical", up);
    r |= h5o_attr_double(f, "n_cells", (double)C->m.ncells);
    r |= h5o_attr_double(f, "setup_time", C->setup_s);

    /* per-time table */
    hid_t g = h5o_group(f, "perTime");
    double *col = xcalloc((size_t)nt, sizeof(double));
    long *lcol = xcalloc((size_t)nt, sizeof(long));
    for (int i = 0; i < nt; i++) col[i] = C->ts[i].time;
    r |= h5o_double(g, "time", col, nt, 1, "s");
    for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].nb;
    r |= h5o_long(g, "N_b", lcol, nt, "1");
    /* cost of each time directory (reading its fields included), for the benchmark */
    for (int i = 0; i < nt; i++) col[i] = C->ts[i].elapsed;
    r |= h5o_double(g, "elapsed", col, nt, 1, "s");
    for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].n_excluded;
    r |= h5o_long(g, "n_freeboard", lcol, nt, "1");
    for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].coalescences;
    r |= h5o_long(g, "coalescences", lcol, nt, "1");
    for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].splits;
    r |= h5o_long(g, "splits", lcol, nt, "1");
    for (int k = 0; k < NSTAT; k++) {
        for (int i = 0; i < nt; i++) col[i] = stat_get(&C->ts[i], k);
        r |= h5o_double(g, stat_cols[k].name, col, nt, 1, stat_cols[k].units);
    }
    H5Gclose(g);

    /* per-bubble table */
    long nb = C->all.n;
    g = h5o_group(f, "bubbles");
    double *bd = xcalloc((size_t)nb * 3, sizeof(double));
    long *bl = xcalloc((size_t)nb, sizeof(long));
    const bfb_bubble *A = C->all.v;
#define BCOL(name, units, expr) do { for (long i = 0; i < nb; i++) bd[i] = (expr); r |= h5o_double(g, name, bd, nb, 1, units); } while (0)
#define BLCOL(name, expr) do { for (long i = 0; i < nb; i++) bl[i] = (expr); r |= h5o_long(g, name, bl, nb, "1"); } while (0)
#define BVEC(name, units, arr) do { for (long i = 0; i < nb; i++) for (int j = 0; j < 3; j++) bd[3 * i + j] = A[i].arr[j]; r |= h5o_double(g, name, bd, nb, 3, units); } while (0)
    BCOL("time", "s", C->ts[A[i].time_index].time);
    BLCOL("time_index", A[i].time_index);
    BLCOL("id", A[i].id);
    BLCOL("track", A[i].track);
    BLCOL("n_cells", A[i].ncells);
    BCOL("V_gas", "m^3", A[i].vgas);
    BCOL("V_cells", "m^3", A[i].vcell);
    BCOL("A_b", "m^2", A[i].Ab);
    BCOL("d_b", "m", A[i].db);
    BCOL("d_eq", "m", A[i].deq);
    BVEC("centre", "m", ctr);
    BVEC("centre_gas", "m", ctr_gas);
    BCOL("height", "m", A[i].height);
    BVEC("bbox_min", "m", bmin);
    BVEC("bbox_max", "m", bmax);
    BCOL("aspect_ratio", "1", A[i].aspect);
    BCOL("eps_mean", "1", A[i].eps_mean);
    BCOL("eps_min", "1", A[i].eps_min);
    BCOL("T", "K", A[i].T);
    for (int s = 0; s < o->nspecies; s++) {
        char nm[48]; snprintf(nm, sizeof nm, "Y_%s", o->species[s]);
        BCOL(nm, "1", A[i].Y[s]);
    }
    BLCOL("wall_contact", A[i].wall);
    BLCOL("n_pred", A[i].npred);
    BLCOL("n_succ", A[i].nsucc);
    BCOL("u_rise", "m/s", A[i].u_rise);
    BCOL("u_rise_DH", "m/s", bfb_rise_velocity(A[i].db, o->g));
    H5Gclose(g);

    /* events */
    g = h5o_group(f, "events");
    r |= h5o_attr_str(g, "type_codes", "1 coalescence (bubble = merged bubble at this time), 2 splitting (bubble = parent at the previous time)");
    long ne = C->ev.n;
    double *ed = xcalloc((size_t)ne, sizeof(double));
    long *el = xcalloc((size_t)ne, sizeof(long));
    for (long i = 0; i < ne; i++) ed[i] = C->ts[C->ev.v[i].time_index].time;
    r |= h5o_double(g, "time", ed, ne, 1, "s");
    for (long i = 0; i < ne; i++) el[i] = C->ev.v[i].type;
    r |= h5o_long(g, "type", el, ne, "1");
    for (long i = 0; i < ne; i++) el[i] = C->ev.v[i].bubble;
    r |= h5o_long(g, "bubble", el, ne, "1");
    for (long i = 0; i < ne; i++) el[i] = C->ev.v[i].count;
    r |= h5o_long(g, "count", el, ne, "1");
    free(ed); free(el);
    H5Gclose(g);

    /* tracks */
    int ntr = C->next_track;
    g = h5o_group(f, "tracks");
    double *t0 = xcalloc((size_t)ntr, sizeof(double)), *t1 = xcalloc((size_t)ntr, sizeof(double));
    double *dsum = xcalloc((size_t)ntr, sizeof(double)), *usum = xcalloc((size_t)ntr, sizeof(double));
    long *cnt = xcalloc((size_t)ntr, sizeof(long)), *ucnt = xcalloc((size_t)ntr, sizeof(long)), *tid = xcalloc((size_t)ntr, sizeof(long));
    for (int k = 0; k < ntr; k++) { t0[k] = INFINITY; t1[k] = -INFINITY; tid[k] = k; }
    for (long i = 0; i < nb; i++) {
        int k = A[i].track;
        double t = C->ts[A[i].time_index].time;
        if (t < t0[k]) t0[k] = t;
        if (t > t1[k]) t1[k] = t;
        cnt[k]++; dsum[k] += A[i].db;
        if (!isnan(A[i].u_rise)) { ucnt[k]++; usum[k] += A[i].u_rise; }
    }
    for (int k = 0; k < ntr; k++) { dsum[k] /= cnt[k] ? cnt[k] : 1; usum[k] = ucnt[k] ? usum[k] / ucnt[k] : NAN; }
    r |= h5o_long(g, "track", tid, ntr, "1");
    r |= h5o_double(g, "first_time", t0, ntr, 1, "s");
    r |= h5o_double(g, "last_time", t1, ntr, 1, "s");
    r |= h5o_long(g, "n_times", cnt, ntr, "1");
    r |= h5o_double(g, "d_b_mean", dsum, ntr, 1, "m");
    r |= h5o_double(g, "u_rise_mean", usum, ntr, 1, "m/s");
    free(t0); free(t1); free(dsum); free(usum); free(cnt); free(ucnt); free(tid);
    H5Gclose(g);

    /* time averages over the window, Eqs. (29)-(30) */
    g = h5o_group(f, "averages");
    double *x = xcalloc((size_t)nt, sizeof(double));
    int nw = 0;
    double wt0 = INFINITY, wt1 = -INFINITY;
    for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) {
        nw++;
        if (C->ts[i].time < wt0) wt0 = C->ts[i].time;
        if (C->ts[i].time > wt1) wt1 = C->ts[i].time;
    }
    r |= h5o_attr_double(g, "t_start", nw ? wt0 : NAN);
    r |= h5o_attr_double(g, "t_end", nw ? wt1 : NAN);
    r |= h5o_attr_double(g, "n_times", nw);
    r |= h5o_attr_str(g, "columns", "mean, standard deviation");
    double ms[2];
    sbuf av = {0};
    sb_printf(&av, "quantity,units,mean,std,n_times\n");
    {
        int k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) x[k++] = (double)C->ts[i].nb;
        mean_std(x, k, &ms[0], &ms[1]);
        r |= h5o_double(g, "N_b", ms, 2, 1, "1");
        sb_printf(&av, "N_b,1,%.10g,%.10g,%d\n", ms[0], ms[1], k);
    }
    for (int q = 0; q < NSTAT; q++) {
        int k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) x[k++] = stat_get(&C->ts[i], q);
        mean_std(x, k, &ms[0], &ms[1]);
        r |= h5o_double(g, stat_cols[q].name, ms, 2, 1, stat_cols[q].units);
        sb_printf(&av, "%s,%s,%.10g,%.10g,%d\n", stat_cols[q].name, stat_cols[q].units, ms[0], ms[1], k);
    }
    H5Gclose(g);

    /* profiles: d_b(h) beside the correlations; section-mean voidage */
    g = h5o_group(f, "profiles");
    double Umf = o->Umf;
    const char *umf_src = "given (-Umf)";
    if (isnan(Umf) && !isnan(o->dp) && !isnan(o->rho_p) && !isnan(o->rho_g) && !isnan(o->mu_g)) {
        Umf = bfb_umf_wenyu(o->dp, o->rho_g, o->rho_p, o->mu_g, o->g);
        umf_src = "Wen-Yu";
    } else if (isnan(Umf)) umf_src = "not available";
    double area = o->area;
    if (isnan(area)) {
        double vt = 0;
        for (long c = 0; c < C->m.ncells; c++) vt += C->m.cell_vol[c];
        area = vt / C->htop;
    }
    double Dt = sqrt(4 * area / M_PI);
    r |= h5o_attr_double(g, "U", o->U);
    r |= h5o_attr_double(g, "U_mf", Umf);
    r |= h5o_attr_str(g, "U_mf_source", umf_src);
    r |= h5o_attr_double(g, "area", area);
    r |= h5o_attr_double(g, "D_t", Dt);
    r |= h5o_attr_double(g, "A0", o->A0);
    int np = o->profile_bins;
    double hmaxb = 0;
    for (long i = 0; i < nb; i++) if (in_window(o, C->ts[A[i].time_index].time) && A[i].height > hmaxb) hmaxb = A[i].height;
    if (hmaxb <= 0) hmaxb = C->htop;
    double *ph = xcalloc((size_t)np, sizeof(double)), *pm = xcalloc((size_t)np, sizeof(double));
    double *ps = xcalloc((size_t)np, sizeof(double)), *phn = xcalloc((size_t)np, sizeof(double));
    double *pda = xcalloc((size_t)np, sizeof(double));
    long *pc = xcalloc((size_t)np, sizeof(long));
    for (long i = 0; i < nb; i++) {
        if (!in_window(o, C->ts[A[i].time_index].time)) continue;
        int b = (int)floor(A[i].height / hmaxb * np);
        if (b >= np) b = np - 1;
        if (b < 0) b = 0;
        pc[b]++; pm[b] += A[i].db; ps[b] += A[i].db * A[i].db;
    }
    for (int b = 0; b < np; b++) {
        ph[b] = (b + 0.5) * hmaxb / np;
        if (pc[b]) { pm[b] /= pc[b]; ps[b] = sqrt(fmax(0, ps[b] / pc[b] - pm[b] * pm[b])); }
        else pm[b] = ps[b] = NAN;
        phn[b] = isnan(o->U) || isnan(Umf) ? NAN : bfb_horio_nonaka(ph[b], o->U, Umf, area, Dt, o->g);
        pda[b] = isnan(o->U) || isnan(Umf) ? NAN : bfb_darton(ph[b], o->U, Umf, o->A0, o->g);
    }
    r |= h5o_double(g, "h", ph, np, 1, "m");
    r |= h5o_long(g, "count", pc, np, "1");
    r |= h5o_double(g, "d_b_mean", pm, np, 1, "m");
    r |= h5o_double(g, "d_b_std", ps, np, 1, "m");
    r |= h5o_double(g, "d_b_HorioNonaka", phn, np, 1, "m");
    r |= h5o_double(g, "d_b_Darton", pda, np, 1, "m");
    free(ph); free(pm); free(ps); free(phn); free(pda); free(pc);
    double *eh = xcalloc((size_t)C->nbins, sizeof(double)), *ev = xcalloc((size_t)C->nbins, sizeof(double));
    for (int b = 0; b < C->nbins; b++) {
        eh[b] = (b + 0.5) * C->htop / C->nbins;
        ev[b] = C->nprof_times ? C->eps_prof_sum[b] / C->nprof_times : NAN;
    }
    r |= h5o_double(g, "h_section", eh, C->nbins, 1, "m");
    r |= h5o_double(g, "eps_section_mean", ev, C->nbins, 1, "1");
    free(eh); free(ev);
    H5Gclose(g);

    /* particles */
    if (C->have_particles) {
        g = h5o_group(f, "particles");
        r |= h5o_attr_str(g, "phases", "BP: eps_s < phase_threshold_BP, IP: between, EP: eps_s > phase_threshold_EP");
        for (int i = 0; i < nt; i++) col[i] = C->ts[i].time;
        r |= h5o_double(g, "time", col, nt, 1, "s");
        for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].np;
        r |= h5o_long(g, "n", lcol, nt, "1");
        for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].np_outside;
        r |= h5o_long(g, "n_outside", lcol, nt, "1");
        const char *ph3[3] = {"BP", "IP", "EP"};
        for (int k = 0; k < 3; k++) {
            char nm[32];
            for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].np_phase[k];
            snprintf(nm, sizeof nm, "n_%s", ph3[k]); r |= h5o_long(g, nm, lcol, nt, "1");
            for (int i = 0; i < nt; i++) col[i] = C->ts[i].np > 0 ? (double)C->ts[i].np_phase[k] / C->ts[i].np : NAN;
            snprintf(nm, sizeof nm, "fraction_%s", ph3[k]); r |= h5o_double(g, nm, col, nt, 1, "1");
            for (int i = 0; i < nt; i++) col[i] = C->ts[i].re_phase[k];
            snprintf(nm, sizeof nm, "Re_p_%s", ph3[k]); r |= h5o_double(g, nm, col, nt, 1, "1");
            for (int i = 0; i < nt; i++) col[i] = C->ts[i].nu_phase[k];
            snprintf(nm, sizeof nm, "Nu_p_%s", ph3[k]); r |= h5o_double(g, nm, col, nt, 1, "1");
        }
        hid_t q = h5o_group(g, "heat_vs_holdup");
        double cen[NQBINS], qq[NQBINS];
        long qc[NQBINS];
        for (int b = 0; b < NQBINS; b++) { cen[b] = (b + 0.5) / NQBINS; qc[b] = C->q_count[b]; }
        r |= h5o_double(q, "eps_s", cen, NQBINS, 1, "1");
        r |= h5o_long(q, "count", qc, NQBINS, "1");
        const char *qn[5] = {"q_gp", "q_pp", "q_pgp", "q_rad", "q_total"};
        for (int k = 0; k < 5; k++) {
            for (int b = 0; b < NQBINS; b++) qq[b] = qc[b] ? C->q_sum[k][b] / qc[b] : NAN;
            r |= h5o_double(q, qn[k], qq, NQBINS, 1, "W");
        }
        H5Gclose(q);
        H5Gclose(g);
    }
    free(col); free(lcol); free(bd); free(bl); free(x);
    if (H5Fclose(f) < 0) r = -1;
    if (r != 0) { unlink(tmp); free(av.s); return fail("writing %s failed", tmp); }
    if (rename(tmp, path) != 0) { unlink(tmp); free(av.s); return fail("cannot rename %s to %s: %s", tmp, path, strerror(errno)); }

    /* CSV summary: one row per time */
    sbuf b = {0};
    sb_printf(&b, "time,N_b,V_b,d_b_mean,H_bed,V_BP,V_IP,V_EP,BE_ratio,T_BP,T_EP,T_diff,n_freeboard,V_freeboard,coalescences,splits,n_particles,frac_BP,frac_IP,frac_EP\n");
    for (int i = 0; i < nt; i++) {
        const bfb_time_stats *s = &C->ts[i];
        sb_printf(&b, "%.10g,%ld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%ld,%.10g,%d,%d,%ld",
                  s->time, s->nb, s->vb_mean, s->db_mean, s->hbed, s->v_bp, s->v_ip, s->v_ep, s->be_ratio,
                  s->t_bp, s->t_ep, s->t_diff, s->n_excluded, s->v_freeboard, s->coalescences, s->splits, s->np);
        for (int k = 0; k < 3; k++) sb_printf(&b, ",%.10g", s->np > 0 ? (double)s->np_phase[k] / s->np : NAN);
        sb_printf(&b, "\n");
    }
    snprintf(path, sizeof path, "%s/bubbles_summary.csv", o->out_dir);
    r = write_atomic_text(path, b.s, b.n);
    free(b.s);
    snprintf(path, sizeof path, "%s/bubbles_averages.csv", o->out_dir);
    if (r == 0) r = write_atomic_text(path, av.s, av.n);
    free(av.s);
    return r;
}

static int run_plot(const bfb_options *o)
{
    const char *script = getenv("BFB_BUBBLES_PLOT_SCRIPT");
    if (!script || !*script) script = BFB_PLOT_SCRIPT;
    const char *py = getenv("BFB_PYTHON");
    if (!py || !*py) py = BFB_PYTHON_EXE;
    char h5[1200];
    snprintf(h5, sizeof h5, "%s/bubbles.h5", o->out_dir);
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) return fail("fork: %s", strerror(errno));
    if (pid == 0) {
        execl(py, py, script, h5, o->out_dir, (char *)NULL);
        fprintf(stderr, "bfbBubbles: error: cannot run %s: %s\n", py, strerror(errno));
        _exit(127);
    }
    int st;
    if (waitpid(pid, &st, 0) < 0) return fail("waitpid: %s", strerror(errno));
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) return fail("plot script %s failed", script);
    return 0;
}

int main(int argc, char **argv)
{
    bfb_options o;
    time_sel ts;
    if (parse_args(argc, argv, &o, &ts) < 0) return 1;
    ctx C;
    memset(&C, 0, sizeof C);
    C.o = &o;
    struct timespec s0, s1;
    clock_gettime(CLOCK_MONOTONIC, &s0);
    if (setup(&C) < 0) return 1;
    clock_gettime(CLOCK_MONOTONIC, &s1);
    C.setup_s = (double)(s1.tv_sec - s0.tv_sec) + 1e-9 * (double)(s1.tv_nsec - s0.tv_nsec);
    time_dir *times;
    int nt;
    if (list_times(o.case_dir, &ts, &times, &nt) < 0) return 1;
    /* keep the times that have the field */
    int k = 0, skipped = 0;
    for (int i = 0; i < nt; i++) {
        char p[1400];
        snprintf(p, sizeof p, "%s/%s/%s", o.case_dir, times[i].name, o.field);
        if (foam_file_exists(p)) times[k++] = times[i];
        else skipped++;
    }
    if (skipped) note(&o, "%d selected time(s) have no field '%s' and are skipped", skipped, o.field);
    nt = k;
    if (nt == 0) {
        free(times);
        char p[1200];
        struct stat st;
        snprintf(p, sizeof p, "%s/processor0", o.case_dir);
        if (stat(p, &st) == 0) return fail("no selected time directory with field '%s' (decomposed case? run reconstructPar first)", o.field), 1;
        return fail("no selected time directory in %s has the field '%s'", o.case_dir, o.field), 1;
    }
    C.ts = xcalloc((size_t)nt, sizeof(bfb_time_stats));
    int tty = isatty(2);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < nt; i++) {
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        if (analyse_time(&C, i, &times[i]) < 0) { free(times); return 1; }
        clock_gettime(CLOCK_MONOTONIC, &b);
        C.ts[i].elapsed = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
        C.nt = i + 1;
        if (!o.quiet) {
            clock_gettime(CLOCK_MONOTONIC, &t1);
            double el = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
            fprintf(stderr, "%sbfbBubbles: [%d/%d] time %s: %ld bubbles, H_bed %.4g m, %.1f s elapsed, ~%.0f s left%s",
                    tty ? "\r" : "", i + 1, nt, times[i].name, C.ts[i].nb, C.ts[i].hbed, el,
                    el / (i + 1) * (nt - i - 1), tty ? "   " : "\n");
        }
    }
    if (!o.quiet && tty) fprintf(stderr, "\n");
    if (C.missing_particles) {
        if (C.have_particles) note(&o, "particles.h5 absent in %d of %d times; those times are skipped in the particle analysis", C.missing_particles, nt);
        else note(&o, "no particles.h5 in the selected times: particle phase analysis skipped");
    }
    if (C.outside_particles)
        note(&o, "%ld particle record(s) with cell -1 (outside the mesh) skipped in the particle analysis", C.outside_particles);
    if (write_outputs(&C) < 0) { free(times); return 1; }
    note(&o, "wrote %s/bubbles.h5 and bubbles_summary.csv (%d times, %ld bubbles)", o.out_dir, nt, C.all.n);
    free(times);
    if (o.plot && run_plot(&o) < 0) return 1;
    free(C.h); free(C.acell); free(C.bin); free(C.wallc); free(C.outc); free(C.bin_vol); free(C.eps_prof_sum);
    free(C.mask); free(C.label); free(C.work); free(C.prev_label); free(C.lo_off); free(C.lo_adj); free(C.lo_dom); bfb_grid_free(&C.grid); free(C.all.v); free(C.ev.v); free(C.ts);
    bfb_mesh_free(&C.m);
    return 0;
}
