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

    The energy and species equations of the reacting case (Eqs. (3)-(4)) slot in
    after the momentum predictor; a cold-flow case has none and pays nothing.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "psiThermo.H"
#include "pimpleControl.H"
#include "demCoupling.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compressible gas + LIGGGHTS particles (CFD-DEM) for bubbling fluidized beds"
    );

    #include "postProcess.H"
    #include "setRootCaseLists.H"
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

        // Particles first: they see the gas of the last step; eps_g and the
        // momentum source then hold for this step's gas solve.
        coupling.evolve(U, p, rho, mu);
        const volScalarField& alpha = coupling.voidfraction();

        while (pimple.loop())
        {
            #include "UEqn.H"
            while (pimple.correct())
            {
                #include "pEqn.H"
            }
        }
        coupling.correct(U);

        rho = thermo.rho();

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
                << "momentum exchange: particles received " << coupling.impulseTotal()
                << " N s, gas received " << coupling.gasMomentumAtReference()
                << " N s at the velocity the particles saw ("
                << coupling.gasMomentumTotal() << " N s at its new velocity)" << endl;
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
