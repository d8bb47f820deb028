/*---------------------------------------------------------------------------*\
    frontBackWallHeat: see frontBackWallHeat.H.  The law is in bfbWallHeat.c; this
    file maps OpenFOAM's fields onto it.
\*---------------------------------------------------------------------------*/

#include "frontBackWallHeat.H"
#include "bfbKeywordCheck.H"
#include "addToRunTimeSelectionTable.H"
#include "fvMatrices.H"
#include "bfbGasThermo.H"
#include "basicThermo.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(frontBackWallHeat, 0);
    addToRunTimeSelectionTable(option, frontBackWallHeat, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::fv::frontBackWallHeat::meshDepth() const
{
    // geometricD is -1 in the directions of empty patches (and wedges)
    const Vector<label>& D = mesh_.geometricD();
    label dir = -1, nEmpty = 0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (D[d] < 0)
        {
            dir = d;
            ++nEmpty;
        }
    }
    if (nEmpty != 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "frontBackWallHeat " << name_ << ": the mesh has " << nEmpty
            << " empty directions, not one: give keyword 'depth' (m, the gas layer's "
            << "extent from front to back)" << exit(FatalIOError);
    }
    return mesh_.bounds().span()[dir];
}


void Foam::fv::frontBackWallHeat::readCoeffs()
{
    bfb::checkKeywords
    (
        coeffs_, coeffs_, {"heatTransfer", "Nusselt", "wallTemperature", "depth", "kappa"},
        bfb::fvOptionKeywords(), "frontBackWallHeat " + name_
    );
    const wordList models({"halfDepthConduction", "slotFlow"});
    const word model(coeffs_.lookupOrDefault<word>("heatTransfer", "slotFlow"));
    const label modeli = models.find(model);
    if (modeli < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "frontBackWallHeat " << name_ << ": keyword 'heatTransfer': unknown "
            << "value '" << model << "'; allowed values: " << models
            << exit(FatalIOError);
    }
    if (modeli == 0 && coeffs_.found("Nusselt"))
    {
        FatalIOErrorInFunction(coeffs_)
            << "frontBackWallHeat " << name_ << ": keyword 'Nusselt' is for "
            << "heatTransfer slotFlow; halfDepthConduction has Nu_Dh = 4"
            << exit(FatalIOError);
    }
    const scalar Nu = coeffs_.lookupOrDefault<scalar>
    (
        "Nusselt", BFB_WALLHEAT_NU_SLOT_ISOTHERMAL
    );
    if (modeli == 1 && !(Nu > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "frontBackWallHeat " << name_ << ": keyword 'Nusselt' (" << Nu
            << ") must be positive" << exit(FatalIOError);
    }
    const scalar Tw = coeffs_.get<scalar>("wallTemperature");
    depthFromMesh_ = !coeffs_.found("depth");
    const scalar depth =
        depthFromMesh_ ? meshDepth() : coeffs_.get<scalar>("depth");
    kappaName_ = coeffs_.lookupOrDefault<word>("kappa", "kappa");

    if
    (
        bfb_wallheat_init
        (
            &law_,
            modeli == 0 ? BFB_WALLHEAT_HALF_DEPTH : BFB_WALLHEAT_SLOT_FLOW,
            modeli == 0 ? 0 : Nu,
            depth,
            Tw
        )
    )
    {
        FatalIOErrorInFunction(coeffs_)
            << "frontBackWallHeat " << name_ << ": keywords 'wallTemperature' (K), "
            << "'depth' (m), 'Nusselt': " << law_.msg << exit(FatalIOError);
    }

    Info<< indent << "- front and back walls at T_w = " << law_.T_wall_K
        << " K, depth " << law_.depth_m << " m ("
        << (depthFromMesh_ ? "the mesh's" : "given") << "), " << model
        << " Nu_Dh = " << law_.nusselt << ": h_v = Nu kappa/depth^2 = "
        << bfb_wallheat_coefficient(&law_, 1) << " kappa W/(m3 K), kappa from '"
        << kappaName_ << "'" << endl;
}


void Foam::fv::frontBackWallHeat::apply(fvMatrix<scalar>& eqn)
{
    const label n = cells_.size();
    const volScalarField& T = thermo_.T();
    const volScalarField& p = thermo_.p();

    // The gas conductivity: the solver's field (mixture-averaged), else the thermo's
    tmp<volScalarField> tkappa;
    if (mesh_.foundObject<volScalarField>(kappaName_))
    {
        tkappa = tmp<volScalarField>(mesh_.lookupObject<volScalarField>(kappaName_));
    }
    else
    {
        tkappa = thermo_.kappa();
    }
    const volScalarField& kappa = tkappa();
    const tmp<volScalarField> tCp(thermo_.Cp());
    const volScalarField& Cp = tCp();

    scalarField pc(n), kc(n), cpc(n);
    forAll(cells_, j)
    {
        const label c = cells_[j];
        pc[j] = p[c];
        kc[j] = kappa[c];
        cpc[j] = Cp[c];
    }
    const scalarField heWall
    (
        thermo_.he(pc, scalarField(n, law_.T_wall_K), cells_)
    );

    scalarField Sp(n), Su(n);
    long bad = -1;
    if
    (
        bfb_wallheat_linearise
        (
            &law_, size_t(n), kc.cdata(), cpc.cdata(), heWall.cdata(), Sp.data(),
            Su.data(), &bad
        )
    )
    {
        const label c = cells_[label(bad)];
        FatalErrorInFunction
            << "frontBackWallHeat " << name_ << ": cell " << c << " (processor "
            << Pstream::myProcNo() << ", centre " << mesh_.C()[c] << ") at T = "
            << T[c] << " K: " << law_.msg << exit(FatalError);
    }

    // fvMatrix convention: the term Sp he + Su is diag += Sp V, source -= Su V
    const scalarField& V = mesh_.V();
    scalarField& diag = eqn.diag();
    scalarField& source = eqn.source();
    forAll(cells_, j)
    {
        const label c = cells_[j];
        diag[c] += Sp[j]*V[c];
        source[c] -= Su[j]*V[c];
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::frontBackWallHeat::frontBackWallHeat
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    cellSetOption(name, modelType, dict, mesh),
    thermo_(bfb::lookupGasThermo(mesh, coeffs_, typeName, "its thermo")),
    kappaName_("kappa"),
    depthFromMesh_(true),
    law_()
{
    fieldNames_.setSize(1, thermo_.he().name());
    applied_.setSize(1, false);

    Info<< incrIndent;
    readCoeffs();
    Info<< decrIndent;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::frontBackWallHeat::addSup
(
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << "frontBackWallHeat " << name_ << ": field " << fieldNames_[fieldi]
        << " is solved without density; the wall sink is a heat rate and needs "
        << "fvOptions(rho, he) or fvOptions(alpha, rho, he)" << exit(FatalError);
}


void Foam::fv::frontBackWallHeat::addSup
(
    const volScalarField& rho,
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    apply(eqn);
}


void Foam::fv::frontBackWallHeat::addSup
(
    const volScalarField& alpha,
    const volScalarField& rho,
    fvMatrix<scalar>& eqn,
    const label fieldi
)
{
    // Per unit total volume: the wall area of a cell is its face, whatever eps_g
    apply(eqn);
}


bool Foam::fv::frontBackWallHeat::read(const dictionary& dict)
{
    if (cellSetOption::read(dict))
    {
        readCoeffs();
        return true;
    }
    return false;
}


// ************************************************************************* //
