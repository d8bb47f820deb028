/* bfbChem's modes: the data files, the evaluation of equilibrium|rates|pfr|transport and
 * of the Sutherland fit, and the output (pairs, JSON, OpenFOAM entries) to standard output
 * or through a temporary file to --output. */
#define _POSIX_C_SOURCE 200809L
#include "bfbchem_cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *const data_file[3] = {"therm.dat", "tran.dat", "methanation.mech"};
static const char *const path_option[3] = {"--therm", "--tran", "--mech"};

int bfbcli_open_data(bfbcli_t *cli, bfbchem_t **chem, FILE *err) {
  const char *given[3] = {cli->therm, cli->tran, cli->mech}, *path[3], *source[3];
  const char *dir = cli->data ? cli->data : bfbchem_data_dir();
  *chem = NULL;
  for (int i = 0; i < 3; ++i) {
    if (given[i]) {
      path[i] = given[i];
      source[i] = path_option[i];
      continue;
    }
    const size_t n = strlen(dir) + strlen(data_file[i]) + 2; /* a folder of any length */
    free(cli->data_paths[i]);
    if (!(cli->data_paths[i] = malloc(n))) return bfbcli_error(err, BFBCLI_ENUMERIC, "out of memory");
    snprintf(cli->data_paths[i], n, "%s/%s", dir, data_file[i]);
    path[i] = cli->data_paths[i];
    source[i] = cli->data ? "--data" : "shipped data (BFBCHEM_DATA_DIR or the folder compiled in)";
  }
  if (bfbchem_create(chem, path[0], path[1], path[2]) == BFBCHEM_SUCCESS) return 0;
  const int bad = bfbchem_create_failed_file();
  if (bad >= 0 && bad < 3) return bfbcli_error(err, BFBCLI_EFILE, "%s: %s", source[bad], bfbchem_last_error(NULL));
  return bfbcli_error(err, BFBCLI_EFILE, "data files: %s", bfbchem_last_error(NULL));
}

/* Appends the pair prefix+name = v (-0 printed as 0); a failed allocation is reported
 * once the mode is done. */
static void put(bfbcli_t *cli, const char *prefix, const char *name, double v) {
  if (cli->npairs == cli->cap_pairs) {
    const int cap = cli->cap_pairs ? 2 * cli->cap_pairs : 16;
    bfbcli_pair_t *p = realloc(cli->pairs, (size_t)cap * sizeof *p);
    if (!p) {
      cli->out_of_memory = 1;
      return;
    }
    cli->pairs = p;
    cli->cap_pairs = cap;
  }
  const size_t n = strlen(prefix) + strlen(name) + 1;
  char *s = malloc(n);
  if (!s) {
    cli->out_of_memory = 1;
    return;
  }
  snprintf(s, n, "%s%s", prefix, name);
  cli->pairs[cli->npairs].name = s;
  cli->pairs[cli->npairs++].value = v == 0.0 ? 0.0 : v;
}

static int run_pfr(bfbcli_t *cli, bfbchem_t *chem, const double X[BFBCHEM_NSP]) {
  double Xo[BFBCHEM_NSP];
  memcpy(Xo, X, sizeof Xo);
  bfbchem_stats_t st;
  bfbchem_set_tolerances(chem, 1e-8, 1e-14);
  const int rc = bfbchem_pfr(chem, cli->T_K, cli->p_Pa, Xo, cli->W_over_F, &st);
  if (rc) return rc;
  /* CO conversion 1 - F_CO,out / F_CO,in needs the molar-flow ratio F_out / F_in, which
   * R1 changes: from the inert argon tracer (X_Ar,in / X_Ar,out) when argon is fed, else
   * from the conserved hydrogen atoms. */
  double ratio; /* F_out / F_in */
  if (X[BFBCHEM_AR] > 0.0 && Xo[BFBCHEM_AR] > 0.0)
    ratio = X[BFBCHEM_AR] / Xo[BFBCHEM_AR];
  else {
    const double h_in = 2.0 * X[BFBCHEM_CH4] + X[BFBCHEM_H2] + X[BFBCHEM_H2O];
    const double h_out = 2.0 * Xo[BFBCHEM_CH4] + Xo[BFBCHEM_H2] + Xo[BFBCHEM_H2O];
    ratio = h_out > 0.0 ? h_in / h_out : 1.0; /* hydrogen atoms are conserved */
  }
  put(cli, "", "T_K", cli->T_K);
  put(cli, "", "p_Pa", cli->p_Pa);
  put(cli, "", "W_over_F_kgs_mol", cli->W_over_F);
  for (int k = 0; k < BFBCHEM_NSP; ++k) put(cli, "", bfbchem_species_name(k), Xo[k]);
  if (X[BFBCHEM_CO] > 0.0) put(cli, "", "conversion_CO", 1.0 - ratio * Xo[BFBCHEM_CO] / X[BFBCHEM_CO]);
  put(cli, "", "steps", (double)st.steps);
  return 0;
}

/* Prandtl number mu c_p / kappa of the mixture. */
static double prandtl(const bfbchem_props_t *pr) { return pr->mu_Pa_s * pr->cp_J_kgK / pr->lambda_W_mK; }

/* The pairs of equilibrium|rates|pfr|transport (transport also fills cli->props). */
static int run_gas_mode(bfbcli_t *cli, bfbchem_t *chem, const double X[BFBCHEM_NSP]) {
  int rc = 0;
  if (cli->mode == BFBCLI_EQUILIBRIUM) {
    double Xeq[BFBCHEM_NSP], Teq = cli->T_K;
    rc = cli->adiabatic ? bfbchem_equilibrate_HP(chem, cli->T_K, cli->p_Pa, X, &Teq, Xeq)
                        : bfbchem_equilibrate_TP(chem, cli->T_K, cli->p_Pa, X, Xeq);
    if (rc) return rc;
    put(cli, "", "T_K", Teq);
    put(cli, "", "p_Pa", cli->p_Pa);
    for (int k = 0; k < BFBCHEM_NSP; ++k) put(cli, "", bfbchem_species_name(k), Xeq[k]);
  } else if (cli->mode == BFBCLI_RATES) {
    double w[BFBCHEM_NSP], r[BFBCHEM_NRX];
    rc = bfbchem_rates(chem, cli->T_K, cli->p_Pa, X, r, NULL);
    if (!rc) rc = bfbchem_source(chem, cli->T_K, cli->p_Pa, X, w, NULL, NULL);
    if (rc) return rc;
    put(cli, "", "T_K", cli->T_K);
    put(cli, "", "p_Pa", cli->p_Pa);
    put(cli, "", "r_METH", r[0]);
    put(cli, "", "r_WGS", r[1]);
    for (int k = 0; k < BFBCHEM_NSP; ++k) put(cli, "omega_", bfbchem_species_name(k), w[k]);
  } else if (cli->mode == BFBCLI_PFR) {
    rc = run_pfr(cli, chem, X);
  } else {
    bfbchem_props_t *pr = &cli->props;
    if ((rc = bfbchem_mixture_props(chem, cli->T_K, cli->p_Pa, X, pr))) return rc;
    put(cli, "", "T_K", cli->T_K);
    put(cli, "", "p_Pa", cli->p_Pa);
    put(cli, "", "M_kg_mol", pr->M_kg_mol);
    put(cli, "", "rho_kg_m3", pr->rho_kg_m3);
    put(cli, "", "cp_J_kgK", pr->cp_J_kgK);
    put(cli, "", "mu_Pa_s", pr->mu_Pa_s);
    put(cli, "", "kappa_W_mK", pr->lambda_W_mK);
    put(cli, "", "Pr", prandtl(pr));
  }
  return rc;
}

/* Least-squares fit of sqrt(T)/mu = 1/As + (Ts/As)/T (linear in 1/T) at FIT_POINTS
 * temperatures over [Tmin, Tmax], and the fit's largest relative deviation there. */
#define FIT_POINTS 71
static int fit_species(bfbchem_t *chem, int k, double Tmin, double Tmax, double *As, double *Ts, double *dev) {
  double T[FIT_POINTS], mu[FIT_POINTS], sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = FIT_POINTS;
  for (int i = 0; i < FIT_POINTS; ++i) {
    T[i] = i == FIT_POINTS - 1 ? Tmax : Tmin + (Tmax - Tmin) * i / (FIT_POINTS - 1);
    const int rc = bfbchem_species_transport(chem, k, T[i], &mu[i], NULL);
    if (rc) return rc;
    const double x = 1.0 / T[i], y = sqrt(T[i]) / mu[i];
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
  *As = 1.0 / a;
  *Ts = b / a;
  *dev = 0.0;
  for (int i = 0; i < FIT_POINTS; ++i) *dev = fmax(*dev, fabs(*As * sqrt(T[i]) / (1.0 + *Ts / T[i]) / mu[i] - 1.0));
  return 0;
}

static int fit_sutherland(bfbcli_t *cli, bfbchem_t *chem, FILE *err) {
  double lo, hi;
  bfbchem_T_range(chem, &lo, &hi);
  if (!(cli->Tmin_K >= lo && cli->Tmax_K <= hi))
    return bfbcli_error(err, BFBCLI_EUSAGE, "--Tmin %.15g K and --Tmax %.15g K: the fit range must lie within the thermo data range [%g, %g] K",
                        cli->Tmin_K, cli->Tmax_K, lo, hi);
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    const int rc = fit_species(chem, k, cli->Tmin_K, cli->Tmax_K, &cli->As[k], &cli->Ts[k], &cli->fit_dev[k]);
    if (rc) return bfbcli_error(err, BFBCLI_ENUMERIC, "sutherland: %s: %s", bfbchem_strerror(rc), bfbchem_last_error(chem));
    if (!(isfinite(cli->As[k]) && cli->As[k] > 0.0 && isfinite(cli->Ts[k]) && isfinite(cli->fit_dev[k])))
      return bfbcli_error(err, BFBCLI_ENUMERIC, "sutherland: the fit of %s over %.10g-%.10g K failed (As %g, Ts %g)",
                          bfbchem_species_name(k), cli->Tmin_K, cli->Tmax_K, cli->As[k], cli->Ts[k]);
  }
  return 0;
}

int bfbcli_evaluate(bfbcli_t *cli, bfbchem_t *chem, FILE *err) {
  if (cli->help) return 0;
  if (cli->mode == BFBCLI_SUTHERLAND) return fit_sutherland(cli, chem, err);
  if (bfbchem_check_Tp(chem, cli->T_K, cli->p_Pa) != BFBCHEM_SUCCESS) {
    double lo, hi;
    bfbchem_T_range(chem, &lo, &hi);
    const int T_ok = cli->T_K >= lo && cli->T_K <= hi;
    return bfbcli_error(err, BFBCLI_EUSAGE, "%s: %s", T_ok ? "-p" : "-T", bfbchem_last_error(chem));
  }
  double X[BFBCHEM_NSP];
  if (cli->mass ? bfbchem_Y_to_X(chem, cli->frac, X) : (memcpy(X, cli->frac, sizeof X), 0))
    return bfbcli_error(err, BFBCLI_EUSAGE, "-Y %s: no mass-to-mole conversion", cli->comp);
  const int rc = run_gas_mode(cli, chem, X);
  /* The mode and the option that shaped the computation, as a user would type them (a
   * mode name, " --adiabatic" or " --W-over-F" and a %.10g number: under 48 characters). */
  char mode[48];
  if (cli->mode == BFBCLI_PFR)
    snprintf(mode, sizeof mode, "pfr --W-over-F %.10g", cli->W_over_F);
  else
    snprintf(mode, sizeof mode, "%s%s", bfbcli_mode_name(cli->mode), cli->adiabatic ? " --adiabatic" : "");
  if (rc)
    return bfbcli_error(err, rc == BFBCHEM_ERANGE || rc == BFBCHEM_ECOMP ? BFBCLI_EUSAGE : BFBCLI_ENUMERIC,
                        "%s: %s: %s", mode, bfbchem_strerror(rc), bfbchem_last_error(chem));
  if (cli->out_of_memory) return bfbcli_error(err, BFBCLI_ENUMERIC, "%s: out of memory", mode);
  for (int i = 0; i < cli->npairs; ++i)
    if (!isfinite(cli->pairs[i].value))
      return bfbcli_error(err, BFBCLI_ENUMERIC, "%s: the result %s is %g, not a finite number", mode,
                          cli->pairs[i].name, cli->pairs[i].value);
  return 0;
}

/* An argument echoed in a comment line: control characters as octal escapes, so that the
 * comment stays one line. */
static void print_arg(FILE *f, const char *s) {
  for (; *s; ++s) {
    const unsigned char c = (unsigned char)*s;
    if (c < 0x20 || c == 0x7f)
      fprintf(f, "\\%03o", c);
    else
      fputc(c, f);
  }
}

static void print_command(FILE *f, const bfbcli_t *cli) {
  fprintf(f, "bfbChem");
  for (int i = 1; i < cli->argc; ++i) {
    fputc(' ', f);
    print_arg(f, cli->argv[i]);
  }
}

/* The mixture entries of an OpenFOAM pureMixture with transport const, thermo hConst
 * (and perfectGas: rho follows from molWeight). Hf 0: no reaction, sensible enthalpy. */
static void print_foam(FILE *f, const bfbcli_t *cli) {
  const bfbchem_props_t *pr = &cli->props;
  fprintf(f, "// Constant properties of the gas %s ", cli->comp_opt);
  print_arg(f, cli->comp);
  fprintf(f, " at %.10g K and %.10g Pa, for OpenFOAM's\n"
             "// thermoType { transport const; thermo hConst; }, written by\n//   ",
          cli->T_K, cli->p_Pa);
  print_command(f, cli);
  fprintf(f, "\n// from libbfbchem: c_p from NASA-7, mu by Chapman-Enskog (rigorous mixture rule),\n"
             "// kappa by modified Eucken and Mason-Saxena; rho = %.10g kg/m3, kappa = %.10g W/(m K).\n",
          pr->rho_kg_m3, pr->lambda_W_mK);
  fprintf(f, "specie          { molWeight %.10g; }   // g/mol\n", 1e3 * pr->M_kg_mol);
  fprintf(f, "thermodynamics  { Cp %.10g; Hf 0; }   // J/(kg K)\n", pr->cp_J_kgK);
  fprintf(f, "transport       { mu %.10g; Pr %.10g; }   // Pa s; Pr = mu c_p / kappa\n", pr->mu_Pa_s, prandtl(pr));
}

static void print_sutherland(FILE *f, const bfbcli_t *cli) {
  fprintf(f, "// Sutherland coefficients fitted by bfbChem to libbfbchem's Chapman-Enskog viscosities\n"
             "// over %.10g-%.10g K; use with chemkinToFoam (data/chem.inp). Written by\n//   ",
          cli->Tmin_K, cli->Tmax_K);
  print_command(f, cli);
  fprintf(f, "\n");
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    const char *name = k == BFBCHEM_AR ? "AR" : bfbchem_species_name(k); /* CHEMKIN name */
    fprintf(f, "\n%s\n{\n    transport\n    {\n        As  %.6e;\n        Ts  %.4f;\n    }\n}\n"
               "// %s: max deviation of the fit %.2f%%\n",
            name, cli->As[k], cli->Ts[k], name, 100.0 * cli->fit_dev[k]);
  }
}

int bfbcli_print(const bfbcli_t *cli, FILE *f) {
  if (cli->help)
    bfbcli_usage(f);
  else if (cli->mode == BFBCLI_SUTHERLAND)
    print_sutherland(f, cli);
  else if (cli->foam)
    print_foam(f, cli);
  else if (cli->json) {
    fprintf(f, "{");
    for (int i = 0; i < cli->npairs; ++i)
      fprintf(f, "%s\"%s\": %.10g", i ? ", " : "", cli->pairs[i].name, cli->pairs[i].value);
    fprintf(f, "}\n");
  } else {
    for (int i = 0; i < cli->npairs; ++i) fprintf(f, "%s %.10g\n", cli->pairs[i].name, cli->pairs[i].value);
  }
  return ferror(f);
}

/* Standard output, or --output FILE written as FILE.tmp.<pid> and renamed over FILE, so
 * that a reader never sees a partial file. */
int bfbcli_write(const bfbcli_t *cli, FILE *out, FILE *err) {
  if (!cli->output || cli->help) {
    if (bfbcli_print(cli, out) != 0 || fflush(out) != 0)
      return bfbcli_error(err, BFBCLI_EFILE, "cannot write the result to standard output: %s", strerror(errno));
    return 0;
  }
  struct stat st;
  if (stat(cli->output, &st) == 0 && S_ISDIR(st.st_mode))
    return bfbcli_error(err, BFBCLI_EFILE, "--output %s: is a folder; expected the file to write the result to",
                        cli->output);
  const size_t n = strlen(cli->output) + 32;
  char *tmp = malloc(n);
  if (!tmp) return bfbcli_error(err, BFBCLI_EFILE, "--output %s: out of memory", cli->output);
  snprintf(tmp, n, "%s.tmp.%ld", cli->output, (long)getpid());
  FILE *f = fopen(tmp, "w");
  int rc = 0;
  if (!f) {
    rc = bfbcli_error(err, BFBCLI_EFILE, "--output %s: cannot open %s: %s", cli->output, tmp, strerror(errno));
  } else {
    const int werr = bfbcli_print(cli, f);
    if (fclose(f) != 0 || werr)
      rc = bfbcli_error(err, BFBCLI_EFILE, "--output %s: cannot write %s: %s", cli->output, tmp, strerror(errno));
    else if (rename(tmp, cli->output) != 0)
      rc = bfbcli_error(err, BFBCLI_EFILE, "--output %s: cannot rename %s to it: %s", cli->output, tmp, strerror(errno));
    if (rc) remove(tmp);
  }
  free(tmp);
  return rc;
}

void bfbcli_free(bfbcli_t *cli) {
  for (int i = 0; i < cli->npairs; ++i) free(cli->pairs[i].name);
  free(cli->pairs);
  for (int i = 0; i < 3; ++i) free(cli->data_paths[i]);
  cli->pairs = NULL;
  cli->npairs = cli->cap_pairs = 0;
  for (int i = 0; i < 3; ++i) cli->data_paths[i] = NULL;
}

int bfbcli_main(int argc, char **argv, FILE *out, FILE *err) {
  bfbcli_t cli;
  bfbchem_t *chem = NULL;
  int rc = bfbcli_parse(&cli, argc, argv, err);
  if (!rc && !cli.help) rc = bfbcli_open_data(&cli, &chem, err);
  if (!rc) rc = bfbcli_evaluate(&cli, chem, err);
  if (!rc) rc = bfbcli_write(&cli, out, err);
  bfbchem_free(chem);
  bfbcli_free(&cli);
  return rc;
}
