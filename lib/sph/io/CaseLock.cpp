#include "sph/io/CaseLock.hpp"

#include "sph/core/FatalError.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace sph::io
{

namespace fs = std::filesystem;

namespace
{
// The lock file of this process, for the signal handler (one lock per process).
char lockPathForSignal[4096] = {0};

extern "C" void removeLockAndDie(int sig)
{
    if (lockPathForSignal[0] != '\0') ::unlink(lockPathForSignal);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

const int lockSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

std::string readAll(int fd)
{
    std::string text;
    char buffer[512];
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) text.append(buffer, n);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
    return text;
}

// "couetteSPH (pid 1234, host h, started 2026-12-21 23:50:01 UTC)" from the file's line
// "1234 couetteSPH h 2026-12-21 23:50:01 UTC"; the raw text if it is not of that form.
std::string describeHolder(const std::string& content)
{
    const auto a = content.find(' ');
    const auto b = a == std::string::npos ? a : content.find(' ', a + 1);
    const auto c = b == std::string::npos ? b : content.find(' ', b + 1);
    if (c == std::string::npos) return "'" + content + "'";
    return content.substr(a + 1, b - a - 1) + " (pid " + content.substr(0, a) + ", host " +
           content.substr(b + 1, c - b - 1) + ", started " + content.substr(c + 1) + ")";
}

std::string now()
{
    const std::time_t t = std::time(nullptr);
    std::tm utc{};
    ::gmtime_r(&t, &utc);
    char b[64];
    std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return b;
}

std::string hostName()
{
    char b[256] = {0};
    if (::gethostname(b, sizeof b - 1) != 0 || b[0] == '\0') return "unknown";
    return b;
}
} // namespace

CaseLock::CaseLock(const fs::path& caseDir, const std::string& program, std::ostream& log)
    : path_(fs::absolute(caseDir).lexically_normal() / fileName)
{
    // A run that removes its lock between our open() and flock() leaves us holding an unlinked
    // file: then try again on the path's new file.
    for (int attempt = 0; attempt < 20 && fd_ < 0; ++attempt)
    {
        const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        if (fd < 0)
            throw FatalError("cannot create the lock file " + path_.string() + ": " +
                             std::strerror(errno));
        if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
            const int err = errno;
            const std::string holder = readAll(fd);
            ::close(fd);
            if (err != EWOULDBLOCK)
                throw FatalError("cannot lock " + path_.string() + ": " + std::strerror(err));
            throw FatalError(
                "the case " + path_.parent_path().string() + " is being run by " +
                describeHolder(holder) + ": a second run of the same case is refused (the two "
                "would write the same output files).\n    Wait for that run to end or stop it, "
                "or run a copy of the case. Lock file: " + path_.string());
        }
        struct stat held{}, named{};
        if (::fstat(fd, &held) != 0 || ::stat(path_.c_str(), &named) != 0 ||
            held.st_ino != named.st_ino || held.st_dev != named.st_dev)
        {
            ::close(fd);
            continue;
        }
        const std::string stale = readAll(fd);
        if (!stale.empty())
            log << "--> sphSuite Warning: taking over the lock " << path_.string() << " of "
                << describeHolder(stale)
                << ", which ended without removing it (killed or crashed)\n";
        const std::string line = std::to_string(static_cast<long>(::getpid())) + " " + program +
                                 " " + hostName() + " " + now() + "\n";
        if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) !=
                                           static_cast<ssize_t>(line.size()))
        {
            ::close(fd);
            throw FatalError("cannot write the lock file " + path_.string() + ": " +
                             std::strerror(errno));
        }
        fd_ = fd;
    }
    if (fd_ < 0) throw FatalError("cannot lock " + path_.string() + ": it keeps changing");
    const std::string p = path_.string();
    if (p.size() < sizeof lockPathForSignal)
    {
        std::memcpy(lockPathForSignal, p.c_str(), p.size() + 1);
        for (int sig : lockSignals)
        {
            struct sigaction old{};
            ::sigaction(sig, nullptr, &old);
            if (old.sa_handler == SIG_DFL) std::signal(sig, removeLockAndDie);
        }
    }
}

CaseLock::~CaseLock()
{
    for (int sig : lockSignals)
    {
        struct sigaction old{};
        ::sigaction(sig, nullptr, &old);
        if (old.sa_handler == removeLockAndDie) std::signal(sig, SIG_DFL);
    }
    lockPathForSignal[0] = '\0';
    struct stat held{}, named{};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev)
        ::unlink(path_.c_str());
    ::close(fd_);
}

} // namespace sph::io
