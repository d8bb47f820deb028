/* What the three fix parsers share: words, numbers, messages and the RanPark seed rule
 * (bfbFixArgs.h).  The parsers themselves: bfbExchangeArgs.c, bfbContactLsdArgs.c,
 * bfbHeatGranArgs.c. */
#include "bfbFixArgsShared.h"

#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bfb_args_status bfb_args_fail(const bfb_args_cursor *c, bfb_args_status status, const char *format, ...)
{
    if (!c->message || c->size == 0) return status;
    const int n = snprintf(c->message, c->size, "%s: ", c->style);
    if (n >= 0 && (size_t)n < c->size) {
        va_list ap;
        va_start(ap, format);
        vsnprintf(c->message + n, c->size - (size_t)n, format, ap);
        va_end(ap);
    }
    return status;
}

const char *bfb_args_shown(const char *word, char buffer[BFB_ARGS_SHOWN_SIZE])
{
    /* at most 48 characters of a word, control bytes as '?': a message stays one
     * readable line whatever the script held */
    size_t n = 0;
    for (; word[n] && n < 48; ++n) {
        const unsigned char b = (unsigned char)word[n];
        buffer[n] = (b < 0x20 || b == 0x7f) ? '?' : (char)b;
    }
    if (word[n]) {
        memcpy(buffer + n, "...", 3);
        n += 3;
    }
    buffer[n] = '\0';
    return buffer;
}

bfb_args_status bfb_args_need(const bfb_args_cursor *c, int i, int n, const char *values)
{
    if (i + n < c->narg) return BFB_ARGS_OK;
    return bfb_args_fail(c, BFB_ARGS_MISSING_VALUE, "keyword '%s' needs %d value(s): %s", c->arg[i], n, values);
}

int bfb_args_parse_number(const char *word, double *x)
{
    char *end = NULL;
    const double v = strtod(word, &end);
    if (end == word || *end != '\0' || !isfinite(v)) return 0;
    *x = v;
    return 1;
}

bfb_args_status bfb_args_number(const bfb_args_cursor *c, const char *key, const char *word, const bfb_args_range *r,
                                double *x)
{
    double v = 0.0;
    const int ok = bfb_args_parse_number(word, &v) && v >= r->lo && v <= r->hi && !(r->lo_open && v == r->lo);
    if (ok) {
        *x = v;
        return BFB_ARGS_OK;
    }
    char shown[BFB_ARGS_SHOWN_SIZE];
    return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword '%s' needs %s, got '%s'", key, r->what,
                         bfb_args_shown(word, shown));
}

void bfb_args_range_text(bfb_args_range *r, const char *unit)
{
    /* "a number in (0, 10]", "a number in [0, inf) (K)" */
    const int n = snprintf(r->text, sizeof r->text, "a number in %c%g, %g%c", r->lo_open ? '(' : '[', r->lo, r->hi,
                           isinf(r->hi) ? ')' : ']');
    if (unit && n > 0 && (size_t)n < sizeof r->text) snprintf(r->text + n, sizeof r->text - (size_t)n, " (%s)", unit);
    r->what = r->text;
}

bfb_args_status bfb_args_yes_no(const bfb_args_cursor *c, const char *key, const char *word, int *flag)
{
    if (!strcmp(word, "yes")) *flag = 1;
    else if (!strcmp(word, "no")) *flag = 0;
    else {
        char shown[BFB_ARGS_SHOWN_SIZE];
        return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword '%s' needs 'yes' or 'no', got '%s'", key,
                             bfb_args_shown(word, shown));
    }
    return BFB_ARGS_OK;
}

bfb_args_status bfb_args_choice(const bfb_args_cursor *c, const char *key, const char *word, const char *first,
                                const char *second, int *which)
{
    if (!strcmp(word, first)) *which = 0;
    else if (!strcmp(word, second)) *which = 1;
    else {
        char shown[BFB_ARGS_SHOWN_SIZE];
        return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword '%s' takes '%s' or '%s', got '%s'", key, first, second,
                             bfb_args_shown(word, shown));
    }
    return BFB_ARGS_OK;
}

bfb_args_status bfb_args_name(const bfb_args_cursor *c, const char *key, const char *word, char name[BFB_ARGS_NAME_SIZE])
{
    const size_t n = strlen(word);
    if (n == 0 || n >= BFB_ARGS_NAME_SIZE)
        return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword '%s atom' needs the name of a property/atom (1..%d "
                             "characters), got %zu characters", key, BFB_ARGS_NAME_SIZE - 1, n);
    memcpy(name, word, n + 1);
    return BFB_ARGS_OK;
}

int bfb_args_whole_number(const char *word, long lo, long hi, long *x)
{
    /* digits only (an optional '-'): no blanks, signs or suffixes that strtol would pass over */
    const char *p = word + (word[0] == '-');
    if (!*p) return 0;
    for (const char *q = p; *q; ++q)
        if (*q < '0' || *q > '9') return 0;
    if (strlen(p) > 18) return 0; /* beyond any range here, and beyond long's overflow */
    const long v = strtol(word, NULL, 10);
    if (v < lo || v > hi) return 0;
    *x = v;
    return 1;
}

/* ---- the RanPark seed ---------------------------------------------------------------- */

int bfb_is_prime(long n)
{
    if (n < 2) return 0;
    if (n < 4) return 1;
    if (n % 2 == 0 || n % 3 == 0) return 0;
    for (long d = 5; d <= n / d; d += 6)
        if (n % d == 0 || n % (d + 2) == 0) return 0;
    return 1;
}

/* The largest seed rank 0 may take: rank r's seed + r stays below the modulus 2^31 - 1. */
static long largest_seed(int ranks) { return (long)INT_MAX - 1 - (long)((ranks < 1 ? 1 : ranks) - 1); }

int bfb_park_seed_valid(const char *text, int ranks, int tolerant, int *seed)
{
    long v = 0;
    if (text[0] == '-' || !bfb_args_whole_number(text, 1, largest_seed(ranks), &v)) return 0;
    if (!tolerant && (v < 10007 || !bfb_is_prime(v))) return 0;
    *seed = (int)v;
    return 1;
}

void bfb_park_seed_rule(int ranks, int tolerant, char *text, size_t size)
{
    if (tolerant) snprintf(text, size, "a whole number in 1..%ld", largest_seed(ranks));
    else snprintf(text, size, "a prime number in 10007..%ld", largest_seed(ranks));
}

static const bfb_args_range gravity_magnitude = {0.0, HUGE_VAL, 0, "a non-negative number (m/s2)", ""};
static const bfb_args_range gravity_component = {-HUGE_VAL, HUGE_VAL, 0, "a number", ""};

/* 'gravity <g> vector <x> <y> <z>' at arg[i]: a = g (x, y, z)/|(x, y, z)|, as fix gravity
 * sets its acceleration (the unit vector first, then times g). */
bfb_args_status bfb_args_gravity(const bfb_args_cursor *c, int i, int dimension, double acceleration[3])
{
    const char *const *arg = c->arg;
    bfb_args_status s = bfb_args_need(c, i, 5, "<g (m/s2)> vector <x> <y> <z>");
    double g = 0.0, d[3] = {0.0, 0.0, 0.0};
    if (!s) s = bfb_args_number(c, "gravity", arg[i + 1], &gravity_magnitude, &g);
    if (!s && strcmp(arg[i + 2], "vector"))
        s = bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "use 'gravity <g (m/s2)> vector <x> <y> <z>' (keyword 'gravity')");
    for (int k = 0; k < 3 && !s; ++k) s = bfb_args_number(c, "vector", arg[i + 3 + k], &gravity_component, &d[k]);
    if (s) return s;
    if (dimension == 2) d[2] = 0.0;
    const double length = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(length > 0.0) || !isfinite(length))
        return bfb_args_fail(c, BFB_ARGS_BAD_VALUE, "keyword 'gravity' needs a direction 'vector <x> <y> <z>' of "
                                                    "finite, non-zero length%s",
                             dimension == 2 ? " in the x-y plane (a 2-D run)" : "");
    for (int k = 0; k < 3; ++k) acceleration[k] = g * (d[k] / length);
    return BFB_ARGS_OK;
}
