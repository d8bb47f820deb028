#include "fix_contact_history_bfb.h"

#include "bfbStyleError.h"
#include "pair_gran_lsd.h"

#include "atom.h"
#include "force.h"

#include <cstring>

using namespace LAMMPS_NS;

void FixContactHistoryBfb::init()
{
    PairGranLsd *lsd = std::strcmp(style, "contacthistory") == 0
                           ? dynamic_cast<PairGranLsd *>(force->pair_match("gran/lsd", 1))
                           : nullptr;
    if (!lsd) {
        FixContactHistory::init(); // LIGGGHTS's own pair styles
        return;
    }
    if (atom->tag_enable == 0) bfbFailAll(lmp, FLERR, "pair_style gran/lsd: the contact history needs atom IDs");
    if (dnum_ != lsd->dnum())
        bfbFailAll(lmp, FLERR, "pair_style gran/lsd: fix contacthistory holds a different number of "
                               "history values than the pair style (a second granular pair style?)");
    pair_gran_ = lsd;
    int dim = 0;
    computeflag_ = static_cast<int *>(lsd->extract("computeflag", dim));
    allocate_pages();
}
