/* OpenFOAM file-format reader, part 1: streams, tokens, skipping entries and the
 * FoamFile header (the lists, faces and fields are in foamlist.c); see foamio.h.
 * Format references: OpenFOAM's ISstream/UIListStream (token rules) and
 * IOobject::writeHeader. */
#define _POSIX_C_SOURCE 200809L
#include "foamio.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <zlib.h>

static void set_path(foam_stream *s, const char *name)
{
    snprintf(s->path, sizeof s->path, "%s", name);
}

static void init_stream(foam_stream *s)
{
    memset(s, 0, sizeof *s);
    s->line = 1;
    s->label_bytes = 4;
    s->scalar_bytes = 8;
}

int foam_file_exists(const char *path)
{
    struct stat st;
    char gz[600];
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode)) return 1;
    snprintf(gz, sizeof gz, "%s.gz", path);
    return stat(gz, &st) == 0 && S_ISREG(st.st_mode);
}

int foam_open(foam_stream *s, const char *path)
{
    char gzname[600];
    const char *use = path;
    struct stat st;
    init_stream(s);
    if (stat(path, &st) != 0) {
        snprintf(gzname, sizeof gzname, "%s.gz", path);
        if (stat(gzname, &st) != 0) {
            set_path(s, path);
            snprintf(s->err, sizeof s->err, "%s: cannot open (nor %s.gz): %s", path, path, strerror(errno));
            return -1;
        }
        use = gzname;
    }
    set_path(s, use);
    gzFile f = gzopen(use, "rb");
    if (!f) {
        snprintf(s->err, sizeof s->err, "%s: cannot open: %s", use, strerror(errno));
        return -1;
    }
    gzbuffer(f, 1 << 17);
    size_t cap = (size_t)st.st_size + 1024, len = 0;
    unsigned char *buf = malloc(cap + 1);
    if (!buf) { gzclose(f); snprintf(s->err, sizeof s->err, "%s: out of memory", use); return -1; }
    for (;;) {
        if (cap - len < (1u << 16)) {
            size_t ncap = cap * 2;
            unsigned char *nb = realloc(buf, ncap + 1);
            if (!nb) { free(buf); gzclose(f); snprintf(s->err, sizeof s->err, "%s: out of memory", use); return -1; }
            buf = nb; cap = ncap;
        }
        size_t want = cap - len;
        if (want > (1u << 30)) want = 1u << 30;
        int got = gzread(f, buf + len, (unsigned)want);
        if (got < 0) {
            int ez; const char *m = gzerror(f, &ez);
            snprintf(s->err, sizeof s->err, "%s: read error after %zu bytes: %s (corrupt or truncated gzip?)", use, len, m);
            free(buf); gzclose(f); return -1;
        }
        if (got == 0) break;
        len += (size_t)got;
    }
    /* zlib reports a truncated gzip stream only through gzerror/gzclose. */
    int ez = 0; const char *m = gzerror(f, &ez);
    if (ez != Z_OK && ez != Z_BUF_ERROR) {
        snprintf(s->err, sizeof s->err, "%s: gzip error after %zu bytes: %s", use, len, m);
        free(buf); gzclose(f); return -1;
    }
    if (ez == Z_BUF_ERROR) {
        snprintf(s->err, sizeof s->err, "%s: truncated gzip stream after %zu bytes", use, len);
        free(buf); gzclose(f); return -1;
    }
    gzclose(f);
    buf[len] = 0;
    s->buf = buf; s->len = len;
    return 0;
}

int foam_open_mem(foam_stream *s, const char *name, const void *data, size_t len)
{
    init_stream(s);
    set_path(s, name);
    s->buf = malloc(len + 1);
    if (!s->buf) { snprintf(s->err, sizeof s->err, "%s: out of memory", name); return -1; }
    if (len) memcpy(s->buf, data, len);
    s->buf[len] = 0;
    s->len = len;
    return 0;
}

void foam_close(foam_stream *s)
{
    free(s->buf);
    s->buf = NULL;
}

int foam_failf(foam_stream *s, const char *fmt, ...)
{
    char msg[FOAM_ERRLEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(s->err, sizeof s->err, "%s:%d (byte %zu): %s", s->path, s->line, s->pos, msg);
    return -1;
}

static void describe(const foam_token *t, char *d, size_t n)
{
    switch (t->type) {
    case FT_EOF: snprintf(d, n, "end of file"); break;
    case FT_PUNCT: snprintf(d, n, "'%c'", t->punct); break;
    case FT_STRING: snprintf(d, n, "string \"%.60s\"", t->text); break;
    default: snprintf(d, n, "'%.60s'", t->text); break;
    }
}

int foam_fail(foam_stream *s, const foam_token *t, const char *expected)
{
    char d[128];
    describe(t, d, sizeof d);
    snprintf(s->err, sizeof s->err, "%s:%d (byte %zu): expected %s, found %s",
             s->path, t->line, t->offset, expected, d);
    return -1;
}

/* Skip whitespace and C/C++ comments. */
static int skip_space(foam_stream *s)
{
    while (s->pos < s->len) {
        unsigned char c = s->buf[s->pos];
        if (c == '\n') { s->line++; s->pos++; }
        else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') s->pos++;
        else if (c == '/' && s->pos + 1 < s->len && s->buf[s->pos + 1] == '/') {
            while (s->pos < s->len && s->buf[s->pos] != '\n') s->pos++;
        } else if (c == '/' && s->pos + 1 < s->len && s->buf[s->pos + 1] == '*') {
            size_t start = s->pos; int l0 = s->line;
            s->pos += 2;
            for (;;) {
                if (s->pos + 1 >= s->len) {
                    s->pos = start; s->line = l0;
                    return foam_failf(s, "unterminated /* comment");
                }
                if (s->buf[s->pos] == '*' && s->buf[s->pos + 1] == '/') { s->pos += 2; break; }
                if (s->buf[s->pos] == '\n') s->line++;
                s->pos++;
            }
        } else break;
    }
    return 0;
}

static int is_punct(unsigned char c)
{
    return c == '(' || c == ')' || c == '{' || c == '}' || c == '[' || c == ']' || c == ';' || c == ',';
}

int foam_next(foam_stream *s, foam_token *t)
{
    if (skip_space(s) < 0) return -1;
    t->offset = s->pos;
    t->line = s->line;
    t->text[0] = 0;
    t->is_int = 0;
    if (s->pos >= s->len) { t->type = FT_EOF; return 0; }
    unsigned char c = s->buf[s->pos];
    if (is_punct(c)) {
        t->type = FT_PUNCT; t->punct = (char)c; t->text[0] = (char)c; t->text[1] = 0;
        s->pos++;
        return 0;
    }
    if (c == '"') {
        size_t k = 0;
        s->pos++;
        while (s->pos < s->len && s->buf[s->pos] != '"') {
            if (s->buf[s->pos] == '\\' && s->pos + 1 < s->len) s->pos++;
            if (s->buf[s->pos] == '\n') s->line++;
            if (k + 1 < sizeof t->text) t->text[k++] = (char)s->buf[s->pos];
            s->pos++;
        }
        if (s->pos >= s->len) { s->pos = t->offset; s->line = t->line; return foam_failf(s, "unterminated string"); }
        s->pos++;
        t->text[k] = 0;
        t->type = FT_STRING;
        return 0;
    }
    size_t start = s->pos;
    while (s->pos < s->len) {
        unsigned char d = s->buf[s->pos];
        if (d <= ' ' || is_punct(d) || d == '"') break;
        if (d == '/' && s->pos + 1 < s->len && (s->buf[s->pos + 1] == '/' || s->buf[s->pos + 1] == '*')) break;
        s->pos++;
    }
    size_t n = s->pos - start;
    if (n == 0) { /* a control character or byte that cannot start a token */
        return foam_failf(s, "unexpected byte 0x%02x", c);
    }
    if (n >= sizeof t->text) {
        s->pos = start;
        return foam_failf(s, "token longer than %zu characters (binary data in an ASCII file?)", sizeof t->text - 1);
    }
    memcpy(t->text, s->buf + start, n);
    t->text[n] = 0;
    t->type = FT_WORD;
    const char *p = (const char *)s->buf + start;
    unsigned char f = (unsigned char)p[0];
    /* Fast path for plain integers (labels, sizes): most tokens of a mesh. */
    {
        size_t i = (f == '-' || f == '+') ? 1 : 0;
        if (n > i && n - i < 19) {
            long long v = 0;
            size_t j = i;
            while (j < n && p[j] >= '0' && p[j] <= '9') v = v * 10 + (p[j++] - '0');
            if (j == n) {
                t->type = FT_NUMBER;
                t->is_int = 1;
                t->ival = f == '-' ? -v : v;
                t->num = (double)t->ival;
                return 0;
            }
        }
    }
    if ((f >= '0' && f <= '9') || f == '-' || f == '+' || f == '.' ||
        !strcmp(t->text, "nan") || !strcmp(t->text, "inf") || !strcmp(t->text, "-nan")) {
        /* strtod straight on the buffer: it is NUL-terminated, so strtod stops
         * inside it, and the number must end exactly at the token end. */
        char *end;
        double v = strtod(p, &end);
        if (end == p + n) {
            t->type = FT_NUMBER;
            t->num = v;
        }
    }
    return 0;
}

int foam_peek(foam_stream *s, foam_token *t)
{
    size_t p = s->pos; int l = s->line;
    int r = foam_next(s, t);
    s->pos = p; s->line = l;
    return r;
}

int foam_expect(foam_stream *s, char p)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_PUNCT || t.punct != p) {
        char e[8]; snprintf(e, sizeof e, "'%c'", p);
        return foam_fail(s, &t, e);
    }
    return 0;
}

int foam_expect_eof(foam_stream *s)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_EOF) return foam_fail(s, &t, "end of file after the data");
    return 0;
}

/* Skip a balanced group whose opening punctuation has been read. */
static int skip_group_at(foam_stream *s, char open, int level);
#define skip_group(s, open) skip_group_at((s), (open), 1)

/* List<T> element sizes in binary streams. */
static int binary_elem_size(const foam_stream *s, const char *type)
{
    const char *lt = strchr(type, '<');
    if (!lt) return 0;
    lt++;
    int sc = s->scalar_bytes;
    if (!strncmp(lt, "scalar>", 7)) return sc;
    if (!strncmp(lt, "vector>", 7)) return 3 * sc;
    if (!strncmp(lt, "sphericalTensor>", 16)) return sc;
    if (!strncmp(lt, "symmTensor>", 11)) return 6 * sc;
    if (!strncmp(lt, "tensor>", 7)) return 9 * sc;
    if (!strncmp(lt, "label>", 6)) return s->label_bytes;
    if (!strncmp(lt, "bool>", 5)) return 1;
    return -1;
}

static int skip_binary_list(foam_stream *s, const char *type)
{
    int es = binary_elem_size(s, type);
    foam_token t;
    if (es < 0) return foam_failf(s, "cannot skip binary %s: unknown element type", type);
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_NUMBER || !t.is_int || t.ival < 0) return foam_fail(s, &t, "a list size");
    long long n = t.ival;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type == FT_PUNCT && t.punct == '(') {
        if (n > 0) {
            if ((unsigned long long)n > (s->len - s->pos) / (unsigned)es)
                return foam_failf(s, "binary %s of %lld elements needs %lld bytes, only %zu left (truncated?)",
                                  type, n, n * es, s->len - s->pos);
            s->pos += (size_t)n * (size_t)es;
        }
        return foam_expect(s, ')');
    }
    if (t.type == FT_PUNCT && t.punct == '{') {
        if ((size_t)es > s->len - s->pos) return foam_failf(s, "truncated uniform binary list");
        s->pos += (size_t)es;
        return foam_expect(s, '}');
    }
    return foam_fail(s, &t, "'(' or '{' after the list size");
}

/* level: nesting depth of this group (the recursion is bounded by it). */
static int skip_group_at(foam_stream *s, char open, int level)
{
    char close = open == '(' ? ')' : open == '{' ? '}' : ']';
    foam_token t;
    for (;;) {
        if (foam_next(s, &t) < 0) return -1;
        if (t.type == FT_EOF) {
            char e[40]; snprintf(e, sizeof e, "'%c' to close the group", close);
            return foam_fail(s, &t, e);
        }
        if (t.type == FT_WORD && s->binary && !strncmp(t.text, "List<", 5)) {
            if (skip_binary_list(s, t.text) < 0) return -1;
            continue;
        }
        if (t.type != FT_PUNCT) continue;
        if (t.punct == '(' || t.punct == '{' || t.punct == '[') {
            if (level >= 64) return foam_failf(s, "nesting deeper than 64");
            if (skip_group_at(s, t.punct, level + 1) < 0) return -1;
        } else if (t.punct == ')' || t.punct == '}' || t.punct == ']') {
            if (t.punct != close) {
                char e[40]; snprintf(e, sizeof e, "'%c'", close);
                return foam_fail(s, &t, e);
            }
            return 0;
        }
    }
}

int foam_skip_value(foam_stream *s)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type == FT_PUNCT && t.punct == '{') return skip_group(s, '{');
    for (;;) {
        if (t.type == FT_EOF) return foam_fail(s, &t, "';' to end the entry");
        if (t.type == FT_PUNCT) {
            if (t.punct == ';') return 0;
            if (t.punct == '(' || t.punct == '{' || t.punct == '[') {
                if (skip_group(s, t.punct) < 0) return -1;
            } else if (t.punct == ')' || t.punct == '}' || t.punct == ']') {
                return foam_fail(s, &t, "';' to end the entry");
            }
        } else if (t.type == FT_WORD && s->binary && !strncmp(t.text, "List<", 5)) {
            if (skip_binary_list(s, t.text) < 0) return -1;
        }
        if (foam_next(s, &t) < 0) return -1;
    }
}

int foam_read_header(foam_stream *s, const char *want_class)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type != FT_WORD || strcmp(t.text, "FoamFile")) return foam_fail(s, &t, "the 'FoamFile' header");
    if (foam_expect(s, '{') < 0) return -1;
    int have_format = 0;
    for (;;) {
        if (foam_next(s, &t) < 0) return -1;
        if (t.type == FT_PUNCT && t.punct == '}') break;
        if (t.type != FT_WORD) return foam_fail(s, &t, "a FoamFile keyword or '}'");
        char key[64];
        snprintf(key, sizeof key, "%s", t.text);
        foam_token v;
        if (foam_next(s, &v) < 0) return -1;
        if (v.type != FT_WORD && v.type != FT_STRING && v.type != FT_NUMBER) return foam_fail(s, &v, "a FoamFile entry value");
        if (!strcmp(key, "format")) {
            if (!strcmp(v.text, "ascii")) s->binary = 0;
            else if (!strcmp(v.text, "binary")) s->binary = 1;
            else return foam_fail(s, &v, "format ascii or binary");
            have_format = 1;
        } else if (!strcmp(key, "class")) {
            snprintf(s->cls, sizeof s->cls, "%s", v.text);
        } else if (!strcmp(key, "object")) {
            snprintf(s->object, sizeof s->object, "%s", v.text);
        } else if (!strcmp(key, "note")) {
            snprintf(s->note, sizeof s->note, "%s", v.text);
        } else if (!strcmp(key, "arch")) {
            /* e.g. "LSB;label=32;scalar=64" */
            const char *p;
            if (strstr(v.text, "MSB")) return foam_fail(s, &v, "a little-endian (LSB) arch");
            if ((p = strstr(v.text, "label="))) {
                int b = atoi(p + 6);
                if (b != 32 && b != 64) return foam_fail(s, &v, "label=32 or label=64");
                s->label_bytes = b / 8;
            }
            if ((p = strstr(v.text, "scalar="))) {
                int b = atoi(p + 7);
                if (b != 32 && b != 64) return foam_fail(s, &v, "scalar=32 or scalar=64");
                s->scalar_bytes = b / 8;
            }
        }
        /* The rest of the entry (normally just ';'). */
        if (foam_next(s, &t) < 0) return -1;
        while (!(t.type == FT_PUNCT && t.punct == ';')) {
            if (t.type == FT_EOF || (t.type == FT_PUNCT && (t.punct == '}' || t.punct == '{')))
                return foam_fail(s, &t, "';' after the FoamFile entry");
            if (foam_next(s, &t) < 0) return -1;
        }
    }
    if (!have_format) s->binary = 0;
    if (want_class) {
        int ok = 0;
        const char *p = want_class;
        while (*p) {
            const char *e = strchr(p, '|');
            size_t n = e ? (size_t)(e - p) : strlen(p);
            if (strlen(s->cls) == n && !strncmp(s->cls, p, n)) ok = 1;
            if (!e) break;
            p = e + 1;
        }
        if (!ok) return foam_failf(s, "FoamFile class is '%s', expected %s", s->cls, want_class);
    }
    return 0;
}
