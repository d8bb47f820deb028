#define _POSIX_C_SOURCE 200809L
#include "ranges.h"

#include "util.h"
#include "writer.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void closed_fraction(bfb_field_range *fr)
{
    memset(&fr->r, 0, sizeof fr->r);
    fr->r.what = fr->what;
    fr->r.unit = "";
    fr->r.lo = 0;
    fr->r.hi = 1;
    fr->r.clip_tol = BFB_FRACTION_CLIP_TOL;
}

void bfb_range_gas_fraction(const bfb_options *o, bfb_field_range *fr)
{
    closed_fraction(fr);
    snprintf(fr->what, sizeof fr->what, o->solid ? "solid fraction (-solidField %s)" : "gas fraction (-field %s)",
             o->field);
}

void bfb_range_temperature(const bfb_options *o, bfb_field_range *fr)
{
    memset(&fr->r, 0, sizeof fr->r);
    snprintf(fr->what, sizeof fr->what, "temperature (-T %s, absolute)", o->Tname);
    fr->r.what = fr->what;
    fr->r.unit = "K";
    fr->r.lo = 0;
    fr->r.lo_open = 1;
    fr->r.hi = BFB_T_MAX_K;
}

void bfb_range_mass_fraction(const char *species, const char *field, bfb_field_range *fr)
{
    closed_fraction(fr);
    snprintf(fr->what, sizeof fr->what, "mass fraction of %s (field %s)", species, field);
}

/* Every Eq. (31) section must hold a cell centre, or its section mean is undefined (NaN in
 * eps_section_mean): -bins is at most about the number of cell rows. */
static int check_bins(const bfb_ctx *C)
{
    if (C->o->nbins <= 0) return 0;
    int rows = 0;
    for (int b = 0; b < C->nbins; b++) {
        if (C->bin_vol[b] > 0) continue;
        double w = C->htop / C->nbins;
        long nc = C->m.ncells;
        double hsum = 0;
        for (long c = 0; c < nc; c++)
            hsum += C->m.cell_max[3 * c + C->o->up_axis] - C->m.cell_min[3 * c + C->o->up_axis];
        rows = (int)floor(C->htop / (hsum / (double)nc) + 0.5);
        return bfb_bubbles_fail("-bins %d: section %d (height %.6g .. %.6g m) holds no cell centre; allowed: "
                                "[1, n] with every section holding a cell (the mesh has about %d cell rows, "
                                "the default one section per row)", C->nbins, b, b * w, (b + 1) * w, rows);
    }
    return 0;
}

/* -U above U_mf when both are known; a note when the correlations lack an input. */
static int check_velocities(const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    bfb_correlation_inputs ci;
    bfb_correlation_inputs_get(C, &ci);
    if (!isnan(o->A0) && o->A0 > ci.area)
        return bfb_bubbles_fail("-A0 %g m2: the distributor area per orifice exceeds the bed cross-section A = %g m2 "
                                "(%s); allowed: [0, %g]", o->A0, ci.area, ci.area_source, ci.area);
    if (isnan(o->U)) return 0;
    if (isnan(ci.Umf)) {
        bfb_bubbles_note("-U given without U_mf (-Umf, or -dp, -rhop and the gas: -rhog and -mug, or -T0 and -feed): "
                         "the d_b(h) correlations are not evaluated (NaN)");
        return 0;
    }
    if (!(isfinite(ci.Umf) && ci.Umf > 0))
        return bfb_bubbles_fail("U_mf = %g m/s (%s) from -dp %g m, -rhop %g kg/m3, rho_g %g kg/m3, mu_g %g Pa s: "
                                "not a positive velocity", ci.Umf, ci.Umf_source, o->dp, o->rho_p, o->rho_g, o->mu_g);
    if (!(o->U > ci.Umf))
        return bfb_bubbles_fail("-U %g m/s: the d_b(h) correlations need a bubbling bed, U above U_mf = %g m/s (%s); "
                                "allowed: -U in (%g, inf)", o->U, ci.Umf, ci.Umf_source, ci.Umf);
    return 0;
}

int bfb_check_case_options(const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    if (!isnan(o->H0_given) && o->H0_given > C->htop)
        return bfb_bubbles_fail("-H0 %g m: above the mesh top; allowed: [0, %g] m (the mesh height)", o->H0_given,
                                C->htop);
    if (check_bins(C) < 0) return -1;
    return check_velocities(C);
}

int bfb_check_average_window(const bfb_options *o, const bfb_time_dir *times, int nt)
{
    for (int i = 0; i < nt; i++)
        if (times[i].t >= o->avg_t0 - 1e-12 && times[i].t <= o->avg_t1 + 1e-12) return 0;
    return bfb_bubbles_fail("-average %g:%g: an empty window, none of the %d selected time(s) (%s .. %s) lies in it; "
                            "allowed: a window holding at least one of them", o->avg_t0, o->avg_t1, nt,
                            times[0].name, times[nt - 1].name);
}

void bfb_report_clipped(const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    if (C->clip_settled)
        bfb_bubbles_note("clipped %ld value(s) of the settled bed's %s field onto [0, 1] (within %g of it)",
                         C->clip_settled, o->field, BFB_FRACTION_CLIP_TOL);
    for (int k = 0; k <= o->nspecies; k++) {
        if (!C->clip_count[k]) continue;
        char name[200];
        if (k == 0) snprintf(name, sizeof name, "%s", o->field);
        else snprintf(name, sizeof name, "%s", o->species_field[k - 1]);
        bfb_bubbles_note("clipped %ld value(s) of %s onto [0, 1] in %d of %d time(s) (within %g of it: round-off; "
                         "largest %.3g); perTime/n_clipped has the count per time", C->clip_count[k], name,
                         C->clip_times[k], C->nt, BFB_FRACTION_CLIP_TOL, C->clip_worst[k]);
    }
}
