#define _POSIX_C_SOURCE 200809L
#include "gas.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int bfb_gas_parse_feed(const char *spec, double X[BFBCHEM_NSP], char *err, size_t errlen)
{
    char msg[256];
    if (bfbchem_parse_composition(spec, X, msg, sizeof msg) != BFBCHEM_SUCCESS) {
        snprintf(err, errlen, "-feed: %s", msg);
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
        snprintf(err, errlen, "-T0 %g K, -p %g Pa: gas properties of the -feed gas: %s", T_K, p_Pa, bfbchem_last_error(chem));
        bfbchem_free(chem);
        return -1;
    }
    *rho_kg_m3 = pr.rho_kg_m3;
    *mu_Pa_s = pr.mu_Pa_s;
    bfbchem_free(chem);
    return 0;
}
