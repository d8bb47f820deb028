/* Parser errors: every malformed or incomplete data file is rejected with a message naming
 * the file, the line and (for the mechanism file) the keyword. */
#include "check.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[256];

static const char *write_file(const char *name, const char *text) {
  static char path[512];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen(path, "w");
  fputs(text, f);
  fclose(f);
  return path;
}

/* Copy of the shipped mechanism with line 'lineno' (1-based) replaced by 'repl' (NULL: dropped). */
static char *mech_variant(int lineno, const char *repl) {
  static char buf[16384];
  FILE *f = fopen(BFBCHEM_TEST_DATA_DIR "/methanation.mech", "r");
  char line[512];
  buf[0] = '\0';
  int n = 0;
  while (fgets(line, sizeof line, f)) {
    ++n;
    if (n == lineno) {
      if (repl) { strcat(buf, repl); strcat(buf, "\n"); }
    } else
      strcat(buf, line);
  }
  fclose(f);
  return buf;
}

static int find_line(const char *key) {
  FILE *f = fopen(BFBCHEM_TEST_DATA_DIR "/methanation.mech", "r");
  char line[512];
  int n = 0, hit = -1;
  while (fgets(line, sizeof line, f)) {
    ++n;
    if (strncmp(line, key, strlen(key)) == 0 && line[strlen(key)] == ' ') hit = n;
  }
  fclose(f);
  return hit;
}

static void expect_mech_error(const char *what, const char *text, int code, const char *must1, const char *must2) {
  const char *p = write_file("bad.mech", text);
  bfbchem_t *c = NULL;
  int rc = bfbchem_create(&c, BFBCHEM_TEST_DATA_DIR "/therm.dat", BFBCHEM_TEST_DATA_DIR "/tran.dat", p);
  const char *msg = bfbchem_last_error(NULL);
  printf("%-28s -> %s\n", what, msg);
  CHECK(rc == code && c == NULL, "%s: rc %d", what, rc);
  CHECK(strstr(msg, "bad.mech") != NULL, "%s: file named: %s", what, msg);
  if (must1) CHECK(strstr(msg, must1) != NULL, "%s: '%s' in: %s", what, must1, msg);
  if (must2) CHECK(strstr(msg, must2) != NULL, "%s: '%s' in: %s", what, must2, msg);
  bfbchem_free(c);
}

/* Messages of any length reach the caller whole (a path of thousands of characters, and
 * the reason after it); a folder given as a file is a read error, not an empty file;
 * bfbchem_create_failed_file names the file at fault. */
static void long_names_and_read_errors(void) {
  static char path[3100], name[160], line[400];
  memset(path, 0, sizeof path);
  snprintf(path, sizeof path, "%s/", dir);
  for (size_t n = strlen(path); n < 3000; ++n) path[n] = n % 100 == 99 ? '/' : 'd';
  bfbchem_t *c = NULL;
  int rc = bfbchem_create(&c, path, NULL, NULL);
  const char *msg = bfbchem_last_error(NULL);
  CHECK(rc == BFBCHEM_EIO && strncmp(msg, path, strlen(path)) == 0 && strstr(msg, ": cannot open thermo file: "),
        "long therm path named whole: %.80s...", msg);
  CHECK(bfbchem_create_failed_file() == 0, "failed file: therm");
  const char *old = getenv("BFBCHEM_DATA_DIR");
  char *saved = old ? strdup(old) : NULL;
  setenv("BFBCHEM_DATA_DIR", path, 1);
  rc = bfbchem_create(&c, BFBCHEM_TEST_DATA_DIR "/therm.dat", NULL, BFBCHEM_TEST_DATA_DIR "/methanation.mech");
  msg = bfbchem_last_error(NULL);
  CHECK(rc == BFBCHEM_EIO && strncmp(msg, path, strlen(path)) == 0 && strstr(msg, "/tran.dat: cannot open transport file"),
        "long data folder named whole: ...%s", msg + strlen(path) - 20);
  CHECK(bfbchem_create_failed_file() == 1, "failed file: tran");
  if (saved) setenv("BFBCHEM_DATA_DIR", saved, 1); else unsetenv("BFBCHEM_DATA_DIR");
  free(saved);
  rc = bfbchem_create(&c, BFBCHEM_TEST_DATA_DIR "/therm.dat", BFBCHEM_TEST_DATA_DIR "/tran.dat", dir);
  msg = bfbchem_last_error(NULL);
  printf("%-28s -> %s\n", "folder as mechanism", msg);
  CHECK(rc == BFBCHEM_EIO && strstr(msg, ":1: cannot read: Is a directory") && bfbchem_create_failed_file() == 2,
        "folder as mechanism: %s", msg);
  /* a keyword or species name longer than the reader's buffers is named whole */
  memset(name, 'k', 150);
  name[150] = '\0';
  snprintf(line, sizeof line, "%s 1 2", name);
  expect_mech_error("150-character keyword", mech_variant(find_line("T_ref"), line), BFBCHEM_EPARSE, name, "unknown keyword");
  memset(name, 'N', 150);
  snprintf(line, sizeof line, "AR 0 136.5 3.33 0 0 0\n%s 2 141.4 x 0 2.6 13\n", name);
  rc = bfbchem_create(&c, BFBCHEM_TEST_DATA_DIR "/therm.dat", write_file("long_tran.dat", line), NULL);
  msg = bfbchem_last_error(NULL);
  CHECK(rc == BFBCHEM_EPARSE && strstr(msg, "long_tran.dat:2: species ") && strstr(msg, name), "long species name: %s", msg);
  CHECK_RC(bfbchem_create(&c, NULL, NULL, NULL));
  CHECK(bfbchem_create_failed_file() == -1, "no failed file after a success");
  bfbchem_free(c);
}

/* Entries longer than 48 characters are quoted by their first 40 and their length, so that
 * every reason fits BFBCHEM_MSG_LEN whole. */
static void long_composition_entries(void) {
  static char text[20000];
  char msg[BFBCHEM_MSG_LEN];
  double x[BFBCHEM_NSP];
  snprintf(text, sizeof text, "CO=0.2,H2=0.6,Ar=0.2,");
  size_t n = strlen(text);
  memset(text + n, 'Q', 10000);
  strcpy(text + n + 10000, "=0");
  CHECK(bfbchem_parse_composition(text, x, msg, sizeof msg) == BFBCHEM_EARG &&
            strstr(msg, "unknown species 'QQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQQ...' (10000 characters); allowed (any case): "
                        "CO H2 CH4 H2O CO2 Ar"),
        "long species: %s", msg);
  snprintf(text, sizeof text, "H2=1,CO=");
  memset(text + 8, '7', 5000);
  text[5008] = '\0';
  CHECK(bfbchem_parse_composition(text, x, msg, sizeof msg) == BFBCHEM_EARG &&
            strstr(msg, "fraction of CO is '7777777777777777777777777777777777777777...' (5000 characters), not a number in [0, 1]"),
        "long value: %s", msg);
}

int main(void) {
  snprintf(dir, sizeof dir, "/tmp/bfbchem_parser_%d", (int)getpid());
  char cmd[300];
  snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
  if (system(cmd) != 0) return 2;
  /* the shipped files parse, and the mechanism values are the printed ones */
  bfbchem_t *c = test_create();
  double v;
  CHECK_RC(bfbchem_get_param(c, "T_ref", &v));
  CHECK(v == 598.0, "T_ref %g", v);
  CHECK_RC(bfbchem_get_param(c, "k_METH.A", &v));
  CHECK(v == 1.16, "k_METH.A");
  CHECK_RC(bfbchem_get_param(c, "K_OH.E", &v));
  CHECK(v == -72300.0, "K_OH.E");
  CHECK(bfbchem_get_param(c, "nonsense", &v) == BFBCHEM_EARG, "unknown param");
  CHECK_RC(bfbchem_set_param(c, "T_ref", 610.0));
  CHECK(bfbchem_set_param(c, "T_ref", -1.0) == BFBCHEM_EARG, "T_ref > 0");
  CHECK(fabs(bfbchem_molar_mass(c, BFBCHEM_CH4) - 0.016043) < 1e-6, "M(CH4) from elements");
  bfbchem_free(c);

  char line[160];
  int l = find_line("k_WGS");
  CHECK(l > 0, "k_WGS line");
  snprintf(line, sizeof line, ":%d:", l);
  expect_mech_error("bad number", mech_variant(l, "k_WGS  2.43  abc"), BFBCHEM_EPARSE, line, "'k_WGS'");
  expect_mech_error("one number only", mech_variant(l, "k_WGS  2.43"), BFBCHEM_EPARSE, line, "'k_WGS'");
  expect_mech_error("negative A", mech_variant(l, "k_WGS  -2.43 154200"), BFBCHEM_EPARSE, line, "'k_WGS'");
  expect_mech_error("missing keyword", mech_variant(l, NULL), BFBCHEM_EDATA, "'k_WGS' missing", NULL);
  expect_mech_error("unknown keyword", mech_variant(l, "k_WSG  2.43 154200"), BFBCHEM_EPARSE, line, "'k_WSG'");
  int lt = find_line("T_ref");
  snprintf(line, sizeof line, ":%d:", lt);
  expect_mech_error("bad T_ref", mech_variant(lt, "T_ref  0"), BFBCHEM_EPARSE, line, "'T_ref'");
  int le = find_line("equilibrium");
  snprintf(line, sizeof line, ":%d:", le);
  expect_mech_error("bad equilibrium", mech_variant(le, "equilibrium  gibbs"), BFBCHEM_EPARSE, line, "'equilibrium'");
  char dup[16384];
  snprintf(dup, sizeof dup, "%sK_C 1.0 0.0\n", mech_variant(0, NULL));
  expect_mech_error("duplicate keyword", dup, BFBCHEM_EPARSE, "'K_C' given twice", NULL);

  /* a line longer than the reader's buffer is an error at that line, not split silently
   * into two lines (review) */
  {
    static char longl[700];
    memset(longl, 'x', 600);
    longl[0] = '#';
    longl[600] = '\0';
    snprintf(line, sizeof line, ":%d:", lt);
    expect_mech_error("too long a line", mech_variant(lt, longl), BFBCHEM_EPARSE, line, "longer than");
  }
  /* therm.dat: a corrupted coefficient and a missing species */
  FILE *f = fopen(BFBCHEM_TEST_DATA_DIR "/therm.dat", "r");
  static char therm[16384], therm2[16384];
  char ln[512];
  int n = 0, coline = -1;
  therm[0] = therm2[0] = '\0';
  int skip = 0;
  while (fgets(ln, sizeof ln, f)) {
    ++n;
    if (strncmp(ln, "CO2 ", 4) == 0) skip = 4;
    if (skip > 0) --skip; else strcat(therm2, ln);
    if (strncmp(ln, "CO ", 3) == 0) coline = n;
    if (n == coline + 1 && coline > 0) memcpy(ln + 16, "X.", 2);
    strcat(therm, ln);
  }
  fclose(f);
  const char *tp = write_file("bad_therm.dat", therm);
  bfbchem_t *c2 = NULL;
  int rc = bfbchem_create(&c2, tp, BFBCHEM_TEST_DATA_DIR "/tran.dat", BFBCHEM_TEST_DATA_DIR "/methanation.mech");
  snprintf(line, sizeof line, "bad_therm.dat:%d:", coline + 1);
  printf("%-28s -> %s\n", "therm coefficient", bfbchem_last_error(NULL));
  CHECK(rc == BFBCHEM_EPARSE && strstr(bfbchem_last_error(NULL), line), "therm error: %s", bfbchem_last_error(NULL));
  tp = write_file("bad_therm.dat", therm2);
  rc = bfbchem_create(&c2, tp, BFBCHEM_TEST_DATA_DIR "/tran.dat", BFBCHEM_TEST_DATA_DIR "/methanation.mech");
  printf("%-28s -> %s\n", "therm species missing", bfbchem_last_error(NULL));
  CHECK(rc == BFBCHEM_EDATA && strstr(bfbchem_last_error(NULL), "CO2 missing"), "therm missing: %s", bfbchem_last_error(NULL));
  /* tran.dat */
  tp = write_file("bad_tran.dat", "AR 0 136.5 3.33 0 0 0\nCH4 2 141.4 x 0 2.6 13\n");
  rc = bfbchem_create(&c2, BFBCHEM_TEST_DATA_DIR "/therm.dat", tp, BFBCHEM_TEST_DATA_DIR "/methanation.mech");
  printf("%-28s -> %s\n", "tran bad field", bfbchem_last_error(NULL));
  CHECK(rc == BFBCHEM_EPARSE && strstr(bfbchem_last_error(NULL), "bad_tran.dat:2:"), "tran error: %s", bfbchem_last_error(NULL));
  rc = bfbchem_create(&c2, "/nonexistent/therm.dat", NULL, NULL);
  CHECK(rc == BFBCHEM_EIO && strstr(bfbchem_last_error(NULL), "/nonexistent/therm.dat"), "missing file");
  CHECK(strcmp(bfbchem_strerror(BFBCHEM_EPARSE), "malformed data file") == 0, "strerror");

  /* composition strings (bfbChem -X, bfbBubbles -feed) */
  double x[BFBCHEM_NSP];
  char msg[256];
  CHECK_RC(bfbchem_parse_composition("co=0.2, H2=0.6 AR=0.2", x, msg, sizeof msg));
  CHECK(x[BFBCHEM_CO] == 0.2 && x[BFBCHEM_H2] == 0.6 && x[BFBCHEM_AR] == 0.2 && x[BFBCHEM_CH4] == 0.0,
        "feed parsed, any case, commas or blanks");
  const struct { const char *text, *msg; } bad_comp[] = {
      {"CO=0.2,co=0.8", "species 'CO' given twice"},
      {"Xe=1", "unknown species 'Xe'; allowed (any case): CO H2 CH4 H2O CO2 Ar"},
      {"CO=abc,H2=1", "fraction of CO is 'abc', not a number in [0, 1]"},
      {"CO=-0.1,H2=1.1", "fraction of CO is negative: -0.1; allowed: [0, 1]"},
      {"CO=nan,H2=1", "fraction of CO is 'nan'"},
      {"CO=0.5,H2=0.4", "fractions sum to 0.9, not 1 (tolerance 1e-6)"},
      {" , ", "no species given"},
      {"CO0.2", "composition entry 'CO0.2' is not SPECIES=VALUE"},
  };
  for (size_t i = 0; i < sizeof bad_comp / sizeof bad_comp[0]; ++i) {
    msg[0] = '\0';
    rc = bfbchem_parse_composition(bad_comp[i].text, x, msg, sizeof msg);
    CHECK(rc == BFBCHEM_EARG && strstr(msg, bad_comp[i].msg), "'%s' -> '%s'", bad_comp[i].text, msg);
  }
  long_names_and_read_errors();
  long_composition_entries();
  snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
  if (system(cmd) != 0) return 2;
  return test_finish("test_parser");
}
