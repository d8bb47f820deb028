#define _POSIX_C_SOURCE 200809L
#include "species.h"

#include "foamio.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

int bfb_species_match(const char *name, const char names[][BFB_SPECIES_NAME], int n)
{
    for (int i = 0; i < n; i++)
        if (!strcasecmp(name, names[i])) return i;
    return -1;
}

/* species [N](A B C); at the stream position after the keyword */
static int read_word_list(foam_stream *s, char names[][BFB_SPECIES_NAME], int max)
{
    foam_token t;
    if (foam_next(s, &t) < 0) return -1;
    if (t.type == FT_NUMBER && t.is_int && foam_next(s, &t) < 0) return -1;
    if (!(t.type == FT_PUNCT && t.punct == '(')) return foam_fail(s, &t, "'(' opening the species list");
    int n = 0;
    for (;;) {
        if (foam_next(s, &t) < 0) return -1;
        if (t.type == FT_PUNCT && t.punct == ')') break;
        if (t.type != FT_WORD) return foam_fail(s, &t, "a species name or ')'");
        if (n == max) return foam_failf(s, "more than %d species", max);
        snprintf(names[n++], BFB_SPECIES_NAME, "%s", t.text);
    }
    if (foam_expect(s, ';') < 0) return -1;
    return n;
}

/* Scans the top-level entries of a dictionary file for 'species' (a list) and
 * 'foamChemistryFile' (a file name). Returns the number of species read (0 none) or -1. */
static int scan_dictionary(const char *path, char names[][BFB_SPECIES_NAME], int max, char *chem_file,
                           size_t chem_len, char *err, size_t errlen)
{
    foam_stream s;
    if (foam_open(&s, path) < 0) { snprintf(err, errlen, "%s", s.err); return -1; }
    foam_token t;
    int n = 0, r = foam_peek(&s, &t);
    if (r == 0 && t.type == FT_WORD && !strcmp(t.text, "FoamFile")) r = foam_read_header(&s, NULL);
    while (r == 0) {
        if ((r = foam_next(&s, &t)) < 0) break;
        if (t.type == FT_EOF) break;
        if (t.type != FT_WORD) { r = foam_fail(&s, &t, "a keyword"); break; }
        if (t.text[0] == '#') {          /* #include "file", #inputMode merge: one argument */
            r = foam_next(&s, &t);
        } else if (!strcmp(t.text, "species")) {
            if ((n = read_word_list(&s, names, max)) < 0) r = -1;
        } else if (!strcmp(t.text, "foamChemistryFile") && chem_file) {
            if ((r = foam_next(&s, &t)) < 0) break;
            if (t.type != FT_STRING && t.type != FT_WORD) { r = foam_fail(&s, &t, "a file name"); break; }
            snprintf(chem_file, chem_len, "%s", t.text);
            r = foam_expect(&s, ';');
        } else r = foam_skip_value(&s);
    }
    if (r < 0) snprintf(err, errlen, "%s", s.err);
    foam_close(&s);
    return r < 0 ? -1 : n;
}

/* OpenFOAM's file-name expansion of the forms a case uses for its chemistry file */
static void expand_case_path(const char *case_dir, const char *name, char *out, size_t len)
{
    if (!strncmp(name, "<constant>", 10)) snprintf(out, len, "%s/constant%s", case_dir, name + 10);
    else if (!strncmp(name, "<case>", 6)) snprintf(out, len, "%s%s", case_dir, name + 6);
    else if (!strncmp(name, "$FOAM_CASE", 10)) snprintf(out, len, "%s%s", case_dir, name + 10);
    else if (name[0] == '/') snprintf(out, len, "%s", name);
    else snprintf(out, len, "%s/%s", case_dir, name);
}

int bfb_case_species(const char *case_dir, char names[][BFB_SPECIES_NAME], int max, char *source,
                     size_t source_len, char *err, size_t errlen)
{
    char path[1200], chem[512] = "", chem_path[1800];
    if (source) source[0] = 0;
    snprintf(path, sizeof path, "%s/constant/thermophysicalProperties", case_dir);
    if (!foam_file_exists(path)) return 0;
    int n = scan_dictionary(path, names, max, chem, sizeof chem, err, errlen);
    if (n < 0) return -1;
    if (chem[0]) {
        expand_case_path(case_dir, chem, chem_path, sizeof chem_path);
        if (!foam_file_exists(chem_path)) {
            snprintf(err, errlen, "%s: foamChemistryFile \"%s\": %s does not exist", path, chem, chem_path);
            return -1;
        }
        int m = scan_dictionary(chem_path, names, max, NULL, 0, err, errlen);
        if (m < 0) return -1;
        if (m > 0) {
            if (source) snprintf(source, source_len, "%s", chem_path);
            return m;
        }
    }
    if (source) snprintf(source, source_len, "%s", path);
    return n;
}
