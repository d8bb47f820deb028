// Where a 'startFrom latestTime' run starts: the latest *complete* write time
// (bfbWriteTimes.h: every rank's fields, the DEM restart and the marker written last).
// Later, incomplete times (a crash or a wall-time kill while writing) are first moved
// to <case>/incompleteTimes/, so that OpenFOAM's latestTime, on every rank, and every
// OpenFOAM utility afterwards see the same whole time.  Before Time exists: it reads
// system/controlDict's startFrom itself.
{
    const fileName caseDir = args.rootPath()/args.globalCaseName();
    dictionary control;
    {
        const int disabled = entry::disableFunctionEntries;
        entry::disableFunctionEntries = 1;
        IFstream is(caseDir/"system"/"controlDict");
        if (is.good()) control.read(is);
        entry::disableFunctionEntries = disabled;
    }
    const word startFrom = control.lookupOrDefault<word>("startFrom", "startTime");
    label failed = 0;
    if (Pstream::master() && startFrom == "latestTime")
    {
        char chosen[256];
        std::vector<char> report(1 << 16);
        int initial = 0;
        const int status = bfb_write_times_latest
        (
            caseDir.c_str(), 1, chosen, sizeof chosen, &initial, report.data(), report.size()
        );
        Info<< "bfbCoupling: startFrom latestTime: the latest complete write time is "
            << chosen << nl;
        std::istringstream lines(report.data());
        for (std::string line; std::getline(lines, line);)
        {
            Info<< "    " << line.c_str() << nl;
        }
        Info<< endl;
        failed = status == BFB_EIO;
    }
    else if (Pstream::master() && startFrom == "startTime")
    {
        // A time written by a coupled run (it has a DEM restart) without its marker
        // is one the run did not finish writing
        const word t = Time::timeName(control.lookupOrDefault<scalar>("startTime", 0));
        char why[2048];
        if
        (
            isFile(caseDir/"DEM"/("restart." + t))
         && bfb_write_times_check(caseDir.c_str(), t.c_str(), why, sizeof why) != BFB_OK
        )
        {
            WarningInFunction
                << "startTime " << t << " may be incomplete: " << why << nl
                << "    (startFrom latestTime, or bfbLatestTime -case " << caseDir
                << ", chooses the latest complete time)" << endl;
        }
    }
    reduce(failed, maxOp<label>());
    if (failed)
    {
        FatalErrorInFunction
            << "could not move the incomplete write times of " << caseDir
            << " out of the way (see above)" << exit(FatalError);
    }
}
