/*---------------------------------------------------------------------------*\
Class
    Foam::bfb::liggghtsInstance

Description
    LIGGGHTS 3.8 (Debian's libliggghts) created in-process on the solver's MPI ranks,
    with BFBcoupling's styles registered (bfbRegisterStyles) before it reads its input
    script.  This is the only place where LIGGGHTS headers are included: they define
    macros (SMALL, MIN, ...) that clash with OpenFOAM's, so this header exposes plain
    C++ and flat arrays (x, y, z of atom i at 3 i .. 3 i + 2) and no LIGGGHTS types.

    All per-atom data are those of the atoms local to this rank.
\*---------------------------------------------------------------------------*/

#ifndef bfb_liggghtsInstance_H
#define bfb_liggghtsInstance_H

#include <string>
#include <utility>
#include <vector>

namespace Foam
{
namespace bfb
{

class liggghtsInstance
{
public:

    //- LIGGGHTS's own timer breakdown, summed over the runs of the coupling, s
    //  (rank 0's; 'other' is the loop time not in the five parts)
    struct timerBreakdown
    {
        double loop = 0, pair = 0, neighbour = 0, comm = 0, modify = 0, output = 0;
        double other() const { return loop - pair - neighbour - comm - modify - output; }
    };

private:

    void* lmp_;            // LAMMPS_NS::LAMMPS*
    void* exchange_;       // LAMMPS_NS::FixBfbExchange*
    bool initialisedMpi_;  // we called MPI_Init, so we finalise
    timerBreakdown timers_;

public:

    //- Creates LIGGGHTS on MPI_COMM_WORLD (initialising MPI if nobody has), logging
    //  to logFile, defines the index-style variables (name, value) as '-var' does,
    //  and runs the input script (which must define fix bfb/exchange).
    liggghtsInstance
    (
        const std::string& inputScript,
        const std::string& logFile,
        const std::vector<std::pair<std::string, std::string>>& variables
    );

    ~liggghtsInstance();

    liggghtsInstance(const liggghtsInstance&) = delete;
    void operator=(const liggghtsInstance&) = delete;

    //- Executes one LIGGGHTS command (e.g. "write_restart DEM/restart.0.1")
    void command(const std::string& line);

    //- DEM time step, s
    double timeStep() const;

    //- Where the DEM steps of all run() calls went (LIGGGHTS's timer)
    const timerBreakdown& timers() const { return timers_; }

    // Whether the script set 'timestep' (else LIGGGHTS runs at its default of 1e-8 s)
    bool timeStepSet() const;

    //- Smallest collision time of fix contact/lsd, s (0 if the script has none)
    double minCollisionTime() const;

    //- Advances nSteps DEM steps; the exchange accumulators are reset first.
    //  With reneighbourAtEnd the last step re-neighbours, so that writeRestart may
    //  follow.
    void run(long nSteps, bool reneighbourAtEnd = false);

    //- Writes the restart file (atomically) of the state after a run whose last step
    //  re-neighboured.  LIGGGHTS's write_restart command would instead re-initialise,
    //  migrate the atoms and rebuild the ghosts, and the next 'run ... pre no' would
    //  start from stale neighbour lists and forces.  False (nothing written) if the
    //  last step did not re-neighbour.
    bool writeRestart(const std::string& file);

    //- Atoms on this rank
    int nLocal() const;

    //- Total atoms
    long nGlobal() const;

    //- Flat copies of per-atom state: positions (m), velocities (m/s)
    void positions(std::vector<double>& xyz) const;
    void velocities(std::vector<double>& xyz) const;
    //- Radii (m), masses (kg), ids
    void radii(std::vector<double>& r) const;
    void masses(std::vector<double>& m) const;
    void ids(std::vector<long>& id) const;

    //- Sets the exchange fix inputs: K (kg/s), gas velocity (m/s) and
    //  pressure-gradient force (N), one entry per local atom
    void setExchange
    (
        const std::vector<double>& K,
        const std::vector<double>& gasVelocity,
        const std::vector<double>& pressureForce
    );

    //- Impulse (N s) each local atom received from the gas since the last run()
    void impulses(std::vector<double>& J) const;

    //- Particle densities (kg/m3)
    void densities(std::vector<double>& rho) const;

    //- Whether fix bfb/exchange exchanges heat ('heat yes')
    bool heatExchangeOn() const;

    //- Whether a scalar per-atom property (fix property/atom) of that name exists
    bool hasScalarProperty(const std::string& name) const;

    //- Copies / sets a scalar per-atom property, one entry per local atom
    void scalarProperty(const std::string& name, std::vector<double>& values) const;
    void setScalarProperty(const std::string& name, const std::vector<double>& values);

    //- Heat capacity m c_p (J/K) per local atom, from property/global thermalCapacity
    void heatCapacities(std::vector<double>& mc) const;

    //- Adds heat Q (J) to each local atom: Temp += Q/(m c_p)
    void addHeat(const std::vector<double>& Q);
};

} // End namespace bfb
} // End namespace Foam

#endif
