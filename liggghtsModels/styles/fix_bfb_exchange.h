/* fix bfb/exchange: Langevin-style gas-particle coupling, integrated exactly per DEM step
 * (kernels/exchange/bfbRelaxation.h), stable for any relaxation time against dt.
 *
 *   fix ID group bfb/exchange [momentum yes|no] [heat yes|no] [integrator exact|explicit]
 *       [drag_coefficient K] [gas_velocity ux uy uz] [pressure_force fx fy fz]
 *       [gas_temperature T] [hA value] [noise <velocity variance, m2/s2> <seed>]
 *       [particles moving|fixed] [gravity <g (m/s2)> vector <x> <y> <z>]
 *
 * 'noise': the seed goes to LIGGGHTS's Park-Miller generator, rank r drawing from seed + r;
 * it must be a prime in 10007..2147483646 - (ranks - 1) (LIGGGHTS's own rule, checked
 * here before LIGGGHTS would stop or hang on it; with -seedtolerant any whole number in
 * 1..2147483646 - (ranks - 1)).  See bfb_park_seed_valid in kernels/args/bfbFixArgs.h.
 * One fix bfb/exchange per script (a second is an error).
 *
 * Per-atom inputs are fix property/atom values that the coupling overwrites every
 * coupling step (stand-alone runs start them from the constants above, default 0):
 *   bfbDragCoefficient (K = beta V_p/(1-eps_g), kg/s), bfbGasVelocity (m/s),
 *   bfbPressureForce (-grad(p) V_p, N; Eq. (9)), bfbGasTemperature (K),
 *   bfbHeatTransferCoefficient (hA = Nu kappa_g/d A_p, W/K).
 * At the first step of every run each atom's inputs are checked against the ranges of
 * kernels/exchange/bfbExchangeInputs.h (finite; K dt/m, hA dt/(m c_p) <= 1e100;
 * |u|, |F_p| dt/m <= 299792458 m/s; 0 <= T_g <= 1e6 K): a value outside stops the run
 * with an error naming the atom, the quantity and the value.  The check is one pass per
 * run; the steps after the first pay one comparison.
 * Per-atom outputs, accumulated since the last reset (fix_modify ID reset, or
 * resetAccumulators() from the coupling at each coupling interval):
 *   bfbExchangeImpulse (N s): what the gas gave the particle; the gas takes back minus it.
 *   bfbExchangeHeat (J): likewise for heat.
 * Global vector (thermo: f_ID[1..4]): total impulse x, y, z (N s) and heat (J) since reset.
 *
 * Momentum: it integrates the particles itself (translation exactly, rotation as
 * nve/sphere does), so a script needs no 'fix nve/sphere' for its group: that is the
 * cheap way.  If the script has an nve fix anyway, define bfb/exchange after it: it
 * then turns nve's velocity Verlet step into the exact exponential step for
 * m dv/dt = K(u - v) + F (the same result, at twice the integration cost).  'integrator explicit' adds
 * K(u - v) as an ordinary force instead: for comparison only (unstable for dt > 2m/K).
 * 'particles fixed' holds a bed in place (no integrator needed; verification of
 * packed beds): the particles are set at rest and the impulse is K u dt.
 * Heat: define it after the heat fixes (heat/gran/...); it adds to heatFlux the flow that
 * makes the explicit temperature update exact for m c dT/dt = hA (T_g - T) + q_other.
 * 'gravity': the weight m g is added to f in this fix's post_force pass, before the
 * pressure force, in place of a 'fix gravity' (which it refuses: the weight would count
 * twice).  The same bits as 'fix gravity' defined just before this fix (a coupled script's
 * order), one pass over the atoms fewer; as fix gravity, it also adds the weight at setup.
 * What is switched off allocates nothing and costs nothing per step. */
#ifndef BFB_FIX_BFB_EXCHANGE_H
#define BFB_FIX_BFB_EXCHANGE_H

#include "fix.h"

#include <string>

extern "C" {
#include "bfbRelaxation.h"
}

namespace LAMMPS_NS {

class FixBfbExchange : public Fix {
public:
    // Names of the per-atom properties, shared with the coupling library.
    static const char *const dragCoefficientName;       // kg/s
    static const char *const gasVelocityName;           // m/s
    static const char *const pressureForceName;         // N
    static const char *const gasTemperatureName;        // K
    static const char *const heatTransferCoefficientName; // W/K
    static const char *const impulseName;               // N s
    static const char *const heatName;                  // J

    FixBfbExchange(class LAMMPS *lmp, int narg, char **arg);
    ~FixBfbExchange() override;
    int setmask() override;
    void post_create() override;
    void init() override;
    void initial_integrate(int vflag) override;
    void post_force(int vflag) override;
    void final_integrate() override;
    void end_of_step() override;
    void setup(int vflag) override;
    double compute_vector(int index) override;
    int modify_param(int narg, char **arg) override;

    // Zeroes the accumulated impulses and heats (the coupling calls it per interval).
    void resetAccumulators();
    bool momentumOn() const { return momentum_; }
    bool heatOn() const { return heat_; }
    // Makes LIGGGHTS re-neighbour on the given step (its fix_check mechanism): the
    // coupling asks it for the last step before a restart write, so that the file is
    // written with every atom in its sub-domain, without write_restart's own migration.
    void reneighbourAtStep(bigint step) { next_reneighbor = step; }

private:
    class FixPropertyAtom *addProperty(const char *name, int nValues, const double *defaults);
    // The relaxation factors of atom i for its current K (or hA) and dt, recomputed
    // only when those change (once per coupling interval), not every step.
    const double *momentumFactors(double *cacheRow, double K, double mass, double radius, double dt);
    void checkCacheStep();
    double cacheDt_; // s, the dt the momentum cache rows hold
    double heatPhi(int i, double hA, double capacity, double dt);
    double *scalarProperty(class FixPropertyAtom *fix) const;
    double **vectorProperty(class FixPropertyAtom *fix) const;

    bool momentum_, heat_, explicit_, fixedParticles_;
    bool selfIntegrate_; // no nve fix: this fix integrates translation and rotation
    double dragCoefficient_, gasVelocity_[3], pressureForce_[3], gasTemperature_, hA_;
    double noiseVariance_; // m2/s2 per component; 0: no stochastic forcing
    class RanPark *random_;
    bool gravity_;           // 'gravity': the weight added in post_force
    double acceleration_[3]; // m/s2
    void addWeight(double mass, double *f) const;
    // The per-atom inputs change only between runs (the coupling writes them before its
    // 'run N pre no post no', scripts with 'set ... property/atom'): they are checked once,
    // in the first callback of each run's first step, before anything integrates them.
    bool checkInInitialIntegrate_; // that callback is initial_integrate (else post_force)
    bool firstStepOfRun() const;
    void checkInputs();
    std::string inputMessage(int i, int what, int component, const double *value, double inertia) const;

    class FixPropertyAtom *fixK_, *fixU_, *fixFp_, *fixTg_, *fixHA_, *fixImpulse_, *fixHeat_;
    class FixPropertyAtom *fixVStart_, *fixFStart_; // per-atom step-start state (internal)
    class FixPropertyAtom *fixMomentumCache_, *fixHeatCache_; // per-atom factor caches (internal)
    class FixPropertyAtom *fixTemp_, *fixHeatFlux_;
    class FixPropertyGlobal *fixCapacity_;
    double totals_[4];
    bool totalsValid_;
};

} // namespace LAMMPS_NS

#endif
