// demCoupling: the start of a run -- the dictionary's own keywords, and LIGGGHTS,
// in-process, with its script, variables, restart and step checked before use.

#include "demCoupling.H"
#include "liggghtsInstance.H"
#include "IFstream.H"
#include "bfbKeywordCheck.H"

extern "C"
{
#include "bfbRestartFile.h"
}

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>


void Foam::bfb::demCoupling::refuseUnknownKeywords() const
{
    // Only what the file itself says: entries an #include brings in (the tutorials'
    // system/caseSettings, ~19 more keys) belong to the case, not to this dictionary.
    const fileName path = dict_.globalFilePath(IOdictionary::typeName);
    if (path.empty()) return;
    const int disabled = entry::disableFunctionEntries;
    entry::disableFunctionEntries = 1;
    dictionary raw;
    {
        IFstream is(path);
        raw.read(is);
    }
    entry::disableFunctionEntries = disabled;

    // Top-level names the file substitutes ($name) are its helper variables
    std::set<std::string> variables;
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        const std::string s = text.str();
        static const std::regex dollar("\\$\\{?([A-Za-z_][A-Za-z0-9_]*)");
        for (auto it = std::sregex_iterator(s.begin(), s.end(), dollar); it != std::sregex_iterator(); ++it)
        {
            variables.insert((*it)[1].str());
        }
    }
    static const std::set<std::string> allowed =
    {
        "demInputScript", "demInitialRestart", "demLogFile", "demVariables", "voidage",
        "voidfractionBounds", "drag", "gasVelocityAtParticle", "exchange", "carryMismatch",
        "particleDensity", "heatTransfer", "writeParticles"
    };
    const std::string owner = path;
    const std::string hint =
        "(a helper value for $-substitution is fine when the file uses it, or in an "
        "#include'd file)";
    Foam::bfb::checkKeywords(dict_, raw, allowed, variables, owner, hint);
    if (raw.isDict("heatTransfer"))
    {
        Foam::bfb::checkKeywords(dict_.subDict("heatTransfer"), raw.subDict("heatTransfer"), {"Nusselt"}, {}, owner + " heatTransfer");
    }
}


void Foam::bfb::demCoupling::startDem()
{
    // LIGGGHTS, in-process, from the case's DEM script.  The script reads its
    // particles from ${demRestart}: the initial bed at the first start, else the
    // restart written with the time directory the run starts from.
    const fileName script = dict_.get<fileName>("demInputScript");
    if (!isFile(script))
    {
        FatalIOErrorInFunction(dict_)
            << "demInputScript " << script << ": no such file (the LIGGGHTS input script, "
            << "relative to the case directory " << cwd() << ")" << exit(FatalIOError);
    }
    const fileName log = dict_.lookupOrDefault<fileName>("demLogFile", "log.liggghts");
    const Time& time = mesh_.time();
    fileName restart = "DEM/restart." + time.timeName();
    if (time.timeIndex() == 0 && time.value() == time.startTime().value() && !isFile(restart))
    {
        restart = dict_.lookupOrDefault<fileName>("demInitialRestart", "DEM/restart.settled");
    }
    // 'none': the script builds its particles itself (and reads no ${demRestart})
    const bool noRestart = restart == "none";
    if (!noRestart && !isFile(restart))
    {
        FatalIOErrorInFunction(dict_)
            << "no LIGGGHTS restart " << restart << " to start from at time "
            << time.timeName() << " (demInitialRestart, or DEM/restart.<time> written with "
            << "each time directory)" << exit(FatalIOError);
    }
    // LIGGGHTS reads a cut restart as garbage or hangs on it: check it first, here,
    // where the message can name the dictionary entry that chose it
    if (!noRestart)
    {
        char message[1024];
        if (bfb_restart_check(restart.c_str(), nullptr, message, sizeof message) != BFB_RESTART_OK)
        {
            const bool initial = !restart.name().starts_with("restart." + time.timeName());
            FatalIOErrorInFunction(dict_)
                << message << nl << "    (" << (initial
                    ? "demInitialRestart: write the initial bed again, e.g. the case's "
                      "settling stage"
                    : "the DEM restart of start time " + time.timeName() + ": restart from "
                      "the latest complete time, bfbLatestTime -case . -quarantine")
                << ")"
                << exit(FatalIOError);
        }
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

    // LIGGGHTS's default step (1e-8 s) would silently mean thousands of DEM steps per
    // CFD step and no collision-time guard: the script must choose its step
    if (!dem_->timeStepSet())
    {
        FatalIOErrorInFunction(dict_)
            << "the DEM script " << script << " sets no 'timestep' (LIGGGHTS would run at "
            << "its default " << dem_->timeStep() << " s): add 'timestep <s>' (e.g. "
            << "'timestep ${dtDem}' with dtDem in demVariables)" << exit(FatalIOError);
    }

    // Coupling interval = CFD step, an integer number of DEM steps
    const scalar ratio = mesh_.time().deltaTValue()/dem_->timeStep();
    nSubSteps_ = label(std::lround(ratio));
    if (nSubSteps_ < 1 || mag(ratio - nSubSteps_) > 1e-6*ratio)
    {
        FatalIOErrorInFunction(dict_)
            << "the CFD time step " << mesh_.time().deltaTValue()
            << " s is not an integer multiple of the DEM time step "
            << dem_->timeStep() << " s (ratio " << ratio << ") set in " << script
            << exit(FatalIOError);
    }

}
