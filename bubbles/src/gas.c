#define _POSIX_C_SOURCE 200809L
#include "gas.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void allowed_species(char *buf, size_t len)
{
    buf[0] = 0;
    for (int k = 0; k < BFBCHEM_NSP; k++) {
        size_t n = strlen(buf);
        snprintf(buf + n, len - n, "%s%s", k ? " " : "", bfbchem_species_name(k));
    }
}

static int parse_entry(const char *tok, double X[BFBCHEM_NSP], int seen[BFBCHEM_NSP], char *err, size_t errlen)
{
    char names[64];
    allowed_species(names, sizeof names);
    const char *eq = strchr(tok, '=');
    if (!eq || eq == tok) {
        snprintf(err, errlen, "-feed entry '%s': expected SPECIES=MOLE_FRACTION (species: %s)", tok, names);
        return -1;
    }
    char name[32];
    snprintf(name, sizeof name, "%.*s", (int)(eq - tok), tok);
    int k = bfbchem_species_index(name);
    if (k < 0) {
        snprintf(err, errlen, "-feed: unknown species '%s'; allowed (any case): %s", name, names);
        return -1;
    }
    if (seen[k]) {
        snprintf(err, errlen, "-feed: species %s given twice", bfbchem_species_name(k));
        return -1;
    }
    char *end;
    errno = 0;
    double x = strtod(eq + 1, &end);
    if (end == eq + 1 || *end || errno || !isfinite(x) || x < 0 || x > 1) {
        snprintf(err, errlen, "-feed: mole fraction of %s is '%s', not a number in [0, 1]", name, eq + 1);
        return -1;
    }
    seen[k] = 1;
    X[k] = x;
    return 0;
}

int bfb_gas_parse_feed(const char *spec, double X[BFBCHEM_NSP], char *err, size_t errlen)
{
    int seen[BFBCHEM_NSP] = {0}, n = 0;
    for (int k = 0; k < BFBCHEM_NSP; k++) X[k] = 0;
    char buf[1024];
    if (strlen(spec) >= sizeof buf) {
        snprintf(err, errlen, "-feed: longer than %zu characters", sizeof buf - 1);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", spec);
    char *save = NULL;
    for (char *tok = strtok_r(buf, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save), n++)
        if (parse_entry(tok, X, seen, err, errlen) < 0) return -1;
    if (n == 0) {
        snprintf(err, errlen, "-feed: no species given (e.g. CO=0.2,H2=0.6,Ar=0.2)");
        return -1;
    }
    double sum = 0;
    for (int k = 0; k < BFBCHEM_NSP; k++) sum += X[k];
    if (fabs(sum - 1) > 1e-6) {
        snprintf(err, errlen, "-feed: the mole fractions sum to %.9g, not 1 (tolerance 1e-6)", sum);
        return -1;
    }
    return 0;
}

void bfb_gas_format_feed(const double X[BFBCHEM_NSP], char *buf, size_t len)
{
    buf[0] = 0;
    for (int k = 0, first = 1; k < BFBCHEM_NSP; k++) {
        if (X[k] == 0) continue;
        size_t n = strlen(buf);
        snprintf(buf + n, len - n, "%s%s %.6g", first ? "" : ", ", bfbchem_species_name(k), X[k]);
        first = 0;
    }
}

int bfb_gas_props(double T_K, double p_Pa, const double X[BFBCHEM_NSP], double *rho_kg_m3,
                  double *mu_Pa_s, char *err, size_t errlen)
{
    bfbchem_t *chem = NULL;
    int rc = bfbchem_create(&chem, NULL, NULL, NULL);
    if (rc != BFBCHEM_SUCCESS) {
        snprintf(err, errlen, "libbfbchem (data in %s): %s", bfbchem_data_dir(), bfbchem_last_error(NULL));
        return -1;
    }
    bfbchem_props_t pr;
    rc = bfbchem_mixture_props(chem, T_K, p_Pa, X, &pr);
    if (rc != BFBCHEM_SUCCESS) {
        snprintf(err, errlen, "gas properties at T0 %g K, p %g Pa: %s", T_K, p_Pa, bfbchem_last_error(chem));
        bfbchem_free(chem);
        return -1;
    }
    *rho_kg_m3 = pr.rho_kg_m3;
    *mu_Pa_s = pr.mu_Pa_s;
    bfbchem_free(chem);
    return 0;
}
