/* liggghtsBFB: Debian's LIGGGHTS 3.8 with BFBcoupling's styles.
 * It is LIGGGHTS's own main() with one step added: the styles are registered after
 * the instance is built (which parses -in, -var, -log, -echo, -screen, ...) and before
 * it reads the input.  Run it as 'liggghtsBFB -in in.script' or under mpirun. */
#include "bfbRegisterStyles.h"

#include "input.h"
#include "lammps.h"

#include <mpi.h>

int main(int argc, char **argv)
{
    MPI_Init(&argc, &argv);
    LAMMPS_NS::LAMMPS *lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    bfbRegisterStyles(lmp);
    lmp->input->file();
    delete lmp;
    MPI_Finalize();
    return 0;
}
