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
//   minDeltaT       1e-6;         // [s] blow-up guard: stop if an adjusted dt falls below it
//                                 //   (default: half the zero-speed stable dt; 0 disables)
//   checkpointControl runTime;    // runTime (default): checkpointInterval in simulated seconds;
//                                 //   timeStep: in steps; clockTime: in wall-clock seconds
//   checkpointInterval 4;         // HDF5 checkpoint every interval (absent or 0: only on
//                                 //   failure); also one at the end of the run
//   startFrom       startTime;    // startTime: from t = 0; latestTime: from the newest
//                                 //   checkpoints/checkpoint_*.h5 if there is one, else from 0
//   functions       { ... }       // function objects run beside the time loop (probes,
//                                 //   fieldMinMax, the monitors): see
//                                 //   functionObjects/FunctionObject.hpp
// Command line: -restart is 'startFrom latestTime' that insists on a checkpoint;
// -restartFrom FILE continues from that checkpoint file.
#pragma once

#include "sph/io/Dictionary.hpp"

#include <memory>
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
    double minDeltaT = -1.0;  // < 0: the default (half the zero-speed stable dt); 0: off

    enum class CheckpointControl
    {
        RunTime,
        TimeStep,
        ClockTime
    };
    CheckpointControl checkpointControl = CheckpointControl::RunTime;
    double checkpointInterval = 0.0;  // 0: no periodic checkpoints

    enum class StartFrom
    {
        StartTime,
        LatestTime
    };
    StartFrom startFrom = StartFrom::StartTime;
    bool restartRequired = false;  // -restart: a checkpoint must exist
    std::string restartFile;        // -restartFrom FILE
    std::string fileName;           // the controlDict read (for messages)
    // The 'functions' sub-dictionary, null without one.
    std::shared_ptr<const Dictionary> functions;

    static RunControl read(const Dictionary& controlDict, const std::string& programName);
};

} // namespace sph::io
