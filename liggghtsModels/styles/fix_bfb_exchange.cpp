#include "fix_bfb_exchange.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "modify.h"
#include "random_park.h"
#include "update.h"


#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

// Per-atom cache row, for the row's K and the fix's current dt: K (the key), the step's
// compact factors (bfb_exchange_factors; 8 numbers a row instead of 14 coefficients: the
// two passes per step over 5e4 atoms are bound by memory traffic), nve/sphere's rotation
// factor dt/2 / (0.4 m r^2) and, with noise, the OU amplitude (m/s).
enum {
    CACHE_K,
    CACHE_FACTORS,
    CACHE_ROTATION = CACHE_FACTORS + BFB_EXCHANGE_NFACTOR,
    CACHE_OU,
    CACHE_SIZE
};

const char *const FixBfbExchange::dragCoefficientName = "bfbDragCoefficient";
const char *const FixBfbExchange::gasVelocityName = "bfbGasVelocity";
const char *const FixBfbExchange::pressureForceName = "bfbPressureForce";
const char *const FixBfbExchange::gasTemperatureName = "bfbGasTemperature";
const char *const FixBfbExchange::heatTransferCoefficientName = "bfbHeatTransferCoefficient";
const char *const FixBfbExchange::impulseName = "bfbExchangeImpulse";
const char *const FixBfbExchange::heatName = "bfbExchangeHeat";

namespace {

double number(Error *error, const char *value, const char *key, bool nonNegative)
{
    char *end = nullptr;
    const double x = std::strtod(value, &end);
    if (end == value || *end != '\0' || !std::isfinite(x) || (nonNegative && x < 0.0)) {
        std::string msg = std::string("fix bfb/exchange: keyword '") + key + "' needs a "
                          + (nonNegative ? "non-negative " : "") + "number, got '" + value + "'";
        error->all(FLERR, msg.c_str());
    }
    return x;
}

bool yesNo(Error *error, const char *value, const char *key)
{
    if (!std::strcmp(value, "yes")) return true;
    if (!std::strcmp(value, "no")) return false;
    std::string msg = std::string("fix bfb/exchange: keyword '") + key + "' takes yes or no, got '" + value + "'";
    error->all(FLERR, msg.c_str());
    return false;
}

// The (K, m, r) of the atom before in a loop, with its factor row and coefficients: where
// consecutive atoms share them (constant K and one particle size, as in stand-alone runs)
// an atom's own cache row is not read (64 bytes an atom, twice a step) nor its 10
// coefficients rebuilt.  The same numbers either way: both come from the same factors.
struct PreviousAtom {
    double K = -1.0, mass = -1.0, radius = -1.0; // none yet
    double row[CACHE_SIZE];
    double c[BFB_EXCHANGE_NCOEF];
    bool same(double k, double m, double r) const { return k == K && m == mass && r == radius; }
    void keep(const double *cacheRow, double k, double m, double r, double dt)
    {
        std::memcpy(row, cacheRow, sizeof row);
        bfb_exchange_coefficients_from_factors(dt, row + CACHE_FACTORS, c);
        K = k;
        mass = m;
        radius = r;
    }
};

// Half a step of the free rotation, omega += dt/(2 I) torque (row[CACHE_ROTATION]); the
// same in initial_integrate and final_integrate, as fix nve/sphere does.
inline void halfStepRotation(const double *row, const double *torque, double *omega)
{
    const double rot = row[CACHE_ROTATION];
    omega[0] += rot * torque[0];
    omega[1] += rot * torque[1];
    omega[2] += rot * torque[2];
}

} // namespace

FixBfbExchange::FixBfbExchange(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), momentum_(true), heat_(false), explicit_(false), fixedParticles_(false),
      selfIntegrate_(true),
      dragCoefficient_(0.0),
      gasTemperature_(0.0), hA_(0.0), noiseVariance_(0.0), random_(nullptr), seed_(nullptr),
      fixK_(nullptr), fixU_(nullptr), fixFp_(nullptr), fixTg_(nullptr), fixHA_(nullptr),
      fixImpulse_(nullptr), fixHeat_(nullptr), fixVStart_(nullptr), fixFStart_(nullptr),
      fixMomentumCache_(nullptr), fixHeatCache_(nullptr), fixTemp_(nullptr), fixHeatFlux_(nullptr), fixCapacity_(nullptr), totalsValid_(false)
{
    for (int k = 0; k < 3; ++k) gasVelocity_[k] = pressureForce_[k] = 0.0;
    cacheDt_ = -1.0;
    if (!atom->rmass_flag) error->all(FLERR, "fix bfb/exchange needs per-atom mass (atom_style granular/sphere)");
    int i = 3;
    auto need = [&](int n, const char *key) {
        if (i + n >= narg) {
            std::string msg = std::string("fix bfb/exchange: keyword '") + key + "' needs "
                              + std::to_string(n) + " value(s)";
            error->all(FLERR, msg.c_str());
        }
    };
    while (i < narg) {
        const char *key = arg[i];
        if (!std::strcmp(key, "momentum")) {
            need(1, key); momentum_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "heat")) {
            need(1, key); heat_ = yesNo(error, arg[i + 1], key); i += 2;
        } else if (!std::strcmp(key, "integrator")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "exact")) explicit_ = false;
            else if (!std::strcmp(arg[i + 1], "explicit")) explicit_ = true;
            else error->all(FLERR, "fix bfb/exchange: keyword 'integrator' takes exact or explicit");
            i += 2;
        } else if (!std::strcmp(key, "particles")) {
            need(1, key);
            if (!std::strcmp(arg[i + 1], "moving")) fixedParticles_ = false;
            else if (!std::strcmp(arg[i + 1], "fixed")) fixedParticles_ = true;
            else error->all(FLERR, "fix bfb/exchange: keyword 'particles' takes moving or fixed");
            i += 2;
        } else if (!std::strcmp(key, "drag_coefficient")) {
            need(1, key); dragCoefficient_ = number(error, arg[i + 1], key, true); i += 2;
        } else if (!std::strcmp(key, "gas_velocity") || !std::strcmp(key, "pressure_force")) {
            need(3, key);
            double *target = !std::strcmp(key, "gas_velocity") ? gasVelocity_ : pressureForce_;
            for (int k = 0; k < 3; ++k) target[k] = number(error, arg[i + 1 + k], key, false);
            i += 4;
        } else if (!std::strcmp(key, "gas_temperature")) {
            need(1, key); gasTemperature_ = number(error, arg[i + 1], key, true); i += 2;
        } else if (!std::strcmp(key, "hA")) {
            need(1, key); hA_ = number(error, arg[i + 1], key, true); i += 2;
        } else if (!std::strcmp(key, "noise")) {
            need(2, key);
            noiseVariance_ = number(error, arg[i + 1], key, true);
            const int seed = std::atoi(arg[i + 2]);
            if (seed <= 0) error->all(FLERR, "fix bfb/exchange: keyword 'noise' needs a positive integer seed");
            seed_ = new char[std::strlen(arg[i + 2]) + 1];
            std::strcpy(seed_, arg[i + 2]);
            i += 3;
        } else {
            std::string msg = std::string("fix bfb/exchange: unknown keyword '") + key
                              + "'; allowed: momentum heat integrator drag_coefficient gas_velocity "
                                "pressure_force gas_temperature hA noise particles";
            error->all(FLERR, msg.c_str());
        }
    }
    if (!momentum_ && !heat_) error->all(FLERR, "fix bfb/exchange: both momentum and heat are off");
    if (noiseVariance_ > 0.0 && !momentum_) error->all(FLERR, "fix bfb/exchange: 'noise' needs momentum yes");
    if (noiseVariance_ > 0.0 && explicit_) error->all(FLERR, "fix bfb/exchange: 'noise' needs integrator exact");
    if (fixedParticles_ && (explicit_ || noiseVariance_ > 0.0))
        error->all(FLERR, "fix bfb/exchange: 'particles fixed' takes neither 'integrator explicit' nor 'noise'");
    if (noiseVariance_ > 0.0) random_ = new RanPark(lmp, seed_, true);
    // Until init() has seen the other fixes: it may integrate the particles itself.
    if (momentum_ && !explicit_ && !fixedParticles_) time_integrate = 1;

    vector_flag = 1;
    size_vector = 4;
    global_freq = 1;
    extvector = 1;
    for (double &t : totals_) t = 0.0;
}

FixBfbExchange::~FixBfbExchange()
{
    delete random_;
    delete[] seed_;
}

int FixBfbExchange::setmask()
{
    int mask = 0;
    if (momentum_ && fixedParticles_) mask |= END_OF_STEP;
    else if (momentum_ && !explicit_) mask |= INITIAL_INTEGRATE | FINAL_INTEGRATE;
    if (momentum_ || heat_) mask |= POST_FORCE;
    return mask;
}

FixPropertyAtom *FixBfbExchange::addProperty(const char *name, int nValues, const double *defaults)
{
    std::vector<std::string> words = {name, "all", "property/atom", name, nValues > 1 ? "vector" : "scalar",
                                      "no", "no", "no"};
    char buffer[64];
    for (int k = 0; k < nValues; ++k) {
        std::snprintf(buffer, sizeof buffer, "%.17g", defaults[k]);
        words.push_back(buffer);
    }
    std::vector<char *> argv;
    for (auto &w : words) argv.push_back(&w[0]);
    return modify->add_fix_property_atom(static_cast<int>(argv.size()), argv.data(), style);
}

void FixBfbExchange::post_create()
{
    // Created here: Modify::add_fix is not re-entrant from a fix constructor.
    const double zero[3] = {0.0, 0.0, 0.0};
    const double unset[3] = {-1.0, -1.0, 0.0}; // K/hA and dt never match a cache entry
    if (momentum_) {
        fixK_ = addProperty(dragCoefficientName, 1, &dragCoefficient_);
        fixU_ = addProperty(gasVelocityName, 3, gasVelocity_);
        fixFp_ = addProperty(pressureForceName, 3, pressureForce_);
        fixImpulse_ = addProperty(impulseName, 3, zero);
        if (!explicit_ && !fixedParticles_) {
            fixVStart_ = addProperty("bfbStepStartVelocity", 3, zero);
            fixFStart_ = addProperty("bfbStepStartForce", 3, zero);
            double unsetMomentum[CACHE_SIZE] = {-1.0}; // K never matches
            fixMomentumCache_ = addProperty("bfbRelaxationCache", random_ ? CACHE_SIZE : CACHE_OU, unsetMomentum);
        }
    }
    if (heat_) {
        fixTg_ = addProperty(gasTemperatureName, 1, &gasTemperature_);
        fixHA_ = addProperty(heatTransferCoefficientName, 1, &hA_);
        fixHeat_ = addProperty(heatName, 1, zero);
        fixHeatCache_ = addProperty("bfbHeatRelaxationCache", 3, unset); // hA, dt, phi
    }
}

double *FixBfbExchange::scalarProperty(FixPropertyAtom *fix) const { return fix->vector_atom; }
double **FixBfbExchange::vectorProperty(FixPropertyAtom *fix) const { return fix->array_atom; }

void FixBfbExchange::init()
{
    cacheDt_ = -1.0; // the cache rows are recomputed at the first step of every run
    // Fixes run in the order they are defined; the exact step corrects nve's step and
    // the heat flow must see the other fixes' contributions to heatFlux.
    int me = -1;
    for (int f = 0; f < modify->nfix; ++f)
        if (modify->fix[f] == this) me = f;
    if (momentum_ && !explicit_ && !fixedParticles_) {
        int nve = -1;
        for (int f = 0; f < modify->nfix; ++f)
            if (!std::strncmp(modify->fix[f]->style, "nve", 3)) nve = f;
        if (nve > me)
            error->all(FLERR, "fix bfb/exchange: define it after the integrator ('fix ... nve/sphere'), "
                              "or leave the integrator out: bfb/exchange integrates the particles itself");
        selfIntegrate_ = nve < 0;
        if (selfIntegrate_ && (!atom->omega || !atom->torque || !atom->radius))
            error->all(FLERR, "fix bfb/exchange: integrating the particles itself needs atom_style "
                              "granular/sphere (omega, torque, radius)");
    }
    if (momentum_ && explicit_) {
        bool nve = false;
        for (int f = 0; f < me; ++f)
            if (!std::strncmp(modify->fix[f]->style, "nve", 3)) nve = true;
        if (!nve)
            error->all(FLERR, "fix bfb/exchange: 'integrator explicit' only adds a force: it needs "
                              "'fix ... nve/sphere' before it");
    }
    if (heat_) {
        for (int f = me + 1; f < modify->nfix; ++f)
            if (!std::strncmp(modify->fix[f]->style, "heat/gran", 9))
                error->all(FLERR, "fix bfb/exchange: define it after the heat fixes (heat/gran/...)");
        fixTemp_ = static_cast<FixPropertyAtom *>(
            modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false));
        fixHeatFlux_ = static_cast<FixPropertyAtom *>(
            modify->find_fix_property("heatFlux", "property/atom", "scalar", 0, 0, style, false));
        fixCapacity_ = static_cast<FixPropertyGlobal *>(
            modify->find_fix_property("thermalCapacity", "property/global", "peratomtype", 0, 0, style, false));
        if (!fixTemp_ || !fixHeatFlux_)
            error->all(FLERR, "fix bfb/exchange: 'heat yes' needs a heat fix (e.g. heat/gran/bfb) "
                              "that defines the per-atom Temp and heatFlux");
        if (!fixCapacity_)
            error->all(FLERR, "fix bfb/exchange: 'heat yes' needs 'fix ... property/global thermalCapacity peratomtype ...'");
    }
}

inline const double *FixBfbExchange::momentumFactors(double *row, double K, double mass, double radius,
                                                     double dt)
{
    if (row[CACHE_K] != K) {
        row[CACHE_K] = K;
        bfb_exchange_factors(dt, mass, K, row + CACHE_FACTORS);
        row[CACHE_ROTATION] = radius > 0.0 ? 0.5 * dt / (0.4 * mass * radius * radius) : 0.0;
        if (random_) row[CACHE_OU] = bfb_ou_amplitude(noiseVariance_, K * dt / mass);
    }
    return row;
}

void FixBfbExchange::checkCacheStep()
{
    // The rows hold one dt: a new dt (or a new run: rows may come from before it)
    // invalidates them all.
    const double dt = update->dt;
    if (dt == cacheDt_) return;
    double **cache = vectorProperty(fixMomentumCache_);
    for (int i = 0; i < atom->nlocal; ++i) cache[i][CACHE_K] = -1.0;
    cacheDt_ = dt;
}

double FixBfbExchange::heatPhi(int i, double hA, double capacity, double dt)
{
    double *cache = vectorProperty(fixHeatCache_)[i];
    if (cache[0] != hA || cache[1] != dt) {
        double e, phi, psi;
        bfb_relaxation_factors(hA * dt / capacity, &e, &phi, &psi);
        cache[0] = hA;
        cache[1] = dt;
        cache[2] = phi;
    }
    return cache[2];
}

void FixBfbExchange::initial_integrate(int)
{
    // Own integration: the exact drift from the step-start state, and nve/sphere's
    // rotation (omega += dt/2 torque/I, I = 0.4 m r^2).  After nve: nve has advanced
    // v by dt/2 f/m and x by dt v; recover the step-start state, then drift.
    // Per-atom arrays are contiguous (n x 3, n x CACHE_SIZE): one pass over flat storage.
    const int nlocal = atom->nlocal;
    checkCacheStep();
    if (nlocal == 0) return;
    const double dt = update->dt;
    double *const x = atom->x[0], *const v = atom->v[0];
    const double *const f = atom->f[0], *const rmass = atom->rmass, *const radius = atom->radius;
    const double *const K = scalarProperty(fixK_), *const u = vectorProperty(fixU_)[0];
    double *const vStart = vectorProperty(fixVStart_)[0], *const fStart = vectorProperty(fixFStart_)[0];
    double **cache = vectorProperty(fixMomentumCache_);
    const int *mask = atom->mask;
    const int bit = groupbit;
    if (selfIntegrate_) {
        double *const omega = atom->omega[0];
        const double *const torque = atom->torque[0];
        PreviousAtom last;
        for (int i = 0; i < nlocal; ++i) {
            if (!(mask[i] & bit)) continue;
            if (!last.same(K[i], rmass[i], radius[i]))
                last.keep(momentumFactors(cache[i], K[i], rmass[i], radius[i], dt), K[i], rmass[i], radius[i], dt);
            const double *c = last.c;
            double *vs = vStart + 3 * i, *fs = fStart + 3 * i, *xi = x + 3 * i, *vi = v + 3 * i;
            const double *fi = f + 3 * i;
            vs[0] = vi[0]; vs[1] = vi[1]; vs[2] = vi[2];
            fs[0] = fi[0]; fs[1] = fi[1]; fs[2] = fi[2];
            bfb_exchange_drift_coef(c, u + 3 * i, vs, fs, xi, vi);
            halfStepRotation(last.row, torque + 3 * i, omega + 3 * i);
        }
        return;
    }
    PreviousAtom last;
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & bit)) continue;
        if (!last.same(K[i], rmass[i], radius[i]))
            last.keep(momentumFactors(cache[i], K[i], rmass[i], radius[i], dt), K[i], rmass[i], radius[i], dt);
        const double *c = last.c;
        double *vs = vStart + 3 * i, *fs = fStart + 3 * i, *xi = x + 3 * i, *vi = v + 3 * i;
        const double *fi = f + 3 * i;
        for (int k = 0; k < 3; ++k) {
            xi[k] -= dt * vi[k];
            vs[k] = vi[k] - c[9] * fi[k];
            fs[k] = fi[k];
        }
        bfb_exchange_drift_coef(c, u + 3 * i, vs, fs, xi, vi);
    }
}

void FixBfbExchange::post_force(int)
{
    totalsValid_ = false;
    const int *mask = atom->mask;
    const int nlocal = atom->nlocal;
    if (momentum_ && !fixedParticles_) {
        double **f = atom->f, **fp = vectorProperty(fixFp_);
        if (explicit_) {
            // For comparison only: drag as an ordinary force at the mid-step velocity.
            double **v = atom->v, *K = scalarProperty(fixK_), **u = vectorProperty(fixU_);
            double **impulse = vectorProperty(fixImpulse_);
            const double dt = update->dt;
            for (int i = 0; i < nlocal; ++i) {
                if (!(mask[i] & groupbit)) continue;
                for (int k = 0; k < 3; ++k) {
                    const double drag = K[i] * (u[i][k] - v[i][k]);
                    f[i][k] += fp[i][k] + drag;
                    impulse[i][k] += drag * dt;
                }
            }
        } else if (nlocal > 0) {
            double *const f0 = f[0];
            const double *const fp0 = fp[0];
            const int bit = groupbit;
            for (int i = 0; i < nlocal; ++i)
                if (mask[i] & bit)
                    for (int k = 0; k < 3; ++k) f0[3 * i + k] += fp0[3 * i + k];
        }
    }
    if (heat_) {
        const double dt = update->dt;
        double *T = scalarProperty(fixTemp_), *q = scalarProperty(fixHeatFlux_);
        double *Tg = scalarProperty(fixTg_), *hA = scalarProperty(fixHA_), *heat = scalarProperty(fixHeat_);
        const int *type = atom->type;
        double *rmass = atom->rmass;
        for (int i = 0; i < nlocal; ++i) {
            if (!(mask[i] & groupbit)) continue;
            const double capacity = rmass[i] * fixCapacity_->compute_vector(type[i] - 1); // J/K
            const double phi = heatPhi(i, hA[i], capacity, dt);
            const double flow = bfb_exchange_heat_flow_prepared(phi, hA[i], T[i], Tg[i], q[i]);
            q[i] += flow;
            heat[i] += flow * dt;
        }
    }
}

void FixBfbExchange::final_integrate()
{
    // The exact end-of-step velocity (replacing nve's half kick if nve ran).
    const int nlocal = atom->nlocal;
    checkCacheStep();
    if (nlocal == 0) return;
    const double dt = update->dt;
    double *const v = atom->v[0];
    const double *const f = atom->f[0], *const rmass = atom->rmass, *const radius = atom->radius;
    const double *const K = scalarProperty(fixK_), *const u = vectorProperty(fixU_)[0];
    const double *const vStart = vectorProperty(fixVStart_)[0], *const fStart = vectorProperty(fixFStart_)[0];
    double *const impulse = vectorProperty(fixImpulse_)[0];
    double **cache = vectorProperty(fixMomentumCache_);
    const int *mask = atom->mask;
    const int bit = groupbit;
    const bool rotate = selfIntegrate_;
    double *const omega = rotate ? atom->omega[0] : nullptr;
    const double *const torque = rotate ? atom->torque[0] : nullptr;
    double noise[3] = {0.0, 0.0, 0.0}, J[3];
    PreviousAtom last;
    for (int i = 0; i < nlocal; ++i) {
        if (!(mask[i] & bit)) continue;
        if (!last.same(K[i], rmass[i], radius[i]))
            last.keep(momentumFactors(cache[i], K[i], rmass[i], radius[i], dt), K[i], rmass[i], radius[i], dt);
        const double *row = last.row, *c = last.c;
        if (random_) {
            const double amplitude = row[CACHE_OU];
            for (int k = 0; k < 3; ++k) noise[k] = amplitude * random_->gaussian();
        }
        bfb_exchange_kick_coef(c, dt, rmass[i], u + 3 * i, vStart + 3 * i, fStart + 3 * i, f + 3 * i, noise,
                               v + 3 * i, J);
        double *imp = impulse + 3 * i;
        imp[0] += J[0]; imp[1] += J[1]; imp[2] += J[2];
        if (rotate) halfStepRotation(row, torque + 3 * i, omega + 3 * i);
    }
}

void FixBfbExchange::setup(int)
{
    // A held bed is at rest, whatever velocities a restart file brought along.
    if (!fixedParticles_) return;
    double **v = atom->v, **omega = atom->omega;
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        for (int k = 0; k < 3; ++k) {
            v[i][k] = 0.0;
            if (omega) omega[i][k] = 0.0;
        }
    }
}

void FixBfbExchange::end_of_step()
{
    // A held bed: the gas pushes on particles that do not move.
    const double dt = update->dt;
    double **v = atom->v, *K = scalarProperty(fixK_), **u = vectorProperty(fixU_);
    double **impulse = vectorProperty(fixImpulse_);
    const int *mask = atom->mask;
    for (int i = 0; i < atom->nlocal; ++i) {
        if (!(mask[i] & groupbit)) continue;
        for (int k = 0; k < 3; ++k) impulse[i][k] += K[i] * (u[i][k] - v[i][k]) * dt;
    }
    totalsValid_ = false;
}

void FixBfbExchange::resetAccumulators()
{
    const int nlocal = atom->nlocal;
    if (fixImpulse_) {
        double **impulse = vectorProperty(fixImpulse_);
        for (int i = 0; i < nlocal; ++i) impulse[i][0] = impulse[i][1] = impulse[i][2] = 0.0;
    }
    if (fixHeat_) {
        double *heat = scalarProperty(fixHeat_);
        for (int i = 0; i < nlocal; ++i) heat[i] = 0.0;
    }
    totalsValid_ = false;
}

int FixBfbExchange::modify_param(int narg, char **arg)
{
    if (narg >= 1 && !std::strcmp(arg[0], "reset")) {
        resetAccumulators();
        return 1;
    }
    return 0;
}

double FixBfbExchange::compute_vector(int index)
{
    if (!totalsValid_) {
        double local[4] = {0.0, 0.0, 0.0, 0.0};
        const int *mask = atom->mask;
        for (int i = 0; i < atom->nlocal; ++i) {
            if (!(mask[i] & groupbit)) continue;
            if (fixImpulse_)
                for (int k = 0; k < 3; ++k) local[k] += vectorProperty(fixImpulse_)[i][k];
            if (fixHeat_) local[3] += scalarProperty(fixHeat_)[i];
        }
        MPI_Allreduce(local, totals_, 4, MPI_DOUBLE, MPI_SUM, world);
        totalsValid_ = true;
    }
    return totals_[index];
}
