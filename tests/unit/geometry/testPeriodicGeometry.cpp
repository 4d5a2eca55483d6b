// geometryDict's origin, periodic axes, staggered walls and wall distances (lib/sph/geometry):
// the default origin leaves the particles as they were, an origin puts the first layer dx/2
// inside a face that is off the zero-anchored lattice; a periodic axis clips the regions to one
// period and refuses a period that is not a whole multiple of dx, a region cut by a periodic
// face and a wall that ends at one; staggered walls continue the fluid's lattice with their
// first row dx/2 behind the surface; the wall distances of the particles and of a point.
#define BOOST_TEST_MODULE testPeriodicGeometry
#include <boost/test/unit_test.hpp>

#include "ExpectGeometryError.hpp"
#include "sph/geometry/GeometryDict.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

using namespace sph;
using geometry::GeometryDict;

namespace
{

GeometryDict read(const std::string& text)
{
    return GeometryDict(io::Dictionary::fromString(text, "geometryDict"), ".");
}


// A duct along x of side 1 (dx 0.1), its period given, its walls' x range given.
std::string duct(const std::string& period, const std::string& wallX, bool staggered)
{
    return "dimensions 3;\ndx 0.1;\nperiodic { x " + period + "; }\nregions\n{\n"
           "water { type fluid; box { min (0 0 0); max (0.6 1 1); } }\n"
           "duct { type wall; layers 3;" + (staggered ? " staggered yes;" : "") +
           "\n subtract { outside { box { min (" + wallX + " -0.3 -0.3); max (1.6 1.3 1.3); } }"
           "\n inside { box { min (" + wallX + " 0 0); max (1.6 1 1); } } } }\n}\n";
}

} // namespace

BOOST_AUTO_TEST_CASE(origin_default_is_zero_and_an_origin_moves_the_lattice)
{
    const std::string regions = "regions { a { type fluid; rectangle { min (0.13 0); max (0.53 "
                                "0.2); } } }\n";
    const auto plain = read("dimensions 2;\ndx 0.1;\n" + regions).generate<2>();
    const auto zero = read("dimensions 2;\ndx 0.1;\norigin (0 0);\n" + regions).generate<2>();
    BOOST_TEST(plain.x == zero.x);
    // anchored at 0 the first column is at 0.15, 0.02 inside the face x = 0.13 (not dx/2)
    BOOST_TEST(std::abs(plain.x.front()[0] - 0.15) < 1e-12);
    const auto moved = read("dimensions 2;\ndx 0.1;\norigin (0.03 0);\n" + regions).generate<2>();
    BOOST_TEST(moved.size() == 8u);  // 4 x 2 cells of the 0.4 x 0.2 box
    BOOST_TEST(std::abs(moved.x.front()[0] - 0.18) < 1e-12);
    BOOST_TEST(std::abs(moved.x.back()[0] - 0.48) < 1e-12);
}

BOOST_AUTO_TEST_CASE(periodic_duct_clips_to_one_period)
{
    const auto g = read(duct("(0 0.6)", "-1", false));
    BOOST_TEST(g.periodicAxes().size() == 1u);
    const auto p = g.generate<3>();
    std::size_t fluid = 0;
    for (std::size_t n = 0; n < p.size(); ++n)
    {
        BOOST_TEST(p.x[n][0] >= -1e-12);
        BOOST_TEST(p.x[n][0] < 0.6 - 1e-12);
        fluid += p.type[n] == ParticleType::Fluid;
    }
    BOOST_TEST(fluid == 6u * 10 * 10);
    // nodes wall: an interface layer on the surface (depth 0), layers at dx, 2 dx, 3 dx
    const double maxDepth = *std::max_element(p.wallDepth.begin(), p.wallDepth.end());
    BOOST_TEST(std::abs(maxDepth - 0.3) < 1e-9);
}

BOOST_AUTO_TEST_CASE(staggered_walls_continue_the_fluid_lattice)
{
    const auto p = read(duct("(0 0.6)", "-1", true)).generate<3>();
    double minDepth = 1e9;
    std::size_t walls = 0;
    for (std::size_t n = 0; n < p.size(); ++n)
    {
        if (p.type[n] == ParticleType::Fluid) continue;
        BOOST_TEST((p.type[n] == ParticleType::Wall));  // no interface layer
        minDepth = std::min(minDepth, p.wallDepth[n]);
        ++walls;
        // on the cell centres (i + 1/2) dx
        for (int k = 0; k < 3; ++k)
        {
            const double c = p.x[n][k] / 0.1 - 0.5;
            BOOST_TEST(std::abs(c - std::round(c)) < 1e-9);
        }
    }
    BOOST_TEST(std::abs(minDepth - 0.05) < 1e-12);
    // per section: 3 rows of 10 on each side, and 8 of the 9 corner points within 3 dx
    BOOST_TEST(walls == 6u * (4 * 3 * 10 + 4 * 8));
}

BOOST_AUTO_TEST_CASE(wall_distance_of_a_point_in_the_duct)
{
    const auto g = read(duct("(0 0.6)", "-1", true));
    const auto distance = g.wallDistance<3>(nullptr);
    BOOST_TEST(static_cast<bool>(distance));
    BOOST_TEST(std::abs(distance(Vec<3>(0.05, 0.05, 0.5)) - 0.05) < 1e-12);
    BOOST_TEST(std::abs(distance(Vec<3>(0.3, 0.5, 0.3)) - 0.3) < 1e-12);
    BOOST_TEST(std::abs(distance(Vec<3>(0.0, 0.5, 0.5)) - 0.5) < 1e-12);  // not the face x = 0
}

BOOST_AUTO_TEST_CASE(bad_periodic_input_named)
{
    // line 3 is 'periodic { x ...; }'
    expectError([] { read(duct("(0 0.65)", "-1", false)).generate<3>(); }, 3, "x",
                "not a whole multiple of dx");
    expectError([] { read(duct("(0.6 0)", "-1", false)).generate<3>(); }, 3, "x",
                "upper > lower");
    expectError([] { read("dimensions 2;\ndx 0.1;\nperiodic { z (0 1); }\nregions { a { type "
                          "fluid; rectangle { min (0 0); max (1 1); } } }\n"); },
                3, "z", "unknown");
    // the walls end at the face x = 0 (their boxes start there): refused
    expectError([] { read(duct("(0 0.6)", "0", false)).generate<3>(); }, 7, "duct",
                "does not continue across it");
    // a wall block sticking out through the face x = 0.6, nothing at x = 0: cut by the face
    expectError([] { read("dimensions 3;\ndx 0.1;\nperiodic { x (0 0.6); }\nregions\n{\n"
                          "block { type wall; box { min (0.4 0 0); max (0.8 0.3 0.3); } }\n}\n")
                         .generate<3>(); },
                6, "block", "crosses a periodic face");
    // a fluid region sticking out the same way
    expectError([] { read("dimensions 3;\ndx 0.1;\nperiodic { x (0 0.6); }\nregions\n{\n"
                          "water { type fluid; box { min (0.2 0 0); max (0.8 0.3 0.3); } }\n}\n")
                         .generate<3>(); },
                6, "water", "crosses a periodic face");
    expectError([] { read("dimensions 2;\ndx 0.1;\nregions { a { type fluid; staggered yes;\n"
                          "rectangle { min (0 0); max (1 1); } } }\n").generate<2>(); },
                3, "staggered", "wall region's key");
}
