/* The parsers' shared pieces (bfbFixArgs.c), internal to kernels/args. */
#ifndef BFB_FIX_ARGS_SHARED_H
#define BFB_FIX_ARGS_SHARED_H

#include "bfbFixArgs.h"

/* The words being parsed and where the message goes. */
typedef struct {
    const char *style; /* "fix bfb/exchange": the message's prefix */
    int narg;
    const char *const *arg;
    char *message;
    size_t size;
} bfb_args_cursor;

/* A closed or half-open range of a number and its description for messages. */
typedef struct {
    double lo, hi;
    int lo_open;      /* lo itself refused */
    const char *what; /* e.g. "a non-negative number (kg/s)" */
    char text[96];    /* what bfb_args_range_text writes */
} bfb_args_range;

#define BFB_ARGS_SHOWN_SIZE 64

/* Writes "<style>: <format...>" to the message; returns status. */
bfb_args_status bfb_args_fail(const bfb_args_cursor *c, bfb_args_status status, const char *format, ...)
    __attribute__((format(printf, 3, 4)));
/* A word as a message shows it: cut to 48 characters, control bytes as '?'. */
const char *bfb_args_shown(const char *word, char buffer[BFB_ARGS_SHOWN_SIZE]);
/* The keyword arg[i] needs n values after it; values: what they are, for the message. */
bfb_args_status bfb_args_need(const bfb_args_cursor *c, int i, int n, const char *values);
/* The whole word a finite number (strtod), 1; else 0 and *x unchanged. */
int bfb_args_parse_number(const char *word, double *x);
bfb_args_status bfb_args_number(const bfb_args_cursor *c, const char *key, const char *word, const bfb_args_range *r,
                                double *x);
/* r->what = "a number in [lo, hi] (unit)" (unit may be NULL). */
void bfb_args_range_text(bfb_args_range *r, const char *unit);
bfb_args_status bfb_args_yes_no(const bfb_args_cursor *c, const char *key, const char *word, int *flag);
/* *which = 0 for first, 1 for second. */
bfb_args_status bfb_args_choice(const bfb_args_cursor *c, const char *key, const char *word, const char *first,
                                const char *second, int *which);
bfb_args_status bfb_args_name(const bfb_args_cursor *c, const char *key, const char *word,
                              char name[BFB_ARGS_NAME_SIZE]);
/* 'gravity <g> vector <x> <y> <z>' at arg[i] (fix nve/sphere/bfb, fix bfb/exchange):
 * acceleration = g (x, y, z)/|(x, y, z)| (m/s2), as fix gravity sets it (the unit vector
 * first, then times g); in 2-D (dimension 2) z is ignored, as fix gravity does. */
bfb_args_status bfb_args_gravity(const bfb_args_cursor *c, int i, int dimension, double acceleration[3]);
/* A decimal whole number in lo..hi, digits only (an optional leading '-'), 1; else 0. */
int bfb_args_whole_number(const char *word, long lo, long hi, long *x);

#endif
