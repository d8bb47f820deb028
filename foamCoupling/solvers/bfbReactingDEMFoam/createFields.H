Info<< "Reading thermophysical properties\n" << endl;

// A multi-component mixture (the reacting case) is a psiReactionThermo and brings the
// species equations; a pure gas (cold flow) is a psiThermo and has none.
const dictionary thermoType
(
    IOdictionary
    (
        IOobject
        (
            "thermophysicalProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    ).subDict("thermoType")
);
const bool multiComponent = thermoType.get<word>("mixture") != "pureMixture";

autoPtr<psiThermo> pThermo;
psiReactionThermo* reactionThermoPtr = nullptr;
if (multiComponent)
{
    reactionThermoPtr = psiReactionThermo::New(mesh).ptr();
    pThermo.reset(reactionThermoPtr);
}
else
{
    pThermo = psiThermo::New(mesh);
}
psiThermo& thermo = pThermo();
thermo.validate(args.executable(), "h");
volScalarField& p = thermo.p();
const volScalarField& psi = thermo.psi();
volScalarField& T = thermo.T();

// Eqs. (3)-(4) on or off, by the case (system/fvSolution PIMPLE): a cold-flow case
// solves neither and pays nothing.
const bool solveEnergy =
    pimple.dict().lookupOrDefault<bool>("solveEnergy", multiComponent);
const bool solveSpecies =
    multiComponent && pimple.dict().lookupOrDefault<bool>("solveSpecies", true);
if (pimple.dict().lookupOrDefault<bool>("solveSpecies", false) && !multiComponent)
{
    FatalIOErrorInFunction(pimple.dict())
        << "solveSpecies needs a multi-component mixture in "
        << "constant/thermophysicalProperties (thermoType/mixture), not pureMixture"
        << exit(FatalIOError);
}
if (solveEnergy && thermoType.get<word>("energy") != "sensibleEnthalpy")
{
    FatalIOErrorInFunction(thermoType)
        << "energy " << thermoType.get<word>("energy") << ": the energy equation (3) is "
        << "solved for the sensible enthalpy; set 'energy sensibleEnthalpy;'"
        << exit(FatalIOError);
}
Info<< "Energy equation (3): " << (solveEnergy ? "on" : "off")
    << ", species equations (4): " << (solveSpecies ? "on" : "off") << nl << endl;

volScalarField rho
(
    IOobject("rho", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    thermo.rho()
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "readGravitationalAcceleration.H"

// Laminar gas: the particle scale is below the cell scale (paper, section 2.4).
// Transport of a mixture from libbfbchem (gasTransport.H), of a pure gas from the thermo.
volScalarField mu("mu", thermo.mu());
volScalarField kappa("kappa", thermo.kappa());
PtrList<volScalarField> Dspecies;
autoPtr<bfb::gasTransport> transport;
word inertSpecie;
label inertIndex = -1;
if (solveSpecies)
{
    basicSpecieMixture& composition = reactionThermoPtr->composition();
    inertSpecie = thermo.lookupOrDefault<word>("inertSpecie", "AR");
    if (!composition.species().found(inertSpecie))
    {
        FatalIOErrorInFunction(thermo)
            << "inertSpecie " << inertSpecie << " is not a specie of the mixture "
            << composition.species() << exit(FatalIOError);
    }
    inertIndex = composition.species()[inertSpecie];
    Dspecies.setSize(composition.species().size());
    forAll(Dspecies, i)
    {
        Dspecies.set
        (
            i,
            new volScalarField
            (
                IOobject("D_" + composition.species()[i], runTime.timeName(), mesh),
                mesh,
                dimensionedScalar(dimArea/dimTime, Zero)
            )
        );
    }
    transport.reset(new bfb::gasTransport(composition));
    transport->correct(T, p, mu, kappa, Dspecies);
}

Info<< "Creating the CFD-DEM coupling\n" << endl;
bfb::demCoupling coupling(mesh);

Info<< "Reading/calculating the face mass flux phi (of eps rho U)\n" << endl;
surfaceScalarField phi
(
    IOobject
    (
        "phi", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
    ),
    fvc::interpolate(coupling.voidfraction()*rho)*fvc::flux(U)
);
// the feed patches carry rho_b U_b . S (gas fraction 1, demCoupling::feedPatches)
for (const label patchi : coupling.feedPatches())
{
    phi.boundaryFieldRef()[patchi] =
        rho.boundaryField()[patchi]
       *(U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi]);
}

mesh.setFluxRequired(p.name());

#include "createFvOptions.H"

// The species-enthalpy part of the heat flux (EEqn.H), W per face; kept for the
// energy balance's boundary fluxes
surfaceScalarField speciesEnthalpyFlux
(
    IOobject("speciesEnthalpyFlux", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimEnergy/dimTime, Zero)
);

// One convection scheme for all mass fractions and the enthalpy ('div(phi,Yi_h)',
// multivariate as in reactingFoam): the same limiter for every field, so that gases of
// one temperature mixed by the flow keep that temperature.
multivariateSurfaceInterpolationScheme<scalar>::fieldTable convectedFields;
if (solveSpecies)
{
    for (volScalarField& Yi : reactionThermoPtr->composition().Y())
    {
        convectedFields.add(Yi);
    }
}
convectedFields.add(thermo.he());
tmp<fv::convectionScheme<scalar>> mvConvection;
if (solveSpecies || solveEnergy)
{
    mvConvection = fv::convectionScheme<scalar>::New
    (
        mesh, convectedFields, phi, mesh.divScheme("div(phi,Yi_h)")
    );
}
