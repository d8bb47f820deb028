// demCoupling: what the coupling reports and writes -- the start-of-run diagnostics, the
// run's timing, the DEM restart and <time>/particles.h5.

#include "demCoupling.H"
#include "liggghtsInstance.H"
#include "labelIOList.H"

extern "C"
{
#include "bfbParticlesH5.h"
#include "bfbParticlesXdmf.h"
#include "bfbWriteTimes.h"
}

#include <mpi.h>


void Foam::bfb::demCoupling::reportDiagnostics(const volScalarField& mu) const
{
    // As CFDEM's checkCouplingInterval: the time and length scales a user must see.
    const scalar rhoP = dict_.lookupOrDefault<scalar>("particleDensity", 1680);
    scalar dMin = GREAT, dMax = 0, vMax = 0;
    for (size_t i = 0; i < radius_.size(); ++i)
    {
        dMin = min(dMin, 2*radius_[i]);
        dMax = max(dMax, 2*radius_[i]);
        vMax = max(vMax, mag(vector(v_[3*i], v_[3*i + 1], v_[3*i + 2])));
    }
    const scalar dxMin = cbrt(gMin(mesh_.V()));
    const scalar dt = mesh_.time().deltaTValue();
    const scalar dtDem = dem_->timeStep();
    Info<< nl << "bfbCoupling: LIGGGHTS with " << dem_->nGlobal() << " particles, d = "
        << dMin << " .. " << dMax << " m" << nl
        << "    CFD step " << dt << " s = " << nSubSteps_ << " DEM steps of " << dtDem << " s"
        << nl
        << "    voidage " << (voidage_ == voidageModel::centre ? "centre" : "divided")
        << ", drag " << bfb_drag_model_name(drag_) << ", exchange "
        << (implicit_ ? "implicit" : "explicit") << ", eps_g in [" << epsMin_ << ", "
        << epsMax_ << "], " << nClipped_ << " cells clipped" << nl
        << "    cell size (cube root of the smallest cell) / largest particle = "
        << dxMin/max(dMax, VSMALL) << " (CFD-DEM wants >= 3)" << nl;
    if (dMin < GREAT)
    {
        const scalar tauP = rhoP*sqr(dMin)/(18*gMax(mu));
        Info<< "    Stokes response time of the smallest particle " << tauP << " s = "
            << tauP/dt << " CFD steps (the exchange is exact for any ratio)" << nl
            << "    particle CFL max|v| dt/dx = " << vMax*dt/dxMin << nl;
    }
    const scalar tCol = dem_->minCollisionTime();
    if (tCol > 0)
    {
        Info<< "    collision time t_col = " << tCol << " s = " << tCol/dtDem
            << " DEM steps (fix contact/lsd checks its dt_fraction)" << nl;
    }
    Info<< endl;
}


void Foam::bfb::demCoupling::reportTiming() const
{
    // The time loop's wall time, from the first coupling step to now
    const double totalSeconds = nSteps_ ? now() - loopStart_ : 0.0;
    const auto line = [&](const char* what, double s)
    {
        Info<< "    " << what << ": " << s << " s (" << 100*s/max(totalSeconds, VSMALL)
            << "%)" << nl;
    };
    Info<< nl << "bfbCoupling: wall time over " << nSteps_ << " coupling steps, of "
        << totalSeconds << " s in all" << nl;
    line("DEM (LIGGGHTS)       ", run_.dem);
    line("CFD solve and rest   ", totalSeconds - run_.total());
    line("particle gather (MPI)", run_.gather);
    line("locate               ", run_.locate);
    line("voidage              ", run_.voidage);
    line("drag and hand-over   ", run_.drag);
    line("exchange assembly    ", run_.exchange);
    // Inside the DEM: LIGGGHTS's own timer (rank 0), as its end-of-run breakdown
    const liggghtsInstance::timerBreakdown& t = dem_->timers();
    const auto part = [&](const char* what, double s)
    {
        Info<< "        " << what << ": " << s << " s (" << 100*s/max(t.loop, VSMALL)
            << "% of LIGGGHTS's loop)" << nl;
    };
    Info<< "    LIGGGHTS's loop time " << t.loop << " s, of which" << nl;
    part("Pair  ", t.pair);
    part("Neigh ", t.neighbour);
    part("Comm  ", t.comm);
    part("Modify", t.modify);
    part("Output", t.output);
    part("Other ", t.other());
    Info<< endl;
}


void Foam::bfb::demCoupling::beginWrite() const
{
    const Time& time = mesh_.time();
    if (Pstream::master())
    {
        char message[1024];
        const fileName root = time.rootPath()/time.globalCaseName();
        if (bfb_write_times_unmark(root.c_str(), time.timeName().c_str(), message, sizeof message) != BFB_OK)
        {
            FatalErrorInFunction << message << exit(FatalError);
        }
    }
}


void Foam::bfb::demCoupling::write() const
{
    const Time& time = mesh_.time();
    const fileName restart = "DEM/restart." + time.timeName();
    // Atomic (a temporary file, then a rename), at the end of the DEM run of this step,
    // which evolve() had re-neighbour on its last step
    if (!dem_->writeRestart(restart))
    {
        FatalErrorInFunction
            << "cannot write the DEM restart " << restart << " at time " << time.timeName()
            << ": the DEM run of this step did not end with a re-neighbouring (a write "
            << "time that evolve() did not know of when the DEM ran)" << exit(FatalError);
    }
    if (writeParticles_) writeParticlesH5();
    // Every rank's fields (runTime.write, before this) and the restart are on disk:
    // the marker goes last, so a kill at any earlier point leaves the time unmarked
    MPI_Barrier(MPI_COMM_WORLD);
    if (Pstream::master())
    {
        char message[1024];
        const fileName root = time.rootPath()/time.globalCaseName();
        if
        (
            bfb_write_times_mark
            (
                root.c_str(), time.timeName().c_str(), Pstream::nProcs(), restart.c_str(),
                message, sizeof message
            ) != BFB_OK
        )
        {
            FatalErrorInFunction << message << exit(FatalError);
        }
    }
}


void Foam::bfb::demCoupling::writeParticlesH5() const
{
    // Everything is gathered on every rank (the gather-based exchange), except that
    // a particle's cell is known only to its owner rank, in local numbering.
    const size_t n = id_.size();
    std::vector<long> cellGlobal(n, -1);
    autoPtr<labelIOList> cellProc;
    if (Pstream::parRun())
    {
        cellProc.reset
        (
            new labelIOList
            (
                IOobject
                (
                    "cellProcAddressing", mesh_.facesInstance(), mesh_.meshSubDir, mesh_,
                    IOobject::MUST_READ, IOobject::NO_WRITE, false
                )
            )
        );
    }
    for (size_t i = 0; i < n; ++i)
    {
        if (cell_[i] >= 0) cellGlobal[i] = cellProc.valid() ? (*cellProc)[cell_[i]] : cell_[i];
    }
    std::vector<double> eps(n, 0.0);
    for (size_t i = 0; i < n; ++i)
    {
        if (cell_[i] >= 0) eps[i] = voidfraction_[cell_[i]];
    }
    if (n > 0)
    {
        MPI_Allreduce(MPI_IN_PLACE, cellGlobal.data(), int(n), MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
        MPI_Allreduce(MPI_IN_PLACE, eps.data(), int(n), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    }

    // Per-atom values that live in LIGGGHTS only (gathered in the same order)
    auto gathered = [&](const char* name, std::vector<double>& all)
    {
        if (!dem_->hasScalarProperty(name)) { all.assign(n, 0.0); return; }
        std::vector<double> local;
        dem_->scalarProperty(name, local);
        gatherScalar(local, all);
    };
    std::vector<double> density, T, qpp, qpgp, qrad;
    {
        std::vector<double> local;
        dem_->densities(local);
        gatherScalar(local, density);
    }
    gathered("Temp", T);
    gathered("q_pp", qpp);
    gathered("q_pgp", qpgp);
    gathered("q_rad", qrad);
    std::vector<double> qgp(n, 0.0);
    if (heat_)
    {
        const scalar dt = mesh_.time().deltaTValue();
        for (size_t i = 0; i < n && i < Q_.size(); ++i) qgp[i] = Q_[i]/dt;
    }
    std::vector<double> d(n);
    for (size_t i = 0; i < n; ++i) d[i] = 2*radius_[i];

    if (!Pstream::master()) return;
    const Time& time = mesh_.time();
    const fileName dir = time.rootPath()/time.globalCaseName()/time.timeName();
    mkDir(dir);
    std::vector<int64_t> id(id_.begin(), id_.end()), cell(cellGlobal.begin(), cellGlobal.end());
    auto ptr = [&](const std::vector<double>& a) { return a.size() == n ? a.data() : nullptr; };
    bfb_particles_h5_fields f;
    f.id = id.data();
    f.position = x_.data();
    f.velocity = v_.data();
    f.diameter = d.data();
    f.density = density.data();
    f.temperature = T.data();
    f.gas_fraction = eps.data();
    f.slip_velocity = heat_ ? ptr(slip_) : nullptr;
    f.Re_p = heat_ ? ptr(Re_) : nullptr;
    f.Nu_p = heat_ ? ptr(Nu_) : nullptr;
    f.q_gp = qgp.data();
    f.q_pp = qpp.data();
    f.q_pgp = qpgp.data();
    f.q_rad = qrad.data();
    f.cell = cell.data();
    char message[512];
    if (bfb_particles_h5_write((dir/"particles.h5").c_str(), time.value(), n, &f, message,
                               sizeof message) != BFB_OK)
    {
        FatalErrorInFunction << message << exit(FatalError);
    }
    // The case's particles over time for ParaView (<case>/particles.xdmf), outside the
    // time folders, where OpenFOAM's utilities would read it as a field file.
    if
    (
        bfb_particles_xdmf_write_case
        (
            (time.rootPath()/time.globalCaseName()).c_str(), nullptr, nullptr, message, sizeof message
        ) != BFB_OK
    )
    {
        // A convenience for viewers: the run and its particles.h5 go on without it.
        WarningInFunction << message << nl;
    }
}

