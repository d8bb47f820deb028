/* Unit tests of the sphere integrator (bfbSphereIntegrate.h): bit-identical to fix
 * nve/sphere with fix gravity added to the force, through a cache that must follow sorted
 * atoms, changed masses and a new step size. */
#include "bfbCheck.h"
#include "bfbSphereIntegrate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { N = 37 };

typedef struct {
    double x[3 * N], v[3 * N], f[3 * N], omega[3 * N], torque[3 * N], rmass[N], radius[N];
    int mask[N];
} atoms;

static double uniform(unsigned *state)
{
    *state = *state * 1664525u + 1013904223u;
    return (double)(*state >> 8) / 16777216.0;
}

static void fill(atoms *a, unsigned seed)
{
    for (int i = 0; i < N; ++i) {
        for (int k = 0; k < 3; ++k) {
            a->x[3 * i + k] = 1e-3 * uniform(&seed);
            a->v[3 * i + k] = uniform(&seed) - 0.5;
            a->f[3 * i + k] = 1e-6 * (uniform(&seed) - 0.5);
            a->omega[3 * i + k] = 100.0 * (uniform(&seed) - 0.5);
            a->torque[3 * i + k] = 1e-10 * (uniform(&seed) - 0.5);
        }
        a->radius[i] = i % 3 == 0 ? 5e-5 : 6.25e-5; /* two sizes */
        a->rmass[i] = 1680.0 * 4.0 / 3.0 * M_PI * pow(a->radius[i], 3);
        a->mask[i] = i % 5 == 4 ? 2 : 1 | 2; /* every fifth atom outside group bit 1 */
    }
}

/* fix gravity (f += m g, as LIGGGHTS's post_force) then fix nve/sphere's half step. */
static void reference(const bfb_sphere_step *s, atoms *a, int drift)
{
    for (int i = 0; i < N; ++i) {
        if (!(a->mask[i] & 1)) continue;
        double f[3];
        for (int k = 0; k < 3; ++k) f[k] = a->f[3 * i + k] + (s->accelerate ? a->rmass[i] * s->acceleration[k] : 0.0);
        const double dtfm = s->half_dt / a->rmass[i];
        for (int k = 0; k < 3; ++k) a->v[3 * i + k] += dtfm * f[k];
        if (drift)
            for (int k = 0; k < 3; ++k) a->x[3 * i + k] += s->dt * a->v[3 * i + k];
        const double dtfrotate = s->half_dt / s->inertia_factor;
        const double dtirotate = dtfrotate / (a->radius[i] * a->radius[i] * a->rmass[i]);
        for (int k = 0; k < 3; ++k) a->omega[3 * i + k] += dtirotate * a->torque[3 * i + k];
    }
}

static int same(const atoms *a, const atoms *b) { return memcmp(a, b, sizeof *a) == 0; }

static void steps(const bfb_sphere_step *s, atoms *a, atoms *b, bfb_sphere_scale *cache, int count)
{
    for (int n = 0; n < count; ++n) {
        reference(s, a, 1);
        bfb_sphere_initial(s, N, b->mask, 1, b->rmass, b->radius, b->f, b->torque, cache, b->x, b->v, b->omega);
        reference(s, a, 0);
        bfb_sphere_final(s, N, b->mask, 1, b->rmass, b->radius, b->f, b->torque, cache, b->v, b->omega);
    }
}

/* Atoms reordered (as LIGGGHTS's sort and migration do): the cache rows stay put. */
static void reverse(atoms *a)
{
    atoms c = *a;
    for (int i = 0; i < N; ++i) {
        const int j = N - 1 - i;
        memcpy(a->x + 3 * i, c.x + 3 * j, sizeof(double[3]));
        memcpy(a->v + 3 * i, c.v + 3 * j, sizeof(double[3]));
        memcpy(a->f + 3 * i, c.f + 3 * j, sizeof(double[3]));
        memcpy(a->omega + 3 * i, c.omega + 3 * j, sizeof(double[3]));
        memcpy(a->torque + 3 * i, c.torque + 3 * j, sizeof(double[3]));
        a->rmass[i] = c.rmass[j];
        a->radius[i] = c.radius[j];
        a->mask[i] = c.mask[j];
    }
}

int main(void)
{
    static atoms a, b;
    bfb_sphere_scale cache[N];
    fill(&a, 7u);
    b = a;
    bfb_sphere_scales_clear(cache, N);
    bfb_sphere_step s = {5.714285714e-7, 0.5 * 5.714285714e-7, 0.4, {0.0, -9.81, 0.0}, 1};
    steps(&s, &a, &b, cache, 3);
    BFB_CHECK(same(&a, &b));
    BFB_CHECK(b.v[1] != 0.0 && a.x[0] != 0.0);
    /* atoms outside the group are left alone */
    atoms c;
    fill(&c, 7u);
    BFB_CHECK(!memcmp(b.v + 3 * 4, c.v + 3 * 4, sizeof(double[3])) && !memcmp(b.x + 3 * 4, c.x + 3 * 4, sizeof(double[3])));

    /* sorted atoms of two sizes: each finds its own factors */
    reverse(&a);
    reverse(&b);
    steps(&s, &a, &b, cache, 2);
    BFB_CHECK(same(&a, &b));

    /* a mass that changes (a growing particle) is seen at once */
    a.rmass[3] *= 1.5;
    b.rmass[3] *= 1.5;
    steps(&s, &a, &b, cache, 1);
    BFB_CHECK(same(&a, &b));
    BFB_CHECK(cache[3].mass == b.rmass[3]);

    /* a new step size: the caller clears the rows */
    s.dt = 2e-7;
    s.half_dt = 1e-7;
    bfb_sphere_scales_clear(cache, N);
    steps(&s, &a, &b, cache, 2);
    BFB_CHECK(same(&a, &b));

    /* no acceleration, and discs (2-D: I = 0.5 m r^2) */
    s.accelerate = 0;
    s.inertia_factor = 0.5;
    bfb_sphere_scales_clear(cache, N);
    steps(&s, &a, &b, cache, 2);
    BFB_CHECK(same(&a, &b));

    /* free fall from rest over many steps: v = g t, y = g t^2 / 2 to rounding */
    atoms fall;
    memset(&fall, 0, sizeof fall);
    for (int i = 0; i < N; ++i) fall.rmass[i] = 1e-9, fall.radius[i] = 6.25e-5, fall.mask[i] = 1;
    bfb_sphere_step g = {1e-5, 0.5e-5, 0.4, {0.0, -9.81, 0.0}, 1};
    bfb_sphere_scales_clear(cache, N);
    for (int n = 0; n < 1000; ++n) {
        bfb_sphere_initial(&g, N, fall.mask, 1, fall.rmass, fall.radius, fall.f, fall.torque, cache, fall.x, fall.v,
                           fall.omega);
        bfb_sphere_final(&g, N, fall.mask, 1, fall.rmass, fall.radius, fall.f, fall.torque, cache, fall.v, fall.omega);
    }
    const double t = 1000 * 1e-5;
    BFB_CHECK(fabs(fall.v[1] / (-9.81 * t) - 1.0) < 1e-12);
    BFB_CHECK(fabs(fall.x[1] / (-0.5 * 9.81 * t * t) - 1.0) < 1e-10);
    BFB_CHECK(fall.v[0] == 0.0 && fall.omega[2] == 0.0);
    return bfb_check_summary("testSphereIntegrate");
}
