// Energy balance of the step, for the log and the verification tests: the gas's
// absolute enthalpy (sensible + formation, so the heat of reaction is inside it), the
// particles' heat m c_p T, the net enthalpy outflow and the heat through the walls.
// accumulation(gas + particles) + outflow - wall heat in - radiation in = 0 up to the solver
// tolerances (the reaction conserves absolute enthalpy; the exchange is exact).
{
    const volScalarField ha("ha", thermo.he() + thermo.hc());
    const scalar gasEnthalpy = fvc::domainIntegrate(alpha*rho*ha).value();
    const scalar particleHeat =
        coupling.heatExchange() ? coupling.particleHeatContent() : 0;
    const volScalarField& he = thermo.he();
    const surfaceScalarField heatFlux
    (
        fvc::interpolate(alpha*kappa/thermo.Cp())*fvc::snGrad(he)*mesh.magSf()
    );
    // The formation enthalpy the species' diffusion fluxes carry through the boundary
    // (the sensible part is in speciesEnthalpyFlux); the inert closes the fluxes.
    surfaceScalarField formationFlux
    (
        IOobject("formationFlux", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimEnergy/dimTime, Zero)
    );
    if (solveSpecies)
    {
        const basicSpecieMixture& composition = reactionThermoPtr->composition();
        const PtrList<volScalarField>& Y = composition.Y();
        forAll(Y, i)
        {
            if (i == inertIndex) continue;
            const dimensionedScalar dHc
            (
                "dHc", dimEnergy/dimMass, composition.Hc(i) - composition.Hc(inertIndex)
            );
            formationFlux +=
                dHc*fvc::interpolate(alpha*rho*Dspecies[i])*fvc::snGrad(Y[i])*mesh.magSf();
        }
    }
    scalar outflow = 0, wallHeatIn = 0;
    forAll(phi.boundaryField(), patchi)
    {
        if (phi.boundaryField()[patchi].coupled()) continue;
        outflow += sum(phi.boundaryField()[patchi]*ha.boundaryField()[patchi]);
        // conduction into the domain through the patch (walls, and inlet/outlet)
        wallHeatIn += sum(heatFlux.boundaryField()[patchi])
          + sum(speciesEnthalpyFlux.boundaryField()[patchi])
          + sum(formationFlux.boundaryField()[patchi]);
    }
    reduce(outflow, sumOp<scalar>());
    reduce(wallHeatIn, sumOp<scalar>());
    const scalar dt = runTime.deltaTValue();
    const scalar accumulation =
        gasEnthalpy - gasEnthalpyOld + particleHeat - particleHeatOld;
    // radiation from the environment of Table 1 (the held q_rad over the step)
    const scalar radiationIn = coupling.heatExchange() ? coupling.radiationPower()*dt : 0;
    Info<< "energy balance: gas H " << gasEnthalpy << " J, particles mcT " << particleHeat
        << " J, accumulation " << accumulation << " J, net outflow " << outflow*dt
        << " J, conduction in " << wallHeatIn*dt << " J, radiation in " << radiationIn
        << " J, imbalance " << accumulation + outflow*dt - wallHeatIn*dt - radiationIn
        << " J; gas-particle heat "
        << coupling.heatTotal() << " J (+ " << coupling.heatCorrectionTotal()
        << " J implicit correction)" << endl;
}
