#include "fix_nve_sphere_bfb.h"

#include "bfbStyleError.h"

#include "atom.h"
#include "domain.h"
#include "force.h"
#include "modify.h"
#include "update.h"

extern "C" {
#include "bfbFixArgs.h"
}

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixNveSphereBfb::FixNveSphereBfb(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg), step_(), cacheDt_(-1.0)
{
    if (!atom->sphere_flag || !atom->rmass_flag)
        bfbFailAll(lmp, FLERR, "fix nve/sphere/bfb needs atom_style sphere or granular (per-atom radius and mass)");
    bfb_nve_sphere_args a;
    char message[BFB_ARGS_MESSAGE_SIZE];
    if (bfb_nve_sphere_args_parse(narg - 3, arg + 3, domain->dimension, &a, message, sizeof message))
        bfbFailAll(lmp, FLERR, message);
    step_.accelerate = a.gravity;
    for (int k = 0; k < 3; ++k) step_.acceleration[k] = a.acceleration[k];
    time_integrate = 1;
}

int FixNveSphereBfb::setmask() { return INITIAL_INTEGRATE | FINAL_INTEGRATE; }

void FixNveSphereBfb::init()
{
    // Its gravity is not in f: a fix gravity would add the weight twice, and bfb/exchange
    // recovers the step from f.
    if (step_.accelerate)
        for (int f = 0; f < modify->nfix; ++f) {
            const char *other = modify->fix[f]->style;
            if (!std::strcmp(other, "gravity") || !std::strcmp(other, "bfb/exchange"))
                bfbFailAll(lmp, FLERR, std::string("fix nve/sphere/bfb: it has 'gravity' and fix ") +
                                           modify->fix[f]->id + " (" + other + ") " +
                                           (other[0] == 'g' ? "adds the weight too: use one of them"
                                                            : "integrates the particles itself: give bfb/exchange "
                                                              "the gravity and leave nve/sphere/bfb out"));
        }
    // nve/sphere's check: no point particles (they would divide by zero).
    const int *mask = atom->mask;
    const double *radius = atom->radius;
    for (int i = 0; i < atom->nlocal; ++i)
        if ((mask[i] & groupbit) && !(radius[i] > 0.0))
            bfbFailOne(lmp, FLERR, "fix nve/sphere/bfb: atom " + std::to_string(atom->tag[i]) +
                                       " has radius 0; it integrates finite-size spheres only");
    reset_dt();
}

void FixNveSphereBfb::reset_dt()
{
    // As FixNVE: dtv = dt, dtf = dt/2 ftm2v (1 in units si).
    step_.dt = update->dt;
    step_.half_dt = 0.5 * update->dt * force->ftm2v;
    step_.inertia_factor = domain->dimension == 2 ? 0.5 : 0.4;
}

int FixNveSphereBfb::integratedCount() const
{
    // nve/sphere's rule: a fix on the first group integrates the first atoms only.
    return igroup == atom->firstgroup ? atom->nfirst : atom->nlocal;
}

void FixNveSphereBfb::prepareStep()
{
    const int n = atom->nlocal;
    if (step_.dt != update->dt) reset_dt();
    if (static_cast<int>(cache_.size()) < n || cacheDt_ != step_.half_dt) {
        // new rows (and all rows, for a new step size) are filled on first use
        if (cacheDt_ != step_.half_dt) cache_.clear();
        const size_t old = cache_.size();
        cache_.resize(static_cast<size_t>(n) + n / 4 + 16);
        bfb_sphere_scales_clear(cache_.data() + old, static_cast<int>(cache_.size() - old));
        cacheDt_ = step_.half_dt;
    }
}

void FixNveSphereBfb::initial_integrate(int)
{
    prepareStep();
    const int n = integratedCount();
    if (n == 0) return;
    bfb_sphere_initial(&step_, n, atom->mask, groupbit, atom->rmass, atom->radius, atom->f[0], atom->torque[0],
                       cache_.data(), atom->x[0], atom->v[0], atom->omega[0]);
}

void FixNveSphereBfb::final_integrate()
{
    prepareStep();
    const int n = integratedCount();
    if (n == 0) return;
    bfb_sphere_final(&step_, n, atom->mask, groupbit, atom->rmass, atom->radius, atom->f[0], atom->torque[0],
                     cache_.data(), atom->v[0], atom->omega[0]);
}
