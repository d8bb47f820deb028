/* read_restart and write_restart that a crash cannot turn into a hang or a cut file.
 *
 * bfbRegisterStyles puts these in place of LIGGGHTS's own commands (same syntax):
 *   read_restart FILE    checks FILE first (bfbRestartFile.h: whole header, atom data
 *                        ending at the end of the file) and stops with an error naming
 *                        it; a '*' in FILE is resolved to the highest step on disk
 *                        first, as LIGGGHTS does, so that the file read is the file checked;
 *   write_restart FILE   writes FILE.tmp.<pid>, flushes it to disk and renames it to FILE:
 *                        a kill mid-write leaves the previous FILE (or none), never a cut one.
 * Per-rank files ('%' in FILE) and the periodic 'restart N' output go to LIGGGHTS's own
 * code unchanged. */
#ifndef BFB_RESTART_COMMANDS_H
#define BFB_RESTART_COMMANDS_H

namespace LAMMPS_NS { class LAMMPS; }

void bfbReadRestartCommand(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);
void bfbWriteRestartCommand(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg);

/* Writes the restart FILE atomically, as write_restart does, but in place: without the
 * command's re-initialisation, migration and ghost rebuild, which leave the neighbour
 * lists, their distance check and the per-atom forces of the next 'run ... pre no'
 * stale.  Only valid at the end of a step that re-neighboured (every atom in its
 * sub-domain and inside the box): returns false, writing nothing, otherwise. */
bool bfbWriteRestartAtReneighbour(LAMMPS_NS::LAMMPS *lmp, const char *file);

#endif
