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
                 "logInterval", "writeFormat", "writePrecision", "timePrecision"});
    RunControl rc;
    rc.application = d.get<std::string>("application");
    if (rc.application != programName)
        d.fatal("application", "this case is for '" + rc.application + "', not for '" +
                                   programName + "'");
    if (d.found("startFrom"))
        d.getWord("startFrom", {"startTime"});
    if (d.found("stopAt"))
        d.getWord("stopAt", {"endTime"});
    rc.startTime = d.getOrDefault<double>("startTime", 0.0);
    if (rc.startTime != 0.0)
        d.fatal("startTime", "only startTime 0 is supported (restarts are not implemented yet)");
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
    return rc;
}

} // namespace sph::io
