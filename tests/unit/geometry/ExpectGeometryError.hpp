// expectGeometryError: the check of the geometry tests that a bad geometryDict is refused with
// an error naming the file (geometryDict), the line and the key, and saying 'what'.
#pragma once

#include "sph/core/FatalError.hpp"

#include <boost/test/unit_test.hpp>

#include <functional>
#include <string>

inline void expectError(const std::function<void()>& f, int line, const std::string& key,
                        const std::string& what)
{
    try
    {
        f();
        BOOST_ERROR("no error for: " + what);
    }
    catch (const sph::FatalError& e)
    {
        BOOST_TEST_CONTEXT(e.what())
        {
            BOOST_TEST(e.file().find("geometryDict") != std::string::npos);
            BOOST_TEST(e.line() == line);
            BOOST_TEST(e.key() == key);
            BOOST_TEST(std::string(e.what()).find(what) != std::string::npos);
        }
    }
}
