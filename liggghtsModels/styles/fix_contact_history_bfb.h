/* The contact history of LIGGGHTS's granular pair styles (fix style 'contacthistory',
 * created by the pair style itself), extended to pair_style gran/lsd.
 *
 * LIGGGHTS 3.8's FixContactHistory::init finds its pair style by the exact name "gran"
 * and dereferences NULL for any other name, and Neighbor finds the history by the fix
 * style "contacthistory".  So this class takes that style's place in the fix map: with
 * LIGGGHTS's own 'pair_style gran ...' its init is the base class's, unchanged; with
 * gran/lsd it connects the history to that pair style.  Everything else (re-neighbouring,
 * migration between ranks, restart files) is FixContactHistory's own. */
#ifndef BFB_FIX_CONTACT_HISTORY_BFB_H
#define BFB_FIX_CONTACT_HISTORY_BFB_H

#include "fix_contact_history.h"

namespace LAMMPS_NS {

class FixContactHistoryBfb : public FixContactHistory {
public:
    FixContactHistoryBfb(class LAMMPS *lmp, int narg, char **arg) : FixContactHistory(lmp, narg, arg) {}
    void init() override;
};

} // namespace LAMMPS_NS

#endif
