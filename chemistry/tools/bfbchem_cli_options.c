/* bfbChem's options: one table for every mode (which modes take an option and what its
 * value is), one parser, and the checks that need no data file. Nothing here exits or
 * touches a file. */
#define _POSIX_C_SOURCE 200809L
#include "bfbchem_cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define M(mode) (1u << (mode))
#define GAS_MODES (M(BFBCLI_EQUILIBRIUM) | M(BFBCLI_RATES) | M(BFBCLI_PFR) | M(BFBCLI_TRANSPORT))
#define ALL_MODES (GAS_MODES | M(BFBCLI_SUTHERLAND))

/* sutherland's default fit range, and the narrowest it accepts: a two-parameter
 * least-squares fit over a few K is ill-conditioned (and 71 points must be distinct). */
#define SUTHERLAND_TMIN_K 300.0
#define SUTHERLAND_TMAX_K 1000.0
#define SUTHERLAND_MIN_SPAN_K 10.0

static const char *const mode_names[] = {NULL, "equilibrium", "rates", "pfr", "transport", "sutherland"};
#define NMODES ((int)(sizeof mode_names / sizeof mode_names[0]))

typedef enum { OPT_FLAG, OPT_NUMBER, OPT_COMPOSITION, OPT_PATH, OPT_HELP } opt_kind_t;

typedef struct {
  const char *name;
  opt_kind_t kind;
  unsigned modes;    /* M(mode) of the modes that take it */
  const char *value; /* what its value is, for the messages */
  size_t offset;     /* its field in bfbcli_t: double, const char * or int */
} option_t;

#define AT(field) offsetof(bfbcli_t, field)
#define SPECIES "species CO H2 CH4 H2O CO2 Ar, fractions >= 0 summing to 1"
static const option_t options[] = {
    {"-T", OPT_NUMBER, GAS_MODES, "a temperature in K within the thermo data range", AT(T_K)},
    {"-p", OPT_NUMBER, GAS_MODES, "a pressure in Pa within [100, 1e7]", AT(p_Pa)},
    {"-X", OPT_COMPOSITION, GAS_MODES, "mole fractions SP=v,SP=v,... (" SPECIES ")", AT(comp)},
    {"-Y", OPT_COMPOSITION, GAS_MODES, "mass fractions SP=v,SP=v,... (" SPECIES ")", AT(comp)},
    {"--W-over-F", OPT_NUMBER, M(BFBCLI_PFR), "a catalyst mass per molar feed flow >= 0 in kg_cat s/mol",
     AT(W_over_F)},
    {"--adiabatic", OPT_FLAG, M(BFBCLI_EQUILIBRIUM), NULL, AT(adiabatic)},
    {"--json", OPT_FLAG, GAS_MODES, NULL, AT(json)},
    {"--foam", OPT_FLAG, M(BFBCLI_TRANSPORT), NULL, AT(foam)},
    {"--Tmin", OPT_NUMBER, M(BFBCLI_SUTHERLAND), "the fit's lowest temperature in K (default 300)", AT(Tmin_K)},
    {"--Tmax", OPT_NUMBER, M(BFBCLI_SUTHERLAND), "the fit's highest temperature in K (default 1000)", AT(Tmax_K)},
    {"--data", OPT_PATH, ALL_MODES, "a folder holding therm.dat, tran.dat and methanation.mech", AT(data)},
    {"--therm", OPT_PATH, ALL_MODES, "a CHEMKIN thermo file (NASA-7 polynomials)", AT(therm)},
    {"--tran", OPT_PATH, ALL_MODES, "a CHEMKIN transport file", AT(tran)},
    {"--mech", OPT_PATH, ALL_MODES, "a libbfbchem mechanism file", AT(mech)},
    {"--output", OPT_PATH, ALL_MODES, "the file to write the result to", AT(output)},
    {"-h", OPT_HELP, ALL_MODES, NULL, 0},
    {"--help", OPT_HELP, ALL_MODES, NULL, 0},
};
#define NOPTIONS (sizeof options / sizeof options[0])
_Static_assert(NOPTIONS <= 32, "bfbcli_t.given holds one bit per option");

void bfbcli_usage(FILE *f) {
  fprintf(f,
          "usage: bfbChem equilibrium|rates|pfr|transport -T <K> -p <Pa> (-X|-Y) SP=v,SP=v,...\n"
          "               [--W-over-F <kg_cat s/mol>] [--adiabatic] [--json|--foam] [--output FILE]\n"
          "               [--data DIR] [--therm FILE] [--tran FILE] [--mech FILE]\n"
          "       bfbChem sutherland [--Tmin <K>] [--Tmax <K>] [--output FILE]\n"
          "               [--data DIR] [--therm FILE] [--tran FILE] [--mech FILE]\n"
          "  equilibrium  Gibbs-energy minimum at T, p (at h, p with --adiabatic)\n"
          "  rates        R1/R2 rates and species sources, mol/(s kg_cat), Eqs. (16)-(23)\n"
          "  pfr          isothermal catalytic plug flow over W/F (pfr only, required, >= 0)\n"
          "  transport    mixture M, rho, c_p, mu, kappa, Pr; --foam: as an OpenFOAM constant-\n"
          "               property gas (the entries of thermophysicalProperties' mixture)\n"
          "  sutherland   OpenFOAM Sutherland transport dictionary fitted over [Tmin, Tmax]\n"
          "               (default 300-1000 K, at least %g K wide, within the thermo data range)\n"
          "species: CO H2 CH4 H2O CO2 Ar (case-insensitive); fractions must be >= 0 and sum to 1\n"
          "T within the thermo data range (300-3500 K for the shipped data), p within [100, 1e7] Pa\n"
          "exit status: 0 ok, 2 usage or input, 3 data or output file, 4 numerics\n",
          SUTHERLAND_MIN_SPAN_K);
}

int bfbcli_error(FILE *err, int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  fprintf(err, "bfbChem: error: ");
  vfprintf(err, fmt, ap);
  fprintf(err, "\n");
  va_end(ap);
  return code;
}

static const option_t *find_option(const char *name) {
  for (size_t i = 0; i < NOPTIONS; ++i)
    if (strcmp(name, options[i].name) == 0) return &options[i];
  return NULL;
}

/* "a, b and c" of the modes in the bit set. */
static void print_modes(FILE *f, unsigned modes) {
  int n = 0, left = 0;
  for (int m = 1; m < NMODES; ++m) left += (modes & M(m)) != 0;
  for (int m = 1; m < NMODES; ++m)
    if (modes & M(m)) fprintf(f, "%s%s", n++ == 0 ? "" : (--left == 1 ? " and " : ", "), mode_names[m]);
}

static int unknown_option(FILE *err, int mode, const char *arg) {
  fprintf(err, "bfbChem: error: unknown option '%s'; the options of %s are", arg, mode_names[mode]);
  for (size_t i = 0; i < NOPTIONS; ++i)
    if (options[i].modes & M(mode)) fprintf(err, " %s", options[i].name);
  fprintf(err, "\n");
  return BFBCLI_EUSAGE;
}

static int wrong_mode(FILE *err, const option_t *o) {
  fprintf(err, "bfbChem: error: %s is for ", o->name);
  print_modes(err, o->modes);
  fprintf(err, " only\n");
  return BFBCLI_EUSAGE;
}

/* A whole argument as a finite number: 0, -1 not a number, -2 not finite. An underflow
 * gives a tiny or zero value, which the range checks then judge. */
static int parse_number(const char *s, double *v) {
  char *end;
  errno = 0;
  const double x = strtod(s, &end);
  if (end == s || *end != '\0' || isnan(x)) return -1;
  if (isinf(x)) return -2;
  *v = x;
  return 0;
}

static int take_value(bfbcli_t *cli, const option_t *o, const char *v, FILE *err) {
  void *field = (char *)cli + o->offset;
  if (o->kind == OPT_NUMBER) {
    const int r = parse_number(v, field);
    if (r) return bfbcli_error(err, BFBCLI_EUSAGE, "%s: not a %snumber: '%s'; expected %s", o->name,
                               r == -2 ? "finite " : "", v, o->value);
  } else if (o->kind == OPT_PATH) {
    if (!*v) return bfbcli_error(err, BFBCLI_EUSAGE, "%s: empty path; expected %s", o->name, o->value);
    *(const char **)field = v;
  } else { /* OPT_COMPOSITION */
    cli->comp = v;
    cli->comp_opt = o->name;
    cli->mass = o->name[1] == 'Y';
  }
  return 0;
}

/* One option at argv[*i] (and its value, *i advanced past it). */
static int parse_option(bfbcli_t *cli, int argc, char **argv, int *i, FILE *err) {
  const char *a = argv[*i];
  const option_t *o = find_option(a);
  if (!o) return unknown_option(err, cli->mode, a);
  if (!(o->modes & M(cli->mode))) return wrong_mode(err, o);
  if (o->kind == OPT_HELP) {
    cli->help = 1;
    return 0;
  }
  const unsigned long bit = 1ul << (o - options);
  if (o->kind == OPT_COMPOSITION && cli->comp && strcmp(cli->comp_opt, a) != 0)
    return bfbcli_error(err, BFBCLI_EUSAGE, "give exactly one of -X and -Y (got both)");
  if (cli->given & bit) return bfbcli_error(err, BFBCLI_EUSAGE, "%s given twice; give it once", a);
  cli->given |= bit;
  if (o->kind == OPT_FLAG) {
    *(int *)((char *)cli + o->offset) = 1;
    return 0;
  }
  if (*i + 1 >= argc) return bfbcli_error(err, BFBCLI_EUSAGE, "option %s needs a value: %s", a, o->value);
  if (find_option(argv[*i + 1]))
    return bfbcli_error(err, BFBCLI_EUSAGE, "option %s needs a value (%s), not the option '%s'", a, o->value,
                        argv[*i + 1]);
  return take_value(cli, o, argv[++*i], err);
}

/* sutherland: the fit range as far as it is known without the data. */
static int check_fit_range(bfbcli_t *cli, FILE *err) {
  const int tmin_given = isfinite(cli->Tmin_K), tmax_given = isfinite(cli->Tmax_K);
  if (!tmin_given) cli->Tmin_K = SUTHERLAND_TMIN_K;
  if (!tmax_given) cli->Tmax_K = SUTHERLAND_TMAX_K;
  if (!(cli->Tmax_K - cli->Tmin_K >= SUTHERLAND_MIN_SPAN_K))
    return bfbcli_error(err, BFBCLI_EUSAGE,
                        "--Tmin %.15g K%s and --Tmax %.15g K%s: the fit range must be at least %g K wide "
                        "(Tmin + %g K <= Tmax)",
                        cli->Tmin_K, tmin_given ? "" : " (default)", cli->Tmax_K, tmax_given ? "" : " (default)",
                        SUTHERLAND_MIN_SPAN_K, SUTHERLAND_MIN_SPAN_K);
  return 0;
}

/* The options that must be given, their combinations, and the composition. */
static int check_options(bfbcli_t *cli, FILE *err) {
  if (cli->mode == BFBCLI_SUTHERLAND) return check_fit_range(cli, err);
  if (isnan(cli->T_K)) return bfbcli_error(err, BFBCLI_EUSAGE, "missing -T <K>: %s", find_option("-T")->value);
  if (isnan(cli->p_Pa)) return bfbcli_error(err, BFBCLI_EUSAGE, "missing -p <Pa>: %s", find_option("-p")->value);
  if (!cli->comp) return bfbcli_error(err, BFBCLI_EUSAGE, "missing -X or -Y composition: %s", find_option("-X")->value);
  if (cli->mode == BFBCLI_PFR && isnan(cli->W_over_F))
    return bfbcli_error(err, BFBCLI_EUSAGE, "pfr needs --W-over-F <kg_cat s/mol>: %s", find_option("--W-over-F")->value);
  if (cli->mode == BFBCLI_PFR && !(cli->W_over_F >= 0.0))
    return bfbcli_error(err, BFBCLI_EUSAGE, "--W-over-F %g: must be >= 0 (%s)", cli->W_over_F,
                        find_option("--W-over-F")->value);
  if (cli->foam && cli->json) return bfbcli_error(err, BFBCLI_EUSAGE, "give at most one of --json and --foam");
  char msg[BFBCHEM_MSG_LEN];
  if (bfbchem_parse_composition(cli->comp, cli->frac, msg, sizeof msg) != BFBCHEM_SUCCESS)
    return bfbcli_error(err, BFBCLI_EUSAGE, "%s: %s", cli->comp_opt, msg);
  return 0;
}

int bfbcli_parse(bfbcli_t *cli, int argc, char **argv, FILE *err) {
  memset(cli, 0, sizeof *cli);
  cli->T_K = cli->p_Pa = cli->W_over_F = cli->Tmin_K = cli->Tmax_K = NAN;
  cli->argc = argc;
  cli->argv = argv;
  if (argc < 2) {
    bfbcli_usage(err);
    return bfbcli_error(err, BFBCLI_EUSAGE, "missing the mode: one of equilibrium, rates, pfr, transport, sutherland");
  }
  if (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0) {
    cli->help = 1;
    return 0;
  }
  for (int m = 1; m < NMODES; ++m)
    if (strcmp(argv[1], mode_names[m]) == 0) cli->mode = m;
  if (!cli->mode) {
    bfbcli_usage(err);
    return bfbcli_error(err, BFBCLI_EUSAGE,
                        "unknown command '%s'; expected one of equilibrium, rates, pfr, transport, sutherland", argv[1]);
  }
  for (int i = 2; i < argc; ++i) {
    const int rc = parse_option(cli, argc, argv, &i, err);
    if (rc || cli->help) return rc;
  }
  return check_options(cli, err);
}

const char *bfbcli_mode_name(int mode) { return mode > 0 && mode < NMODES ? mode_names[mode] : "bfbChem"; }
