/*---------------------------------------------------------------------------*\
Application
    bfbReactingDEMFoam

Group
    BFBcoupling solvers

Description
    Transient solver for a compressible gas flowing through a bed of particles
    simulated by LIGGGHTS in-process (four-way CFD-DEM), with PIMPLE
    pressure-velocity coupling.  The gas equations are Eqs. (1)-(2) of the model
    paper with the gas fraction eps_g ('model A'):

        d(eps rho)/dt + div(eps rho U) = 0
        d(eps rho U)/dt + div(eps rho U U) = -eps grad(p) + div(eps tau) + eps rho g
                                             - sum_i K_i (U - vbar_i)/V_c

    while each particle feels -grad(p) V_p + K_i (u - v_i) (Eq. (9)), integrated
    exactly over the DEM sub-steps by fix bfb/exchange.  The gas is an ideal gas
    through OpenFOAM's psiThermo (constant/thermophysicalProperties); the coupling
    is set in constant/couplingProperties (see demCoupling.H).

    The reacting case adds Eqs. (3)-(4) (EEqn.H, YEqn.H) after the momentum
    predictor: the gas energy with the gas-particle heat Q_gp (fix bfb/exchange, heat
    yes) and the species with the catalytic reaction source (the fvOption
    catalyticMethanation, libbfbCatalyticMethanation.so).  They are on when the
    thermo is a multi-component mixture (or PIMPLE solveEnergy yes for a pure gas);
    a cold-flow case has none and pays nothing.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "psiThermo.H"
#include "psiReactionThermo.H"
#include "fvOptions.H"
#include "gasTransport.H"
#include "multivariateScheme.H"
#include "pimpleControl.H"
#include "fixedFluxPressureFvPatchScalarField.H"
#include "demCoupling.H"
#include "feedFlux.H"
#include "IOmanip.H"
#include "IFstream.H"

extern "C"
{
#include "bfbKernels.h"
#include "bfbWriteTimes.h"
}

#include <sstream>
#include <vector>

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compressible gas + LIGGGHTS particles (CFD-DEM) for bubbling fluidized beds"
    );

    #include "postProcess.H"
    #include "setRootCaseLists.H"
    #include "selectStartTime.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        const scalar gasMassOld = fvc::domainIntegrate(coupling.voidfraction()*rho).value();

        // Energy content at the start of the step, for the balance (energyBalance.H)
        const scalar gasEnthalpyOld =
            solveEnergy
          ? fvc::domainIntegrate(coupling.voidfraction()*rho*(thermo.he() + thermo.hc())).value()
          : 0;
        const scalar gasSensibleOld =
            solveEnergy
          ? fvc::domainIntegrate(coupling.voidfraction()*rho*thermo.he()).value()
          : 0;
        const scalar particleHeatOld =
            coupling.heatExchange() ? coupling.particleHeatContent() : 0;

        // Particles first: they see the gas of the last step; eps_g and the
        // momentum (and heat) sources then hold for this step's gas solve.
        const volScalarField Cp0("Cp", thermo.Cp());
        if (solveEnergy)
        {
            coupling.evolve(U, p, rho, mu, &T, &thermo.he(), &kappa, &Cp0);
        }
        else
        {
            coupling.evolve(U, p, rho, mu);
        }
        const volScalarField& alpha = coupling.voidfraction();

        if (solveEnergy || solveSpecies)
        {
            // rho consistent with the flux and the new eps_g before Y and h move
            #include "rhoEqn.H"
        }

        while (pimple.loop())
        {
            #include "UEqn.H"
            #include "YEqn.H"
            #include "EEqn.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        coupling.correct(U);
        if (coupling.heatExchange())
        {
            coupling.correctHeat(thermo.he());
        }

        if (!(solveEnergy || solveSpecies))
        {
            rho = thermo.rho();
        }
        if (solveSpecies)
        {
            transport->correct(T, p, mu, kappa, Dspecies);
        }
        else if (solveEnergy)
        {
            mu = thermo.mu();
            kappa = thermo.kappa();
        }
        if (solveEnergy)
        {
            #include "energyBalance.H"
            coupling.writeBedTemperatures(T);
        }

        // Gas mass balance of the step: accumulation + net outflow = 0
        {
            const scalar gasMass = fvc::domainIntegrate(alpha*rho).value();
            scalar outflow = 0;
            forAll(phi.boundaryField(), patchi)
            {
                if (!phi.boundaryField()[patchi].coupled())
                {
                    outflow += sum(phi.boundaryField()[patchi]);
                }
            }
            reduce(outflow, sumOp<scalar>());
            const scalar dt = runTime.deltaTValue();
            Info<< "gas mass balance: accumulation " << gasMass - gasMassOld
                << " kg, net outflow " << outflow*dt << " kg, imbalance/mass "
                << (gasMass - gasMassOld + outflow*dt)/gasMass << nl
                << setprecision(17)  // the tests check the exchange to round-off
                << "momentum exchange: particles received " << coupling.impulseTotal()
                << " N s, gas received " << coupling.gasMomentumAtReference()
                << " N s at the velocity the particles saw ("
                << coupling.gasMomentumTotal() << " N s at its new velocity)"
                << setprecision(IOstream::defaultPrecision()) << endl;
        }

        if (runTime.writeTime())
        {
            coupling.beginWrite();
        }
        runTime.write();
        if (runTime.writeTime())
        {
            coupling.write();
        }
        runTime.printExecutionTime(Info);
    }

    coupling.reportTiming();
    Info<< "End\n" << endl;
    return 0;
}
