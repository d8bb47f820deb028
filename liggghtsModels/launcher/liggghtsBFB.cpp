/* liggghtsBFB: Debian's LIGGGHTS 3.8 with BFBcoupling's styles.
 * It is LIGGGHTS's own main() with two steps added after the instance is built (which
 * parses -in, -var, -log, -echo, -screen, ...) and before it reads the input: the
 * styles are registered, and the screen of every rank is made to deliver LIGGGHTS's
 * errors with the script line, even when the output is redirected or the run aborts
 * (bfbMessages.h).  Run it as 'liggghtsBFB -in in.script' or under mpirun. */
#include "bfbMessages.h"
#include "bfbRegisterStyles.h"

#include "input.h"
#include "lammps.h"

#include <cstring>
#include <mpi.h>
#include <string>

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    std::string script = "the standard input";
    for (int i = 1; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "-in") || !std::strcmp(argv[i], "-i")) script = argv[i + 1];
    }
    LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    bfbRegisterStyles(lmp);
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    if (me == 0 && lmp->screen) {
        bfbForwardMessages(lmp, BFB_SCREEN_ALL, lmp->screen, script, "");
    } else {
        bfbForwardMessages(lmp, BFB_SCREEN_ERRORS, stderr, script, "");
    }
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
