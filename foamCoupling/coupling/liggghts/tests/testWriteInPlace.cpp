// liggghtsInstance's restart write in place, on 2 ranks: the coupling's DEM runs chunks
// with 'run N pre no post no', so a write between two chunks must leave the atoms, their
// ghosts and the neighbour lists as they are.  Checks, for both pair styles:
//   - a write after a chunk whose last step re-neighboured changes nothing: the next
//     chunk's end state is bit-identical to that of the same chunks without the write;
//   - after a chunk that did not end with a re-neighbouring, the write is refused;
//   - the file holds the state at the write: read back, every atom's position and
//     velocity are those of the write's step, to the bit;
//   - and that the scene exercises what the in-place write avoids: LIGGGHTS's own
//     write_restart command between two such chunks (it migrates the atoms and rebuilds
//     the ghosts, and the next chunk starts from stale neighbour lists) changes the end
//     state by more than the atoms' own displacement.
// usage: mpirun -np 2 testWriteInPlace INPUT_SCRIPT WORK_DIRECTORY
#include "liggghtsInstance.H"

#include "bfbCheck.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{

const long stepsBeforeWrite = 1000, stepsAfterWrite = 1000;

// Every atom's position and velocity, all ranks, in the order of the atom ids
struct atomState
{
    std::vector<double> x, v;
};

atomState gather(const Foam::bfb::liggghtsInstance& dem)
{
    std::vector<long> id;
    std::vector<double> x, v;
    dem.ids(id);
    dem.positions(x);
    dem.velocities(v);
    int n = int(id.size()), nRanks = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &nRanks);
    std::vector<int> counts(nRanks), offsets(nRanks, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 1; r < nRanks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    const int total = offsets.back() + counts.back();
    std::vector<long> allId(total);
    MPI_Allgatherv(id.data(), n, MPI_LONG, allId.data(), counts.data(), offsets.data(), MPI_LONG,
                   MPI_COMM_WORLD);
    std::vector<int> counts3(nRanks), offsets3(nRanks);
    for (int r = 0; r < nRanks; ++r)
    {
        counts3[r] = 3*counts[r];
        offsets3[r] = 3*offsets[r];
    }
    std::vector<double> allX(3*size_t(total)), allV(3*size_t(total));
    MPI_Allgatherv(x.data(), 3*n, MPI_DOUBLE, allX.data(), counts3.data(), offsets3.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
    MPI_Allgatherv(v.data(), 3*n, MPI_DOUBLE, allV.data(), counts3.data(), offsets3.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
    atomState s;
    s.x.resize(3*size_t(total));
    s.v.resize(3*size_t(total));
    for (int k = 0; k < total; ++k)
    {
        const long i = allId[k] - 1;  // ids 1..N
        for (int d = 0; d < 3; ++d)
        {
            s.x[3*i + d] = allX[3*k + d];
            s.v[3*i + d] = allV[3*k + d];
        }
    }
    return s;
}

double largestDifference(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size()) return 1e300;
    double d = 0;
    for (size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
    return d;
}

struct chunksResult
{
    atomState atWrite, atEnd;
    bool written = false;
};

// 'run 0', a chunk of stepsBeforeWrite (its last step re-neighbouring if asked), the
// restart write (if a file is given) and a chunk of stepsAfterWrite
chunksResult runChunks
(
    const std::string& script, const std::string& log, const std::string& lsd,
    bool reneighbourAtEnd, const std::string& restartFile, bool writeCommand = false
)
{
    Foam::bfb::liggghtsInstance dem(script, log, {{"lsd", lsd}});
    dem.command("run 0");
    chunksResult r;
    dem.run(stepsBeforeWrite, reneighbourAtEnd);
    r.atWrite = gather(dem);
    if (writeCommand)
    {
        dem.command("write_restart " + restartFile);
        r.written = true;
    }
    else if (!restartFile.empty())
    {
        r.written = dem.writeRestart(restartFile);
    }
    dem.run(stepsAfterWrite);
    r.atEnd = gather(dem);
    return r;
}

}  // namespace


int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (argc != 3)
    {
        if (rank == 0) std::fprintf(stderr, "usage: testWriteInPlace INPUT_SCRIPT WORK_DIRECTORY\n");
        MPI_Finalize();
        return 2;
    }
    const std::string script = argv[1], dir = argv[2];
    for (const std::string lsd : {"1", "0"})
    {
        const std::string style = lsd == "1" ? "gran/lsd" : "hooke/stiffness";
        const std::string file = dir + "/restart.lsd" + lsd;
        const chunksResult written = runChunks(script, dir + "/log.written" + lsd, lsd, true, file);
        const chunksResult plain = runChunks(script, dir + "/log.plain" + lsd, lsd, true, "");
        BFB_CHECK(written.written);
        const double dx = largestDifference(written.atEnd.x, plain.atEnd.x);
        const double dv = largestDifference(written.atEnd.v, plain.atEnd.v);
        const double moved = largestDifference(written.atEnd.x, written.atWrite.x);
        BFB_CHECK(dx == 0.0 && dv == 0.0);
        BFB_CHECK(moved > 2e-5);  // the atoms went further than the skin: re-neighbourings
        if (rank == 0)
        {
            std::printf("%s, %zu atoms: %ld steps after the write, positions and velocities against "
                        "the run without it differ by %.3g m, %.3g m/s at most (0 expected); the "
                        "atoms moved up to %.3g m\n",
                        style.c_str(), written.atEnd.x.size()/3, stepsAfterWrite, dx, dv, moved);
        }

        // LIGGGHTS's write_restart command between chunks that end anywhere
        {
            const chunksResult command =
                runChunks(script, dir + "/log.command" + lsd, lsd, false, dir + "/restart.command", true);
            const chunksResult uninterrupted = runChunks(script, dir + "/log.uninterrupted" + lsd, lsd, false, "");
            const double cx = largestDifference(command.atEnd.x, uninterrupted.atEnd.x);
            const double cv = largestDifference(command.atEnd.v, uninterrupted.atEnd.v);
            BFB_CHECK(cx > 1e-5);
            if (rank == 0)
            {
                std::printf("%s: with LIGGGHTS's write_restart command instead, the end state "
                            "differs by %.3g m, %.3g m/s (stale neighbour lists)\n",
                            style.c_str(), cx, cv);
            }
        }

        // A chunk that did not end with a re-neighbouring: the write is refused
        {
            Foam::bfb::liggghtsInstance dem(script, dir + "/log.refused" + lsd, {{"lsd", lsd}});
            dem.command("run 0");
            dem.run(stepsBeforeWrite - 1, false);
            const bool refused = !dem.writeRestart(dir + "/restart.refused");
            BFB_CHECK(refused);
            std::FILE* f = std::fopen((dir + "/restart.refused").c_str(), "rb");
            BFB_CHECK(f == nullptr);
            if (f) std::fclose(f);
            if (rank == 0)
            {
                std::printf("%s: a write after a chunk that did not re-neighbour at its end is "
                            "refused: %s\n", style.c_str(), refused ? "yes" : "NO");
            }
        }

        // The file holds the state of the write's step
        {
            Foam::bfb::liggghtsInstance dem(script, dir + "/log.read" + lsd, {{"lsd", lsd}, {"fromRestart", "1"}, {"restart", file}});
            dem.command("run 0");
            const atomState read = gather(dem);
            const double rx = largestDifference(read.x, written.atWrite.x);
            const double rv = largestDifference(read.v, written.atWrite.v);
            BFB_CHECK(rx == 0.0 && rv == 0.0);
            if (rank == 0)
            {
                std::printf("%s: read back, positions and velocities differ from the write's "
                            "step by %.3g m, %.3g m/s (0 expected)\n", style.c_str(), rx, rv);
            }
        }
    }
    const int failed = bfb_check_failed;
    int anyFailed = 0;
    MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    const int code = rank == 0 ? bfb_check_summary("coupling_write_in_place") : 0;
    MPI_Finalize();
    return anyFailed ? 1 : code;
}
