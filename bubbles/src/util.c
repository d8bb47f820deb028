#define _POSIX_C_SOURCE 200809L
#include "util.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

static void vmessage(const char *kind, const char *fmt, va_list ap)
{
    fprintf(stderr, "bfbBubbles: %s", kind);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
}

int bfb_bubbles_fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmessage("error: ", fmt, ap);
    va_end(ap);
    return -1;
}

void bfb_bubbles_note(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vmessage("", fmt, ap);
    va_end(ap);
}

void *bfb_xcalloc(size_t n, size_t s)
{
    void *p = calloc(n ? n : 1, s);
    if (!p) { fprintf(stderr, "bfbBubbles: error: out of memory (%zu x %zu bytes)\n", n, s); exit(2); }
    return p;
}

void *bfb_xrealloc(void *p, size_t s)
{
    void *q = realloc(p, s ? s : 1);
    if (!q) { fprintf(stderr, "bfbBubbles: error: out of memory (%zu bytes)\n", s); exit(2); }
    return q;
}

void bfb_sb_printf(bfb_sbuf *b, const char *fmt, ...)
{
    va_list ap;
    for (;;) {
        va_start(ap, fmt);
        int k = vsnprintf(b->s ? b->s + b->n : NULL, b->s ? b->cap - b->n : 0, fmt, ap);
        va_end(ap);
        if (k < 0) return;
        if (b->s && b->n + (size_t)k < b->cap) { b->n += (size_t)k; return; }
        b->cap = (b->cap + (size_t)k + 1) * 2;
        b->s = bfb_xrealloc(b->s, b->cap);
    }
}

int bfb_write_atomic_text(const char *path, const char *text, size_t len)
{
    char tmp[1300];
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    if (!f) return bfb_bubbles_fail("cannot write %s: %s", tmp, strerror(errno));
    int ok = fwrite(text, 1, len, f) == len;
    ok &= fflush(f) == 0;
    ok &= fclose(f) == 0;
    if (!ok || rename(tmp, path) != 0) { unlink(tmp); return bfb_bubbles_fail("cannot write %s: %s", path, strerror(errno)); }
    return 0;
}

int bfb_mkdirs(const char *dir)
{
    char p[1100];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; s++) {
        if (*s != '/') continue;
        *s = 0;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) return bfb_bubbles_fail("cannot create %s: %s", p, strerror(errno));
        *s = '/';
    }
    if (mkdir(p, 0777) != 0 && errno != EEXIST) return bfb_bubbles_fail("cannot create %s: %s", p, strerror(errno));
    return 0;
}

int bfb_parse_double(const char *s, double *v)
{
    char *e;
    errno = 0;
    *v = strtod(s, &e);
    return (e != s && *e == 0 && errno == 0 && isfinite(*v)) ? 0 : -1;
}
