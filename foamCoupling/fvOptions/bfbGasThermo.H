/*---------------------------------------------------------------------------*\
    bfbGasThermo.H: the gas thermo an fvOption of BFBcoupling works on, looked up
    in the mesh's registry (header-only: each fvOption library includes it).
\*---------------------------------------------------------------------------*/

#ifndef bfbGasThermo_H
#define bfbGasThermo_H

#include "basicThermo.H"
#include "fvMesh.H"

namespace Foam
{
namespace bfb
{

//- The registered gas thermo; a FatalIOError on dict (naming the fvOption type and
//  what it needs) when the solver has created none before its fvOptions
inline const basicThermo& lookupGasThermo
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& optionType,
    const string& needs
)
{
    if (!mesh.foundObject<basicThermo>(basicThermo::dictName))
    {
        FatalIOErrorInFunction(dict)
            << optionType << ": no gas thermo '" << basicThermo::dictName
            << "' registered: the solver must create " << needs << " before the fvOptions"
            << exit(FatalIOError);
    }
    return mesh.lookupObject<basicThermo>(basicThermo::dictName);
}

} // End namespace bfb
} // End namespace Foam

#endif
