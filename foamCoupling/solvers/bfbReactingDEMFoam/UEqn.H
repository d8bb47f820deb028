// Momentum, Eq. (2): laminar stress, eps-weighted; drag implicit in U.
fvVectorMatrix UEqn
(
    fvm::ddt(alpha, rho, U)
  + fvm::div(phi, U)
  - fvm::laplacian(alpha*mu, U)
  - fvc::div((alpha*mu)*dev2(T(fvc::grad(U))))
 ==
    alpha*rho*g
  + coupling.momentumSource(U)
);

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p));
}
