/* bfbLsdContacts: the forces and torques of the paper's linear spring-dashpot contact
 * (Eqs. (10)-(15)) over a LIGGGHTS granular neighbour list, for 'pair_style gran/lsd'.
 *
 * For a pair i, j of spheres with centres x, radii R, overlap delta_n = R_i + R_j - r,
 * normal n = (x_i - x_j)/r and relative velocity v_ij at the contact point:
 *   F_n = k_n delta_n - eta_n v_n                                    Eqs. (10), (12)
 *   xi_t += v_t dt, then xi_t -= (xi_t . n) n   (the history stays in the tangent plane)
 *   F_t = -k_t xi_t - eta_t v_t                                     Eqs. (11), (12)
 *   |k_t xi_t| > mu |F_n|:  F_t = -mu |F_n| xi_t/|xi_t|, xi_t = -F_t/k_t (Coulomb, sliding)
 *   T_i = -(R_i - delta_n/2) n x F_t, T_j = -(R_j - delta_n/2) n x F_t
 * with k_n, k_t, eta_n, eta_t (absolute, kg/s) and mu per pair of atom types, as fix
 * contact/lsd computes them from e (bfbLsd.h).  These are the operations of LIGGGHTS 3.8's
 * 'model hooke/stiffness tangential history absolute_damping on' in the same order, so
 * that binary collisions agree with it to round-off.  One difference, on purpose: a pair
 * that stops touching loses its tangential history at once (LIGGGHTS keeps it until the
 * next re-neighbouring, so that a pair touching again within that interval would start
 * with a stale spring; a new contact has no tangential displacement);
 * keep_history_until_reneighbour restores LIGGGHTS's rule, for comparisons.
 *
 * The history (3 doubles per neighbour, LIGGGHTS's contact-history pages) and the touch
 * flags are what fix contact/history carries across re-neighbouring, MPI migration and
 * restarts.  All SI: m, m/s, rad/s, N, N m, s. */
#ifndef BFB_LSD_CONTACTS_H
#define BFB_LSD_CONTACTS_H

#ifdef __cplusplus
extern "C" {
#endif

/* Per pair of atom types a, b (1..ntypes): index a * ntypes1 + b. */
typedef struct {
    int ntypes1;         /* ntypes + 1 */
    const double *kn;    /* N/m */
    const double *kt;    /* N/m */
    const double *eta_n; /* kg/s */
    const double *eta_t; /* kg/s */
    const double *mu;    /* - */
    int simd;            /* 1: four contacts at a time where the CPU has AVX2 (bit-identical) */
    /* 0: a pair that stops touching loses its history (the physics); 1: it keeps it until
     * LIGGGHTS re-neighbours, as hooke/stiffness does (for comparisons with it) */
    int keep_history_until_reneighbour;
    /* per atom type (0..ntypes), 1: a wall type (fix wall/gran's), which no listed atom
     * has; NULL: none.  A table whose particle types all share one set of parameters is
     * read once per call. */
    const unsigned char *wall_type;
} bfb_lsd_contact_table;

/* LIGGGHTS's per-atom arrays (x[i][k] is x[3 i + k]: memory->create's 2-D arrays are one
 * block), local atoms then ghosts. */
typedef struct {
    const double *x;     /* m */
    const double *v;     /* m/s */
    const double *omega; /* rad/s */
    const double *radius; /* m */
    const int *type;
    double *f;           /* N, added to */
    double *torque;      /* N m, added to */
    int nlocal;          /* j >= nlocal: a ghost; its force is left to its owner */
    double uniform_radius; /* > 0: every atom given (local and ghost) has this radius, m,
                            * and 'radius' is not read; 0: they differ */
} bfb_lsd_atoms;

/* A granular neighbour list with history: each pair once (LIGGGHTS's gran list). */
typedef struct {
    int inum;
    const int *ilist;
    const int *numneigh;
    int *const *firstneigh;    /* neighbours of i, LIGGGHTS's NEIGHMASK bits masked off here */
    int *const *first_touch;   /* per neighbour: 1 while touching (fix contact/history keeps those) */
    double *const *first_history; /* per neighbour: history_stride doubles, the shear first */
    int history_stride;        /* doubles per neighbour (3, or more if fixes add history) */
} bfb_lsd_neighbors;

/* One touching pair's force on i (for the virial), when asked for. */
typedef struct {
    int i, j;
    double f[3];     /* N, on i; -f on j */
    double delta[3]; /* x_i - x_j, m */
} bfb_lsd_contact_force;

/* Adds the contact forces and torques of every touching pair to atoms->f, ->torque (of j
 * only if j < nlocal), updates the tangential histories by dt (s) if update_history
 * (0 in LIGGGHTS's setup pass), sets the touch flags and clears the history of pairs not
 * touching.  If records is not NULL, writes each touching pair's force there (capacity
 * max_records; the pairs beyond it are counted, not written).  Returns the number of
 * touching pairs. */
long bfb_lsd_contacts_compute(const bfb_lsd_contact_table *table, const bfb_lsd_atoms *atoms,
                              const bfb_lsd_neighbors *neighbors, double dt, int update_history,
                              bfb_lsd_contact_force *records, long max_records);

/* 1 if this CPU runs the four-contact path. */
int bfb_lsd_contacts_simd_available(void);

/* The single-contact law for tests and for wall contacts: the force F (on i, N), the
 * torques (N m) and the updated shear history xi (m) of one touching pair, given
 * delta = x_i - x_j (m), the radii, the velocities and the pair's parameters.  The
 * operations of bfb_lsd_contacts_compute, one pair at a time. */
void bfb_lsd_contact_force_one(const double delta[3], double radius_i, double radius_j,
                               const double v_i[3], const double v_j[3], const double omega_i[3],
                               const double omega_j[3], double kn, double kt, double eta_n,
                               double eta_t, double mu, double dt, int update_history,
                               double shear[3], double force_i[3], double torque_i[3],
                               double torque_j[3]);

#ifdef __cplusplus
}
#endif
#endif
