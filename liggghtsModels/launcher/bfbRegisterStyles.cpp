/* The one place where BFBcoupling's styles are registered: one line per style below.
 *
 * Modify::fix_map is private.  An explicit template instantiation may name a private
 * member ([temp.explicit]/14 of C++11: the usual access checking rules do not apply
 * to names used to specify explicit instantiations), so the template below captures
 * the member pointer &Modify::fix_map in a friend function defined at instantiation;
 * the same for the protected Input::command_map, where read_restart and write_restart
 * are replaced by checked and atomic ones.  Force::pair_map is public and needs no
 * such step. */
#include "bfbRegisterStyles.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include "bfbRestartCommands.h"

#include "fix_bfb_exchange.h"
#include "fix_contact_history_bfb.h"
#include "fix_contact_lsd.h"
#include "fix_heat_gran_bfb.h"
#include "fix_nve_sphere_bfb.h"
#include "pair_gran_lsd.h"

#include <map>
#include <string>

using namespace LAMMPS_NS;

namespace {

typedef Fix *(*FixCreator)(LAMMPS *, int, char **);
typedef std::map<std::string, FixCreator> FixMap;

// Tag type naming the private member Modify::fix_map.
struct ModifyFixMap {
    typedef FixMap *Modify::*type;
    friend type member(ModifyFixMap);
};

typedef void (*CommandCreator)(LAMMPS *, int, char **);
typedef std::map<std::string, CommandCreator> CommandMap;

// Tag type naming the protected member Input::command_map.
struct InputCommandMap {
    typedef CommandMap *Input::*type;
    friend type member(InputCommandMap);
};

template <typename Tag, typename Tag::type Member>
struct ExposeMember {
    friend typename Tag::type member(Tag) { return Member; }
};
template struct ExposeMember<ModifyFixMap, &Modify::fix_map>;
template struct ExposeMember<InputCommandMap, &Input::command_map>;

template <typename T>
Pair *createPair(LAMMPS *lmp) { return new T(lmp); }

template <typename T>
Fix *createFix(LAMMPS *lmp, int narg, char **arg) { return new T(lmp, narg, arg); }

const char *const styleNames[] = {
    "fix contact/lsd",
    "fix bfb/exchange",
    "fix heat/gran/bfb",
    "fix nve/sphere/bfb",
    "pair gran/lsd",
    "fix contacthistory (also for gran/lsd)",
    "command read_restart (checked)",
    "command write_restart (atomic)",
    nullptr
};

} // namespace

void bfbRegisterStyles(LAMMPS *lmp)
{
    FixMap &fixes = *(lmp->modify->*member(ModifyFixMap()));
    fixes["contact/lsd"] = &createFix<FixContactLsd>;
    fixes["bfb/exchange"] = &createFix<FixBfbExchange>;
    fixes["heat/gran/bfb"] = &createFix<FixHeatGranBfb>;
    fixes["nve/sphere/bfb"] = &createFix<FixNveSphereBfb>;
    (*lmp->force->pair_map)["gran/lsd"] = &createPair<PairGranLsd>;
    // LIGGGHTS's contact history knows only pair styles named "gran" (fix_contact_history_bfb.h)
    fixes["contacthistory"] = &createFix<FixContactHistoryBfb>;
    // A cut restart file must stop the run with its name, not hang it (bfbRestartCommands.h)
    CommandMap &commands = *(lmp->input->*member(InputCommandMap()));
    commands["read_restart"] = &bfbReadRestartCommand;
    commands["write_restart"] = &bfbWriteRestartCommand;
}

extern "C" int bfb_liggghts_register_styles(void *lmp)
{
    if (!lmp) return 1;
    bfbRegisterStyles(static_cast<LAMMPS *>(lmp));
    return 0;
}

extern "C" const char *const *bfb_liggghts_style_names(void) { return styleNames; }
