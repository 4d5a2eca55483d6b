// RunControl: system/controlDict, the run's time control, in OpenFOAM's words.
//
// Usage (system/controlDict):
//   application     couetteSPH;   // checked against the program that reads it
//   startTime       0;
//   endTime         16;           // [s] > startTime
//   adjustTimeStep  yes;          // yes: dt from the stability limits x safetyFactor
//   safetyFactor    1;            // (0, 2]; 1 = the published limits (Morris et al. 1997)
//   deltaT          1e-3;         // [s] required when adjustTimeStep is no; else optional cap
//   maxDeltaT       1e-2;         // [s] optional upper bound on an adjusted dt
//   writeControl    adjustableRunTime;  // or timeStep
//   writeInterval   1;            // [s] (adjustableRunTime: dt is shortened to hit it) or steps
//   logInterval     200;          // steps between progress lines (default 100)
#pragma once

#include "sph/io/Dictionary.hpp"

#include <string>

namespace sph::io
{

struct RunControl
{
    enum class WriteControl
    {
        AdjustableRunTime,
        TimeStep
    };

    std::string application;
    double startTime = 0.0;
    double endTime = 0.0;
    bool adjustTimeStep = true;
    double safetyFactor = 1.0;
    double deltaT = 0.0;     // 0 when not given
    double maxDeltaT = 0.0;  // 0 when not given
    WriteControl writeControl = WriteControl::AdjustableRunTime;
    double writeInterval = 0.0;
    long logInterval = 100;

    static RunControl read(const Dictionary& controlDict, const std::string& programName);
};

} // namespace sph::io
