#include "liggghtsInstance.H"

// LIGGGHTS only: no OpenFOAM header may come into this translation unit.
#include "atom.h"
#include "fix_bfb_exchange.h"
#include "fix_contact_lsd.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "timer.h"
#include "update.h"
#include "bfbMessages.h"
#include "bfbRegisterStyles.h"
#include "bfbRestartCommands.h"

#include <mpi.h>
#include <stdexcept>

namespace
{
    LAMMPS_NS::LAMMPS* L(void* p) { return static_cast<LAMMPS_NS::LAMMPS*>(p); }

    LAMMPS_NS::FixPropertyAtom* property(LAMMPS_NS::LAMMPS* lmp, const char* name, const char* kind)
    {
        LAMMPS_NS::Fix* f = lmp->modify->find_fix_property(name, "property/atom", kind, 0, 0, "bfbCoupling", false);
        if (!f)
        {
            throw std::runtime_error(std::string("LIGGGHTS has no per-atom property ") + name
                                     + ": the DEM input script must define 'fix ... bfb/exchange'");
        }
        return static_cast<LAMMPS_NS::FixPropertyAtom*>(f);
    }
}


Foam::bfb::liggghtsInstance::liggghtsInstance
(
    const std::string& inputScript,
    const std::string& logFile,
    const std::vector<std::pair<std::string, std::string>>& variables
)
:
    lmp_(nullptr),
    exchange_(nullptr),
    initialisedMpi_(false)
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        // A serial OpenFOAM run does not start MPI; LIGGGHTS needs it.
        MPI_Init(nullptr, nullptr);
        initialisedMpi_ = true;
    }
    std::vector<std::string> args = {"liggghts", "-log", logFile, "-screen", "none"};
    for (const auto& v : variables)
    {
        args.push_back("-var");
        args.push_back(v.first);
        args.push_back(v.second);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(&a[0]);
    LAMMPS_NS::LAMMPS* lmp = new LAMMPS_NS::LAMMPS(int(argv.size()), argv.data(), MPI_COMM_WORLD);
    bfbRegisterStyles(lmp);
    // LIGGGHTS's own screen is off (its chatter goes to the log), but its errors must
    // reach the solver's output on every rank before LIGGGHTS exits or aborts: rank 0
    // beside OpenFOAM's Info, the others on standard error.
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    bfbForwardMessages(lmp, BFB_SCREEN_ERRORS, rank == 0 ? stdout : stderr, inputScript, "LIGGGHTS ");
    lmp_ = lmp;
    lmp->input->file(inputScript.c_str());

    LAMMPS_NS::Fix* ex = lmp->modify->find_fix_style("bfb/exchange", 0);
    if (!ex)
    {
        throw std::runtime_error("DEM input script " + inputScript
                                 + " defines no 'fix ... bfb/exchange': the coupling needs it");
    }
    exchange_ = ex;
}


Foam::bfb::liggghtsInstance::~liggghtsInstance()
{
    delete L(lmp_);
    if (initialisedMpi_)
    {
        MPI_Finalize();
    }
}


void Foam::bfb::liggghtsInstance::command(const std::string& line)
{
    L(lmp_)->input->one(line.c_str());
}


double Foam::bfb::liggghtsInstance::timeStep() const
{
    return L(lmp_)->update->dt;
}


bool Foam::bfb::liggghtsInstance::timeStepSet() const
{
    return L(lmp_)->update->timestep_set;
}


double Foam::bfb::liggghtsInstance::minCollisionTime() const
{
    LAMMPS_NS::Fix* f = L(lmp_)->modify->find_fix_style("contact/lsd", 0);
    return f ? static_cast<LAMMPS_NS::FixContactLsd*>(f)->minimumCollisionTime() : 0.0;
}


void Foam::bfb::liggghtsInstance::run(long nSteps, bool reneighbourAtEnd)
{
    auto* exchange = static_cast<LAMMPS_NS::FixBfbExchange*>(exchange_);
    exchange->resetAccumulators();
    exchange->reneighbourAtStep(reneighbourAtEnd ? L(lmp_)->update->ntimestep + nSteps : -1);
    const std::string cmd = "run " + std::to_string(nSteps) + " pre no post no";
    L(lmp_)->input->one(cmd.c_str());
    // LIGGGHTS resets its timer at every run: sum the parts here
    const double* t = L(lmp_)->timer->array;
    timers_.loop += t[TIME_LOOP];
    timers_.pair += t[TIME_PAIR];
    timers_.neighbour += t[TIME_NEIGHBOR];
    timers_.comm += t[TIME_COMM];
    timers_.modify += t[TIME_MODIFY];
    timers_.output += t[TIME_OUTPUT];
}


bool Foam::bfb::liggghtsInstance::writeRestart(const std::string& file)
{
    return bfbWriteRestartAtReneighbour(L(lmp_), file.c_str());
}


int Foam::bfb::liggghtsInstance::nLocal() const
{
    return L(lmp_)->atom->nlocal;
}


long Foam::bfb::liggghtsInstance::nGlobal() const
{
    return long(L(lmp_)->atom->natoms);
}


namespace
{
    void copy3(double** a, int n, std::vector<double>& out)
    {
        out.resize(3*size_t(n));
        for (int i = 0; i < n; ++i)
        {
            for (int k = 0; k < 3; ++k) out[3*i + k] = a[i][k];
        }
    }
}


void Foam::bfb::liggghtsInstance::positions(std::vector<double>& xyz) const
{
    copy3(L(lmp_)->atom->x, nLocal(), xyz);
}


void Foam::bfb::liggghtsInstance::velocities(std::vector<double>& xyz) const
{
    copy3(L(lmp_)->atom->v, nLocal(), xyz);
}


void Foam::bfb::liggghtsInstance::radii(std::vector<double>& r) const
{
    const double* radius = L(lmp_)->atom->radius;
    r.assign(radius, radius + nLocal());
}


void Foam::bfb::liggghtsInstance::masses(std::vector<double>& m) const
{
    const double* rmass = L(lmp_)->atom->rmass;
    m.assign(rmass, rmass + nLocal());
}


void Foam::bfb::liggghtsInstance::ids(std::vector<long>& id) const
{
    const int n = nLocal();
    id.resize(n);
    for (int i = 0; i < n; ++i) id[i] = long(L(lmp_)->atom->tag[i]);
}


void Foam::bfb::liggghtsInstance::setExchange
(
    const std::vector<double>& K,
    const std::vector<double>& gasVelocity,
    const std::vector<double>& pressureForce
)
{
    using LAMMPS_NS::FixBfbExchange;
    LAMMPS_NS::LAMMPS* lmp = L(lmp_);
    const int n = nLocal();
    double* k = property(lmp, FixBfbExchange::dragCoefficientName, "scalar")->vector_atom;
    double** u = property(lmp, FixBfbExchange::gasVelocityName, "vector")->array_atom;
    double** fp = property(lmp, FixBfbExchange::pressureForceName, "vector")->array_atom;
    for (int i = 0; i < n; ++i)
    {
        k[i] = K[i];
        for (int c = 0; c < 3; ++c)
        {
            u[i][c] = gasVelocity[3*i + c];
            fp[i][c] = pressureForce[3*i + c];
        }
    }
}


void Foam::bfb::liggghtsInstance::impulses(std::vector<double>& J) const
{
    copy3
    (
        property(L(lmp_), LAMMPS_NS::FixBfbExchange::impulseName, "vector")->array_atom,
        nLocal(),
        J
    );
}


void Foam::bfb::liggghtsInstance::densities(std::vector<double>& rho) const
{
    const double* d = L(lmp_)->atom->density;
    rho.assign(d, d + nLocal());
}


bool Foam::bfb::liggghtsInstance::heatExchangeOn() const
{
    return static_cast<LAMMPS_NS::FixBfbExchange*>(exchange_)->heatOn();
}


bool Foam::bfb::liggghtsInstance::hasScalarProperty(const std::string& name) const
{
    return L(lmp_)->modify->find_fix_property
    (
        name.c_str(), "property/atom", "scalar", 0, 0, "bfbCoupling", false
    ) != nullptr;
}


void Foam::bfb::liggghtsInstance::scalarProperty
(
    const std::string& name,
    std::vector<double>& values
) const
{
    const double* v = property(L(lmp_), name.c_str(), "scalar")->vector_atom;
    values.assign(v, v + nLocal());
}


void Foam::bfb::liggghtsInstance::setScalarProperty
(
    const std::string& name,
    const std::vector<double>& values
)
{
    double* v = property(L(lmp_), name.c_str(), "scalar")->vector_atom;
    const int n = nLocal();
    for (int i = 0; i < n; ++i) v[i] = values[i];
}


void Foam::bfb::liggghtsInstance::heatCapacities(std::vector<double>& mc) const
{
    LAMMPS_NS::LAMMPS* lmp = L(lmp_);
    const int nTypes = lmp->atom->ntypes;
    LAMMPS_NS::Fix* f = lmp->modify->find_fix_property
    (
        "thermalCapacity", "property/global", "peratomtype", nTypes, 0, "bfbCoupling", false
    );
    if (!f)
    {
        throw std::runtime_error
        (
            "LIGGGHTS has no property/global thermalCapacity peratomtype: the DEM script "
            "needs it for the particle heat (fix heat/gran/bfb)"
        );
    }
    LAMMPS_NS::FixPropertyGlobal* cp = static_cast<LAMMPS_NS::FixPropertyGlobal*>(f);
    const int n = nLocal();
    mc.resize(n);
    for (int i = 0; i < n; ++i)
    {
        mc[i] = lmp->atom->rmass[i]*cp->compute_vector(lmp->atom->type[i] - 1);
    }
}


void Foam::bfb::liggghtsInstance::addHeat(const std::vector<double>& Q)
{
    std::vector<double> mc;
    heatCapacities(mc);
    double* T = property(L(lmp_), "Temp", "scalar")->vector_atom;
    const int n = nLocal();
    for (int i = 0; i < n; ++i) T[i] += Q[i]/mc[i];
}
