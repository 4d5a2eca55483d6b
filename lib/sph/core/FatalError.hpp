// FatalError: the one exception type for user-facing errors (bad input, impossible values,
// a simulation that blew up). It carries where the problem is (file, line, key) so that the
// message a user sees points at the exact place to fix, as OpenFOAM's FatalIOError does.
// Applications catch it in main(), print what() and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace sph
{

class FatalError : public std::runtime_error
{
public:
    // A plain error that is not tied to an input file (for example a blow-up diagnosis).
    explicit FatalError(const std::string& message);

    // An input error: file name, 1-based line (0 when unknown), key ("" when none).
    FatalError(const std::string& file, int line, const std::string& key,
               const std::string& message);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }
    // The message without the location header.
    const std::string& reason() const { return reason_; }

private:
    std::string file_;
    int line_ = 0;
    std::string key_;
    std::string reason_;
};

} // namespace sph
