/* bfb_restart_check on restart files built byte by byte in LIGGGHTS 3.8's layout: a
 * whole file passes with its header's counts; every shorter prefix (each possible cut
 * of a killed write) and damaged headers fail, never pass. */
#include "bfbRestartFile.h"
#include "bfbCheck.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct { unsigned char *d; size_t n, cap; } buf_t;

static void put(buf_t *b, const void *p, size_t n)
{
    if (b->n + n > b->cap) {
        b->cap = 2 * (b->n + n);
        b->d = realloc(b->d, b->cap);
    }
    memcpy(b->d + b->n, p, n);
    b->n += n;
}
static void put_int(buf_t *b, int v) { put(b, &v, sizeof v); }
static void put_flag_int(buf_t *b, int flag, int v) { put_int(b, flag); put_int(b, v); }
static void put_flag_big(buf_t *b, int flag, int64_t v) { put_int(b, flag); put(b, &v, sizeof v); }
static void put_flag_dbl(buf_t *b, int flag, double v) { put_int(b, flag); put(b, &v, sizeof v); }
static void put_flag_str(buf_t *b, int flag, const char *s)
{
    put_int(b, flag);
    put_int(b, (int)strlen(s) + 1);
    put(b, s, strlen(s) + 1);
}

/* A file of natoms atoms of record length rec, split over nprocs chunks */
static buf_t make_file(int natoms, int nprocs, int rec)
{
    buf_t b = {0};
    put_flag_str(&b, 0, "Version LIGGGHTS-PUBLIC 3.8.0, compiled 2023-01-01");
    put_flag_int(&b, 1, 4);
    put_flag_int(&b, 2, 4);
    put_flag_int(&b, 3, 8);
    put_flag_str(&b, 4, "si");
    put_flag_big(&b, 5, 12345);
    put_flag_int(&b, 6, 3);
    put_flag_int(&b, 7, nprocs);
    for (int f = 8; f <= 21; ++f) put_flag_int(&b, f, 1);
    put_flag_str(&b, 22, "granular");
    put_flag_big(&b, 23, natoms);
    put_flag_int(&b, 24, 2);
    for (int f = 25; f <= 36; ++f) {
        if (f == 25 || f == 28 || f == 31 || f == 34) put_flag_big(&b, f, 0);
        else put_flag_int(&b, f, 0);
    }
    for (int f = 37; f <= 48; ++f) put_flag_dbl(&b, f, 0.001 * f);
    put_int(&b, -1);
    /* groups, type arrays, force field, fixes: opaque to the check */
    for (int k = 0; k < 301; ++k) {
        unsigned char c = (unsigned char)(k * 37 + 11);
        put(&b, &c, 1);
    }
    int left = natoms;
    for (int p = 0; p < nprocs; ++p) {
        const int mine = p == nprocs - 1 ? left : natoms / nprocs;
        left -= mine;
        put_int(&b, mine * rec);
        for (int a = 0; a < mine; ++a) {
            double r[64] = {(double)rec, 0.001 * a, 0.002, 0.003};
            for (int k = 4; k < rec; ++k) r[k] = 1.5 * k;
            put(&b, r, (size_t)rec * sizeof(double));
        }
    }
    return b;
}

int main(void)
{
    char msg[512];
    bfb_restart_info info;
    const int cases[][3] = {{40, 1, 24}, {37, 2, 19}, {0, 1, 24}, {9, 3, 30}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        buf_t b = make_file(cases[c][0], cases[c][1], cases[c][2]);
        BFB_CHECK(bfb_restart_check_bytes(b.d, b.n, "whole", &info, msg, sizeof msg) == BFB_RESTART_OK);
        BFB_CHECK(info.natoms == cases[c][0] && info.nprocs == cases[c][1] && info.ntypes == 2);
        BFB_CHECK(info.ntimestep == 12345 && !strcmp(info.atom_style, "granular"));
        BFB_CHECK(strstr(info.version, "3.8.0") != NULL);
        /* every cut of the file fails, naming the file */
        int passed_cut = 0, named = 1;
        for (size_t n = 0; n < b.n; ++n) {
            msg[0] = '\0';
            if (bfb_restart_check_bytes(b.d, n, "cut", NULL, msg, sizeof msg) == BFB_RESTART_OK) ++passed_cut;
            if (!strstr(msg, "restart file cut")) named = 0;
        }
        BFB_CHECK(passed_cut == 0);
        BFB_CHECK(named);
        free(b.d);
    }
    /* the cut the issue names: 200 bytes, inside the header */
    buf_t b = make_file(40, 1, 24);
    BFB_CHECK(bfb_restart_check_bytes(b.d, 200, "r", NULL, msg, sizeof msg) == BFB_RESTART_TRUNCATED);
    BFB_CHECK(strstr(msg, "header") != NULL);
    BFB_CHECK(bfb_restart_check_bytes(b.d, 0, "r", NULL, msg, sizeof msg) == BFB_RESTART_TRUNCATED);
    BFB_CHECK(strstr(msg, "empty") != NULL);
    /* a text file is not a restart */
    const char *text = "# LIGGGHTS input script\nread_restart restart.settled\n";
    BFB_CHECK(bfb_restart_check_bytes((const unsigned char *)text, strlen(text), "r", NULL, msg,
                                      sizeof msg) == BFB_RESTART_NOT_RESTART);
    /* a damaged header value (a negative rank count) */
    unsigned char *bad = malloc(b.n);
    memcpy(bad, b.d, b.n);
    size_t at = 0;
    for (size_t k = 0; k + 8 <= b.n; ++k) {
        int f, v;
        memcpy(&f, bad + k, 4);
        memcpy(&v, bad + k + 4, 4);
        if (f == 7 && v == 1) { at = k + 4; break; }
    }
    int minus = -3;
    memcpy(bad + at, &minus, 4);
    BFB_CHECK(at > 0 && bfb_restart_check_bytes(bad, b.n, "r", NULL, msg, sizeof msg) == BFB_RESTART_CORRUPT);
    free(bad);
    /* a missing file */
    BFB_CHECK(bfb_restart_check("/nonexistent/restart.x", NULL, msg, sizeof msg) == BFB_RESTART_UNREADABLE);
    BFB_CHECK(strstr(msg, "/nonexistent/restart.x") != NULL);
    free(b.d);
    return bfb_check_summary("liggghts_restart_file");
}
