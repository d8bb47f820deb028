/* Velocity Verlet of spheres; see bfbSphereIntegrate.h. */
#include "bfbSphereIntegrate.h"

#define BFB_INLINE static inline __attribute__((always_inline))

void bfb_sphere_scales_clear(bfb_sphere_scale *cache, int n)
{
    for (int i = 0; i < n; ++i) cache[i].mass = -1.0;
}

/* The atom's factors, from the cache when its mass and radius are the ones stored.  The
 * expressions are nve/sphere's: dtf/m and (dtf/c)/(r r m). */
BFB_INLINE const bfb_sphere_scale *scale_of(const bfb_sphere_step *s, bfb_sphere_scale *c, double m, double r)
{
    if (c->mass != m || c->radius != r) {
        c->mass = m;
        c->radius = r;
        c->kick = s->half_dt / m;
        c->spin = (s->half_dt / s->inertia_factor) / (r * r * m);
    }
    return c;
}

/* v += kick (f + m a) and omega += spin torque, for one atom; with drift: x += dt v after
 * the kick.  accelerate and drift are constants at each call site: the branches on them
 * leave the loops. */
BFB_INLINE void half_step(const bfb_sphere_step *s, const bfb_sphere_scale *c, double m, const double *f,
                          const double *torque, double *x, double *v, double *omega, int accelerate, int drift)
{
    if (accelerate) {
        v[0] += c->kick * (f[0] + m * s->acceleration[0]);
        v[1] += c->kick * (f[1] + m * s->acceleration[1]);
        v[2] += c->kick * (f[2] + m * s->acceleration[2]);
    } else {
        v[0] += c->kick * f[0];
        v[1] += c->kick * f[1];
        v[2] += c->kick * f[2];
    }
    if (drift) {
        x[0] += s->dt * v[0];
        x[1] += s->dt * v[1];
        x[2] += s->dt * v[2];
    }
    omega[0] += c->spin * torque[0];
    omega[1] += c->spin * torque[1];
    omega[2] += c->spin * torque[2];
}

BFB_INLINE void sweep(const bfb_sphere_step *s, int n, const int *mask, int groupbit, const double *rmass,
                      const double *radius, const double *f, const double *torque, bfb_sphere_scale *cache,
                      double *x, double *v, double *omega, int accelerate, int drift)
{
    /* The previous atom's factors serve the next one of the same size: a bed of one size
     * divides once per step, and the per-atom cache is read only where the size changes. */
    bfb_sphere_scale last = {-1.0, -1.0, 0.0, 0.0};
    for (int i = 0; i < n; ++i) {
        if (!(mask[i] & groupbit)) continue;
        if (last.mass != rmass[i] || last.radius != radius[i]) last = *scale_of(s, cache + i, rmass[i], radius[i]);
        half_step(s, &last, rmass[i], f + 3 * i, torque + 3 * i, drift ? x + 3 * i : 0, v + 3 * i, omega + 3 * i,
                  accelerate, drift);
    }
}

void bfb_sphere_initial(const bfb_sphere_step *step, int n, const int *mask, int groupbit, const double *rmass,
                        const double *radius, const double *f, const double *torque, bfb_sphere_scale *cache,
                        double *x, double *v, double *omega)
{
    if (step->accelerate) sweep(step, n, mask, groupbit, rmass, radius, f, torque, cache, x, v, omega, 1, 1);
    else sweep(step, n, mask, groupbit, rmass, radius, f, torque, cache, x, v, omega, 0, 1);
}

void bfb_sphere_final(const bfb_sphere_step *step, int n, const int *mask, int groupbit, const double *rmass,
                      const double *radius, const double *f, const double *torque, bfb_sphere_scale *cache, double *v,
                      double *omega)
{
    if (step->accelerate) sweep(step, n, mask, groupbit, rmass, radius, f, torque, cache, 0, v, omega, 1, 0);
    else sweep(step, n, mask, groupbit, rmass, radius, f, torque, cache, 0, v, omega, 0, 0);
}
