#define _POSIX_C_SOURCE 200809L
#include "times.h"

#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int cmp_time(const void *a, const void *b)
{
    double x = ((const bfb_time_dir *)a)->t, y = ((const bfb_time_dir *)b)->t;
    return (x > y) - (x < y);
}

int bfb_time_eq(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b))); }

#define TIME_ALLOWED "; allowed: finite times T and ranges T0:T1, either end empty for no limit"

int bfb_time_in_spec(double t, const char *spec, int *ok)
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
            if (*tok && bfb_parse_double(tok, &lo) < 0) return bfb_bubbles_fail("-time %s: range start '%s' is not a finite time (s)%s", spec, tok, TIME_ALLOWED);
            if (c[1] && bfb_parse_double(c + 1, &hi) < 0) return bfb_bubbles_fail("-time %s: range end '%s' is not a finite time (s)%s", spec, c + 1, TIME_ALLOWED);
            if ((t >= lo || bfb_time_eq(t, lo)) && (t <= hi || bfb_time_eq(t, hi))) *ok = 1;
        } else {
            double v;
            if (bfb_parse_double(tok, &v) < 0) return bfb_bubbles_fail("-time %s: '%s' is not a finite time (s)%s", spec, tok, TIME_ALLOWED);
            if (bfb_time_eq(t, v)) *ok = 1;
        }
    }
    return 0;
}

int bfb_list_times(const char *case_dir, const bfb_time_sel *ts, bfb_time_dir **out, int *nout)
{
    DIR *d = opendir(case_dir);
    if (!d) return bfb_bubbles_fail("cannot open case directory %s: %s", case_dir, strerror(errno));
    bfb_time_dir *v = NULL;
    int n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        double t;
        if (strlen(e->d_name) >= 64 || bfb_parse_double(e->d_name, &t) < 0) continue;
        char p[1200];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", case_dir, e->d_name);
        if (stat(p, &st) != 0 || !S_ISDIR(st.st_mode)) continue;
        if (n == cap) { cap = cap ? cap * 2 : 64; v = bfb_xrealloc(v, sizeof *v * (size_t)cap); }
        v[n].t = t;
        snprintf(v[n].name, sizeof v[n].name, "%s", e->d_name);
        n++;
    }
    closedir(d);
    if (n > 1) qsort(v, (size_t)n, sizeof *v, cmp_time);
    int m = 0;
    for (int i = 0; i < n; i++) {
        int ok = 1;
        if (ts->nozero && bfb_time_eq(v[i].t, 0)) ok = 0;
        if (ok && ts->spec && bfb_time_in_spec(v[i].t, ts->spec, &ok) < 0) { free(v); return -1; }
        if (ok) v[m++] = v[i];
    }
    if (ts->latest && m > 1) { v[0] = v[m - 1]; m = 1; }
    *out = v;
    *nout = m;
    return 0;
}
