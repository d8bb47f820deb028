/* bfbBubbles: the time directories of a case and OpenFOAM's time selection
 * (-time LIST, -latestTime, -noZero). */
#ifndef BFB_TIMES_H
#define BFB_TIMES_H

typedef struct {
    const char *spec;               /* -time LIST, NULL: all */
    int latest, nozero;
} bfb_time_sel;

typedef struct { double t; char name[64]; } bfb_time_dir;

/* OpenFOAM's timeSelector matches values within a relative tolerance. */
int bfb_time_eq(double a, double b);

/* Is t selected by a -time LIST? *ok set; -1 on a malformed list (message printed). */
int bfb_time_in_spec(double t, const char *spec, int *ok);

/* The numeric subdirectories of case_dir selected by ts, sorted by value. *out is
 * allocated (free it). 0 or -1 (message printed). */
int bfb_list_times(const char *case_dir, const bfb_time_sel *ts, bfb_time_dir **out, int *nout);

#endif
