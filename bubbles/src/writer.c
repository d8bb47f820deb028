#define _POSIX_C_SOURCE 200809L
#include "writer.h"
#include "bfbTimeAverage.h"

#include "correlations.h"
#include "h5out.h"
#include "outset.h"
#include "ranges.h"
#include "util.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int bfb_write_label_field(const bfb_mesh *m, const char *tdir, const char *tname, const int32_t *lab)
{
    bfb_sbuf b = {0};
    bfb_sb_printf(&b, "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       volScalarField;\n"
                      "    location    \"%s\";\n    object      bubbleLabel;\n}\n"
                      "// written by bfbBubbles: bubble index, -1 no bubble gas, -2 gas excluded as freeboard\n\n"
                      "dimensions      [0 0 0 0 0 0 0];\n\ninternalField   nonuniform List<scalar>\n%ld\n(\n",
                  tname, m->ncells);
    for (long c = 0; c < m->ncells; c++) bfb_sb_printf(&b, "%d\n", lab[c]);
    bfb_sb_printf(&b, ")\n;\n\nboundaryField\n{\n");
    for (int p = 0; p < m->npatches; p++) {
        const char *ty = m->patches[p].type;
        if (!strcmp(ty, "empty") || !strcmp(ty, "wedge") || !strcmp(ty, "symmetryPlane") || !strcmp(ty, "cyclic")
            || !strcmp(ty, "symmetry") || !strcmp(ty, "processor"))
            bfb_sb_printf(&b, "    %s\n    {\n        type            %s;\n    }\n", m->patches[p].name, ty);
        else
            bfb_sb_printf(&b, "    %s\n    {\n        type            calculated;\n        value           uniform -1;\n    }\n",
                          m->patches[p].name);
    }
    bfb_sb_printf(&b, "}\n");
    char path[1300];
    snprintf(path, sizeof path, "%s/bubbleLabel", tdir);
    const char *label_name[] = {"bubbleLabel"};
    bfb_remove_stale_tmp(tdir, label_name, 1);          /* of a killed earlier run */
    int r = bfb_write_atomic_text(path, b.s, b.n);
    free(b.s);
    return r;
}

/* ------------------------------------------------------------- correlations */

void bfb_correlation_inputs_get(const bfb_ctx *C, bfb_correlation_inputs *ci)
{
    const bfb_options *o = C->o;
    memset(ci, 0, sizeof *ci);
    ci->Umf = o->Umf;
    ci->Umf_source = "given (-Umf)";
    if (isnan(ci->Umf) && !isnan(o->dp) && !isnan(o->rho_p) && !isnan(o->rho_g) && !isnan(o->mu_g)) {
        ci->Umf = bfb_umf_wenyu(o->dp, o->rho_g, o->rho_p, o->mu_g, o->g);
        ci->Umf_source = "Wen-Yu";
    } else if (isnan(ci->Umf)) ci->Umf_source = "not available";
    /* the horizontal extents of the mesh: width along the plane axis, depth across it */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (long p = 0; p < C->m.npoints; p++)
        for (int j = 0; j < 3; j++) {
            lo[j] = fmin(lo[j], C->m.points[3 * p + j]);
            hi[j] = fmax(hi[j], C->m.points[3 * p + j]);
        }
    int ua = o->up_axis, wa = ua == 0 ? 1 : 0, da = 3 - ua - wa;
    ci->width = hi[wa] - lo[wa];
    ci->depth = hi[da] - lo[da];
    ci->area = o->area;
    if (isnan(ci->area)) {
        double vt = 0;
        for (long c = 0; c < C->m.ncells; c++) vt += C->m.cell_vol[c];
        ci->area = vt / C->htop;
        snprintf(ci->area_source, sizeof ci->area_source,
                 "mesh volume / mesh height: the quasi-2-D bed's cross-section, width %.4g m x depth %.4g m",
                 ci->width, ci->depth);
    } else snprintf(ci->area_source, sizeof ci->area_source, "given (-area)");
    ci->Dt = sqrt(4 * ci->area / M_PI);
    snprintf(ci->Dt_source, sizeof ci->Dt_source,
             "sqrt(4 A / pi), the diameter of a circle of area A (the bed is %.4g m wide)", ci->width);
    ci->Db0 = ci->DbM = ci->Dlim = NAN;
    if (isnan(o->U) || isnan(ci->Umf) || !(o->U > ci->Umf)) return;
    bfb_horio_nonaka_parameters(o->U, ci->Umf, ci->area, ci->Dt, o->g, &ci->Db0, &ci->DbM, NULL);
    ci->Dlim = bfb_horio_nonaka(1e4 * ci->Dt, o->U, ci->Umf, ci->area, ci->Dt, o->g);
    if (ci->Db0 > ci->DbM)
        snprintf(ci->hn_note, sizeof ci->hn_note,
                 "the porous plate's D_b0 = %.3g m exceeds D_bM = %.3g m in this narrow bed: the "
                 "Horio-Nonaka d_b falls with height, towards %.3g m", ci->Db0, ci->DbM, ci->Dlim);
    else
        snprintf(ci->hn_note, sizeof ci->hn_note,
                 "D_b0 = %.3g m (porous plate) < D_bM = %.3g m: the Horio-Nonaka d_b approaches %.3g m",
                 ci->Db0, ci->DbM, ci->Dlim);
}

/* ------------------------------------------------------------------ helpers */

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
    COL("H_bed_first", "m", hbed_first), COL("H_bed_top", "m", hbed_top), COL("dH", "m", dh),
    COL("V_BP", "m^3", v_bp), COL("V_IP", "m^3", v_ip), COL("V_EP", "m^3", v_ep),
    COL("BE_ratio", "1", be_ratio), COL("T_BP", "K", t_bp), COL("T_EP", "K", t_ep), COL("T_diff", "K", t_diff),
    COL("V_freeboard", "m^3", v_freeboard),
};
#undef COL
#define NSTAT ((int)(sizeof stat_cols / sizeof stat_cols[0]))

static double stat_get(const bfb_time_stats *s, int k) { return *(const double *)((const char *)s + stat_cols[k].off); }

static int in_window(const bfb_options *o, double t) { return t >= o->avg_t0 - 1e-12 && t <= o->avg_t1 + 1e-12; }

static const char *bed_rule_text(const bfb_options *o)
{
    return o->bed_from_top
        ? "top: the lowest height above which the section-mean voidage stays at or above bed_voidage"
        : "first: where the section-mean voidage first reaches bed_voidage going up (the paper's rule)";
}

/* ------------------------------------------------------------------- groups */

static int write_root(hid_t f, const bfb_ctx *C, const char *run_id)
{
    const bfb_options *o = C->o;
    int r = 0;
    r |= h5o_attr_str(f, "run_id", run_id);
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
    r |= h5o_attr_double(f, "bed_bins", C->nbins);
    r |= h5o_attr_str(f, "bed_surface_rule", o->bed_from_top ? "top" : "first");
    r |= h5o_attr_str(f, "bed_surface_rule_text", bed_rule_text(o));
    r |= h5o_attr_double(f, "H_0", C->H0);
    r |= h5o_attr_double(f, "H_0_first", C->H0_first);
    r |= h5o_attr_double(f, "H_0_top", C->H0_top);
    r |= h5o_attr_str(f, "H_0_source", C->H0_source);
    r |= h5o_attr_str(f, "species_source", C->species_source);
    r |= h5o_attr_double(f, "phase_threshold_BP", o->es_bp);
    r |= h5o_attr_double(f, "phase_threshold_EP", o->es_ep);
    r |= h5o_attr_double(f, "g", o->g);
    r |= h5o_attr_double(f, "format_version", 3);
    const char *axes = "xyz";
    char up[4] = {o->up_sign < 0 ? '-' : '+', axes[o->up_axis], 0};
    r |= h5o_attr_str(f, "vertical", up);
    r |= h5o_attr_double(f, "n_cells", (double)C->m.ncells);
    r |= h5o_attr_double(f, "setup_time", C->setup_s);
    r |= h5o_attr_double(f, "clip_tolerance", BFB_FRACTION_CLIP_TOL);
    return r;
}

static int write_per_time(hid_t f, const bfb_ctx *C)
{
    int nt = C->nt, r = 0;
    hid_t g = h5o_group(f, "perTime");
    double *col = bfb_xcalloc((size_t)nt, sizeof(double));
    long *lcol = bfb_xcalloc((size_t)nt, sizeof(long));
    r |= h5o_attr_str(g, "H_bed", "Eq. (31) by the bed_surface_rule (root attribute); H_bed_first, H_bed_top by each "
                                  "rule; dH = H_bed - H_0 (root attributes H_0, H_0_source)");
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
    /* values of the gas- and mass-fraction fields within clip_tolerance outside [0, 1], clipped */
    for (int i = 0; i < nt; i++) lcol[i] = C->ts[i].n_clipped;
    r |= h5o_long(g, "n_clipped", lcol, nt, "1");
    for (int k = 0; k < NSTAT; k++) {
        for (int i = 0; i < nt; i++) col[i] = stat_get(&C->ts[i], k);
        r |= h5o_double(g, stat_cols[k].name, col, nt, 1, stat_cols[k].units);
    }
    H5Gclose(g);
    free(col); free(lcol);
    return r;
}

static int write_bubbles(hid_t f, const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    long nb = C->all.n;
    int r = 0;
    hid_t g = h5o_group(f, "bubbles");
    double *bd = bfb_xcalloc((size_t)nb * 3, sizeof(double));
    long *bl = bfb_xcalloc((size_t)nb, sizeof(long));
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
        char nm[48];
        snprintf(nm, sizeof nm, "Y_%s", o->species[s]);
        BCOL(nm, "1", A[i].Y[s]);
        hid_t d = H5Dopen2(g, nm, H5P_DEFAULT);
        r |= d < 0 ? -1 : h5o_attr_str(d, "field", o->species_field[s]);
        if (d >= 0) H5Dclose(d);
    }
    BLCOL("wall_contact", A[i].wall);
    BLCOL("n_pred", A[i].npred);
    BLCOL("n_succ", A[i].nsucc);
    BCOL("u_rise", "m/s", A[i].u_rise);
    BCOL("u_rise_DH", "m/s", bfb_rise_velocity(A[i].db, o->g));
#undef BCOL
#undef BLCOL
#undef BVEC
    H5Gclose(g);
    free(bd); free(bl);
    return r;
}

static int write_events(hid_t f, const bfb_ctx *C)
{
    int r = 0;
    hid_t g = h5o_group(f, "events");
    r |= h5o_attr_str(g, "type_codes", "1 coalescence (bubble = merged bubble at this time), 2 splitting (bubble = parent at the previous time)");
    long ne = C->ev.n;
    double *ed = bfb_xcalloc((size_t)ne, sizeof(double));
    long *el = bfb_xcalloc((size_t)ne, sizeof(long));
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
    return r;
}

static int write_tracks(hid_t f, const bfb_ctx *C)
{
    int ntr = C->next_track, r = 0;
    long nb = C->all.n;
    const bfb_bubble *A = C->all.v;
    hid_t g = h5o_group(f, "tracks");
    double *t0 = bfb_xcalloc((size_t)ntr, sizeof(double)), *t1 = bfb_xcalloc((size_t)ntr, sizeof(double));
    double *dsum = bfb_xcalloc((size_t)ntr, sizeof(double)), *usum = bfb_xcalloc((size_t)ntr, sizeof(double));
    long *cnt = bfb_xcalloc((size_t)ntr, sizeof(long)), *ucnt = bfb_xcalloc((size_t)ntr, sizeof(long));
    long *tid = bfb_xcalloc((size_t)ntr, sizeof(long));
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
    return r;
}

/* One quantity's row of the averages over the window's k values x (NaN where undefined):
 * Eqs. (29)-(30), and the 95% interval of the mean by libbfbphysics' estimator over the
 * defined values (bfbTimeAverage.h; NaN below its minimum of effective samples, or with
 * fewer than 2 values), with their effective number. */
static int average_row(hid_t g, bfb_sbuf *av, const char *name, const char *units, double *x, int k)
{
    double v[4];
    mean_std(x, k, &v[0], &v[1]);
    int defined = 0;
    for (int i = 0; i < k; i++) if (!isnan(x[i])) x[defined++] = x[i];
    bfb_ta_result ta;
    v[2] = v[3] = NAN;
    if (bfb_time_average(x, defined, &ta) == BFB_TA_OK) {
        v[3] = ta.n_eff;
        if (ta.n_eff >= BFB_TA_MIN_EFFECTIVE_SAMPLES) v[2] = ta.ci95;
    }
    bfb_sb_printf(av, "%s,%s,%.10g,%.10g,%.10g,%.10g,%d\n", name, units, v[0], v[1], v[2], v[3], k);
    return h5o_double(g, name, v, 4, 1, units);
}

/* Time averages over the window, Eqs. (29)-(30), with the 95% intervals of the means; the
 * particles' phase shares and per-phase Re_p, Nu_p (Table 5) when particles.h5 was read;
 * the CSV rows go to av. */
static int write_averages(hid_t f, const bfb_ctx *C, bfb_sbuf *av)
{
    const bfb_options *o = C->o;
    int nt = C->nt, r = 0, nw = 0;
    hid_t g = h5o_group(f, "averages");
    double *x = bfb_xcalloc((size_t)nt, sizeof(double));
    double wt0 = INFINITY, wt1 = -INFINITY;
    for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) {
        nw++;
        if (C->ts[i].time < wt0) wt0 = C->ts[i].time;
        if (C->ts[i].time > wt1) wt1 = C->ts[i].time;
    }
    r |= h5o_attr_double(g, "t_start", nw ? wt0 : NAN);
    r |= h5o_attr_double(g, "t_end", nw ? wt1 : NAN);
    r |= h5o_attr_double(g, "n_times", nw);
    r |= h5o_attr_str(g, "columns", "mean, standard deviation (Eq. 30), half-width of the 95% interval of the mean "
                      "(NaN below 20 effective samples), effective samples");
    bfb_sb_printf(av, "quantity,units,mean,std,ci95,n_eff,n_times\n");
    int k = 0;
    for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) x[k++] = (double)C->ts[i].nb;
    r |= average_row(g, av, "N_b", "1", x, k);
    for (int q = 0; q < NSTAT; q++) {
        k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, C->ts[i].time)) x[k++] = stat_get(&C->ts[i], q);
        r |= average_row(g, av, stat_cols[q].name, stat_cols[q].units, x, k);
    }
    const char *phase[3] = {"BP", "IP", "EP"};
    for (int p = 0; C->have_particles && p < 3; p++) {
        char name[32];
        const bfb_time_stats *ts = C->ts;
        k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, ts[i].time))
            x[k++] = ts[i].np > 0 ? (double)ts[i].np_phase[p] / ts[i].np : NAN;
        snprintf(name, sizeof name, "fraction_%s", phase[p]);
        r |= average_row(g, av, name, "1", x, k);
        k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, ts[i].time)) x[k++] = ts[i].re_phase[p];
        snprintf(name, sizeof name, "Re_p_%s", phase[p]);
        r |= average_row(g, av, name, "1", x, k);
        k = 0;
        for (int i = 0; i < nt; i++) if (in_window(o, ts[i].time)) x[k++] = ts[i].nu_phase[p];
        snprintf(name, sizeof name, "Nu_p_%s", phase[p]);
        r |= average_row(g, av, name, "1", x, k);
    }
    H5Gclose(g);
    free(x);
    return r;
}

static int write_correlation_attrs(hid_t g, const bfb_ctx *C, const bfb_correlation_inputs *ci)
{
    const bfb_options *o = C->o;
    int r = 0;
    r |= h5o_attr_double(g, "U", o->U);
    r |= h5o_attr_double(g, "U_mf", ci->Umf);
    r |= h5o_attr_str(g, "U_mf_source", ci->Umf_source);
    r |= h5o_attr_double(g, "rho_g", o->rho_g);
    r |= h5o_attr_str(g, "rho_g_source", o->rho_g_source);
    r |= h5o_attr_double(g, "mu_g", o->mu_g);
    r |= h5o_attr_str(g, "mu_g_source", o->mu_g_source);
    r |= h5o_attr_double(g, "area", ci->area);
    r |= h5o_attr_str(g, "area_source", ci->area_source);
    r |= h5o_attr_double(g, "D_t", ci->Dt);
    r |= h5o_attr_str(g, "D_t_source", ci->Dt_source);
    r |= h5o_attr_double(g, "A0", o->A0);
    r |= h5o_attr_double(g, "D_b0_HorioNonaka", ci->Db0);
    r |= h5o_attr_double(g, "D_bM_HorioNonaka", ci->DbM);
    r |= h5o_attr_double(g, "D_limit_HorioNonaka", ci->Dlim);
    r |= h5o_attr_str(g, "HorioNonaka_note", ci->hn_note);
    return r;
}

/* d_b(h) beside the correlations; the time-averaged section-mean voidage */
static int write_profiles(hid_t f, const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    const bfb_bubble *A = C->all.v;
    long nb = C->all.n;
    bfb_correlation_inputs ci;
    bfb_correlation_inputs_get(C, &ci);
    hid_t g = h5o_group(f, "profiles");
    int r = write_correlation_attrs(g, C, &ci), np = o->profile_bins;
    double hmaxb = 0;
    for (long i = 0; i < nb; i++) if (in_window(o, C->ts[A[i].time_index].time) && A[i].height > hmaxb) hmaxb = A[i].height;
    if (hmaxb <= 0) hmaxb = C->htop;
    double *ph = bfb_xcalloc((size_t)np, sizeof(double)), *pm = bfb_xcalloc((size_t)np, sizeof(double));
    double *ps = bfb_xcalloc((size_t)np, sizeof(double)), *phn = bfb_xcalloc((size_t)np, sizeof(double));
    double *pda = bfb_xcalloc((size_t)np, sizeof(double));
    long *pc = bfb_xcalloc((size_t)np, sizeof(long));
    for (long i = 0; i < nb; i++) {
        if (!in_window(o, C->ts[A[i].time_index].time)) continue;
        int b = (int)floor(A[i].height / hmaxb * np);
        if (b >= np) b = np - 1;
        if (b < 0) b = 0;
        pc[b]++; pm[b] += A[i].db; ps[b] += A[i].db * A[i].db;
    }
    int have = !isnan(o->U) && !isnan(ci.Umf);
    for (int b = 0; b < np; b++) {
        ph[b] = (b + 0.5) * hmaxb / np;
        if (pc[b]) { pm[b] /= pc[b]; ps[b] = sqrt(fmax(0, ps[b] / pc[b] - pm[b] * pm[b])); }
        else pm[b] = ps[b] = NAN;
        phn[b] = have ? bfb_horio_nonaka(ph[b], o->U, ci.Umf, ci.area, ci.Dt, o->g) : NAN;
        pda[b] = have ? bfb_darton(ph[b], o->U, ci.Umf, o->A0, o->g) : NAN;
    }
    r |= h5o_double(g, "h", ph, np, 1, "m");
    r |= h5o_long(g, "count", pc, np, "1");
    r |= h5o_double(g, "d_b_mean", pm, np, 1, "m");
    r |= h5o_double(g, "d_b_std", ps, np, 1, "m");
    r |= h5o_double(g, "d_b_HorioNonaka", phn, np, 1, "m");
    r |= h5o_double(g, "d_b_Darton", pda, np, 1, "m");
    free(ph); free(pm); free(ps); free(phn); free(pda); free(pc);
    double *eh = bfb_xcalloc((size_t)C->nbins, sizeof(double)), *ev = bfb_xcalloc((size_t)C->nbins, sizeof(double));
    for (int b = 0; b < C->nbins; b++) {
        eh[b] = (b + 0.5) * C->htop / C->nbins;
        ev[b] = C->nprof_times ? C->eps_prof_sum[b] / C->nprof_times : NAN;
    }
    r |= h5o_double(g, "h_section", eh, C->nbins, 1, "m");
    r |= h5o_double(g, "eps_section_mean", ev, C->nbins, 1, "1");
    free(eh); free(ev);
    H5Gclose(g);
    return r;
}

static int write_particles(hid_t f, const bfb_ctx *C)
{
    int nt = C->nt, r = 0;
    hid_t g = h5o_group(f, "particles");
    double *col = bfb_xcalloc((size_t)nt, sizeof(double));
    long *lcol = bfb_xcalloc((size_t)nt, sizeof(long));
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
    double cen[BFB_NQBINS], qq[BFB_NQBINS];
    long qc[BFB_NQBINS];
    for (int b = 0; b < BFB_NQBINS; b++) { cen[b] = (b + 0.5) / BFB_NQBINS; qc[b] = C->q_count[b]; }
    r |= h5o_double(q, "eps_s", cen, BFB_NQBINS, 1, "1");
    r |= h5o_long(q, "count", qc, BFB_NQBINS, "1");
    const char *qn[5] = {"q_gp", "q_pp", "q_pgp", "q_rad", "q_total"};
    for (int k = 0; k < 5; k++) {
        for (int b = 0; b < BFB_NQBINS; b++) qq[b] = qc[b] ? C->q_sum[k][b] / qc[b] : NAN;
        r |= h5o_double(q, qn[k], qq, BFB_NQBINS, 1, "W");
    }
    H5Gclose(q);
    H5Gclose(g);
    free(col); free(lcol);
    return r;
}

/* bubbles_summary.csv: one row per time */
static void summary_csv(const bfb_ctx *C, bfb_sbuf *out)
{
    bfb_sbuf b = {0};
    bfb_sb_printf(&b, "time,N_b,V_b,d_b_mean,H_bed,H_bed_first,H_bed_top,H_0,dH,V_BP,V_IP,V_EP,BE_ratio,T_BP,T_EP,T_diff,"
                      "n_freeboard,V_freeboard,coalescences,splits,n_particles,frac_BP,frac_IP,frac_EP\n");
    for (int i = 0; i < C->nt; i++) {
        const bfb_time_stats *s = &C->ts[i];
        bfb_sb_printf(&b, "%.10g,%ld,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                          "%ld,%.10g,%d,%d,%ld",
                      s->time, s->nb, s->vb_mean, s->db_mean, s->hbed, s->hbed_first, s->hbed_top, C->H0, s->dh,
                      s->v_bp, s->v_ip, s->v_ep, s->be_ratio, s->t_bp, s->t_ep, s->t_diff, s->n_excluded,
                      s->v_freeboard, s->coalescences, s->splits, s->np);
        for (int k = 0; k < 3; k++) bfb_sb_printf(&b, ",%.10g", s->np > 0 ? (double)s->np_phase[k] / s->np : NAN);
        bfb_sb_printf(&b, "\n");
    }
    *out = b;
}

static int write_h5(const bfb_ctx *C, const char *path, const char *run_id, bfb_sbuf *av)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) return bfb_bubbles_fail("cannot create %s", path);
    int r = write_root(f, C, run_id);
    r |= write_per_time(f, C);
    r |= write_bubbles(f, C);
    r |= write_events(f, C);
    r |= write_tracks(f, C);
    r |= write_averages(f, C, av);
    r |= write_profiles(f, C);
    if (C->have_particles) r |= write_particles(f, C);
    if (H5Fclose(f) < 0) r = -1;
    return r != 0 ? bfb_bubbles_fail("writing %s failed", path) : 0;
}

/* The three files as one set (outset.h: written in full, then committed and renamed). */
int bfb_write_outputs(const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    if (bfb_mkdirs(o->out_dir) < 0) return -1;
    bfb_outset set;
    bfb_outset_begin(&set, o->out_dir);
    bfb_sbuf av = {0}, sum = {0};
    const char *h5_tmp = bfb_outset_tmp_path(&set, "bubbles.h5");
    int r = h5_tmp ? write_h5(C, h5_tmp, set.run_id, &av) : bfb_bubbles_fail("output set: too many files");
    if (r == 0) r = bfb_outset_staged(&set, "bubbles.h5");
    if (r == 0) {
        summary_csv(C, &sum);
        r = bfb_outset_stage_text(&set, "bubbles_summary.csv", sum.s, sum.n);
    }
    if (r == 0) r = bfb_outset_stage_text(&set, "bubbles_averages.csv", av.s, av.n);
    free(av.s);
    free(sum.s);
    if (r != 0) { bfb_outset_abandon(&set); return -1; }
    return bfb_outset_commit(&set);
}
