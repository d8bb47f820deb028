/* libFuzzer target for bfbChem's command line. The input is split at NUL and newline
 * bytes into the arguments after argv[0] (the first one is the mode). The whole command
 * runs as bfbcli_main does -- parse, data, evaluation, print -- with two exceptions that keep
 * the fuzzer off the filesystem: files named by --data/--therm/--tran/--mech are parsed as
 * options but never opened (the shipped data of chemistry/data is used instead; without
 * such options the real bfbcli_open_data reads it), and --output is parsed but the result
 * is printed into memory. The harness asserts the contract: an exit status of 0, 2, 3 or
 * 4; a failure prints a "bfbChem: error: " line and no result; a success prints a result,
 * no message, and only finite numbers. AddressSanitizer/UBSan (and LeakSanitizer) check
 * the rest. */
#define _POSIX_C_SOURCE 200809L
#include "bfbchem_cli.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef BFBCHEM_FUZZ_DATA_DIR
#error "compile with -DBFBCHEM_FUZZ_DATA_DIR=<chemistry/data>"
#endif

#define MAX_ARGS 64

static bfbchem_t *shipped; /* created once: the data the fuzz inputs evaluate with */

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  setenv("BFBCHEM_DATA_DIR", BFBCHEM_FUZZ_DATA_DIR, 1);
  if (bfbchem_create(&shipped, NULL, NULL, NULL) != BFBCHEM_SUCCESS) {
    fprintf(stderr, "fuzz_cli: %s\n", bfbchem_last_error(NULL));
    abort();
  }
  return 0;
}

/* Every number of a successful result is finite. */
static void check_result(const bfbcli_t *cli) {
  if (cli->help) return;
  if (cli->mode == BFBCLI_SUTHERLAND) {
    for (int k = 0; k < BFBCHEM_NSP; ++k)
      if (!isfinite(cli->As[k]) || !isfinite(cli->Ts[k]) || !isfinite(cli->fit_dev[k])) abort();
    return;
  }
  if (cli->npairs == 0) abort();
  for (int i = 0; i < cli->npairs; ++i)
    if (!isfinite(cli->pairs[i].value)) abort();
}

/* The command of one input, with its streams in memory; returns the exit status. */
static int run(int argc, char **argv, char **out_text, char **err_text) {
  size_t out_len = 0, err_len = 0;
  FILE *out = open_memstream(out_text, &out_len), *err = open_memstream(err_text, &err_len);
  if (!out || !err) abort();
  bfbcli_t cli;
  bfbchem_t *own = NULL, *chem = shipped;
  int rc = bfbcli_parse(&cli, argc, argv, err);
  if (!rc && !cli.help && !cli.data && !cli.therm && !cli.tran && !cli.mech) {
    rc = bfbcli_open_data(&cli, &own, err); /* the real reading of the shipped files */
    if (!rc) chem = own;
  }
  if (!rc) rc = bfbcli_evaluate(&cli, chem, err);
  if (!rc) {
    if (bfbcli_print(&cli, out) != 0) abort();
    check_result(&cli);
  }
  bfbchem_free(own);
  bfbcli_free(&cli);
  fclose(out);
  fclose(err);
  return rc;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = malloc(size + 1);
  if (!text) return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  char *argv[MAX_ARGS + 2] = {"bfbChem"};
  int argc = 1;
  for (size_t start = 0, i = 0; i <= size && argc <= MAX_ARGS; ++i)
    if (i == size || text[i] == '\0' || text[i] == '\n') {
      text[i] = '\0';
      if (i > start || i < size) argv[argc++] = text + start; /* empty arguments too */
      start = i + 1;
    }
  argv[argc] = NULL;
  char *out_text = NULL, *err_text = NULL;
  const int rc = run(argc, argv, &out_text, &err_text);
  if (rc != BFBCLI_OK && rc != BFBCLI_EUSAGE && rc != BFBCLI_EFILE && rc != BFBCLI_ENUMERIC) abort();
  if (rc == BFBCLI_OK && (err_text[0] != '\0' || out_text[0] == '\0')) abort();
  if (rc != BFBCLI_OK) {
    const char *e = strstr(err_text, "bfbChem: error: ");
    const size_t n = strlen(err_text);
    if (!e || out_text[0] != '\0' || err_text[n - 1] != '\n') abort();
  }
  free(out_text);
  free(err_text);
  free(text);
  return 0;
}
