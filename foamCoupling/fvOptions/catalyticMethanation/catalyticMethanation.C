/*---------------------------------------------------------------------------*\
    catalyticMethanation: see catalyticMethanation.H.  The per-cell work is in
    bfbCellChemistry.c; this file maps OpenFOAM's fields onto it.
\*---------------------------------------------------------------------------*/

#include "catalyticMethanation.H"
#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "bfbGasThermo.H"
#include "psiReactionThermo.H"
#include "rhoReactionThermo.H"
#include "basicSpecieMixture.H"
#include "IOmanip.H"

#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(catalyticMethanation, 0);
    addToRunTimeSelectionTable(option, catalyticMethanation, dictionary);
}
}


namespace
{



// The species mixture of a reacting thermo (the two v1912 families have no common base).
const Foam::basicSpecieMixture& compositionOf
(
    const Foam::basicThermo& thermo,
    const Foam::dictionary& dict
)
{
    using namespace Foam;
    if (const psiReactionThermo* t = dynamic_cast<const psiReactionThermo*>(&thermo))
    {
        return t->composition();
    }
    if (const rhoReactionThermo* t = dynamic_cast<const rhoReactionThermo*>(&thermo))
    {
        return t->composition();
    }
    FatalIOErrorInFunction(dict)
        << "catalyticMethanation: the gas thermo " << thermo.thermoName()
        << " is not a psiReactionThermo or rhoReactionThermo (a species mixture "
        << "with CO H2 CH4 H2O CO2 AR is needed)" << exit(FatalIOError);
    return dynamic_cast<const psiReactionThermo&>(thermo).composition();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fv::catalyticMethanation::freeChemistry()
{
    if (chem_)
    {
        bfbchem_free(chem_);
        chem_ = nullptr;
    }
}


const Foam::word Foam::fv::catalyticMethanation::particleTemperatureName
(
    BFB_FIELD_PARTICLE_TEMPERATURE
);
const Foam::word Foam::fv::catalyticMethanation::particleHeatTransferName
(
    BFB_FIELD_PARTICLE_HEAT_TRANSFER
);


const Foam::volScalarField&
Foam::fv::catalyticMethanation::particleField(const word& fieldName) const
{
    if (!mesh_.foundObject<volScalarField>(fieldName))
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": 'temperature coupled' needs the "
            << "particles' field '" << fieldName << "', which bfbReactingDEMFoam's coupling "
            << "registers when the DEM script's fix bfb/exchange has 'heat yes'; without a "
            << "gas-particle heat exchange set 'temperature adiabatic' or 'temperature frozen'"
            << exit(FatalIOError);
    }
    return mesh_.lookupObject<volScalarField>(fieldName);
}


Foam::word Foam::fv::catalyticMethanation::temperatureName() const
{
    switch (temperature_)
    {
        case BFB_CELLCHEM_COUPLED: return "coupled (particleHeatCapacity " + Foam::name(cpP_) + " J/(kg K))";
        case BFB_CELLCHEM_ADIABATIC: return "adiabatic";
        default: return "frozen";
    }
}


const Foam::volScalarField&
Foam::fv::catalyticMethanation::voidfraction() const
{
    // The registered field wins, should one appear after our construction
    if (mesh_.foundObject<volScalarField>(voidfractionName_))
    {
        return mesh_.lookupObject<volScalarField>(voidfractionName_);
    }
    if (!voidfractionRead_.valid())
    {
        FatalErrorInFunction
            << "catalyticMethanation " << name_ << ": gas fraction field '"
            << voidfractionName_ << "' is no longer registered" << exit(FatalError);
    }
    return *voidfractionRead_;
}


void Foam::fv::catalyticMethanation::integrate(const volScalarField& rho)
{
    const volScalarField& eps = voidfraction();
    const volScalarField& T = thermo_.T();
    const volScalarField& p = thermo_.p();
    const scalar dt = mesh_.time().deltaTValue();

    // Cells without catalyst are left out here: no call at all
    DynamicList<label> cat(cells_.size());
    for (const label c : cells_)
    {
        if (1 - eps[c] >= minSolidFraction_)
        {
            cat.append(c);
        }
    }
    catCells_.transfer(cat);
    const label n = catCells_.size();

    // coupled: the cell's catalyst temperature and the particles' h A per volume, as
    // the CFD-DEM coupling hands them over for this step
    const bool coupled = temperature_ == BFB_CELLCHEM_COUPLED;
    const volScalarField* Tp = coupled ? &particleField(particleTemperatureName) : nullptr;
    const volScalarField* hAp = coupled ? &particleField(particleHeatTransferName) : nullptr;
    List<scalar> Tc(n), pc(n), Yc(BFBCHEM_NSP*n), epsc(n), rhoc(n), R(BFBCHEM_NRX*n);
    List<scalar> Tpc(coupled ? n : 0), hApc(coupled ? n : 0);
    forAll(catCells_, j)
    {
        const label c = catCells_[j];
        Tc[j] = T[c];
        pc[j] = p[c];
        epsc[j] = eps[c];
        rhoc[j] = rho[c];
        if (coupled)
        {
            Tpc[j] = (*hAp)[c] > 0 ? (*Tp)[c] : T[c];
            hApc[j] = (*hAp)[c];
        }
        for (label k = 0; k < BFBCHEM_NSP; ++k)
        {
            Yc[BFBCHEM_NSP*j + k] = composition_.Y(speciei_[k])[c];
        }
    }
    S_.setSize(BFBCHEM_NSP*n);

    const auto t0 = std::chrono::steady_clock::now();
    bfb_cellchem_totals_t tot;
    long failed = -1;
    const int rc = bfb_cellchem_cells
    (
        &cellChem_, n, Tc.cdata(), pc.cdata(), Yc.cdata(), epsc.cdata(),
        rhoc.cdata(), coupled ? Tpc.cdata() : nullptr, coupled ? hApc.cdata() : nullptr,
        dt, S_.data(), R.data(), &tot, &failed
    );
    lastWallTime_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    totalWallTime_ += lastWallTime_;

    if (rc)
    {
        const label j = failed;
        const label c = catCells_[j];
        FatalErrorInFunction
            << setprecision(10)
            << "catalyticMethanation " << name_ << ": the chemistry failed in cell "
            << c << " (processor " << Pstream::myProcNo() << ", centre "
            << mesh_.C()[c] << ") over dt = " << dt << " s at T = " << T[c]
            << " K, p = " << p[c] << " Pa, eps_g = " << eps[c]
            << (coupled ? ", catalyst T = " + Foam::name(Tpc[j]) + " K, h A = "
                + Foam::name(hApc[j]) + " W/(m3 K)" : std::string())
            << ", rho = "
            << rho[c] << " kg/m3, Y (CO H2 CH4 H2O CO2 Ar) = ("
            << Yc[BFBCHEM_NSP*j] << ' ' << Yc[BFBCHEM_NSP*j + 1] << ' '
            << Yc[BFBCHEM_NSP*j + 2] << ' ' << Yc[BFBCHEM_NSP*j + 3] << ' '
            << Yc[BFBCHEM_NSP*j + 4] << ' ' << Yc[BFBCHEM_NSP*j + 5] << "): "
            << bfbchem_strerror(rc) << ": " << cellChem_.msg << exit(FatalError);
    }

    // Energy: formation enthalpy released into the gas, or the thermostat
    Sh_.setSize(n);
    scalarField& R1 = R1_.primitiveFieldRef();
    scalarField& R2 = R2_.primitiveFieldRef();
    R1 = 0;
    R2 = 0;
    forAll(catCells_, j)
    {
        const label c = catCells_[j];
        const scalar* S = &S_[BFBCHEM_NSP*j];
        scalar sh = 0;
        for (label k = 0; k < BFBCHEM_NSP; ++k)
        {
            if (heatRelease_ == heatReleaseMode::gas)
            {
                // sensible energy + sum_i Y_i Hc_i is the conserved total; an
                // absolute energy already holds the formation part
                if (!absoluteEnergy_)
                {
                    sh -= composition_.Hc(speciei_[k])*S[k];
                }
            }
            else
            {
                // d(rho he)/dt = sum_i he_i(T) S_i leaves T unchanged
                sh += composition_.HE(speciei_[k], p[c], T[c])*S[k];
            }
        }
        Sh_[j] = sh;
        R1[c] = R[BFBCHEM_NRX*j + BFBCHEM_R_METH];
        R2[c] = R[BFBCHEM_NRX*j + BFBCHEM_R_WGS];
    }
    R1_.correctBoundaryConditions();
    R2_.correctBoundaryConditions();

    lastCells_ = label(tot.cells);
    lastSteps_ = label(tot.steps);
    if (log)
    {
        const label clipped = returnReduce(label(tot.clipped), sumOp<label>());
        Info<< "catalyticMethanation " << name_ << ": "
            << returnReduce(lastCells_, sumOp<label>()) << " cells integrated, "
            << returnReduce(lastSteps_, sumOp<label>()) << " internal steps, "
            << "chemistry wall time " << returnReduce(lastWallTime_, maxOp<scalar>())
            << " s";
        if (clipped)
        {
            Info<< ", " << clipped << " cells with Y < -1e-8 clipped";
        }
        Info<< endl;
    }
}


void Foam::fv::catalyticMethanation::apply
(
    fvMatrix<scalar>& eqn,
    const label fieldi
) const
{
    // Explicit (Su, eqn += S V): S is the step's change from a stiff, positivity-keeping
    // integration, so it is bounded (Y + S dt/(eps rho) stays in [0, 1]) and conserves
    // the elements and the mass exactly.  An implicit part (Sp, linearised in Y_i) would
    // make the change depend on the solved Y_i, species by species, and break both; a
    // bounded explicit change needs no implicit help to stay stable.
    const scalarField& V = mesh_.V();
    scalarField& source = eqn.source();
    const label k = fieldSpecies_[fieldi];
    forAll(catCells_, j)
    {
        const label c = catCells_[j];
        source[c] -= V[c]*(k >= 0 ? S_[BFBCHEM_NSP*j + k] : Sh_[j]);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::catalyticMethanation::catalyticMethanation
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    cellSetOption(name, modelType, dict, mesh),
    voidfractionName_("voidfraction"),
    rhoP_(0),
    minSolidFraction_(1e-10),
    backend_(BFBCHEM_ROSENBROCK),
    method_(BFBCHEM_RODAS4),
    rtol_(1e-6),
    atol_(1e-12),
    temperature_(BFB_CELLCHEM_COUPLED),
    cpP_(0),
    heatRelease_(heatReleaseMode::gas),
    thermo_(bfb::lookupGasThermo(mesh, coeffs_, typeName, "a psiReactionThermo or rhoReactionThermo")),
    composition_(compositionOf(thermo_, coeffs_)),
    speciei_(-1),
    fieldSpecies_(),
    absoluteEnergy_(false),
    inertSpecie_(),
    chem_(nullptr),
    cellChem_(),
    voidfractionRead_(),
    timeIndex_(-1),
    catCells_(),
    S_(),
    Sh_(),
    R1_
    (
        IOobject
        (
            "R1", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimMoles/dimVolume/dimTime, Zero)  // kmol/(m3 s)
    ),
    R2_
    (
        IOobject
        (
            "R2", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimMoles/dimVolume/dimTime, Zero)
    ),
    totalWallTime_(0),
    lastWallTime_(0),
    lastCells_(0),
    lastSteps_(0)
{
    // Species by name onto libbfbchem's fixed order (chemkinToFoam spells argon AR)
    const speciesTable& species = composition_.species();
    for (label k = 0; k < BFBCHEM_NSP; ++k)
    {
        word s(bfbchem_species_name(k));
        if (k == BFBCHEM_AR && !species.found(s))
        {
            s = "AR";
        }
        if (!species.found(s))
        {
            FatalIOErrorInFunction(coeffs_)
                << "catalyticMethanation " << name_ << ": gas species "
                << bfbchem_species_name(k)
                << (k == BFBCHEM_AR ? " (AR or Ar)" : "")
                << " is missing from the thermo's species " << species
                << exit(FatalIOError);
        }
        speciei_[k] = species[s];
    }
    if (species.size() != BFBCHEM_NSP)
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": the gas has species "
            << species << "; the methanation chemistry knows only "
            << "CO H2 CH4 H2O CO2 AR" << exit(FatalIOError);
    }

    // Fields: the six species and the energy.  A solver that solves the inert specie
    // as 1 - sum of the others (reactingFoam's inertSpecie) never applies its source:
    // that is right, since sum_i S_i = 0 gives it its source implicitly, and
    // checkApplied() does not warn about it.
    inertSpecie_ = thermo_.lookupOrDefault<word>("inertSpecie", word::null);
    const word heName(thermo_.he().name());
    absoluteEnergy_ = (heName == "ha" || heName == "ea");
    fieldNames_.setSize(BFBCHEM_NSP + 1);
    fieldSpecies_.setSize(BFBCHEM_NSP + 1);
    for (label k = 0; k < BFBCHEM_NSP; ++k)
    {
        fieldNames_[k] = composition_.Y(speciei_[k]).name();
        fieldSpecies_[k] = k;
    }
    fieldNames_[BFBCHEM_NSP] = heName;
    fieldSpecies_[BFBCHEM_NSP] = -1;
    applied_.setSize(fieldNames_.size(), false);

    Info<< incrIndent;
    readCoeffs();
    Info<< indent << "- fields " << fieldNames_ << decrIndent << endl;
}


Foam::fv::catalyticMethanation::~catalyticMethanation()
{
    freeChemistry();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fv::catalyticMethanation::isActive()
{
    const bool active = cellSetOption::isActive();
    if (!active && timeIndex_ >= 0)
    {
        // Past 'duration': the written rates must not be those of the last active step
        R1_.primitiveFieldRef() = 0;
        R2_.primitiveFieldRef() = 0;
        timeIndex_ = -1;
    }
    return active;
}


void Foam::fv::catalyticMethanation::checkApplied() const
{
    forAll(applied_, i)
    {
        if (!applied_[i] && fieldNames_[i] != inertSpecie_)
        {
            WarningInFunction
                << "Source " << name_ << " defined for field " << fieldNames_[i]
                << " but never used" << endl;
        }
    }
}


void Foam::fv::catalyticMethanation::addSup
(
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << "catalyticMethanation " << name_ << ": field " << fieldNames_[fieldi]
        << " is solved without density; the reaction source is a mass rate and "
        << "needs fvOptions(rho, field) or fvOptions(alpha, rho, field)"
        << exit(FatalError);
}


void Foam::fv::catalyticMethanation::addSup
(
    const volScalarField& rho,
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    // The chemistry runs on the first call of a time step; the later outer
    // iterations reuse its sources (operator splitting, see the class notes)
    if (mesh_.time().timeIndex() != timeIndex_)
    {
        integrate(rho);
        timeIndex_ = mesh_.time().timeIndex();
    }
    apply(eqn, fieldi);
}


void Foam::fv::catalyticMethanation::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    // alpha is the gas fraction: the source is per unit total volume and already
    // carries eps_g (from the voidfraction field), so it is the same as above
    addSup(rho, eqn, fieldi);
}


bool Foam::fv::catalyticMethanation::read(const dictionary& dict)
{
    if (cellSetOption::read(dict))
    {
        readCoeffs();
        return true;
    }
    return false;
}


// ************************************************************************* //
