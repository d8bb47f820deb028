/* OpenFOAM file-format reader: FoamFile header, ASCII and binary lists,
 * gzip-compressed files, uniform and nonuniform fields (foamio.c: streams, tokens,
 * header; foamlist.c: lists, faces, fields and their range check).
 *
 * Everything works on a whole file held in memory, with explicit bounds checks,
 * so that a corrupt or truncated file gives an error naming the file, the line
 * (ASCII) or byte offset (binary) and what was expected, and never a crash.
 */
#ifndef BFB_FOAMIO_H
#define BFB_FOAMIO_H

#include <stddef.h>
#include <stdint.h>

#define FOAM_ERRLEN 768

/* The physical range of a field's values, checked as they are parsed (so that an error
 * names the file, line and byte offset like a parse error, and the cell). A value just
 * outside a closed end, by at most clip_tol, is round-off: it is set to that end and
 * counted. */
typedef struct {
    const char *what;      /* the quantity in messages, e.g. "gas fraction (-field)" */
    const char *unit;      /* "" or e.g. "K" */
    double lo, hi;
    int lo_open, hi_open;  /* the end itself is excluded */
    double clip_tol;       /* >= 0; clipping applies to closed ends only */
    long n_clipped;        /* out: values clipped onto an end */
    double worst_clip;     /* out: the largest distance clipped */
} foam_range;

/* "[lo, hi]", "(lo, hi]", ... */
void foam_range_text(const foam_range *rg, char *buf, size_t len);

typedef struct {
    char path[512];        /* name used in error messages */
    unsigned char *buf;    /* whole file, NUL-terminated (len excludes the NUL) */
    size_t len, pos;
    int line;              /* 1-based line of pos */
    int binary;            /* FoamFile format binary */
    int label_bytes;       /* from arch "label=32/64", default 4 */
    int scalar_bytes;      /* from arch "scalar=32/64", default 8 */
    char cls[64];          /* FoamFile class */
    char object[128];      /* FoamFile object */
    char note[256];        /* FoamFile note (polyMesh sizes) */
    char err[FOAM_ERRLEN];
    foam_range *range;     /* NULL, or the range every scalar of a list/field is checked against */
} foam_stream;

enum { FT_EOF = 0, FT_PUNCT, FT_WORD, FT_NUMBER, FT_STRING };

typedef struct {
    int type;
    char punct;            /* for FT_PUNCT: one of ( ) { } [ ] ; , */
    char text[256];        /* word / number / string text */
    double num;            /* FT_NUMBER value */
    int is_int;            /* FT_NUMBER written as an integer */
    long long ival;
    size_t offset;         /* byte offset of the token start */
    int line;
} foam_token;

/* Open path or, if absent, path.gz; gzip is detected by content (zlib's gzread
 * reads plain files transparently). Returns 0, or -1 with err set. */
int foam_open(foam_stream *s, const char *path);
/* In-memory stream (tests and fuzzing). The data are copied. */
int foam_open_mem(foam_stream *s, const char *name, const void *data, size_t len);
void foam_close(foam_stream *s);

/* Does path or path.gz exist? */
int foam_file_exists(const char *path);

int foam_next(foam_stream *s, foam_token *t);
int foam_peek(foam_stream *s, foam_token *t);
/* Set err as "path:line L (byte B): expected X, found Y" and return -1. */
int foam_fail(foam_stream *s, const foam_token *t, const char *expected);
int foam_failf(foam_stream *s, const char *fmt, ...);

/* Parse the FoamFile { ... } header. If want_class is not NULL, the class must
 * be one of the '|'-separated names. */
int foam_read_header(foam_stream *s, const char *want_class);

/* Lists. The stream is positioned at the list (size, '(' or 'N{').
 * expected < 0: any size. Allocated arrays are returned through *out. */
int foam_read_scalar_list(foam_stream *s, long expected, double **out, long *n);
int foam_read_vector_list(foam_stream *s, long expected, double **out, long *n); /* 3n doubles */
int foam_read_label_list(foam_stream *s, long expected, int32_t **out, long *n);
/* faceList (ASCII) or faceCompactList (ASCII/binary): CSR offsets (n+1) and points. */
int foam_read_faces(foam_stream *s, int32_t **offsets, int32_t **pts, long *nfaces);

/* Skip one dictionary entry value up to and including ';' or a { } block,
 * handling binary List<T> blocks. */
int foam_skip_value(foam_stream *s);
/* Expect a punctuation character. */
int foam_expect(foam_stream *s, char p);
/* After the data: only comments/whitespace (and an optional trailing
 * separator comment) may follow. */
int foam_expect_eof(foam_stream *s);

/* Read a volScalarField/volVectorField internalField. ncomp 1 or 3; n = expected
 * number of cells. Returns values (n*ncomp) in *out. */
int foam_read_field(const char *path, int ncomp, long n, double **out, char *err, size_t errlen);
/* The same with every value checked against range (NULL: none), its clip counters reset. */
int foam_read_field_checked(const char *path, int ncomp, long n, foam_range *range, double **out, char *err,
                            size_t errlen);
int foam_read_field_stream(foam_stream *s, int ncomp, long n, double **out);

#endif
