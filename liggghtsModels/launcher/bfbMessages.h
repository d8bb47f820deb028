/* LIGGGHTS's error messages, delivered whatever happens next.
 *
 * LIGGGHTS writes an error to its 'screen' and then exits (Error::all, every rank) or
 * calls MPI_Abort (Error::one, one rank): with the screen off (the coupled solver runs
 * it with -screen none), on a rank other than 0 (which has no screen) or with stdout
 * redirected to a file (fully buffered, lost at the abort), the reason never reaches
 * the user.  bfbForwardMessages replaces the instance's screen on every rank by a
 * line-buffered stream that
 *   - passes every line on (mode BFB_SCREEN_ALL: liggghtsBFB's rank 0 terminal), or
 *     only the ERROR lines and the first of each distinct WARNING (BFB_SCREEN_ERRORS:
 *     the solver, and the ranks other than 0);
 *   - adds to an ERROR the input script and line being executed (or the command the
 *     caller ran), and writes it to the log file too;
 *   - flushes each line at once, so an abort loses nothing. */
#ifndef BFB_MESSAGES_H
#define BFB_MESSAGES_H

#include <cstdio>
#include <string>

namespace LAMMPS_NS { class LAMMPS; }

enum bfbScreenMode { BFB_SCREEN_ALL, BFB_SCREEN_ERRORS };

// Installs the forwarding screen on this rank.  target: where lines go (stdout or
// stderr, or the file the user gave as -screen); script: the top input script's path,
// for the line numbers; prefix: put before forwarded lines (e.g. "LIGGGHTS: ").
void bfbForwardMessages(LAMMPS_NS::LAMMPS *lmp, bfbScreenMode mode, std::FILE *target,
                        const std::string &script, const std::string &prefix);

// Where LIGGGHTS is in its input: "DEM/in.liggghts, line 12: fix ..." or "the command
// 'run 20'" (rank 0; empty elsewhere).
std::string bfbInputPosition(LAMMPS_NS::LAMMPS *lmp, const std::string &script);

#endif
