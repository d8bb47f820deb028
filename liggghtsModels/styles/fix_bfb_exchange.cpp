#include "fix_bfb_exchange.h"

#include "bfbStyleError.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "input.h"
#include "modify.h"
#include "random_park.h"
#include "update.h"

extern "C" {
#include "bfbExchangeInputs.h"
#include "bfbFixArgs.h"
}

#include <cmath>
#include <cstdio>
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
      gasTemperature_(0.0), hA_(0.0), noiseVariance_(0.0), random_(nullptr), gravity_(false), acceleration_(), checkInInitialIntegrate_(false),
      fixK_(nullptr), fixU_(nullptr), fixFp_(nullptr), fixTg_(nullptr), fixHA_(nullptr),
      fixImpulse_(nullptr), fixHeat_(nullptr), fixVStart_(nullptr), fixFStart_(nullptr),
      fixMomentumCache_(nullptr), fixHeatCache_(nullptr), fixTemp_(nullptr), fixHeatFlux_(nullptr), fixCapacity_(nullptr), totalsValid_(false)
{
    cacheDt_ = -1.0;
    if (!atom->rmass_flag) bfbFailAll(lmp, FLERR, "fix bfb/exchange needs per-atom mass (atom_style granular/sphere)");
    // One exchange fix: it integrates its group and owns the per-atom properties
    // (bfbDragCoefficient, ...) by their names; the coupling finds it by its style.
    bfbRefuseSecondInstance(lmp, this, "it owns the per-atom exchange properties bfbDragCoefficient etc. and "
                                       "integrates its group; the coupling feeds one");
    bfb_exchange_args a;
    char message[BFB_ARGS_MESSAGE_SIZE];
    if (bfb_exchange_args_parse(narg - 3, arg + 3, comm->nprocs, !input->seed_check_throw_error(), &a, message,
                                sizeof message))
        bfbFailAll(lmp, FLERR, message);
    momentum_ = a.momentum;
    heat_ = a.heat;
    explicit_ = a.explicit_integrator;
    fixedParticles_ = a.fixed_particles;
    dragCoefficient_ = a.drag_coefficient;
    for (int k = 0; k < 3; ++k) {
        gasVelocity_[k] = a.gas_velocity[k];
        pressureForce_[k] = a.pressure_force[k];
    }
    gasTemperature_ = a.gas_temperature;
    gravity_ = a.gravity;
    for (int k = 0; k < 3; ++k) acceleration_[k] = a.acceleration[k];
    hA_ = a.heat_transfer_coefficient;
    noiseVariance_ = a.noise_variance;
    if (noiseVariance_ > 0.0) {
        // the parser has checked the seed against RanPark's rule: it cannot stop here
        char seed[16];
        std::snprintf(seed, sizeof seed, "%d", a.seed);
        random_ = new RanPark(lmp, seed, true);
    }
    checkInInitialIntegrate_ = momentum_ && !explicit_ && !fixedParticles_;
    // Until init() has seen the other fixes: it may integrate the particles itself.
    if (momentum_ && !explicit_ && !fixedParticles_) time_integrate = 1;

    // Neighbor::init lists the fixes that may force a re-neighbouring; none is asked
    // for until the coupling sets a step (reneighbourAtStep).
    force_reneighbor = 1;
    next_reneighbor = -1;
    vector_flag = 1;
    size_vector = 4;
    global_freq = 1;
    extvector = 1;
    for (double &t : totals_) t = 0.0;
}

FixBfbExchange::~FixBfbExchange() { delete random_; }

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
            bfbFailAll(lmp, FLERR, "fix bfb/exchange: define it after the integrator ('fix ... nve/sphere'), "
                              "or leave the integrator out: bfb/exchange integrates the particles itself");
        selfIntegrate_ = nve < 0;
        if (selfIntegrate_ && (!atom->omega || !atom->torque || !atom->radius))
            bfbFailAll(lmp, FLERR, "fix bfb/exchange: integrating the particles itself needs atom_style "
                              "granular/sphere (omega, torque, radius)");
    }
    if (momentum_ && explicit_) {
        bool nve = false;
        for (int f = 0; f < me; ++f)
            if (!std::strncmp(modify->fix[f]->style, "nve", 3)) nve = true;
        if (!nve)
            bfbFailAll(lmp, FLERR, "fix bfb/exchange: 'integrator explicit' only adds a force: it needs "
                              "'fix ... nve/sphere' before it");
    }
    if (gravity_)
        for (int f = 0; f < modify->nfix; ++f)
            if (!std::strcmp(modify->fix[f]->style, "gravity"))
                bfbFailAll(lmp, FLERR, std::string("fix bfb/exchange: it has 'gravity' and fix ") + modify->fix[f]->id +
                                           " (gravity) adds the weight too: use one of them");
    if (heat_) {
        for (int f = me + 1; f < modify->nfix; ++f)
            if (!std::strncmp(modify->fix[f]->style, "heat/gran", 9))
                bfbFailAll(lmp, FLERR, "fix bfb/exchange: define it after the heat fixes (heat/gran/...)");
        fixTemp_ = static_cast<FixPropertyAtom *>(
            modify->find_fix_property("Temp", "property/atom", "scalar", 0, 0, style, false));
        fixHeatFlux_ = static_cast<FixPropertyAtom *>(
            modify->find_fix_property("heatFlux", "property/atom", "scalar", 0, 0, style, false));
        fixCapacity_ = static_cast<FixPropertyGlobal *>(
            modify->find_fix_property("thermalCapacity", "property/global", "peratomtype", 0, 0, style, false));
        if (!fixTemp_ || !fixHeatFlux_)
            bfbFailAll(lmp, FLERR, "fix bfb/exchange: 'heat yes' needs a heat fix (e.g. heat/gran/bfb) "
                              "that defines the per-atom Temp and heatFlux");
        if (!fixCapacity_)
            bfbFailAll(lmp, FLERR, "fix bfb/exchange: 'heat yes' needs 'fix ... property/global thermalCapacity peratomtype ...'");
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

bool FixBfbExchange::firstStepOfRun() const { return update->ntimestep == update->firststep + 1; }

std::string FixBfbExchange::inputMessage(int i, int what, int component, const double *value, double inertia) const
{
    const bfb_exchange_input q = static_cast<bfb_exchange_input>(what);
    const char *property = q == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT ? dragCoefficientName
                           : q == BFB_EXCHANGE_INPUT_GAS_VELOCITY ? gasVelocityName
                           : q == BFB_EXCHANGE_INPUT_PRESSURE_FORCE ? pressureForceName
                           : q == BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT ? heatTransferCoefficientName
                                                                               : gasTemperatureName;
    const bool heat = q == BFB_EXCHANGE_INPUT_HEAT_TRANSFER_COEFFICIENT || q == BFB_EXCHANGE_INPUT_GAS_TEMPERATURE;
    char text[768];
    std::snprintf(text, sizeof text,
                  "fix bfb/exchange: atom %d: %s%s (per-atom property %s) = %.10g %s is out of range: it must be "
                  "%s (dt = %g s, %s = %g %s); the value comes from the coupling or from "
                  "'set ... property/atom %s'",
                  atom->tag[i], bfb_exchange_input_symbol(q),
                  component < 0 ? "" : component == 0 ? "_x" : component == 1 ? "_y" : "_z", property,
                  value[component < 0 ? 0 : component], bfb_exchange_input_unit(q), bfb_exchange_input_rule(q),
                  update->dt, heat ? "m c_p" : "m", inertia, heat ? "J/K" : "kg", property);
    return text;
}

void FixBfbExchange::checkInputs()
{
    // One pass over the group's atoms; the first atom out of range on the lowest rank
    // that has one stops every rank with its message.
    const int nlocal = atom->nlocal, *mask = atom->mask, *type = atom->type;
    const double dt = update->dt, *rmass = atom->rmass;
    const double zero[3] = {0.0, 0.0, 0.0};
    const bool force = momentum_ && !fixedParticles_; // a held bed takes no pressure force
    std::string message;
    for (int i = 0; i < nlocal && message.empty(); ++i) {
        if (!(mask[i] & groupbit)) continue;
        int component = -1;
        if (momentum_) {
            const double K = scalarProperty(fixK_)[i], *u = vectorProperty(fixU_)[i];
            const double *fp = force ? vectorProperty(fixFp_)[i] : zero;
            const bfb_exchange_input q = bfb_exchange_check_momentum(K, u, fp, dt, rmass[i], &component);
            if (q != BFB_EXCHANGE_INPUT_OK)
                message = inputMessage(i, q, component,
                                       q == BFB_EXCHANGE_INPUT_DRAG_COEFFICIENT ? &K
                                       : q == BFB_EXCHANGE_INPUT_GAS_VELOCITY   ? u
                                                                                : fp,
                                       rmass[i]);
        }
        if (heat_ && message.empty()) {
            const double hA = scalarProperty(fixHA_)[i], Tg = scalarProperty(fixTg_)[i];
            const double capacity = rmass[i] * fixCapacity_->compute_vector(type[i] - 1); // J/K
            const bfb_exchange_input q = bfb_exchange_check_heat(hA, Tg, dt, capacity);
            if (q != BFB_EXCHANGE_INPUT_OK)
                message = inputMessage(i, q, -1, q == BFB_EXCHANGE_INPUT_GAS_TEMPERATURE ? &Tg : &hA, capacity);
        }
    }
    bfbFailAllIfAny(lmp, FLERR, message);
}

void FixBfbExchange::initial_integrate(int)
{
    // Own integration: the exact drift from the step-start state, and nve/sphere's
    // rotation (omega += dt/2 torque/I, I = 0.4 m r^2).  After nve: nve has advanced
    // v by dt/2 f/m and x by dt v; recover the step-start state, then drift.
    // Per-atom arrays are contiguous (n x 3, n x CACHE_SIZE): one pass over flat storage.
    if (firstStepOfRun()) checkInputs();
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
    if (!checkInInitialIntegrate_ && firstStepOfRun()) checkInputs();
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
                if (gravity_) addWeight(atom->rmass[i], f[i]);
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
            if (gravity_) {
                const double *const rmass = atom->rmass;
                for (int i = 0; i < nlocal; ++i)
                    if (mask[i] & bit) {
                        addWeight(rmass[i], f0 + 3 * i);
                        for (int k = 0; k < 3; ++k) f0[3 * i + k] += fp0[3 * i + k];
                    }
            } else {
                for (int i = 0; i < nlocal; ++i)
                    if (mask[i] & bit)
                        for (int k = 0; k < 3; ++k) f0[3 * i + k] += fp0[3 * i + k];
            }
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

void FixBfbExchange::addWeight(double mass, double *f) const
{
    // As fix gravity's post_force: f += m a, a = g times the unit vector.
    f[0] += mass * acceleration_[0];
    f[1] += mass * acceleration_[1];
    f[2] += mass * acceleration_[2];
}

void FixBfbExchange::setup(int)
{
    // The weight at setup too, as fix gravity adds it (its setup calls its post_force).
    if (gravity_) {
        double **f = atom->f;
        const int *mask = atom->mask;
        for (int i = 0; i < atom->nlocal; ++i)
            if (mask[i] & groupbit) addWeight(atom->rmass[i], f[i]);
    }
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
