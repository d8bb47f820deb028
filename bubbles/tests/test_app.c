/* Unit tests of bfbBubbles' parts outside the C core: the -feed parser and the gas
 * properties against libbfbchem, the options that take the gas, the case's species
 * list (thermophysicalProperties and chemkinToFoam's reactions file), and what the
 * correlations are evaluated with in a quasi-2-D bed.  argv[1]: a scratch directory. */
#define _POSIX_C_SOURCE 200809L
#include "analysis.h"
#include "bfbchem.h"
#include "gas.h"
#include "options.h"
#include "species.h"
#include "writer.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int failures = 0, checks = 0;
#define CHECK(cond, ...) do { checks++; if (!(cond)) { failures++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)

static double rel(double a, double b) { return fabs(a - b) / fabs(b); }

static void test_feed(void)
{
    double X[BFBCHEM_NSP];
    char err[512];
    CHECK(bfb_gas_parse_feed("CO=0.2,H2=0.6,Ar=0.2", X, err, sizeof err) == 0, "paper's feed: %s", err);
    CHECK(X[BFBCHEM_CO] == 0.2 && X[BFBCHEM_H2] == 0.6 && X[BFBCHEM_AR] == 0.2 && X[BFBCHEM_CH4] == 0, "feed values");
    CHECK(bfb_gas_parse_feed("co=0.2, h2=0.6, AR=0.2", X, err, sizeof err) == 0 && X[BFBCHEM_AR] == 0.2,
          "names in any case: %s", err);
    CHECK(bfb_gas_parse_feed("CH4=1", X, err, sizeof err) == 0 && X[BFBCHEM_CH4] == 1, "one species: %s", err);
    CHECK(bfb_gas_parse_feed("CO=0.1,H2=0.1,CH4=0.2,H2O=0.2,CO2=0.2,Ar=0.2", X, err, sizeof err) == 0, "all six: %s", err);
    struct { const char *spec, *msg; } bad[] = {
        {"Xe=1", "unknown species 'Xe'; allowed (any case): CO H2 CH4 H2O CO2 Ar"},
        {"CO=0.2,co=0.8", "species 'CO' given twice"},
        {"CO=abc,H2=1", "fraction of CO is 'abc'"},
        {"CO=-0.1,H2=1.1", "fraction of CO is negative: -0.1"},
        {"CO=0.5,H2=0.4", "sum to 0.9, not 1"},
        {"", "no species given"},
        {"CO0.2", "entry 'CO0.2' is not SPECIES=VALUE"},
        {"=1", "is not SPECIES=VALUE"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        int r = bfb_gas_parse_feed(bad[i].spec, X, err, sizeof err);
        CHECK(r < 0 && strstr(err, bad[i].msg), "-feed '%s': '%s' should contain '%s'", bad[i].spec, err, bad[i].msg);
    }
    char buf[128];
    bfb_gas_parse_feed("CO=0.2,H2=0.6,Ar=0.2", X, err, sizeof err);
    bfb_gas_format_feed(X, buf, sizeof buf);
    CHECK(!strcmp(buf, "CO 0.2, H2 0.6, Ar 0.2"), "feed formatted as '%s'", buf);
}

/* bfbBubbles' rho_g and mu_g are libbfbchem's mixture properties of the feed at T0. */
static void test_gas_props(void)
{
    double X[BFBCHEM_NSP] = {0}, rho, mu;
    X[BFBCHEM_CO] = 0.2; X[BFBCHEM_H2] = 0.6; X[BFBCHEM_AR] = 0.2;
    char err[1024];
    CHECK(bfb_gas_props(673, 101325, X, &rho, &mu, err, sizeof err) == 0, "gas at 673 K: %s", err);
    bfbchem_t *chem;
    CHECK(bfbchem_create(&chem, NULL, NULL, NULL) == 0, "libbfbchem data");
    bfbchem_props_t pr;
    CHECK(bfbchem_mixture_props(chem, 673, 101325, X, &pr) == 0, "libbfbchem props");
    CHECK(rho == pr.rho_kg_m3 && mu == pr.mu_Pa_s, "rho %.9g mu %.9g are libbfbchem's %.9g %.9g", rho, mu, pr.rho_kg_m3, pr.mu_Pa_s);
    double M = 0;
    for (int k = 0; k < BFBCHEM_NSP; k++) M += X[k] * bfbchem_molar_mass(chem, k);
    CHECK(rel(rho, 101325 * M / (8.314462618 * 673)) < 1e-9, "ideal gas p M / (R T) = %.9g", 101325 * M / (8.314462618 * 673));
    CHECK(mu > 2.5e-5 && mu < 3.5e-5, "mu_g %.4g Pa s of the H2-rich feed at 673 K", mu);
    bfbchem_free(chem);
    printf("feed CO:H2:Ar 0.2:0.6:0.2 at 673 K, 101325 Pa: rho_g %.6g kg/m3, mu_g %.6g Pa s\n", rho, mu);
    CHECK(bfb_gas_props(100, 101325, X, &rho, &mu, err, sizeof err) < 0 && strstr(err, "outside the thermo data range"),
          "T0 100 K is outside the data: '%s'", err);
}

static int parse(bfb_options *o, const char *const *args)
{
    char *argv[32];
    int argc = 0;
    argv[argc++] = (char *)"bfbBubbles";
    while (*args) argv[argc++] = (char *)*args++;
    bfb_time_sel ts;
    return bfb_options_parse(argc, argv, o, &ts);
}

static void test_options(void)
{
    bfb_options o;
    double X[BFBCHEM_NSP] = {0}, rho, mu;
    char err[512];
    X[BFBCHEM_CO] = 0.2; X[BFBCHEM_H2] = 0.6; X[BFBCHEM_AR] = 0.2;
    bfb_gas_props(623, 2e5, X, &rho, &mu, err, sizeof err);
    const char *a1[] = {"-T0", "623", "-p", "2e5", "-feed", "CO=0.2,H2=0.6,Ar=0.2", NULL};
    CHECK(parse(&o, a1) == 0 && o.rho_g == rho && o.mu_g == mu, "-T0 623 -p 2e5 -feed: rho_g %g mu_g %g", o.rho_g, o.mu_g);
    CHECK(strstr(o.rho_g_source, "libbfbchem") && strstr(o.rho_g_source, "T0 623 K") && strstr(o.mu_g_source, "Chapman-Enskog"),
          "sources '%s', '%s'", o.rho_g_source, o.mu_g_source);
    const char *a2[] = {"-T0", "623", "-feed", "CO=0.2,H2=0.6,Ar=0.2", "-rhog", "0.3", NULL};
    CHECK(parse(&o, a2) == 0 && o.rho_g == 0.3 && !strcmp(o.rho_g_source, "given (-rhog)") && strstr(o.mu_g_source, "libbfbchem"),
          "-rhog overrides libbfbchem's density only");
    const char *a3[] = {"-rhog", "0.27", "-mug", "3.15e-5", NULL};
    CHECK(parse(&o, a3) == 0 && o.rho_g == 0.27 && o.mu_g == 3.15e-5, "-rhog/-mug alone still work");
    const char *a4[] = {"-T0", "673", NULL};
    CHECK(parse(&o, a4) < 0, "-T0 without -feed is an error");
    const char *a5[] = {"-feed", "CO=1", NULL};
    CHECK(parse(&o, a5) < 0, "-feed without -T0 is an error");
    const char *a6[] = {"-p", "2e5", NULL};
    CHECK(parse(&o, a6) < 0, "-p without the gas is an error");
    const char *a7[] = {"-T0", "673", "-feed", "Ne=1", NULL};
    CHECK(parse(&o, a7) < 0, "unknown feed species is an error");
    const char *a8[] = {"-H0", "0.004", "-settledTime", "0.1", NULL};
    CHECK(parse(&o, a8) == 0 && o.H0_given == 0.004 && o.settled_time == 0.1, "-H0, -settledTime");
    const char *a9[] = {NULL};
    CHECK(parse(&o, a9) == 0 && isnan(o.H0_given) && isnan(o.settled_time) && isnan(o.rho_g) && o.nspecies == 6
          && !strcmp(o.species[5], "Ar") && !o.vertex && !o.bed_from_top, "defaults");
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) { printf("cannot write %s: %s\n", path, strerror(errno)); exit(1); }
    fputs(text, f);
    fclose(f);
}

static void make_case(const char *dir)
{
    char p[1200];
    mkdir(dir, 0777);
    snprintf(p, sizeof p, "%s/constant", dir);
    mkdir(p, 0777);
}

static void test_species(const char *work)
{
    char names[64][BFB_SPECIES_NAME], src[1200], err[2048], dir[1024], p[1200];
    mkdir(work, 0777);
    /* chemkinToFoam's layout: the list in the reactions file (no header), AR for argon */
    snprintf(dir, sizeof dir, "%s/chemkin", work);
    make_case(dir);
    snprintf(p, sizeof p, "%s/constant/thermophysicalProperties", dir);
    write_text(p, "FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
                  "#include \"caseSettings\"\nthermoType { type hePsiThermo; mixture reactingMixture; }\n"
                  "inertSpecie AR;\nfoamChemistryFile \"<constant>/reactions\";\nelements 4(C H O Ar);\n");
    snprintf(p, sizeof p, "%s/constant/reactions", dir);
    write_text(p, "elements 4(C H O Ar);\n\nspecies 6(CO H2 CH4 H2O CO2 AR);\n\nreactions\n{\n}\n");
    int n = bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err);
    CHECK(n == 6 && !strcmp(names[5], "AR") && strstr(src, "constant/reactions"), "reactions file: %d species (%s) %s", n, src, err);
    CHECK(bfb_species_match("Ar", (const char(*)[BFB_SPECIES_NAME])names, n) == 5, "Ar matches AR");
    CHECK(bfb_species_match("ch4", (const char(*)[BFB_SPECIES_NAME])names, n) == 2, "ch4 matches CH4");
    CHECK(bfb_species_match("N2", (const char(*)[BFB_SPECIES_NAME])names, n) == -1, "N2 is not there");
    /* the list in thermophysicalProperties itself */
    snprintf(dir, sizeof dir, "%s/inline", work);
    make_case(dir);
    snprintf(p, sizeof p, "%s/constant/thermophysicalProperties", dir);
    write_text(p, "FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
                  "species (N2 O2);\nmixture { specie { molWeight 28; } }\n");
    n = bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err);
    CHECK(n == 2 && !strcmp(names[1], "O2"), "inline list: %d (%s)", n, err);
    /* a single gas: no list */
    snprintf(dir, sizeof dir, "%s/pure", work);
    make_case(dir);
    snprintf(p, sizeof p, "%s/constant/thermophysicalProperties", dir);
    write_text(p, "FoamFile { version 2.0; format ascii; class dictionary; object thermophysicalProperties; }\n"
                  "thermoType { mixture pureMixture; }\nmixture { specie { molWeight 14.8012; } }\n");
    CHECK(bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err) == 0 && strstr(src, "thermophysicalProperties"),
          "pure mixture: no list (%s)", err);
    snprintf(dir, sizeof dir, "%s/nothermo", work);
    make_case(dir);
    CHECK(bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err) == 0 && !src[0], "no thermo file: no list");
    /* a chemistry file that is missing, a list that is malformed */
    snprintf(dir, sizeof dir, "%s/missing", work);
    make_case(dir);
    snprintf(p, sizeof p, "%s/constant/thermophysicalProperties", dir);
    write_text(p, "foamChemistryFile \"<constant>/reactions\";\n");
    snprintf(p, sizeof p, "%s/constant/reactions", dir);
    remove(p);
    CHECK(bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err) < 0 && strstr(err, "constant/reactions does not exist"),
          "missing chemistry file: '%s'", err);
    snprintf(p, sizeof p, "%s/constant/reactions", dir);
    write_text(p, "species 2(CO H2;\n");
    CHECK(bfb_case_species(dir, names, 64, src, sizeof src, err, sizeof err) < 0 && strstr(err, "reactions") && strstr(err, "reactions:1 (byte"),
          "malformed list: '%s'", err);
}

/* The quick quasi-2-D column: 5 mm wide, 0.5 mm deep, 30 mm high. */
static void test_correlation_inputs(void)
{
    static double pts[24];
    for (int i = 0; i < 8; i++) {
        pts[3 * i] = (i & 1) ? 0.005 : 0;
        pts[3 * i + 1] = (i & 2) ? 0.03 : 0;
        pts[3 * i + 2] = (i & 4) ? 0.0005 : 0;
    }
    static double vol[1] = {0.005 * 0.03 * 0.0005};
    bfb_options o;
    const char *none[] = {NULL};
    parse(&o, none);
    o.U = 0.165; o.Umf = 0.0059; o.up_axis = 1; o.up_sign = 1; o.g = 9.81;
    bfb_ctx C;
    memset(&C, 0, sizeof C);
    C.o = &o;
    C.m.npoints = 8; C.m.points = pts; C.m.ncells = 1; C.m.cell_vol = vol;
    C.htop = 0.03;
    bfb_correlation_inputs ci;
    bfb_correlation_inputs_get(&C, &ci);
    double A = 0.005 * 0.0005, dU = o.U - o.Umf;
    CHECK(rel(ci.area, A) < 1e-12 && ci.width == 0.005 && ci.depth == 0.0005, "A %.6g m2, width %g, depth %g", ci.area, ci.width, ci.depth);
    CHECK(rel(ci.Dt, sqrt(4 * A / M_PI)) < 1e-12, "D_t = sqrt(4 A / pi) = %.6g m", ci.Dt);
    CHECK(strstr(ci.area_source, "width 0.005 m x depth 0.0005 m") && strstr(ci.Dt_source, "circle of area A"),
          "stated: '%s'; '%s'", ci.area_source, ci.Dt_source);
    /* Horio & Nonaka (1987): D_b0 = 3.77 (U - U_mf)^2 / g, D_bM = 2.59 g^-0.2 (A (U - U_mf))^0.4 */
    double Db0 = 3.77 * dU * dU / 9.81, DbM = 2.59 * pow(9.81, -0.2) * pow(A * dU, 0.4);
    CHECK(rel(ci.Db0, Db0) < 1e-12 && rel(ci.DbM, DbM) < 1e-6, "D_b0 %.6g (%.6g), D_bM %.6g (%.6g) m", ci.Db0, Db0, ci.DbM, DbM);
    CHECK(ci.Db0 > ci.DbM && ci.Dlim < ci.DbM && strstr(ci.hn_note, "exceeds D_bM") && strstr(ci.hn_note, "falls with height"),
          "porous plate in the narrow bed: '%s'", ci.hn_note);
    printf("quick column: A %.4g m2, D_t %.4g m; Horio-Nonaka D_b0 %.4g m > D_bM %.4g m, limit %.4g m\n",
           ci.area, ci.Dt, ci.Db0, ci.DbM, ci.Dlim);
    /* a wide bed: the curve rises */
    o.area = 0.2 * 0.2;
    bfb_correlation_inputs_get(&C, &ci);
    CHECK(ci.Db0 < ci.DbM && !strstr(ci.hn_note, "falls") && !strcmp(ci.area_source, "given (-area)"),
          "wide bed: '%s'", ci.hn_note);
}

int main(int argc, char **argv)
{
    test_feed();
    test_gas_props();
    test_options();
    test_species(argc > 1 ? argv[1] : "bfbbubbles-test-app"); /* a work folder (ctest passes one) */
    test_correlation_inputs();
    printf("test_bubbles_app: %d checks, %d failed\n", checks, failures);
    return failures ? 1 : 0;
}
