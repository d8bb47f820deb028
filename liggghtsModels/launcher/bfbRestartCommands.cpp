#include "bfbRestartCommands.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"
#include "modify.h"
#include "neighbor.h"
#include "read_restart.h"
#include "update.h"
#include "write_restart.h"

extern "C" {
#include "bfbRestartFile.h"
}

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <mpi.h>
#include <string>
#include <unistd.h>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// Rank 0's string to every rank
std::string broadcast(LAMMPS *lmp, std::string s)
{
    int n = int(s.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, lmp->world);
    s.resize(size_t(n));
    if (n > 0) MPI_Bcast(&s[0], n, MPI_CHAR, 0, lmp->world);
    return s;
}

// The file a '*' pattern names: the one with the highest integer in place of '*',
// LIGGGHTS's own rule.  Empty if none matches.
std::string resolveStar(const std::string &pattern)
{
    const size_t slash = pattern.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : pattern.substr(0, slash);
    const std::string name = slash == std::string::npos ? pattern : pattern.substr(slash + 1);
    const size_t star = name.find('*');
    if (star == std::string::npos) return pattern;
    const std::string begin = name.substr(0, star), end = name.substr(star + 1);
    DIR *d = opendir(dir.c_str());
    if (!d) return "";
    long long best = -1;
    std::string bestName;
    while (const dirent *e = readdir(d)) {
        const std::string f = e->d_name;
        if (f.size() <= begin.size() + end.size() || f.compare(0, begin.size(), begin) != 0 ||
            f.compare(f.size() - end.size(), end.size(), end) != 0) continue;
        const std::string middle = f.substr(begin.size(), f.size() - begin.size() - end.size());
        if (middle.find_first_not_of("0123456789") != std::string::npos) continue;
        const long long v = std::atoll(middle.c_str());
        if (v > best) { best = v; bestName = f; }
    }
    closedir(d);
    if (best < 0) return "";
    return slash == std::string::npos ? bestName : dir + "/" + bestName;
}

// Temporaries of earlier writes of the same file that were killed before their rename
void removeStaleTemporaries(const std::string &file)
{
    const size_t slash = file.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : file.substr(0, slash);
    const std::string stem = (slash == std::string::npos ? file : file.substr(slash + 1)) + ".tmp.";
    DIR *d = opendir(dir.c_str());
    if (!d) return;
    std::vector<std::string> stale;
    while (const dirent *e = readdir(d)) {
        const std::string f = e->d_name;
        if (f.compare(0, stem.size(), stem) == 0 && f.size() > stem.size() &&
            f.find_first_not_of("0123456789", stem.size()) == std::string::npos) {
            stale.push_back(dir + "/" + f);
        }
    }
    closedir(d);
    for (const auto &f : stale) std::remove(f.c_str());
}

bool syncFile(const std::string &path)
{
    const int fd = open(path.c_str(), O_RDONLY);
    if (fd < 0) return false;
    const bool ok = fsync(fd) == 0;
    close(fd);
    return ok;
}

void syncDirectoryOf(const std::string &path)
{
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
    const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
}

} // namespace


void bfbReadRestartCommand(LAMMPS *lmp, int narg, char **arg)
{
    if (narg != 1 || std::strchr(arg[0], '%')) {
        ReadRestart(lmp).command(narg, arg);   // LIGGGHTS's own usage errors and per-rank files
        return;
    }
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    std::string file = arg[0], problem;
    if (me == 0) {
        if (file.find('*') != std::string::npos) {
            const std::string found = resolveStar(file);
            if (found.empty()) problem = "read_restart " + file + ": no file matches the pattern";
            file = found;
        }
        if (problem.empty()) {
            char message[1024];
            bfb_restart_info info;
            if (bfb_restart_check(file.c_str(), &info, message, sizeof message) != BFB_RESTART_OK) {
                problem = std::string("read_restart: ") + message;
            }
        }
    }
    problem = broadcast(lmp, problem);
    if (!problem.empty()) lmp->error->all(FLERR, problem.c_str());
    file = broadcast(lmp, file);
    std::vector<char> name(file.begin(), file.end());
    name.push_back('\0');
    char *args[1] = {name.data()};
    ReadRestart(lmp).command(1, args);
}


namespace {

// Writes FILE atomically: writeTo(temporary) on every rank, then rank 0 flushes the
// temporary and renames it to FILE.  A '*' in FILE is the current step, as in LIGGGHTS.
template <class WriteTo>
void writeAtomically(LAMMPS *lmp, const char *name, WriteTo writeTo)
{
    int me = 0;
    MPI_Comm_rank(lmp->world, &me);
    std::string file = name;
    const size_t star = file.find('*');
    if (star != std::string::npos) {
        file.replace(star, 1, std::to_string(static_cast<long long>(lmp->update->ntimestep)));
    }
    // Rank 0 writes the single file: its process id makes the temporary name unique
    long pid = long(getpid());
    MPI_Bcast(&pid, 1, MPI_LONG, 0, lmp->world);
    const std::string temporary = file + ".tmp." + std::to_string(pid);
    if (me == 0) removeStaleTemporaries(file);
    writeTo(temporary);
    std::string problem;
    if (me == 0) {
        if (!syncFile(temporary)) {
            problem = "write_restart " + file + ": cannot flush " + temporary + " to disk: " +
                      std::strerror(errno);
        } else if (std::rename(temporary.c_str(), file.c_str()) != 0) {
            problem = "write_restart " + file + ": cannot rename " + temporary + " to it: " +
                      std::strerror(errno);
        } else {
            syncDirectoryOf(file);
        }
        if (!problem.empty()) std::remove(temporary.c_str());
    }
    problem = broadcast(lmp, problem);
    if (!problem.empty()) lmp->error->all(FLERR, problem.c_str());
}

} // namespace


void bfbWriteRestartCommand(LAMMPS *lmp, int narg, char **arg)
{
    if (narg < 1 || std::strchr(arg[0], '%')) {
        WriteRestart(lmp).command(narg, arg);
        return;
    }
    writeAtomically(lmp, arg[0], [&](const std::string &temporary) {
        std::vector<std::vector<char>> copies;
        std::vector<char *> args;
        for (int i = 0; i < narg; ++i) {
            const std::string a = i == 0 ? temporary : std::string(arg[i]);
            copies.emplace_back(a.begin(), a.end());
            copies.back().push_back('\0');
        }
        for (auto &c : copies) args.push_back(c.data());
        WriteRestart(lmp).command(narg, args.data());
    });
}


bool bfbWriteRestartAtReneighbour(LAMMPS *lmp, const char *file)
{
    // neighbor->ago is 0 from the build of this step to the next step's check
    if (lmp->neighbor->ago != 0) return false;
    writeAtomically(lmp, file, [&](const std::string &temporary) {
        // The contact history lives in the neighbour lists between re-neighbourings: the
        // per-atom copy that the file stores is refreshed here, as write_restart does.
        lmp->modify->setup_pre_exchange();
        std::vector<char> name(temporary.begin(), temporary.end());
        name.push_back('\0');
        WriteRestart(lmp).write(name.data());
    });
    return true;
}
