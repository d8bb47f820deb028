/* libFuzzer target for the fix argument parsers (bfbFixArgs.h).
 * Input: a selector byte b, then the words, split at NUL bytes and blanks (empty words
 * kept: a quoted "" is one).  b % 4 picks the parser (bfb/exchange, contact/lsd,
 * heat/gran/bfb, nve/sphere/bfb in 3-D, or 2-D if (b / 48) % 2); ntypes = 1 + (b / 3) % 4, ranks = 1 + (b / 12) % 4, -seedtolerant if
 * (b / 48) % 2.  The harness asserts the contract: a status of the enum, an error
 * message that starts with the fix's name and fits its buffer (also a short one, where it
 * is cut), none on success; on success the values in their documented ranges; the same
 * result on a second parse.  Sanitizers catch reads and writes out of bounds and leaks. */
#include "bfbExchangeInputs.h"
#include "bfbFixArgs.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define MAX_WORDS 256

static void require(int condition)
{
    if (!condition) abort();
}

static void check_message(int status, const char *message, size_t size, const char *prefix)
{
    require(status >= BFB_ARGS_OK && status <= BFB_ARGS_NO_MEMORY);
    require(strlen(message) < size);
    if (status == BFB_ARGS_OK) require(message[0] == '\0');
    else if (size > strlen(prefix) + 1) require(strncmp(message, prefix, strlen(prefix)) == 0 && message[strlen(prefix)]);
}

static void exchange_ranges(const bfb_exchange_args *a, int ranks, int tolerant)
{
    require(a->momentum || a->heat);
    require(a->drag_coefficient >= 0.0 && isfinite(a->drag_coefficient));
    for (int k = 0; k < 3; ++k) {
        require(fabs(a->gas_velocity[k]) <= BFB_EXCHANGE_MAX_SPEED);
        require(isfinite(a->pressure_force[k]));
    }
    require(bfb_exchange_temperature_ok(a->gas_temperature));
    require(a->heat_transfer_coefficient >= 0.0 && isfinite(a->heat_transfer_coefficient));
    require(a->noise_variance >= 0.0 && isfinite(a->noise_variance));
    for (int k = 0; k < 3; ++k) require(isfinite(a->acceleration[k]) && (a->gravity || a->acceleration[k] == 0.0));
    if (a->gravity) require(a->momentum && !a->fixed_particles);
    if (a->noise_variance > 0.0) {
        require(a->momentum && !a->explicit_integrator && !a->fixed_particles);
        require(a->seed >= 1 && (long)a->seed + ranks - 1 <= 2147483646L);
        require(tolerant || (a->seed >= 10007 && bfb_is_prime(a->seed)));
    }
}

static void contact_ranges(const bfb_contact_lsd_args *a)
{
    require(a->kn > 0.0 && isfinite(a->kn) && a->kt > 0.0 && isfinite(a->kt));
    require(a->en > 0.0 && a->en <= 1.0 && a->et > 0.0 && a->et <= 1.0);
    require(a->mu >= 0.0 && isfinite(a->mu) && a->dt_fraction > 0.0 && isfinite(a->dt_fraction));
    for (int t = 1; t <= a->ntypes; ++t) {
        require(!(a->is_wall[t] && a->size_given[t]));
        if (a->size_given[t]) require(a->radius[t] > 0.0 && isfinite(a->radius[t]) && a->density[t] > 0.0);
    }
}

static void heat_ranges(const bfb_heat_gran_args *a)
{
    require(a->initial_temperature > 0.0 && isfinite(a->initial_temperature));
    require(a->every >= 1 && a->every <= 1000000000);
    require(a->lens > 0.0 && a->lens <= 10.0 && a->min_gap > 0.0 && a->min_gap <= 1.0);
    require(a->emissivity >= 0.0 && a->emissivity <= 1.0);
    require(memchr(a->gas_conductivity_atom, 0, BFB_ARGS_NAME_SIZE) && memchr(a->tenv_atom, 0, BFB_ARGS_NAME_SIZE));
    if (a->pgp) require(a->gas_conductivity_atom[0] || (a->gas_conductivity >= 0.0 && isfinite(a->gas_conductivity)));
    if (a->radiation && a->tenv_mode == BFB_ARGS_TENV_CONSTANT) require(a->tenv >= 0.0 && isfinite(a->tenv));
    if (a->radiation && a->tenv_mode == BFB_ARGS_TENV_ATOM) require(a->tenv_atom[0] != '\0');
}

static void nve_ranges(const bfb_nve_sphere_args *a, int dimension)
{
    for (int k = 0; k < 3; ++k) require(isfinite(a->acceleration[k]));
    if (!a->gravity) require(a->acceleration[0] == 0.0 && a->acceleration[1] == 0.0 && a->acceleration[2] == 0.0);
    if (dimension == 2) require(a->acceleration[2] == 0.0);
}

/* One parse into out with a message buffer of exactly size bytes (NULL for 0). */
static int parse(int which, int n, const char *const *w, int ntypes, int ranks, int tolerant, void *out, size_t size,
                 char *copy)
{
    char *message = size ? malloc(size) : NULL;
    int status;
    if (which == 0) status = bfb_exchange_args_parse(n, w, ranks, tolerant, out, message, size);
    else if (which == 1) status = bfb_contact_lsd_args_parse(n, w, ntypes, out, message, size);
    else if (which == 2) status = bfb_heat_gran_args_parse(n, w, out, message, size);
    else status = bfb_nve_sphere_args_parse(n, w, tolerant ? 2 : 3, out, message, size);
    static const char *const prefix[4] = {"fix bfb/exchange: ", "fix contact/lsd: ", "fix heat/gran/bfb: ",
                                          "fix nve/sphere/bfb: "};
    if (message) check_message(status, message, size, prefix[which]);
    if (copy && message) strcpy(copy, message);
    free(message);
    return status;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    const int b = data[0], which = b % 4, ntypes = 1 + (b / 3) % 4, ranks = 1 + (b / 12) % 4, tolerant = (b / 48) % 2;
    char *text = malloc(size); /* the words, each NUL-terminated */
    memcpy(text, data + 1, size - 1);
    text[size - 1] = '\0';
    const char *w[MAX_WORDS];
    int n = 0;
    w[n++] = text;
    for (size_t k = 0; k + 1 < size && n < MAX_WORDS; ++k)
        if (text[k] == '\0' || text[k] == ' ') {
            text[k] = '\0';
            w[n++] = text + k + 1;
        }
    if (size == 1) n = 0;

    union {
        bfb_exchange_args e;
        bfb_contact_lsd_args c;
        bfb_heat_gran_args h;
        bfb_nve_sphere_args v;
    } first, second;
    char message[BFB_ARGS_MESSAGE_SIZE], again[BFB_ARGS_MESSAGE_SIZE];
    const int status = parse(which, n, w, ntypes, ranks, tolerant, &first, sizeof message, message);
    /* the same words again: the same result, and with a short buffer the message only cut */
    const size_t short_size = (size_t)(b % 23);
    const int status2 = parse(which, n, w, ntypes, ranks, tolerant, &second, short_size, NULL);
    require(status == status2);
    if (which == 1) bfb_contact_lsd_args_free(&second.c);
    parse(which, n, w, ntypes, ranks, tolerant, &second, sizeof again, again);
    require(!strcmp(message, again));
    if (which == 0) {
        require(!memcmp(&first.e, &second.e, sizeof first.e));
        if (status == BFB_ARGS_OK) exchange_ranges(&first.e, ranks, tolerant);
    } else if (which == 1) {
        if (status == BFB_ARGS_OK) {
            contact_ranges(&first.c);
            require(first.c.kn == second.c.kn && first.c.kt == second.c.kt && first.c.et == second.c.et);
            require(!memcmp(first.c.is_wall, second.c.is_wall, (size_t)ntypes + 1));
        }
        bfb_contact_lsd_args_free(&first.c);
        bfb_contact_lsd_args_free(&second.c);
    } else if (which == 2) {
        require(!memcmp(&first.h, &second.h, sizeof first.h));
        if (status == BFB_ARGS_OK) heat_ranges(&first.h);
    } else {
        require(!memcmp(&first.v, &second.v, sizeof first.v));
        if (status == BFB_ARGS_OK) nve_ranges(&first.v, tolerant ? 2 : 3);
    }
    free(text);
    return 0;
}
