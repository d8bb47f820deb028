#include "pair_gran_lsd.h"

#include "bfbStyleError.h"
#include "fix_contact_lsd.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cstring>
#include <mpi.h>
#include <string>

using namespace LAMMPS_NS;

namespace {
// "bfbLSD1" as a number: what the restart file records of this style's settings.
const int64_t kHashcode = 0x6266624C534431LL;
} // namespace

PairGranLsd::PairGranLsd(LAMMPS *lmp)
    : PairGran(lmp), ntypes1_(0), simd_(1), keepHistory_(0), contacts_(0), radiusCheckedAtBuild_(-1), radiusCheckedAtoms_(-1),
      uniformRadius_(0.0)
{
    // The shear displacement: 3 doubles per contact in LIGGGHTS's contact history,
    // antisymmetric (newton flag 1: the partner's copy is the negative).
    add_history_value("shearx", "1");
    add_history_value("sheary", "1");
    add_history_value("shearz", "1");
    cpl_enable = 0; // compute pair/gran/local then says the style does not support it
}

void PairGranLsd::settings(int narg, char **arg)
{
    simd_ = 1;
    keepHistory_ = 0;
    for (int k = 0; k < narg; k += 2) {
        const std::string key = arg[k];
        const char *value = k + 1 < narg ? arg[k + 1] : "";
        if (key == "simd" && (!std::strcmp(value, "yes") || !std::strcmp(value, "no"))) {
            simd_ = !std::strcmp(value, "yes");
            continue;
        }
        if (key == "history_reset" && (!std::strcmp(value, "contact") || !std::strcmp(value, "neighbor"))) {
            keepHistory_ = !std::strcmp(value, "neighbor");
            continue;
        }
        std::string msg = key == "simd"            ? "pair_style gran/lsd: 'simd' takes yes or no"
                          : key == "history_reset" ? "pair_style gran/lsd: 'history_reset' takes contact or neighbor"
                                                   : "pair_style gran/lsd: unknown keyword '" + key
                                                         + "' (allowed: simd yes|no, history_reset contact|neighbor); "
                                                           "k_n, k_t, e_n, e_t and mu are fix contact/lsd's keywords";
        bfbFailAll(lmp, FLERR, msg);
    }
}

void PairGranLsd::init_granular()
{
    const FixContactLsd *lsd = nullptr;
    for (int f = 0; f < modify->nfix; ++f) {
        if (std::strcmp(modify->fix[f]->style, "contact/lsd") == 0)
            lsd = dynamic_cast<const FixContactLsd *>(modify->fix[f]);
        // LIGGGHTS's check reads the models of 'pair_style gran' only
        if (std::strcmp(modify->fix[f]->style, "check/timestep/gran") == 0)
            bfbFailAll(lmp, FLERR,
                       std::string("fix ") + modify->fix[f]->id
                           + " check/timestep/gran works with LIGGGHTS's pair_style gran only; with pair_style "
                             "gran/lsd, fix contact/lsd checks the time step against t_col (its 'dt_fraction')");
    }
    if (!lsd)
        bfbFailAll(lmp, FLERR,
                   "pair_style gran/lsd needs fix contact/lsd (its k_n, e_n, mu per type pair): "
                   "'fix ID all contact/lsd kn <N/m> en <e> mu <mu> ...' before the run");
    ntypes1_ = atom->ntypes + 1;
    const size_t n = static_cast<size_t>(ntypes1_) * ntypes1_;
    kn_.assign(n, 0.0);
    kt_ = etaN_ = etaT_ = mu_ = kn_;
    lsd->fillContactTable(ntypes1_, kn_.data(), kt_.data(), etaN_.data(), etaT_.data(), mu_.data());
    wallType_.assign(ntypes1_, 0);
    for (int t = 1; t < ntypes1_; ++t) wallType_[t] = lsd->isWallType(t) ? 1 : 0;
    radiusCheckedAtBuild_ = -1; // a new run: the atoms' radii and types are checked again
}

bool PairGranLsd::contact_match(const std::string mtype, const std::string model)
{
    // The models whose physics this style reproduces.
    return (mtype == "surface" && model == "default") || (mtype == "normal" && model == "hooke/stiffness")
           || (mtype == "tangential" && model == "history") || (mtype == "cohesion" && model == "off")
           || (mtype == "rolling_friction" && model == "off");
}

int64_t PairGranLsd::hashcode() { return kHashcode; }

void PairGranLsd::write_restart_settings(FILE *fp)
{
    const int64_t h = kHashcode;
    fwrite(&h, sizeof h, 1, fp);
}

void PairGranLsd::read_restart_settings(FILE *fp, const int, const int)
{
    int64_t h = 0;
    int ok = 1;
    if (comm->me == 0) ok = fread(&h, sizeof h, 1, fp) == 1 && h == kHashcode;
    MPI_Bcast(&ok, 1, MPI_INT, 0, world);
    if (!ok) bfbFailAll(lmp, FLERR, "read_restart: the pair style settings in the file are not gran/lsd's");
}

void PairGranLsd::compute_force(int eflag, int vflag, int addflag)
{
    if (eflag || vflag) ev_setup(eflag, vflag);
    else evflag = vflag_fdotr = 0;
    (void)addflag; // no compute pair/gran/local (cpl_enable = 0)
    if (!listgranhistory) bfbFailAll(lmp, FLERR, "pair_style gran/lsd: no contact-history neighbour list");

    const bfb_lsd_contact_table table = {ntypes1_, kn_.data(), kt_.data(), etaN_.data(), etaT_.data(), mu_.data(), simd_, keepHistory_, wallType_.data()};
    const int nlocal = atom->nlocal;
    const int nall = nlocal + atom->nghost;
    // One radius for all (one size class): the kernel then reads none.  Radii change only
    // where atoms are inserted or set, after which LIGGGHTS re-neighbours: checked then.
    if (neighbor->ncalls != radiusCheckedAtBuild_ || nall != radiusCheckedAtoms_) {
        radiusCheckedAtBuild_ = neighbor->ncalls;
        radiusCheckedAtoms_ = nall;
        uniformRadius_ = nall > 0 ? atom->radius[0] : 0.0;
        for (int k = 1; k < nall && uniformRadius_ > 0.0; ++k)
            if (atom->radius[k] != uniformRadius_) uniformRadius_ = 0.0;
        if (!(uniformRadius_ > 0.0)) uniformRadius_ = 0.0;
        // the kernel skips the wall types' parameters: no particle may have one
        std::string bad;
        for (int k = 0; k < nlocal && bad.empty(); ++k)
            if (wallType_[atom->type[k]])
                bad = "pair_style gran/lsd: atom " + std::to_string(atom->tag[k]) + " has type "
                      + std::to_string(atom->type[k]) + ", a wall_type of fix contact/lsd (walls' types hold no particles)";
        bfbFailAllIfAny(lmp, FLERR, bad);
    }
    bfb_lsd_atoms atoms = {nall ? atom->x[0] : nullptr, nall ? atom->v[0] : nullptr,
                           nall ? atom->omega[0] : nullptr, atom->radius, atom->type,
                           nall ? atom->f[0] : nullptr, nall ? atom->torque[0] : nullptr, nlocal, uniformRadius_};
    const bfb_lsd_neighbors neighbors = {list->inum, list->ilist, list->numneigh, list->firstneigh,
                                         listgranhistory->firstneigh, listgranhistory->firstdouble, dnum()};

    bfb_lsd_contact_force *records = nullptr;
    long capacity = 0;
    if (evflag) { // the virial needs each contact's force: at most one per listed pair
        for (int ii = 0; ii < list->inum; ++ii) capacity += list->numneigh[list->ilist[ii]];
        if (records_.size() < static_cast<size_t>(capacity)) records_.resize(capacity);
        records = records_.data();
    }
    const int update_history = shearupdate() && computeflag();
    contacts_ = bfb_lsd_contacts_compute(&table, &atoms, &neighbors, update->dt, update_history, records, capacity);
    if (evflag)
        for (long k = 0; k < contacts_ && k < capacity; ++k) {
            const bfb_lsd_contact_force &c = records_[k];
            ev_tally_xyz(c.i, c.j, nlocal, force->newton_pair, 0.0, 0.0, c.f[0], c.f[1], c.f[2], c.delta[0],
                         c.delta[1], c.delta[2]);
        }
}
