/* bfbWriteTimes.h -- which write times of a coupled case are complete.
 *
 * OpenFOAM writes a time directory in place, each rank its own processor<N>/<time>,
 * and LIGGGHTS writes the matching DEM/restart.<time>: a crash or a wall-time kill
 * in the middle leaves a time that looks whole to OpenFOAM's latestTime but is not.
 * The coupled solver therefore
 *   - removes <case>/<time>/bfbWriteComplete before it writes a time (a rewrite of a
 *     time is incomplete until it ends), and
 *   - writes that marker last, once every rank has written its fields and the DEM
 *     restart has been renamed into place (bfb_write_times_mark).
 * A time is complete when its marker reads back, names the time, the DEM restart
 * it recorded is whole (bfbRestartFile.h) with the size recorded, and every
 * processor directory the marker counts holds the time.  The case's first time
 * (its initial fields, never written by the solver) is where a case without any
 * complete write time starts.
 *
 * bfb_write_times_latest finds the time to restart from; with quarantine set it moves
 * the later, incomplete times out of OpenFOAM's way (into <case>/incompleteTimes/) so
 * that 'startFrom latestTime' and every OpenFOAM utility see the same latest time.
 * The solver, the study driver and chained jobs (the bfbLatestTime command) all use it.
 */
#ifndef BFB_WRITE_TIMES_H
#define BFB_WRITE_TIMES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BFB_WRITE_COMPLETE_FILE "bfbWriteComplete"
#define BFB_INCOMPLETE_TIMES_DIR "incompleteTimes"

/* Removes <case>/<time>/bfbWriteComplete (absent is fine).  BFB_OK or BFB_EIO. */
int bfb_write_times_unmark(const char *case_dir, const char *time_name, char *message,
                           size_t message_size);

/* Writes <case>/<time>/bfbWriteComplete (temporary file, fsync, rename) recording the
 * rank count and the DEM restart (path relative to the case, "" for none) with its
 * size now.  BFB_OK, BFB_EINVAL (the restart is missing) or BFB_EIO. */
int bfb_write_times_mark(const char *case_dir, const char *time_name, int n_procs,
                         const char *dem_restart, char *message, size_t message_size);

/* Why <time> is or is not complete: BFB_OK if complete, else BFB_ENOTFOUND with the
 * reason in message. */
int bfb_write_times_check(const char *case_dir, const char *time_name, char *message,
                          size_t message_size);

/* The time to restart from: the latest complete write time, else the case's first
 * time (*is_initial = 1).  report gets one line per time looked at ("0.03: skipped,
 * <reason>" ... "0.02: complete, chosen").  With quarantine, each later incomplete
 * time is moved to <case>/incompleteTimes/<time>[.<n>]/ (its root directory,
 * processor<N>/<time> and DEM/restart.<time>), said in report.  Returns BFB_OK,
 * BFB_ENOTFOUND (no time directory at all) or BFB_EIO (a move failed). */
int bfb_write_times_latest(const char *case_dir, int quarantine, char *time_out,
                           size_t time_size, int *is_initial, char *report,
                           size_t report_size);

#ifdef __cplusplus
}
#endif
#endif
