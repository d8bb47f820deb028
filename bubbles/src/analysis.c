#define _POSIX_C_SOURCE 200809L
#include "analysis.h"

#include "bfbBedProfile.h"
#include "foamio.h"
#include "particles.h"
#include "ranges.h"
#include "species.h"
#include "util.h"
#include "writer.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double height_of(const bfb_ctx *C, const double *x)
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
    if (foam_open(&s, path) < 0) return bfb_bubbles_fail("%s", s.err);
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
    if (r < 0) bfb_bubbles_fail("%s", s.err);
    foam_close(&s);
    return r;
}

/* Upward direction (opposite to constant/g unless -vertical) and |g|. */
static int setup_vertical(bfb_ctx *C)
{
    bfb_options *o = C->o;
    double g[3] = {0, -9.81, 0};
    int gfound;
    if (read_gravity(o->case_dir, g, &gfound) < 0) return -1;
    o->g = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    /* no bed without gravity: the vertical, Wen-Yu's U_mf and the rise velocities need |g| > 0 */
    if (!(o->g > 0) || !isfinite(o->g))
        return bfb_bubbles_fail("%s/constant/g: value (%g %g %g), |g| = %g m/s2; allowed: |g| in (0, inf)", o->case_dir,
                                g[0], g[1], g[2], o->g);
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
    return 0;
}

/* Cell heights and x-y areas; the Eq. (31) sections, one per cell row unless -bins. */
static void setup_heights(bfb_ctx *C)
{
    bfb_options *o = C->o;
    bfb_mesh *m = &C->m;
    long nc = m->ncells;
    C->hmin = INFINITY; C->hmax = -INFINITY;
    for (long p = 0; p < m->npoints; p++) {
        double z = o->up_sign * m->points[3 * p + o->up_axis];
        if (z < C->hmin) C->hmin = z;
        if (z > C->hmax) C->hmax = z;
    }
    C->htop = C->hmax - C->hmin;
    C->h = bfb_xcalloc((size_t)nc, sizeof(double));
    C->acell = bfb_xcalloc((size_t)nc, sizeof(double));
    C->bin = bfb_xcalloc((size_t)nc, sizeof(int32_t));
    double hsum = 0;
    for (long c = 0; c < nc; c++) {
        C->h[c] = height_of(C, m->cell_ctr + 3 * c);
        double dz = m->cell_max[3 * c + 2] - m->cell_min[3 * c + 2];
        C->acell[c] = dz > 0 ? m->cell_vol[c] / dz : 0;
        hsum += m->cell_max[3 * c + o->up_axis] - m->cell_min[3 * c + o->up_axis];
    }
    C->nbins = o->nbins > 0 ? o->nbins : bfb_bed_profile_rows(0.0, C->htop, hsum / (double)nc);
    C->bin_vol = bfb_xcalloc((size_t)C->nbins, sizeof(double));
    C->eps_prof_sum = bfb_xcalloc((size_t)C->nbins, sizeof(double));
    /* the bins of bedStatistics (libbfbphysics); a centre cannot lie outside the mesh's
     * height range, but round-off at its ends keeps to the end bins */
    for (long c = 0; c < nc; c++) {
        long b = bfb_bed_profile_bin(C->h[c], 0.0, C->htop, C->nbins);
        if (b < 0) b = C->h[c] < 0.5 * C->htop ? 0 : C->nbins - 1;
        C->bin[c] = (int32_t)b;
        C->bin_vol[b] += m->cell_vol[c];
    }
}

/* Wall and outlet cells from the patches. */
static int setup_patches(bfb_ctx *C)
{
    bfb_options *o = C->o;
    bfb_mesh *m = &C->m;
    C->wallc = bfb_xcalloc((size_t)m->ncells, 1);
    C->outc = bfb_xcalloc((size_t)m->ncells, 1);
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
        return bfb_bubbles_fail("outlet patch '%s' not found; the mesh has:%s (use -outletPatch, or -freeboard height)",
                        o->outlets[0], names);
    }
    return 0;
}

int bfb_setup(bfb_ctx *C)
{
    bfb_options *o = C->o;
    bfb_mesh *m = &C->m;
    char err[FOAM_ERRLEN + 256], path[1200];
    snprintf(path, sizeof path, "%s/constant/polyMesh", o->case_dir);
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(path, sizeof path, "%s/processor0", o->case_dir);
        if (stat(path, &st) == 0)
            return bfb_bubbles_fail("%s is decomposed and has no constant/polyMesh: run reconstructPar (and "
                            "reconstructParMesh if needed) first", o->case_dir);
        return bfb_bubbles_fail("%s/constant/polyMesh: not found (is -case an OpenFOAM case?)", o->case_dir);
    }
    if (bfb_mesh_read(o->case_dir, m, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
    if (o->vertex && bfb_mesh_build_cell_points(m, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
    if (setup_vertical(C) < 0) return -1;
    setup_heights(C);
    if (setup_patches(C) < 0) return -1;
    long nc = m->ncells;
    C->mask = bfb_xcalloc((size_t)nc, 1);
    C->label = bfb_xcalloc((size_t)nc, sizeof(int32_t));
    C->work = bfb_xcalloc((size_t)nc, sizeof(int32_t));
    C->prev_label = bfb_xcalloc((size_t)nc, sizeof(int32_t));
    if ((o->vertex ? bfb_lower_from_points(nc, m->npoints, m->cp_off, m->cp_pts, &C->lo_off, &C->lo_adj, &C->lo_dom)
                   : bfb_lower_from_faces(nc, m->ninternal, m->owner, m->neighbour, &C->lo_off, &C->lo_adj)) < 0)
        return bfb_bubbles_fail("out of memory building the cell adjacency");
    if (bfb_grid_detect(nc, C->lo_off, C->lo_adj, C->lo_dom, &C->grid) < 0)
        return bfb_bubbles_fail("out of memory building the cell adjacency");
    C->prev_nb = -1;
    return 0;
}

/* ------------------------------------------------------------------ species */

/* A file of dir named like name ignoring case (a trailing .gz dropped); 0 if none. */
static int find_file_nocase(const char *dir, const char *name, char *out, size_t len)
{
    DIR *d = opendir(dir);
    if (!d) return 0;
    struct dirent *e;
    int found = 0;
    while (!found && (e = readdir(d))) {
        size_t n = strlen(e->d_name);
        if (n > 3 && !strcmp(e->d_name + n - 3, ".gz")) n -= 3;
        if (n == strlen(name) && !strncasecmp(e->d_name, name, n)) {
            snprintf(out, len, "%.*s", (int)n, e->d_name);
            found = 1;
        }
    }
    closedir(d);
    return found;
}

int bfb_resolve_species(bfb_ctx *C, const char *first_time_dir)
{
    bfb_options *o = C->o;
    char names[64][BFB_SPECIES_NAME], src[1200], err[FOAM_ERRLEN + 1300];
    int n = bfb_case_species(o->case_dir, names, 64, src, sizeof src, err, sizeof err);
    if (n < 0) return bfb_bubbles_fail("%s", err);
    char list[1024] = "", dropped[512] = "";
    for (int j = 0; j < n; j++) snprintf(list + strlen(list), sizeof list - strlen(list), " %s", names[j]);
    int k = 0;
    for (int s = 0; s < o->nspecies; s++) {
        char field[BFB_SPECIES_NAME];
        snprintf(field, sizeof field, "%s", o->species[s]);
        if (n > 0) {
            int j = bfb_species_match(o->species[s], (const char(*)[BFB_SPECIES_NAME])names, n);
            if (j < 0 && o->species_given)
                return bfb_bubbles_fail("-species %s: not a species of the case's thermo (%s:%s)", o->species[s], src, list);
            if (j < 0) {
                snprintf(dropped + strlen(dropped), sizeof dropped - strlen(dropped), " %s", o->species[s]);
                continue;
            }
            snprintf(field, sizeof field, "%s", names[j]);
        } else if (src[0] && !o->species_given) {
            snprintf(dropped + strlen(dropped), sizeof dropped - strlen(dropped), " %s", o->species[s]);
            continue;                       /* a single gas: no species fields */
        } else {
            find_file_nocase(first_time_dir, o->species[s], field, sizeof field);
        }
        if (k != s) snprintf(o->species[k], sizeof o->species[k], "%s", o->species[s]);
        snprintf(o->species_field[k++], sizeof o->species_field[0], "%s", field);
    }
    o->nspecies = k;
    if (n > 0) snprintf(C->species_source, sizeof C->species_source, "the thermo's species list (%s:%s)", src, list);
    else if (src[0] && !o->species_given)
        snprintf(C->species_source, sizeof C->species_source, "a single gas (no species list in %s): no species", src);
    else snprintf(C->species_source, sizeof C->species_source, "no thermo species list: the field files of %s", first_time_dir);
    if (dropped[0]) bfb_bubbles_note("species not in the case's thermo (%s), skipped:%s", src, dropped);
    return 0;
}

/* --------------------------------------------------------------- bed height */

void bfb_bed_heights(const bfb_ctx *C, const double *eps, double *sec, double *first, double *top)
{
    const bfb_mesh *m = &C->m;
    double *gas = bfb_xcalloc((size_t)C->nbins, sizeof(double));
    for (long c = 0; c < m->ncells; c++) gas[C->bin[c]] += m->cell_vol[c] * eps[c];
    bfb_bed_expansion_height(C->nbins, 0.0, C->htop, C->bin_vol, gas, C->o->bed_voidage, sec, first);
    bfb_bed_surface_from_top(C->nbins, 0.0, C->htop, C->bin_vol, gas, C->o->bed_voidage, top);
    free(gas);
}

/* eps_g of a time directory, every value in [0, 1] (ranges.h); *clip: values clipped,
 * *worst: the largest distance clipped. */
static int read_gas_fraction(const bfb_ctx *C, const char *tdir, double **eps, long *clip, double *worst)
{
    char path[1400], err[FOAM_ERRLEN + 64];
    bfb_field_range fr;
    bfb_range_gas_fraction(C->o, &fr);
    snprintf(path, sizeof path, "%s/%s", tdir, C->o->field);
    if (foam_read_field_checked(path, 1, C->m.ncells, &fr.r, eps, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
    if (C->o->solid) for (long c = 0; c < C->m.ncells; c++) (*eps)[c] = 1 - (*eps)[c];
    *clip = fr.r.n_clipped;
    if (worst) *worst = fr.r.worst_clip;
    return 0;
}

/* The settled time directory: -settledTime, else the earliest with the field. */
static int settled_dir(const bfb_ctx *C, bfb_time_dir *out)
{
    const bfb_options *o = C->o;
    bfb_time_sel all = {0};
    bfb_time_dir *times;
    int nt, found = 0;
    if (bfb_list_times(o->case_dir, &all, &times, &nt) < 0) return -1;
    for (int i = 0; i < nt && !found; i++) {
        if (!isnan(o->settled_time) && !bfb_time_eq(times[i].t, o->settled_time)) continue;
        char p[1400];
        snprintf(p, sizeof p, "%s/%s/%s", o->case_dir, times[i].name, o->field);
        if (foam_file_exists(p)) { *out = times[i]; found = 1; }
    }
    free(times);
    if (found) return 0;
    if (!isnan(o->settled_time))
        return bfb_bubbles_fail("-settledTime %g: no time directory %g with the field '%s' in %s", o->settled_time,
                        o->settled_time, o->field, o->case_dir);
    return bfb_bubbles_fail("no time directory of %s has the field '%s' for H_0", o->case_dir, o->field);
}

int bfb_settled_bed(bfb_ctx *C)
{
    const bfb_options *o = C->o;
    C->clip_settled = 0;
    if (!isnan(o->H0_given)) {
        C->H0_first = C->H0_top = C->H0 = o->H0_given;
        snprintf(C->H0_source, sizeof C->H0_source, "given (-H0)");
        return 0;
    }
    bfb_time_dir td;
    if (settled_dir(C, &td) < 0) return -1;
    char tdir[1200];
    snprintf(tdir, sizeof tdir, "%s/%s", o->case_dir, td.name);
    double *eps = NULL;
    if (read_gas_fraction(C, tdir, &eps, &C->clip_settled, NULL) < 0) return -1;
    bfb_bed_heights(C, eps, NULL, &C->H0_first, &C->H0_top);
    free(eps);
    C->H0 = o->bed_from_top ? C->H0_top : C->H0_first;
    snprintf(C->H0_source, sizeof C->H0_source, "%s field of time %s (%s)", o->field, td.name,
             isnan(o->settled_time) ? "the earliest time with it" : "-settledTime");
    if (isnan(o->settled_time) && !bfb_time_eq(td.t, 0))
        bfb_bubbles_note("H_0 from the %s of time %s, the earliest written: if the bed had left its settled state "
                 "by then, give -settledTime or -H0", o->field, td.name);
    return 0;
}

/* ----------------------------------------------------------------- per time */

/* A field that may be absent (0; 1 when read), its values checked against range. */
static int read_optional(const char *path, long n, foam_range *range, double **out)
{
    char err[FOAM_ERRLEN + 64];
    *out = NULL;
    range->n_clipped = 0;
    range->worst_clip = 0;
    if (!foam_file_exists(path)) return 0;
    if (foam_read_field_checked(path, 1, n, range, out, err, sizeof err) < 0) return bfb_bubbles_fail("%s", err);
    return 1;
}

static int phase_of(const bfb_options *o, double es)
{
    return es < o->es_bp ? 0 : (es <= o->es_ep ? 1 : 2);
}

static int analyse_particles(bfb_ctx *C, int ti, const char *tdir, const double *eps)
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
    if (r < 0) return bfb_bubbles_fail("%s", err);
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
        int b = (int)floor(es / (1.0 / BFB_NQBINS));
        if (b < 0) b = 0;
        if (b >= BFB_NQBINS) b = BFB_NQBINS - 1;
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

typedef struct {
    double *eps, *T, *Y[BFB_MAX_SPECIES];
    long clip[1 + BFB_MAX_SPECIES];     /* values clipped onto [0, 1]: eps, then each Y */
    double worst[1 + BFB_MAX_SPECIES];
} time_fields;

static void free_fields(time_fields *F)
{
    free(F->eps); free(F->T);
    for (int k = 0; k < BFB_MAX_SPECIES; k++) free(F->Y[k]);
}

static int read_fields(const bfb_ctx *C, const char *tdir, time_fields *F)
{
    const bfb_options *o = C->o;
    char path[1400];
    bfb_field_range fr;
    memset(F, 0, sizeof *F);
    if (read_gas_fraction(C, tdir, &F->eps, &F->clip[0], &F->worst[0]) < 0) return -1;
    snprintf(path, sizeof path, "%s/%s", tdir, o->Tname);
    bfb_range_temperature(o, &fr);
    if (read_optional(path, C->m.ncells, &fr.r, &F->T) < 0) { free_fields(F); return -1; }
    for (int k = 0; k < o->nspecies; k++) {
        snprintf(path, sizeof path, "%s/%s", tdir, o->species_field[k]);
        bfb_range_mass_fraction(o->species[k], o->species_field[k], &fr);
        if (read_optional(path, C->m.ncells, &fr.r, &F->Y[k]) < 0) { free_fields(F); return -1; }
        F->clip[1 + k] = fr.r.n_clipped;
        F->worst[1 + k] = fr.r.worst_clip;
    }
    return 0;
}

/* Per-component sums over the gas cells of the labelled components. */
static void sum_components(const bfb_ctx *C, const time_fields *F, long ncomp, bfb_bubble *B, uint8_t *touches_out,
                           double *Vg_sum)
{
    const bfb_mesh *m = &C->m;
    for (long k = 0; k < ncomp; k++) {
        B[k].eps_min = INFINITY;
        for (int j = 0; j < 3; j++) { B[k].bmin[j] = INFINITY; B[k].bmax[j] = -INFINITY; }
    }
    for (long c = 0; c < m->ncells; c++) {
        int32_t k = C->label[c];
        if (k < 0) continue;
        bfb_bubble *b = &B[k];
        double e = F->eps[c], V = m->cell_vol[c], Vg = V * e;
        b->ncells++;
        b->vcell += V;
        b->vgas += Vg;
        b->Ab += C->acell[c] * e;                    /* Eq. (25) */
        for (int j = 0; j < 3; j++) {
            b->ctr[j] += m->cell_ctr[3 * c + j];       /* Eq. (26) */
            b->ctr_gas[j] += Vg * m->cell_ctr[3 * c + j];
            if (m->cell_min[3 * c + j] < b->bmin[j]) b->bmin[j] = m->cell_min[3 * c + j];
            if (m->cell_max[3 * c + j] > b->bmax[j]) b->bmax[j] = m->cell_max[3 * c + j];
        }
        b->eps_mean += e;
        if (e < b->eps_min) b->eps_min = e;
        if (F->T) b->T += Vg * F->T[c];
        for (int s = 0; s < C->o->nspecies; s++) if (F->Y[s]) b->Y[s] += Vg * F->Y[s][c];
        if (C->wallc[c]) b->wall = 1;
        if (C->outc[c]) touches_out[k] = 1;
        Vg_sum[k] += Vg;
    }
}

/* Means, Eqs. (24)-(26), and the aspect ratio of one summed component. */
static void finish_bubble(const bfb_ctx *C, const time_fields *F, bfb_bubble *b, double Vg_sum)
{
    const bfb_options *o = C->o;
    for (int j = 0; j < 3; j++) { b->ctr[j] /= b->ncells; b->ctr_gas[j] /= b->vgas; }
    b->height = height_of(C, b->ctr);
    b->db = sqrt(4 * b->Ab / M_PI);                 /* Eq. (24) */
    b->deq = cbrt(6 * b->vgas / M_PI);
    b->eps_mean /= b->ncells;
    b->T = F->T ? b->T / Vg_sum : NAN;
    for (int s = 0; s < o->nspecies; s++) b->Y[s] = F->Y[s] ? b->Y[s] / Vg_sum : NAN;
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
}

/* Labels the bubble gas, computes the bubbles, drops the freeboard and appends the rest
 * to C->all. Returns the index of the first appended bubble; *nb_out their number. */
static long find_bubbles(bfb_ctx *C, int ti, const time_fields *F, long *nb_out)
{
    const bfb_options *o = C->o;
    long nc = C->m.ncells;
    bfb_time_stats *S = &C->ts[ti];
    long ncomp = C->grid.n[0] ? bfb_label_grid(&C->grid, F->eps, o->threshold, NULL, C->label, C->work)
                              : bfb_label_lower(nc, C->lo_off, C->lo_adj, C->lo_dom, F->eps, o->threshold, C->mask,
                                                C->label, C->work);
    size_t n1 = (size_t)(ncomp ? ncomp : 1);
    bfb_bubble *B = bfb_xcalloc(n1, sizeof *B);
    uint8_t *touches_out = bfb_xcalloc(n1, 1);
    double *Vg_sum = bfb_xcalloc(n1, sizeof(double));
    int32_t *newid = bfb_xcalloc(n1, sizeof(int32_t));
    sum_components(C, F, ncomp, B, touches_out, Vg_sum);
    long nb = 0;
    for (long k = 0; k < ncomp; k++) {
        finish_bubble(C, F, &B[k], Vg_sum[k]);
        int excl = (o->freeboard == FB_OUTLET && touches_out[k]) || (o->freeboard == FB_HEIGHT && B[k].height >= S->hbed);
        if (excl) { newid[k] = -2; S->n_excluded++; S->v_freeboard += B[k].vgas; }
        else newid[k] = (int32_t)nb++;
    }
    for (long c = 0; c < nc; c++) if (C->label[c] >= 0) C->label[c] = newid[C->label[c]];
    long first = C->all.n;
    if (C->all.n + nb > C->all.cap) {
        while (C->all.n + nb > C->all.cap) C->all.cap = C->all.cap ? 2 * C->all.cap : 1024;
        C->all.v = bfb_xrealloc(C->all.v, sizeof(bfb_bubble) * (size_t)C->all.cap);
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
    free(B); free(touches_out); free(Vg_sum); free(newid);
    *nb_out = nb;
    return first;
}

/* Phases by solid holdup, inside the bed (cell centre below H_bed). */
static void phases(const bfb_ctx *C, const time_fields *F, bfb_time_stats *S)
{
    const bfb_mesh *m = &C->m;
    double tw[3] = {0, 0, 0}, tv[3] = {0, 0, 0}, vol[3] = {0, 0, 0};
    for (long c = 0; c < m->ncells; c++) {
        if (C->h[c] >= S->hbed) continue;
        int ph = phase_of(C->o, 1 - F->eps[c]);
        vol[ph] += m->cell_vol[c];
        if (F->T) { double Vg = m->cell_vol[c] * F->eps[c]; tw[ph] += Vg; tv[ph] += Vg * F->T[c]; }
    }
    S->v_bp = vol[0]; S->v_ip = vol[1]; S->v_ep = vol[2];
    S->be_ratio = vol[2] > 0 ? vol[0] / vol[2] : NAN;
    S->t_bp = F->T && tw[0] > 0 ? tv[0] / tw[0] : NAN;
    S->t_ep = F->T && tw[2] > 0 ? tv[2] / tw[2] : NAN;
    S->t_diff = S->t_bp - S->t_ep;
}

int bfb_analyse_time(bfb_ctx *C, int ti, const bfb_time_dir *td)
{
    const bfb_options *o = C->o;
    long nc = C->m.ncells;
    char tdir[1200];
    snprintf(tdir, sizeof tdir, "%s/%s", o->case_dir, td->name);
    time_fields F;
    if (read_fields(C, tdir, &F) < 0) return -1;
    bfb_time_stats *S = &C->ts[ti];
    memset(S, 0, sizeof *S);
    S->time = td->t;
    for (int k = 0; k <= o->nspecies; k++) {
        if (!F.clip[k]) continue;
        S->n_clipped += F.clip[k];
        C->clip_count[k] += F.clip[k];
        C->clip_times[k]++;
        if (F.worst[k] > C->clip_worst[k]) C->clip_worst[k] = F.worst[k];
    }

    /* Eq. (31): both rules (bfbBedProfile.h, shared with bedStatistics); H_bed by -bedSurface */
    double *sec = bfb_xcalloc((size_t)C->nbins, sizeof(double));
    bfb_bed_heights(C, F.eps, sec, &S->hbed_first, &S->hbed_top);
    S->hbed = o->bed_from_top ? S->hbed_top : S->hbed_first;
    S->dh = S->hbed - C->H0;
    for (int b = 0; b < C->nbins; b++) C->eps_prof_sum[b] += sec[b];
    C->nprof_times++;
    free(sec);

    long nb, first = find_bubbles(C, ti, &F, &nb);
    phases(C, &F, S);
    bfb_track(C, ti, td->t, first, nb);
    int r = analyse_particles(C, ti, tdir, F.eps);
    if (r == 0 && o->write_labels) r = bfb_write_label_field(&C->m, tdir, td->name, C->label);
    memcpy(C->prev_label, C->label, sizeof(int32_t) * (size_t)nc);
    C->prev_nb = nb;
    C->prev_first = first;
    C->prev_time = td->t;
    free_fields(&F);
    return r;
}

void bfb_ctx_free(bfb_ctx *C)
{
    free(C->h); free(C->acell); free(C->bin); free(C->wallc); free(C->outc); free(C->bin_vol); free(C->eps_prof_sum);
    free(C->mask); free(C->label); free(C->work); free(C->prev_label); free(C->lo_off); free(C->lo_adj); free(C->lo_dom);
    bfb_grid_free(&C->grid); free(C->all.v); free(C->ev.v); free(C->ts);
    bfb_mesh_free(&C->m);
}
