/* The bfbChem command line as functions that return instead of exiting, so that a test
 * (or a fuzz target) can run it with any argv: parse and check the options, open the data,
 * evaluate the mode, print or write the result. Every failure prints a message
 * "bfbChem: error: ..." naming the option and its allowed values to the err stream (after
 * the usage text when the mode is missing or unknown) and returns the exit status of
 * bfbChem's convention. */
#ifndef BFBCHEM_CLI_H
#define BFBCHEM_CLI_H

#include "bfbchem.h"

#include <stdio.h>

/* Exit statuses. */
enum { BFBCLI_OK = 0, BFBCLI_EUSAGE = 2, BFBCLI_EFILE = 3, BFBCLI_ENUMERIC = 4 };

enum bfbcli_mode { BFBCLI_EQUILIBRIUM = 1, BFBCLI_RATES, BFBCLI_PFR, BFBCLI_TRANSPORT, BFBCLI_SUTHERLAND };

/* One "name value" pair of the result. */
typedef struct {
  char *name;
  double value;
} bfbcli_pair_t;

typedef struct {
  int mode;          /* enum bfbcli_mode; 0 with help set: usage was asked for */
  int help;          /* -h/--help: the usage text is the result */
  double T_K, p_Pa;  /* -T, -p */
  double W_over_F;   /* --W-over-F, kg_cat s/mol */
  double Tmin_K, Tmax_K; /* sutherland's fit range */
  const char *comp, *comp_opt; /* the -X/-Y argument and which of the two */
  double frac[BFBCHEM_NSP];    /* its fractions (mole for -X, mass for -Y) */
  const char *data, *therm, *tran, *mech, *output;
  int mass, json, foam, adiabatic;
  unsigned long given;         /* one bit per option of the table: duplicates are refused */
  int argc;
  char **argv;
  char *data_paths[3];         /* --data DIR joined with the file names (owned) */
  /* The result. */
  bfbcli_pair_t *pairs;
  int npairs, cap_pairs, out_of_memory;
  bfbchem_props_t props;       /* transport: for --foam */
  double As[BFBCHEM_NSP], Ts[BFBCHEM_NSP], fit_dev[BFBCHEM_NSP]; /* sutherland */
} bfbcli_t;

/* argv[1] is the mode, argv[2..] its options. 0 (also for -h: cli->help), or
 * BFBCLI_EUSAGE. Touches no file. */
int bfbcli_parse(bfbcli_t *cli, int argc, char **argv, FILE *err);
/* Reads the data files the options name (the shipped ones otherwise): 0 or BFBCLI_EFILE. */
int bfbcli_open_data(bfbcli_t *cli, bfbchem_t **chem, FILE *err);
/* Checks T, p (or the fit range) against chem's data and evaluates the mode into the
 * result: 0, BFBCLI_EUSAGE (out of the data's range) or BFBCLI_ENUMERIC (also for any
 * result that is not finite). */
int bfbcli_evaluate(bfbcli_t *cli, bfbchem_t *chem, FILE *err);
/* Prints the result (pairs, JSON, OpenFOAM entries or the Sutherland dictionary) to f;
 * 0, or non-zero when f reports a write error. */
int bfbcli_print(const bfbcli_t *cli, FILE *f);
/* The result to --output FILE (through FILE.tmp.<pid> and a rename) or to out:
 * 0 or BFBCLI_EFILE. */
int bfbcli_write(const bfbcli_t *cli, FILE *out, FILE *err);
void bfbcli_free(bfbcli_t *cli);
void bfbcli_usage(FILE *f);
const char *bfbcli_mode_name(int mode);
/* "bfbChem: error: <message>" on err; returns code. */
int bfbcli_error(FILE *err, int code, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* All of it: bfbChem's main with its streams. */
int bfbcli_main(int argc, char **argv, FILE *out, FILE *err);

#endif
