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
    fvScalarMatrix EEqn
    (
        fvm::ddt(alpha, rho, he)
      + fvm::div(phi, he, "div(phi,Yi_h)")
      - fvm::laplacian(alpha*kappa/Cp, he)
     ==
        coupling.heatSource(he, Cp)
      + fvOptions(alpha, rho, he)
    );
    EEqn.relax();
    fvOptions.constrain(EEqn);
    EEqn.solve();
    fvOptions.correct(he);
    thermo.correct();
    Info<< "min/max(T) = " << gMin(T) << ", " << gMax(T) << endl;
}
