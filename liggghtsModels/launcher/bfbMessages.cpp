#define _GNU_SOURCE 1
#include "bfbMessages.h"

#include "input.h"
#include "lammps.h"

#include <cstring>
#include <iostream>
#include <set>
#include <unistd.h>

using namespace LAMMPS_NS;

namespace {

// Input's position in its script is protected; an explicit instantiation may name
// protected members ([temp.explicit]/14), as bfbRegisterStyles does for Modify::fix_map.
template <typename Tag, typename Tag::type Member>
struct ExposeMember {
    friend typename Tag::type member(Tag) { return Member; }
};
struct InputLine { typedef char *Input::*type; friend type member(InputLine); };
struct InputNFile { typedef int Input::*type; friend type member(InputNFile); };
struct InputFiles { typedef FILE **Input::*type; friend type member(InputFiles); };
template struct ExposeMember<InputLine, &Input::line>;
template struct ExposeMember<InputNFile, &Input::nfile>;
template struct ExposeMember<InputFiles, &Input::infiles>;

// 1-based number of the line that ends at or contains byte offset-1 of the open file,
// counted with pread so that the stream's own position is left alone.
long lineAt(FILE *f, long offset)
{
    const int fd = fileno(f);
    if (fd < 0 || offset <= 0) return 0;
    long lines = 0, at = 0;
    char buf[65536], last = '\n';
    while (at < offset) {
        const long want = offset - at < long(sizeof buf) ? offset - at : long(sizeof buf);
        const ssize_t got = pread(fd, buf, size_t(want), at);
        if (got <= 0) break;
        for (ssize_t k = 0; k < got; ++k) lines += buf[k] == '\n';
        last = buf[got - 1];
        at += got;
    }
    // the offset is just past the command's newline, or at the end of an unterminated line
    return last == '\n' ? lines : lines + 1;
}

struct Screen {
    LAMMPS *lmp;
    bfbScreenMode mode;
    FILE *target;
    std::string script, prefix, pending;
    bool inError = false;
    std::set<std::string> warned;
};

void emit(Screen &s, const std::string &line, bool toLog, bool prefixed = true)
{
    // OpenFOAM's Info and C stdio share the descriptor: keep their order
    std::cout.flush();
    std::fflush(stdout);
    std::fprintf(s.target, "%s%s\n", prefixed ? s.prefix.c_str() : "", line.c_str());
    std::fflush(s.target);
    if (toLog && s.lmp->logfile) {
        std::fprintf(s.lmp->logfile, "%s\n", line.c_str());
        std::fflush(s.lmp->logfile);
    }
}

void handleLine(Screen &s, const std::string &line)
{
    const bool error = line.compare(0, 5, "ERROR") == 0;
    if (error) {
        // Error::all writes its line to the log itself; Error::one ("ERROR on proc") does not
        const bool oneRank = line.compare(0, 13, "ERROR on proc") == 0;
        emit(s, line, oneRank);
        const std::string where = bfbInputPosition(s.lmp, s.script);
        if (!where.empty()) emit(s, "    in " + where, true, false);
        s.inError = true;
        return;
    }
    if (s.inError) {
        // After its message LIGGGHTS 3.8 may print an uninitialised "special message":
        // pass on only text
        for (const unsigned char c : line) {
            if ((c < 0x20 && c != '\t') || c > 0x7e) return;
        }
        emit(s, line, false);
        return;
    }
    if (s.mode == BFB_SCREEN_ALL) {
        emit(s, line, false);
        return;
    }
    if (line.compare(0, 7, "WARNING") == 0 && s.warned.size() < 50 && s.warned.insert(line).second) {
        emit(s, line + (s.warned.size() == 50 ? " (further warnings only in the log)" : ""), false);
    }
}

ssize_t screenWrite(void *cookie, const char *buf, size_t size)
{
    Screen &s = *static_cast<Screen *>(cookie);
    s.pending.append(buf, size);
    size_t start = 0, nl;
    while ((nl = s.pending.find('\n', start)) != std::string::npos) {
        handleLine(s, s.pending.substr(start, nl - start));
        start = nl + 1;
    }
    s.pending.erase(0, start);
    return ssize_t(size);
}

int screenClose(void *cookie)
{
    Screen *s = static_cast<Screen *>(cookie);
    if (!s->pending.empty()) handleLine(*s, s->pending);
    // The target belongs to whoever opened it (LIGGGHTS's universe for a -screen file)
    std::fflush(s->target);
    delete s;
    return 0;
}

} // namespace


std::string bfbInputPosition(LAMMPS *lmp, const std::string &script)
{
    Input *in = lmp->input;
    if (!in) return "";
    const char *text = in->*member(InputLine());
    std::string command = text ? text : "";
    while (!command.empty() && (command.back() == '\n' || command.back() == ' ')) command.pop_back();
    if (command.size() > 300) command = command.substr(0, 300) + " ...";
    const int nfile = in->*member(InputNFile());
    FILE **files = in->*member(InputFiles());
    if (nfile >= 1 && files && files[nfile - 1]) {
        const long line = lineAt(files[nfile - 1], std::ftell(files[nfile - 1]));
        const std::string file = nfile == 1 && !script.empty() ? script : "a file included by " + script;
        return file + ", line " + std::to_string(line) + ": " + command;
    }
    if (command.empty()) return "";
    return "the command '" + command + "'";
}


void bfbForwardMessages(LAMMPS *lmp, bfbScreenMode mode, FILE *target, const std::string &script,
                        const std::string &prefix)
{
    Screen *s = new Screen;
    s->lmp = lmp;
    s->mode = mode;
    s->target = target;
    s->script = script;
    s->prefix = prefix;
    cookie_io_functions_t io = {nullptr, screenWrite, nullptr, screenClose};
    FILE *f = fopencookie(s, "w", io);
    if (!f) {
        delete s;
        return;
    }
    std::setvbuf(f, nullptr, _IOLBF, 0);
    lmp->screen = f;
}
