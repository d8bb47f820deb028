// Species, Eq. (4): d(eps rho Y)/dt + div(eps rho U Y) = div(eps rho D_n grad Y) + R_n.
// The reaction R_n comes from the catalyticMethanation fvOption.  The inert specie
// (Ar) closes the sum, so the mass fractions sum to 1; each is kept >= 0.
if (solveSpecies)
{
    PtrList<volScalarField>& Y = reactionThermoPtr->composition().Y();
    volScalarField Yt(0.0*Y[0]);
    forAll(Y, i)
    {
        if (i == inertIndex) continue;
        volScalarField& Yi = Y[i];
        fvScalarMatrix YiEqn
        (
            fvm::ddt(alpha, rho, Yi)
          + mvConvection->fvmDiv(phi, Yi)
          - fvm::laplacian(alpha*rho*Dspecies[i], Yi)
         ==
            fvOptions(alpha, rho, Yi)
        );
        YiEqn.relax();
        fvOptions.constrain(YiEqn);
        YiEqn.solve(mesh.solver("Yi"));
        fvOptions.correct(Yi);
        Yi.max(0.0);
        Yt += Yi;
    }
    Y[inertIndex] = scalar(1) - Yt;
    Y[inertIndex].max(0.0);
}
