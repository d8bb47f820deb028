// Pressure, Eq. (1), with the momentum interpolation of the eps-weighted mass flux.
{
    // rho from this iteration's psi (after the energy and species solves): the
    // linearisation rho + psi (p - p*) then ends at psi p, and the gas mass is conserved
    // when the temperature or composition changes within the step.
    if (solveEnergy || solveSpecies)
    {
        rho = thermo.rho();
    }
    const volScalarField rAU("rAU", 1.0/UEqn.A());
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
    const surfaceScalarField alphaRhof("alphaRhof", fvc::interpolate(alpha*rho));
    // (eps rho / A) on faces: turns a face force density into a face mass flux.  The
    // harmonic mean (reverse-linear of 1/x) is the series resistance of the two half
    // cells: where a bed meets particle-free gas, 1/A jumps by one to two orders of
    // magnitude, and the linear mean lets the face carry the flux at almost no
    // pressure difference -- the bed's first and last half cells then have no pressure
    // drop, their particles lose their support and a fluidized bed's pressure drop
    // falls short of its weight (verification case 3).  Uniform fields: as linear.
    const surfaceScalarField aRf("aRf", harmonic(mesh).interpolate(alpha*rho*rAU));
    const volVectorField H("H", UEqn.H());

    // Gravity on the gas, eps rho g, as a face flux; none through faces where U is
    // fixed (walls, inlets): there the pressure's zero gradient carries no flux either
    // (fixedFluxPressure inlets below take it back).
    surfaceScalarField phig("phig", aRf*alphaRhof*(g & mesh.Sf()));
    forAll(U.boundaryField(), patchi)
    {
        if (!U.boundaryField()[patchi].coupled() && U.boundaryField()[patchi].fixesValue())
        {
            phig.boundaryFieldRef()[patchi] = 0;
        }
    }

    // The face's share of H with the same face coefficient as the pressure term
    // (phi = aRf (H - eps grad(p) + eps rho g) . S); fixed-velocity patches get their
    // prescribed flux (what constrainHbyA does in OpenFOAM's solvers).
    surfaceScalarField phiHbyA("phiHbyA", aRf*fvc::flux(H) + phig);
    forAll(U.boundaryField(), patchi)
    {
        if (!U.boundaryField()[patchi].coupled() && U.boundaryField()[patchi].fixesValue())
        {
            phiHbyA.boundaryFieldRef()[patchi] =
                alphaRhof.boundaryField()[patchi]
               *(U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi]);
        }
    }

    // A fixed-velocity inlet under a bed, with p 'fixedFluxPressure': the face gets the
    // pressure gradient that the adjacent cell's momentum balance (drag, gravity,
    // inertia: its H and the face eps rho/A) needs to carry the prescribed flux, the
    // same momentum interpolation as on internal faces.  With zeroGradient the first half cell above
    // the distributor has no pressure drop: its particles lose their pressure support
    // and rest on the floor, and a fluidized bed's pressure drop falls short of its
    // weight by about half a cell over the bed height.
    forAll(p.boundaryField(), patchi)
    {
        if (isA<fixedFluxPressureFvPatchScalarField>(p.boundaryField()[patchi]))
        {
            const fvPatch& patch = mesh.boundary()[patchi];
            const scalarField& alphaRhob = alphaRhof.boundaryField()[patchi];
            phiHbyA.boundaryFieldRef()[patchi] =
                aRf.boundaryField()[patchi]
               *(
                    (H.boundaryField()[patchi].patchInternalField() & patch.Sf())
                  + alphaRhob*(g.value() & patch.Sf())
                );
            refCast<fixedFluxPressureFvPatchScalarField>(p.boundaryFieldRef()[patchi])
               .updateSnGrad
                (
                    (
                        phiHbyA.boundaryField()[patchi]
                      - alphaRhob*(U.boundaryField()[patchi] & patch.Sf())
                    )
                   /(patch.magSf()*(alphaf.boundaryField()[patchi]*aRf.boundaryField()[patchi]))
                );
        }
    }

    // The feed carries rho_b U_b . S with rho_b = psi_b p_b of the pressure the fluxes were
    // built with (eps_g = 1 on its faces, demCoupling::feedPatches): recorded for the log
    // before p moves, so that a test can check the face fluxes against psi_b p_b U_b . S.
    const feedState feedBefore(feedStateOf(coupling.feedPatches(), mesh, p, psi, T, U));

    fvScalarMatrix pDDtEqn
    (
        fvc::ddt(alpha, rho) + alpha*psi*correction(fvm::ddt(p))
      + fvc::div(phiHbyA)
    );

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn(pDDtEqn - fvm::laplacian(alphaf*aRf, p));
        pEqn.solve();
        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA + pEqn.flux();
            // Cell velocity from the face velocities of the new flux (not H/A plus the
            // cell's 1/A times the face forces: at a bed's edge the face carries the
            // bed's pressure gradient, which the particle-free cell's large rAU would
            // turn into a spurious jet); in uniform fields the two are the same.
            U = fvc::reconstruct(phi/alphaRhof);
            U.correctBoundaryConditions();
        }
    }
    // the last pressure corrector of the last outer iteration: the step's flux
    if (pimple.finalIter() && pimple.corrPISO() == pimple.nCorrPISO())
    {
        reportFeed(feedBefore, coupling.feedPatches(), mesh, phi);
    }

    if (solveEnergy || solveSpecies)
    {
        // The density of the continuity equation with the new flux (as rhoPimpleFoam's
        // rhoEqn.H): the species and energy equations of the next iteration or step
        // then see a rho and a phi that conserve mass, so that transported Y and h
        // stay consistent (no spurious temperatures where gases of different density
        // meet).
        #include "rhoEqn.H"
    }
    else
    {
        // psiThermo: rho follows p at fixed psi
        rho = thermo.rho();
    }

    Info<< "gas mass in the domain = "
        << fvc::domainIntegrate(alpha*rho).value() << " kg" << endl;
}
