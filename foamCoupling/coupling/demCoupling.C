#include "demCoupling.H"
#include "liggghtsInstance.H"
#include "fvc.H"
#include "fvm.H"
#include "interpolationCellPoint.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"
#include "wallFvPatch.H"
#include "IOmanip.H"

extern "C"
{
#include "bfbVoidage.h"
#include "bfbExchange.h"
#include "bfbGasParticleHeat.h"
#include "bfbParticlesH5.h"
#include "bfbFieldNames.h"
}

#include <chrono>
#include <climits>
#include <cstdio>
#include <cmath>
#include <mpi.h>
#include <stdexcept>

namespace
{
    // The gas fraction on the boundary faces.  A fixed-velocity (fixedValue-type) patch
    // that is not a wall is a feed: its U is the superficial velocity of gas leaving a particle-free plenum
    // (Table 3's U_g), so the gas fraction on its faces is 1 and the feed's mass flow is
    // rho_b U_b . S whatever the first cell row holds.  zeroGradient elsewhere (walls
    // carry no flux; on outlets the gas leaves with the gas fraction of its cell).
    // Patches whose U is not yet known (no U registered) are zeroGradient.
    Foam::wordList voidfractionPatchTypes(const Foam::fvMesh& mesh)
    {
        using namespace Foam;
        wordList types
        (
            mesh.boundary().size(), zeroGradientFvPatchScalarField::typeName
        );
        if (!mesh.foundObject<volVectorField>("U")) return types;
        const volVectorField& U = mesh.lookupObject<volVectorField>("U");
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& patch = mesh.boundary()[patchi];
            // a prescribed velocity (fixedValue and what derives from it: uniform,
            // table, flowRate inlets), not an inletOutlet/pressure-driven one
            if
            (
                !patch.coupled() && !isA<wallFvPatch>(patch)
             && isA<fixedValueFvPatchVectorField>(U.boundaryField()[patchi])
            )
            {
                types[patchi] = fixedValueFvPatchScalarField::typeName;
            }
        }
        return types;
    }

    double now()
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now().time_since_epoch()
        ).count();
    }
}


void Foam::bfb::demCoupling::readSettings()
{
    const word voidage = dict_.lookupOrDefault<word>("voidage", "centre");
    if (voidage == "centre") voidage_ = voidageModel::centre;
    else if (voidage == "divided") voidage_ = voidageModel::divided;
    else
    {
        FatalIOErrorInFunction(dict_)
            << "voidage '" << voidage << "' is not a voidage model; allowed: centre divided"
            << exit(FatalIOError);
    }

    const word drag = dict_.get<word>("drag");
    char message[256];
    if (bfb_drag_model_from_name(drag.c_str(), &drag_, message, sizeof message) != BFB_OK)
    {
        FatalIOErrorInFunction(dict_) << "drag: " << message << exit(FatalIOError);
    }

    const word sampling = dict_.lookupOrDefault<word>("gasVelocityAtParticle", "cell");
    if (sampling == "cell") sampling_ = velocitySampling::cell;
    else if (sampling == "interpolated") sampling_ = velocitySampling::interpolated;
    else
    {
        FatalIOErrorInFunction(dict_)
            << "gasVelocityAtParticle '" << sampling << "'; allowed: cell interpolated"
            << exit(FatalIOError);
    }

    const word exchange = dict_.lookupOrDefault<word>("exchange", "implicit");
    if (exchange == "implicit") implicit_ = true;
    else if (exchange == "explicit") implicit_ = false;
    else
    {
        FatalIOErrorInFunction(dict_)
            << "exchange '" << exchange << "'; allowed: implicit explicit"
            << exit(FatalIOError);
    }

    // Carrying each solve's linearisation mismatch into the next step makes the
    // running momentum exchange exact, but for stiff drag (K dt/(eps rho V) >> 1, any
    // dense bed) it turns the implicit drag into a weakly damped oscillation with
    // |lambda| ~ 1 - 1/(2a), a = K dt/(eps rho V): so it is off by default.  Without it
    // the source equals -sum J/(V dt) at the velocity the particles saw, to round-off.
    carryMismatch_ = dict_.lookupOrDefault<bool>("carryMismatch", false);

    // Heat: the dictionary chooses the Nusselt law; whether heat is exchanged at all is
    // the DEM script's choice (fix bfb/exchange heat yes|no), checked in the constructor.
    nusselt_ = BFB_NU_RANZ_MARSHALL;
    if (dict_.found("heatTransfer"))
    {
        const dictionary& heatDict = dict_.subDict("heatTransfer");
        const word nu = heatDict.lookupOrDefault<word>("Nusselt", "RanzMarshall");
        if (bfb_nusselt_model_from_name(nu.c_str(), &nusselt_, message, sizeof message) != BFB_OK)
        {
            FatalIOErrorInFunction(heatDict)
                << "Nusselt '" << nu << "': " << message << exit(FatalIOError);
        }
    }
    writeParticles_ = dict_.lookupOrDefault<bool>("writeParticles", true);

    const Vector2D<scalar> bounds =
        dict_.lookupOrDefault<Vector2D<scalar>>("voidfractionBounds", Vector2D<scalar>(0.3, 1.0));
    epsMin_ = bounds.x();
    epsMax_ = bounds.y();
    if (!(epsMin_ > 0 && epsMin_ < epsMax_ && epsMax_ <= 1))
    {
        FatalIOErrorInFunction(dict_)
            << "voidfractionBounds " << bounds << " must satisfy 0 < min < max <= 1"
            << exit(FatalIOError);
    }
}


Foam::bfb::demCoupling::demCoupling(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE
        )
    ),
    voidage_(voidageModel::centre),
    drag_(BFB_DRAG_GIDASPOW),
    sampling_(velocitySampling::cell),
    implicit_(true),
    carryMismatch_(false),
    epsMin_(0.3),
    epsMax_(1.0),
    nSubSteps_(0),
    localOffset_(0),
    nLocalDem_(0),
    voidfraction_
    (
        IOobject
        (
            "voidfraction", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        voidfractionPatchTypes(mesh)
    ),
    Ksum_
    (
        IOobject("Ksum", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("zero", dimDensity/dimTime, Zero)
    ),
    Sexplicit_
    (
        IOobject("Sexplicit", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector("zero", dimForce/dimVolume, Zero)
    ),
    uRef_(mesh.nCells(), Zero),
    Vsolid_(mesh.nCells(), Zero),
    Vparticles_(mesh.nCells(), Zero),
    solidScale_(mesh.nCells(), 1.0),
    heat_(false),
    envKappa_(false),
    envTenv_(false),
    nusselt_(BFB_NU_RANZ_MARSHALL),
    writeParticles_(true),
    heatTotal_(0),
    heatCorrectionTotal_(0),
    nClipped_(0),
    nLost_(0),
    nSteps_(0),
    loopStart_(0),
    impulseTotal_(Zero),
    pressureForceTotal_(Zero),
    solidsForceTotal_(Zero),
    clippedVolume_(0),
    pressureForceMoved_(Zero),
    pressureForceStranded_(Zero),
    gasMomentumTotal_(Zero),
    gasMomentumAtRef_(Zero)
{
    readSettings();
    {
        wordList feeds;
        for (const label patchi : feedPatches())
        {
            voidfraction_.boundaryFieldRef()[patchi] == 1.0;
            feeds.append(mesh.boundary()[patchi].name());
        }
        Info<< "bfbCoupling: gas fraction 1 on the feed patches " << feeds
            << " (fixed velocity: the gas leaves a particle-free plenum)" << endl;
    }
    if (carryMismatch_)
    {
        IOobject io
        (
            "exchangeCarry", mesh.time().timeName(), mesh,
            IOobject::MUST_READ, IOobject::AUTO_WRITE
        );
        if (io.typeHeaderOk<volVectorField>(true))
        {
            carry_.reset(new volVectorField(io, mesh));
        }
        else
        {
            io.readOpt() = IOobject::NO_READ;
            carry_.reset
            (
                new volVectorField(io, mesh, dimensionedVector("zero", dimMass*dimVelocity, Zero))
            );
        }
    }

    // LIGGGHTS, in-process, from the case's DEM script.  The script reads its
    // particles from ${demRestart}: the initial bed at the first start, else the
    // restart written with the time directory the run starts from.
    const fileName script = dict_.get<fileName>("demInputScript");
    const fileName log = dict_.lookupOrDefault<fileName>("demLogFile", "log.liggghts");
    const Time& time = mesh.time();
    fileName restart = "DEM/restart." + time.timeName();
    if (time.timeIndex() == 0 && time.value() == time.startTime().value() && !isFile(restart))
    {
        restart = dict_.lookupOrDefault<fileName>("demInitialRestart", "DEM/restart.settled");
    }
    if (!isFile(restart))
    {
        FatalIOErrorInFunction(dict_)
            << "no LIGGGHTS restart " << restart << " to start from at time "
            << time.timeName() << " (demInitialRestart, or DEM/restart.<time> written with "
            << "each time directory)" << exit(FatalIOError);
    }
    // Further index-style variables for the script, from the dictionary demVariables
    // (e.g. the case's stiffness, step, temperature): one source of the case's numbers.
    std::vector<std::pair<std::string, std::string>> variables =
        {{"demRestart", restart}, {"startTime", time.timeName()}};
    if (dict_.found("demVariables"))
    {
        const dictionary& vars = dict_.subDict("demVariables");
        for (const entry& e : vars)
        {
            ITstream& is = e.stream();
            token t(is);
            std::string value;
            if (t.isNumber())
            {
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.17g", t.number());
                value = buf;
            }
            else if (t.isWord()) value = t.wordToken();
            else if (t.isString()) value = t.stringToken();
            else
            {
                FatalIOErrorInFunction(vars)
                    << "demVariables: " << e.keyword() << " must be a number, word or string"
                    << exit(FatalIOError);
            }
            variables.emplace_back(e.keyword(), value);
        }
    }
    Info<< "bfbCoupling: LIGGGHTS reads " << script << " with demRestart = " << restart << endl;
    try
    {
        dem_.reset
        (
            new liggghtsInstance
            (
                script, log, variables
            )
        );
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict_) << e.what() << exit(FatalIOError);
    }

    // Coupling interval = CFD step, an integer number of DEM steps
    const scalar ratio = mesh.time().deltaTValue()/dem_->timeStep();
    nSubSteps_ = label(std::lround(ratio));
    if (nSubSteps_ < 1 || mag(ratio - nSubSteps_) > 1e-6*ratio)
    {
        FatalIOErrorInFunction(dict_)
            << "the CFD time step " << mesh.time().deltaTValue()
            << " s is not an integer multiple of the DEM time step "
            << dem_->timeStep() << " s (ratio " << ratio << ") set in " << script
            << exit(FatalIOError);
    }

    heat_ = dem_->heatExchangeOn();
    if (dict_.found("heatTransfer") && !heat_)
    {
        FatalIOErrorInFunction(dict_)
            << "heatTransfer is set but the fix bfb/exchange of " << script
            << " has 'heat no': add 'heat yes' (and fix heat/gran/bfb) or remove heatTransfer"
            << exit(FatalIOError);
    }
    envKappa_ = dem_->hasScalarProperty("bfbGasConductivity");
    envTenv_ = dem_->hasScalarProperty("bfbEnvironmentTemperature");
    if (heat_)
    {
        heatA_.setSize(mesh.nCells(), 0);
        heatB_.setSize(mesh.nCells(), 0);
        auto cellField = [&mesh](const char* name, const dimensionSet& dims)
        {
            return new volScalarField
            (
                IOobject(name, mesh.time().timeName(), mesh),
                mesh,
                dimensionedScalar(dims, Zero)
            );
        };
        particleTemperature_.reset
        (
            cellField(BFB_FIELD_PARTICLE_TEMPERATURE, dimTemperature)
        );
        particleHeatTransfer_.reset
        (
            cellField(BFB_FIELD_PARTICLE_HEAT_TRANSFER, dimPower/dimVolume/dimTemperature)
        );
    }
    {
        // Cell face neighbours (CSR): where the solids' pressure force of particle-free
        // cells goes, and Table 1's environment of a particle
        const labelListList& cc = mesh.cellCells();
        cellNbrOffsets_.assign(1, 0);
        forAll(cc, celli)
        {
            for (const label j : cc[celli]) cellNbrs_.push_back(j);
            cellNbrOffsets_.push_back(int32_t(cellNbrs_.size()));
        }
    }

    // Face-based mesh arrays for the particle walk (labels are 32-bit: bfbKernels.h)
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    cellFaceOffsets_.resize(mesh.nCells() + 1);
    cellFaces_.resize(mesh.nFaces() + mesh.nInternalFaces());
    bfb_poly_mesh_build_cell_faces
    (
        mesh.nCells(), mesh.nFaces(), mesh.nInternalFaces(),
        owner.cdata(), neighbour.cdata(), cellFaceOffsets_.data(), cellFaces_.data()
    );
    polyMesh_.n_cells = mesh.nCells();
    polyMesh_.n_faces = mesh.nFaces();
    polyMesh_.n_internal_faces = mesh.nInternalFaces();
    polyMesh_.owner = owner.cdata();
    polyMesh_.neighbour = neighbour.cdata();
    polyMesh_.face_centres = mesh.faceCentres().cdata()->v_;
    polyMesh_.face_areas = mesh.faceAreas().cdata()->v_;
    polyMesh_.cell_centres = mesh.cellCentres().cdata()->v_;
    polyMesh_.cell_face_offsets = cellFaceOffsets_.data();
    polyMesh_.cell_faces = cellFaces_.data();

    // eps_g of the initial bed; ddt(eps rho) needs its old value from the start
    // LIGGGHTS's setup, once: it re-initialises per-atom properties, so it must come
    // before the coupling first sets them (runs after it skip the setup).
    dem_->command("run 0");

    gatherParticles(false);
    locateParticles();
    computeVoidfraction();
    voidfraction_.oldTime();
}


Foam::bfb::demCoupling::~demCoupling() = default;


Foam::labelList Foam::bfb::demCoupling::feedPatches() const
{
    labelList feeds;
    forAll(voidfraction_.boundaryField(), patchi)
    {
        if (isA<fixedValueFvPatchScalarField>(voidfraction_.boundaryField()[patchi]))
        {
            feeds.append(patchi);
        }
    }
    return feeds;
}


void Foam::bfb::demCoupling::gatherParticles(bool withImpulses)
{
    // Every rank gets every particle (id, x, v, r and, after a run, J): the
    // gather-based exchange.  It costs O(N) memory and traffic per rank per step,
    // which is fine for 1e5 particles on a few ranks; beyond that the exchange must
    // become point-to-point between overlapping LIGGGHTS and OpenFOAM subdomains.
    std::vector<double> x, v, r, J;
    std::vector<long> id;
    dem_->positions(x);
    dem_->velocities(v);
    dem_->radii(r);
    dem_->ids(id);
    if (withImpulses) dem_->impulses(J);
    const int nLocal = int(id.size());

    int nRanks = 1, me = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &nRanks);
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    std::vector<int> counts(nRanks), displs(nRanks, 0);
    MPI_Allgather(&nLocal, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int q = 1; q < nRanks; ++q) displs[q] = displs[q - 1] + counts[q - 1];
    const int nTotal = displs[nRanks - 1] + counts[nRanks - 1];
    localOffset_ = displs[me];
    nLocalDem_ = nLocal;

    auto gather = [&](const std::vector<double>& local, std::vector<double>& all, int width)
    {
        std::vector<int> c(nRanks), d(nRanks);
        for (int q = 0; q < nRanks; ++q) { c[q] = width*counts[q]; d[q] = width*displs[q]; }
        all.resize(size_t(width)*nTotal);
        MPI_Allgatherv(local.data(), width*nLocal, MPI_DOUBLE, all.data(), c.data(), d.data(),
                       MPI_DOUBLE, MPI_COMM_WORLD);
    };
    gather(x, x_, 3);
    gather(v, v_, 3);
    gather(r, radius_, 1);
    if (withImpulses) gather(J, J_, 3);
    id_.resize(nTotal);
    MPI_Allgatherv(id.data(), nLocal, MPI_LONG, id_.data(), counts.data(), displs.data(),
                   MPI_LONG, MPI_COMM_WORLD);
}


void Foam::bfb::demCoupling::locateParticles()
{
    const size_t n = id_.size();
    cell_.resize(n);
    long maxId = 0;
    for (long id : id_) maxId = max(maxId, id);
    if (lastCellById_.size() < size_t(maxId + 1)) lastCellById_.resize(maxId + 1, -1);

    // Walk from the cell each particle was in (it moves a fraction of a cell per
    // step), not a search over all cells; a particle new to this rank is first
    // tested against the subdomain's bounding box, then found with the octree.
    const double tol = 1e-9*cbrt(gAverage(mesh_.V()));
    // This rank's own box: mesh_.bounds() is the global one in a parallel run, which
    // would send every other rank's particle through findCell at every step.
    boundBox bb(mesh_.points(), false);
    bb.inflate(1e-9);
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    std::vector<int> owner(n);
    for (size_t i = 0; i < n; ++i)
    {
        const point xp(x_[3*i], x_[3*i + 1], x_[3*i + 2]);
        int32_t& last = lastCellById_[id_[i]];
        if (last >= 0)
        {
            bfb_locate_info info;
            cell_[i] = bfb_poly_mesh_locate(&polyMesh_, &x_[3*i], last, tol, 1000, &info);
        }
        else
        {
            cell_[i] = bb.contains(xp) ? mesh_.findCell(xp) : -1;
        }
        owner[i] = cell_[i] >= 0 ? me : INT_MAX;
    }
    // A particle on a processor face may be found on two ranks: the lower one owns it.
    MPI_Allreduce(MPI_IN_PLACE, owner.data(), int(n), MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    nLost_ = 0;
    for (size_t i = 0; i < n; ++i)
    {
        if (owner[i] != me) cell_[i] = -1;
        if (owner[i] == INT_MAX) ++nLost_;
        lastCellById_[id_[i]] = cell_[i];
    }
    // Every rank counted the same lost particles; report them once.
    if (me != 0) nLost_ = 0;
}


void Foam::bfb::demCoupling::computeWeights()
{
    const size_t n = id_.size();
    diameter_.resize(n);
    for (size_t i = 0; i < n; ++i) diameter_[i] = 2*radius_[i];
    weights_.offsets.resize(n + 1);
    int status;
    if (voidage_ == voidageModel::centre)
    {
        weights_.cells.resize(n);
        weights_.weights.resize(n);
        status = bfb_particle_weights_centre
        (
            n, cell_.data(), mesh_.nCells(), weights_.offsets.data(), weights_.cells.data(),
            weights_.weights.data()
        );
    }
    else
    {
        weights_.cells.resize(BFB_SPHERE_QUAD_NPOINTS*n);
        weights_.weights.resize(BFB_SPHERE_QUAD_NPOINTS*n);
        bfb_poly_locator locator{&polyMesh_, 1e-9*cbrt(gAverage(mesh_.V()))};
        status = bfb_particle_weights_sampled
        (
            n, x_.data(), diameter_.data(), cell_.data(), bfb_locate_fn_poly, &locator,
            mesh_.nCells(), weights_.offsets.data(), weights_.cells.data(),
            weights_.weights.data(), nullptr
        );
    }
    if (status != BFB_OK)
    {
        FatalErrorInFunction
            << "particle cell weights: " << bfb_status_string(status) << exit(FatalError);
    }
    weightsIds_ = id_;
}


Foam::bfb::demCoupling::cellWeights Foam::bfb::demCoupling::reorderWeights
(
    const cellWeights& w,
    const std::vector<long>& before
) const
{
    // A particle's entries follow it by id; a particle new to the gather has none
    std::vector<int32_t> indexById(lastCellById_.size(), -1);
    for (size_t i = 0; i < before.size(); ++i) indexById[before[i]] = int32_t(i);
    cellWeights r;
    r.offsets.assign(1, 0);
    for (const long id : id_)
    {
        const int32_t j = size_t(id) < indexById.size() ? indexById[id] : -1;
        if (j >= 0)
        {
            for (size_t q = w.offsets[j]; q < w.offsets[j + 1]; ++q)
            {
                r.cells.push_back(w.cells[q]);
                r.weights.push_back(w.weights[q]);
            }
        }
        r.offsets.push_back(r.cells.size());
    }
    return r;
}


void Foam::bfb::demCoupling::computeVoidfraction()
{
    computeWeights();
    scalarField eps(mesh_.nCells());
    bfb_voidage_stats stats;
    const int status = bfb_voidage_weighted
    (
        id_.size(), weights_.offsets.data(), weights_.cells.data(), weights_.weights.data(),
        diameter_.data(), mesh_.nCells(), mesh_.V().cdata(), epsMin_, epsMax_, eps.data(),
        Vparticles_.data(), solidScale_.data(), &stats
    );
    if (status != BFB_OK)
    {
        FatalErrorInFunction
            << "voidage: " << bfb_status_string(status) << exit(FatalError);
    }
    nClipped_ = returnReduce(label(stats.n_clipped), sumOp<label>());
    clippedVolume_ = returnReduce(stats.V_clipped_m3, sumOp<scalar>());
    // What the gas sees: a cell packed beyond eps_min holds (1 - eps_min) V_c of solids
    // for the gas, and its particles' drag, heat transfer and pressure-force share are
    // those of that solid fraction (solidScale_); the excess is reported.
    Vsolid_ = (1 - eps)*mesh_.V();
    voidfraction_.primitiveFieldRef() = eps;
    voidfraction_.correctBoundaryConditions();
}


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
    autoPtr<interpolationCellPoint<vector>> Uinterp;
    if (sampling_ == velocitySampling::interpolated)
    {
        Uinterp.reset(new interpolationCellPoint<vector>(U));
    }

    // Particle state at the start of the interval: all particles, on every rank
    gatherParticles(false);
    double t1 = now();
    step_.gather += t1 - t0;
    locateParticles();
    t0 = now();
    step_.locate += t0 - t1;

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
    // properties move with them.  Remember K, hA, ... and the start cell by atom id.
    std::vector<double> Kbyid(lastCellById_.size(), 0.0);
    for (size_t i = 0; i < n; ++i) Kbyid[id_[i]] = K_[i];
    std::vector<double> hAbyid, Rebyid, Nubyid, slipbyid;
    if (heat_)
    {
        hAbyid.assign(Kbyid.size(), 0.0);
        Rebyid.assign(Kbyid.size(), 0.0);
        Nubyid.assign(Kbyid.size(), 0.0);
        slipbyid.assign(Kbyid.size(), 0.0);
        for (size_t i = 0; i < n; ++i)
        {
            hAbyid[id_[i]] = hA_[i];
            Rebyid[id_[i]] = Re_[i];
            Nubyid[id_[i]] = Nu_[i];
            slipbyid[id_[i]] = slip_[i];
        }
    }

    // This rank's LIGGGHTS atoms are its slice of the gathered arrays
    {
        dem_->setExchange(localSlice(K_), localSlice(uStar_, 3), localSlice(Fp_, 3));
    }
    t1 = now();
    step_.drag += t1 - t0;
    dem_->run(nSubSteps_);
    t0 = now();
    step_.dem += t0 - t1;

    // Impulses and end positions of all particles, with each one's K and start cell
    gatherParticles(true);
    t1 = now();
    step_.gather += t1 - t0;
    const size_t nAfter = id_.size();
    startWeights_ = reorderWeights(weights_, weightsIds_);
    K_.resize(nAfter);
    for (size_t i = 0; i < nAfter; ++i)
    {
        const long id = id_[i];
        K_[i] = size_t(id) < Kbyid.size() ? Kbyid[id] : 0.0;
    }

    if (heat_)
    {
        // Heat each particle received, in the post-run order, with its start-of-step hA
        std::vector<double> Qlocal;
        dem_->scalarProperty("bfbExchangeHeat", Qlocal);
        gatherScalar(Qlocal, Q_);
        hA_.resize(nAfter);
        Re_.resize(nAfter);
        Nu_.resize(nAfter);
        slip_.resize(nAfter);
        for (size_t i = 0; i < nAfter; ++i)
        {
            const long id = id_[i];
            const bool known = size_t(id) < hAbyid.size();
            hA_[i] = known ? hAbyid[id] : 0.0;
            Re_[i] = known ? Rebyid[id] : 0.0;
            Nu_[i] = known ? Nubyid[id] : 0.0;
            slip_[i] = known ? slipbyid[id] : 0.0;
        }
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
            hAstep_[i] = x < 1e-12 ? hA_[i] : mc[i]*(-std::expm1(-x))/dtStep;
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


void Foam::bfb::demCoupling::gatherScalar
(
    const std::vector<double>& local,
    std::vector<double>& all
) const
{
    int nRanks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &nRanks);
    const int nLocal = int(local.size());
    std::vector<int> counts(nRanks), displs(nRanks, 0);
    MPI_Allgather(&nLocal, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int q = 1; q < nRanks; ++q) displs[q] = displs[q - 1] + counts[q - 1];
    all.resize(size_t(displs[nRanks - 1] + counts[nRanks - 1]));
    MPI_Allgatherv(local.data(), nLocal, MPI_DOUBLE, all.data(), counts.data(),
                   displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
}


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


std::vector<double>
Foam::bfb::demCoupling::localSlice(const std::vector<double>& all, size_t nComponents) const
{
    // This rank's LIGGGHTS atoms are its slice of the gathered arrays
    return std::vector<double>
    (
        all.begin() + nComponents*localOffset_,
        all.begin() + nComponents*(localOffset_ + nLocalDem_)
    );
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


Foam::tmp<Foam::fvVectorMatrix>
Foam::bfb::demCoupling::momentumSource(volVectorField& U) const
{
    return -fvm::Sp(Ksum_, U) + Sexplicit_;
}


void Foam::bfb::demCoupling::correct(const volVectorField& U)
{
    const scalar dt = mesh_.time().deltaTValue();
    if (carry_.valid())
    {
        double total[3];
        bfb_exchange_mismatch
        (
            mesh_.nCells(), mesh_.V().cdata(), dt, Ksum_.primitiveField().cdata(),
            U.primitiveField().cdata()->v_, uRef_.cdata()->v_,
            carry_->primitiveFieldRef().data()->v_, total
        );
    }
    // What the gas received at its new velocity, and at the velocity the particles saw
    const scalarField& A = Ksum_.primitiveField();
    const vectorField& B = Sexplicit_.primitiveField();
    gasMomentumTotal_ = gSum((B - A*U.primitiveField())*mesh_.V())*dt;
    gasMomentumAtRef_ = gSum((B - A*uRef_)*mesh_.V())*dt;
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
    Info<< endl;
}


void Foam::bfb::demCoupling::write() const
{
    const fileName restart = "DEM/restart." + mesh_.time().timeName();
    dem_->command("write_restart " + restart);
    if (writeParticles_) writeParticlesH5();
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
