/*---------------------------------------------------------------------------*\
Class
    Foam::fv::frontBackWallHeat

Group
    BFBcoupling fvOptions

Description
    Heat exchange of a one-cell-deep gas with its front and back walls at T_w: the
    quasi-3-D reactor's largest walls, which the gas equations do not see (front and
    back are `empty`).  A sink in the energy equation only; the momentum treatment is
    unchanged (no wall friction from the front and back).  Per unit total cell volume
        S = h_v (T_w - T),   h_v = 2 h_w/depth = Nu kappa/depth^2   [W/(m3 K)]
    with h_w = Nu kappa/D_h on the slot's hydraulic diameter D_h = 2 depth and kappa the
    gas conductivity of the cell (the solver's registered field, else the thermo's).
    Implicit in he through T - T_w = (he - he(p, T_w, Y))/c_p: stable for any step,
    and the gas relaxes to exactly T_w.  The law and its Nusselt numbers are in
    bfbWallHeat.h:
      slotFlow             Nu_Dh = 7.54 (default): fully developed laminar flow between
                           isothermal parallel plates (Shah and London 1978);
      halfDepthConduction  Nu_Dh = 4: conduction across the half-depth, h_w = kappa/(depth/2).
    h_v does not depend on the gas fraction: the wall area is the cell's face area, and
    the particles touching it (kappa_p = 10 W/(m K) against 0.2 for the gas) would only
    add a parallel path.

    The particles do not exchange heat with the front and back here: they reach the
    walls through the gas, whose exchange with them (Ranz-Marshall, ~7e7 W/(m3 K) in
    the bed) is an order of magnitude faster than this sink, as in the paper's model
    (its Table 1 has no particle-wall mode).

    A case without this option pays nothing (adiabatic front and back).

Usage
    system/controlDict:  libs ("libbfbFrontBackWallHeat.so");
    constant/fvOptions:
    \verbatim
    frontBackWalls
    {
        type            frontBackWallHeat;
        active          yes;            // no: adiabatic front and back
        selectionMode   all;
        wallTemperature 673;            // K, T_w (required)
        heatTransfer    slotFlow;       // slotFlow | halfDepthConduction
        Nusselt         7.54;           // slotFlow only: Nu on D_h = 2 depth
        depth           5e-4;           // m; default: the mesh's extent in its one
                                        // empty direction
        kappa           kappa;          // gas conductivity field (default kappa)
    }
    \endverbatim

SourceFiles
    frontBackWallHeat.C
    bfbWallHeat.c  (the law, in C)
\*---------------------------------------------------------------------------*/

#ifndef frontBackWallHeat_H
#define frontBackWallHeat_H

#include "cellSetOption.H"
#include "volFields.H"

#include "bfbWallHeat.h"

namespace Foam
{

class basicThermo;

namespace fv
{

class frontBackWallHeat
:
    public cellSetOption
{
    // Private Data

        const basicThermo& thermo_;
        word kappaName_;
        bool depthFromMesh_;
        bfb_wallheat_t law_;


    // Private Member Functions

        //- Parse the coefficients
        void readCoeffs();

        //- The depth of the mesh: its extent in its one empty direction, m
        scalar meshDepth() const;

        //- Add the implicit sink to eqn
        void apply(fvMatrix<scalar>& eqn);

        frontBackWallHeat(const frontBackWallHeat&) = delete;
        void operator=(const frontBackWallHeat&) = delete;


public:

    //- Runtime type information
    TypeName("frontBackWallHeat");


    // Constructors

        frontBackWallHeat
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~frontBackWallHeat() = default;


    // Member Functions

        using cellSetOption::addSup;

        //- Not for equations without density: the sink is a heat rate
        virtual void addSup(fvMatrix<scalar>& eqn, const label fieldi);

        //- ddt(rho, he) ... == fvOptions(rho, he)
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<scalar>& eqn,
            const label fieldi
        );

        //- ddt(alpha, rho, he) ... == fvOptions(alpha, rho, he): the same sink, per
        //  unit total volume
        virtual void addSup
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            fvMatrix<scalar>& eqn,
            const label fieldi
        );

        //- Re-read the coefficients
        virtual bool read(const dictionary& dict);
};


} // End namespace fv
} // End namespace Foam

#endif
