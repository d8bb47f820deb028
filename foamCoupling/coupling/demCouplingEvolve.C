// demCoupling: one coupling step (evolve) and its parts -- the solids' pressure force,
// the particles' gas forces, the momentum and heat exchange assembled from what the
// particles received, the step's log line.

#include "demCoupling.H"
#include "liggghtsInstance.H"
#include "fvc.H"
#include "interpolationCellPoint.H"
#include "IOmanip.H"

extern "C"
{
#include "bfbExchange.h"
#include "bfbGasParticleHeat.h"
#include "bfbPhi.h"
}

#include <mpi.h>


std::vector<double> Foam::bfb::demCoupling::solidsPressureForces
(
    const volScalarField& p
)
{
    // The solids' share of the pressure force, from the same face pressure gradients
    // as the gas's -eps grad(p) (which pEqn.H applies through face fluxes with eps on
    // the faces): gas and particles together then feel -grad(p) exactly, and a
    // fluidized bed's weight equals its pressure drop.  Cell-centred gradients for the
    // particles would not add up with the gas's face-weighted force at the bed's
    // bottom and top.  Each cell's share goes to its particles by volume.
    const volVectorField solidsPressureForce
    (
        "solidsPressureForce",
        fvc::reconstruct
        (
            fvc::interpolate(1 - voidfraction_)*fvc::snGrad(p)*mesh_.magSf()
        )
    );
    // Per cell, N; what face values put into particle-free cells goes to the
    // neighbours that hold particles (bfb_solids_force_to_particle_cells)
    std::vector<double> solidsForce(3*mesh_.nCells());
    forAll(solidsPressureForce, c)
    {
        for (direction k = 0; k < 3; ++k)
        {
            solidsForce[3*c + k] = -solidsPressureForce[c][k]*mesh_.V()[c];
        }
    }
    {
        double moved[3], stranded[3];
        bfb_solids_force_to_particle_cells
        (
            mesh_.nCells(), cellNbrOffsets_.data(), cellNbrs_.data(), Vsolid_.cdata(),
            solidsForce.data(), moved, stranded
        );
        pressureForceMoved_ = vector(moved[0], moved[1], moved[2]);
        pressureForceStranded_ = vector(stranded[0], stranded[1], stranded[2]);
        reduce(pressureForceMoved_, sumOp<vector>());
        reduce(pressureForceStranded_, sumOp<vector>());
    }
    return solidsForce;
}


void Foam::bfb::demCoupling::setParticleForces
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& mu,
    const std::vector<double>& solidsForce
)
{
    autoPtr<interpolationCellPoint<vector>> Uinterp;
    if (sampling_ == velocitySampling::interpolated)
    {
        Uinterp.reset(new interpolationCellPoint<vector>(U));
    }
    // The start positions are those of the last voidage (the weights of its end) unless
    // LIGGGHTS reordered its atoms since
    if (weightsIds_ != id_) computeWeights();
    const size_t n = id_.size();
    // Each particle's share of the gas's view of its cells (1 outside clipped cells)
    particleScale_.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i)
    {
        for (size_t q = weights_.offsets[i]; q < weights_.offsets[i + 1]; ++q)
        {
            particleScale_[i] += weights_.weights[q]*solidScale_[weights_.cells[q]];
        }
    }

    // Gas forces for the particles in this rank's cells; zero for the others,
    // so that a sum over ranks gives every particle its values.
    K_.assign(n, 0.0);
    uStar_.assign(3*n, 0.0);
    Fp_.assign(3*n, 0.0);
    for (size_t i = 0; i < n; ++i)
    {
        const label c = cell_[i];
        if (c < 0) continue; // another rank's, or outside the mesh: no gas force
        const vector xp(x_[3*i], x_[3*i + 1], x_[3*i + 2]);
        const vector up =
            Uinterp.valid() ? Uinterp->interpolate(xp, c) : U[c];
        const vector vp(v_[3*i], v_[3*i + 1], v_[3*i + 2]);
        const scalar dp = 2*radius_[i];
        const scalar Vp = constant::mathematical::pi/6*pow3(dp);
        bfb_drag_result res;
        if (bfb_drag(drag_, voidfraction_[c], rho[c], mu[c], dp, mag(up - vp), &res) != BFB_OK)
        {
            FatalErrorInFunction
                << "drag of particle " << id_[i] << " in cell " << c << ": eps_g "
                << voidfraction_[c] << ", rho " << rho[c] << ", mu " << mu[c]
                << exit(FatalError);
        }
        K_[i] = particleScale_[i]*res.K;
        // Eq. (9), model A: -grad(p) V_p, as the share of its volume in each of its cells
        // of that cell's solids force (the shares of a cell's particles add up to it)
        vector Fp(Zero);
        for (size_t q = weights_.offsets[i]; q < weights_.offsets[i + 1]; ++q)
        {
            const label cq = weights_.cells[q];
            if (Vparticles_[cq] > 0)
            {
                Fp += vector(solidsForce[3*cq], solidsForce[3*cq + 1], solidsForce[3*cq + 2])
                   *weights_.weights[q]*Vp/Vparticles_[cq];
            }
        }
        for (direction k = 0; k < 3; ++k)
        {
            uStar_[3*i + k] = up[k];
            Fp_[3*i + k] = Fp[k];
        }
    }
    MPI_Allreduce(MPI_IN_PLACE, K_.data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, uStar_.data(), int(3*n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, Fp_.data(), int(3*n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    pressureForceTotal_ = Zero;
    for (size_t i = 0; i < n; ++i)
    {
        for (direction k = 0; k < 3; ++k) pressureForceTotal_[k] += Fp_[3*i + k];
    }
    solidsForceTotal_ = Zero;
    for (label c = 0; c < mesh_.nCells(); ++c)
    {
        for (direction k = 0; k < 3; ++k) solidsForceTotal_[k] += solidsForce[3*c + k];
    }
    reduce(solidsForceTotal_, sumOp<vector>());
}


void Foam::bfb::demCoupling::assembleHeatExchange(const particleValuesById& start)
{
    const size_t nAfter = id_.size();
    // Heat each particle received, in the post-run order, with its start-of-step hA
    std::vector<double> Qlocal;
    dem_->scalarProperty("bfbExchangeHeat", Qlocal);
    gatherScalar(Qlocal, Q_);
    hA_ = fromId(start.hA);
    Re_ = fromId(start.Re);
    Nu_ = fromId(start.Nu);
    slip_ = fromId(start.slip);
    // Linearise the gas's source with the particles' exact response over the step,
    // dQ_i/dT_g = m c (1 - exp(-hA dt/(m c))), not with hA dt: the two agree for
    // m c >> hA dt (a bed), and only the former keeps correctHeat from handing a
    // particle of small m c more heat than takes it to the gas's new temperature
    // (with hA dt >> m c it drove such particles to 1e5 K and below 0 K).
    std::vector<double> mcLocal, mc;
    dem_->heatCapacities(mcLocal);
    gatherScalar(mcLocal, mc);
    const scalar dtStep = mesh_.time().deltaTValue();
    hAstep_.resize(nAfter);
    for (size_t i = 0; i < nAfter; ++i)
    {
        const scalar x = mc[i] > 0 ? hA_[i]*dtStep/mc[i] : GREAT;
        hAstep_[i] = mc[i] > 0 ? hA_[i]*bfb_phi(x) : 0;
    }
    scalar Qsum = 0;
    bfb_heat_exchange_assemble_weighted
    (
        nAfter, startWeights_.offsets.data(), startWeights_.cells.data(),
        startWeights_.weights.data(), hAstep_.data(), Q_.data(),
        mesh_.time().deltaTValue(), mesh_.nCells(), mesh_.V().cdata(), TRef_.cdata(),
        heatA_.data(), heatB_.data(), &Qsum
    );
    heatTotal_ = returnReduce(Qsum, sumOp<scalar>());
}


void Foam::bfb::demCoupling::assembleMomentumExchange(const volVectorField& U)
{
    const size_t nAfter = id_.size();
    uRef_ = U.primitiveField();
    scalarField A(mesh_.nCells());
    vectorField B(mesh_.nCells());
    bfb_exchange_stats stats;
    bfb_exchange_assemble_weighted
    (
        nAfter, startWeights_.offsets.data(), startWeights_.cells.data(),
        startWeights_.weights.data(), K_.data(), J_.data(), mesh_.time().deltaTValue(),
        mesh_.nCells(), mesh_.V().cdata(), uRef_.cdata()->v_, A.data(), B.data()->v_, &stats
    );
    if (carry_.valid())
    {
        bfb_exchange_apply_carry
        (
            mesh_.nCells(), mesh_.V().cdata(), mesh_.time().deltaTValue(),
            carry_->primitiveField().cdata()->v_, B.data()->v_
        );
    }
    if (!implicit_)
    {
        B -= A*uRef_;
        A = 0;
    }
    Ksum_.primitiveFieldRef() = A;
    Sexplicit_.primitiveFieldRef() = B;
    impulseTotal_ = returnReduce
    (
        vector(stats.J_total[0], stats.J_total[1], stats.J_total[2]), sumOp<vector>()
    );
}


std::vector<double>
Foam::bfb::demCoupling::byId(const std::vector<double>& values) const
{
    std::vector<double> r(lastCellById_.size(), 0.0);
    for (size_t i = 0; i < id_.size(); ++i) r[id_[i]] = values[i];
    return r;
}


std::vector<double>
Foam::bfb::demCoupling::fromId(const std::vector<double>& valuesById) const
{
    std::vector<double> r(id_.size(), 0.0);
    for (size_t i = 0; i < id_.size(); ++i)
    {
        if (size_t(id_[i]) < valuesById.size()) r[i] = valuesById[id_[i]];
    }
    return r;
}


void Foam::bfb::demCoupling::reportStep() const
{
    Info<< "bfbCoupling: " << nSubSteps_ << " DEM steps in " << step_.dem
        << " s, coupling " << step_.total() - step_.dem << " s; eps_g " << gMin(voidfraction_)
        << " .. " << gMax(voidfraction_) << ", " << nClipped_ << " cells clipped ("
        << clippedVolume_ << " m3 of particles beyond eps_min), "
        << returnReduce(nLost_, sumOp<label>()) << " particles outside the mesh; "
        << setprecision(17)     // the tests check these sums to round-off
        << "gas-particle impulse " << impulseTotal_ << " N s, pressure force "
        << pressureForceTotal_ << " N of the solids' share " << solidsForceTotal_
        << " N (" << pressureForceMoved_
        << " N from cells without particles";
    if (mag(pressureForceStranded_) > 0)
    {
        Info<< ", " << pressureForceStranded_ << " N stranded";
    }
    Info<< ")";
    if (heat_) Info<< ", heat " << heatTotal_ << " J";
    Info<< setprecision(IOstream::defaultPrecision()) << endl;
}


void Foam::bfb::demCoupling::evolve
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& rho,
    const volScalarField& mu,
    const volScalarField* T,
    const volScalarField* he,
    const volScalarField* kappa,
    const volScalarField* cp
)
{
    if (heat_ && !(T && he && kappa && cp))
    {
        FatalErrorInFunction
            << "the DEM script's fix bfb/exchange has 'heat yes' but the gas has no energy "
            << "equation (system/fvSolution PIMPLE solveEnergy, and a thermo with energy)"
            << exit(FatalError);
    }
    step_ = phaseTimes();
    if (nSteps_ == 0) reportDiagnostics(mu);
    double t0 = now();
    if (nSteps_ == 0) loopStart_ = t0;
    const std::vector<double> solidsForce(solidsPressureForces(p));

    // Particle state at the start of the interval: all particles, on every rank
    gatherParticles(false);
    double t1 = now();
    step_.gather += t1 - t0;
    locateParticles();
    t0 = now();
    step_.locate += t0 - t1;

    setParticleForces(U, rho, mu, solidsForce);
    const bool environment = (envKappa_ || envTenv_) && T && kappa;
    if (nSteps_ == 0 && (envKappa_ || envTenv_) && !environment)
    {
        WarningInFunction
            << "the DEM script's per-atom bfbGasConductivity/bfbEnvironmentTemperature keep "
            << "their script values: the gas has no energy equation to fill them from" << endl;
    }
    if (heat_ || (environment && envTenv_)) gatherHeat();
    if (heat_)
    {
        setParticleHeat(U, rho, mu, *T, *kappa, *cp);
        setCellCatalystHeat(*T);
        TRef_ = T->primitiveField();
    }
    if (environment) setParticleEnvironment(*T, *kappa);

    // LIGGGHTS may reorder and migrate its atoms during the run; their per-atom
    // properties move with them.  Remember K, hA, ... by atom id.
    particleValuesById start;
    start.K = byId(K_);
    if (heat_)
    {
        start.hA = byId(hA_);
        start.Re = byId(Re_);
        start.Nu = byId(Nu_);
        start.slip = byId(slip_);
    }

    // This rank's LIGGGHTS atoms are its slice of the gathered arrays
    dem_->setExchange(localSlice(K_), localSlice(uStar_, 3), localSlice(Fp_, 3));
    t1 = now();
    step_.drag += t1 - t0;
    // A write follows this step's DEM run: its last step re-neighbours (see write())
    dem_->run(nSubSteps_, mesh_.time().writeTime());
    t0 = now();
    step_.dem += t0 - t1;

    // Impulses and end positions of all particles, with each one's K and start weights
    gatherParticles(true);
    t1 = now();
    step_.gather += t1 - t0;
    startWeights_ = reorderWeights(weights_, weightsIds_);
    K_ = fromId(start.K);
    if (heat_) assembleHeatExchange(start);
    assembleMomentumExchange(U);
    t0 = now();
    step_.exchange += t0 - t1;

    // eps_g at the end of the interval
    locateParticles();
    t1 = now();
    step_.locate += t1 - t0;
    computeVoidfraction();
    step_.voidage += now() - t1;

    run_.gather += step_.gather;
    run_.locate += step_.locate;
    run_.drag += step_.drag;
    run_.dem += step_.dem;
    run_.exchange += step_.exchange;
    run_.voidage += step_.voidage;
    ++nSteps_;
    reportStep();
}
