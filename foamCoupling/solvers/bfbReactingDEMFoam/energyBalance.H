// Energy of the step, for the log, the summary and the verification tests.
// "energy balance" (J over the step): the gas's absolute enthalpy (sensible + formation,
// so the heat of reaction is inside it), the particles' heat m c_p T, the net enthalpy
// outflow, the heat conducted in through the boundary, the radiation and the heat of the
// fvOptions other than the reaction (the front/back walls):
//   accumulation + outflow - conduction in - radiation in - sources in = 0
// up to the solver tolerances (the reaction conserves absolute enthalpy; the exchange is
// exact).  "energy budget" (W): the same in sensible terms, where the heat of reaction
// goes:
//   reaction + other sources + radiation in
//     = to the walls (side walls, front/back) + outflow + accumulation (gas, particles)
// with the reaction heat that of the fvOption, -sum_i Hc_i S_i (heats of formation at
// 298.15 K), and the outflow the sensible enthalpy (from 298.15 K) leaving through the
// open patches, convected and conducted, net of what the feed brings: it also carries
// the difference between the heat of reaction at 298.15 K and at the gas temperature
// (Kirchhoff), so it can be negative even when the gas leaves warmer than it came.
{
    const volScalarField& he = thermo.he();
    const volScalarField ha("ha", he + thermo.hc());
    const scalar gasEnthalpy = fvc::domainIntegrate(alpha*rho*ha).value();
    const scalar gasSensible = fvc::domainIntegrate(alpha*rho*he).value();
    const scalar particleHeat =
        coupling.heatExchange() ? coupling.particleHeatContent() : 0;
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
    // W: outflow of absolute and sensible enthalpy; conduction in, all patches and
    // (sensible) through the walls and through the open patches
    scalar outflow = 0, wallHeatIn = 0, sensibleOutflow = 0, sideWallsIn = 0;
    forAll(phi.boundaryField(), patchi)
    {
        if (phi.boundaryField()[patchi].coupled()) continue;
        const scalarField& phip = phi.boundaryField()[patchi];
        outflow += sum(phip*ha.boundaryField()[patchi]);
        const scalar sensibleIn =
            sum(heatFlux.boundaryField()[patchi])
          + sum(speciesEnthalpyFlux.boundaryField()[patchi]);
        wallHeatIn += sensibleIn + sum(formationFlux.boundaryField()[patchi]);
        if (mesh.boundaryMesh()[patchi].inGroup("wall"))
        {
            sideWallsIn += sensibleIn;
        }
        else
        {
            sensibleOutflow += sum(phip*he.boundaryField()[patchi]) - sensibleIn;
        }
    }
    reduce(outflow, sumOp<scalar>());
    reduce(wallHeatIn, sumOp<scalar>());
    reduce(sensibleOutflow, sumOp<scalar>());
    reduce(sideWallsIn, sumOp<scalar>());

    #include "fvOptionHeat.H"

    const scalar dt = runTime.deltaTValue();
    const scalar accumulation =
        gasEnthalpy - gasEnthalpyOld + particleHeat - particleHeatOld;
    // radiation from the environment of Table 1 (the held q_rad over the step)
    const scalar radiationPower = coupling.heatExchange() ? coupling.radiationPower() : 0;
    const scalar radiationIn = radiationPower*dt;
    const scalar sourcesIn = (frontBackHeat + otherHeat)*dt;
    Info<< "energy balance: gas H " << gasEnthalpy << " J, particles mcT " << particleHeat
        << " J, accumulation " << accumulation << " J, net outflow " << outflow*dt
        << " J, conduction in " << wallHeatIn*dt << " J, radiation in " << radiationIn
        << " J, sources in " << sourcesIn << " J, imbalance "
        << accumulation + outflow*dt - wallHeatIn*dt - radiationIn - sourcesIn
        << " J; gas-particle heat "
        << coupling.heatTotal() << " J (+ " << coupling.heatCorrectionTotal()
        << " J implicit correction)" << endl;

    const scalar gasAccumulation = (gasSensible - gasSensibleOld)/dt;
    const scalar particleAccumulation = (particleHeat - particleHeatOld)/dt;
    // (0 - x: a plain 0 in the log where nothing flows, not -0)
    const scalar toSideWalls = 0 - sideWallsIn;
    const scalar toFrontBack = 0 - frontBackHeat;
    const scalar toWalls = toSideWalls + toFrontBack;
    Info<< "energy budget: reaction heat " << reactionHeat << " W, other sources "
        << otherHeat << " W, radiation in " << radiationPower << " W, to walls "
        << toWalls << " W (side " << toSideWalls << " W, front/back " << toFrontBack
        << " W), outflow " << sensibleOutflow << " W, accumulation "
        << gasAccumulation + particleAccumulation << " W (gas " << gasAccumulation
        << " W, particles " << particleAccumulation << " W), imbalance "
        << reactionHeat + otherHeat + radiationPower - toWalls - sensibleOutflow
         - gasAccumulation - particleAccumulation
        << " W" << endl;
}
