/*---------------------------------------------------------------------------*\
Class
    Foam::bfb::gasTransport

Description
    Gas viscosity (Pa s), thermal conductivity (W/(m K)) and the mixture-averaged
    species diffusion coefficients D_n (m2/s) of Eq. (4), per cell, from the chemistry
    library (libbfbchem): Chapman-Enskog from the GRI-Mech 3.0 transport data, the
    rigorous first-order mixture viscosity, modified Eucken + Mason-Saxena conductivity
    and D_n = (1 - X_n)/sum_{j != n} X_j/D_nj.  The same data as the chemistry and the
    OpenFOAM thermo (chemkinToFoam of chemistry/data), so the gas's transport is that of
    the mixture, not OpenFOAM's mass-weighted Sutherland mixing.

    Used when the thermo is multi-component (the reacting case); a pure gas takes
    thermo.mu() and thermo.kappa().

SourceFiles
    gasTransport.C
\*---------------------------------------------------------------------------*/

#ifndef bfb_gasTransport_H
#define bfb_gasTransport_H

#include "volFields.H"
#include "basicSpecieMixture.H"

extern "C"
{
#include "bfbchem.h"
}

namespace Foam
{
namespace bfb
{

class gasTransport
{
    const basicSpecieMixture& composition_;
    bfbchem_t* chem_;
    labelList toChem_;          // OpenFOAM specie index -> bfbchem index

public:

    gasTransport(const basicSpecieMixture& composition);
    ~gasTransport();

    gasTransport(const gasTransport&) = delete;
    void operator=(const gasTransport&) = delete;

    //- Updates mu, kappa and D (one field per OpenFOAM specie) from T, p and Y
    void correct
    (
        const volScalarField& T,
        const volScalarField& p,
        volScalarField& mu,
        volScalarField& kappa,
        PtrList<volScalarField>& D
    ) const;
};

} // End namespace bfb
} // End namespace Foam

#endif
