#include "sph/core/FatalError.hpp"
#include "sph/core/Format.hpp"
#include "sph/io/RunControl.hpp"

#include <cmath>
#include <iostream>
#include <sys/stat.h>

namespace sph::io
{

RunControl RunControl::read(const Dictionary& d, const std::string& programName)
{
    d.allowKeys({"application", "startFrom", "startTime", "stopAt", "endTime", "adjustTimeStep",
                 "safetyFactor", "deltaT", "maxDeltaT", "writeControl", "writeInterval",
                 "logInterval", "logClockInterval", "writeFormat", "writePrecision",
                 "timePrecision", "minDeltaT", "checkpointControl", "checkpointInterval",
                 "outputName", "writeGhosts", "parallelOutput", "functions"});
    RunControl rc;
    rc.application = d.get<std::string>("application");
    if (rc.application != programName)
        d.fatal("application", "this case is for '" + rc.application + "', not for '" +
                                   programName + "'");
    rc.fileName = d.fileName();
    if (d.found("startFrom") &&
        d.getWord("startFrom", {"startTime", "latestTime"}) == "latestTime")
        rc.startFrom = StartFrom::LatestTime;
    rc.stopAt = readStopAt(d);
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
    if (d.found("logClockInterval"))
        rc.logClockInterval = d.getInRange("logClockInterval", 0.0, 1e9);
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
    if (d.found("writeFormat"))
        rc.asciiOutput = d.getWord("writeFormat", {"binary", "ascii"}) == "ascii";
    if (d.found("writePrecision"))
    {
        if (!rc.asciiOutput)
            d.fatal("writePrecision", "writePrecision (significant digits of the numbers) only "
                                      "applies with 'writeFormat ascii;': binary output keeps "
                                      "every digit");
        const double digits = d.getInRange("writePrecision", 1, 17);
        if (digits != std::floor(digits))
            d.fatal("writePrecision", "writePrecision must be a whole number of digits");
        rc.writePrecision = static_cast<int>(digits);
    }
    if (d.found("timePrecision"))
        d.fatal("timePrecision", "timePrecision is not a sphSuite entry: the output files are "
                                 "numbered (VTK/<case>_NNNNNN.vtp), not named by their time, and "
                                 "the .pvd gives each time to 12 significant digits; remove it");
    if (d.found("outputName"))
    {
        rc.outputName = d.get<std::string>("outputName");
        const bool allowed = !rc.outputName.empty() && rc.outputName.size() <= 100 &&
                             rc.outputName[0] != '.' && rc.outputName[0] != '-' &&
                             rc.outputName.find_first_not_of(
                                 "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                 "0123456789_-.+") == std::string::npos;
        if (!allowed)
            d.fatal("outputName", "outputName '" + rc.outputName + "' is not a file name: "
                                  "letters, digits and _ - . + only (no folder, no space, not "
                                  "starting with '.' or '-'), at most 100 characters");
        if (rc.outputName == "blowUp")
            d.fatal("outputName", "outputName 'blowUp' is the blow-up guard's dump "
                                  "(blowUp.pvd); choose another name");
    }
    rc.writeGhosts = d.getOrDefault<bool>("writeGhosts", false);
    if (d.found("parallelOutput"))
        rc.gatheredOutput = d.getWord("parallelOutput", {"pieces", "gathered"}) == "gathered";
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

void RunControl::refuse(const std::string& key, const std::string& why) const
{
    if (fileName.empty()) throw FatalError("controlDict, key '" + key + "': " + why);
    Dictionary::fromFile(fileName).fatal(key, why);
}

const char* RunControl::stopAtWord(StopAt s)
{
    switch (s)
    {
    case StopAt::WriteNow: return "writeNow";
    case StopAt::NoWriteNow: return "noWriteNow";
    default: return "endTime";
    }
}

RunControl::StopAt RunControl::readStopAt(const Dictionary& d)
{
    if (!d.found("stopAt")) return StopAt::EndTime;
    const std::string w = d.getWord("stopAt", {"endTime", "writeNow", "noWriteNow"});
    return w == "writeNow" ? StopAt::WriteNow : w == "noWriteNow" ? StopAt::NoWriteNow
                                                                  : StopAt::EndTime;
}

StopAtWatch::StopAtWatch(const RunControl& control, std::ostream& log, Clock::duration interval)
    : file_(control.fileName), log_(log), value_(control.stopAt), interval_(interval),
      lastLook_(Clock::now())
{
    fileChanged();  // the file as it is now is the one read
}

bool StopAtWatch::fileChanged()
{
    struct stat st{};
    if (file_.empty() || ::stat(file_.c_str(), &st) != 0) return false;  // mid-rename: later
    // An edit in place changes the times (which may tick coarsely) and mostly the size; sed -i
    // and most editors write a new file: another inode.
    const FileStamp stamp{static_cast<long long>(st.st_ino),
                          st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec,
                          st.st_ctim.tv_sec * 1000000000LL + st.st_ctim.tv_nsec,
                          static_cast<long long>(st.st_size)};
    if (stamp == stamp_) return false;
    stamp_ = stamp;
    return true;
}

RunControl::StopAt StopAtWatch::poll(Clock::time_point now)
{
    if (now - lastLook_ < interval_) return value_;
    lastLook_ = now;
    if (!fileChanged() && !retry_) return value_;
    RunControl::StopAt read;
    try
    {
        read = RunControl::readStopAt(Dictionary::fromFile(file_));
    }
    catch (const FatalError&)
    {
        // An editor may be half-way through writing the file: look again a second later.
        if (retry_) throw;
        retry_ = true;
        return value_;
    }
    retry_ = false;
    if (read != value_)
        log_ << file_ << " changed: stopAt " << RunControl::stopAtWord(read) << "\n";
    else
        log_ << file_ << " changed: while the case runs only stopAt is re-read (still "
             << RunControl::stopAtWord(read) << "); the other entries apply when it starts "
             << "again (-restart)\n";
    value_ = read;
    return value_;
}

} // namespace sph::io
