/* Unit tests of the fix argument parsers (bfbFixArgs.h). */
#include "bfbCheck.h"
#include "bfbFixArgs.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define MAX_WORDS 32

/* The words of a line, split at blanks, into storage; returns their count. */
static int split(const char *line, char *storage, size_t size, const char *words[MAX_WORDS])
{
    snprintf(storage, size, "%s", line);
    int n = 0;
    for (char *w = strtok(storage, " "); w && n < MAX_WORDS; w = strtok(NULL, " ")) words[n++] = w;
    return n;
}

static char message[BFB_ARGS_MESSAGE_SIZE];

static int exchange(const char *line, int ranks, int tolerant, bfb_exchange_args *a)
{
    char storage[512];
    const char *w[MAX_WORDS];
    const int n = split(line, storage, sizeof storage, w);
    return bfb_exchange_args_parse(n, w, ranks, tolerant, a, message, sizeof message);
}

static int contact(const char *line, int ntypes, bfb_contact_lsd_args *a)
{
    char storage[512];
    const char *w[MAX_WORDS];
    const int n = split(line, storage, sizeof storage, w);
    return bfb_contact_lsd_args_parse(n, w, ntypes, a, message, sizeof message);
}

static int heat(const char *line, bfb_heat_gran_args *a)
{
    char storage[512];
    const char *w[MAX_WORDS];
    const int n = split(line, storage, sizeof storage, w);
    return bfb_heat_gran_args_parse(n, w, a, message, sizeof message);
}

static int nve(const char *line, int dimension, bfb_nve_sphere_args *a)
{
    char storage[512];
    const char *w[MAX_WORDS];
    const int n = split(line, storage, sizeof storage, w);
    return bfb_nve_sphere_args_parse(n, w, dimension, a, message, sizeof message);
}

/* The message holds every one of the words (NULL-terminated). */
static int says(const char *prefix, const char *a, const char *b)
{
    return strncmp(message, prefix, strlen(prefix)) == 0 && (!a || strstr(message, a)) && (!b || strstr(message, b));
}

static void seeds(void)
{
    int s = 0;
    BFB_CHECK(bfb_is_prime(2) && bfb_is_prime(3) && bfb_is_prime(10007) && bfb_is_prime(2147483647L));
    BFB_CHECK(!bfb_is_prime(1) && !bfb_is_prime(9) && !bfb_is_prime(10001) && !bfb_is_prime(2147483645L));
    BFB_CHECK(!bfb_is_prime(25) && !bfb_is_prime(49) && !bfb_is_prime(10007L * 10009L));
    /* LIGGGHTS's rule: prime >= 10000, and rank r's seed + r below the modulus 2^31 - 1 */
    BFB_CHECK(bfb_park_seed_valid("10007", 1, 0, &s) && s == 10007);
    BFB_CHECK(bfb_park_seed_valid("8675309", 2, 0, &s) && s == 8675309);
    BFB_CHECK(!bfb_park_seed_valid("9973", 1, 0, &s));  /* prime below 10000 */
    BFB_CHECK(!bfb_park_seed_valid("12345", 1, 0, &s)); /* not prime */
    BFB_CHECK(!bfb_park_seed_valid("2147483647", 1, 0, &s)); /* the modulus: gaussian() hangs */
    BFB_CHECK(bfb_park_seed_valid("2147483629", 18, 0, &s));  /* largest prime below it: 17 + it = 2^31 - 2 */
    BFB_CHECK(!bfb_park_seed_valid("2147483629", 19, 0, &s));
    BFB_CHECK(!bfb_park_seed_valid("", 1, 0, &s) && !bfb_park_seed_valid("+10007", 1, 0, &s));
    BFB_CHECK(!bfb_park_seed_valid("10007x", 1, 0, &s) && !bfb_park_seed_valid(" 10007", 1, 0, &s));
    BFB_CHECK(!bfb_park_seed_valid("-10007", 1, 0, &s) && !bfb_park_seed_valid("99999999999999999999", 1, 0, &s));
    /* -seedtolerant: any whole number > 0 that stays below the modulus on every rank */
    BFB_CHECK(bfb_park_seed_valid("12345", 1, 1, &s) && s == 12345 && bfb_park_seed_valid("1", 4, 1, &s));
    BFB_CHECK(!bfb_park_seed_valid("0", 1, 1, &s) && !bfb_park_seed_valid("2147483646", 2, 1, &s));
    char rule[96];
    bfb_park_seed_rule(2, 0, rule, sizeof rule);
    BFB_CHECK(!strcmp(rule, "a prime number in 10007..2147483645"));
}

static void exchange_parser(void)
{
    bfb_exchange_args a;
    BFB_CHECK(exchange("", 1, 0, &a) == BFB_ARGS_OK && a.momentum && !a.heat && !a.explicit_integrator);
    BFB_CHECK(a.drag_coefficient == 0.0 && a.noise_variance == 0.0 && a.seed == 0 && !a.fixed_particles);
    BFB_CHECK(exchange("momentum yes heat yes integrator explicit drag_coefficient 2.5e-5 gas_velocity 0.1 0.2 "
                       "-0.05 pressure_force 1 2 3 gas_temperature 673 hA 1e-3", 1, 0, &a) == BFB_ARGS_OK);
    BFB_CHECK(a.heat && a.explicit_integrator && a.drag_coefficient == 2.5e-5 && a.gas_velocity[2] == -0.05);
    BFB_CHECK(a.pressure_force[1] == 2.0 && a.gas_temperature == 673.0 && a.heat_transfer_coefficient == 1e-3);
    BFB_CHECK(exchange("noise 1e-4 8675309", 2, 0, &a) == BFB_ARGS_OK && a.seed == 8675309);
    BFB_CHECK(exchange("particles fixed heat yes", 1, 0, &a) == BFB_ARGS_OK && a.fixed_particles);
    BFB_CHECK(exchange("drag_coefficient 1 drag_coefficient 2", 1, 0, &a) == BFB_ARGS_OK && a.drag_coefficient == 2);

    BFB_CHECK(exchange("pressure 1", 1, 0, &a) == BFB_ARGS_UNKNOWN_KEYWORD);
    BFB_CHECK(says("fix bfb/exchange: unknown keyword 'pressure'; allowed: ", "pressure_force", "noise particles"));
    BFB_CHECK(exchange("drag_coefficient -1", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix bfb/exchange: ", "keyword 'drag_coefficient' needs a non-negative number", "got '-1'"));
    BFB_CHECK(exchange("drag_coefficient nan", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(exchange("drag_coefficient inf", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(exchange("drag_coefficient 1x", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(exchange("drag_coefficient", 1, 0, &a) == BFB_ARGS_MISSING_VALUE);
    BFB_CHECK(says("fix bfb/exchange: ", "keyword 'drag_coefficient' needs 1 value(s)", NULL));
    BFB_CHECK(exchange("gas_velocity 0.1 0.2", 1, 0, &a) == BFB_ARGS_MISSING_VALUE);
    BFB_CHECK(says("fix bfb/exchange: ", "keyword 'gas_velocity' needs 3 value(s)", "ux uy uz"));
    BFB_CHECK(exchange("gas_velocity 0 3e8 0", 1, 0, &a) == BFB_ARGS_BAD_VALUE && says("fix", "gas_velocity", "m/s"));
    BFB_CHECK(exchange("gas_temperature 2e6", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(exchange("integrator euler", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix bfb/exchange: ", "keyword 'integrator' takes 'exact' or 'explicit'", "got 'euler'"));
    BFB_CHECK(exchange("heat maybe", 1, 0, &a) == BFB_ARGS_BAD_VALUE && says("fix", "'heat'", "'yes' or 'no'"));
    BFB_CHECK(exchange("particles held", 1, 0, &a) == BFB_ARGS_BAD_VALUE && says("fix", "'moving' or 'fixed'", NULL));
    BFB_CHECK(exchange("momentum no", 1, 0, &a) == BFB_ARGS_CONFLICT && says("fix", "'momentum'", "'heat'"));
    BFB_CHECK(exchange("noise 1e-4 8675309 integrator explicit", 1, 0, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(exchange("noise 1e-4 8675309 momentum no heat yes", 1, 0, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(exchange("noise 1e-4 8675309 particles fixed", 1, 0, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(exchange("noise 0 8675309 particles fixed", 1, 0, &a) == BFB_ARGS_OK); /* no noise */
    BFB_CHECK(exchange("noise 1e-4 12345", 1, 0, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix bfb/exchange: keyword 'noise' needs a seed that is a prime number in 10007..2147483646",
                   "got '12345'", NULL));
    BFB_CHECK(exchange("noise 1e-4 12345", 1, 1, &a) == BFB_ARGS_OK && a.seed == 12345);
    BFB_CHECK(exchange("noise 1e-4", 1, 0, &a) == BFB_ARGS_MISSING_VALUE && says("fix", "'noise' needs 2", "seed"));
    /* a long word is cut in the message */
    BFB_CHECK(exchange("drag_coefficient 1234567890123456789012345678901234567890123456789012345678901234567890x", 1, 0,
                       &a) == BFB_ARGS_BAD_VALUE && strstr(message, "...'") && strlen(message) < 200);
}

static void contact_parser(void)
{
    bfb_contact_lsd_args a;
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3", 2, &a) == BFB_ARGS_OK);
    BFB_CHECK(a.kn == 1000 && a.en == 0.9 && a.et == 0.9 && a.mu == 0.3 && a.dt_fraction == 50.0);
    BFB_CHECK_CLOSE(a.kt, 1000.0 * 2.0 / 7.0, 1e-15);
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 et 0.5 mu 0 kt 300 dt_fraction 20 type 1 radius 6.25e-5 density 1680 "
                      "wall_type 2", 2, &a) == BFB_ARGS_OK);
    BFB_CHECK(a.kt == 300 && a.et == 0.5 && a.mu == 0 && a.dt_fraction == 20 && a.size_given[1] && !a.size_given[2]);
    BFB_CHECK(a.radius[1] == 6.25e-5 && a.density[1] == 1680 && a.is_wall[2] && !a.is_wall[1]);
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 kt_ratio 0.5", 1, &a) == BFB_ARGS_OK && a.kt == 500.0);
    bfb_contact_lsd_args_free(&a);

    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 restitution 0.9", 1, &a) == BFB_ARGS_UNKNOWN_KEYWORD);
    BFB_CHECK(says("fix contact/lsd: unknown keyword 'restitution'; allowed: kn", "wall_type", NULL));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("en 0.9 mu 0.3", 1, &a) == BFB_ARGS_MISSING_KEYWORD && says("fix", "'kn'", "required"));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 1.5 mu 0.3", 1, &a) == BFB_ARGS_BAD_VALUE && says("fix", "'en'", "(0, 1]"));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 0 en 0.9 mu 0.3", 1, &a) == BFB_ARGS_BAD_VALUE && says("fix", "'kn'", "positive"));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 kt 1 kt_ratio 0.3", 1, &a) == BFB_ARGS_CONFLICT);
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 type 3 radius 1e-4 density 1000", 2, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix contact/lsd: ", "keyword 'type' needs an atom type 1..2", "got '3'"));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 type 1 diameter 1e-4 density 1000", 2, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix contact/lsd: ", "'type <t> radius <m> density <kg/m3>'", NULL));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 type 1 radius 1e-4", 2, &a) == BFB_ARGS_MISSING_VALUE);
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3 wall_type 1 type 1 radius 1e-4 density 1e3", 2, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(says("fix contact/lsd: atom type 1 is given both 'wall_type 1'", NULL, NULL));
    bfb_contact_lsd_args_free(&a);
    BFB_CHECK(contact("kn 1000 en 0.9 mu 0.3", 0, &a) == BFB_ARGS_BAD_VALUE && says("fix", "create_box", NULL));
    bfb_contact_lsd_args_free(&a);
}

static void heat_parser(void)
{
    bfb_heat_gran_args a;
    BFB_CHECK(heat("initial_temperature 300", &a) == BFB_ARGS_OK);
    BFB_CHECK(a.initial_temperature == 300 && !a.conduction && !a.pgp && !a.radiation && a.every == 1);
    BFB_CHECK(a.lens == 0.2 && a.min_gap == 1e-4 && a.emissivity == 0.7 && a.exact_pair && a.pgp_table && a.simd);
    BFB_CHECK(heat("initial_temperature 673 conduction yes contact_radius liggghts pgp yes gas_conductivity atom "
                   "bfbGasConductivity lens 0.1 min_gap 1e-3 radiation yes emissivity 0.5 tenv atom bfbTenv every 10 "
                   "integration euler q_gp yes pgp_table no simd no", &a) == BFB_ARGS_OK);
    BFB_CHECK(a.conduction && a.contact_radius == BFB_ARGS_CONTACT_RADIUS_LIGGGHTS && a.pgp && a.radiation);
    BFB_CHECK(!strcmp(a.gas_conductivity_atom, "bfbGasConductivity") && a.lens == 0.1 && a.min_gap == 1e-3);
    BFB_CHECK(a.tenv_mode == BFB_ARGS_TENV_ATOM && !strcmp(a.tenv_atom, "bfbTenv") && a.every == 10);
    BFB_CHECK(!a.exact_pair && a.record_gas_flux && !a.pgp_table && !a.simd && a.emissivity == 0.5);
    BFB_CHECK(heat("initial_temperature 300 radiation yes tenv mean", &a) == BFB_ARGS_OK && a.tenv_mode == BFB_ARGS_TENV_MEAN);
    BFB_CHECK(heat("initial_temperature 300 pgp yes gas_conductivity 0.1", &a) == BFB_ARGS_OK);
    BFB_CHECK(a.gas_conductivity == 0.1 && a.gas_conductivity_atom[0] == '\0');

    BFB_CHECK(heat("conduction yes", &a) == BFB_ARGS_MISSING_KEYWORD && says("fix heat/gran/bfb: ", "initial_temperature", NULL));
    BFB_CHECK(heat("initial_temperature 0", &a) == BFB_ARGS_BAD_VALUE && says("fix", "(0, inf)", NULL));
    BFB_CHECK(heat("initial_temperature 300 restitution 0.9", &a) == BFB_ARGS_UNKNOWN_KEYWORD);
    BFB_CHECK(says("fix heat/gran/bfb: unknown keyword 'restitution'; allowed: ", "simd", NULL));
    BFB_CHECK(heat("initial_temperature 300 pgp yes", &a) == BFB_ARGS_MISSING_KEYWORD && says("fix", "gas_conductivity", NULL));
    BFB_CHECK(heat("initial_temperature 300 pgp yes gas_conductivity -0.1", &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(heat("initial_temperature 300 pgp yes gas_conductivity atom", &a) == BFB_ARGS_MISSING_VALUE);
    BFB_CHECK(heat("initial_temperature 300 radiation yes", &a) == BFB_ARGS_MISSING_KEYWORD && says("fix", "tenv", NULL));
    BFB_CHECK(heat("initial_temperature 300 radiation yes emissivity 1.5 tenv 600", &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix heat/gran/bfb: ", "keyword 'emissivity' needs a number in [0, 1]", "got '1.5'"));
    BFB_CHECK(heat("initial_temperature 300 emissivity 0.5", &a) == BFB_ARGS_CONFLICT && says("fix", "emissivity", "radiation yes"));
    BFB_CHECK(heat("initial_temperature 300 contact_radius paper", &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(heat("initial_temperature 300 lens 0.1", &a) == BFB_ARGS_CONFLICT && says("fix", "pgp yes", NULL));
    BFB_CHECK(heat("initial_temperature 300 conduction yes every 0", &a) == BFB_ARGS_BAD_VALUE && says("fix", "every", NULL));
    BFB_CHECK(heat("initial_temperature 300 conduction yes every 1.5", &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(heat("initial_temperature 300 conduction yes simd avx2", &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(says("fix heat/gran/bfb: ", "'simd'", "'yes' or 'no'"));
    BFB_CHECK(heat("initial_temperature 300 integration implicit", &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(heat("initial_temperature 300 conduction yes lens 20", &a) == BFB_ARGS_BAD_VALUE); /* (0, 10] */
    BFB_CHECK(heat("initial_temperature", &a) == BFB_ARGS_MISSING_VALUE);
}

static void exchange_gravity(void)
{
    bfb_exchange_args a;
    BFB_CHECK(exchange("drag_coefficient 1e-7", 1, 0, &a) == BFB_ARGS_OK && !a.gravity);
    BFB_CHECK(exchange("drag_coefficient 1e-7 gravity 9.81 vector 0 -1 0", 1, 0, &a) == BFB_ARGS_OK && a.gravity);
    BFB_CHECK(a.acceleration[1] == -9.81 && a.acceleration[0] == 0.0 && a.drag_coefficient == 1e-7);
    BFB_CHECK(exchange("gravity 9.81 vector 0 -1 0 momentum no heat yes", 1, 0, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(says("fix bfb/exchange: ", "'gravity'", "moving particles"));
    BFB_CHECK(exchange("particles fixed gravity 9.81 vector 0 -1 0", 1, 0, &a) == BFB_ARGS_CONFLICT);
    BFB_CHECK(exchange("gravity 9.81 vector 0 0 0", 1, 0, &a) == BFB_ARGS_BAD_VALUE && says("fix bfb/exchange: ", "non-zero", NULL));
    BFB_CHECK(exchange("gravity 9.81 vector 0 -1", 1, 0, &a) == BFB_ARGS_MISSING_VALUE);
}

static void nve_parser(void)
{
    bfb_nve_sphere_args a;
    BFB_CHECK(nve("", 3, &a) == BFB_ARGS_OK && !a.gravity && a.acceleration[1] == 0.0);
    BFB_CHECK(nve("gravity 9.81 vector 0.0 -1.0 0.0", 3, &a) == BFB_ARGS_OK && a.gravity);
    BFB_CHECK(a.acceleration[0] == 0.0 && a.acceleration[1] == -9.81 && a.acceleration[2] == 0.0);
    BFB_CHECK(nve("gravity 2 vector 3 0 4", 3, &a) == BFB_ARGS_OK && a.acceleration[0] == 2 * (3 / 5.0));
    BFB_CHECK(a.acceleration[2] == 2 * (4 / 5.0));
    BFB_CHECK(nve("gravity 2 vector 3 0 4", 2, &a) == BFB_ARGS_OK && a.acceleration[0] == 2.0 && a.acceleration[2] == 0.0);
    BFB_CHECK(nve("gravity 9.81 vector 0 0 0", 3, &a) == BFB_ARGS_BAD_VALUE && says("fix nve/sphere/bfb: ", "non-zero", NULL));
    BFB_CHECK(nve("gravity 9.81 vector 0 0 1", 2, &a) == BFB_ARGS_BAD_VALUE && says("fix", "x-y plane", NULL));
    BFB_CHECK(nve("gravity -9.81 vector 0 -1 0", 3, &a) == BFB_ARGS_BAD_VALUE && says("fix", "'gravity'", "-9.81"));
    BFB_CHECK(nve("gravity 9.81 direction 0 -1 0", 3, &a) == BFB_ARGS_BAD_VALUE && says("fix", "vector <x>", NULL));
    BFB_CHECK(nve("gravity 9.81 vector 0 -1", 3, &a) == BFB_ARGS_MISSING_VALUE && says("fix nve/sphere/bfb: ", "'gravity'", NULL));
    BFB_CHECK(nve("gravity 9.81 vector 0 nan 0", 3, &a) == BFB_ARGS_BAD_VALUE);
    BFB_CHECK(nve("update dipole", 3, &a) == BFB_ARGS_UNKNOWN_KEYWORD && says("fix nve/sphere/bfb: ", "'update'", "gravity"));
}

int main(void)
{
    seeds();
    exchange_parser();
    contact_parser();
    heat_parser();
    nve_parser();
    exchange_gravity();
    return bfb_check_summary("testFixArgs");
}
