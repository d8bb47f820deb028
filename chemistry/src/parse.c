/* Readers of the three data files: CHEMKIN therm.dat (NASA 7-coefficient, fixed
 * columns), CHEMKIN tran.dat (free format after the name) and the libbfbchem
 * mechanism file (keyword value lines). Every error names file and line (and the
 * keyword for the mechanism), because users edit these files by hand. */
#include "bfbchem_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define LINE_MAX_CHARS 512

static void rstrip(char *s) {
  size_t n = strlen(s);
  while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r' || isspace((unsigned char)s[n - 1]))) s[--n] = '\0';
}

/* fgets that does not split a line longer than the buffer silently into two (which made
 * the rest of the line parse as a new one, with wrong line numbers in later errors), and
 * that tells a read error (a folder given as a file) from the end of the file.
 * 1: a line was read, 0: end of file, -1: the line is too long, -2: read error. */
static int get_line(char *buf, int size, FILE *f) {
  if (!fgets(buf, size, f)) return ferror(f) ? -2 : 0;
  size_t n = strlen(buf);
  if (n + 1 == (size_t)size && buf[n - 1] != '\n') {
    int ch = getc(f);
    if (ch == EOF) return 1; /* the last line, without a newline, exactly fills the buffer */
    ungetc(ch, f);
    return -1;
  }
  return 1;
}

/* The failure of get_line's -1 or -2 at line lineno. */
static int line_failure(bfbchem_t *c, const char *path, int lineno, int gl) {
  if (gl == -2) return bfb_fail(c, BFBCHEM_EIO, "%s:%d: cannot read: %s", path, lineno, strerror(errno));
  return bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: line longer than %d characters", path, lineno, LINE_MAX_CHARS - 2);
}

/* Copy columns [a, b) (0-based) of a fixed-format line, blank-padded when short. */
static void cols(const char *line, size_t a, size_t b, char *out) {
  size_t n = strlen(line), j = 0;
  for (size_t i = a; i < b; ++i) out[j++] = (i < n) ? line[i] : ' ';
  out[j] = '\0';
}

/* Parses a whole field as a double; 0 on success. Fortran 'D' exponents are accepted. */
static int field_double(const char *field, double *v) {
  char buf[64];
  size_t j = 0;
  for (const char *p = field; *p && j + 1 < sizeof buf; ++p) {
    if (isspace((unsigned char)*p)) continue;
    buf[j++] = (*p == 'D' || *p == 'd') ? 'E' : *p;
  }
  buf[j] = '\0';
  if (j == 0) return -1;
  char *end = NULL;
  errno = 0;
  double x = strtod(buf, &end);
  if (errno != 0 || end == buf || *end != '\0' || !isfinite(x)) return -1;
  *v = x;
  return 0;
}

static const char *elem_names[BFBCHEM_NEL] = {"C", "H", "O", "AR"};
/* Standard atomic weights, g/mol (IUPAC 2013 conventional values), for the molar masses. */
static const double elem_mass_g[BFBCHEM_NEL] = {12.011, 1.008, 15.999, 39.948};

int bfb_read_therm(bfbchem_t *c, const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return bfb_fail(c, BFBCHEM_EIO, "%s: cannot open thermo file: %s", path, strerror(errno));
  char line[LINE_MAX_CHARS];
  int lineno = 0, found[BFBCHEM_NSP] = {0};
  int in_thermo = 0, ranges_line = 0;
  int rc = BFBCHEM_SUCCESS;
  for (int gl; (gl = get_line(line, (int)sizeof line, f)) != 0;) {
    ++lineno;
    if (gl < 0) {
      rc = line_failure(c, path, lineno, gl);
      goto done;
    }
    rstrip(line);
    if (line[0] == '!' || line[0] == '\0') continue;
    if (!in_thermo) {
      if (strncasecmp(line, "THERMO", 6) == 0) {
        in_thermo = 1;
        ranges_line = 1;
        continue;
      }
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: expected 'THERMO' keyword first", path, lineno);
      goto done;
    }
    if (ranges_line) { /* global T ranges of the THERMO section; not needed further */
      ranges_line = 0;
      double t;
      char fld[16];
      cols(line, 0, 10, fld);
      if (field_double(fld, &t) == 0) continue;
    }
    if (strncasecmp(line, "END", 3) == 0) break;
    /* Record line 1: name, elements, phase, T ranges; '1' in column 80. */
    char name[19], fld[20];
    cols(line, 0, 18, name);
    char *sp = strchr(name, ' ');
    if (sp) *sp = '\0';
    if (strlen(line) < 80 || line[79] != '1') {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: expected a NASA-7 record line 1 (record number '1' in column 80)", path, lineno);
      goto done;
    }
    int k = bfbchem_species_index(name);
    int el[BFBCHEM_NEL] = {0};
    for (int e = 0; e < 4; ++e) { /* four element fields of 5 columns from column 25 */
      char sym[3], cnt[4];
      cols(line, 24 + 5 * (size_t)e, 26 + 5 * (size_t)e, sym);
      cols(line, 26 + 5 * (size_t)e, 29 + 5 * (size_t)e, cnt);
      char *s = sym;
      while (*s == ' ') ++s;
      if (s[0] == '\0' || (s[0] == '0' && s[1] == '\0')) continue;
      if (s[1] == ' ') s[1] = '\0';
      double nat;
      if (field_double(cnt, &nat) != 0) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: bad element count '%s'", path, lineno, name, cnt);
        goto done;
      }
      int ie = -1;
      for (int q = 0; q < BFBCHEM_NEL; ++q)
        if (strcasecmp(s, elem_names[q]) == 0) ie = q;
      if (ie < 0 && k >= 0) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: element '%s' is not one of C, H, O, AR", path, lineno, name, s);
        goto done;
      }
      if (ie >= 0) el[ie] += (int)lround(nat);
    }
    double tr[3];
    const size_t tc[4] = {45, 55, 65, 73};
    for (int q = 0; q < 3; ++q) {
      cols(line, tc[q], tc[q + 1], fld);
      if (field_double(fld, &tr[q]) != 0 || tr[q] <= 0.0) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: bad temperature field '%s' (columns %zu-%zu)", path, lineno, name, fld, tc[q] + 1, tc[q + 1]);
        goto done;
      }
    }
    double a[15];
    for (int l = 0; l < 3; ++l) {
      int glr = get_line(line, (int)sizeof line, f);
      if (glr == 0) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: record ends early", path, lineno, name);
        goto done;
      }
      ++lineno;
      if (glr < 0) {
        rc = line_failure(c, path, lineno, glr);
        goto done;
      }
      rstrip(line);
      if (strlen(line) < 80 || line[79] != '2' + l) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: expected record line %d (in column 80)", path, lineno, name, l + 2);
        goto done;
      }
      int nf = (l == 2) ? 4 : 5;
      for (int q = 0; q < nf; ++q) {
        cols(line, 15 * (size_t)q, 15 * (size_t)q + 15, fld);
        if (field_double(fld, &a[5 * l + q]) != 0) {
          rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: bad coefficient '%s' (columns %d-%d)", path, lineno, name, fld, 15 * q + 1, 15 * q + 15);
          goto done;
        }
      }
    }
    if (k < 0) continue; /* other species of a larger file are ignored */
    if (found[k]) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s appears twice", path, lineno, name);
      goto done;
    }
    if (!(tr[0] < tr[2] && tr[2] < tr[1])) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: need T_low < T_common < T_high", path, lineno, name);
      goto done;
    }
    found[k] = 1;
    /* Record order: high-range a1..a7 first, then low-range a1..a7. */
    for (int q = 0; q < 7; ++q) {
      c->nasa[k][1][q] = a[q];
      c->nasa[k][0][q] = a[7 + q];
    }
    c->T_lo[k] = tr[0];
    c->T_hi[k] = tr[1];
    c->T_mid[k] = tr[2];
    double M = 0.0;
    for (int e = 0; e < BFBCHEM_NEL; ++e) {
      c->elem[k][e] = el[e];
      M += el[e] * elem_mass_g[e];
    }
    c->M[k] = 1e-3 * M;
  }
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    if (!found[k]) {
      rc = bfb_fail(c, BFBCHEM_EDATA, "%s: species %s missing", path, bfbchem_species_name(k));
      goto done;
    }
  c->Tmin = 0.0;
  c->Tmax = 1e300;
  for (int k = 0; k < BFBCHEM_NSP; ++k) {
    if (c->T_lo[k] > c->Tmin) c->Tmin = c->T_lo[k];
    if (c->T_hi[k] < c->Tmax) c->Tmax = c->T_hi[k];
  }
done:
  fclose(f);
  return rc;
}

int bfb_read_tran(bfbchem_t *c, const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return bfb_fail(c, BFBCHEM_EIO, "%s: cannot open transport file: %s", path, strerror(errno));
  char line[LINE_MAX_CHARS];
  int lineno = 0, found[BFBCHEM_NSP] = {0}, rc = BFBCHEM_SUCCESS;
  for (int gl; (gl = get_line(line, (int)sizeof line, f)) != 0;) {
    ++lineno;
    if (gl < 0) {
      rc = line_failure(c, path, lineno, gl);
      goto done;
    }
    char *bang = strchr(line, '!');
    if (bang) *bang = '\0';
    rstrip(line);
    char *p = line;
    while (isspace((unsigned char)*p)) ++p;
    if (*p == '\0') continue;
    if (strncasecmp(p, "END", 3) == 0 && (p[3] == '\0' || isspace((unsigned char)p[3]))) break;
    /* The name at any length: longer than any species of ours, it is one to skip. */
    const int nch = (int)strcspn(p, " \t\v\f");
    char name[32] = "";
    if ((size_t)nch < sizeof name) memcpy(name, p, (size_t)nch);
    double v[6];
    char *q = p + nch;
    for (int i = 0; i < 6; ++i) {
      char *end;
      errno = 0;
      v[i] = strtod(q, &end);
      if (end == q || errno != 0 || !isfinite(v[i])) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %.*s: expected 6 numbers (geometry, eps/k, sigma, dipole, polarizability, Zrot), field %d is bad", path, lineno, nch, p, i + 1);
        goto done;
      }
      q = end;
    }
    int k = bfbchem_species_index(name);
    if (k < 0) continue;
    if (found[k]) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s appears twice", path, lineno, name);
      goto done;
    }
    if (v[0] != 0.0 && v[0] != 1.0 && v[0] != 2.0) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: geometry must be 0, 1 or 2", path, lineno, name);
      goto done;
    }
    if (v[1] <= 0.0 || v[2] <= 0.0 || v[3] < 0.0 || v[4] < 0.0 || v[5] < 0.0) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: species %s: eps/k and sigma must be > 0, the rest >= 0", path, lineno, name);
      goto done;
    }
    found[k] = 1;
    c->geom[k] = (int)v[0];
    c->eps_k[k] = v[1];
    c->sigma_A[k] = v[2];
    c->dipole_D[k] = v[3];
    c->polar_A3[k] = v[4];
    c->zrot[k] = v[5];
  }
  for (int k = 0; k < BFBCHEM_NSP; ++k)
    if (!found[k]) {
      rc = bfb_fail(c, BFBCHEM_EDATA, "%s: species %s missing", path, bfbchem_species_name(k));
      goto done;
    }
done:
  fclose(f);
  return rc;
}

static const char *mf_key[MF_N] = {"k_METH", "k_WGS", "K_METH", "K_WGS", "K_C", "K_OH"};

/* Parses exactly n numbers from s; returns count parsed, -1 on trailing junk. */
static int numbers(char *s, double *v, int n) {
  int got = 0;
  char *p = s;
  for (;;) {
    while (isspace((unsigned char)*p)) ++p;
    if (*p == '\0') return got;
    if (got == n) return -1;
    char *end;
    errno = 0;
    double x = strtod(p, &end);
    if (end == p || errno != 0 || !isfinite(x) || (*end && !isspace((unsigned char)*end))) return -1;
    v[got++] = x;
    p = end;
  }
}

int bfb_read_mech(bfbchem_t *c, const char *path) {
  FILE *f = fopen(path, "r");
  if (!f) return bfb_fail(c, BFBCHEM_EIO, "%s: cannot open mechanism file: %s", path, strerror(errno));
  char line[LINE_MAX_CHARS];
  int lineno = 0, rc = BFBCHEM_SUCCESS;
  int have_mf[MF_N] = {0}, have_Tref = 0, have_eq = 0, have_peps = 0;
  for (int gl; (gl = get_line(line, (int)sizeof line, f)) != 0;) {
    ++lineno;
    if (gl < 0) {
      rc = line_failure(c, path, lineno, gl);
      goto done;
    }
    char *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    rstrip(line);
    char *p = line;
    while (isspace((unsigned char)*p)) ++p;
    if (*p == '\0') continue;
    /* The keyword at any length: longer than any of ours, it is an unknown one. */
    const size_t nch = strcspn(p, " \t\v\f");
    if (nch >= 64) {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: unknown keyword '%.*s'", path, lineno, (int)nch, p);
      goto done;
    }
    char key[64];
    memcpy(key, p, nch);
    key[nch] = '\0';
    char *rest = p + nch;
    double v[2];
    int idx = -1;
    for (int i = 0; i < MF_N; ++i)
      if (strcmp(key, mf_key[i]) == 0) idx = i;
    if (idx >= 0) {
      if (have_mf[idx]) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s' given twice", path, lineno, key);
        goto done;
      }
      if (numbers(rest, v, 2) != 2) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s': expected two numbers, A (value at T_ref) and E [J/mol]", path, lineno, key);
        goto done;
      }
      if (!(v[0] > 0.0)) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s': A must be > 0", path, lineno, key);
        goto done;
      }
      c->A[idx] = v[0];
      c->E[idx] = v[1];
      have_mf[idx] = 1;
    } else if (strcmp(key, "T_ref") == 0 || strcmp(key, "p_eps") == 0) {
      int isT = key[0] == 'T';
      if ((isT && have_Tref) || (!isT && have_peps)) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s' given twice", path, lineno, key);
        goto done;
      }
      if (numbers(rest, v, 1) != 1 || !(v[0] > 0.0)) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s': expected one number > 0", path, lineno, key);
        goto done;
      }
      if (isT) {
        c->T_ref = v[0];
        have_Tref = 1;
      } else {
        c->p_eps_bar = v[0];
        have_peps = 1;
      }
    } else if (strcmp(key, "equilibrium") == 0) {
      char word[32] = "";
      char extra[8] = "";
      int nw = sscanf(rest, "%31s %7s", word, extra);
      if (have_eq) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword '%s' given twice", path, lineno, key);
        goto done;
      }
      if (nw != 1 || (strcmp(word, "thermo") != 0 && strcmp(word, "mechanism") != 0)) {
        rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: keyword 'equilibrium': expected 'thermo' or 'mechanism'", path, lineno);
        goto done;
      }
      c->eq_from_thermo = strcmp(word, "thermo") == 0;
      have_eq = 1;
    } else {
      rc = bfb_fail(c, BFBCHEM_EPARSE, "%s:%d: unknown keyword '%s'", path, lineno, key);
      goto done;
    }
  }
  for (int i = 0; i < MF_N; ++i)
    if (!have_mf[i]) {
      rc = bfb_fail(c, BFBCHEM_EDATA, "%s:%d: keyword '%s' missing (end of file reached)", path, lineno, mf_key[i]);
      goto done;
    }
  if (!have_Tref || !have_eq || !have_peps) {
    rc = bfb_fail(c, BFBCHEM_EDATA, "%s:%d: keyword '%s' missing (end of file reached)", path, lineno,
                  !have_Tref ? "T_ref" : (!have_eq ? "equilibrium" : "p_eps"));
    goto done;
  }
done:
  fclose(f);
  return rc;
}

const char *bfb_mf_key(int i) { return (i >= 0 && i < MF_N) ? mf_key[i] : NULL; }
