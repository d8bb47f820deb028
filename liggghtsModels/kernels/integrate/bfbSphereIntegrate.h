/* Velocity Verlet of finite-size spheres: the half kicks and the drift of LIGGGHTS's fix
 * nve/sphere, over LIGGGHTS's per-atom arrays as flat storage (x, v, f, omega, torque:
 * n x 3, row i the atom of local index i), with an optional uniform acceleration (gravity)
 * added in the kicks instead of as a force.
 *
 *   initial: v += kick_i (f + m g);  x += dt v;  omega += spin_i torque
 *   final:   v += kick_i (f + m g);              omega += spin_i torque
 *   kick_i = (dt/2) / m_i (s/kg),  spin_i = ((dt/2) / c) / (r_i r_i m_i) (s/(kg m2)),
 *   c = 0.4 (sphere, I = 0.4 m r^2) or 0.5 (discs of a 2-D run).
 *
 * The operations and their order are nve/sphere's, so that a run is bit-identical to
 * nve/sphere followed by fix gravity as the last force (f + m g rounded once, then scaled;
 * no fused multiply-add).  What is saved: nve/sphere divides twice per atom in each half
 * step; here kick_i and spin_i come from a per-atom cache that is checked against the
 * atom's mass and radius (a sorted or migrated atom of another size finds another value
 * there and recomputes its own), and fix gravity's separate pass over the atoms (with its
 * energy sum) is left out.  SI units (LIGGGHTS's units si: force->ftm2v = 1). */
#ifndef BFB_SPHERE_INTEGRATE_H
#define BFB_SPHERE_INTEGRATE_H

#ifdef __cplusplus
extern "C" {
#endif

/* One atom's cached kick and spin factors, valid for the mass and radius stored with them. */
typedef struct {
    double mass;   /* kg; a negative value: not filled */
    double radius; /* m */
    double kick;   /* (dt/2)/m, s/kg */
    double spin;   /* ((dt/2)/c)/(r r m), s/(kg m2) */
} bfb_sphere_scale;

typedef struct {
    double dt;              /* the step, s (the drift) */
    double half_dt;         /* dt/2, s (the kicks) */
    double inertia_factor;  /* c in I = c m r^2: 0.4 for spheres, 0.5 for discs */
    double acceleration[3]; /* m/s2, added as m a to f in the kicks */
    int accelerate;         /* 0: no acceleration (acceleration[] ignored) */
} bfb_sphere_step;

/* Marks n cache rows as unfilled (a new step size makes every row stale). */
void bfb_sphere_scales_clear(bfb_sphere_scale *cache, int n);

/* The first half step (kick, drift, spin) of the n atoms whose mask has a bit of groupbit. */
void bfb_sphere_initial(const bfb_sphere_step *step, int n, const int *mask, int groupbit, const double *rmass,
                        const double *radius, const double *f, const double *torque, bfb_sphere_scale *cache,
                        double *x, double *v, double *omega);

/* The second half step (kick, spin). */
void bfb_sphere_final(const bfb_sphere_step *step, int n, const int *mask, int groupbit, const double *rmass,
                      const double *radius, const double *f, const double *torque, bfb_sphere_scale *cache, double *v,
                      double *omega);

#ifdef __cplusplus
}
#endif

#endif
