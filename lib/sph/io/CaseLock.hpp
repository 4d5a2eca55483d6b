// CaseLock: one run at a time per case folder. Two runs of one case would write the same
// .vtp, .pvd, monitor CSVs and checkpoints, interleaved; the second is refused instead, with a
// message naming the first (program, pid, start time).
//
// The lock is the file <case>/sphSuite.lock, holding the running program's pid, name, host and
// start time, and an flock(2) on it held while the run lasts. It is removed when the run ends:
// normally, with a FatalError (the lock's destructor, as the error unwinds), and on SIGINT,
// SIGTERM, SIGHUP or SIGQUIT outside the time loop (a handler removes it; inside the loop those
// end the run with a FatalError, see Checkpointer). A run killed outright (SIGKILL, a crash)
// leaves the file behind but not the flock, which the kernel releases with the process: the
// next run takes such a stale lock over and says whose it was.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace sph::io
{

class CaseLock
{
public:
    static constexpr const char* fileName = "sphSuite.lock";

    // Lock 'caseDir' for 'program'; a FatalError naming the running one if it is locked.
    // Taking over a stale lock is reported on 'log'.
    CaseLock(const std::filesystem::path& caseDir, const std::string& program,
             std::ostream& log);
    ~CaseLock();
    CaseLock(const CaseLock&) = delete;
    CaseLock& operator=(const CaseLock&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    int fd_ = -1;
};

} // namespace sph::io
