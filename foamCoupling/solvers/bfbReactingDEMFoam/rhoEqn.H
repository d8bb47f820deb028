// Continuity, Eq. (1), for rho at the flux phi: d(eps rho)/dt + div(phi) = 0.
// The matrix is diagonal; no fvSolution entry is needed for it.
{
    fvScalarMatrix rhoEqn(fvm::ddt(alpha, rho) + fvc::div(phi));
    fvOptions.constrain(rhoEqn);
    dictionary diagonalSolver;
    diagonalSolver.add("solver", "diagonal");
    rhoEqn.solve(diagonalSolver);
    fvOptions.correct(rho);
}
