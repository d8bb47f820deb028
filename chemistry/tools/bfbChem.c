/* bfbChem: command-line front end of libbfbchem.
 *
 *   bfbChem equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 [--adiabatic]
 *   bfbChem rates       -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2
 *   bfbChem pfr         -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 --W-over-F 50
 *   bfbChem sutherland  [--Tmin 300] [--Tmax 1000]
 *
 * "sutherland" prints, as an OpenFOAM dictionary for chemkinToFoam, Sutherland coefficients
 * mu = As sqrt(T) / (1 + Ts/T) fitted to libbfbchem's Chapman-Enskog viscosities, so that
 * the OpenFOAM side uses the same gas viscosity (see data/chem.inp).
 *
 * -Y gives mass fractions instead of -X mole fractions; --json prints the same pairs as one
 * JSON object; --data DIR, --therm/--tran/--mech FILE choose the data. Output: one
 * "name value" pair per line; mole fractions are named after the species, rates are
 * r_METH, r_WGS and the species sources omega_<species>, all in mol/(s kg_cat).
 * Errors go to stderr with a non-zero exit status (2: usage/input, 3: data, 4: numerics).
 */
#define _POSIX_C_SOURCE 200809L
#include "bfbchem.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXOUT 32

typedef struct {
  char name[32];
  double value;
} pair_t;

static pair_t out[MAXOUT];
static int nout = 0;

static void put(const char *name, double v) {
  if (nout < MAXOUT) {
    snprintf(out[nout].name, sizeof out[nout].name, "%s", name);
    out[nout++].value = v;
  }
}

static void usage(FILE *f) {
  fprintf(f,
          "usage: bfbChem equilibrium|rates|pfr -T <K> -p <Pa> (-X|-Y) SP=v,SP=v,...\n"
          "               [--W-over-F <kg_cat s/mol>] [--adiabatic] [--json]\n"
          "               [--data DIR] [--therm FILE] [--tran FILE] [--mech FILE]\n"
          "  equilibrium  Gibbs-energy minimum at T, p (at h, p with --adiabatic)\n"
          "  rates        R1/R2 rates and species sources, mol/(s kg_cat), Eqs. (16)-(23)\n"
          "  pfr          isothermal catalytic plug flow over W/F (pfr only, required)\n"
          "  sutherland   [--Tmin K] [--Tmax K]: OpenFOAM Sutherland transport dictionary\n"
          "species: CO H2 CH4 H2O CO2 Ar (case-insensitive); fractions must be >= 0 and sum to 1\n");
}

static int die(int code, const char *fmt, const char *a, const char *b) {
  fprintf(stderr, "bfbChem: error: ");
  fprintf(stderr, fmt, a, b);
  fprintf(stderr, "\n");
  return code;
}

static int parse_number(const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  return (end == s || *end != '\0' || errno != 0 || !isfinite(*v)) ? -1 : 0;
}

/* "CO=0.2,H2=0.6,Ar=0.2" -> f[6]; species not named are 0. */
static int parse_comp(const char *arg, double f[BFBCHEM_NSP]) {
  char buf[512];
  snprintf(buf, sizeof buf, "%s", arg);
  for (int k = 0; k < BFBCHEM_NSP; ++k) f[k] = 0.0;
  int seen[BFBCHEM_NSP] = {0};
  char *save = NULL;
  for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    char *eq = strchr(tok, '=');
    if (!eq) return die(2, "composition entry '%s' is not SPECIES=VALUE%s", tok, "");
    *eq = '\0';
    int k = bfbchem_species_index(tok);
    if (k < 0) return die(2, "unknown species '%s' (known: CO H2 CH4 H2O CO2 Ar)%s", tok, "");
    if (seen[k]) return die(2, "species '%s' given twice%s", tok, "");
    seen[k] = 1;
    double v;
    if (parse_number(eq + 1, &v) != 0) return die(2, "fraction of %s is not a number: '%s'", tok, eq + 1);
    if (v < 0.0) return die(2, "fraction of %s is negative: %s", tok, eq + 1);
    f[k] = v;
  }
  double s = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) s += f[k];
  if (fabs(s - 1.0) > 1e-6) {
    char sum[64];
    snprintf(sum, sizeof sum, "%.9g", s);
    return die(2, "fractions sum to %s, not 1 (tolerance 1e-6)%s", sum, "");
  }
  return 0;
}

/* Least-squares fit of sqrt(T)/mu = 1/As + (Ts/As)/T (linear in 1/T) over [Tmin, Tmax]. */
static int sutherland(int argc, char **argv) {
  double Tmin = 300.0, Tmax = 1000.0;
  const char *data = NULL;
  for (int i = 2; i < argc; ++i) {
    if (i + 1 >= argc) return die(2, "option %s needs a value%s", argv[i], "");
    if (strcmp(argv[i], "--Tmin") == 0) {
      if (parse_number(argv[++i], &Tmin)) return die(2, "--Tmin: not a number: '%s'%s", argv[i], "");
    } else if (strcmp(argv[i], "--Tmax") == 0) {
      if (parse_number(argv[++i], &Tmax)) return die(2, "--Tmax: not a number: '%s'%s", argv[i], "");
    } else if (strcmp(argv[i], "--data") == 0) {
      data = argv[++i];
    } else
      return die(2, "unknown option '%s'%s", argv[i], "");
  }
  char p1[1024], p2[1024], p3[1024];
  const char *t1 = NULL, *t2 = NULL, *t3 = NULL;
  if (data) {
    snprintf(p1, sizeof p1, "%s/therm.dat", data);
    snprintf(p2, sizeof p2, "%s/tran.dat", data);
    snprintf(p3, sizeof p3, "%s/methanation.mech", data);
    t1 = p1; t2 = p2; t3 = p3;
  }
  bfbchem_t *chem = NULL;
  if (bfbchem_create(&chem, t1, t2, t3)) return die(3, "%s%s", bfbchem_last_error(NULL), "");
  double lo, hi;
  bfbchem_T_range(chem, &lo, &hi);
  if (!(Tmin >= lo && Tmax <= hi && Tmin < Tmax)) {
    bfbchem_free(chem);
    return die(2, "need %s <= Tmin < Tmax <= %s (thermo data range)", "300", "3500");
  }
  printf("// Sutherland coefficients fitted by bfbChem to libbfbchem's Chapman-Enskog viscosities\n"
         "// (GRI-Mech 3.0 tran.dat) over %g-%g K; use with chemkinToFoam (data/chem.inp).\n", Tmin, Tmax);
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (double T = Tmin; T <= Tmax + 1e-9; T += (Tmax - Tmin) / 70.0, ++n) {
      double mu;
      bfbchem_species_transport(chem, k, T, &mu, NULL);
      double x = 1.0 / T, y = sqrt(T) / mu;
      sx += x; sy += y; sxx += x * x; sxy += x * y;
    }
    double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
    double As = 1.0 / a, Ts = b / a, dev = 0.0;
    for (double T = Tmin; T <= Tmax + 1e-9; T += (Tmax - Tmin) / 70.0) {
      double mu;
      bfbchem_species_transport(chem, k, T, &mu, NULL);
      dev = fmax(dev, fabs(As * sqrt(T) / (1.0 + Ts / T) / mu - 1.0));
    }
    const char *name = k == BFBCHEM_AR ? "AR" : bfbchem_species_name(k); /* CHEMKIN name */
    printf("\n%s\n{\n    transport\n    {\n        As  %.6e;\n        Ts  %.4f;\n    }\n}\n"
           "// %s: max deviation of the fit %.2f%%\n", name, As, Ts, name, 100.0 * dev);
  }
  bfbchem_free(chem);
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 2 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "sutherland") == 0) return sutherland(argc, argv);
  int mode = strcmp(cmd, "equilibrium") == 0 ? 1 : strcmp(cmd, "rates") == 0 ? 2 : strcmp(cmd, "pfr") == 0 ? 3 : 0;
  if (!mode) {
    usage(stderr);
    return die(2, "unknown command '%s'%s", cmd, "");
  }
  double T = NAN, p = NAN, WF = NAN;
  const char *comp = NULL, *therm = NULL, *tran = NULL, *mech = NULL, *data = NULL;
  int mass = 0, json = 0, adiabatic = 0;
  for (int i = 2; i < argc; ++i) {
    const char *a = argv[i];
    int needs = strcmp(a, "-T") == 0 || strcmp(a, "-p") == 0 || strcmp(a, "-X") == 0 || strcmp(a, "-Y") == 0 ||
                strcmp(a, "--W-over-F") == 0 || strcmp(a, "--data") == 0 || strcmp(a, "--therm") == 0 ||
                strcmp(a, "--tran") == 0 || strcmp(a, "--mech") == 0;
    if (needs && i + 1 >= argc) return die(2, "option %s needs a value%s", a, "");
    if (strcmp(a, "-T") == 0) {
      if (parse_number(argv[++i], &T)) return die(2, "-T: not a number: '%s'%s", argv[i], "");
    } else if (strcmp(a, "-p") == 0) {
      if (parse_number(argv[++i], &p)) return die(2, "-p: not a number: '%s'%s", argv[i], "");
    } else if (strcmp(a, "--W-over-F") == 0) {
      if (parse_number(argv[++i], &WF)) return die(2, "--W-over-F: not a number: '%s'%s", argv[i], "");
    } else if (strcmp(a, "-X") == 0 || strcmp(a, "-Y") == 0) {
      if (comp) return die(2, "give exactly one of -X and -Y%s%s", "", "");
      mass = a[1] == 'Y';
      comp = argv[++i];
    } else if (strcmp(a, "--json") == 0) {
      json = 1;
    } else if (strcmp(a, "--adiabatic") == 0) {
      adiabatic = 1;
    } else if (strcmp(a, "--data") == 0) {
      data = argv[++i];
    } else if (strcmp(a, "--therm") == 0) {
      therm = argv[++i];
    } else if (strcmp(a, "--tran") == 0) {
      tran = argv[++i];
    } else if (strcmp(a, "--mech") == 0) {
      mech = argv[++i];
    } else {
      return die(2, "unknown option '%s'%s", a, "");
    }
  }
  if (isnan(T)) return die(2, "missing -T <K>%s%s", "", "");
  if (isnan(p)) return die(2, "missing -p <Pa>%s%s", "", "");
  if (!comp) return die(2, "missing -X or -Y composition%s%s", "", "");
  if (mode == 3 && isnan(WF)) return die(2, "pfr needs --W-over-F <kg_cat s/mol>%s%s", "", "");
  if (mode != 3 && !isnan(WF)) return die(2, "--W-over-F is for pfr only%s%s", "", "");
  if (mode != 1 && adiabatic) return die(2, "--adiabatic is for equilibrium only%s%s", "", "");
  if (mode == 3 && WF < 0.0) return die(2, "--W-over-F must be >= 0%s%s", "", "");
  double f[BFBCHEM_NSP], X[BFBCHEM_NSP];
  int rc = parse_comp(comp, f);
  if (rc) return rc;
  char p1[1024], p2[1024], p3[1024];
  if (data) {
    if (!therm) { snprintf(p1, sizeof p1, "%s/therm.dat", data); therm = p1; }
    if (!tran) { snprintf(p2, sizeof p2, "%s/tran.dat", data); tran = p2; }
    if (!mech) { snprintf(p3, sizeof p3, "%s/methanation.mech", data); mech = p3; }
  }
  bfbchem_t *chem = NULL;
  rc = bfbchem_create(&chem, therm, tran, mech);
  if (rc) return die(3, "%s%s", bfbchem_last_error(NULL), "");
  if ((rc = bfbchem_check_Tp(chem, T, p))) {
    fprintf(stderr, "bfbChem: error: %s\n", bfbchem_last_error(chem));
    bfbchem_free(chem);
    return 2;
  }
  if (mass)
    bfbchem_Y_to_X(chem, f, X);
  else
    memcpy(X, f, sizeof X);
  char key[48];
  if (mode == 1) {
    double Xeq[BFBCHEM_NSP], Teq = T;
    rc = adiabatic ? bfbchem_equilibrate_HP(chem, T, p, X, &Teq, Xeq) : bfbchem_equilibrate_TP(chem, T, p, X, Xeq);
    if (!rc) {
      put("T_K", Teq);
      put("p_Pa", p);
      for (int k = 0; k < BFBCHEM_NSP; ++k) put(bfbchem_species_name(k), Xeq[k]);
    }
  } else if (mode == 2) {
    double w[BFBCHEM_NSP], r[BFBCHEM_NRX];
    rc = bfbchem_rates(chem, T, p, X, r, NULL);
    if (!rc) rc = bfbchem_source(chem, T, p, X, w, NULL, NULL);
    if (!rc) {
      put("T_K", T);
      put("p_Pa", p);
      put("r_METH", r[0]);
      put("r_WGS", r[1]);
      for (int k = 0; k < BFBCHEM_NSP; ++k) {
        snprintf(key, sizeof key, "omega_%s", bfbchem_species_name(k));
        put(key, w[k]);
      }
    }
  } else {
    double Xo[BFBCHEM_NSP];
    memcpy(Xo, X, sizeof Xo);
    bfbchem_stats_t st;
    bfbchem_set_tolerances(chem, 1e-8, 1e-14);
    rc = bfbchem_pfr(chem, T, p, Xo, WF, &st);
    if (!rc) {
      /* CO conversion 1 - F_CO,out / F_CO,in needs the molar-flow ratio F_out / F_in, which
       * R1 changes: from the inert argon tracer (X_Ar,in / X_Ar,out) when argon is fed, else
       * from the conserved hydrogen atoms. */
      double ratio; /* F_out / F_in */
      if (X[BFBCHEM_AR] > 0.0 && Xo[BFBCHEM_AR] > 0.0)
        ratio = X[BFBCHEM_AR] / Xo[BFBCHEM_AR];
      else {
        double h_in = 2.0 * X[BFBCHEM_CH4] + X[BFBCHEM_H2] + X[BFBCHEM_H2O];
        double h_out = 2.0 * Xo[BFBCHEM_CH4] + Xo[BFBCHEM_H2] + Xo[BFBCHEM_H2O];
        ratio = h_out > 0.0 ? h_in / h_out : 1.0; /* hydrogen atoms are conserved */
      }
      put("T_K", T);
      put("p_Pa", p);
      put("W_over_F_kgs_mol", WF);
      for (int k = 0; k < BFBCHEM_NSP; ++k) put(bfbchem_species_name(k), Xo[k]);
      if (X[BFBCHEM_CO] > 0.0) put("conversion_CO", 1.0 - ratio * Xo[BFBCHEM_CO] / X[BFBCHEM_CO]);
      put("steps", (double)st.steps);
    }
  }
  if (rc) {
    fprintf(stderr, "bfbChem: error: %s: %s\n", bfbchem_strerror(rc), bfbchem_last_error(chem));
    bfbchem_free(chem);
    return rc == BFBCHEM_ERANGE || rc == BFBCHEM_ECOMP ? 2 : 4;
  }
  if (json) {
    printf("{");
    for (int i = 0; i < nout; ++i) printf("%s\"%s\": %.10g", i ? ", " : "", out[i].name, out[i].value);
    printf("}\n");
  } else {
    for (int i = 0; i < nout; ++i) printf("%s %.10g\n", out[i].name, out[i].value);
  }
  bfbchem_free(chem);
  return 0;
}
