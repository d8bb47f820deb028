/* Unit tests of bfbLsdContacts: the contact law against the damped linear oscillator and
 * the Coulomb limit, and the neighbour-list loop against the single-contact law. */
#include "bfbLsdContacts.h"
#include "bfbCheck.h"
#include "bfbLsd.h"

#include <stdlib.h>
#include <string.h>

static const double RADIUS = 0.0625e-3, DENSITY = 1680.0, KN = 1000.0, MU = 0.3;

static double sphere_mass(void) { return 4.0 / 3.0 * M_PI * RADIUS * RADIUS * RADIUS * DENSITY; }

/* eta giving restitution e: physics/bfbLsd.h, the one definition (tested on its own) */
static double damping(double k, double m_eff, double e)
{
    double eta = 0.0;
    bfb_lsd_damping(k, m_eff, e, &eta);
    return eta;
}

typedef struct {
    double x[3 * 2], v[3 * 2], omega[3 * 2], f[3 * 2], torque[3 * 2], radius[2];
    int type[2];
    int ilist[1], numneigh[1], neighbor[1], touch[1];
    int *firstneigh[2], *first_touch[2];
    double history[3], *first_history[2];
    double kn[4], kt[4], eta_n[4], eta_t[4], mu[4];
    bfb_lsd_contact_table table;
    bfb_lsd_atoms atoms;
    bfb_lsd_neighbors list;
} two_bodies;

static void two_bodies_init(two_bodies *s, double e, int nlocal)
{
    memset(s, 0, sizeof *s);
    const double m_eff = sphere_mass() / 2.0;
    for (int p = 0; p < 4; ++p) {
        s->kn[p] = KN;
        s->kt[p] = 2.0 / 7.0 * KN;
        s->eta_n[p] = damping(KN, m_eff, e);
        s->eta_t[p] = damping(2.0 / 7.0 * KN, m_eff, e);
        s->mu[p] = MU;
    }
    s->radius[0] = s->radius[1] = RADIUS;
    s->type[0] = s->type[1] = 1;
    s->ilist[0] = 0;
    s->numneigh[0] = 1;
    s->neighbor[0] = 1;
    s->firstneigh[0] = s->neighbor;
    s->first_touch[0] = s->touch;
    s->first_history[0] = s->history;
    s->table = (bfb_lsd_contact_table){2, s->kn, s->kt, s->eta_n, s->eta_t, s->mu, 1, 0, NULL};
    s->atoms = (bfb_lsd_atoms){s->x, s->v, s->omega, s->radius, s->type, s->f, s->torque, nlocal, 0.0};
    s->list = (bfb_lsd_neighbors){1, s->ilist, s->numneigh, s->firstneigh, s->first_touch, s->first_history, 3};
}

static void forces(two_bodies *s, double dt)
{
    memset(s->f, 0, sizeof s->f);
    memset(s->torque, 0, sizeof s->torque);
    bfb_lsd_contacts_compute(&s->table, &s->atoms, &s->list, dt, 1, NULL, 0);
}

/* Head-on collision by velocity Verlet: restitution and contact duration. */
static double test_head_on(double e, int uniform)
{
    two_bodies s;
    two_bodies_init(&s, e, 2);
    s.atoms.uniform_radius = uniform ? RADIUS : 0.0;
    const double m = sphere_mass(), m_eff = m / 2.0, eta = s.eta_n[3];
    const double t_col = bfb_lsd_collision_time(KN, m_eff, eta);
    const double dt = t_col / 200.0, v0 = 0.1;
    s.x[0] = -RADIUS - 0.5 * v0 * dt; /* contact begins half a step in */
    s.x[3] = RADIUS + 0.5 * v0 * dt;
    s.v[0] = v0 / 2.0;
    s.v[3] = -v0 / 2.0;
    forces(&s, dt);
    double t = 0.0, t_in = -1.0, t_out = -1.0;
    for (int step = 0; step < 1000 && t_out < 0.0; ++step) {
        for (int a = 0; a < 2; ++a)
            for (int d = 0; d < 3; ++d) {
                s.v[3 * a + d] += 0.5 * dt * s.f[3 * a + d] / m;
                s.x[3 * a + d] += dt * s.v[3 * a + d];
            }
        forces(&s, dt);
        for (int a = 0; a < 2; ++a)
            for (int d = 0; d < 3; ++d) s.v[3 * a + d] += 0.5 * dt * s.f[3 * a + d] / m;
        t += dt;
        if (s.touch[0] && t_in < 0.0) t_in = t;
        if (!s.touch[0] && t_in >= 0.0) t_out = t;
    }
    const double e_measured = -(s.v[0] - s.v[3]) / v0;
    BFB_CHECK_CLOSE(e_measured, e, 5e-3); /* O(dt) sampling of the contact's start and end */
    BFB_CHECK(fabs((t_out - t_in) - t_col) <= 1.5 * dt);
    BFB_CHECK(s.history[0] == 0.0 && s.history[1] == 0.0 && s.history[2] == 0.0); /* cleared on parting */
    /* momentum: equal and opposite forces at every step */
    BFB_CHECK(fabs(s.v[0] + s.v[3]) <= 1e-15 * v0);
    return e_measured;
}

/* A pressed pair sheared fast slides: |F_t| = mu |F_n|, spring held at the limit;
 * sheared slowly it sticks: F_t = -k_t xi - eta_t v_t. */
static void test_coulomb(void)
{
    two_bodies s;
    two_bodies_init(&s, 0.9, 2);
    const double overlap = 1e-7, dt = 1e-7;
    s.x[0] = 0.0;
    s.x[3] = 2.0 * RADIUS - overlap; /* j above i along x: n = -x */
    s.v[1] = 5.0;                     /* i slides along y: k_t v dt > mu F_n */
    forces(&s, dt);
    const double Fn = KN * (2.0 * RADIUS - s.x[3]); /* the overlap as stored; no normal velocity */
    const double Ft = hypot(s.f[1], s.f[2]);
    BFB_CHECK_CLOSE(-s.f[0], Fn, 1e-14);
    BFB_CHECK_CLOSE(Ft, MU * Fn, 1e-14);
    BFB_CHECK(s.f[1] < 0.0); /* friction opposes the sliding */
    BFB_CHECK_CLOSE(fabs(s.history[1]) * s.kt[3], MU * Fn, 1e-14);
    BFB_CHECK(s.f[0] == -s.f[3] && s.f[1] == -s.f[4] && s.f[2] == -s.f[5]);
    /* torque: lever arm R - overlap/2 times n x F_t, the same sense on both */
    const double arm = RADIUS - 0.5 * overlap;
    BFB_CHECK_CLOSE(s.torque[2], -arm * (-1.0) * s.f[1], 1e-14);
    BFB_CHECK_CLOSE(s.torque[5], s.torque[2], 1e-14);

    two_bodies_init(&s, 0.9, 2);
    s.x[3] = 2.0 * RADIUS - overlap;
    s.v[1] = 1e-6; /* k_t v dt << mu F_n: sticks */
    forces(&s, dt);
    BFB_CHECK_CLOSE(s.history[1], 1e-6 * dt, 1e-14);
    BFB_CHECK_CLOSE(s.f[1], -s.kt[3] * 1e-6 * dt - s.eta_t[3] * 1e-6, 1e-14);
}

/* The history stays in the tangent plane as the normal turns. */
static void test_history_tangent(void)
{
    two_bodies s;
    two_bodies_init(&s, 0.9, 2);
    s.x[3] = 2.0 * RADIUS - 1e-7;
    s.v[1] = 1e-3;
    forces(&s, 1e-7);
    s.x[4] = 1e-6; /* rotate the pair a little */
    s.v[2] = 1e-3;
    forces(&s, 1e-7);
    const double r = sqrt(s.x[3] * s.x[3] + s.x[4] * s.x[4]);
    const double along = (s.history[0] * -s.x[3] + s.history[1] * -s.x[4]) / r;
    BFB_CHECK(fabs(along) <= 1e-14 * hypot(s.history[1], s.history[2]));
}

/* A pair that stops touching: its spring is cleared at once, or kept (with its touch
 * flag, as LIGGGHTS's hooke/stiffness keeps both until it re-neighbours) on request. */
static void test_history_reset(void)
{
    for (int keep = 0; keep <= 1; ++keep) {
        two_bodies s;
        two_bodies_init(&s, 0.9, 2);
        s.table.keep_history_until_reneighbour = keep;
        s.x[3] = 2.0 * RADIUS - 1e-7;
        s.v[1] = 1e-3;
        forces(&s, 1e-7);
        const double spring = s.history[1];
        BFB_CHECK(spring != 0.0 && s.touch[0] == 1);
        s.x[3] = 2.0 * RADIUS + 1e-7; /* apart */
        forces(&s, 1e-7);
        BFB_CHECK(s.f[0] == 0.0 && s.f[1] == 0.0);
        BFB_CHECK(keep ? (s.history[1] == spring && s.touch[0] == 1) : (s.history[1] == 0.0 && s.touch[0] == 0));
    }
}

/* A wall type's parameters (fix wall/gran's pairs, which the list never holds) do not stop
 * the table of one particle type from being read once: the same forces to the last bit. */
static void test_wall_types_ignored(void)
{
    two_bodies a, b;
    for (int k = 0; k < 2; ++k) {
        two_bodies *s = k ? &b : &a;
        two_bodies_init(s, 0.9, 2);
        s->x[3] = 2.0 * RADIUS - 1e-7;
        s->v[1] = 2.0;
        s->omega[2] = 100.0;
    }
    double kn[9], kt[9], en[9], et[9], mu[9];
    for (int t = 0; t < 9; ++t) { /* type 2 (a wall) meets type 1 with other numbers */
        kn[t] = a.kn[3] * (t == 4 ? 1.0 : 1.5);
        kt[t] = a.kt[3] * (t == 4 ? 1.0 : 0.5);
        en[t] = a.eta_n[3] * (t == 4 ? 1.0 : 2.0);
        et[t] = a.eta_t[3] * (t == 4 ? 1.0 : 3.0);
        mu[t] = t == 4 ? MU : 0.9;
    }
    const unsigned char wall[3] = {0, 0, 1};
    b.table = (bfb_lsd_contact_table){3, kn, kt, en, et, mu, 1, 0, wall};
    forces(&a, 1e-7);
    forces(&b, 1e-7);
    for (int d = 0; d < 6; ++d) BFB_CHECK(a.f[d] == b.f[d] && a.torque[d] == b.torque[d]);
    BFB_CHECK(a.f[1] != 0.0);
}

/* A ghost neighbour: i gets the force, the ghost's arrays are left alone. */
static void test_ghost(void)
{
    two_bodies s;
    two_bodies_init(&s, 0.9, 1);
    s.x[3] = 2.0 * RADIUS - 1e-7;
    forces(&s, 1e-7);
    BFB_CHECK(s.f[0] < 0.0);
    BFB_CHECK(s.f[3] == 0.0 && s.f[4] == 0.0 && s.f[5] == 0.0);
}

/* Coincident centres and a zero-length step: finite, no force direction. */
static void test_degenerate(void)
{
    two_bodies s;
    two_bodies_init(&s, 0.9, 2);
    s.v[0] = 1.0;
    forces(&s, 0.0);
    for (int k = 0; k < 6; ++k) BFB_CHECK(isfinite(s.f[k]) && isfinite(s.torque[k]));
    BFB_CHECK(s.touch[0] == 1);
}

static double uniform(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* The list loop on a random dense cluster (one atom with 600 neighbours: more than one
 * chunk) gives exactly the single-contact law summed in list order, and the records. */
static void test_list_against_single(int simd)
{
    enum { N = 601, TYPES1 = 3 };
    unsigned seed = 7;
    double *x = calloc(3 * N, sizeof *x), *v = calloc(3 * N, sizeof *v), *w = calloc(3 * N, sizeof *w);
    double *f = calloc(3 * N, sizeof *f), *tq = calloc(3 * N, sizeof *tq), *r = calloc(N, sizeof *r);
    double *hist = calloc(3 * N, sizeof *hist), *hist0 = calloc(3 * N, sizeof *hist0);
    int *type = calloc(N, sizeof *type), *nb = calloc(N, sizeof *nb), *touch = calloc(N, sizeof *touch);
    for (int a = 0; a < N; ++a) {
        r[a] = RADIUS * (0.8 + 0.4 * uniform(&seed));
        type[a] = 1 + (a % 2);
        for (int d = 0; d < 3; ++d) {
            x[3 * a + d] = (a == 0 ? 0.0 : 6.0 * RADIUS * (uniform(&seed) - 0.5));
            v[3 * a + d] = uniform(&seed) - 0.5;
            w[3 * a + d] = 1e3 * (uniform(&seed) - 0.5);
        }
    }
    for (int k = 0; k < N - 1; ++k) {
        nb[k] = k + 1;
        for (int d = 0; d < 3; ++d) hist[3 * k + d] = hist0[3 * k + d] = 1e-7 * (uniform(&seed) - 0.5);
        touch[k] = 1; /* all were touching: a history is kept only while touching */
    }
    double kn[TYPES1 * TYPES1], kt[TYPES1 * TYPES1], en[TYPES1 * TYPES1], et[TYPES1 * TYPES1],
        mu[TYPES1 * TYPES1];
    for (int p = 0; p < TYPES1 * TYPES1; ++p) {
        kn[p] = 100.0 + p;
        kt[p] = 30.0 + p;
        en[p] = 1e-4 * (1 + p);
        et[p] = 2e-5 * (1 + p);
        mu[p] = 0.1 * (1 + p % 3);
    }
    int ilist[1] = {0}, numneigh[N] = {N - 1};
    int *firstneigh[N] = {nb}, *firsttouch[N] = {touch};
    double *firsthist[N] = {hist};
    bfb_lsd_contact_table table = {TYPES1, kn, kt, en, et, mu, simd, 0, NULL};
    bfb_lsd_atoms atoms = {x, v, w, r, type, f, tq, N, 0.0};
    bfb_lsd_neighbors list = {1, ilist, numneigh, firstneigh, firsttouch, firsthist, 3};
    bfb_lsd_contact_force *rec = calloc(N, sizeof *rec);
    const long touching = bfb_lsd_contacts_compute(&table, &atoms, &list, 1e-7, 1, rec, N);
    BFB_CHECK(touching > 50 && touching < N - 1);

    double fi[3] = {0, 0, 0}, ti[3] = {0, 0, 0};
    long counted = 0, mismatches = 0;
    for (int k = 0; k < N - 1; ++k) {
        const int j = nb[k];
        double delta[3], s[3], F[3], Ti[3], Tj[3];
        for (int d = 0; d < 3; ++d) {
            delta[d] = x[d] - x[3 * j + d];
            s[d] = hist0[3 * k + d];
        }
        const double rsq = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
        const int touches = rsq < (r[0] + r[j]) * (r[0] + r[j]);
        mismatches += touch[k] != touches;
        if (!touches) {
            mismatches += hist[3 * k] != 0.0 || hist[3 * k + 1] != 0.0 || hist[3 * k + 2] != 0.0;
            continue;
        }
        const int p = type[0] * TYPES1 + type[j];
        bfb_lsd_contact_force_one(delta, r[0], r[j], v, v + 3 * j, w, w + 3 * j, kn[p], kt[p], en[p], et[p],
                                  mu[p], 1e-7, 1, s, F, Ti, Tj);
        for (int d = 0; d < 3; ++d) {
            fi[d] += F[d];
            ti[d] += Ti[d];
            mismatches += f[3 * j + d] != -F[d] || tq[3 * j + d] != Tj[d] || hist[3 * k + d] != s[d];
            mismatches += rec[counted].f[d] != F[d];
        }
        mismatches += rec[counted].i != 0 || rec[counted].j != j;
        ++counted;
    }
    BFB_CHECK(mismatches == 0);
    BFB_CHECK(counted == touching);
    for (int d = 0; d < 3; ++d) {
        BFB_CHECK(f[d] == fi[d]);
        BFB_CHECK(tq[d] == ti[d]);
    }
    free(x), free(v), free(w), free(f), free(tq), free(r), free(hist), free(hist0), free(type), free(nb),
        free(touch), free(rec);
}

int main(void)
{
    for (int k = 0; k < 3; ++k) {
        const double e = (double[]){0.5, 0.9, 0.99}[k];
        /* one radius for all (no radius read): the same collision to the last bit */
        BFB_CHECK(test_head_on(e, 0) == test_head_on(e, 1));
    }
    test_coulomb();
    test_history_tangent();
    test_history_reset();
    test_wall_types_ignored();
    test_ghost();
    test_degenerate();
    test_list_against_single(0);
    test_list_against_single(1); /* four at a time where the CPU can: bit-identical */
    printf("four-contact path %s on this CPU\n", bfb_lsd_contacts_simd_available() ? "tested" : "not available");
    return bfb_check_summary("liggghts_lsd_contacts");
}
