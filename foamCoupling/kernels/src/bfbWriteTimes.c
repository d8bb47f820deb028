#define _POSIX_C_SOURCE 200809L
#include "bfbWriteTimes.h"
#include "bfbKernels.h"
#include "bfbRestartFile.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum { PATH_SIZE = 4096, NAME_SIZE = 256 };

static void say(char *out, size_t size, const char *fmt, ...)
{
    if (!out || !size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(out, size, fmt, ap);
    va_end(ap);
}

/* Appends a line to a report buffer, silently stopping at its end */
static void append(char *report, size_t size, const char *fmt, ...)
{
    if (!report || !size) return;
    const size_t used = strlen(report);
    if (used + 1 >= size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(report + used, size - used, fmt, ap);
    va_end(ap);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* Bounded copy: 0 (and an empty dst) if src does not fit */
static int copy_str(char *dst, size_t size, const char *src)
{
    const size_t n = strlen(src);
    if (n >= size) { dst[0] = '\0'; return 0; }
    memcpy(dst, src, n + 1);
    return 1;
}

/* a/b or a/b/c into out[PATH_SIZE]; 0 (and an empty out) if it does not fit */
static int join(char *out, const char *a, const char *b, const char *c)
{
    const size_t la = strlen(a), lb = strlen(b), lc = c ? strlen(c) : 0;
    if (la + lb + lc + 3 > PATH_SIZE) { out[0] = '\0'; return 0; }
    memcpy(out, a, la);
    out[la] = '/';
    memcpy(out + la + 1, b, lb + 1);
    if (c) {
        out[la + 1 + lb] = '/';
        memcpy(out + la + lb + 2, c, lc + 1);
    }
    return 1;
}

int bfb_write_times_unmark(const char *case_dir, const char *time_name, char *message,
                           size_t message_size)
{
    char path[PATH_SIZE];
    if (!join(path, case_dir, time_name, BFB_WRITE_COMPLETE_FILE)) return BFB_EINVAL;
    if (remove(path) != 0 && errno != ENOENT) {
        say(message, message_size, "cannot remove %s: %s", path, strerror(errno));
        return BFB_EIO;
    }
    return BFB_OK;
}

int bfb_write_times_mark(const char *case_dir, const char *time_name, int n_procs,
                         const char *dem_restart, char *message, size_t message_size)
{
    char dir[PATH_SIZE], path[PATH_SIZE], tmp[PATH_SIZE + 32], restart[PATH_SIZE];
    long long bytes = -1;
    if (n_procs < 1 || !join(dir, case_dir, time_name, NULL)) return BFB_EINVAL;
    if (dem_restart && dem_restart[0]) {
        struct stat st;
        if (!join(restart, case_dir, dem_restart, NULL) || stat(restart, &st) != 0) {
            say(message, message_size, "write time %s: the DEM restart %s is missing", time_name,
                dem_restart);
            return BFB_EINVAL;
        }
        bytes = (long long)st.st_size;
    }
    mkdir(dir, 0777);
    join(path, dir, BFB_WRITE_COMPLETE_FILE, NULL);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        say(message, message_size, "cannot write %s: %s", tmp, strerror(errno));
        return BFB_EIO;
    }
    fprintf(f,
            "// Written last, after every rank's fields and the DEM restart of this time:\n"
            "// the time is complete (bfbLatestTime checks these entries).\n"
            "time            %s;\n"
            "nProcs          %d;\n"
            "demRestart      \"%s\";\n"
            "demRestartBytes %lld;\n",
            time_name, n_procs, dem_restart ? dem_restart : "", bytes);
    int ok = fflush(f) == 0 && fsync(fileno(f)) == 0;
    ok = fclose(f) == 0 && ok;
    if (!ok || rename(tmp, path) != 0) {
        say(message, message_size, "cannot write %s: %s", path, strerror(errno));
        remove(tmp);
        return BFB_EIO;
    }
    const int dfd = open(dir, O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return BFB_OK;
}

typedef struct {
    char time[NAME_SIZE], restart[PATH_SIZE];
    int n_procs;
    long long bytes;
} marker_t;

/* "key value;" lines; a value may be quoted */
static int read_marker(const char *path, marker_t *m)
{
    FILE *f = fopen(path, "r");
    if (!f) return 0;
    memset(m, 0, sizeof *m);
    m->n_procs = -1;
    m->bytes = -2;
    int have = 0;
    char line[PATH_SIZE + 64];
    while (fgets(line, sizeof line, f)) {
        char key[64], value[PATH_SIZE];
        if (line[0] == '/' || sscanf(line, "%63s %4095[^;\n]", key, value) != 2) continue;
        char *v = value;
        size_t n = strlen(v);
        if (n >= 2 && v[0] == '"' && v[n - 1] == '"') { v[n - 1] = '\0'; ++v; }
        if (!strcmp(key, "time")) { have |= copy_str(m->time, sizeof m->time, v); }
        else if (!strcmp(key, "nProcs")) { m->n_procs = atoi(v); have |= 2; }
        else if (!strcmp(key, "demRestart")) { have |= 4 * copy_str(m->restart, sizeof m->restart, v); }
        else if (!strcmp(key, "demRestartBytes")) { m->bytes = atoll(v); have |= 8; }
    }
    fclose(f);
    return have == 15;
}

int bfb_write_times_check(const char *case_dir, const char *time_name, char *message,
                          size_t message_size)
{
    char path[PATH_SIZE];
    marker_t m;
    join(path, case_dir, time_name, BFB_WRITE_COMPLETE_FILE);
    if (!read_marker(path, &m)) {
        say(message, message_size, "no readable %s/%s (the run stopped while writing it, or "
            "an older solver wrote it)", time_name, BFB_WRITE_COMPLETE_FILE);
        return BFB_ENOTFOUND;
    }
    if (strcmp(m.time, time_name) != 0 || m.n_procs < 1) {
        say(message, message_size, "%s/%s names time '%s' and %d ranks", time_name,
            BFB_WRITE_COMPLETE_FILE, m.time, m.n_procs);
        return BFB_ENOTFOUND;
    }
    for (int i = 0; m.n_procs > 1 && i < m.n_procs; ++i) {
        char proc[NAME_SIZE];
        snprintf(proc, sizeof proc, "processor%d", i);
        if (!join(path, case_dir, proc, time_name) || !is_dir(path)) {
            say(message, message_size, "written by %d ranks but %s/%s is missing", m.n_procs,
                proc, time_name);
            return BFB_ENOTFOUND;
        }
    }
    if (m.restart[0]) {
        struct stat st;
        char detail[1024];
        join(path, case_dir, m.restart, NULL);
        if (stat(path, &st) != 0) {
            say(message, message_size, "its DEM restart %s is missing", m.restart);
            return BFB_ENOTFOUND;
        }
        if ((long long)st.st_size != m.bytes) {
            say(message, message_size, "its DEM restart %s has %lld bytes, %lld recorded",
                m.restart, (long long)st.st_size, m.bytes);
            return BFB_ENOTFOUND;
        }
        if (bfb_restart_check(path, NULL, detail, sizeof detail) != BFB_RESTART_OK) {
            say(message, message_size, "%s", detail);
            return BFB_ENOTFOUND;
        }
    }
    say(message, message_size, "complete");
    return BFB_OK;
}

typedef struct {
    char name[NAME_SIZE];
    double value;
} time_dir_t;

static int by_value_descending(const void *a, const void *b)
{
    const double x = ((const time_dir_t *)a)->value, y = ((const time_dir_t *)b)->value;
    return (x < y) - (x > y);
}

/* Time directories (names that are whole numbers) of dir, added to a unique list */
static void collect_times(const char *dir, time_dir_t **list, size_t *n, size_t *cap)
{
    DIR *d = opendir(dir);
    if (!d) return;
    const struct dirent *e;
    while ((e = readdir(d))) {
        char *end;
        const double v = strtod(e->d_name, &end);
        char path[PATH_SIZE];
        if (end == e->d_name || *end || strlen(e->d_name) >= NAME_SIZE) continue;
        if (!join(path, dir, e->d_name, NULL) || !is_dir(path)) continue;
        int seen = 0;
        for (size_t k = 0; k < *n && !seen; ++k) seen = !strcmp((*list)[k].name, e->d_name);
        if (seen) continue;
        if (*n == *cap) {
            *cap = *cap ? 2 * *cap : 64;
            *list = realloc(*list, *cap * sizeof **list);
        }
        copy_str((*list)[*n].name, NAME_SIZE, e->d_name);
        (*list)[(*n)++].value = v;
    }
    closedir(d);
}

static int move_if_there(const char *from, const char *to)
{
    struct stat st;
    if (stat(from, &st) != 0) return 1;
    return rename(from, to) == 0;
}

/* Moves <time> of the root, of every processor directory and its DEM restart */
static int quarantine_time(const char *case_dir, const char *time_name, char *dest,
                           size_t dest_size)
{
    char base[PATH_SIZE], from[PATH_SIZE], to[PATH_SIZE];
    join(base, case_dir, BFB_INCOMPLETE_TIMES_DIR, NULL);
    mkdir(base, 0777);
    for (int k = 0; k < 1000; ++k) {
        char name[NAME_SIZE + 16];
        if (k) snprintf(name, sizeof name, "%s.%d", time_name, k);
        else snprintf(name, sizeof name, "%s", time_name);
        join(to, base, name, NULL);
        if (mkdir(to, 0777) == 0) break;
        if (errno != EEXIST) return 0;
    }
    snprintf(dest, dest_size, "%s", to);
    int ok = 1;
    join(from, case_dir, time_name, NULL);
    join(to, dest, "root", NULL);
    ok &= move_if_there(from, to);
    DIR *d = opendir(case_dir);
    if (d) {
        const struct dirent *e;
        while ((e = readdir(d))) {
            if (strncmp(e->d_name, "processor", 9) != 0) continue;
            join(from, case_dir, e->d_name, time_name);
            join(to, dest, e->d_name, NULL);
            ok &= move_if_there(from, to);
        }
        closedir(d);
    }
    char restart[NAME_SIZE + 16];
    snprintf(restart, sizeof restart, "restart.%s", time_name);
    join(from, case_dir, "DEM", restart);
    join(to, dest, restart, NULL);
    ok &= move_if_there(from, to);
    return ok;
}

int bfb_write_times_latest(const char *case_dir, int quarantine, char *time_out,
                           size_t time_size, int *is_initial, char *report,
                           size_t report_size)
{
    if (report && report_size) report[0] = '\0';
    time_dir_t *times = NULL;
    size_t n = 0, cap = 0;
    char proc0[PATH_SIZE];
    collect_times(case_dir, &times, &n, &cap);
    if (join(proc0, case_dir, "processor0", NULL)) collect_times(proc0, &times, &n, &cap);
    if (n == 0) {
        append(report, report_size, "no time directory in %s", case_dir);
        free(times);
        return BFB_ENOTFOUND;
    }
    qsort(times, n, sizeof *times, by_value_descending);
    int status = BFB_OK;
    size_t chosen = n - 1;   /* the first time, unless a later one is complete */
    *is_initial = 1;
    for (size_t k = 0; k + 1 < n; ++k) {
        char why[1200];
        if (bfb_write_times_check(case_dir, times[k].name, why, sizeof why) == BFB_OK) {
            chosen = k;
            *is_initial = 0;
            break;
        }
        append(report, report_size, "%s: skipped, %s", times[k].name, why);
        if (quarantine) {
            char dest[PATH_SIZE];
            if (quarantine_time(case_dir, times[k].name, dest, sizeof dest)) {
                append(report, report_size, "; moved to %s", dest);
            } else {
                append(report, report_size, "; could not move it: %s", strerror(errno));
                status = BFB_EIO;
            }
        }
        append(report, report_size, "\n");
    }
    append(report, report_size, "%s: %s, chosen\n", times[chosen].name,
           *is_initial ? "the case's first time (no complete write time after it)"
                       : "complete (its marker, ranks and DEM restart check)");
    snprintf(time_out, time_size, "%s", times[chosen].name);
    free(times);
    return status;
}
