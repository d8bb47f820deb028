#include "fix_contact_lsd.h"

#include "bfbStyleError.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

extern "C" {
#include "bfbFixArgs.h"
#include "bfbLsd.h"
}

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mpi.h>
#include <sstream>

using namespace LAMMPS_NS;

FixContactLsd::FixContactLsd(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg),
      ntypes_(atom->ntypes), kn_(-1.0), kt_(-1.0), en_(-1.0), et_(-1.0), mu_(-1.0), dtFraction_(50.0),
      minCollisionTime_(std::numeric_limits<double>::infinity())
{
    // One contact/lsd: a second would set the same property/global kn, kt, ... again.
    bfbRefuseSecondInstance(lmp, this, "it sets the property/global kn, kt, gamman_abs, gammat_abs, gamman, "
                                       "gammat and coefficientFriction of every type pair");
    bfb_contact_lsd_args a;
    char message[BFB_ARGS_MESSAGE_SIZE];
    const int status = bfb_contact_lsd_args_parse(narg - 3, arg + 3, ntypes_, &a, message, sizeof message);
    if (status != BFB_ARGS_OK) {
        bfb_contact_lsd_args_free(&a);
        bfbFailAll(lmp, FLERR, message);
    }
    kn_ = a.kn;
    kt_ = a.kt;
    en_ = a.en;
    et_ = a.et;
    mu_ = a.mu;
    dtFraction_ = a.dt_fraction;
    radius_.assign(a.radius, a.radius + ntypes_ + 1);
    density_.assign(a.density, a.density + ntypes_ + 1);
    sizeGiven_.assign(a.size_given, a.size_given + ntypes_ + 1);
    isWall_.assign(a.is_wall, a.is_wall + ntypes_ + 1);
    bfb_contact_lsd_args_free(&a);

    readTypeSizesFromAtoms();
    computePairs();
}

int FixContactLsd::setmask() { return 0; } // it only sets properties and checks dt

void FixContactLsd::readTypeSizesFromAtoms()
{
    // Types are size classes: every particle of a type has the same radius and density.
    const int n = ntypes_ + 1;
    std::vector<double> rMin(n, HUGE_VAL), rMax(n, -HUGE_VAL), dMin(n, HUGE_VAL), dMax(n, -HUGE_VAL);
    for (int i = 0; i < atom->nlocal; ++i) {
        const int t = atom->type[i];
        const double r = atom->radius ? atom->radius[i] : 0.0;
        double rho = 0.0;
        if (atom->rmass && r > 0.0) rho = atom->rmass[i] / (4.0 / 3.0 * M_PI * r * r * r);
        else if (atom->density) rho = atom->density[i];
        rMin[t] = std::min(rMin[t], r); rMax[t] = std::max(rMax[t], r);
        dMin[t] = std::min(dMin[t], rho); dMax[t] = std::max(dMax[t], rho);
    }
    std::vector<double> g(4 * n);
    MPI_Allreduce(rMin.data(), g.data(), n, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(rMax.data(), g.data() + n, n, MPI_DOUBLE, MPI_MAX, world);
    MPI_Allreduce(dMin.data(), g.data() + 2 * n, n, MPI_DOUBLE, MPI_MIN, world);
    MPI_Allreduce(dMax.data(), g.data() + 3 * n, n, MPI_DOUBLE, MPI_MAX, world);
    for (int t = 1; t <= ntypes_; ++t) {
        if (isWall_[t] || sizeGiven_[t] || g[t] == HUGE_VAL) continue; // no atoms of type t
        const double rLo = g[t], rHi = g[n + t], dLo = g[2 * n + t], dHi = g[3 * n + t];
        if (rHi - rLo > 1e-9 * rHi || dHi - dLo > 1e-9 * dHi) {
            std::ostringstream msg;
            msg << "fix contact/lsd: atom type " << t << " is polydisperse (radius " << rLo << ".." << rHi
                << " m, density " << dLo << ".." << dHi << " kg/m3); use one atom type per size class";
            bfbFailAll(lmp, FLERR, msg.str().c_str());
        }
        if (!(rHi > 0.0) || !(dHi > 0.0)) {
            std::ostringstream msg;
            msg << "fix contact/lsd: atom type " << t << " has no radius/density (atom_style sphere?)";
            bfbFailAll(lmp, FLERR, msg.str().c_str());
        }
        radius_[t] = rHi;
        density_[t] = dHi;
        sizeGiven_[t] = true;
    }
}

void FixContactLsd::computePairs()
{
    const int n = ntypes_;
    pairKn_.assign(n * n, 0.0); pairKt_ = pairEtaN_ = pairEtaT_ = pairRateN_ = pairRateT_ = pairMu_ = pairTcol_ = pairMeff_ = pairKn_;
    bfb_lsd_parameters p;
    p.normal_stiffness = kn_;
    p.tangential_stiffness = kt_;
    p.normal_restitution = en_;
    p.tangential_restitution = et_;
    p.friction_coefficient = mu_;
    for (int a = 1; a <= n; ++a) {
        if (!isWall_[a] && !sizeGiven_[a]) {
            std::ostringstream msg;
            msg << "fix contact/lsd: no radius/density for atom type " << a
                << ": give 'type " << a << " radius <m> density <kg/m3>', mark it 'wall_type " << a
                << "', or create the particles before this fix";
            bfbFailAll(lmp, FLERR, msg.str().c_str());
        }
    }
    for (int a = 1; a <= n; ++a) {
        for (int b = 1; b <= n; ++b) {
            const int k = (a - 1) * n + (b - 1);
            pairKn_[k] = kn_;
            pairKt_[k] = kt_;
            pairMu_[k] = mu_;
            if (isWall_[a] && isWall_[b]) continue; // walls never meet walls: zero damping
            const double ma = isWall_[a] ? INFINITY : bfb_sphere_mass(radius_[a], density_[a]);
            const double mb = isWall_[b] ? INFINITY : bfb_sphere_mass(radius_[b], density_[b]);
            bfb_lsd_pair pair;
            const int status = bfb_lsd_pair_compute(&p, ma, mb, &pair);
            if (status != BFB_LSD_OK) {
                std::string msg = std::string("fix contact/lsd: ") + bfb_lsd_strerror(status);
                bfbFailAll(lmp, FLERR, msg.c_str());
            }
            pairEtaN_[k] = pair.normal_damping;
            pairEtaT_[k] = pair.tangential_damping;
            pairRateN_[k] = pair.normal_damping_rate;
            pairRateT_[k] = pair.tangential_damping_rate;
            pairTcol_[k] = pair.collision_time;
            pairMeff_[k] = pair.effective_mass;
            minCollisionTime_ = std::min(minCollisionTime_, pair.collision_time);
        }
    }
}

void FixContactLsd::fillContactTable(int ntypes1, double *kn, double *kt, double *etaN, double *etaT,
                                     double *mu) const
{
    for (int a = 1; a <= ntypes_ && a < ntypes1; ++a)
        for (int b = 1; b <= ntypes_ && b < ntypes1; ++b) {
            const int k = (a - 1) * ntypes_ + (b - 1), t = a * ntypes1 + b;
            kn[t] = pairKn_[k];
            kt[t] = pairKt_[k];
            etaN[t] = pairEtaN_[k];
            etaT[t] = pairEtaT_[k];
            mu[t] = pairMu_[k];
        }
}

void FixContactLsd::addPropertyGlobal(const char *name, const std::vector<double> &perTypePair)
{
    // Its own from an earlier definition under the same ID is replaced (add_fix does that
    // for a fix ID that exists); anyone else's is an error.
    const std::string fixId = std::string(id) + "_" + name;
    const Fix *existing = modify->find_fix_property(name, "property/global", "peratomtypepair", ntypes_, ntypes_, style, false);
    if (existing && fixId != existing->id) {
        std::string msg = std::string("fix contact/lsd sets property/global '") + name
                          + "' itself; remove your own 'fix " + existing->id + " ... property/global " + name + "'";
        bfbFailAll(lmp, FLERR, msg.c_str());
    }
    std::vector<std::string> words;
    words.push_back(fixId);
    words.push_back("all");
    words.push_back("property/global");
    words.push_back(name);
    words.push_back("peratomtypepair");
    words.push_back(std::to_string(ntypes_));
    char buffer[64];
    for (double v : perTypePair) {
        std::snprintf(buffer, sizeof buffer, "%.17g", v);
        words.push_back(buffer);
    }
    std::vector<char *> argv;
    for (auto &w : words) argv.push_back(&w[0]);
    modify->add_fix(static_cast<int>(argv.size()), argv.data());
    createdFixIds_.push_back(words[0]);
}

void FixContactLsd::post_create()
{
    // Created here, not in the constructor: Modify::add_fix is not re-entrant.
    addPropertyGlobal("kn", pairKn_);
    addPropertyGlobal("kt", pairKt_);
    addPropertyGlobal("gamman_abs", pairEtaN_);
    addPropertyGlobal("gammat_abs", pairEtaT_);
    addPropertyGlobal("gamman", pairRateN_);
    addPropertyGlobal("gammat", pairRateT_);
    addPropertyGlobal("coefficientFriction", pairMu_);
    report();
}

void FixContactLsd::report() const
{
    if (comm->me != 0) return;
    for (FILE *out : {screen, logfile}) {
        if (!out) continue;
        std::fprintf(out, "fix contact/lsd: kn = %g N/m, kt = %g N/m, en = %g, et = %g, mu = %g\n",
                     kn_, kt_, en_, et_, mu_);
        std::fprintf(out, "  types i j        m_eff (kg)   gamman_abs (kg/s)   t_col (s)\n");
        for (int a = 1; a <= ntypes_; ++a)
            for (int b = a; b <= ntypes_; ++b) {
                if (isWall_[a] && isWall_[b]) continue;
                const int k = (a - 1) * ntypes_ + (b - 1);
                const char *what = (isWall_[a] || isWall_[b]) ? "wall    " : "particle";
                const double m = pairMeff_[k];
                std::fprintf(out, "  %-8s %3d %3d   %12.5e   %12.5e   %12.5e\n", what, a, b, m,
                             pairEtaN_[k], pairTcol_[k]);
            }
        std::fprintf(out, "  min t_col = %.5e s; the time step must not exceed t_col/%g = %.5e s\n",
                     minCollisionTime_, dtFraction_, bfb_lsd_step_limit(minCollisionTime_, dtFraction_));
    }
}

void FixContactLsd::init()
{
    const double limit = bfb_lsd_step_limit(minCollisionTime_, dtFraction_);
    if (update->dt > limit * (1.0 + 1e-12)) {
        char msg[512];
        std::snprintf(msg, sizeof msg,
                      "fix contact/lsd: time step %.6e s exceeds t_col/dt_fraction = %.6e/%g = %.6e s; "
                      "reduce 'timestep' or change 'dt_fraction'",
                      update->dt, minCollisionTime_, dtFraction_, limit);
        bfbFailAll(lmp, FLERR, msg);
    }
}
