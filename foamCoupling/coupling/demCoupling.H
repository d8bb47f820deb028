/*---------------------------------------------------------------------------*\
Class
    Foam::bfb::demCoupling

Description
    Four-way CFD-DEM coupling of the gas (OpenFOAM) with LIGGGHTS, created in-process,
    in the Langevin-style (exact relaxation) form:

      - per particle, K = beta V_p/(1 - eps_g) (kg/s) from the selected drag law, the gas
        velocity at the particle and the pressure-gradient force -grad(p) V_p (Eq. (9))
        are handed to LIGGGHTS's fix bfb/exchange, which integrates the relaxation
        exactly over the DEM sub-steps of one CFD step;
      - the impulses J_i the particles actually received come back, and the gas gets
        the implicit source -sum_i K_i (u - vbar_i)/V_c, vbar_i = u*_i - J_i/(K_i dt),
        written as -fvm::Sp(A, U) + B, so that the momentum the gas receives is minus
        the particle impulses to round-off at the velocity the particles saw
        (foamCoupling/kernels/include/bfbExchange.h);
      - the gas fraction eps_g (field 'voidfraction') from the particle positions,
        'centre' (Eq. (5)) or 'divided' (volume split over the cells a sphere overlaps).

    Dictionary constant/couplingProperties:
    \verbatim
    demInputScript      "DEM/in.liggghts";  // LIGGGHTS input; defines fix bfb/exchange
    demInitialRestart   "DEM/restart.settled"; // the bed at the first start (default);
                                            // none: the script builds its particles
    demLogFile          "log.liggghts";
    demVariables        { kn 1000; dtDem 5e-8; } // more LIGGGHTS -var variables (optional)
    voidage             centre;             // centre | divided
    voidfractionBounds  (0.3 1);            // eps_min 1: clipped below eps_min, count reported
    drag                Gidaspow;           // Gidaspow GidaspowBlended WenYu DiFelice Beetstra
    gasVelocityAtParticle cell;             // cell | interpolated
    exchange            implicit;           // implicit | explicit (comparison only)
    carryMismatch       no;                 // carry each solve's linearisation mismatch
                                            // to the next step (exact running total;
                                            // oscillates for stiff drag: see readSettings)
    particleDensity     1680;               // kg/m3, for the start-of-run diagnostics

    // Gas-particle heat (only with the solver's energy equation and a DEM script whose
    // fix bfb/exchange has 'heat yes'; absent: no per-particle heat work at all)
    heatTransfer
    {
        Nusselt         RanzMarshall;       // RanzMarshall (the paper) | Gunn
    }
    writeParticles      yes;                // <time>/particles.h5 at every write time
    \endverbatim

    Heat: per particle Re_p = eps_g rho_g d |u_g - v|/mu_g, Nu_p (Ranz-Marshall or Gunn),
    hA = Nu_p kappa_g/d pi d^2 and T_g of its cell go to fix bfb/exchange, which returns
    the heat Q_i each particle received; the gas energy gets the implicit source of
    bfbGasParticleHeat.h, and what the implicit gas took beyond sum Q_i goes back to the
    particles (correctHeat), so gas + particles conserve energy to round-off.  If the DEM
    script defines the per-atom properties bfbGasConductivity (for fix heat/gran/bfb
    'gas_conductivity atom bfbGasConductivity') or bfbEnvironmentTemperature ('tenv atom
    bfbEnvironmentTemperature'), they are filled too: kappa_g of the particle's cell, and
    Table 1's T_env = eps_O T_g,O + (1 - eps_O) T_p,O over O = the particle's cell and its
    face neighbours (the smallest sub-domain that holds the particles a particle of
    d << cell sees, and the same on every mesh; documented in foamCoupling/README.md).

SourceFiles
    demCoupling.C
    demCouplingStart.C
    demCouplingEvolve.C
    demCouplingHeat.C
    demCouplingIO.C
\*---------------------------------------------------------------------------*/

#ifndef bfb_demCoupling_H
#define bfb_demCoupling_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "autoPtr.H"
#include "OFstream.H"

#include <memory>
#include <vector>

extern "C"
{
#include "bfbDrag.h"
#include "bfbLocate.h"
#include "bfbHeatTransfer.h"
}

namespace Foam
{
namespace bfb
{

class liggghtsInstance;

class demCoupling
{
public:

    enum class voidageModel { centre, divided };
    enum class velocitySampling { cell, interpolated };

private:

    const fvMesh& mesh_;
    IOdictionary dict_;

    // Settings
    voidageModel voidage_;
    bfb_drag_model drag_;
    velocitySampling sampling_;
    bool implicit_;
    bool carryMismatch_;
    scalar epsMin_, epsMax_;
    label nSubSteps_;

    // LIGGGHTS
    std::unique_ptr<liggghtsInstance> dem_;

    // Face-based mesh description for the particle walk
    std::vector<int32_t> cellFaceOffsets_, cellFaces_;
    bfb_poly_mesh polyMesh_;

    // Per particle, all ranks' particles (the gather-based exchange)
    std::vector<double> x_, v_, radius_, diameter_, K_, uStar_, Fp_, J_;
    // ... and for the heat exchange (empty when there is none): temperature (K),
    // hA (W/K), received heat (J), Re_p, Nu_p, slip |u - v| (m/s)
    std::vector<double> Tp_, hA_, Q_, Re_, Nu_, slip_;
    // ... and each particle's exact response to its gas temperature over the step,
    // dQ_i/dT_g / dt = m c (1 - exp(-hA dt/(m c)))/dt (W/K): the conductance of the
    // gas's implicit source and of correctHeat's hand-back
    std::vector<double> hAstep_;
    std::vector<long> id_;
    std::vector<int32_t> cell_;
    std::vector<int32_t> lastCellById_;
    size_t localOffset_, nLocalDem_;   // this rank's LIGGGHTS atoms in those arrays

    // Fields
    volScalarField voidfraction_;
    labelList feedPatches_;     // see feedPatches()
    volScalarField Ksum_;       // A_c = sum K_i/V_c, kg/(m3 s)
    volVectorField Sexplicit_;  // B_c, N/m3
    vectorField uRef_;          // u at which the source was linearised, m/s
    scalarField Vsolid_;        // solid volume per cell the gas sees, (1 - eps_g) V_c, m3

    // Per-particle cell weights (CSR, bfbVoidage.h): each particle's share of its volume
    // per cell, one entry for 'centre', the sampled split for 'divided'.  The voidage,
    // the pressure force's hand-over and the momentum and heat exchange all use them, so
    // that what a particle deposits and what it exchanges go to the same cells.
    struct cellWeights
    {
        std::vector<size_t> offsets;
        std::vector<int32_t> cells;
        std::vector<double> weights;
    };
    cellWeights weights_;       // of the gathered particles at the last locate
    std::vector<long> weightsIds_; // ... in this order of ids
    cellWeights startWeights_;  // the step's start weights in the post-run order
    scalarField Vparticles_;    // the particles' own volume per cell, m3
    scalarField solidScale_;    // (1 - eps_g) V_c/Vparticles, 1 where not clipped
    std::vector<double> particleScale_; // per particle: sum_c w_ic solidScale_c
    autoPtr<volVectorField> carry_; // pending linearisation mismatch M_c, kg m/s (carryMismatch only)

    // Heat exchange
    bool heat_;                 // fix bfb/exchange has 'heat yes' and the gas has energy
    // The DEM script defines the per-atom bfbGasConductivity / bfbEnvironmentTemperature
    // (fix heat/gran/bfb's pgp and radiation): filled from the gas whenever it has an
    // energy equation, with or without the convective exchange
    bool envKappa_, envTenv_;
    bfb_nusselt_model nusselt_;
    bool writeParticles_;
    scalarField heatA_;         // A_c = sum hA/V_c, W/(m3 K)
    scalarField heatB_;         // B_c, W/m3 (bfbGasParticleHeat.h)
    scalarField TRef_;          // gas temperature the particles saw, K
    mutable scalarField heRef_; // he at T* of the composition of the last heatSource, J/kg
    mutable scalarField heatSp_;// A_c/c_p of the last heatSource, kg/(m3 s)
    // The cell's catalyst as the chemistry's coupled cell integration sees it (registered,
    // BFB_FIELD_PARTICLE_*: bfbFieldNames.h): h A-weighted mean particle temperature, K,
    // and sum h_i A_i/V_c, W/(m3 K), of the step's start
    autoPtr<volScalarField> particleTemperature_, particleHeatTransfer_;
    scalar heatTotal_;          // sum Q_i over the last step, J
    scalar heatCorrectionTotal_;// what correctHeat handed to the particles, J
    std::vector<int32_t> cellNbrOffsets_, cellNbrs_; // cell face neighbours (CSR)
    autoPtr<OFstream> bedTemperatureFile_;

    // Diagnostics
    label nClipped_;
    label nLost_;
    // Wall time per phase, s: this step's and the run's totals
    struct phaseTimes
    {
        double gather = 0, locate = 0, drag = 0, dem = 0, exchange = 0, voidage = 0;
        double total() const { return gather + locate + drag + dem + exchange + voidage; }
    };
    phaseTimes step_, run_;
    label nSteps_;
    double loopStart_;          // wall clock at the first evolve(), s
    vector impulseTotal_;       // sum of J over the last step, N s
    vector pressureForceTotal_; // sum of the particles' -grad(p) V_p of the last step, N
    vector solidsForceTotal_;   // the solids' share of -grad(p) over all cells, N
    scalar clippedVolume_;      // particle volume beyond eps_min (not seen by the gas), m3
    vector pressureForceMoved_; // of it, moved from particle-free cells to neighbours, N
    vector pressureForceStranded_; // left in particle-free cells without such neighbours, N
    vector gasMomentumTotal_;   // momentum given to the gas over the last step, N s
    vector gasMomentumAtRef_;   // the same at the gas velocity the particles saw, N s


    //- Start-of-step per-particle values kept by atom id over the DEM run, which may
    //  reorder and migrate the atoms
    struct particleValuesById
    {
        std::vector<double> K, hA, Re, Nu, slip;
    };


    // Private Member Functions

        //- Wall clock, s
        static double now();
        //- The solids' share of -grad(p) per cell, N [3 nCells]: from the face pressure
        //  gradients, particle-free cells' share moved to neighbours with particles
        std::vector<double> solidsPressureForces(const volScalarField& p);
        //- K_, uStar_, Fp_ (and particleScale_) of the particles at the step's start
        void setParticleForces
        (
            const volVectorField& U,
            const volScalarField& rho,
            const volScalarField& mu,
            const std::vector<double>& solidsForce
        );
        //- After the DEM run: the gas's heat source from the heat the particles received
        void assembleHeatExchange(const particleValuesById& start);
        //- After the DEM run: the gas's momentum source from the particles' impulses
        void assembleMomentumExchange(const volVectorField& U);
        //- A per-particle array by atom id (0 for ids not gathered), and back
        std::vector<double> byId(const std::vector<double>& values) const;
        std::vector<double> fromId(const std::vector<double>& valuesById) const;
        //- The step's log line
        void reportStep() const;

        void readSettings();

        //- Refuses keywords of couplingProperties (and heatTransfer) that are not ours
        void refuseUnknownKeywords() const;

        //- LIGGGHTS from the case's script and restart, both checked first
        void startDem();
        void gatherParticles(bool withImpulses);
        void locateParticles();
        void computeVoidfraction();
        //- weights_ of the current positions (x_, cell_) and particleScale_
        void computeWeights();
        //- w (in the order of the ids 'before') in the current order of id_
        cellWeights reorderWeights
        (
            const cellWeights& w, const std::vector<long>& before
        ) const;
        void reportDiagnostics(const volScalarField& mu) const;
        void gatherHeat();
        void gatherScalar(const std::vector<double>& local, std::vector<double>& all) const;
        void setParticleHeat
        (
            const volVectorField& U, const volScalarField& rho, const volScalarField& mu,
            const volScalarField& T, const volScalarField& kappa, const volScalarField& cp
        );
        void setParticleEnvironment(const volScalarField& T, const volScalarField& kappa);
        //- particleTemperature_ and particleHeatTransfer_ from this step's hA_ and Tp_
        void setCellCatalystHeat(const volScalarField& T);
        //- This rank's atoms of a gathered per-particle array (nComponents per atom)
        std::vector<double> localSlice
        (
            const std::vector<double>& all, size_t nComponents = 1
        ) const;

public:

    demCoupling(const fvMesh& mesh);
    ~demCoupling();

    demCoupling(const demCoupling&) = delete;
    void operator=(const demCoupling&) = delete;

    //- Gas fraction eps_g
    volScalarField& voidfraction() { return voidfraction_; }

    //- The feed patches: fixed-velocity patches that are not walls, where the gas
    //  leaves a particle-free plenum: their face mass flux is rho_b U_b . S (gas
    //  fraction 1), while the face's momentum interpolation sees the first cell's eps_g
    const labelList& feedPatches() const { return feedPatches_; }

    //- Number of DEM sub-steps per CFD step
    label nSubSteps() const { return nSubSteps_; }

    //- Hands the gas state to the particles, advances LIGGGHTS over one CFD step,
    //  then updates eps_g and the momentum source from the impulses
    //  (T, he, kappa (W/(m K)) and cp (J/(kg K)): the gas energy, for the heat exchange;
    //  null when the solver has no energy equation)
    void evolve
    (
        const volVectorField& U,
        const volScalarField& p,
        const volScalarField& rho,
        const volScalarField& mu,
        const volScalarField* T = nullptr,
        const volScalarField* he = nullptr,
        const volScalarField* kappa = nullptr,
        const volScalarField* cp = nullptr
    );

    //- Whether particles and gas exchange heat
    bool heatExchange() const { return heat_; }

    //- Gas energy source of the heat exchange, Eq. (3): -Q_gp, implicit in he
    //  through T = T* + (he - he*)/cp (W/m3), with he* = he(T*) of the gas's current
    //  composition (heAtReferenceT): the composition may change within the step
    //  (species transport, reaction) without being mistaken for a temperature change.
    tmp<fvScalarMatrix> heatSource
    (
        volScalarField& he,
        const volScalarField& cp,
        const scalarField& heAtReferenceT
    ) const;

    //- The gas temperature per cell the particles saw in this step, K
    const scalarField& referenceTemperature() const { return TRef_; }

    //- After the final energy solve: hands the particles the heat the implicit gas
    //  source took beyond what they received, so the exchange conserves energy
    void correctHeat(const volScalarField& he);

    //- Heat the particles received over the last step, J, and the correction of it
    scalar heatTotal() const { return heatTotal_; }
    scalar heatCorrectionTotal() const { return heatCorrectionTotal_; }

    //- Total particle heat content sum m c_p T (J), all ranks
    scalar particleHeatContent() const;

    //- Radiation the particles receive, sum q_rad (W, fix heat/gran/bfb's held values;
    //  0 without radiation): heat from outside the gas-particle system
    scalar radiationPower() const;

    //- Appends time, the mean particle temperature and the bed-averaged gas
    //  temperature (weighted by the particle volume per cell, i.e. where the catalyst
    //  is), K, to postProcessing/bedTemperature/<startTime>/bedTemperature.dat
    void writeBedTemperatures(const volScalarField& T);

    //- -sum_i K_i (U - vbar_i)/V_c, implicit in U (or explicit, for comparison)
    tmp<fvVectorMatrix> momentumSource(volVectorField& U) const;

    //- After the gas solve: the linearisation mismatch, carried to the next step
    void correct(const volVectorField& U);

    //- Sum of the particle impulses (N s) over the last step, the momentum the gas
    //  received at its new velocity, and at the velocity the particles saw (which
    //  is minus the impulses to round-off)
    const vector& impulseTotal() const { return impulseTotal_; }
    const vector& gasMomentumTotal() const { return gasMomentumTotal_; }
    const vector& gasMomentumAtReference() const { return gasMomentumAtRef_; }

    //- Wall-time breakdown of the coupling over the run so far (log)
    void reportTiming() const;

    //- Writes the LIGGGHTS restart DEM/restart.<time> for a restart from this time
    //  (the DEM script reads it as ${demRestart}) and <time>/particles.h5
    void write() const;

    //- Before a write time's fields are written: the time is incomplete until
    //  write() has put the DEM restart in place and marked it (bfbWriteTimes.h)
    void beginWrite() const;

    //- Writes <case>/<time>/particles.h5 (format of bubbles/README.md)
    void writeParticlesH5() const;
};

} // End namespace bfb
} // End namespace Foam

#endif
