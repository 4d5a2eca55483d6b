// PlateTipMonitor: the plate tip's motion, the function object 'plateTip' of
// oscillatingPlateSPH (its default entry 'plateTip': every step and the initial state, in
// <case>/postProcessing/<name>.csv, so plateTip.csv): time, tip displacement and velocity (the
// mean y and v_y over the particles of the last column, x > L - dx) and the tip's mean x. The
// module measures the period from the tip every step whatever this file's schedule, so a case
// may thin the file out or switch it off:
//   functions { plateTip { type plateTip; writeInterval 10; } }   // or: enabled no;
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"

#include <functional>
#include <string>
#include <vector>

namespace sph::modules
{

class PlateTipMonitor : public functionObjects::FunctionObject
{
public:
    // The tip at a step: (y, v_y, x), measured once a step by the module.
    using Tip = std::function<Vec<3>(long step)>;

    static std::vector<std::string> keys() { return {}; }

    // A restart (c.resumeAfter >= 0) keeps the file's rows up to that time (see CsvWriter).
    PlateTipMonitor(const functionObjects::FunctionObjectContext& c, Tip tip)
        : FunctionObject(c),
          csv_(c.caseDir / "postProcessing" / (c.name + ".csv"),
               {"time", "tipDisplacement", "tipVelocity", "tipX"}, c.resumeAfter),
          tip_(std::move(tip))
    {
    }

    std::string summary() const override
    {
        return name() + " (plateTip): tip displacement and velocity, " + schedule().describe() +
               " -> " + csv_.path().string();
    }

protected:
    void write(const functionObjects::RunState& now) override
    {
        const Vec<3> s = tip_(now.step);
        csv_.row({now.time, s[0], s[1], s[2]});
    }

private:
    io::CsvWriter csv_;
    Tip tip_;
};

} // namespace sph::modules
