// Momentum, Eq. (2): laminar stress, eps-weighted; drag implicit in U.  Gravity and
// the pressure gradient act through face fluxes (pEqn.H), so that a gas at rest stays
// at rest in a bed of non-uniform eps_g: no spurious currents from cell-centred forces.
fvVectorMatrix UEqn
(
    fvm::ddt(alpha, rho, U)
  + fvm::div(phi, U)
  - fvm::laplacian(alpha*mu, U)
  - fvc::div((alpha*mu)*dev2(Foam::T(fvc::grad(U))))
 ==
    coupling.momentumSource(U)
);

UEqn.relax();

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn
     ==
        fvc::reconstruct
        (
            fvc::interpolate(alpha*rho)*(g & mesh.Sf())
          - fvc::interpolate(alpha)*fvc::snGrad(p)*mesh.magSf()
        )
    );
}
