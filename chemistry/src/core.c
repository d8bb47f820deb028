/* Object life cycle, error reporting, species and composition helpers, parameters. */
#include "bfbchem_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#ifndef BFBCHEM_DEFAULT_DATA_DIR
#define BFBCHEM_DEFAULT_DATA_DIR "."
#endif

static const char *species_names[BFBCHEM_NSP] = {"CO", "H2", "CH4", "H2O", "CO2", "Ar"};

/* The message of the last failed bfbchem_create (no object exists to hold it). Not
 * thread-safe by design: creation happens once, at start-up. */
static char *create_errmsg;

/* Stands for a message that could not be allocated (never freed). */
static char oom_errmsg[] = "out of memory while formatting the error message";

/* Messages are allocated at the length they need: a path of any length, and the reason
 * after it, reach the caller whole. */
static void free_message(char **slot) {
  if (*slot != oom_errmsg) free(*slot);
  *slot = NULL;
}

static void store_message(char **slot, char *msg) {
  free_message(slot);
  *slot = msg ? msg : oom_errmsg;
}

void bfb_set_create_error(bfbchem_t *chem) {
  free_message(&create_errmsg);
  create_errmsg = chem->errmsg;
  chem->errmsg = NULL;
}

int bfb_fail(bfbchem_t *chem, int code, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  char *msg = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (msg) {
    va_start(ap, fmt);
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    va_end(ap);
  }
  store_message(chem ? &chem->errmsg : &create_errmsg, msg);
  return code;
}

const char *bfbchem_strerror(int code) {
  switch (code) {
  case BFBCHEM_SUCCESS: return "success";
  case BFBCHEM_ENOMEM: return "out of memory";
  case BFBCHEM_EIO: return "cannot read data file";
  case BFBCHEM_EPARSE: return "malformed data file";
  case BFBCHEM_EDATA: return "required data missing";
  case BFBCHEM_EARG: return "invalid argument";
  case BFBCHEM_ERANGE: return "temperature or pressure out of the data range";
  case BFBCHEM_ECOMP: return "invalid composition";
  case BFBCHEM_ESPECIES: return "unknown species";
  case BFBCHEM_ECONV: return "iteration did not converge";
  case BFBCHEM_EMAXSTEPS: return "integrator step limit exceeded";
  case BFBCHEM_ECVODE: return "CVODE failure";
  case BFBCHEM_ENOBACKEND: return "integrator backend not available";
  default: return "unknown error code";
  }
}

const char *bfbchem_last_error(const bfbchem_t *chem) {
  const char *msg = chem ? chem->errmsg : create_errmsg;
  return msg ? msg : "";
}

const char *bfbchem_data_dir(void) {
  const char *env = getenv("BFBCHEM_DATA_DIR");
  return (env && *env) ? env : BFBCHEM_DEFAULT_DATA_DIR;
}

const char *bfbchem_species_name(int k) {
  return (k >= 0 && k < BFBCHEM_NSP) ? species_names[k] : NULL;
}

int bfbchem_species_index(const char *name) {
  if (!name) return BFBCHEM_ESPECIES;
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    if (strcasecmp(name, species_names[k]) == 0) return k;
  return BFBCHEM_ESPECIES;
}

/* An entry (or its value) quoted in a message: whole up to 48 characters, else its first 40
 * and its length, so that any message of bfbchem_parse_composition fits BFBCHEM_MSG_LEN. */
#define QUOTE_LEN 96 /* 40 characters, the marks and a 20-digit length */
static void quote(const char *s, char q[QUOTE_LEN]) {
  const size_t n = strlen(s);
  if (n <= 48)
    snprintf(q, QUOTE_LEN, "'%s'", s);
  else
    snprintf(q, QUOTE_LEN, "'%.40s...' (%zu characters)", s, n);
}

static int composition_entry(char *tok, double x[BFBCHEM_NSP], int seen[BFBCHEM_NSP], char *msg,
                             size_t msg_len) {
  char known[64] = "", q[QUOTE_LEN];
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s", k ? " " : "", species_names[k]);
  char *eq = strchr(tok, '=');
  if (!eq || eq == tok) {
    quote(tok, q);
    snprintf(msg, msg_len, "composition entry %s is not SPECIES=VALUE (species: %s)", q, known);
    return BFBCHEM_EARG;
  }
  *eq = '\0';
  const int k = bfbchem_species_index(tok);
  if (k < 0) {
    quote(tok, q);
    snprintf(msg, msg_len, "unknown species %s; allowed (any case): %s", q, known);
    return BFBCHEM_EARG;
  }
  if (seen[k]) {
    snprintf(msg, msg_len, "species '%s' given twice", species_names[k]);
    return BFBCHEM_EARG;
  }
  char *end;
  errno = 0;
  const double v = strtod(eq + 1, &end);
  quote(eq + 1, q);
  if (end != eq + 1 && !*end && !errno && v < 0.0) {
    snprintf(msg, msg_len, "fraction of %s is negative: %g; allowed: [0, 1]", species_names[k], v);
    return BFBCHEM_EARG;
  }
  if (end == eq + 1 || *end || errno || !isfinite(v) || v > 1.0) {
    snprintf(msg, msg_len, "fraction of %s is %s, not a number in [0, 1]", species_names[k], q);
    return BFBCHEM_EARG;
  }
  seen[k] = 1;
  x[k] = v;
  return BFBCHEM_SUCCESS;
}

int bfbchem_parse_composition(const char *text, double x[BFBCHEM_NSP], char *msg, size_t msg_len) {
  if (!text || !x || !msg || msg_len == 0) return BFBCHEM_EARG;
  for (int k = 0; k < BFBCHEM_NSP; ++k) x[k] = 0.0;
  char *buf = malloc(strlen(text) + 1);
  if (!buf) {
    snprintf(msg, msg_len, "out of memory");
    return BFBCHEM_ENOMEM;
  }
  strcpy(buf, text);
  int seen[BFBCHEM_NSP] = {0}, n = 0, rc = BFBCHEM_SUCCESS;
  char *save = NULL;
  for (char *tok = strtok_r(buf, ", \t", &save); tok && rc == BFBCHEM_SUCCESS;
       tok = strtok_r(NULL, ", \t", &save), ++n)
    rc = composition_entry(tok, x, seen, msg, msg_len);
  free(buf);
  if (rc != BFBCHEM_SUCCESS) return rc;
  if (n == 0) {
    snprintf(msg, msg_len, "no species given (e.g. CO=0.2,H2=0.6,Ar=0.2)");
    return BFBCHEM_EARG;
  }
  double sum = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) sum += x[k];
  if (fabs(sum - 1.0) > 1e-6) {
    snprintf(msg, msg_len, "fractions sum to %.9g, not 1 (tolerance 1e-6)", sum);
    return BFBCHEM_EARG;
  }
  return BFBCHEM_SUCCESS;
}

/* The data file the last failed bfbchem_create could not read (-1: none of them). */
static int create_failed_file = -1;

int bfbchem_create_failed_file(void) { return create_failed_file; }

int bfbchem_create(bfbchem_t **out, const char *therm_path, const char *tran_path,
                   const char *mech_path) {
  create_failed_file = -1;
  if (!out) return bfb_fail(NULL, BFBCHEM_EARG, "bfbchem_create: out is NULL");
  *out = NULL;
  bfbchem_t *c = calloc(1, sizeof *c);
  if (!c) return bfb_fail(NULL, BFBCHEM_ENOMEM, "bfbchem_create: out of memory");
  /* The shipped files of the data folder for the paths not given, at any length. */
  char *shipped[3] = {NULL, NULL, NULL};
  const char **path[3] = {&therm_path, &tran_path, &mech_path};
  static const char *const file_name[3] = {"therm.dat", "tran.dat", "methanation.mech"};
  const char *dir = bfbchem_data_dir();
  int rc = BFBCHEM_SUCCESS;
  for (int i = 0; i < 3 && rc == BFBCHEM_SUCCESS; ++i) {
    if (*path[i]) continue;
    size_t n = strlen(dir) + strlen(file_name[i]) + 2;
    if (!(shipped[i] = malloc(n))) {
      rc = bfb_fail(c, BFBCHEM_ENOMEM, "bfbchem_create: out of memory");
      break;
    }
    snprintf(shipped[i], n, "%s/%s", dir, file_name[i]);
    *path[i] = shipped[i];
  }
  if (rc == BFBCHEM_SUCCESS && (rc = bfb_read_therm(c, therm_path)) != BFBCHEM_SUCCESS) create_failed_file = 0;
  if (rc == BFBCHEM_SUCCESS && (rc = bfb_read_tran(c, tran_path)) != BFBCHEM_SUCCESS) create_failed_file = 1;
  if (rc == BFBCHEM_SUCCESS) bfb_transport_prepare(c);
  if (rc == BFBCHEM_SUCCESS && (rc = bfb_read_mech(c, mech_path)) != BFBCHEM_SUCCESS) create_failed_file = 2;
  for (int i = 0; i < 3; ++i) free(shipped[i]);
  if (rc != BFBCHEM_SUCCESS) {
    bfb_set_create_error(c);
    free(c);
    return rc;
  }
  c->backend = BFBCHEM_ROSENBROCK;
  c->rtol = 1e-6;
  c->atol = 1e-12;
  c->max_steps = 100000;
  *out = c;
  return BFBCHEM_SUCCESS;
}

void bfbchem_free(bfbchem_t *chem) {
  if (!chem) return;
  free_message(&chem->errmsg);
  bfb_cvode_free(chem);
  free(chem);
}

double bfbchem_molar_mass(const bfbchem_t *chem, int k) {
  return (chem && k >= 0 && k < BFBCHEM_NSP) ? chem->M[k] : NAN;
}

void bfbchem_T_range(const bfbchem_t *chem, double *Tmin_K, double *Tmax_K) {
  if (Tmin_K) *Tmin_K = chem->Tmin;
  if (Tmax_K) *Tmax_K = chem->Tmax;
}

/* Ideal gas with the kinetics of a low-pressure catalytic reactor: 1 mbar .. 100 bar. */
void bfbchem_p_range(double *pmin_Pa, double *pmax_Pa) {
  if (pmin_Pa) *pmin_Pa = 1.0e2;
  if (pmax_Pa) *pmax_Pa = 1.0e7;
}

int bfbchem_check_Tp(bfbchem_t *chem, double T_K, double p_Pa) {
  if (!chem) return BFBCHEM_EARG;
  double pmin, pmax;
  bfbchem_p_range(&pmin, &pmax);
  if (!isfinite(T_K) || T_K < chem->Tmin || T_K > chem->Tmax)
    return bfb_fail(chem, BFBCHEM_ERANGE, "temperature %g K outside the thermo data range [%g, %g] K", T_K, chem->Tmin, chem->Tmax);
  if (!isfinite(p_Pa) || p_Pa < pmin || p_Pa > pmax)
    return bfb_fail(chem, BFBCHEM_ERANGE, "pressure %g Pa outside the accepted range [%g, %g] Pa", p_Pa, pmin, pmax);
  return BFBCHEM_SUCCESS;
}

int bfbchem_check_fractions(bfbchem_t *chem, const double f[BFBCHEM_NSP]) {
  if (!f) return bfb_fail(chem, BFBCHEM_EARG, "composition is NULL");
  double s = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    if (!isfinite(f[k])) return bfb_fail(chem, BFBCHEM_ECOMP, "fraction of %s is not finite", species_names[k]);
    if (f[k] < 0.0) return bfb_fail(chem, BFBCHEM_ECOMP, "fraction of %s is negative (%g)", species_names[k], f[k]);
    s += f[k];
  }
  if (fabs(s - 1.0) > 1e-6) return bfb_fail(chem, BFBCHEM_ECOMP, "fractions sum to %.9g, not 1 (tolerance 1e-6)", s);
  return BFBCHEM_SUCCESS;
}

int bfbchem_X_to_Y(const bfbchem_t *chem, const double X[BFBCHEM_NSP], double Y[BFBCHEM_NSP]) {
  double M = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) M += X[k] * chem->M[k];
  if (!(M > 0.0)) return BFBCHEM_ECOMP;
  for (int k = 0; k < BFBCHEM_NSP; ++k) Y[k] = X[k] * chem->M[k] / M;
  return BFBCHEM_SUCCESS;
}

int bfbchem_Y_to_X(const bfbchem_t *chem, const double Y[BFBCHEM_NSP], double X[BFBCHEM_NSP]) {
  double n = 0.0;
  for (int k = 0; k < BFBCHEM_NSP; ++k) n += Y[k] / chem->M[k];
  if (!(n > 0.0)) return BFBCHEM_ECOMP;
  for (int k = 0; k < BFBCHEM_NSP; ++k) X[k] = Y[k] / chem->M[k] / n;
  return BFBCHEM_SUCCESS;
}

void bfbchem_element_mass_fractions(const bfbchem_t *chem, const double Y[BFBCHEM_NSP],
                                    double Z[BFBCHEM_NEL]) {
  static const double am[BFBCHEM_NEL] = {12.011e-3, 1.008e-3, 15.999e-3, 39.948e-3};
  for (int e = 0; e < BFBCHEM_NEL; ++e) {
    Z[e] = 0.0;
    for (int k = 0; k < BFBCHEM_NSP; ++k) Z[e] += Y[k] / chem->M[k] * chem->elem[k][e] * am[e];
  }
}

/* ---- parameters by keyword ---------------------------------------------- */
const char *bfb_mf_key(int i);

static int param_slot(const bfbchem_t *c, const char *name, double **slot) {
  bfbchem_t *m = (bfbchem_t *)c;
  if (strcmp(name, "T_ref") == 0) { *slot = &m->T_ref; return 0; }
  if (strcmp(name, "p_eps") == 0) { *slot = &m->p_eps_bar; return 0; }
  for (int i = 0; i < MF_N; ++i) {
    const char *k = bfb_mf_key(i);
    size_t n = strlen(k);
    if (strncmp(name, k, n) == 0 && name[n] == '.' && name[n + 1] && !name[n + 2]) {
      if (name[n + 1] == 'A') { *slot = &m->A[i]; return 0; }
      if (name[n + 1] == 'E') { *slot = &m->E[i]; return 0; }
    }
  }
  return -1;
}

int bfbchem_get_param(const bfbchem_t *chem, const char *name, double *value) {
  double *s;
  if (!chem || !name || !value || param_slot(chem, name, &s) != 0) return BFBCHEM_EARG;
  *value = *s;
  return BFBCHEM_SUCCESS;
}

int bfbchem_set_param(bfbchem_t *chem, const char *name, double value) {
  double *s;
  if (!chem || !name) return BFBCHEM_EARG;
  if (param_slot(chem, name, &s) != 0) return bfb_fail(chem, BFBCHEM_EARG, "unknown parameter '%s'", name);
  if (!isfinite(value)) return bfb_fail(chem, BFBCHEM_EARG, "parameter '%s': value not finite", name);
  if ((s == &chem->T_ref || s == &chem->p_eps_bar || name[strlen(name) - 1] == 'A') && !(value > 0.0))
    return bfb_fail(chem, BFBCHEM_EARG, "parameter '%s' must be > 0", name);
  *s = value;
  return BFBCHEM_SUCCESS;
}

int bfbchem_set_backend(bfbchem_t *chem, bfbchem_backend_t backend) {
  if (!chem) return BFBCHEM_EARG;
  if (backend == BFBCHEM_CVODE && !bfbchem_cvode_available())
    return bfb_fail(chem, BFBCHEM_ENOBACKEND, "libbfbchem was built without CVODE");
  if (backend != BFBCHEM_ROSENBROCK && backend != BFBCHEM_CVODE)
    return bfb_fail(chem, BFBCHEM_EARG, "unknown backend %d", (int)backend);
  chem->backend = backend;
  return BFBCHEM_SUCCESS;
}

bfbchem_backend_t bfbchem_get_backend(const bfbchem_t *chem) { return chem->backend; }

int bfbchem_set_rosenbrock(bfbchem_t *chem, bfbchem_rosenbrock_t method) {
  if (!chem) return BFBCHEM_EARG;
  if (method != BFBCHEM_RODAS4 && method != BFBCHEM_RODAS3)
    return bfb_fail(chem, BFBCHEM_EARG, "unknown Rosenbrock method %d", (int)method);
  chem->ros_method = method;
  return BFBCHEM_SUCCESS;
}

int bfbchem_set_tolerances(bfbchem_t *chem, double rtol, double atol) {
  if (!chem) return BFBCHEM_EARG;
  if (!(rtol > 0.0 && rtol < 1.0) || !(atol > 0.0 && atol < 1.0))
    return bfb_fail(chem, BFBCHEM_EARG, "tolerances must lie in (0, 1): rtol=%g atol=%g", rtol, atol);
  chem->rtol = rtol;
  chem->atol = atol;
  return BFBCHEM_SUCCESS;
}

int bfbchem_set_max_steps(bfbchem_t *chem, long max_steps) {
  if (!chem || max_steps < 1) return BFBCHEM_EARG;
  chem->max_steps = max_steps;
  return BFBCHEM_SUCCESS;
}
