#include "bfbStyleError.h"

#include "error.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;

void bfbFlushOutput(LAMMPS *lmp)
{
    if (lmp->screen) std::fflush(lmp->screen);
    if (lmp->logfile) std::fflush(lmp->logfile);
    std::fflush(stdout);
    std::fflush(stderr);
}

void bfbFailAll(LAMMPS *lmp, const char *file, int line, const std::string &message)
{
    bfbFlushOutput(lmp);
    lmp->error->all(file, line, message.c_str());
    std::abort(); // error->all does not return
}

void bfbFailOne(LAMMPS *lmp, const char *file, int line, const std::string &message)
{
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    FILE *out = lmp->screen ? lmp->screen : stderr;
    std::fprintf(out, "ERROR on proc %d: %s (%s:%d)\n", me, message.c_str(), file, line);
    if (lmp->logfile) std::fprintf(lmp->logfile, "ERROR on proc %d: %s (%s:%d)\n", me, message.c_str(), file, line);
    bfbFlushOutput(lmp);
    MPI_Abort(lmp->world, 1);
    std::abort();
}

void bfbFailAllIfAny(LAMMPS *lmp, const char *file, int line, const std::string &localMessage)
{
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    // (0 if this rank has a message, rank): MINLOC finds the lowest rank with one
    int mine[2] = {localMessage.empty() ? 1 : 0, me}, first[2] = {1, 0};
    MPI_Allreduce(mine, first, 1, MPI_2INT, MPI_MINLOC, lmp->world);
    if (first[0] != 0) return;
    std::vector<char> text(1024, '\0');
    if (me == first[1]) localMessage.copy(text.data(), text.size() - 1);
    MPI_Bcast(text.data(), static_cast<int>(text.size()), MPI_CHAR, first[1], lmp->world);
    bfbFailAll(lmp, file, line, std::string(text.data()));
}

void bfbRefuseSecondInstance(LAMMPS *lmp, const Fix *fix, const char *why)
{
    const Modify *modify = lmp->modify;
    for (int f = 0; f < modify->nfix; ++f) {
        const Fix *other = modify->fix[f]; // null: the fix being replaced under its ID
        if (!other || other == fix || std::strcmp(other->style, fix->style)) continue;
        const std::string style = fix->style;
        bfbFailAll(lmp, __FILE__, __LINE__,
                   "fix " + style + ": ID '" + fix->id + "' would be a second fix " + style + " beside ID '" + other->id
                       + "': define at most one (" + why + ")");
    }
}
