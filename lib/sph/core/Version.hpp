// The sphSuite version: CMake's project(VERSION), compiled into the library (Version.cpp), so
// that every program and an application built against an installed sphSuite report the
// version of the library they run with ('-version', the log's banner).
#pragma once

namespace sph
{

const char* version();

} // namespace sph
