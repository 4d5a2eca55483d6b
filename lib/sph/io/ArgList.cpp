#include "sph/io/ArgList.hpp"

#include "sph/core/FatalError.hpp"
#include "sph/core/Version.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sph::io
{

namespace
{
bool restartGiven = false;
bool parallelAllowed = false;
bool dryRunAllowed = false;

// 'text' as a number, or empty (the whole text must be the number).
std::optional<double> number(const std::string& text)
{
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// Output times are written with 12 significant digits (the .pvd): a time given on the command
// line matches one that agrees to 1e-9 relative.
bool sameTime(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

std::string listTimes(const std::vector<double>& times)
{
    std::string s;
    char b[32];
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        if (k == 8 && times.size() > 10)
        {
            s += " ...";
            k = times.size() - 2;
            continue;
        }
        std::snprintf(b, sizeof b, " %.12g", times[k]);
        s += b;
    }
    return s;
}
} // namespace

void ArgList::allowParallel() { parallelAllowed = true; }

void ArgList::allowDryRun() { dryRunAllowed = true; }

bool ArgList::restartOptionGiven() { return restartGiven; }

ArgList::ArgList(int argc, char** argv, std::string application, std::string description)
    : ArgList(argc, argv, std::move(application), std::move(description), [] {
          ArgSpec s;
          s.restartOptions = true;
          return s;
      }())
{
}

ArgList::ArgList(int argc, char** argv, std::string application, std::string description,
                 ArgSpec spec)
    : application_(std::move(application)), description_(std::move(description)),
      spec_(std::move(spec))
{
    const auto needs = [&](int k, const std::string& what) {
        if (k + 1 >= argc)
            throw FatalError("option " + std::string(argv[k]) + " needs " + what + "\n\n" +
                             usage());
        return std::string(argv[k + 1]);
    };
    for (int k = 1; k < argc; ++k)
    {
        const std::string arg = argv[k];
        const bool isOption = arg.size() > 1 && arg[0] == '-' && !number(arg);
        const ArgOption* own = isOption ? declared(arg.substr(1)) : nullptr;
        if (arg == "-help" || arg == "--help" || arg == "-h")
            help_ = true;
        else if (arg == "-version" || arg == "--version")
            version_ = true;
        else if (arg == "-case")
            caseDir_ = needs(k++, "a folder: -case DIR");
        else if (spec_.restartOptions && arg == "-parallel")
        {
            if (!parallelAllowed)
                throw FatalError("option -parallel: " + application_ +
                                 " does not run decomposed yet (the fluid applications, "
                                 "ringCollisionSPH and solidSPH do)");
            parallel_ = true;
        }
        else if (spec_.restartOptions && dryRunAllowed && arg == "-dryRun")
            dryRun_ = true;
        else if (spec_.restartOptions && arg == "-restart")
            restart_ = true;
        else if (spec_.restartOptions && arg == "-restartFrom")
            restartFile_ = needs(k++, "a checkpoint file: -restartFrom FILE");
        else if (spec_.timeSelection && arg == "-latestTime")
            latestTime_ = true;
        else if (spec_.timeSelection && arg == "-time")
            timeList_ = needs(k++, "a list of times: -time '0.1,0.2' or -time '0.1:0.5'");
        else if (own)
        {
            const std::string value =
                own->argument.empty() ? "" : needs(k++, own->argument + ": -" + own->name + " " +
                                                            own->argument);
            given_.emplace_back(own->name, value);
        }
        else if (isOption)
            throw FatalError("unknown option '" + arg + "'\n\n" + usage());
        else
            arguments_.push_back(arg);
    }
    restartGiven = restartGiven || restart_ || !restartFile_.empty();
    if (restart_ && !restartFile_.empty())
        throw FatalError("give either -restart (the newest checkpoint) or -restartFrom FILE, not both");
    if (latestTime_ && !timeList_.empty())
        throw FatalError("give either -time LIST or -latestTime, not both");
    if (help_ || version_) return;
    const int n = static_cast<int>(arguments_.size());
    if (n < spec_.minArguments || (spec_.maxArguments >= 0 && n > spec_.maxArguments))
    {
        const std::string what = n < spec_.minArguments
                                     ? "missing argument"
                                     : "unexpected argument '" + arguments_.back() + "'";
        throw FatalError(what + "\n\n" + usage());
    }
    std::error_code ec;
    if (!std::filesystem::is_directory(caseDir_, ec))
        throw FatalError("case folder '" + caseDir_.string() + "' does not exist");
}

const ArgOption* ArgList::declared(const std::string& name) const
{
    for (const auto& o : spec_.options)
        if (o.name == name) return &o;
    return nullptr;
}

bool ArgList::found(const std::string& name) const { return option(name).has_value(); }

std::optional<std::string> ArgList::option(const std::string& name) const
{
    std::optional<std::string> value;
    for (const auto& [key, v] : given_)
        if (key == name) value = v;  // the last one given counts, as in OpenFOAM
    return value;
}

double ArgList::optionNumber(const std::string& name, double fallback) const
{
    const auto text = option(name);
    if (!text) return fallback;
    const auto v = number(*text);
    if (!v) throw FatalError("option -" + name + ": '" + *text + "' is not a number");
    return *v;
}

std::vector<std::size_t> ArgList::selectTimes(const std::vector<double>& times,
                                              const std::string& source,
                                              bool latestByDefault) const
{
    if (times.empty()) throw FatalError(source, 0, "", "no output times");
    std::vector<std::size_t> all(times.size());
    for (std::size_t k = 0; k < times.size(); ++k) all[k] = k;
    if (latestTime_ || (timeList_.empty() && latestByDefault)) return {times.size() - 1};
    if (timeList_.empty()) return all;

    std::vector<bool> chosen(times.size(), false);
    std::size_t start = 0;
    while (start <= timeList_.size())
    {
        const auto comma = std::min(timeList_.find(',', start), timeList_.size());
        const std::string item = timeList_.substr(start, comma - start);
        start = comma + 1;
        const auto colon = item.find(':');
        const auto bad = [&] {
            return FatalError("option -time: '" + item + "' in '" + timeList_ +
                              "' is not a time or a range a:b, :b, a:");
        };
        if (colon == std::string::npos)
        {
            const auto t = number(item);
            if (!t) throw bad();
            bool hit = false;
            for (std::size_t k = 0; k < times.size(); ++k)
                if (sameTime(times[k], *t)) chosen[k] = hit = true;
            if (!hit)
                throw FatalError(source, 0, "", "no output time " + item + " (-time); the times:" +
                                                    listTimes(times));
        }
        else
        {
            const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
            const auto lo = a.empty() ? std::optional<double>(-HUGE_VAL) : number(a);
            const auto hi = b.empty() ? std::optional<double>(HUGE_VAL) : number(b);
            if (!lo || !hi || (a.empty() && b.empty())) throw bad();
            bool hit = false;
            for (std::size_t k = 0; k < times.size(); ++k)
                if ((times[k] >= *lo || sameTime(times[k], *lo)) &&
                    (times[k] <= *hi || sameTime(times[k], *hi)))
                    chosen[k] = hit = true;
            if (!hit)
                throw FatalError(source, 0, "", "no output time in " + item +
                                                    " (-time); the times:" + listTimes(times));
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < times.size(); ++k)
        if (chosen[k]) out.push_back(k);
    return out;
}

bool ArgList::printedHelpOrVersion() const
{
    if (help_) std::fputs(usage().c_str(), stdout);
    else if (version_) std::printf("%s\n", versionLine().c_str());
    return help_ || version_;
}

std::string ArgList::versionLine() const
{
    return application_ + " (sphSuite " + version() + ")";
}

std::string ArgList::usage() const
{
    std::string s = "Usage: " + application_ + " [OPTIONS]" +
                    (spec_.arguments.empty() ? "" : " " + spec_.arguments) + "    (sphSuite " +
                    version() + ")\n\n" + description_ + "\n\nOptions:\n";
    const auto line = [&s](const std::string& option, const std::string& help) {
        s += "  " + option;
        if (option.size() >= 12) s += "\n" + std::string(14, ' ');
        else s += std::string(12 - option.size(), ' ');
        std::string text = help;
        for (std::size_t at; (at = text.find('\n')) != std::string::npos;)
        {
            s += text.substr(0, at) + "\n" + std::string(14, ' ');
            text = text.substr(at + 1);
        }
        s += text + "\n";
    };
    line("-case DIR", spec_.restartOptions
                          ? "run the case in folder DIR (default: the current folder)"
                          : "the case in folder DIR (default: the current folder)");
    if (spec_.restartOptions)
    {
        line("-restart", "continue from the newest checkpoint in <case>/checkpoints");
        line("-restartFrom FILE", "continue from the checkpoint FILE (e.g. the last good state "
                                  "of a\nblow-up, checkpoints/blowUp_lastGood.h5)");
        if (parallelAllowed)
            line("-parallel", "run decomposed over the processes of mpirun "
                              "(system/decomposeParDict):\nmpirun -np N " + application_ +
                              " -parallel");
        if (dryRunAllowed)
            line("-dryRun", "build the particles, write them (<case>/sphParticles/) and stop");
    }
    if (spec_.timeSelection)
    {
        line("-time LIST", "the output times LIST: '0.5', '0.1,0.2', ranges '0.1:0.5', ':0.5', "
                           "'0.5:'");
        line("-latestTime", "the latest output time only");
    }
    for (const auto& o : spec_.options)
        line("-" + o.name + (o.argument.empty() ? "" : " " + o.argument), o.help);
    line("-version", "print the sphSuite version and exit");
    line("-help", "print this usage and exit");
    return s;
}

} // namespace sph::io
