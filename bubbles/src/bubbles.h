/* bfbBubbles: data model shared by the analysis, tracking and output parts. */
#ifndef BFB_BUBBLES_H
#define BFB_BUBBLES_H

#include <stdint.h>
#include "mesh.h"

#define BFB_MAX_SPECIES 16

enum { FB_OUTLET = 0, FB_HEIGHT = 1, FB_NONE = 2 };

typedef struct {
    /* input */
    char case_dir[1024];
    char field[128];
    int solid;                      /* field is a solid fraction: eps_g = 1 - value */
    char Tname[128];
    int nspecies;
    char species[BFB_MAX_SPECIES][32];          /* names as requested (output Y_<name>) */
    char species_field[BFB_MAX_SPECIES][32];    /* the case's field of each (setup) */
    int species_given;                          /* -species: an unknown name is an error */
    /* identification */
    double threshold;               /* eps_g > threshold: bubble gas (section 2.3) */
    int vertex;                     /* -vertexConnectivity */
    int freeboard;                  /* FB_* */
    int noutlets;
    char outlets[8][128];
    double bed_voidage;             /* section-mean voidage defining the bed surface */
    int nbins;                      /* height bins for Eq. (31); 0: automatic */
    int bed_from_top;               /* -bedSurface top: scan down from the top instead of up */
    double settled_time;            /* -settledTime: time of the settled bed (NaN: earliest) */
    double H0_given;                /* -H0: settled bed height (m), NaN: from the settled field */
    double es_bp, es_ep;            /* solid-holdup phase limits (0.2, 0.4) */
    /* vertical direction */
    int up_axis; double up_sign;    /* height = up_sign * x[up_axis] - h0 */
    int plane_axis[2];              /* x-y projection plane of Eq. (25) */
    double g;                       /* |g| */
    /* correlations */
    double U, Umf, dp, rho_p, rho_g, mu_g, area, A0;
    double T0, p_gas;               /* K, Pa: the feed gas of -T0/-feed (libbfbchem) */
    int p_given;
    int have_feed;
    double feed_X[6];               /* mole fractions, libbfbchem's species order */
    char rho_g_source[256], mu_g_source[256];
    int profile_bins;
    /* time averaging window */
    double avg_t0, avg_t1;
    int write_labels, plot, quiet;
    char out_dir[1024];
} bfb_options;

typedef struct {
    int time_index;
    int id;                         /* index within its time */
    int track;
    long ncells;
    double vcell;                   /* sum V */
    double vgas;                    /* sum V eps */
    double Ab, db, deq;             /* Eqs. (24)-(25); volume-equivalent diameter */
    double ctr[3];                  /* Eq. (26): mean of cell centres */
    double ctr_gas[3];              /* gas-volume weighted */
    double height;                  /* Eq. (26) centre, as height above the bottom */
    double bmin[3], bmax[3];
    double aspect;                  /* vertical extent / horizontal extent */
    double eps_mean, eps_min;
    double T;                       /* gas-volume weighted, NaN without T */
    double Y[BFB_MAX_SPECIES];
    int wall;
    int npred, nsucc;
    double u_rise;                  /* NaN unless a one-to-one match with the previous time */
} bfb_bubble;

typedef struct {
    double time;
    long nb;
    double vb_mean;                 /* Eq. (32) */
    double db_mean;
    double hbed;                    /* Eq. (31) by the -bedSurface rule */
    double hbed_first, hbed_top;    /* Eq. (31) by each rule */
    double dh;                      /* hbed - H_0: expansion over the settled bed */
    double v_bp, v_ip, v_ep, be_ratio, t_diff;
    double t_bp, t_ep;
    long n_excluded;                /* gas components excluded as freeboard */
    double v_freeboard;
    int coalescences, splits;
    /* particles.h5 phase analysis; np < 0: file absent */
    long np;                        /* particles in the mesh (analysed) */
    long np_outside;                /* particles with cell -1 (outside the mesh, skipped); -1: file absent */
    long np_phase[3];
    double elapsed;                 /* wall time of this time directory's analysis (s) */
    long n_clipped;                 /* fraction values within the tolerance outside [0, 1], clipped */
    double re_phase[3], nu_phase[3];
} bfb_time_stats;

typedef struct {
    int time_index;
    int type;                       /* 1 coalescence, 2 splitting */
    int bubble;                     /* the merged bubble (at this time) or the split parent (previous time) */
    int count;                      /* number of parents / children */
} bfb_event;

/* Dynamic arrays */
typedef struct { bfb_bubble *v; long n, cap; } bfb_bubble_vec;
typedef struct { bfb_event *v; long n, cap; } bfb_event_vec;

#endif
