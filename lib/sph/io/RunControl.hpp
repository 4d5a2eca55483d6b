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
//   logClockInterval 30;          // [s] wall-clock seconds between progress lines as well
//                                 //   (default 30; 0: by steps and writes only)
//   minDeltaT       1e-6;         // [s] blow-up guard: stop if an adjusted dt falls below it
//                                 //   (default: half the zero-speed stable dt; 0 disables)
//   checkpointControl runTime;    // runTime (default): checkpointInterval in simulated seconds;
//                                 //   timeStep: in steps; clockTime: in wall-clock seconds
//   checkpointInterval 4;         // HDF5 checkpoint every interval (absent or 0: only on
//                                 //   failure); also one at the end of the run
//   startFrom       startTime;    // startTime: from t = 0; latestTime: from the newest
//                                 //   checkpoints/checkpoint_*.h5 if there is one, else from 0
//   stopAt          endTime;      // endTime (default); writeNow: stop after the current step,
//                                 //   writing its .vtp and a checkpoint; noWriteNow: stop
//                                 //   after it without writing. Re-read while the case runs
//                                 //   (the file is looked at once per wall-clock second; only
//                                 //   this entry is), so 'stopAt writeNow;' ends a run cleanly
//   writeFormat     binary;       // the .vtp data: binary (default: VTK's appended raw data)
//                                 //   or ascii (readable numbers)
//   writePrecision  8;            // ascii only: significant digits of the floating-point
//                                 //   numbers, [1, 17] (default: every digit, round trip)
//   (timePrecision is refused: the files are numbered, not named by their time)
//   outputName      damBreak;     // the output's name: <outputName>.pvd and
//                                 //   VTK/<outputName>_NNNNNN.vtp (default: the case folder's
//                                 //   name); letters, digits, '_', '-', '.', '+', not blowUp
//   parallelOutput  pieces;       // -parallel: pieces (default: each process writes its own
//                                 //   particles, VTK/<name>_NNNNNN_<rank>.vtp, and the .pvd
//                                 //   lists the .pvtp naming them) or gathered (one .vtp of the
//                                 //   whole set in the serial order, written by rank 0: the
//                                 //   serial run's file, byte for byte); a serial run writes
//                                 //   .vtp either way
//   writeGhosts     no;           // yes: the .vtp also holds the ghost particles (type 2) of a
//                                 //   ghost-particle wall, rebuilt from the state written;
//                                 //   refused where the case has no ghost particles
//   functions       { ... }       // function objects run beside the time loop (probes,
//                                 //   fieldMinMax, the monitors): see
//                                 //   functionObjects/FunctionObject.hpp
// Command line: -restart is 'startFrom latestTime' that insists on a checkpoint;
// -restartFrom FILE continues from that checkpoint file.
#pragma once

#include "sph/io/Dictionary.hpp"

#include <chrono>
#include <memory>
#include <ostream>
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
    double logClockInterval = 30.0;  // wall-clock seconds; 0: none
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

    enum class StopAt
    {
        EndTime,
        WriteNow,
        NoWriteNow
    };
    StopAt stopAt = StopAt::EndTime;
    // The entry's word: endTime, writeNow, noWriteNow.
    static const char* stopAtWord(StopAt s);
    // 'stopAt' of a controlDict (endTime when absent); FatalError for another word.
    static StopAt readStopAt(const Dictionary& controlDict);

    bool asciiOutput = false;  // writeFormat ascii
    std::string outputName;    // outputName; empty: the case folder's name
    bool writeGhosts = false;  // writeGhosts yes
    bool gatheredOutput = false;  // parallelOutput gathered
    int writePrecision = 0;    // ascii: significant digits; 0 = all (round trip)
    bool restartRequired = false;  // -restart: a checkpoint must exist
    std::string restartFile;        // -restartFrom FILE
    std::string fileName;           // the controlDict read (for messages)
    // The 'functions' sub-dictionary, null without one.
    std::shared_ptr<const Dictionary> functions;

    static RunControl read(const Dictionary& controlDict, const std::string& programName);

    // The name of the output files: outputName, or else 'caseName' (the case folder's).
    std::string outputNameOr(const std::string& caseName) const
    {
        return outputName.empty() ? caseName : outputName;
    }
    // Refuse an entry that read well but does not fit the case (known only once the scene is
    // built, e.g. writeGhosts without ghost particles): a FatalError naming fileName, the
    // entry's line and the key.
    [[noreturn]] void refuse(const std::string& key, const std::string& why) const;
};

// 'stopAt' of a running case's controlDict: poll() after every step returns its current value,
// re-reading the file when it has changed, at most once per 'interval' of wall-clock time (a
// stat() a second; the dictionary is parsed only after an edit). A changed file with an invalid
// stopAt, or one that no longer parses, is a FatalError naming file, line and key (when it is
// so at two looks in a row: an editor may be half-way through writing it). Edits of
// the other entries are noted in 'log' once per change: they apply at the next start.
class StopAtWatch
{
public:
    using Clock = std::chrono::steady_clock;

    StopAtWatch(const RunControl& control, std::ostream& log,
                Clock::duration interval = std::chrono::seconds(1));
    RunControl::StopAt poll(Clock::time_point now = Clock::now());

private:
    bool fileChanged();

    std::string file_;
    std::ostream& log_;
    RunControl::StopAt value_;
    Clock::duration interval_;
    Clock::time_point lastLook_;
    struct FileStamp
    {
        long long inode = -1, modified = 0, changed = 0, size = -1;  // times in ns
        bool operator==(const FileStamp& o) const
        {
            return inode == o.inode && modified == o.modified && changed == o.changed &&
                   size == o.size;
        }
    } stamp_;  // the file when last read
    bool retry_ = false;  // the last look found the file unreadable
};

} // namespace sph::io
