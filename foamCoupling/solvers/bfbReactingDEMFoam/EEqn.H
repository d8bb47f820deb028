// Energy, Eq. (3), in OpenFOAM's sensible-enthalpy form (he = h_s, kappa/c_p on its
// gradient): d(eps rho h)/dt + div(eps rho U h) = div(eps kappa/c_p grad h) - Q_gp
// - dH_rg.  Like the paper's Eq. (3) it has no pressure work or kinetic energy (a low-Mach
// bed at ~1 atm).  Q_gp is the heat the particles received through fix bfb/exchange,
// implicit in h (demCoupling::heatSource); the heat of reaction comes from the
// catalyticMethanation fvOption.
if (solveEnergy)
{
    volScalarField& he = thermo.he();
    const volScalarField Cp("Cp", thermo.Cp());

    // Heat flux -kappa grad T - sum_i rho D_i h_i grad Y_i in terms of h (grad h =
    // c_p grad T + sum_i h_i grad Y_i): -(kappa/c_p) grad h + sum_i (kappa/c_p - rho D_i)
    // h_i grad Y_i.  The second part carries each specie's enthalpy with its own
    // diffusion flux; without it H2 (D ~ 7e-4 m2/s, Lewis number ~ 0.3) diffusing ahead
    // of the mixture would change the temperature where no heat is released.
    speciesEnthalpyFlux = dimensionedScalar(dimEnergy/dimTime, Zero);
    if (solveSpecies)
    {
        // The inert specie's flux is minus the others' (it closes the sum of the Y,
        // YEqn.H), so each solved specie carries h_i - h_inert; the -kappa/c_p part
        // runs over all species.
        const basicSpecieMixture& composition = reactionThermoPtr->composition();
        const PtrList<volScalarField>& Y = composition.Y();
        auto specieEnthalpy = [&](const label i)
        {
            tmp<volScalarField> th
            (
                new volScalarField
                (
                    IOobject("hs." + Y[i].name(), runTime.timeName(), mesh),
                    mesh,
                    dimensionedScalar(dimEnergy/dimMass, Zero)
                )
            );
            volScalarField& h = th.ref();
            forAll(h, celli) h[celli] = composition.HE(i, p[celli], T[celli]);
            forAll(h.boundaryField(), patchi)
            {
                fvPatchScalarField& hp = h.boundaryFieldRef()[patchi];
                const fvPatchScalarField& pp = p.boundaryField()[patchi];
                const fvPatchScalarField& Tp = T.boundaryField()[patchi];
                forAll(hp, facei) hp[facei] = composition.HE(i, pp[facei], Tp[facei]);
            }
            return th;
        };
        const volScalarField hsInert(specieEnthalpy(inertIndex));
        forAll(Y, i)
        {
            const volScalarField hsi(specieEnthalpy(i));
            const surfaceScalarField gradYi(fvc::snGrad(Y[i])*mesh.magSf());
            speciesEnthalpyFlux -= fvc::interpolate(alpha*kappa/Cp*hsi)*gradYi;
            if (i != inertIndex)
            {
                speciesEnthalpyFlux +=
                    fvc::interpolate(alpha*rho*Dspecies[i]*(hsi - hsInert))*gradYi;
            }
        }
    }

    fvScalarMatrix EEqn
    (
        fvm::ddt(alpha, rho, he)
      + mvConvection->fvmDiv(phi, he)
      - fvm::laplacian(alpha*kappa/Cp, he)
      - fvc::div(speciesEnthalpyFlux)
     ==
        coupling.heatSource
        (
            he, Cp,
            coupling.heatExchange()
          ? thermo.he(p.primitiveField(), coupling.referenceTemperature(), identity(mesh.nCells()))()
          : scalarField()
        )
      + fvOptions(alpha, rho, he)
    );
    EEqn.relax();
    fvOptions.constrain(EEqn);
    EEqn.solve();
    fvOptions.correct(he);
    thermo.correct();
    Info<< "min/max(T) = " << gMin(T) << ", " << gMax(T) << endl;
}
