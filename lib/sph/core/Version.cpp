#include "sph/core/Version.hpp"

#ifndef SPH_SUITE_VERSION
#error "SPH_SUITE_VERSION is set by lib/CMakeLists.txt from the project's VERSION"
#endif

namespace sph
{

const char* version() { return SPH_SUITE_VERSION; }

} // namespace sph
