/*---------------------------------------------------------------------------*\
    catalyticMethanation: its coefficients (keywords checked, choices named) and
    the libbfbchem objects they configure.
\*---------------------------------------------------------------------------*/

#include "catalyticMethanation.H"
#include "bfbKeywordCheck.H"
#include "basicSpecieMixture.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::fv::catalyticMethanation::readChoice
(
    const word& key,
    const wordList& allowed,
    const word& deflt
) const
{
    const word value(coeffs_.lookupOrDefault<word>(key, deflt));
    const label i = allowed.find(value);
    if (i < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": keyword '" << key
            << "': unknown value '" << value << "'; allowed values: "
            << allowed << exit(FatalIOError);
    }
    return i;
}


void Foam::fv::catalyticMethanation::readCoeffs()
{
    bfb::checkKeywords
    (
        coeffs_, coeffs_,
        {
            "voidfraction", "particleDensity", "minSolidFraction", "rtol", "atol", "backend",
            "method", "temperature", "particleHeatCapacity", "heatRelease", "thermFile",
            "tranFile", "mechanismFile"
        },
        bfb::fvOptionKeywords(), "catalyticMethanation " + name_
    );
    voidfractionName_ =
        coeffs_.lookupOrDefault<word>("voidfraction", "voidfraction");
    rhoP_ = coeffs_.get<scalar>("particleDensity");
    minSolidFraction_ = coeffs_.lookupOrDefault<scalar>("minSolidFraction", 1e-10);
    rtol_ = coeffs_.lookupOrDefault<scalar>("rtol", 1e-6);
    atol_ = coeffs_.lookupOrDefault<scalar>("atol", 1e-12);
    if (!(rhoP_ > 0) || !(rtol_ > 0) || !(atol_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": particleDensity (" << rhoP_
            << " kg/m3), rtol (" << rtol_ << ") and atol (" << atol_
            << ") must be positive" << exit(FatalIOError);
    }

    backend_ =
        readChoice("backend", {"rosenbrock", "cvode"}, "rosenbrock") == 0
      ? BFBCHEM_ROSENBROCK : BFBCHEM_CVODE;
    if (backend_ == BFBCHEM_CVODE && !bfbchem_cvode_available())
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": keyword 'backend': cvode is "
            << "not built into this libbfbchem; allowed values: (rosenbrock)"
            << exit(FatalIOError);
    }
    method_ =
        readChoice("method", {"RODAS4", "RODAS3"}, "RODAS4") == 0
      ? BFBCHEM_RODAS4 : BFBCHEM_RODAS3;
    // The gas temperature inside the cell integration; coupled (gas + catalyst) is the
    // form that matches a dense cell's own gas-catalyst heat exchange over a CFD step
    // (bfbCellChemistry.h)
    static const bfb_cellchem_temperature_t modes[3] =
        {BFB_CELLCHEM_COUPLED, BFB_CELLCHEM_ADIABATIC, BFB_CELLCHEM_FROZEN};
    temperature_ =
        modes[readChoice("temperature", {"coupled", "adiabatic", "frozen"}, "coupled")];
    cpP_ = 0;
    // 'temperature coupled' takes the coupling's particle fields: refuse it before the run
    // when there are none (reactingFoam, or the coupling without a heat exchange)
    if (temperature_ == BFB_CELLCHEM_COUPLED)
    {
        particleField(particleTemperatureName);
        particleField(particleHeatTransferName);
        cpP_ = coeffs_.get<scalar>("particleHeatCapacity");
        if (!(cpP_ > 0))
        {
            FatalIOErrorInFunction(coeffs_)
                << "catalyticMethanation " << name_ << ": particleHeatCapacity ("
                << cpP_ << " J/(kg K)) must be positive (temperature coupled)"
                << exit(FatalIOError);
        }
    }
    heatRelease_ =
        readChoice("heatRelease", {"gas", "none"}, "gas") == 0
      ? heatReleaseMode::gas : heatReleaseMode::none;

    createChemistry();
}


void Foam::fv::catalyticMethanation::createChemistry()
{
    // Data files: relative names are relative to the case
    auto dataFile = [this](const word& key) -> fileName
    {
        fileName f;
        if (coeffs_.readIfPresent(key, f))
        {
            f.expand();
            if (!f.isAbsolute())
            {
                f = mesh_.time().globalPath()/f;
            }
        }
        return f;
    };
    thermFile_ = dataFile("thermFile");
    tranFile_ = dataFile("tranFile");
    mechanismFile_ = dataFile("mechanismFile");

    freeChemistry();
    if
    (
        bfbchem_create
        (
            &chem_,
            thermFile_.empty() ? nullptr : thermFile_.c_str(),
            tranFile_.empty() ? nullptr : tranFile_.c_str(),
            mechanismFile_.empty() ? nullptr : mechanismFile_.c_str()
        )
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": libbfbchem: "
            << bfbchem_last_error(nullptr) << exit(FatalIOError);
    }
    int rc = bfbchem_set_backend(chem_, backend_);
    if (!rc) rc = bfbchem_set_rosenbrock(chem_, method_);
    if (!rc) rc = bfbchem_set_tolerances(chem_, rtol_, atol_);
    if (rc)
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": libbfbchem: "
            << bfbchem_strerror(rc) << ": " << bfbchem_last_error(chem_)
            << exit(FatalIOError);
    }

    // The gas's molar masses in libbfbchem's order (W is in kg/kmol)
    double W[BFBCHEM_NSP];
    for (label k = 0; k < BFBCHEM_NSP; ++k)
    {
        W[k] = 1e-3*composition_.W(speciei_[k]);
    }
    if
    (
        bfb_cellchem_init
        (
            &cellChem_, chem_, W, rhoP_, minSolidFraction_, temperature_, cpP_
        )
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "catalyticMethanation " << name_ << ": " << cellChem_.msg
            << exit(FatalIOError);
    }

    // Our own gas fraction only when no registered field has the name (the coupled
    // solver registers its voidfraction; a reactingFoam case provides a file).
    if
    (
        !mesh_.foundObject<volScalarField>(voidfractionName_)
     && (!voidfractionRead_.valid() || voidfractionRead_->name() != voidfractionName_)
    )
    {
        voidfractionRead_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    voidfractionName_,
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false  // not registered: never shadows a solver's field
                ),
                mesh_
            )
        );
    }

    Info<< indent << "- catalyst: rho_p " << rhoP_ << " kg/m3, gas fraction '"
        << voidfractionName_ << "'"
        << (voidfractionRead_.valid() ? " (read)" : " (registered)")
        << "; " << (backend_ == BFBCHEM_CVODE ? "cvode" : "rosenbrock")
        << (method_ == BFBCHEM_RODAS4 ? " RODAS4" : " RODAS3")
        << ", rtol " << rtol_ << ", atol " << atol_ << ", temperature "
        << temperatureName() << ", heatRelease "
        << (heatRelease_ == heatReleaseMode::gas ? "gas" : "none") << endl;
}
