/* How BFBcoupling's styles stop a run, so that the message always arrives: with stdout
 * redirected to a file (fully buffered), under mpirun, and from any rank.
 *
 * bfbFailAll: every rank of the world calls it with the same message (a bad argument, a
 *   setting checked in init()).  screen and logfile are flushed, then LIGGGHTS's
 *   error->all prints the message on rank 0 and exits through MPI_Finalize.
 * bfbFailOne: one rank alone found the problem (its own atoms).  LIGGGHTS's error->one
 *   prints only to the rank's screen, which is NULL on ranks > 0, and MPI_Abort then drops
 *   whatever stdout still buffers; so this one writes "ERROR on proc N: ..." itself to
 *   the rank's screen (stderr where it has none) and logfile, flushes them, and aborts
 *   the world.
 * Both take FLERR's file and line of the caller. */
#ifndef BFB_STYLE_ERROR_H
#define BFB_STYLE_ERROR_H

#include <string>

namespace LAMMPS_NS { class LAMMPS; class Fix; }

[[noreturn]] void bfbFailAll(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const std::string &message);
[[noreturn]] void bfbFailOne(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const std::string &message);

/* Flushes the screen and logfile of this rank (before anything that may abort). */
void bfbFlushOutput(LAMMPS_NS::LAMMPS *lmp);

/* Every rank calls it with its own message, "" if it found nothing: if any rank has one,
 * the lowest such rank's message stops all with bfbFailAll (one MPI_Allreduce, and a
 * broadcast only then).  For checks of local atoms that all ranks make at the same point. */
void bfbFailAllIfAny(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const std::string &localMessage);

/* For a fix style of which a script may hold one: from its constructor, stops with an
 * error naming both IDs if another fix of the style exists (a fix redefined under its own
 * ID is not one: LIGGGHTS deletes the old one first).  why: the reason, for the message. */
void bfbRefuseSecondInstance(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::Fix *fix, const char *why);

#endif
