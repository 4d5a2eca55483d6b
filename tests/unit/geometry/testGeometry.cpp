// geometryDict (lib/sph/geometry): the primitives' particle volumes against their exact volumes
// at two spacings, within the lattice bound |N dx^D - V| <= S sqrt(D)/2 dx (only cells cut by the
// surface S can be miscounted); STL surfaces (a cube and a sphere written here) filled as the
// primitives are; open, inconsistently oriented and inverted STL refused; every bad input named
// by file, line and key; the dam-break tutorial's particles rebuilt from a geometryDict.
#define BOOST_TEST_MODULE testGeometry
#include <boost/test/unit_test.hpp>

#include "modules/damBreak/DamBreakParameters.hpp"
#include "ExpectGeometryError.hpp"
#include "sph/geometry/GeometryDict.hpp"
#include "sph/geometry/StlSurface.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstdint>
#include <tuple>

namespace fs = std::filesystem;
using namespace sph;
using geometry::GeometryDict;

namespace
{

geometry::GeneratedParticles<2> make2(const std::string& text, const fs::path& dir = ".")
{
    return GeometryDict(io::Dictionary::fromString(text, "geometryDict"), dir).generate<2>();
}
geometry::GeneratedParticles<3> make3(const std::string& text, const fs::path& dir = ".")
{
    return GeometryDict(io::Dictionary::fromString(text, "geometryDict"), dir).generate<3>();
}

std::string dict(int dims, double dx, const std::string& regions)
{
    return "dimensions " + std::to_string(dims) + ";\ndx " + std::to_string(dx) +
           ";\nregions\n{\n" + regions + "\n}\n";
}

// N dx^D against V, within the lattice bound; returns the relative error.
template <int Dim>
double volumeError(const geometry::GeneratedParticles<Dim>& g, double exact, double surface)
{
    const double filled = double(g.size()) * std::pow(g.dx, Dim);
    const double bound = surface * std::sqrt(double(Dim)) / 2 * g.dx;
    BOOST_TEST(std::abs(filled - exact) <= bound);
    return std::abs(filled - exact) / exact;
}

using Triangle = std::array<Vec<3>, 3>;

void writeStl(const fs::path& file, const std::vector<Triangle>& tris)
{
    std::ofstream out(file);
    out << "solid test\n";
    char line[200];
    for (const auto& t : tris)
    {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (const auto& v : t)
        {
            std::snprintf(line, sizeof line, "   vertex %.17g %.17g %.17g\n", v[0], v[1], v[2]);
            out << line;
        }
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid test\n";
}

// The binary format: 80-byte header, a 32-bit count, per triangle 12 floats and 2 spare bytes.
void writeBinaryStl(const fs::path& file, const std::vector<Triangle>& tris)
{
    std::ofstream out(file, std::ios::binary);
    const std::string header(80, ' ');
    out.write(header.data(), 80);
    const std::uint32_t n = tris.size();
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris)
    {
        float f[12] = {0, 0, 0};
        for (int v = 0; v < 3; ++v)
            for (int k = 0; k < 3; ++k) f[3 + 3 * v + k] = float(t[v][k]);
        out.write(reinterpret_cast<const char*>(f), sizeof f);
        out.write("\0\0", 2);
    }
}

// Outward: each triangle's normal points away from 'centre'.
std::vector<Triangle> outward(std::vector<Triangle> tris, const Vec<3>& centre)
{
    for (auto& t : tris)
    {
        const Vec<3> n = (t[1] - t[0]).cross(t[2] - t[0]);
        if (n.dot((t[0] + t[1] + t[2]) / 3 - centre) < 0) std::swap(t[1], t[2]);
    }
    return tris;
}

std::vector<Triangle> cube(const Vec<3>& lo, const Vec<3>& hi)
{
    std::vector<Triangle> tris;
    auto corner = [&](int i, int j, int k) {
        return Vec<3>(i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]);
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
        {
            std::array<Vec<3>, 4> q;
            for (int c = 0; c < 4; ++c)
            {
                int ijk[3];
                ijk[axis] = side;
                ijk[(axis + 1) % 3] = c == 1 || c == 2;
                ijk[(axis + 2) % 3] = c >= 2;
                q[c] = corner(ijk[0], ijk[1], ijk[2]);
            }
            tris.push_back({q[0], q[1], q[2]});
            tris.push_back({q[0], q[2], q[3]});
        }
    return outward(tris, (lo + hi) / 2);
}

// A UV sphere: nLat bands, nLon segments, vertices on the sphere.
std::vector<Triangle> uvSphere(const Vec<3>& c, double r, int nLat, int nLon)
{
    auto vertex = [&](int i, int j) {
        const double th = M_PI * i / nLat, ph = 2 * M_PI * (j % nLon) / nLon;
        if (i == 0) return Vec<3>(c + Vec<3>(0, 0, r));
        if (i == nLat) return Vec<3>(c - Vec<3>(0, 0, r));
        return Vec<3>(c + r * Vec<3>(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                     std::cos(th)));
    };
    std::vector<Triangle> tris;
    for (int i = 0; i < nLat; ++i)
        for (int j = 0; j < nLon; ++j)
        {
            if (i > 0) tris.push_back({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)});
            if (i < nLat - 1)
                tris.push_back({vertex(i, j + 1), vertex(i + 1, j), vertex(i + 1, j + 1)});
        }
    return outward(tris, c);
}

fs::path scratch()
{
    const fs::path dir =
        fs::temp_directory_path() / ("sphGeometryTest" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

// Positions as sorted tuples (for comparing particle sets made in different orders).
template <int Dim>
std::vector<std::tuple<double, double, double, int>> sorted(const std::vector<Vec<Dim>>& x,
                                                            const std::vector<int>& type)
{
    std::vector<std::tuple<double, double, double, int>> s;
    for (std::size_t i = 0; i < x.size(); ++i)
        s.emplace_back(x[i][0], x[i][1], Dim == 3 ? x[i][Dim - 1] : 0.0, type[i]);
    std::sort(s.begin(), s.end());
    return s;
}

template <int Dim>
std::vector<int> types(const geometry::GeneratedParticles<Dim>& g)
{
    std::vector<int> t;
    for (auto p : g.type) t.push_back(int(p));
    return t;
}


} // namespace

BOOST_AUTO_TEST_CASE(primitiveVolumesWithinLatticeBound)
{
    const double r = 0.3;
    std::vector<double> err2, err3, errCyl;
    for (double dx : {0.02, 0.01})
    {
        err2.push_back(volumeError(make2(dict(2, dx,
                                              "c { type fluid; circle { centre (0.013 0.021); "
                                              "radius 0.3; } }")),
                                   M_PI * r * r, 2 * M_PI * r));
        err3.push_back(volumeError(make3(dict(3, dx, "s { type fluid; sphere { centre (0.013 0.021 "
                                                     "0.007); radius 0.3; } }")),
                                   4.0 / 3 * M_PI * r * r * r, 4 * M_PI * r * r));
        errCyl.push_back(volumeError(make3(dict(3, dx, "c { type solid; cylinder { point1 (0 0 0); "
                                                       "point2 (0.3 0.2 0.1); radius 0.15; } }")),
                                     M_PI * 0.15 * 0.15 * std::sqrt(0.14),
                                     2 * M_PI * 0.15 * (0.15 + std::sqrt(0.14))));
    }
    std::printf("relative volume error at dx 0.02, 0.01: circle %.2e %.2e, sphere %.2e %.2e, "
                "cylinder %.2e %.2e\n", err2[0], err2[1], err3[0], err3[1], errCyl[0], errCyl[1]);

    // Boxes and polygons whose sides are whole multiples of dx hold exactly area / dx^2.
    BOOST_TEST(make2(dict(2, 0.125, "b { type fluid; rectangle { min (-0.5 0); max (1 0.5); } }"))
                   .size() == 12u * 4u);
    BOOST_TEST(make3(dict(3, 0.125, "b { type fluid; box { min (0 0 0); max (1 0.5 0.25); } }"))
                   .size() == 8u * 4u * 2u);
    // A right triangle with legs 1: on the centres (i+1/2) dx none lies on the hypotenuse.
    const auto tri =
        make2(dict(2, 0.125, "t { type fluid; polygon { points ((0 0) (1 0) (0 1)); } }"));
    BOOST_TEST(tri.size() == 8u * 7u / 2u);
    // union and subtract: a ring as a big minus a small circle, and a union of two overlapping squares.
    const auto ring = make2(dict(2, 0.01, "r { type fluid; subtract { a { circle { centre (0 0); "
                                          "radius 0.3; } } b { circle { centre (0 0); radius 0.2; "
                                          "} } } }"));
    volumeError(ring, M_PI * (0.09 - 0.04), 2 * M_PI * 0.5);
    const auto two = make2(dict(2, 0.125,
                                "u { type fluid; union { a { rectangle { min (0 0); max "
                                "(1 1); } } b { rectangle { min (0.5 0.5); max (1.5 1.5); } "
                                "} } }"));
    BOOST_TEST(two.size() == 64u + 64u - 16u);
}

BOOST_AUTO_TEST_CASE(wallLayersAndInterface)
{
    // A square cavity 1 x 1 (dx 0.125) with walls 3 dx thick: interface nodes on the 4 faces
    // (4 * 8 = 32 nodes), the whole solid without 'layers' (square corners), rounded with it.
    const std::string walls =
        "w { type wall; subtract { out { rectangle { min (-0.375 -0.375); "
        "max (1.375 1.375); } } in { rectangle { min (0 0); max (1 1); } } } ";
    const auto full = make2(dict(2, 0.125, walls + "} "));
    BOOST_TEST(full.size() == 15u * 15u - 7u * 7u);
    const auto nInterface = std::count(full.type.begin(), full.type.end(),
                                       ParticleType::WallInterface);
    BOOST_TEST(nInterface == 32);
    // layers 2: particles within 2 dx of the inner faces, Euclidean (corner nodes at (-1,-2),
    // (-2,-1) and (-2,-2) dx from a corner are farther): 13^2 - 7^2 - 4 corners x 3.
    const auto two = make2(dict(2, 0.125, walls + "layers 2; } "));
    BOOST_TEST(two.size() == 13u * 13u - 7u * 7u - 12u);
}

BOOST_AUTO_TEST_CASE(stlCubeAndSphereFillAsThePrimitives)
{
    const fs::path dir = scratch();
    const double dx = 1.0 / 32;  // binary fractions: exact in the STL's single precision
    writeStl(dir / "cube.stl", cube(Vec<3>(0.25, 0.25, 0.25), Vec<3>(0.75, 1, 0.5)));
    writeBinaryStl(dir / "cubeBinary.stl", cube(Vec<3>(0.25, 0.25, 0.25), Vec<3>(0.75, 1, 0.5)));
    for (const std::string type : {"fluid", "wall", "fluid binary", "wall binary"})
    {
        const bool binary = type.find("binary") != std::string::npos;
        const auto fromStl = make3(dict(3, dx, "c { type " + type.substr(0, type.find(' ')) +
                                                   "; stl { file \"" +
                                                   (binary ? "cubeBinary" : "cube") + ".stl\"; } }"),
                                   dir);
        const auto fromBox = make3(dict(3, dx, "c { type " + type.substr(0, type.find(' ')) +
                                                   "; box { min (0.25 0.25 0.25); max (0.75 1 "
                                                   "0.5); } }"));
        BOOST_TEST(fromStl.size() == fromBox.size());
        BOOST_TEST((sorted<3>(fromStl.x, types(fromStl)) == sorted<3>(fromBox.x, types(fromBox))));
    }
    // A UV sphere of 40 x 80 facets: the particles fill the polyhedron's volume within the
    // lattice bound, and differ from the exact sphere's by no more than the volumes do plus it.
    writeStl(dir / "sphere.stl", uvSphere(Vec<3>(0.013, 0.021, 0.007), 0.3, 40, 80));
    const io::Dictionary where = io::Dictionary::fromString("file x;", "geometryDict");
    const geometry::StlSurface surface(dir / "sphere.stl", where, "file");
    const double exact = 4.0 / 3 * M_PI * 0.027, surfaceArea = 4 * M_PI * 0.09;
    BOOST_TEST(surface.volume() < exact);
    BOOST_TEST(surface.volume() > 0.99 * exact);
    BOOST_TEST(surface.windingNumber(Vec<3>(0, 0, 0)) == 1.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(surface.windingNumber(Vec<3>(1, 0, 0)) == 0.0, boost::test_tools::tolerance(1e-9));
    for (double h : {0.04, 0.02})
    {
        const auto stl = make3(dict(3, h, "s { type fluid; stl { file \"sphere.stl\"; } }"), dir);
        const auto ball = make3(dict(3, h, "s { type fluid; sphere { centre (0.013 0.021 0.007); "
                                           "radius 0.3; } }"));
        const double e = volumeError(stl, surface.volume(), surfaceArea);
        const double diff = (double(ball.size()) - double(stl.size())) * h * h * h;
        BOOST_TEST(diff >= 0);  // the inscribed polyhedron holds no point the sphere lacks
        BOOST_TEST(diff <= exact - surface.volume() + surfaceArea * std::sqrt(3.0) / 2 * h);
        std::printf("STL sphere at dx %g: %zu particles (sphere %zu), volume error %.2e\n", h,
                    stl.size(), ball.size(), e);
    }
    fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(badStlRefused)
{
    const fs::path dir = scratch();
    auto tris = cube(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
    auto open = tris;
    open.pop_back();
    writeStl(dir / "open.stl", open);
    auto inverted = tris;
    for (auto& t : inverted) std::swap(t[1], t[2]);
    writeStl(dir / "inverted.stl", inverted);
    auto mixed = tris;
    std::swap(mixed[3][1], mixed[3][2]);
    writeStl(dir / "mixed.stl", mixed);
    std::ofstream(dir / "junk.stl") << "this is not an STL file\n";
    const auto stlDict = [&](const std::string& file) {
        return dict(3, 0.1, "c { type fluid;\nstl { file \"" + file + "\"; } }");
    };
    // regions start on line 5; the stl entry on line 6.
    expectError([&] { make3(stlDict("open.stl"), dir); }, 6, "file", "not a closed surface");
    expectError([&] { make3(stlDict("inverted.stl"), dir); }, 6, "file", "inverted normals");
    expectError([&] { make3(stlDict("mixed.stl"), dir); }, 6, "file", "not consistently oriented");
    expectError([&] { make3(stlDict("missing.stl"), dir); }, 6, "file", "cannot open STL file");
    expectError([&] { make3(stlDict("junk.stl"), dir); }, 6, "file", "holds no triangles");
    fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(badInputNamed)
{
    const auto two = [](const std::string& regions) { make2(dict(2, 0.1, regions)); };
    const auto three = [](const std::string& regions) { make3(dict(3, 0.1, regions)); };
    // Each region text starts on line 5 of the dict.
    expectError([&]
                { two("a { type fluid; veloctiy (0 0);\n circle { centre (0 0); radius 1; } }"); },
                5, "veloctiy", "unknown");
    expectError([&] { two("a { type fluid;\n cone { tip (0 0); } }"); }, 6, "cone", "unknown");
    expectError([&] { two("a { type liquid; circle { centre (0 0); radius 1; } }"); }, 5, "type",
                "liquid");
    expectError([&] { three("a { type fluid;\n rectangle { min (0 0); max (1 1); } }"); }, 6,
                "rectangle", "is a 2D shape");
    expectError([&] { two("a { type fluid;\n sphere { centre (0 0 0); radius 1; } }"); }, 6,
                "sphere", "is a 3D shape");
    expectError([&] { two("a { type fluid;\n stl { file \"x.stl\"; } }"); }, 6, "stl",
                "is a 3D shape");
    expectError([&] { two("a { type fluid; }"); }, 5, "", "has no shape");
    expectError([&] { two("a { type fluid; circle { centre (0 0); radius 1; }\n"
                          "rectangle { min (0 0); max (1 1); } }"); },
                6, "rectangle", "second shape");
    expectError([&] { two("small { type fluid; circle { centre (0 0); radius 0.02; } }"); }, 5,
                "small", "yields no particle");
    expectError([&] { two("a { type fluid; rectangle { min (0 0);\n max (1 -1); } }"); }, 6,
                "max", "must exceed min");
    expectError([&] { two("a { type fluid; circle { centre (0 0 0); radius 1; } }"); }, 5,
                "centre", "");
    expectError([&]
                { two("a { type fluid; union { p { circle { centre (0 0); radius 1; } } } }"); },
                5, "", "at least two parts");
    expectError([&]
                { two("w { type wall; rectangle { min (0 0); max (1 1); }\n velocity (1 0); }"); },
                6, "velocity", "walls are fixed");
    expectError([&] { two("a { type fluid; rectangle { min (0 0); max (1 1); }\n layers 2; }"); },
                6, "layers", "wall region's key");
    expectError([&] { two("w { type wall; rectangle { min (0 0); max (1 1); }\n"
                          "hydrostatic { gravity (0 -9.81); freeSurface 1; } }"); },
                6, "hydrostatic", "fluid region's key");
    expectError([&] { two("a { type fluid; rectangle { min (0 0); max (1 1); }\n"
                          "hydrostatic { gravity (0 -9.81);\n freeSurface 0.5; } }"); },
                7, "freeSurface", "above the free surface");
    // Fluid inside a wall, fluid closer than dx/2 to a wall's surface, two fluids overlapping.
    expectError([&] { two("w { type wall; rectangle { min (0 0); max (1 1); } }\n"
                          "f { type fluid; rectangle { min (0.5 0.5); max (2 2); } }"); },
                6, "f", "lies inside the wall");
    expectError([&] { two("w { type wall; rectangle { min (-1 -1); max (0.03 1); } }\n"
                          "f { type fluid; rectangle { min (0 0); max (1 1); } }"); },
                6, "f", "dx from the wall surface");
    expectError([&] { two("f { type fluid; rectangle { min (0 0); max (1 1); } }\n"
                          "g { type fluid; circle { centre (1 1); radius 0.3; } }"); },
                6, "g", "overlap");
    // Top level.
    const auto top = [](const std::string& text) {
        GeometryDict(io::Dictionary::fromString(text, "geometryDict"), ".");
    };
    expectError([&] { top("dimensions 4; dx 0.1; regions { }"); }, 1, "dimensions", "2 or 3");
    expectError([&] { top("dimensions 2;\n dx -0.1; regions { }"); }, 2, "dx", "");
    expectError([&] { top("dimensions 2; dx 0.1;\n regoins { }"); }, 2, "regoins", "unknown");
    expectError([&] { top("dimensions 2; dx 0.1;\n regions { }"); }, 2, "regions", "no region");
    expectError([&]
                { make3(dict(2, 0.1, "a { type fluid; circle { centre (0 0); radius 1; } }")); },
                1, "dimensions", "asked for 3D");
}

// The dam-break tutorial (constant/damBreakProperties, h = 1.3 dx: 3 wall layers) against
// tests/data/geometry/damBreak/constant/geometryDict: the same positions, types, velocities and
// fluid densities, bit for bit. (Walls differ: damBreakSPH gives the wall layers beside and
// below the column hydrostatic density, a geometryDict wall keeps rho0.)
BOOST_AUTO_TEST_CASE(damBreakTutorialRebuilt)
{
    const fs::path src = SPH_SOURCE_DIR;
    const auto props =
        io::Dictionary::fromFile(src / "tutorials/damBreak/constant/damBreakProperties");
    const auto g = io::Dictionary::fromFile(src / "tutorials/damBreak/constant/g");
    const auto tank = modules::DamBreakParameters::read(props, g, 1.3 * props.get<double>("dx"));
    const eos::Tait eos(1000, 21.2, 7, 0);
    const auto before = tank.particles(eos);

    const auto geometry = GeometryDict::read(src / "tests/data/geometry/damBreak");
    const auto generated = geometry.generate<2>();
    const auto after = geometry::toParticleSet(generated, eos);
    BOOST_TEST(after.size() == before.size());
    BOOST_TEST((sorted<2>(after.x, after.type) == sorted<2>(before.x, before.type)));
    std::map<std::pair<double, double>, std::size_t> at;
    for (std::size_t i = 0; i < before.size(); ++i) at[{before.x[i][0], before.x[i][1]}] = i;
    std::size_t fluid = 0, sameRho = 0, sameMass = 0;
    for (std::size_t i = 0; i < after.size(); ++i)
    {
        const std::size_t j = at.at({after.x[i][0], after.x[i][1]});
        BOOST_TEST(after.v[i] == before.v[j]);
        if (after.type[i] != int(ParticleType::Fluid)) continue;
        ++fluid;
        sameRho += after.rho[i] == before.rho[j];
        sameMass += after.m[i] == before.m[j];
    }
    BOOST_TEST(fluid == 5000u);
    BOOST_TEST(sameRho == fluid);
    BOOST_TEST(sameMass == fluid);
}

// A solid region's clamp ('fixed yes;': SolidFixed), the annulus on the lattice (area within the
// lattice bound) and filled in concentric rings ('lattice concentric': the rings' count, radii,
// alternate half-spacing turn and masses, the area exact), and their errors.
BOOST_AUTO_TEST_CASE(solidClampAndConcentricAnnulus)
{
    const auto plate = make2(dict(2, 0.1,
                                  "clamp { type solid; fixed yes;"
                                  " rectangle { min (-0.3 0); max (0 0.2); } }\n"
                                  "plate { type solid; velocity (0 1);"
                                  " rectangle { min (0 0); max (1 0.2); } }"));
    BOOST_TEST(plate.regionCounts[0] == 6u);
    BOOST_TEST(plate.regionCounts[1] == 20u);
    for (std::size_t n = 0; n < plate.size(); ++n)
    {
        BOOST_TEST((plate.type[n] == ParticleType::SolidFixed) == (plate.region[n] == 0));
        BOOST_TEST(plate.v[n][1] == (plate.region[n] == 0 ? 0.0 : 1.0));
    }

    const double r1 = 0.3, r2 = 0.7, area = M_PI * (r2 * r2 - r1 * r1);
    const std::string shape = "annulus { centre (0.5 -0.2); innerRadius 0.3; outerRadius 0.7; }";
    const auto onLattice = make2(dict(2, 0.02, "ring { type solid; " + shape + " }"));
    volumeError(onLattice, area, 2 * M_PI * (r1 + r2));

    const double dx = 0.1;
    const auto rings = make2(dict(2, dx, "ring { type solid; lattice concentric; " + shape + " }"));
    const eos::Tait eos(2.0, 10.0, 7.0, 0.0);
    const auto ps = geometry::toParticleSet(rings, eos);
    std::size_t n = 0;
    double mass = 0;
    for (int k = 0; k < 4; ++k)
    {
        const double r = r1 + (k + 0.5) * dx;
        const long count = std::lround(2 * M_PI * r / dx);
        for (long a = 0; a < count; ++a, ++n)
        {
            const Vec<2> rel = rings.x[n] - Vec<2>(0.5, -0.2);
            BOOST_TEST(std::abs(rel.norm() - r) < 1e-12);
            const double angle = 2 * M_PI * (a + 0.5 * (k % 2)) / count;
            BOOST_TEST(std::abs(rel[1] - r * std::sin(angle)) < 1e-12);
            BOOST_TEST(ps.m[n] == 2.0 * (2.0 * M_PI * r * dx / count));
            BOOST_TEST(int(rings.type[n]) == int(ParticleType::Solid));
            mass += ps.m[n];
        }
    }
    BOOST_TEST(n == rings.size());
    BOOST_TEST(std::abs(mass - 2.0 * area) < 1e-12 * mass);

    const auto two = [](const std::string& regions) { make2(dict(2, 0.1, regions)); };
    expectError([&] { two("a { type fluid; fixed yes;\n circle { centre (0 0); radius 1; } }"); },
                5, "fixed", "solid region's key");
    expectError([&] { two("a { type solid; fixed yes; velocity (1 0);\n"
                          " circle { centre (0 0); radius 1; } }"); },
                5, "velocity", "held at rest");
    expectError([&] { two("a { type solid; lattice concentric;\n"
                          " circle { centre (0 0); radius 1; } }"); },
                5, "lattice", "annulus");
    expectError([&] { two("a { type solid; lattice polar;\n"
                          " circle { centre (0 0); radius 1; } }"); },
                5, "lattice", "polar");
    expectError([&] { two("a { type solid; lattice concentric;\n annulus { centre (0 0);"
                          " innerRadius 0.3; outerRadius 0.75; } }"); },
                6, "outerRadius", "whole number of dx");
    expectError([&] { two("a { type solid;\n annulus { centre (0 0);"
                          " innerRadius 0.3; outerRadius 0.3; } }"); },
                6, "outerRadius", "must exceed innerRadius");
    expectError([&] { two("a { type solid; lattice concentric; annulus { centre (0 0);"
                          " innerRadius 0.3; outerRadius 0.7; } }\n"
                          "b { type solid; circle { centre (0.5 0); radius 0.2; } }"); },
                5, "a", "overlap");
}
