/* bfbChem: command-line front end of libbfbchem.
 *
 *   bfbChem equilibrium -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 [--adiabatic]
 *   bfbChem rates       -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2
 *   bfbChem pfr         -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 --W-over-F 50
 *   bfbChem transport   -T 673 -p 101325 -X CO=0.2,H2=0.6,Ar=0.2 [--foam]
 *   bfbChem sutherland  [--Tmin 300] [--Tmax 1000]
 *
 * "transport" prints the mixture's M, rho, c_p, mu (rigorous Chapman-Enskog), kappa and
 * Pr = mu c_p / kappa; --foam prints them instead as the entries of an OpenFOAM
 * "mixture" dictionary of thermoType { transport const; thermo hConst; }, so that a case
 * with one constant-property gas takes it from libbfbchem rather than typed by hand.
 * "sutherland" prints, as an OpenFOAM dictionary for chemkinToFoam, Sutherland coefficients
 * mu = As sqrt(T) / (1 + Ts/T) fitted to libbfbchem's Chapman-Enskog viscosities, so that
 * the OpenFOAM side uses the same gas viscosity (see data/chem.inp).
 *
 * -Y gives mass fractions instead of -X mole fractions; --json prints the same pairs as one
 * JSON object; --output FILE writes FILE (through a temporary file and a rename) instead of
 * standard output; --data DIR, --therm/--tran/--mech FILE choose the data. Output: one
 * "name value" pair per line; mole fractions are named after the species, rates are
 * r_METH, r_WGS and the species sources omega_<species>, all in mol/(s kg_cat).
 * Errors go to stderr with a non-zero exit status (2: usage/input, 3: data or output file,
 * 4: numerics).
 */
#define _POSIX_C_SOURCE 200809L
#include "bfbchem.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

enum { MODE_EQUILIBRIUM = 1, MODE_RATES, MODE_PFR, MODE_TRANSPORT };

typedef struct {
  int mode;
  double T, p, WF;                 /* K, Pa, kg_cat s/mol */
  const char *comp, *comp_opt;     /* the -X/-Y argument and which of the two */
  const char *therm, *tran, *mech, *data, *output;
  int mass, json, foam, adiabatic;
  int argc;
  char **argv;
} opts_t;

static void usage(FILE *f) {
  fprintf(f,
          "usage: bfbChem equilibrium|rates|pfr|transport -T <K> -p <Pa> (-X|-Y) SP=v,SP=v,...\n"
          "               [--W-over-F <kg_cat s/mol>] [--adiabatic] [--json|--foam] [--output FILE]\n"
          "               [--data DIR] [--therm FILE] [--tran FILE] [--mech FILE]\n"
          "  equilibrium  Gibbs-energy minimum at T, p (at h, p with --adiabatic)\n"
          "  rates        R1/R2 rates and species sources, mol/(s kg_cat), Eqs. (16)-(23)\n"
          "  pfr          isothermal catalytic plug flow over W/F (pfr only, required)\n"
          "  transport    mixture M, rho, c_p, mu, kappa, Pr; --foam: as an OpenFOAM constant-\n"
          "               property gas (the entries of thermophysicalProperties' mixture)\n"
          "  sutherland   [--Tmin K] [--Tmax K]: OpenFOAM Sutherland transport dictionary\n"
          "species: CO H2 CH4 H2O CO2 Ar (case-insensitive); fractions must be >= 0 and sum to 1\n");
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static int die(int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(stderr, "bfbChem: error: ");
  vfprintf(stderr, fmt, ap);
  fprintf(stderr, "\n");
  va_end(ap);
  return code;
}

static int parse_number(const char *s, double *v) {
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  return (end == s || *end != '\0' || errno != 0 || !isfinite(*v)) ? -1 : 0;
}

/* A composition option's argument ("CO=0.2,H2=0.6,Ar=0.2") -> f[6] (libbfbchem's
 * grammar); opt names the option in the messages. */
static int parse_comp(const char *arg, const char *opt, double f[BFBCHEM_NSP]) {
  char msg[256];
  if (bfbchem_parse_composition(arg, f, msg, sizeof msg) != BFBCHEM_SUCCESS)
    return die(2, "%s: %s", opt, msg);
  return 0;
}

/* Least-squares fit of sqrt(T)/mu = 1/As + (Ts/As)/T (linear in 1/T) over [Tmin, Tmax]. */
static int sutherland(int argc, char **argv) {
  double Tmin = 300.0, Tmax = 1000.0;
  const char *data = NULL;
  for (int i = 2; i < argc; ++i) {
    if (i + 1 >= argc) return die(2, "option %s needs a value", argv[i]);
    if (strcmp(argv[i], "--Tmin") == 0) {
      if (parse_number(argv[++i], &Tmin)) return die(2, "--Tmin: not a number: '%s'", argv[i]);
    } else if (strcmp(argv[i], "--Tmax") == 0) {
      if (parse_number(argv[++i], &Tmax)) return die(2, "--Tmax: not a number: '%s'", argv[i]);
    } else if (strcmp(argv[i], "--data") == 0) {
      data = argv[++i];
    } else
      return die(2, "unknown option '%s'", argv[i]);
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
  if (bfbchem_create(&chem, t1, t2, t3)) return die(3, "%s", bfbchem_last_error(NULL));
  double lo, hi;
  bfbchem_T_range(chem, &lo, &hi);
  if (!(Tmin >= lo && Tmax <= hi && Tmin < Tmax)) {
    bfbchem_free(chem);
    return die(2, "need %g <= Tmin < Tmax <= %g (thermo data range)", lo, hi);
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

static int option_needs_value(const char *a) {
  static const char *const with_value[] = {"-T", "-p", "-X", "-Y", "--W-over-F", "--data", "--therm",
                                           "--tran", "--mech", "--output"};
  for (size_t i = 0; i < sizeof with_value / sizeof with_value[0]; ++i)
    if (strcmp(a, with_value[i]) == 0) return 1;
  return 0;
}

/* Options of equilibrium|rates|pfr|transport into o; checks their combinations. */
static int parse_options(int argc, char **argv, opts_t *o) {
  for (int i = 2; i < argc; ++i) {
    const char *a = argv[i];
    if (option_needs_value(a) && i + 1 >= argc) return die(2, "option %s needs a value", a);
    if (strcmp(a, "-T") == 0) {
      if (parse_number(argv[++i], &o->T)) return die(2, "-T: not a number: '%s'", argv[i]);
    } else if (strcmp(a, "-p") == 0) {
      if (parse_number(argv[++i], &o->p)) return die(2, "-p: not a number: '%s'", argv[i]);
    } else if (strcmp(a, "--W-over-F") == 0) {
      if (parse_number(argv[++i], &o->WF)) return die(2, "--W-over-F: not a number: '%s'", argv[i]);
    } else if (strcmp(a, "-X") == 0 || strcmp(a, "-Y") == 0) {
      if (o->comp) return die(2, "give exactly one of -X and -Y");
      o->mass = a[1] == 'Y';
      o->comp_opt = a;
      o->comp = argv[++i];
    } else if (strcmp(a, "--json") == 0) {
      o->json = 1;
    } else if (strcmp(a, "--foam") == 0) {
      o->foam = 1;
    } else if (strcmp(a, "--adiabatic") == 0) {
      o->adiabatic = 1;
    } else if (strcmp(a, "--data") == 0) {
      o->data = argv[++i];
    } else if (strcmp(a, "--therm") == 0) {
      o->therm = argv[++i];
    } else if (strcmp(a, "--tran") == 0) {
      o->tran = argv[++i];
    } else if (strcmp(a, "--mech") == 0) {
      o->mech = argv[++i];
    } else if (strcmp(a, "--output") == 0) {
      o->output = argv[++i];
    } else {
      return die(2, "unknown option '%s'", a);
    }
  }
  if (isnan(o->T)) return die(2, "missing -T <K>");
  if (isnan(o->p)) return die(2, "missing -p <Pa>");
  if (!o->comp) return die(2, "missing -X or -Y composition");
  if (o->mode == MODE_PFR && isnan(o->WF)) return die(2, "pfr needs --W-over-F <kg_cat s/mol>");
  if (o->mode != MODE_PFR && !isnan(o->WF)) return die(2, "--W-over-F is for pfr only");
  if (o->mode != MODE_EQUILIBRIUM && o->adiabatic) return die(2, "--adiabatic is for equilibrium only");
  if (o->mode != MODE_TRANSPORT && o->foam) return die(2, "--foam is for transport only");
  if (o->foam && o->json) return die(2, "give at most one of --json and --foam");
  if (o->mode == MODE_PFR && o->WF < 0.0) return die(2, "--W-over-F must be >= 0");
  return 0;
}

/* The data files (--data DIR names the folder of all three), the object, and the check of
 * -T and -p against the ranges of the data: the message names the option. */
static int open_chem(opts_t *o, bfbchem_t **chem) {
  static char p1[1024], p2[1024], p3[1024];
  if (o->data) {
    if (!o->therm) { snprintf(p1, sizeof p1, "%s/therm.dat", o->data); o->therm = p1; }
    if (!o->tran) { snprintf(p2, sizeof p2, "%s/tran.dat", o->data); o->tran = p2; }
    if (!o->mech) { snprintf(p3, sizeof p3, "%s/methanation.mech", o->data); o->mech = p3; }
  }
  if (bfbchem_create(chem, o->therm, o->tran, o->mech)) return die(3, "%s", bfbchem_last_error(NULL));
  if (bfbchem_check_Tp(*chem, o->T, o->p)) {
    double lo, hi;
    bfbchem_T_range(*chem, &lo, &hi);
    int rc = die(2, "%s: %s", o->T >= lo && o->T <= hi ? "-p" : "-T", bfbchem_last_error(*chem));
    bfbchem_free(*chem);
    *chem = NULL;
    return rc;
  }
  return 0;
}

static int run_pfr(bfbchem_t *chem, const opts_t *o, const double X[BFBCHEM_NSP]) {
  double Xo[BFBCHEM_NSP];
  memcpy(Xo, X, sizeof Xo);
  bfbchem_stats_t st;
  bfbchem_set_tolerances(chem, 1e-8, 1e-14);
  int rc = bfbchem_pfr(chem, o->T, o->p, Xo, o->WF, &st);
  if (rc) return rc;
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
  put("T_K", o->T);
  put("p_Pa", o->p);
  put("W_over_F_kgs_mol", o->WF);
  for (int k = 0; k < BFBCHEM_NSP; ++k) put(bfbchem_species_name(k), Xo[k]);
  if (X[BFBCHEM_CO] > 0.0) put("conversion_CO", 1.0 - ratio * Xo[BFBCHEM_CO] / X[BFBCHEM_CO]);
  put("steps", (double)st.steps);
  return 0;
}

/* Prandtl number mu c_p / kappa of the mixture. */
static double prandtl(const bfbchem_props_t *pr) { return pr->mu_Pa_s * pr->cp_J_kgK / pr->lambda_W_mK; }

/* The pairs of one subcommand; transport also fills *props (for --foam). */
static int run_mode(bfbchem_t *chem, const opts_t *o, const double X[BFBCHEM_NSP], bfbchem_props_t *props) {
  int rc = 0;
  if (o->mode == MODE_EQUILIBRIUM) {
    double Xeq[BFBCHEM_NSP], Teq = o->T;
    rc = o->adiabatic ? bfbchem_equilibrate_HP(chem, o->T, o->p, X, &Teq, Xeq)
                      : bfbchem_equilibrate_TP(chem, o->T, o->p, X, Xeq);
    if (rc) return rc;
    put("T_K", Teq);
    put("p_Pa", o->p);
    for (int k = 0; k < BFBCHEM_NSP; ++k) put(bfbchem_species_name(k), Xeq[k]);
  } else if (o->mode == MODE_RATES) {
    double w[BFBCHEM_NSP], r[BFBCHEM_NRX];
    char key[48];
    rc = bfbchem_rates(chem, o->T, o->p, X, r, NULL);
    if (!rc) rc = bfbchem_source(chem, o->T, o->p, X, w, NULL, NULL);
    if (rc) return rc;
    put("T_K", o->T);
    put("p_Pa", o->p);
    put("r_METH", r[0]);
    put("r_WGS", r[1]);
    for (int k = 0; k < BFBCHEM_NSP; ++k) {
      snprintf(key, sizeof key, "omega_%s", bfbchem_species_name(k));
      put(key, w[k]);
    }
  } else if (o->mode == MODE_PFR) {
    rc = run_pfr(chem, o, X);
  } else {
    if ((rc = bfbchem_mixture_props(chem, o->T, o->p, X, props))) return rc;
    put("T_K", o->T);
    put("p_Pa", o->p);
    put("M_kg_mol", props->M_kg_mol);
    put("rho_kg_m3", props->rho_kg_m3);
    put("cp_J_kgK", props->cp_J_kgK);
    put("mu_Pa_s", props->mu_Pa_s);
    put("kappa_W_mK", props->lambda_W_mK);
    put("Pr", prandtl(props));
  }
  return rc;
}

/* The mixture entries of an OpenFOAM pureMixture with transport const, thermo hConst
 * (and perfectGas: rho follows from molWeight). Hf 0: no reaction, sensible enthalpy. */
static void print_foam(FILE *f, const opts_t *o, const bfbchem_props_t *pr) {
  fprintf(f, "// Constant properties of the gas %s %s at %.10g K and %.10g Pa, for OpenFOAM's\n"
             "// thermoType { transport const; thermo hConst; }, written by\n//  ",
          o->comp_opt, o->comp, o->T, o->p);
  for (int i = 0; i < o->argc; ++i) fprintf(f, " %s", i ? o->argv[i] : "bfbChem");
  fprintf(f, "\n// from libbfbchem: c_p from NASA-7, mu by Chapman-Enskog (rigorous mixture rule),\n"
             "// kappa by modified Eucken and Mason-Saxena; rho = %.10g kg/m3, kappa = %.10g W/(m K).\n",
          pr->rho_kg_m3, pr->lambda_W_mK);
  fprintf(f, "specie          { molWeight %.10g; }   // g/mol\n", 1e3 * pr->M_kg_mol);
  fprintf(f, "thermodynamics  { Cp %.10g; Hf 0; }   // J/(kg K)\n", pr->cp_J_kgK);
  fprintf(f, "transport       { mu %.10g; Pr %.10g; }   // Pa s; Pr = mu c_p / kappa\n", pr->mu_Pa_s, prandtl(pr));
}

static void print_pairs(FILE *f, int json) {
  if (json) {
    fprintf(f, "{");
    for (int i = 0; i < nout; ++i) fprintf(f, "%s\"%s\": %.10g", i ? ", " : "", out[i].name, out[i].value);
    fprintf(f, "}\n");
  } else {
    for (int i = 0; i < nout; ++i) fprintf(f, "%s %.10g\n", out[i].name, out[i].value);
  }
}

/* Standard output, or --output FILE written as FILE.tmp.<pid> and renamed over FILE, so
 * that a reader never sees a partial file. */
static int write_result(const opts_t *o, const bfbchem_props_t *props) {
  if (!o->output) {
    if (o->foam) print_foam(stdout, o, props);
    else print_pairs(stdout, o->json);
    return 0;
  }
  size_t n = strlen(o->output) + 32;
  char *tmp = malloc(n);
  if (!tmp) return die(3, "--output %s: out of memory", o->output);
  snprintf(tmp, n, "%s.tmp.%ld", o->output, (long)getpid());
  FILE *f = fopen(tmp, "w");
  int rc = 0;
  if (!f) {
    rc = die(3, "--output %s: cannot open %s: %s", o->output, tmp, strerror(errno));
  } else {
    if (o->foam) print_foam(f, o, props);
    else print_pairs(f, o->json);
    int werr = ferror(f);
    if (fclose(f) != 0 || werr) rc = die(3, "--output %s: cannot write %s", o->output, tmp);
    else if (rename(tmp, o->output) != 0)
      rc = die(3, "--output %s: cannot rename %s to it: %s", o->output, tmp, strerror(errno));
    if (rc) remove(tmp);
  }
  free(tmp);
  return rc;
}

int main(int argc, char **argv) {
  if (argc < 2 || strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "sutherland") == 0) return sutherland(argc, argv);
  opts_t o = {0};
  o.mode = strcmp(cmd, "equilibrium") == 0 ? MODE_EQUILIBRIUM
           : strcmp(cmd, "rates") == 0     ? MODE_RATES
           : strcmp(cmd, "pfr") == 0       ? MODE_PFR
           : strcmp(cmd, "transport") == 0 ? MODE_TRANSPORT
                                           : 0;
  if (!o.mode) {
    usage(stderr);
    return die(2, "unknown command '%s'", cmd);
  }
  o.T = o.p = o.WF = NAN;
  o.argc = argc;
  o.argv = argv;
  int rc = parse_options(argc, argv, &o);
  if (rc) return rc;
  double f[BFBCHEM_NSP], X[BFBCHEM_NSP];
  if ((rc = parse_comp(o.comp, o.comp_opt, f))) return rc;
  bfbchem_t *chem = NULL;
  if ((rc = open_chem(&o, &chem))) return rc;
  if (o.mass)
    bfbchem_Y_to_X(chem, f, X);
  else
    memcpy(X, f, sizeof X);
  bfbchem_props_t props;
  rc = run_mode(chem, &o, X, &props);
  if (rc) {
    fprintf(stderr, "bfbChem: error: %s: %s\n", bfbchem_strerror(rc), bfbchem_last_error(chem));
    bfbchem_free(chem);
    return rc == BFBCHEM_ERANGE || rc == BFBCHEM_ECOMP ? 2 : 4;
  }
  bfbchem_free(chem);
  return write_result(&o, &props);
}
