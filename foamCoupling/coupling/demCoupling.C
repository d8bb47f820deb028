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
#include "bfbPhi.h"
}

#include <chrono>
#include <climits>
#include <cstdio>
#include <cmath>
#include <mpi.h>
#include <stdexcept>

namespace
{
    // The feed patches: a patch with a prescribed velocity (fixedValue and what derives
    // from it: uniform, table, flowRate inlets; not an inletOutlet or pressure-driven
    // one) that is not a wall.  Its U is the superficial velocity of gas leaving a
    // particle-free plenum (Table 3's U_g): the gas crosses the face with gas fraction 1,
    // so the feed's mass flux is rho_b U_b . S whatever the first cell row holds.
    Foam::labelList feedPatchesOf(const Foam::fvMesh& mesh)
    {
        using namespace Foam;
        labelList feeds;
        if (!mesh.foundObject<volVectorField>("U")) return feeds;
        const volVectorField& U = mesh.lookupObject<volVectorField>("U");
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& patch = mesh.boundary()[patchi];
            if
            (
                !patch.coupled() && !isA<wallFvPatch>(patch)
             && isA<fixedValueFvPatchVectorField>(U.boundaryField()[patchi])
            )
            {
                feeds.append(patchi);
            }
        }
        return feeds;
    }
}


double Foam::bfb::demCoupling::now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


void Foam::bfb::demCoupling::readSettings()
{
    refuseUnknownKeywords();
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
    const scalar rhoP = dict_.lookupOrDefault<scalar>("particleDensity", 1680);
    if (!(rhoP > 0 && rhoP < GREAT))
    {
        FatalIOErrorInFunction(dict_)
            << "particleDensity " << rhoP << " kg/m3: must be positive and finite"
            << exit(FatalIOError);
    }

    const Vector2D<scalar> bounds =
        dict_.lookupOrDefault<Vector2D<scalar>>("voidfractionBounds", Vector2D<scalar>(0.3, 1.0));
    epsMin_ = bounds.x();
    epsMax_ = bounds.y();
    // An upper bound below 1 would give every particle-free cell a solid volume
    // (1 - max) V: the freeboard would count as bed (solids' pressure force, bed
    // temperature) and a lone particle's drag would be scaled up to that volume
    if (!(epsMin_ > 0 && epsMin_ < 1) || epsMax_ != 1)
    {
        FatalIOErrorInFunction(dict_)
            << "voidfractionBounds " << bounds << ": the lower bound must lie in (0, 1) and "
            << "the upper one must be 1 (a particle-free cell is all gas)"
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
        zeroGradientFvPatchScalarField::typeName
    ),
    feedPatches_(feedPatchesOf(mesh)),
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
        for (const label patchi : feedPatches_) feeds.append(mesh.boundary()[patchi].name());
        Info<< "bfbCoupling: feed patches " << feeds << " (fixed velocity: gas from a "
            << "particle-free plenum, face mass flux rho_b U_b.S)" << endl;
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

    startDem();

    heat_ = dem_->heatExchangeOn();
    if (dict_.found("heatTransfer") && !heat_)
    {
        FatalIOErrorInFunction(dict_)
            << "heatTransfer is set but the fix bfb/exchange of "
            << dict_.get<fileName>("demInputScript")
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

    // polyMesh::findCell builds the mesh's tet decomposition on its first call, with a
    // parallel synchronisation: a rank whose subdomain holds no particle at the start
    // would never take part in it while another rank does, and both would hang (a bed
    // resting on the distributor leaves the upper subdomains empty).  Every rank builds
    // it here, together.
    (void)mesh_.tetBasePtIs();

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


