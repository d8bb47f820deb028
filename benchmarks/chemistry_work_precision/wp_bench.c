/* Work-precision benchmark of the libbfbchem cell integrators (issue 6).
 *
 * For four cell states representative of the bed (inlet, mid-bed, near equilibrium,
 * argon-filled) at 673 K, 1 atm and the bed's catalyst loading, one CFD step (1e-5 s) and
 * one long step (1e-2 s) are integrated with each backend (RODAS3 Rosenbrock, CVODE BDF)
 * at rtol = 1e-3 ... 1e-10 (atol = 1e-4 rtol, mole-fraction units). The error is the
 * relative error of the step's composition change,
 *     err = max_k |dY_k - dY_k,ref| / max_k |dY_k,ref|,
 * against a reference from CVODE at rtol 1e-13 (checked against Rosenbrock at rtol 1e-12).
 * The cost is the CPU time per cell-step (CLOCK_PROCESS_CPUTIME_ID), the median of
 * repeated timings of batches of calls, the two backends measured alternately in one run.
 * Output: CSV on stdout (or -o FILE) and a summary with the cost ratio CVODE/Rosenbrock
 * at equal error 1e-6, by log-log interpolation of each backend's work-precision curve.
 *
 * usage: bfbChemWorkPrecision [-o results.csv] [--repeats N] [--quick]
 */
#include "bfbchem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NTOL 8
#define NCASE 4
#define NDT 2

static double cpu_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

typedef struct {
  const char *name;
  double Y0[BFBCHEM_NSP];
} cell_t;

static double T0 = 673.0, P0 = 101325.0;
/* Catalyst per unit gas volume: particles of 1680 kg/m3 (paper, Table 2) at a bed voidage
 * of 0.4: 1680 * 0.6 / 0.4 = 2520 kg_cat per m3 of gas. */
static double CAT = 2520.0;

static int advance(bfbchem_t *c, const double Y0[6], double dt, double Y[6], bfbchem_stats_t *st) {
  double T = T0;
  memcpy(Y, Y0, sizeof(double) * 6);
  return bfbchem_cell_advance(c, &T, P0, Y, CAT, dt, 0, st);
}

static double step_error(const double Y0[6], const double Y[6], const double Yr[6]) {
  double e = 0.0, ch = 0.0;
  for (int k = 0; k < 6; ++k) {
    e = fmax(e, fabs((Y[k] - Y0[k]) - (Yr[k] - Y0[k])));
    ch = fmax(ch, fabs(Yr[k] - Y0[k]));
  }
  return e / ch;
}

/* median CPU seconds per call */
static double time_calls(bfbchem_t *c, const double Y0[6], double dt, int repeats) {
  double Y[6];
  bfbchem_stats_t st;
  /* batch size: enough calls for ~2 ms per timing */
  int n = 1;
  for (;;) {
    double t0 = cpu_now();
    for (int i = 0; i < n; ++i) advance(c, Y0, dt, Y, &st);
    double t = cpu_now() - t0;
    if (t > 2e-3 || n > (1 << 22)) break;
    n *= 2;
  }
  double *ts = malloc(sizeof(double) * (size_t)repeats);
  for (int r = 0; r < repeats; ++r) {
    double t0 = cpu_now();
    for (int i = 0; i < n; ++i) advance(c, Y0, dt, Y, &st);
    ts[r] = (cpu_now() - t0) / n;
  }
  qsort(ts, (size_t)repeats, sizeof(double), cmp_double);
  double med = ts[repeats / 2];
  free(ts);
  return med;
}

/* cost at error e_target by log-log interpolation along the curve ordered by tolerance;
 * NAN when the target is not bracketed. */
static double cost_at(const double *err, const double *cost, int n, double e_target) {
  double le = log(e_target);
  double best = NAN;
  for (int i = 0; i + 1 < n; ++i) {
    double a = log(err[i]), b = log(err[i + 1]);
    if ((a - le) * (b - le) <= 0.0 && a != b) {
      double w = (le - a) / (b - a);
      double cst = exp((1 - w) * log(cost[i]) + w * log(cost[i + 1]));
      if (isnan(best) || cst < best) best = cst;
    }
  }
  /* already below the target at the loosest tolerance: the cheapest run qualifies */
  if (isnan(best)) {
    for (int i = 0; i < n; ++i)
      if (err[i] <= e_target && (isnan(best) || cost[i] < best)) best = cost[i];
  }
  return best;
}

int main(int argc, char **argv) {
  const char *out = NULL;
  int repeats = 9, quick = 0, rodas3 = 0;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) out = argv[++i];
    else if (strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) repeats = atoi(argv[++i]);
    else if (strcmp(argv[i], "--quick") == 0) quick = 1;
    else if (strcmp(argv[i], "--rodas3") == 0) rodas3 = 1;
    else {
      fprintf(stderr, "usage: %s [-o results.csv] [--repeats N] [--quick]\n", argv[0]);
      return 2;
    }
  }
  if (repeats < 1) repeats = 1;
  if (quick) repeats = 3;
  bfbchem_t *c = NULL;
  if (bfbchem_create(&c, NULL, NULL, NULL)) {
    fprintf(stderr, "%s\n", bfbchem_last_error(NULL));
    return 3;
  }
  if (rodas3) bfbchem_set_rosenbrock(c, BFBCHEM_RODAS3);
  if (!bfbchem_cvode_available()) {
    fprintf(stderr, "libbfbchem built without CVODE\n");
    return 3;
  }
  /* the four cell states */
  const double feedX[6] = {0.2, 0.6, 0, 0, 0, 0.2};
  double X[6], Xeq[6];
  cell_t cells[NCASE];
  cells[0].name = "inlet";
  bfbchem_X_to_Y(c, feedX, cells[0].Y0);
  memcpy(X, feedX, sizeof X);
  bfbchem_set_tolerances(c, 1e-12, 1e-16);
  bfbchem_pfr(c, T0, P0, X, 0.1, NULL); /* ~40% CO conversion */
  cells[1].name = "mid-bed";
  bfbchem_X_to_Y(c, X, cells[1].Y0);
  bfbchem_equilibrate_TP(c, T0, P0, feedX, Xeq);
  for (int k = 0; k < 6; ++k) X[k] = 0.999 * Xeq[k] + 0.001 * feedX[k];
  cells[2].name = "near-equilibrium";
  bfbchem_X_to_Y(c, X, cells[2].Y0);
  for (int k = 0; k < 6; ++k) X[k] = 0.02 * feedX[k] + (k == BFBCHEM_AR ? 0.98 : 0.0);
  cells[3].name = "argon-filled";
  bfbchem_X_to_Y(c, X, cells[3].Y0);
  const double dts[NDT] = {1e-5, 1e-2};
  const double tols[NTOL] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
  const char *bname[2] = {"rosenbrock", "cvode"};

  FILE *csv = out ? fopen(out, "w") : stdout;
  if (!csv) {
    perror(out);
    return 2;
  }
  fprintf(csv, "case,dt_s,backend,rtol,atol,rel_error,cpu_s_per_cell_step,steps,rhs_evals\n");
  double ratio_log_sum = 0.0;
  int ratio_n = 0;
  char summary[NCASE * NDT][200];
  int ns = 0;
  fprintf(stderr, "%-17s %-7s %-10s %-7s %-10s %-12s %-6s\n", "case", "dt[s]", "backend", "rtol", "rel.error", "CPU[us]/cell", "steps");
  for (int ic = 0; ic < NCASE; ++ic)
    for (int id = 0; id < NDT; ++id) {
      const double dt = dts[id];
      double Yref[6], Yr2[6];
      bfbchem_set_backend(c, BFBCHEM_CVODE);
      bfbchem_set_tolerances(c, 1e-13, 1e-18);
      bfbchem_set_max_steps(c, 10000000);
      if (advance(c, cells[ic].Y0, dt, Yref, NULL)) {
        fprintf(stderr, "reference failed: %s\n", bfbchem_last_error(c));
        return 4;
      }
      bfbchem_set_backend(c, BFBCHEM_ROSENBROCK);
      bfbchem_set_tolerances(c, 1e-12, 1e-17);
      advance(c, cells[ic].Y0, dt, Yr2, NULL);
      double refcheck = step_error(cells[ic].Y0, Yr2, Yref);
      bfbchem_set_max_steps(c, 100000);
      double err[2][NTOL], cost[2][NTOL];
      for (int it = 0; it < NTOL; ++it)
        for (int b = 0; b < 2; ++b) { /* alternate backends: side by side in one run */
          bfbchem_set_backend(c, b ? BFBCHEM_CVODE : BFBCHEM_ROSENBROCK);
          bfbchem_set_tolerances(c, tols[it], 1e-4 * tols[it]);
          double Y[6];
          bfbchem_stats_t st;
          int rc = advance(c, cells[ic].Y0, dt, Y, &st);
          if (rc) {
            fprintf(stderr, "%s failed: %s\n", bname[b], bfbchem_last_error(c));
            return 4;
          }
          err[b][it] = fmax(step_error(cells[ic].Y0, Y, Yref), 1e-16);
          cost[b][it] = time_calls(c, cells[ic].Y0, dt, repeats);
          fprintf(csv, "%s,%g,%s,%g,%g,%.4e,%.4e,%ld,%ld\n", cells[ic].name, dt, bname[b], tols[it], 1e-4 * tols[it],
                  err[b][it], cost[b][it], st.steps, st.rhs_evals);
          fprintf(stderr, "%-17s %-7g %-10s %-7g %-10.2e %-12.3f %-6ld\n", cells[ic].name, dt, bname[b], tols[it],
                  err[b][it], cost[b][it] * 1e6, st.steps);
        }
      double cr = cost_at(err[0], cost[0], NTOL, 1e-6), cc = cost_at(err[1], cost[1], NTOL, 1e-6);
      double ratio = cc / cr;
      if (isfinite(ratio)) {
        ratio_log_sum += log(ratio);
        ++ratio_n;
      }
      snprintf(summary[ns++], sizeof summary[0], "%-17s dt=%-6g  at 1e-6: Rosenbrock %8.3f us, CVODE %8.3f us, ratio %6.2f  (reference check %.1e)",
               cells[ic].name, dt, cr * 1e6, cc * 1e6, ratio, refcheck);
    }
  if (out) fclose(csv);
  printf("\nWork-precision summary (CPU time per cell-step at relative error 1e-6, medians of %d repeats):\n", repeats);
  for (int i = 0; i < ns; ++i) printf("  %s\n", summary[i]);
  double gm = ratio_n ? exp(ratio_log_sum / ratio_n) : NAN;
  printf("  geometric-mean ratio CVODE/Rosenbrock over %d case-steps: %.2f (target >= 5)\n", ratio_n, gm);
  bfbchem_free(c);
  return 0;
}
