// Pressure, Eq. (1), with the momentum interpolation of the eps-weighted mass flux.
{
    // rho from this iteration's psi (after the energy and species solves): the
    // linearisation rho + psi (p - p*) then ends at psi p, and the gas mass is conserved
    // when the temperature or composition changes within the step.
    if (solveEnergy || solveSpecies)
    {
        rho = thermo.rho();
    }
    const surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
    const surfaceScalarField alphaRhof("alphaRhof", fvc::interpolate(alpha*rho));
    // (eps rho / A) on faces: turns a face force density into a face mass flux, with
    // eps rho and A (drag, inertia) each interpolated linearly.  The face momentum balance
    // A_f u_f = H_f - eps_f grad(p)_f + (eps rho)_f g then sums over the faces' dual
    // volumes to the cells' own (with U rebuilt from the face velocities): the drag the
    // gas feels through its pressure equation is the drag the particles receive, also
    // where eps jumps (a bed's bottom and top, bubbles, slugs).  A mean of eps rho/A
    // (harmonic, as a series resistance) weights A by 1/(eps rho) across such a face: the
    // gas then felt more drag than the particles received and a fluidized bed's pressure
    // drop exceeded its weight (verification case 3).  The linear mean of eps rho/A lets a
    // bed's edge face carry the flux at almost no pressure difference.  Uniform: as linear.
    const surfaceScalarField aRf("aRf", alphaRhof/fvc::interpolate(UEqn.A()));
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

    // The mass flux per unit U_b . S of a fixed-velocity patch: the feed patches' gas
    // leaves a particle-free plenum (gas fraction 1: rho_b; Table 3's U_g is that
    // superficial velocity), other fixed-velocity patches (walls) carry eps_b rho_b.  The
    // face coefficients of the pressure term keep the first cell's eps_g: the half cell
    // behind a feed face is bed, and its pressure gradient must drive the interstitial
    // U_b/eps_g through it.
    List<scalarField> fixedFluxDensity(mesh.boundary().size());
    forAll(fixedFluxDensity, patchi)
    {
        fixedFluxDensity[patchi] = alphaRhof.boundaryField()[patchi];
    }
    for (const label patchi : coupling.feedPatches())
    {
        fixedFluxDensity[patchi] = rho.boundaryField()[patchi];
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
                fixedFluxDensity[patchi]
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
                      - fixedFluxDensity[patchi]*(U.boundaryField()[patchi] & patch.Sf())
                    )
                   /(patch.magSf()*(alphaf.boundaryField()[patchi]*aRf.boundaryField()[patchi]))
                );
        }
    }

    // The feed carries rho_b U_b . S with rho_b = psi_b p_b of the pressure the fluxes were
    // built with (gas fraction 1, demCoupling::feedPatches): recorded for the log
    // before p moves, so that a test can check the face fluxes against psi_b p_b U_b . S;
    // only for the step's flux, the last pressure corrector of the last outer iteration
    const bool stepFlux = pimple.finalIter() && pimple.corrPISO() == pimple.nCorrPISO();
    feedState feedBefore;
    if (stepFlux)
    {
        feedBefore = feedStateOf(coupling.feedPatches(), mesh, p, psi, T, U);
    }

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
    if (stepFlux)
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
