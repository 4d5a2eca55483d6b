#include "sph/core/Format.hpp"
#include "sph/io/RunControl.hpp"

#include <cmath>
#include <iostream>

namespace sph::io
{

RunControl RunControl::read(const Dictionary& d, const std::string& programName)
{
    d.allowKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "adjustTimeStep",
                 "safetyFactor", "deltaT", "maxDeltaT", "writeControl", "writeInterval",
                 "logInterval", "writeFormat", "writePrecision", "timePrecision", "minDeltaT",
                 "checkpointControl", "checkpointInterval", "functions"});
    RunControl rc;
    rc.application = d.get<std::string>("application");
    if (rc.application != programName)
        d.fatal("application", "this case is for '" + rc.application + "', not for '" +
                                   programName + "'");
    rc.fileName = d.fileName();
    if (d.found("startFrom") &&
        d.getWord("startFrom", {"startTime", "latestTime"}) == "latestTime")
        rc.startFrom = StartFrom::LatestTime;
    if (d.found("stopAt"))
        d.getWord("stopAt", {"endTime"});
    rc.startTime = d.getOrDefault<double>("startTime", 0.0);
    if (rc.startTime != 0.0)
        d.fatal("startTime", "startTime must be 0: a run starts from its initial state, or continues "
                             "from a checkpoint with 'startFrom latestTime;' or -restart");
    rc.endTime = d.getPositive("endTime");
    rc.adjustTimeStep = d.getOrDefault<bool>("adjustTimeStep", true);
    if (rc.adjustTimeStep)
    {
        if (d.found("safetyFactor")) rc.safetyFactor = d.getInRange("safetyFactor", 1e-6, 2.0);
        if (d.found("deltaT")) rc.deltaT = d.getPositive("deltaT");
        if (d.found("maxDeltaT")) rc.maxDeltaT = d.getPositive("maxDeltaT");
    }
    else
    {
        rc.deltaT = d.getPositive("deltaT");
        if (d.found("safetyFactor"))
            d.fatal("safetyFactor", "safetyFactor only applies with 'adjustTimeStep yes;'");
    }
    const std::string wc = d.found("writeControl")
                               ? d.getWord("writeControl", {"adjustableRunTime", "timeStep"})
                               : "adjustableRunTime";
    rc.writeControl = wc == "timeStep" ? WriteControl::TimeStep : WriteControl::AdjustableRunTime;
    rc.writeInterval = d.getPositive("writeInterval");
    if (rc.writeControl == WriteControl::TimeStep &&
        rc.writeInterval != std::floor(rc.writeInterval))
        d.fatal("writeInterval", "with 'writeControl timeStep;' writeInterval counts steps and "
                                 "must be a whole number");
    if (rc.writeControl == WriteControl::AdjustableRunTime && rc.writeInterval > rc.endTime)
        d.fatal("writeInterval", "writeInterval = " + str(rc.writeInterval) +
                                     " is longer than endTime = " + str(rc.endTime) +
                                     ": nothing but the initial state would be written");
    if (d.found("logInterval"))
    {
        const double li = d.getInRange("logInterval", 1, 1e12);
        if (li != std::floor(li)) d.fatal("logInterval", "logInterval must be a whole number");
        rc.logInterval = static_cast<long>(li);
    }
    if (d.found("minDeltaT"))
    {
        if (!rc.adjustTimeStep)
            d.fatal("minDeltaT", "minDeltaT (the time-step collapse floor) only applies with "
                                 "'adjustTimeStep yes;'");
        rc.minDeltaT = d.getNonNegative("minDeltaT");
        if (rc.minDeltaT >= rc.endTime)
            d.fatal("minDeltaT", "minDeltaT = " + str(rc.minDeltaT) + " is not below endTime = " +
                                     str(rc.endTime));
    }
    const std::string cc =
        d.found("checkpointControl")
            ? d.getWord("checkpointControl", {"runTime", "timeStep", "clockTime"})
            : "runTime";
    rc.checkpointControl = cc == "timeStep"    ? CheckpointControl::TimeStep
                           : cc == "clockTime" ? CheckpointControl::ClockTime
                                               : CheckpointControl::RunTime;
    if (d.found("checkpointInterval"))
    {
        rc.checkpointInterval = d.getNonNegative("checkpointInterval");
        if (rc.checkpointControl == CheckpointControl::TimeStep &&
            rc.checkpointInterval != std::floor(rc.checkpointInterval))
            d.fatal("checkpointInterval", "with 'checkpointControl timeStep;' checkpointInterval "
                                          "counts steps and must be a whole number");
        if (rc.checkpointControl == CheckpointControl::RunTime && rc.checkpointInterval > rc.endTime)
            d.fatal("checkpointInterval", "checkpointInterval = " + str(rc.checkpointInterval) +
                                              " is longer than endTime = " + str(rc.endTime) +
                                              ": only the final checkpoint would be written");
    }
    else if (d.found("checkpointControl"))
        d.fatal("checkpointControl", "checkpointControl is given but checkpointInterval is not");
    // The entries are checked where the run builds them (functionObjects/FunctionObjectTable):
    // the valid types depend on the application.
    if (d.found("functions"))
    {
        if (!d.isDict("functions"))
            d.fatal("functions", "'functions' must be a dictionary of function objects: "
                                 "functions { probe1 { type probes; ... } }");
        rc.functions = std::make_shared<const Dictionary>(d.subDict("functions"));
    }
    return rc;
}

} // namespace sph::io
