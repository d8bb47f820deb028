// demCoupling: the gas-particle heat exchange -- the per-particle h A and gas
// temperature for fix bfb/exchange, the cell's catalyst for the chemistry, the
// radiation environment, the gas's implicit source and its hand-back, the particles'
// heat content and bed temperatures.

#include "demCoupling.H"
#include "liggghtsInstance.H"
#include "fvm.H"

extern "C"
{
#include "bfbGasParticleHeat.h"
}

#include <mpi.h>


void Foam::bfb::demCoupling::gatherHeat()
{
    std::vector<double> Tlocal;
    dem_->scalarProperty("Temp", Tlocal);
    gatherScalar(Tlocal, Tp_);
}


void Foam::bfb::demCoupling::setParticleHeat
(
    const volVectorField& U,
    const volScalarField& rho,
    const volScalarField& mu,
    const volScalarField& T,
    const volScalarField& kappa,
    const volScalarField& cp
)
{
    // Per particle in this rank's cells (zero for the others, summed over ranks as for
    // K): Re_p = eps rho d |u - v|/mu, Pr = mu cp/kappa, Nu_p, hA = Nu kappa pi d, T_g.
    const size_t n = id_.size();
    hA_.assign(n, 0.0);
    Re_.assign(n, 0.0);
    Nu_.assign(n, 0.0);
    slip_.assign(n, 0.0);
    std::vector<double> Tg(n, 0.0);
    for (size_t i = 0; i < n; ++i)
    {
        const label c = cell_[i];
        if (c < 0) continue;
        const vector vp(v_[3*i], v_[3*i + 1], v_[3*i + 2]);
        const scalar slip = mag(vector(uStar_[3*i], uStar_[3*i + 1], uStar_[3*i + 2]) - vp);
        const scalar dp = 2*radius_[i];
        const scalar Re =
            bfb_particle_reynolds(voidfraction_[c], rho[c], dp, slip, mu[c]);
        const scalar Pr = bfb_prandtl(mu[c], cp[c], kappa[c]);
        double Nu = 0;
        if (bfb_nusselt(nusselt_, voidfraction_[c], Re, Pr, &Nu) != BFB_OK)
        {
            FatalErrorInFunction
                << "Nusselt number of particle " << id_[i] << " in cell " << c << ": eps_g "
                << voidfraction_[c] << ", Re_p " << Re << ", Pr " << Pr << exit(FatalError);
        }
        slip_[i] = slip;
        Re_[i] = Re;
        Nu_[i] = Nu;
        hA_[i] = particleScale_[i]*bfb_heat_transfer_hA(Nu, kappa[c], dp);
        Tg[i] = T[c];
    }
    for (std::vector<double>* a : {&hA_, &Re_, &Nu_, &slip_, &Tg})
    {
        if (n > 0)
        {
            MPI_Allreduce(MPI_IN_PLACE, a->data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        }
    }
    // A particle outside the mesh keeps no gas contact: hA = 0 (and T_g irrelevant)
    dem_->setScalarProperty("bfbHeatTransferCoefficient", localSlice(hA_));
    dem_->setScalarProperty("bfbGasTemperature", localSlice(Tg));
}


void Foam::bfb::demCoupling::setCellCatalystHeat(const volScalarField& T)
{
    // Per cell: sum hA and the hA-weighted particle temperature, the lumped catalyst
    // that exchanges sum hA (T_g - T_p) with the cell's gas.  A cell without particles
    // gets the gas temperature (and no conductance).
    scalarField& G = particleHeatTransfer_->primitiveFieldRef();
    scalarField& Tp = particleTemperature_->primitiveFieldRef();
    G = 0;
    Tp = 0;
    for (size_t i = 0; i < id_.size(); ++i)
    {
        for (size_t q = weights_.offsets[i]; q < weights_.offsets[i + 1]; ++q)
        {
            const label c = weights_.cells[q];
            G[c] += weights_.weights[q]*hA_[i];
            Tp[c] += weights_.weights[q]*hA_[i]*Tp_[i];
        }
    }
    forAll(G, c)
    {
        Tp[c] = G[c] > 0 ? Tp[c]/G[c] : T[c];
        G[c] /= mesh_.V()[c];
    }
    particleHeatTransfer_->correctBoundaryConditions();
    particleTemperature_->correctBoundaryConditions();
}


void Foam::bfb::demCoupling::setParticleEnvironment
(
    const volScalarField& T,
    const volScalarField& kappa
)
{
    // kappa_g of the particle's cell (pgp) and Table 1's environment temperature over
    // the cell and its face neighbours (radiation), for the particles in this rank's
    // cells, summed over ranks.  Independent of the convective exchange, so that a case
    // with 'heat no' in fix bfb/exchange still sees the gas it sits in.
    const size_t n = id_.size();
    if (envKappa_)
    {
        std::vector<double> kg(n, 0.0);
        for (size_t i = 0; i < n; ++i)
        {
            if (cell_[i] >= 0) kg[i] = kappa[cell_[i]];
        }
        if (n > 0) MPI_Allreduce(MPI_IN_PLACE, kg.data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        dem_->setScalarProperty("bfbGasConductivity", localSlice(kg));
    }
    if (envTenv_)
    {
        scalarField TenvCell(mesh_.nCells());
        std::vector<double> work(2*mesh_.nCells());
        bfb_environment_temperature
        (
            mesh_.nCells(), cellNbrOffsets_.data(), cellNbrs_.data(), mesh_.V().cdata(),
            voidfraction_.primitiveField().cdata(), T.primitiveField().cdata(),
            n, cell_.data(), Tp_.data(), work.data(), TenvCell.data()
        );
        std::vector<double> Tenv(n, 0.0);
        for (size_t i = 0; i < n; ++i)
        {
            if (cell_[i] >= 0) Tenv[i] = TenvCell[cell_[i]];
        }
        if (n > 0) MPI_Allreduce(MPI_IN_PLACE, Tenv.data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
        dem_->setScalarProperty("bfbEnvironmentTemperature", localSlice(Tenv));
    }
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::bfb::demCoupling::heatSource
(
    volScalarField& he,
    const volScalarField& cp,
    const scalarField& heAtReferenceT
) const
{
    // S = B - A T, T = T* + (he - he*)/cp  =>  S = [B - A T* + (A/cp) he*] - (A/cp) he
    tmp<fvScalarMatrix> tS(new fvScalarMatrix(he, dimEnergy/dimTime));
    if (!heat_) return tS;
    fvScalarMatrix& S = tS.ref();
    const scalarField& V = mesh_.V();
    heatSp_ = heatA_/cp.primitiveField();
    heRef_ = heAtReferenceT;
    const scalarField& Sp = heatSp_;
    // fvMatrix convention: the term sp x + su is diag += sp V, source -= su V
    S.diag() -= Sp*V;
    S.source() -= (heatB_ - heatA_*TRef_ + Sp*heRef_)*V;
    return tS;
}


void Foam::bfb::demCoupling::correctHeat(const volScalarField& he)
{
    heatCorrectionTotal_ = 0;
    if (!heat_) return;
    // What the gas took from the particles beyond sum Q_i, per cell (J): the linearised
    // source's -(A/cp)(he - he*) part, at the solved he; it goes to the particles.
    const scalar dt = mesh_.time().deltaTValue();
    const scalarField Dc
    (
        heatSp_*(he.primitiveField() - heRef_)*mesh_.V()*dt
    );
    const size_t n = id_.size();
    std::vector<double> Dp(n, 0.0), work(mesh_.nCells());
    bfb_heat_distribute_weighted
    (
        n, startWeights_.offsets.data(), startWeights_.cells.data(),
        startWeights_.weights.data(), hAstep_.data(), mesh_.nCells(), Dc.cdata(),
        work.data(), Dp.data()
    );
    if (n > 0)
    {
        MPI_Allreduce(MPI_IN_PLACE, Dp.data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    }
    dem_->addHeat(localSlice(Dp));
    for (size_t i = 0; i < n; ++i) heatCorrectionTotal_ += Dp[i];
}


Foam::scalar Foam::bfb::demCoupling::particleHeatContent() const
{
    if (!dem_->hasScalarProperty("Temp")) return 0;
    std::vector<double> mc, T;
    dem_->heatCapacities(mc);
    dem_->scalarProperty("Temp", T);
    scalar H = 0;
    for (size_t i = 0; i < T.size(); ++i) H += mc[i]*T[i];
    return returnReduce(H, sumOp<scalar>());
}


void Foam::bfb::demCoupling::writeBedTemperatures(const volScalarField& T)
{
    if (!heat_) return;
    // Particle temperatures after this step's DEM run (+ correctHeat)
    std::vector<double> Tlocal;
    dem_->scalarProperty("Temp", Tlocal);
    scalar sumT = 0;
    for (const double t : Tlocal) sumT += t;
    const scalar nP = returnReduce(scalar(Tlocal.size()), sumOp<scalar>());
    const scalar Tp = returnReduce(sumT, sumOp<scalar>())/max(nP, 1.0);
    const scalar Vs = gSum(Vsolid_);
    const scalar Tg = Vs > 0 ? gSum(Vsolid_*T.primitiveField())/Vs : gAverage(T.primitiveField());
    if (!Pstream::master()) return;
    if (!bedTemperatureFile_.valid())
    {
        const Time& time = mesh_.time();
        const fileName dir =
            time.globalPath()/"postProcessing"/"bedTemperature"
           /time.timeName(time.startTime().value());
        mkDir(dir);
        bedTemperatureFile_.reset(new OFstream(dir/"bedTemperature.dat"));
        bedTemperatureFile_()
            << "# time (s), mean particle temperature (K), bed-averaged gas temperature (K)"
            << nl;
    }
    bedTemperatureFile_().precision(10);
    bedTemperatureFile_()
        << mesh_.time().value() << tab << Tp << tab << Tg << endl;
}


Foam::scalar Foam::bfb::demCoupling::radiationPower() const
{
    if (!dem_->hasScalarProperty("q_rad")) return 0;
    std::vector<double> q;
    dem_->scalarProperty("q_rad", q);
    scalar sum = 0;
    for (const double v : q) sum += v;
    return returnReduce(sum, sumOp<scalar>());
}

