/* bfbBubbles: bubble identification and phase analysis of OpenFOAM time
 * directories (Kong et al., section 2.3; statistics Eqs. (24)-(32)).
 * options.c reads the command line, analysis.c (and tracking.c) analyse the case,
 * writer.c writes the results. See bubbles/README.md for options, rules and output. */
#define _POSIX_C_SOURCE 200809L
#include "analysis.h"
#include "foamio.h"
#include "options.h"
#include "outset.h"
#include "ranges.h"
#include "times.h"
#include "util.h"
#include "writer.h"

#include <errno.h>
#include <math.h>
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

static double seconds_since(const struct timespec *a)
{
    struct timespec b;
    clock_gettime(CLOCK_MONOTONIC, &b);
    return (double)(b.tv_sec - a->tv_sec) + 1e-9 * (double)(b.tv_nsec - a->tv_nsec);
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
    if (pid < 0) return bfb_bubbles_fail("fork: %s", strerror(errno));
    if (pid == 0) {
        execl(py, py, script, h5, o->out_dir, (char *)NULL);
        fprintf(stderr, "bfbBubbles: error: cannot run %s: %s\n", py, strerror(errno));
        _exit(127);
    }
    int st;
    if (waitpid(pid, &st, 0) < 0) return bfb_bubbles_fail("waitpid: %s", strerror(errno));
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) return bfb_bubbles_fail("plot script %s failed", script);
    return 0;
}

/* The selected times that have the field. */
static int select_times(const bfb_options *o, const bfb_time_sel *ts, bfb_time_dir **times, int *nt)
{
    if (bfb_list_times(o->case_dir, ts, times, nt) < 0) return -1;
    int k = 0, skipped = 0;
    for (int i = 0; i < *nt; i++) {
        char p[1400];
        snprintf(p, sizeof p, "%s/%s/%s", o->case_dir, (*times)[i].name, o->field);
        if (foam_file_exists(p)) (*times)[k++] = (*times)[i];
        else skipped++;
    }
    if (skipped) bfb_bubbles_note("%d selected time(s) have no field '%s' and are skipped", skipped, o->field);
    *nt = k;
    if (k > 0) return 0;
    free(*times);
    char p[1200];
    struct stat st;
    snprintf(p, sizeof p, "%s/processor0", o->case_dir);
    if (stat(p, &st) == 0)
        return bfb_bubbles_fail("no selected time directory with field '%s' (decomposed case? run reconstructPar first)", o->field);
    if (ts->spec)
        return bfb_bubbles_fail("-time %s: no time directory of %s in that selection has the field '%s'", ts->spec,
                                o->case_dir, o->field);
    return bfb_bubbles_fail("no selected time directory in %s has the field '%s'", o->case_dir, o->field);
}

/* What the bed heights and the correlations are computed with, in the log. */
static void report_inputs(const bfb_ctx *C)
{
    const bfb_options *o = C->o;
    bfb_bubbles_note("connectivity: %s; bed expansion height (Eq. 31, %d sections, voidage %g): H_bed by rule '%s', "
             "both rules written (H_bed_first, H_bed_top)", o->vertex ? "vertex (cells sharing a point, Fig. 1)"
             : "face (cells sharing a face)", C->nbins, o->bed_voidage, o->bed_from_top ? "top" : "first");
    bfb_bubbles_note("H_0 = %.6g m (rule %s; first %.6g m, top %.6g m) from %s; dH = H_bed - H_0", C->H0,
             o->bed_from_top ? "top" : "first", C->H0_first, C->H0_top, C->H0_source);
    if (!isnan(o->rho_g)) bfb_bubbles_note("rho_g = %.6g kg/m3 (%s)", o->rho_g, o->rho_g_source);
    if (!isnan(o->mu_g)) bfb_bubbles_note("mu_g = %.6g Pa s (%s)", o->mu_g, o->mu_g_source);
    bfb_correlation_inputs ci;
    bfb_correlation_inputs_get(C, &ci);
    if (isnan(o->U) || isnan(ci.Umf)) return;
    bfb_bubbles_note("correlations: U %.6g m/s, U_mf %.6g m/s (%s); A = %.6g m2 (%s); D_t = %.6g m (%s)", o->U, ci.Umf,
             ci.Umf_source, ci.area, ci.area_source, ci.Dt, ci.Dt_source);
    if (ci.hn_note[0]) bfb_bubbles_note("Horio-Nonaka: %s", ci.hn_note);
}

static int analyse_all(bfb_ctx *C, const bfb_time_dir *times, int nt)
{
    const bfb_options *o = C->o;
    C->ts = bfb_xcalloc((size_t)nt, sizeof(bfb_time_stats));
    int tty = isatty(2);
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (int i = 0; i < nt; i++) {
        struct timespec a;
        clock_gettime(CLOCK_MONOTONIC, &a);
        if (bfb_analyse_time(C, i, &times[i]) < 0) return -1;
        C->ts[i].elapsed = seconds_since(&a);
        C->nt = i + 1;
        if (!o->quiet) {
            double el = seconds_since(&t0);
            fprintf(stderr, "%sbfbBubbles: [%d/%d] time %s: %ld bubbles, H_bed %.4g m, %.1f s elapsed, ~%.0f s left%s",
                    tty ? "\r" : "", i + 1, nt, times[i].name, C->ts[i].nb, C->ts[i].hbed, el,
                    el / (i + 1) * (nt - i - 1), tty ? "   " : "\n");
        }
    }
    if (!o->quiet && tty) fprintf(stderr, "\n");
    int pinned = 0;
    for (int i = 0; i < nt; i++) pinned += C->ts[i].hbed >= C->htop;
    if (pinned)
        bfb_bubbles_note("H_bed is the mesh top (%.6g m) in %d of %d time(s): the section-mean voidage stays below "
                         "-bedVoidage %g there (the bed fills the column, or -bedVoidage is above the freeboard's "
                         "voidage)", C->htop, pinned, nt, o->bed_voidage);
    bfb_report_clipped(C);
    if (C->missing_particles) {
        if (C->have_particles) bfb_bubbles_note("particles.h5 absent in %d of %d times; those times are skipped in the particle analysis", C->missing_particles, nt);
        else bfb_bubbles_note("no particles.h5 in the selected times: particle phase analysis skipped");
    }
    if (C->outside_particles)
        bfb_bubbles_note("%ld particle record(s) with cell -1 (outside the mesh) skipped in the particle analysis", C->outside_particles);
    return 0;
}

int main(int argc, char **argv)
{
    bfb_options o;
    bfb_time_sel ts;
    if (bfb_options_parse(argc, argv, &o, &ts) < 0) return 1;
    /* first of all: a set that a killed run left half renamed is completed, stale
     * temporary files are removed (whether or not this run gets to write) */
    if (bfb_outset_prepare(o.out_dir) < 0) return 1;
    bfb_ctx C;
    memset(&C, 0, sizeof C);
    C.o = &o;
    struct timespec s0;
    clock_gettime(CLOCK_MONOTONIC, &s0);
    if (bfb_setup(&C) < 0) { bfb_ctx_free(&C); return 1; }
    C.setup_s = seconds_since(&s0);
    bfb_time_dir *times;
    int nt;
    if (select_times(&o, &ts, &times, &nt) < 0) { bfb_ctx_free(&C); return 1; }
    char first_dir[1200];
    snprintf(first_dir, sizeof first_dir, "%s/%s", o.case_dir, times[0].name);
    int r = bfb_check_average_window(&o, times, nt) < 0 || bfb_resolve_species(&C, first_dir) < 0
            || bfb_settled_bed(&C) < 0 || bfb_check_case_options(&C) < 0 ? -1 : 0;
    if (r == 0) {
        report_inputs(&C);
        r = analyse_all(&C, times, nt);
    }
    if (r == 0) r = bfb_write_outputs(&C);
    if (r == 0) bfb_bubbles_note("wrote %s/bubbles.h5 and bubbles_summary.csv (%d times, %ld bubbles)", o.out_dir, nt, C.all.n);
    free(times);
    if (r == 0 && o.plot) r = run_plot(&o);
    bfb_ctx_free(&C);
    return r == 0 ? 0 : 1;
}
