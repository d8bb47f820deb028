/* bfbBubbles: messages, checked allocation, text buffers and atomic file writes shared
 * by the options, analysis and output parts. */
#ifndef BFB_UTIL_H
#define BFB_UTIL_H

#include <stddef.h>

/* "bfbBubbles: error: ..." on stderr; returns -1. */
int bfb_bubbles_fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* "bfbBubbles: ..." on stderr (notes are printed even with -quiet). */
void bfb_bubbles_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* calloc/realloc that exit(2) with a message when out of memory */
void *bfb_xcalloc(size_t n, size_t size);
void *bfb_xrealloc(void *p, size_t size);

/* Growing text buffer */
typedef struct { char *s; size_t n, cap; } bfb_sbuf;
void bfb_sb_printf(bfb_sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Write text to path through a temporary file and a rename. 0 or -1 (message printed). */
int bfb_write_atomic_text(const char *path, const char *text, size_t len);
/* mkdir -p */
int bfb_mkdirs(const char *dir);
/* Strict number: the whole string, finite. 0 or -1. */
int bfb_parse_double(const char *s, double *v);

#endif
