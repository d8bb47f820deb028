// Pressure, Eq. (1) with the momentum interpolation of the eps-weighted flux.
{
    const volScalarField rAU("rAU", 1.0/UEqn.A());
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
    const surfaceScalarField alphaRhorAUf
    (
        "alphaRhorAUf", alphaf*fvc::interpolate(alpha*rho*rAU)
    );
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA", fvc::interpolate(alpha*rho)*fvc::flux(HbyA)
    );

    fvScalarMatrix pDDtEqn
    (
        fvc::ddt(alpha, rho) + alpha*psi*correction(fvm::ddt(p))
      + fvc::div(phiHbyA)
    );

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn(pDDtEqn - fvm::laplacian(alphaRhorAUf, p));
        pEqn.solve();
        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA + pEqn.flux();
        }
    }

    // psiThermo: rho follows p at fixed psi
    rho = thermo.rho();

    U = HbyA - rAU*alpha*fvc::grad(p);
    U.correctBoundaryConditions();

    const scalar totalMass = fvc::domainIntegrate(alpha*rho).value();
    Info<< "gas mass in the domain = " << totalMass << " kg" << endl;
}
