/* bfbBubbles: the output set (bubbles.h5, bubbles_summary.csv, bubbles_averages.csv)
 * replaced as a whole, so that a killed run never leaves a new bubbles.h5 beside the
 * CSVs of an older run.
 *
 * Why a commit record and not a directory rename: the output directory is the user's
 * (-output may be any directory, even the case), so it cannot be swapped for a fresh one,
 * and three renames of fixed names are not atomic together. So every file is written in
 * full under "<name>.tmp.<pid>" and flushed to disk, then the manifest
 * bubbles_manifest.txt (run id, and each file's size and CRC-32) is renamed into place:
 * that rename is the commit. Only then are the files renamed to their names.
 *   - killed before the commit: the previous set and its manifest are untouched; the new
 *     run's temporary files are stale and the next run removes them;
 *   - killed after it: the next run finds the manifest's temporary files and completes
 *     the renames (roll forward), giving the new set.
 * A reader can tell at any moment: the set is complete when every file the manifest lists
 * has the listed size and CRC-32 (and bubbles.h5 the manifest's run_id attribute). CSV
 * formats are unchanged (the run id is in bubbles.h5 and the manifest only). */
#ifndef BFB_OUTSET_H
#define BFB_OUTSET_H

#include <stddef.h>

#define BFB_OUTSET_MANIFEST "bubbles_manifest.txt"
#define BFB_OUTSET_MAX 4

typedef struct {
    char name[64];
    char tmp[1300];
    long long size;
    unsigned long crc;
    int staged;
} bfb_outset_file;

typedef struct {
    char dir[1024];
    char run_id[80];
    long pid;
    int n;
    bfb_outset_file f[BFB_OUTSET_MAX];
} bfb_outset;

/* Before a run writes into dir (nothing when dir does not exist): completes a commit that
 * a killed run left half done, then removes stale temporary files of the set's names
 * ("<name>.tmp.<pid>" of a pid that no longer runs this program: pids are reused). 0, or
 * -1 (message printed). */
int bfb_outset_prepare(const char *dir);

/* A new set in dir with a fresh run id. */
void bfb_outset_begin(bfb_outset *s, const char *dir);
/* Registers name and returns the temporary path to write it to (for writers that open
 * the file themselves, e.g. HDF5); then call bfb_outset_staged. NULL when the set is full. */
const char *bfb_outset_tmp_path(bfb_outset *s, const char *name);
/* The registered file is written and closed: flush it to disk, note its size and CRC. */
int bfb_outset_staged(bfb_outset *s, const char *name);
/* Registers, writes and stages a text file. 0 or -1 (message printed). */
int bfb_outset_stage_text(bfb_outset *s, const char *name, const char *text, size_t len);
/* Manifest, commit, renames (above). 0 or -1 (message printed; then the set is abandoned). */
int bfb_outset_commit(bfb_outset *s);
/* Removes the temporary files of a set that will not be committed. */
void bfb_outset_abandon(bfb_outset *s);

/* Removes "<names[k]>.tmp.<pid>" in dir whose pid no longer runs this program (call it before this
 * process writes its own); the number removed (noted on stderr), or -1 when dir cannot be
 * read (no message: nothing to clean). */
int bfb_remove_stale_tmp(const char *dir, const char *const *names, int nnames);

/* Test hook: when the environment variable BFB_BUBBLES_TEST_KILL_AT equals stage, the
 * process kills itself with SIGKILL (no clean-up runs, as for kill -9). Stages:
 * "staged:<name>", "manifest-staged", "committed", "renamed:<name>". */
void bfb_test_kill_point(const char *stage);

#endif
