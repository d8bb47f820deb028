/*---------------------------------------------------------------------------*\
Class
    Foam::fv::catalyticMethanation

Group
    BFBcoupling fvOptions

Description
    Source of the catalytic CO methanation of the bed (Kong et al., Eqs. (16)-(23);
    R1 CO + 3 H2 -> CH4 + H2O, R2 CO + H2O -> CO2 + H2) in the gas species and energy
    equations, with the catalyst given by a gas-fraction field: per unit TOTAL cell
    volume the catalyst mass is rho_p (1 - eps_g) (NOTES item 7: the catalyst is the
    particle mass in the cell).

    Once per time step each catalyst cell is integrated over deltaT by libbfbchem
    (bfbchem_cell_advance, stiff, conserving elements) at its T, p and Y, with the
    catalyst per unit gas volume rho_p (1 - eps_g)/eps_g. The sources are the
    integrated changes,
        S_i = eps_g rho (Y_i,new - Y_i)/deltaT                   [kg/(m3 s)]
    added explicitly. They are computed on the first call of the step (detected by the
    time index) and then HELD over the PIMPLE outer iterations: the chemistry is
    operator-split from the flow, and the step's result is that of the state at the
    start of the step.

    Temperature inside the cell integration (keyword temperature):
      coupled    the gas takes the heat of reaction and exchanges it with the cell's
                 catalyst over the step: heat capacity particleHeatCapacity x
                 rho_p (1 - eps_g) per volume, conductance and temperature from the
                 coupling's particleHeatTransfer and particleTemperature fields.  In a
                 dense cell the catalyst holds ~4000x the gas's heat capacity and relaxes
                 it within microseconds, close to a CFD step: this is the form that
                 matches the cell's own physics (chemistry/tests/test_cell_thermal.c:
                 within 1e-6 of a reference where the adiabatic gas alone is +1.6% (1e-5
                 s step) to +4.1% (2e-5 s) on R1 and the frozen T -1.1 to -1.3%).
      adiabatic  the gas alone takes the heat (no particles: a closed box);
      frozen     T held (isothermal verification).

    Energy (keyword heatRelease):
      gas   Sh = -sum_i Hc_i S_i with Hc_i the species' heat of formation from the
            gas thermo itself (basicSpecieMixture::Hc), so that sensible energy plus
            formation energy is conserved to round-off in OpenFOAM's own data;
      none  Sh = +sum_i HE_i(p, T) S_i: the gas keeps its temperature (an ideal
            thermostat, for isothermal verification).

    The gas must be a psiReactionThermo or rhoReactionThermo (multiComponentMixture
    or reactingMixture; sensible or absolute enthalpy or internal energy) with the
    species CO H2 CH4 H2O CO2 and AR (or Ar) and no others.

    Writes R1 and R2, the step-mean rates of the two reactions per total volume in
    kmol m^-3 s^-1 (the paper's Fig. 8), AUTO_WRITE.

    Works with both source signatures: fvOptions(rho, Yi) (reactingFoam) and
    fvOptions(alpha, rho, Yi) (bfbReactingDEMFoam, alpha = eps_g); the source is the
    same in both, per unit total volume.

Usage
    system/controlDict:  libs ("libbfbCatalyticMethanation.so");
    constant/fvOptions (or system/fvOptions):
    \verbatim
    catalyst
    {
        type            catalyticMethanation;
        selectionMode   all;            // cellSetOption: all | cellZone | cellSet | points
        particleDensity 1680;           // kg/m3, rho_p (required)
        voidfraction    voidfraction;   // gas-fraction field (default voidfraction):
                                        // the registered one (the coupling's), else
                                        // read from the start time directory
        backend         rosenbrock;     // rosenbrock | cvode
        method          RODAS4;         // RODAS4 | RODAS3 (rosenbrock)
        rtol            1e-6;
        atol            1e-12;
        temperature     coupled;        // coupled | adiabatic | frozen: T inside the cell
                                        // integration (below)
        particleHeatCapacity 1000;      // J/(kg K), the catalyst's c_p (coupled only)
        heatRelease     gas;            // gas | none
        minSolidFraction 1e-10;         // cells with 1 - eps_g below it: no catalyst
        // thermFile, tranFile, mechanismFile: libbfbchem data (default: shipped)
    }
    \endverbatim

    The species named inertSpecie in thermophysicalProperties (reactingFoam solves it
    as 1 - sum of the others) is not warned about when its source is never applied:
    the sources sum to zero, so it receives its own source implicitly.

SourceFiles
    catalyticMethanation.C
    catalyticMethanationCoeffs.C
    bfbCellChemistry.c  (per-cell work, in C)
\*---------------------------------------------------------------------------*/

#ifndef catalyticMethanation_H
#define catalyticMethanation_H

#include "cellSetOption.H"
#include "volFields.H"
#include "FixedList.H"

#include "bfbCellChemistry.h"
#include "bfbFieldNames.h"

namespace Foam
{

class basicThermo;
class basicSpecieMixture;

namespace fv
{

class catalyticMethanation
:
    public cellSetOption
{
public:

    //- Registered by the CFD-DEM coupling (demCoupling) with the gas-particle heat
    //  exchange: the cell's mean particle temperature weighted by h A (K), and the
    //  particles' sum h_i A_i per cell volume (W/(m3 K)), both of the step's start
    static const word particleTemperatureName;
    static const word particleHeatTransferName;

    enum class heatReleaseMode { gas, none };

private:

    // Settings

        word voidfractionName_;
        scalar rhoP_;                  // kg/m3
        scalar minSolidFraction_;
        bfbchem_backend_t backend_;
        bfbchem_rosenbrock_t method_;
        scalar rtol_, atol_;
        bfb_cellchem_temperature_t temperature_;
        scalar cpP_;                   // J/(kg K), catalyst c_p (coupled)
        heatReleaseMode heatRelease_;
        fileName thermFile_, tranFile_, mechanismFile_;

    // Gas

        const basicThermo& thermo_;
        const basicSpecieMixture& composition_;
        FixedList<label, BFBCHEM_NSP> speciei_;  // OpenFOAM index per bfbchem species
        labelList fieldSpecies_;                 // per fieldNames_: bfbchem index, -1 energy
        bool absoluteEnergy_;                    // he is ha or ea
        word inertSpecie_;                       // thermo's inertSpecie, if any

    // Chemistry

        bfbchem_t* chem_;
        bfb_cellchem_t cellChem_;

    // Catalyst: our own copy when no registered field has that name
        autoPtr<volScalarField> voidfractionRead_;

    // The step's sources, held over the outer iterations

        label timeIndex_;
        labelList catCells_;           // cells with catalyst
        List<scalar> S_;               // BFBCHEM_NSP per catalyst cell, kg/(m3 s)
        List<scalar> Sh_;              // W/m3
        volScalarField R1_, R2_;       // kmol/(m3 s)

    // Work counters

        scalar totalWallTime_;         // s, this rank
        scalar lastWallTime_;
        label lastCells_;
        label lastSteps_;


    // Private Member Functions

        //- Parse the coefficients and (re)create the chemistry
        void readCoeffs();

        //- libbfbchem and the cell integrator from the coefficients read
        void createChemistry();

        //- Word keyword with its allowed values; FatalIOError otherwise
        label readChoice
        (
            const word& key,
            const wordList& allowed,
            const word& deflt
        ) const;

        //- The gas-fraction field
        const volScalarField& voidfraction() const;

        //- The coupling's per-cell particle field (temperature coupled); FatalIOError
        //  naming it and the alternatives when it is not registered
        const volScalarField& particleField(const word& fieldName) const;

        //- The temperature mode for the log
        word temperatureName() const;

        //- Integrate the catalyst cells over the step (first call of a step)
        void integrate(const volScalarField& rho);

        //- Add the held source of field fieldi to eqn
        void apply(fvMatrix<scalar>& eqn, const label fieldi) const;

        void freeChemistry();

        catalyticMethanation(const catalyticMethanation&) = delete;
        void operator=(const catalyticMethanation&) = delete;


public:

    //- Runtime type information
    TypeName("catalyticMethanation");


    // Constructors

        catalyticMethanation
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~catalyticMethanation();


    // Member Functions

        using cellSetOption::addSup;

        //- Accumulated wall time of the chemistry on this rank, s
        scalar chemistryWallTime() const
        {
            return totalWallTime_;
        }

        //- Wall time of the chemistry of the last step on this rank, s
        scalar lastChemistryWallTime() const
        {
            return lastWallTime_;
        }

        //- Not for equations without density: this source is a mass rate
        virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

        //- reactingFoam's form: ddt(rho, Yi) ... == fvOptions(rho, Yi)
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<scalar>& eqn,
            const label fieldi
        );

        //- Gas-fraction form: ddt(alpha, rho, Yi) ... == fvOptions(alpha, rho, Yi)
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            fvMatrix<scalar>& eqn,
            const label fieldi
        );

        //- Active (cellSetOption's time window); zeroes R1, R2 when it closes
        virtual bool isActive();

        //- Warn about fields never applied, but for the inert specie
        virtual void checkApplied() const;

        //- Re-read the coefficients
        virtual bool read(const dictionary& dict);
};


} // End namespace fv
} // End namespace Foam

#endif
