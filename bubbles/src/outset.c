#define _POSIX_C_SOURCE 200809L
#include "outset.h"

#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

/* The names of the set; the manifest's temporary file is stale like theirs. */
static const char *const set_names[] = {"bubbles.h5", "bubbles_summary.csv", "bubbles_averages.csv",
                                        BFB_OUTSET_MANIFEST};

void bfb_test_kill_point(const char *stage)
{
    const char *at = getenv("BFB_BUBBLES_TEST_KILL_AT");
    if (at && !strcmp(at, stage)) {
        fflush(NULL);
        raise(SIGKILL);
    }
}

/* The command name of a process (Linux /proc/<pid>/comm, "self" for this one); 0, or -1
 * without /proc. */
static int process_comm(const char *pid, char *comm, size_t len)
{
    char path[64];
    snprintf(path, sizeof path, "/proc/%s/comm", pid);
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    if (!fgets(comm, (int)len, f)) comm[0] = 0;
    fclose(f);
    comm[strcspn(comm, "\n")] = 0;
    return 0;
}

/* Is pid a running bfbBubbles other than this process? A temporary file named with this
 * process's own pid is, when looked for (before this process writes it), an earlier
 * process's that had the same pid. Pids are reused (in a container every start may get
 * the same few): a live process of another program under a dead run's pid must not keep
 * that run's files forever, so where /proc tells the command name, only a process of
 * this program's name counts. */
static int process_runs(long pid)
{
    if (pid <= 0 || pid == (long)getpid()) return 0;
    int alive = kill((pid_t)pid, 0) == 0, foreign = !alive && errno == EPERM;     /* another user's */
    if (!alive && !foreign) return 0;
    char self[64], other[64], id[32];
    snprintf(id, sizeof id, "%ld", pid);
    if (process_comm("self", self, sizeof self) < 0) return 1;          /* no /proc: it may be ours */
    if (process_comm(id, other, sizeof other) < 0) return foreign;      /* hidden (hidepid): maybe ours; else gone */
    return strcmp(self, other) == 0;
}

/* Directory entries are on disk only once the directory is synced; a file system that
 * cannot sync a directory (EINVAL) keeps them anyway, so errors are not fatal. */
static void sync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY);
    if (fd < 0) return;
    (void)fsync(fd);
    close(fd);
}

/* Size and CRC-32 of a file, which is also flushed to disk. 0 or -1 (errno set). */
static int file_crc(const char *path, long long *size, unsigned long *crc, int sync)
{
    int fd = open(path, O_RDONLY);
    if (fd < 0) return -1;
    static unsigned char buf[1 << 16];
    unsigned long c = crc32(0L, Z_NULL, 0);
    long long n = 0;
    for (;;) {
        ssize_t k = read(fd, buf, sizeof buf);
        if (k < 0 && errno == EINTR) continue;
        if (k < 0) { int e = errno; close(fd); errno = e; return -1; }
        if (k == 0) break;
        c = crc32(c, buf, (uInt)k);
        n += k;
    }
    if (sync && fsync(fd) != 0) { int e = errno; close(fd); errno = e; return -1; }
    close(fd);
    *size = n;
    *crc = c;
    return 0;
}

/* "<name>.tmp.<digits>" of one of names: the pid, else -1. */
static long tmp_pid(const char *entry, const char *const *names, int nnames)
{
    for (int k = 0; k < nnames; k++) {
        size_t n = strlen(names[k]);
        if (strncmp(entry, names[k], n) || strncmp(entry + n, ".tmp.", 5)) continue;
        const char *d = entry + n + 5;
        if (!*d || strlen(d) > 9) return -1;
        for (const char *p = d; *p; p++) if (*p < '0' || *p > '9') return -1;
        return atol(d);
    }
    return -1;
}

int bfb_remove_stale_tmp(const char *dir, const char *const *names, int nnames)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int removed = 0, kept = 0;
    char list[512] = "", path[1400];
    struct dirent *e;
    while ((e = readdir(d))) {
        long pid = tmp_pid(e->d_name, names, nnames);
        if (pid < 0) continue;
        if (process_runs(pid)) { kept++; continue; }      /* another run's file, being written */
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (unlink(path) == 0) {
            removed++;
            snprintf(list + strlen(list), sizeof list - strlen(list), " %s", e->d_name);
        }
    }
    closedir(d);
    if (removed)
        bfb_bubbles_note("removed %d stale temporary file(s) of an interrupted earlier run in %s:%s", removed, dir, list);
    if (kept) bfb_bubbles_note("%d temporary file(s) in %s belong to a running process and are left alone", kept, dir);
    return removed;
}

/* The manifest's run id, pid and files; 0, or -1 when it is not one. */
static int read_manifest(const char *path, bfb_outset *m)
{
    FILE *f = fopen(path, "r");
    if (!f) return -1;
    memset(m, 0, sizeof *m);
    char line[1400], name[64];
    int ok = 0;
    while (fgets(line, sizeof line, f)) {
        long long size;
        unsigned long crc;
        if (line[0] == '#') continue;
        if (!strncmp(line, "run_id ", 7)) sscanf(line + 7, "%79s", m->run_id);
        else if (!strncmp(line, "pid ", 4)) m->pid = atol(line + 4);
        else if (sscanf(line, "file %63s %lld %lx", name, &size, &crc) == 3 && m->n < BFB_OUTSET_MAX) {
            bfb_outset_file *q = &m->f[m->n++];
            snprintf(q->name, sizeof q->name, "%s", name);
            q->size = size;
            q->crc = crc;
        } else if (!strncmp(line, "end", 3)) ok = 1;
    }
    fclose(f);
    return ok && m->pid > 0 && m->n > 0 ? 0 : -1;
}

/* Roll forward a commit whose renames a kill interrupted. */
static void complete_commit(const char *dir)
{
    char path[1400];
    bfb_outset m;
    snprintf(path, sizeof path, "%s/%s", dir, BFB_OUTSET_MANIFEST);
    if (read_manifest(path, &m) < 0) return;
    int renamed = 0;
    for (int k = 0; k < m.n; k++) {
        char tmp[1400], fin[1400];
        snprintf(tmp, sizeof tmp, "%s/%s.tmp.%ld", dir, m.f[k].name, m.pid);
        struct stat st;
        if (stat(tmp, &st) != 0) continue;                    /* renamed already */
        if (process_runs(m.pid)) {
            bfb_bubbles_note("%s: run %s (pid %ld) is committing its output set now", dir, m.run_id, m.pid);
            return;
        }
        long long size;
        unsigned long crc;
        if (file_crc(tmp, &size, &crc, 0) < 0 || size != m.f[k].size || crc != m.f[k].crc) continue;
        snprintf(fin, sizeof fin, "%s/%s", dir, m.f[k].name);
        if (rename(tmp, fin) == 0) renamed++;
    }
    if (!renamed) return;
    sync_dir(dir);
    bfb_bubbles_note("%s: completed the output set of the interrupted run %s (%d file(s) renamed into place)", dir,
                     m.run_id, renamed);
}

int bfb_outset_prepare(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) return 0;
    complete_commit(dir);
    bfb_remove_stale_tmp(dir, set_names, (int)(sizeof set_names / sizeof set_names[0]));
    return 0;
}

void bfb_outset_begin(bfb_outset *s, const char *dir)
{
    memset(s, 0, sizeof *s);
    snprintf(s->dir, sizeof s->dir, "%s", dir);
    s->pid = (long)getpid();
    unsigned int rnd = 0;
    int fd = open("/dev/urandom", O_RDONLY);
    if (fd < 0 || read(fd, &rnd, sizeof rnd) != (ssize_t)sizeof rnd) {
        struct timespec t;
        clock_gettime(CLOCK_REALTIME, &t);
        rnd = (unsigned int)t.tv_nsec;
    }
    if (fd >= 0) close(fd);
    time_t now = time(NULL);
    struct tm tm;
    char stamp[32] = "unknown";
    if (gmtime_r(&now, &tm)) strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
    snprintf(s->run_id, sizeof s->run_id, "%s-%ld-%08x", stamp, s->pid, rnd);
}

const char *bfb_outset_tmp_path(bfb_outset *s, const char *name)
{
    if (s->n == BFB_OUTSET_MAX) return NULL;
    bfb_outset_file *q = &s->f[s->n++];
    char tmp[sizeof q->tmp];
    snprintf(tmp, sizeof tmp, "%s/%s.tmp.%ld", s->dir, name, s->pid);
    memcpy(q->tmp, tmp, sizeof tmp);
    snprintf(q->name, sizeof q->name, "%s", name);
    return q->tmp;
}

static bfb_outset_file *find(bfb_outset *s, const char *name)
{
    for (int k = 0; k < s->n; k++) if (!strcmp(s->f[k].name, name)) return &s->f[k];
    return NULL;
}

int bfb_outset_staged(bfb_outset *s, const char *name)
{
    bfb_outset_file *q = find(s, name);
    if (!q) return bfb_bubbles_fail("output set: %s was not registered", name);
    if (file_crc(q->tmp, &q->size, &q->crc, 1) < 0) return bfb_bubbles_fail("cannot write %s: %s", q->tmp, strerror(errno));
    q->staged = 1;
    char stage[96];
    snprintf(stage, sizeof stage, "staged:%s", name);
    bfb_test_kill_point(stage);
    return 0;
}

static int write_text(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    if (!f) return bfb_bubbles_fail("cannot write %s: %s", path, strerror(errno));
    int ok = fwrite(text, 1, len, f) == len;
    ok &= fflush(f) == 0;
    ok &= fsync(fileno(f)) == 0;
    ok &= fclose(f) == 0;
    return ok ? 0 : bfb_bubbles_fail("cannot write %s: %s", path, strerror(errno));
}

int bfb_outset_stage_text(bfb_outset *s, const char *name, const char *text, size_t len)
{
    const char *tmp = bfb_outset_tmp_path(s, name);
    if (!tmp) return bfb_bubbles_fail("output set: too many files");
    if (write_text(tmp, text, len) < 0) return -1;
    return bfb_outset_staged(s, name);
}

void bfb_outset_abandon(bfb_outset *s)
{
    for (int k = 0; k < s->n; k++) unlink(s->f[k].tmp);
    s->n = 0;
}

int bfb_outset_commit(bfb_outset *s)
{
    char text[2048], man[1300], mtmp[1400];
    int len = snprintf(text, sizeof text,
                       "# bfbBubbles output set: complete when every file below has this size (bytes) and CRC-32\n"
                       "# (zlib's crc32, hex); bubbles.h5 carries the run_id as a root attribute.\n"
                       "run_id %s\npid %ld\n", s->run_id, s->pid);
    for (int k = 0; k < s->n; k++) {
        if (!s->f[k].staged) { bfb_outset_abandon(s); return bfb_bubbles_fail("output set: %s not written", s->f[k].name); }
        len += snprintf(text + len, sizeof text - (size_t)len, "file %s %lld %08lx\n", s->f[k].name, s->f[k].size,
                        s->f[k].crc);
    }
    len += snprintf(text + len, sizeof text - (size_t)len, "end\n");
    snprintf(man, sizeof man, "%s/%s", s->dir, BFB_OUTSET_MANIFEST);
    snprintf(mtmp, sizeof mtmp, "%s.tmp.%ld", man, s->pid);
    if (write_text(mtmp, text, (size_t)len) < 0) { unlink(mtmp); bfb_outset_abandon(s); return -1; }
    bfb_test_kill_point("manifest-staged");
    if (rename(mtmp, man) != 0) {
        int e = errno;
        unlink(mtmp);
        bfb_outset_abandon(s);
        return bfb_bubbles_fail("cannot rename %s to %s: %s", mtmp, man, strerror(e));
    }
    sync_dir(s->dir);
    bfb_test_kill_point("committed");
    for (int k = 0; k < s->n; k++) {
        char fin[1300], stage[96];
        snprintf(fin, sizeof fin, "%s/%s", s->dir, s->f[k].name);
        /* after the commit a failed rename leaves the manifest's temporary file for the next
         * run to complete, so it is not removed */
        if (rename(s->f[k].tmp, fin) != 0)
            return bfb_bubbles_fail("cannot rename %s to %s: %s (the next run completes it)", s->f[k].tmp, fin,
                                    strerror(errno));
        snprintf(stage, sizeof stage, "renamed:%s", s->f[k].name);
        bfb_test_kill_point(stage);
    }
    sync_dir(s->dir);
    return 0;
}
