Info<< "Reading thermophysical properties\n" << endl;
autoPtr<psiThermo> pThermo(psiThermo::New(mesh));
psiThermo& thermo = pThermo();
volScalarField& p = thermo.p();
const volScalarField& psi = thermo.psi();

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

// Laminar gas: the particle scale is below the cell scale (paper, section 2.4)
const volScalarField mu("mu", thermo.mu());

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

mesh.setFluxRequired(p.name());
