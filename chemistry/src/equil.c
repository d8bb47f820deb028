/* Chemical equilibrium by Gibbs-energy minimisation in reaction-extent space.
 *
 * With the six species and four elements there are exactly two independent reactions,
 * R1 and R2, so every element-conserving composition is n = n0 + nu xi, xi in R^2. The
 * dimensionless Gibbs energy of the ideal mixture at (T, p),
 *     G/RT = sum_i n_i [ mu0_i/RT + ln(p/p0) + ln(n_i/N) ],
 * is strictly convex on the feasible polygon P = {xi : n(xi) >= 0}; its gradient is
 * ln Q_j - ln K_j, so the minimiser is where both reactions are at equilibrium.
 *
 * P can be degenerate (pure H2, pure CO, CO2 + H2O, ...): some species can then never be
 * formed. The vertices of P are enumerated (intersections of pairs of constraint lines);
 * species that vanish at every vertex are identically zero on P and drop out; Newton's
 * method then runs in the affine hull of P (dimension 0, 1 or 2), from the vertex
 * centroid, which lies in the relative interior, with a step that keeps all remaining
 * species positive and an Armijo back-tracking line search on G.
 */
#include "bfbchem_internal.h"

#include <math.h>
#include <string.h>

static double gibbs(const double n[BFBCHEM_NSP], const double g[BFBCHEM_NSP], const int act[BFBCHEM_NSP]) {
  double N = 0.0, G = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += n[i];
  for (int i = 0; i < BFBCHEM_NSP; ++i)
    if (act[i] && n[i] > 0.0) G += n[i] * (g[i] + log(n[i] / N));
  return G;
}

static void amounts(const double n0[BFBCHEM_NSP], const double xi[2], double n[BFBCHEM_NSP]) {
  for (int i = 0; i < BFBCHEM_NSP; ++i) n[i] = n0[i] + bfb_nu[i][0] * xi[0] + bfb_nu[i][1] * xi[1];
}

/* Directional derivative of G/RT along direction d (in xi space) at xi. */
static double dG_dir(const double n0[BFBCHEM_NSP], const double xi[2], const double g[BFBCHEM_NSP],
                     const int act[BFBCHEM_NSP], const double d[2]) {
  double n[BFBCHEM_NSP], N = 0.0, s = 0.0;
  amounts(n0, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += (n[i] > 0.0 ? n[i] : 0.0);
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    if (!act[i]) continue;
    double nd = bfb_nu[i][0] * d[0] + bfb_nu[i][1] * d[1];
    if (nd == 0.0) continue;
    if (!(n[i] > 0.0)) return nd > 0.0 ? -1e300 : 1e300; /* at the face: G decreases inward */
    s += nd * (g[i] + log(n[i] / N));
  }
  return s;
}

/* Interval [lo, hi] of t with n(x0 + t d) >= 0 for the active species. */
static void line_bounds(const double n0[BFBCHEM_NSP], const double x0[2], const double d[2],
                        const int act[BFBCHEM_NSP], double *lo, double *hi) {
  double n[BFBCHEM_NSP];
  amounts(n0, x0, n);
  *lo = -1e300;
  *hi = 1e300;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    if (!act[i]) continue;
    double nd = bfb_nu[i][0] * d[0] + bfb_nu[i][1] * d[1];
    if (nd > 0.0 && -n[i] / nd > *lo) *lo = -n[i] / nd;
    if (nd < 0.0 && -n[i] / nd < *hi) *hi = -n[i] / nd;
  }
}

/* Bisection for the zero of the increasing function t -> dG_dir(x0 + t d) on (lo, hi). */
static double bisect_line(const double n0[BFBCHEM_NSP], const double x0[2], const double d[2],
                          const double g[BFBCHEM_NSP], const int act[BFBCHEM_NSP], double lo, double hi) {
  for (int it = 0; it < 200; ++it) {
    double m = 0.5 * (lo + hi);
    if (!(m > lo && m < hi)) break;
    double x[2] = {x0[0] + m * d[0], x0[1] + m * d[1]};
    if (dG_dir(n0, x, g, act, d) > 0.0) hi = m; else lo = m;
  }
  return 0.5 * (lo + hi);
}

/* Minimiser of G on the inner line x0 + t d1 (1-D problem). */
static void inner_min(const double n0[BFBCHEM_NSP], const double x0[2], const double d1[2],
                      const double g[BFBCHEM_NSP], const int act[BFBCHEM_NSP], double out[2]) {
  double lo, hi;
  line_bounds(n0, x0, d1, act, &lo, &hi);
  double t = bisect_line(n0, x0, d1, g, act, lo, hi);
  out[0] = x0[0] + t * d1[0];
  out[1] = x0[1] + t * d1[1];
}

static void bisect_min(const double n0[BFBCHEM_NSP], const double g[BFBCHEM_NSP], const int act[BFBCHEM_NSP],
                       int dim, double B[2][2], const double cen[2], double V[][2], int nv, double xi[2]) {
  if (dim == 1) {
    inner_min(n0, cen, B[0], g, act, xi);
    return;
  }
  /* dim 2: outer bisection over xi_2 of phi'(xi_2) = dG/dxi_2 at the inner minimiser in xi_1
   * (envelope theorem; phi is convex, so phi' increases). */
  double lo = 1e300, hi = -1e300;
  for (int v = 0; v < nv; ++v) {
    if (V[v][1] < lo) lo = V[v][1];
    if (V[v][1] > hi) hi = V[v][1];
  }
  const double e1[2] = {1.0, 0.0}, e2[2] = {0.0, 1.0};
  double x[2] = {cen[0], cen[1]};
  for (int it = 0; it < 200; ++it) {
    double m = 0.5 * (lo + hi);
    if (!(m > lo && m < hi)) break;
    double x0[2] = {cen[0], m};
    /* a point with this xi_2 inside the polygon: start the inner line from the middle of
     * its feasible xi_1 interval */
    double a, b;
    line_bounds(n0, x0, e1, act, &a, &b);
    if (!(b > a)) { /* the horizontal line misses the polygon interior: shrink toward centroid */
      if (m > cen[1]) hi = m; else lo = m;
      continue;
    }
    x0[0] = cen[0] + 0.5 * (a + b);
    inner_min(n0, x0, e1, g, act, x);
    if (dG_dir(n0, x, g, act, e2) > 0.0) hi = m; else lo = m;
  }
  (void)B;
  xi[0] = x[0];
  xi[1] = x[1];
}

/* Converged when the reduced gradient is at its round-off floor: each chemical potential
 * ln(n_i/N) carries an error of ~4e-16 N0 / n_i because n_i = n0_i + nu xi. */
static int converged(const double n0[BFBCHEM_NSP], const double xi[2], const double g[BFBCHEM_NSP],
                     const int act[BFBCHEM_NSP], int dim, double B[2][2], double Ntot) {
  double n[BFBCHEM_NSP], N = 0.0;
  amounts(n0, xi, n);
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += (n[i] > 0.0 ? n[i] : 0.0);
  for (int a = 0; a < dim; ++a) {
    double gr = 0.0, noise = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      if (!act[i]) continue;
      double nd = bfb_nu[i][0] * B[a][0] + bfb_nu[i][1] * B[a][1];
      if (nd == 0.0) continue;
      if (!(n[i] > 0.0)) return 0;
      gr += nd * (g[i] + log(n[i] / N));
      noise += fabs(nd) * (4e-16 * Ntot / n[i] + 1e-15 * (fabs(g[i]) + 1.0));
    }
    if (!(fabs(gr) <= fmax(1e-10, 20.0 * noise))) return 0;
  }
  return 1;
}

/* Minimises G at fixed T and p; n0: initial amounts (any basis), xi: extents out. */
static int equil_extents(bfbchem_t *c, double T, double p_Pa, const double n0[BFBCHEM_NSP], double xi[2]) {
  double g[BFBCHEM_NSP];
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double hRT, sR;
    bfb_nasa(c, i, T, NULL, &hRT, &sR, NULL);
    g[i] = hRT - sR + log(p_Pa / BFB_PATM_PA);
  }
  double Ntot = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) Ntot += n0[i];
  const double tol = 1e-14 * Ntot;
  /* vertices of P */
  double V[16][2];
  int nv = 0;
  for (int a = 0; a < BFBCHEM_NSP - 1; ++a)
    for (int b = a + 1; b < BFBCHEM_NSP - 1; ++b) {
      double a11 = bfb_nu[a][0], a12 = bfb_nu[a][1], a21 = bfb_nu[b][0], a22 = bfb_nu[b][1];
      double det = a11 * a22 - a12 * a21;
      if (fabs(det) < 1e-12) continue;
      double x0 = (-n0[a] * a22 + n0[b] * a12) / det;
      double x1 = (-n0[b] * a11 + n0[a] * a21) / det;
      double v[2] = {x0, x1}, n[BFBCHEM_NSP];
      amounts(n0, v, n);
      int ok = 1;
      for (int i = 0; i < BFBCHEM_NSP; ++i)
        if (n[i] < -tol) ok = 0;
      if (ok && nv < 16) {
        V[nv][0] = x0;
        V[nv][1] = x1;
        ++nv;
      }
    }
  if (nv == 0) return bfb_fail(c, BFBCHEM_ECONV, "equilibrium: empty feasible set (internal error)");
  int act[BFBCHEM_NSP];
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double mx = 0.0, n[BFBCHEM_NSP];
    for (int v = 0; v < nv; ++v) {
      amounts(n0, V[v], n);
      if (n[i] > mx) mx = n[i];
    }
    act[i] = mx > 1e3 * tol;
  }
  double cen[2] = {0.0, 0.0};
  for (int v = 0; v < nv; ++v) {
    cen[0] += V[v][0] / nv;
    cen[1] += V[v][1] / nv;
  }
  /* basis of the affine hull */
  double B[2][2];
  int dim = 0;
  double best = 0.0, d1[2] = {0, 0};
  for (int v = 0; v < nv; ++v) {
    double dx = V[v][0] - cen[0], dy = V[v][1] - cen[1], l = hypot(dx, dy);
    if (l > best) {
      best = l;
      d1[0] = dx / l;
      d1[1] = dy / l;
    }
  }
  if (best > 1e3 * tol) {
    dim = 1;
    B[0][0] = d1[0];
    B[0][1] = d1[1];
    for (int v = 0; v < nv; ++v) {
      double dx = V[v][0] - cen[0], dy = V[v][1] - cen[1];
      if (fabs(dx * d1[1] - dy * d1[0]) > 1e3 * tol) dim = 2;
    }
    if (dim == 2) {
      B[0][0] = 1.0; B[0][1] = 0.0;
      B[1][0] = 0.0; B[1][1] = 1.0;
    }
  }
  xi[0] = cen[0];
  xi[1] = cen[1];
  if (dim == 0) return BFBCHEM_SUCCESS;
  double n[BFBCHEM_NSP];
  amounts(n0, xi, n);
  double G = gibbs(n, g, act);
  int polish = 0;
  for (int it = 0; it < 300; ++it) {
    double N = 0.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) N += n[i];
    /* gradient and Hessian in xi over the active species */
    double gx[2] = {0, 0}, H[2][2] = {{0, 0}, {0, 0}};
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      if (!act[i]) continue;
      double mu = g[i] + log(n[i] / N);
      for (int j = 0; j < 2; ++j) {
        gx[j] += bfb_nu[i][j] * mu;
        for (int k = 0; k < 2; ++k) H[j][k] += bfb_nu[i][j] * bfb_nu[i][k] / n[i];
      }
    }
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) H[j][k] -= bfb_dnu[j] * bfb_dnu[k] / N;
    /* project on the basis */
    double gt[2] = {0, 0}, Ht[2][2] = {{0, 0}, {0, 0}}, dt[2] = {0, 0};
    for (int a = 0; a < dim; ++a) {
      gt[a] = B[a][0] * gx[0] + B[a][1] * gx[1];
      for (int b = 0; b < dim; ++b)
        for (int j = 0; j < 2; ++j)
          for (int k = 0; k < 2; ++k) Ht[a][b] += B[a][j] * H[j][k] * B[b][k];
    }
    if (dim == 1) {
      dt[0] = -gt[0] / Ht[0][0];
    } else {
      double det = Ht[0][0] * Ht[1][1] - Ht[0][1] * Ht[1][0];
      dt[0] = -(Ht[1][1] * gt[0] - Ht[0][1] * gt[1]) / det;
      dt[1] = -(-Ht[1][0] * gt[0] + Ht[0][0] * gt[1]) / det;
    }
    double dxi[2] = {0, 0};
    for (int a = 0; a < dim; ++a) {
      dxi[0] += dt[a] * B[a][0];
      dxi[1] += dt[a] * B[a][1];
    }
    /* Newton decrement: converged when the quadratic model gain is at round-off */
    double dec = -(gt[0] * dt[0] + gt[1] * dt[1]);
    if (!isfinite(dec)) return bfb_fail(c, BFBCHEM_ECONV, "equilibrium: non-finite Newton step at T=%g K", T);
    if (dec < 1e-26 * (N > 0 ? N : 1.0)) break;
    /* Round-off floor: amounts carry an absolute error ~1e-16 N (n = n0 + nu xi), so for
     * trace species the decrement stalls above 1e-26 N; stop when a full Newton step no
     * longer moves the extents beyond that floor. */
    if (dec < 1e-12 * (N > 0 ? N : 1.0) && fabs(dxi[0]) + fabs(dxi[1]) < 1e-13 * Ntot) break;
    /* Past dec ~ 1e-16 N the chemical potentials agree to ~1e-8 and further iterations
     * only shuffle round-off: allow a few to polish, then stop. */
    if (dec < 1e-16 * (N > 0 ? N : 1.0) && ++polish > 8) break;
    /* largest step keeping every active species positive */
    double amax = 1.0;
    for (int i = 0; i < BFBCHEM_NSP; ++i) {
      if (!act[i]) continue;
      double dn = bfb_nu[i][0] * dxi[0] + bfb_nu[i][1] * dxi[1];
      if (dn < 0.0 && -0.99 * n[i] / dn < amax) amax = -0.99 * n[i] / dn;
    }
    double a = amax, nn[BFBCHEM_NSP], xn[2], Gn = G;
    int accepted = 0;
    for (int ls = 0; ls < 60; ++ls) {
      xn[0] = xi[0] + a * dxi[0];
      xn[1] = xi[1] + a * dxi[1];
      amounts(n0, xn, nn);
      int pos = 1;
      for (int i = 0; i < BFBCHEM_NSP; ++i)
        if (act[i] && !(nn[i] > 0.0)) pos = 0;
      if (pos) {
        Gn = gibbs(nn, g, act);
        if (Gn <= G - 1e-4 * a * dec || dec < 1e-18 * (N > 0 ? N : 1.0)) {
          accepted = 1;
          break;
        }
      }
      a *= 0.5;
    }
    if (!accepted) break; /* no descent possible any more: at the minimum to round-off */
    xi[0] = xn[0];
    xi[1] = xn[1];
    memcpy(n, nn, sizeof n);
    G = Gn;
  }
  if (converged(n0, xi, g, act, dim, B, Ntot)) return BFBCHEM_SUCCESS;
  /* Newton stalled (trace species at the round-off floor of n = n0 + nu xi, or a line
   * search boxed in at the boundary): nested bisection on the monotone directional
   * derivatives of the convex G -- slow (~1e4 evaluations) but cannot fail. */
  bisect_min(n0, g, act, dim, B, cen, V, nv, xi);
  if (converged(n0, xi, g, act, dim, B, Ntot)) return BFBCHEM_SUCCESS;
  return bfb_fail(c, BFBCHEM_ECONV, "equilibrium: no convergence at T=%g K, p=%g Pa", T, p_Pa);
}

static void to_fractions(const double n[BFBCHEM_NSP], double X[BFBCHEM_NSP]) {
  double N = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) N += (n[i] > 0.0 ? n[i] : 0.0);
  for (int i = 0; i < BFBCHEM_NSP; ++i) X[i] = (n[i] > 0.0 ? n[i] : 0.0) / N;
}

int bfbchem_equilibrate_TP(bfbchem_t *c, double T, double p_Pa, const double X0[BFBCHEM_NSP],
                           double Xeq[BFBCHEM_NSP]) {
  if (!c || !X0 || !Xeq) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(c, T, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(c, X0))) return rc;
  double xi[2], n[BFBCHEM_NSP];
  if ((rc = equil_extents(c, T, p_Pa, X0, xi))) return rc;
  amounts(X0, xi, n);
  to_fractions(n, Xeq);
  return BFBCHEM_SUCCESS;
}

/* Specific enthalpy [J/kg] of amounts n (mol per unit basis) at T, and its cp [J/(kg K)]. */
static double mix_h(const bfbchem_t *c, double T, const double n[BFBCHEM_NSP]) {
  double h = 0.0, m = 0.0;
  for (int i = 0; i < BFBCHEM_NSP; ++i) {
    double hRT;
    bfb_nasa(c, i, T, NULL, &hRT, NULL, NULL);
    h += n[i] * hRT * BFB_R_J_MOLK * T;
    m += n[i] * c->M[i];
  }
  return h / m;
}

int bfbchem_equilibrate_HP(bfbchem_t *c, double T0, double p_Pa, const double X0[BFBCHEM_NSP],
                           double *Teq, double Xeq[BFBCHEM_NSP]) {
  if (!c || !X0 || !Xeq || !Teq) return BFBCHEM_EARG;
  int rc = bfbchem_check_Tp(c, T0, p_Pa);
  if (rc) return rc;
  if ((rc = bfbchem_check_fractions(c, X0))) return rc;
  const double h0 = mix_h(c, T0, X0);
  /* F(T) = h(T, n_eq(T)) - h0 increases with T (the equilibrium cp is positive):
   * bracketed secant (Illinois variant of regula falsi) on [Tmin, Tmax]. */
  double xi[2], n[BFBCHEM_NSP];
  double a = c->Tmin, b = c->Tmax, fa, fb;
  if ((rc = equil_extents(c, a, p_Pa, X0, xi))) return rc;
  amounts(X0, xi, n);
  fa = mix_h(c, a, n) - h0;
  if ((rc = equil_extents(c, b, p_Pa, X0, xi))) return rc;
  amounts(X0, xi, n);
  fb = mix_h(c, b, n) - h0;
  if (fa > 0.0 || fb < 0.0)
    return bfb_fail(c, BFBCHEM_ERANGE, "adiabatic equilibrium temperature outside [%g, %g] K", c->Tmin, c->Tmax);
  int side = 0, conv = 0;
  double T = T0;
  for (int it = 0; it < 200; ++it) {
    T = (a * fb - b * fa) / (fb - fa);
    if (!(T > a && T < b)) T = 0.5 * (a + b);
    if ((rc = equil_extents(c, T, p_Pa, X0, xi))) return rc;
    amounts(X0, xi, n);
    double f = mix_h(c, T, n) - h0;
    if (fabs(f) < 1e-10 * (fabs(h0) + 1e3) || b - a < 1e-10 * T) {
      conv = 1;
      break;
    }
    if (f > 0.0) {
      b = T;
      fb = f;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = T;
      fa = f;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  if (!conv) /* review: 200 iterations without convergence used to return success */
    return bfb_fail(c, BFBCHEM_ECONV, "adiabatic equilibrium: no convergence in T (last %g K, bracket [%g, %g] K)", T, a, b);
  *Teq = T;
  to_fractions(n, Xeq);
  return BFBCHEM_SUCCESS;
}
