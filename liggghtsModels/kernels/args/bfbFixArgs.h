/* The argument parsers of BFBcoupling's LIGGGHTS fixes: the words after 'fix ID group
 * <style>' into a plain struct, with no LIGGGHTS dependency (the styles only call them and
 * report the message; unit tests and a libFuzzer target exercise them alone).
 *
 * Each parser returns BFB_ARGS_OK, or another status and a message into message[size]
 * (always terminated, cut to size) that starts with "fix <style>: " and names the keyword
 * and the values it allows.  The syntax of each fix is in its style's header
 * (styles/fix_*.h) and in liggghtsModels/README.md.  Numbers are C's strtod over the whole
 * word; NaN and infinities are refused everywhere.  A keyword given twice takes its last
 * value, as LIGGGHTS's own fixes do. */
#ifndef BFB_FIX_ARGS_H
#define BFB_FIX_ARGS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    BFB_ARGS_OK = 0,
    BFB_ARGS_UNKNOWN_KEYWORD, /* a word that is no keyword of the fix */
    BFB_ARGS_MISSING_VALUE,   /* the words end before the keyword's values */
    BFB_ARGS_BAD_VALUE,       /* not a number, out of range, not one of the allowed words */
    BFB_ARGS_CONFLICT,        /* keywords that exclude each other */
    BFB_ARGS_MISSING_KEYWORD, /* a required keyword, or one another keyword needs */
    BFB_ARGS_NO_MEMORY
} bfb_args_status;

/* Long enough for any property/atom name a script uses; longer names are refused. */
#define BFB_ARGS_NAME_SIZE 256
/* Room for every message of the parsers. */
#define BFB_ARGS_MESSAGE_SIZE 512

/* ---- the seed of LIGGGHTS's Park-Miller generator (RanPark) ---------------------------
 * RanPark(lmp, seed, proc_shift = true), as fix bfb/exchange creates it, reads the seed
 * with atoi and gives rank r the seed + r.  Without -seedtolerant on LIGGGHTS's command
 * line it stops (error->one: MPI_Abort from rank 0, whose buffered output is lost) unless
 * the seed is a prime >= 10000 (the smallest is 10007).  A seed + r above INT_MAX stops
 * the ranks concerned alone in error->all, whose barrier the others never reach: a hang.
 * And a seed + r equal to 2^31 - 1 = INT_MAX (itself a prime) is the generator's modulus:
 * its sequence is 0 from the first draw on and gaussian() never returns.  With
 * -seedtolerant a seed that is not such a prime is only warned about.  So the rule, for a
 * decimal whole number (digits only):
 *   strict:   a prime >= 10007 with seed + (ranks - 1) <= 2147483646
 *   tolerant: 1 <= seed with seed + (ranks - 1) <= 2147483646.
 * Returns 1 and *seed if text follows it, else 0 (ranks < 1 counts as 1). */
int bfb_park_seed_valid(const char *text, int ranks, int tolerant, int *seed);
/* The rule in words for messages, e.g. "a prime number in 10007..2147483646". */
void bfb_park_seed_rule(int ranks, int tolerant, char *text, size_t size);
/* n is prime (trial division; n up to 2^31 - 1 takes at most 15447 divisions). */
int bfb_is_prime(long n);

/* ---- fix bfb/exchange ------------------------------------------------------------------ */
typedef struct {
    int momentum, heat;               /* yes|no; defaults yes, no */
    int explicit_integrator;          /* 'integrator explicit' (default exact) */
    int fixed_particles;              /* 'particles fixed' (default moving) */
    double drag_coefficient;          /* K, kg/s, default 0 */
    double gas_velocity[3];           /* m/s, default 0 */
    double pressure_force[3];         /* N, default 0 */
    double gas_temperature;           /* K, default 0 */
    double heat_transfer_coefficient; /* hA, W/K, default 0 */
    double noise_variance;            /* m2/s2 per component; 0: no noise */
    int seed;                         /* the noise's seed (valid), 0 if 'noise' is not given */
    int gravity;                      /* 'gravity <g> vector <x> <y> <z>' given */
    double acceleration[3];           /* m/s2, as fix gravity computes it (3-D) */
} bfb_exchange_args;

/* ranks: MPI ranks of the run; seed_tolerant: LIGGGHTS runs with -seedtolerant. */
bfb_args_status bfb_exchange_args_parse(int narg, const char *const *arg, int ranks, int seed_tolerant,
                                        bfb_exchange_args *out, char *message, size_t size);

/* ---- fix contact/lsd ------------------------------------------------------------------- */
typedef struct {
    int ntypes;
    double kn, kt, en, et, mu; /* N/m, N/m, -, -, -; kt and et resolved from their defaults */
    double dt_fraction;        /* the step must not exceed t_col/dt_fraction; default 50 */
    /* per atom type, index 1..ntypes (0 unused) */
    double *radius, *density;  /* m, kg/m3, where size_given */
    unsigned char *size_given; /* 'type <t> radius <m> density <kg/m3>' */
    unsigned char *is_wall;    /* 'wall_type <t>' */
} bfb_contact_lsd_args;

/* ntypes: the atom types of the box (>= 1: the fix comes after create_box).  On return
 * (any status) the struct owns its arrays: free them with bfb_contact_lsd_args_free. */
bfb_args_status bfb_contact_lsd_args_parse(int narg, const char *const *arg, int ntypes,
                                           bfb_contact_lsd_args *out, char *message, size_t size);
void bfb_contact_lsd_args_free(bfb_contact_lsd_args *args);

/* ---- fix heat/gran/bfb ----------------------------------------------------------------- */
typedef enum { BFB_ARGS_CONTACT_RADIUS_PAPER = 0, BFB_ARGS_CONTACT_RADIUS_LIGGGHTS = 1 } bfb_args_contact_radius;
typedef enum { BFB_ARGS_TENV_CONSTANT = 0, BFB_ARGS_TENV_ATOM, BFB_ARGS_TENV_MEAN } bfb_args_tenv;

typedef struct {
    double initial_temperature;       /* K, required, > 0 */
    int conduction, pgp, radiation;   /* the modes, default off */
    int contact_radius;               /* bfb_args_contact_radius, default paper */
    double gas_conductivity;          /* W/(m K), if gas_conductivity_atom is "" */
    char gas_conductivity_atom[BFB_ARGS_NAME_SIZE]; /* 'gas_conductivity atom NAME' */
    double lens, min_gap;             /* / d_p, defaults 0.2 and 1e-4 */
    double emissivity;                /* default 0.7 */
    int tenv_mode;                    /* bfb_args_tenv */
    double tenv;                      /* K, for BFB_ARGS_TENV_CONSTANT */
    char tenv_atom[BFB_ARGS_NAME_SIZE];
    int every;                        /* >= 1, default 1 */
    int exact_pair;                   /* 'integration exact' (default) or euler (0) */
    int record_gas_flux;              /* 'q_gp yes' */
    int pgp_table, simd;              /* default yes */
    double stiffness_reference;       /* N/m: q_pp with the contact radius of this k_n; 0: off */
} bfb_heat_gran_args;

bfb_args_status bfb_heat_gran_args_parse(int narg, const char *const *arg, bfb_heat_gran_args *out,
                                         char *message, size_t size);

/* ---- fix nve/sphere/bfb ---------------------------------------------------------------- */
typedef struct {
    int gravity;            /* 'gravity <g> vector <x> <y> <z>' given */
    double acceleration[3]; /* m/s2: g times the unit vector, as fix gravity computes it */
} bfb_nve_sphere_args;

/* dimension: the run's (2 or 3); in 2-D the vector's z is ignored, as fix gravity does. */
bfb_args_status bfb_nve_sphere_args_parse(int narg, const char *const *arg, int dimension, bfb_nve_sphere_args *out,
                                          char *message, size_t size);

#ifdef __cplusplus
}
#endif
#endif
