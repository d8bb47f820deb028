// The feed through the fixed-velocity patches (demCoupling::feedPatches), per patch:
// the area-weighted boundary pressure, temperature and compressibility psi = rho/p of
// the state the face fluxes were built from, and psi_b p_b U_b . S summed over the
// faces, against which the solved face mass flux is reported ("feed <patch>: ..." in the
// log, one line per patch and step).

#include <cstdio>

struct feedState
{
    Foam::scalarList area, pMean, TMean, psiMean, expected;
};

inline feedState feedStateOf
(
    const Foam::labelList& feeds,
    const Foam::fvMesh& mesh,
    const Foam::volScalarField& p,
    const Foam::volScalarField& psi,
    const Foam::volScalarField& T,
    const Foam::volVectorField& U
)
{
    using namespace Foam;
    feedState s;
    for (const label patchi : feeds)
    {
        const scalarField& magSf = mesh.magSf().boundaryField()[patchi];
        const scalar A = gSum(magSf);
        s.area.append(A);
        s.pMean.append(gSum(p.boundaryField()[patchi]*magSf)/A);
        s.TMean.append(gSum(T.boundaryField()[patchi]*magSf)/A);
        s.psiMean.append(gSum(psi.boundaryField()[patchi]*magSf)/A);
        s.expected.append
        (
            gSum
            (
                psi.boundaryField()[patchi]*p.boundaryField()[patchi]
               *(U.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi])
            )
        );
    }
    return s;
}

inline void reportFeed
(
    const feedState& s,
    const Foam::labelList& feeds,
    const Foam::fvMesh& mesh,
    const Foam::surfaceScalarField& phi
)
{
    using namespace Foam;
    forAll(feeds, k)
    {
        const label patchi = feeds[k];
        const scalar massFlow = -gSum(phi.boundaryField()[patchi]);   // into the domain
        const scalar expected = -s.expected[k];
        // 17 digits: the tests compare the flux with psi_b p_b U_b A to round-off
        char line[512];
        std::snprintf
        (
            line, sizeof line,
            "mass flow %.17g kg/s, psi_b p_b U_b.S %.17g kg/s (area %.17g m2, p_b %.17g Pa, "
            "T_b %.17g K, psi_b %.17g s2/m2), relative difference %.3g",
            massFlow, expected, s.area[k], s.pMean[k], s.TMean[k], s.psiMean[k],
            (massFlow - expected)/max(mag(expected), VSMALL)
        );
        Info<< "feed " << mesh.boundary()[patchi].name() << ": " << line << endl;
    }
}
