#include "sph/geometry/GeometryDict.hpp"

#include "sph/core/Format.hpp"
#include "sph/geometry/CantileverMode.hpp"
#include "sph/geometry/StlSurface.hpp"
#include "sph/io/VtpWriter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>

namespace sph::geometry
{

namespace
{

namespace fs = std::filesystem;
using io::Dictionary;

const std::vector<std::string> shapes3D = {"box", "cylinder", "sphere", "stl"};
const std::vector<std::string> shapes2D = {"rectangle", "circle", "annulus", "polygon"};
const std::vector<std::string> booleans = {"union", "subtract"};

std::vector<std::string> allShapes()
{
    std::vector<std::string> all = shapes3D;
    all.insert(all.end(), shapes2D.begin(), shapes2D.end());
    all.insert(all.end(), booleans.begin(), booleans.end());
    return all;
}

bool contains(const std::vector<std::string>& list, const std::string& word)
{
    return std::find(list.begin(), list.end(), word) != list.end();
}

std::string joined(const std::vector<std::string>& words)
{
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
    return "(" + s + ")";
}

template <int Dim>
std::string point(const Vec<Dim>& x)
{
    std::string s;
    for (int k = 0; k < Dim; ++k) s += (k ? " " : "") + str(x[k]);
    return "(" + s + ")";
}

// The one shape entry of 'd' (a region or a part of a boolean): its key.
std::string shapeKey(const Dictionary& d, const std::string& what)
{
    std::string key;
    for (const auto& k : d.keys())
        if (contains(allShapes(), k))
        {
            if (!key.empty())
                d.fatal(k, what + " has a second shape '" + k + "' besides '" + key +
                               "': combine shapes with union { } or subtract { }");
            key = k;
        }
    if (key.empty())
        d.fatal("", what + " has no shape: give one of " + joined(allShapes()));
    return key;
}

template <int Dim>
ShapePtr<Dim> readShape(const Dictionary& parent, const std::string& key, const fs::path& caseDir);

// A boolean's parts: each a named sub-dictionary holding one shape, in file order.
template <int Dim>
std::vector<ShapePtr<Dim>> readParts(const Dictionary& s, const std::string& op,
                                     const fs::path& caseDir)
{
    std::vector<ShapePtr<Dim>> parts;
    for (const auto& name : s.keys())
    {
        if (!s.isDict(name))
            s.fatal(name, op + " lists its parts as named sub-dictionaries, each holding one "
                               "shape: " + name + " { box { ... } }");
        const Dictionary& part = s.subDict(name);
        part.allowKeys(allShapes());
        parts.push_back(readShape<Dim>(part, shapeKey(part, "the part '" + name + "'"), caseDir));
    }
    if (parts.size() < 2)
        s.fatal("", op + " needs at least two parts (it has " + std::to_string(parts.size()) +
                        ")");
    return parts;
}

template <int Dim>
ShapePtr<Dim> readShape(const Dictionary& parent, const std::string& key, const fs::path& caseDir)
{
    const bool is3D = contains(shapes3D, key), is2D = contains(shapes2D, key);
    if ((Dim == 2 && is3D) || (Dim == 3 && is2D))
        parent.fatal(key, "'" + key + "' is a " + (is3D ? "3D" : "2D") +
                              " shape; this geometryDict has dimensions " + std::to_string(Dim) +
                              ": its shapes are " +
                              joined(Dim == 2 ? shapes2D : shapes3D) + " and " +
                              joined(booleans));
    if (!parent.isDict(key))
        parent.fatal(key, "'" + key + "' expects a sub-dictionary: " + key + " { ... }");
    const Dictionary& s = parent.subDict(key);
    if (key == "box" || key == "rectangle")
    {
        s.allowKeys({"min", "max"});
        const auto lo = s.get<Vec<Dim>>("min"), hi = s.get<Vec<Dim>>("max");
        if (!((hi - lo).minCoeff() > 0))
            s.fatal("max", "max " + point<Dim>(hi) + " must exceed min " + point<Dim>(lo) +
                               " in every direction");
        return std::make_unique<BoxShape<Dim>>(lo, hi);
    }
    if (key == "sphere" || key == "circle")
    {
        s.allowKeys({"centre", "radius"});
        return std::make_unique<BallShape<Dim>>(s.get<Vec<Dim>>("centre"), s.getPositive("radius"));
    }
    if constexpr (Dim == 3)
    {
        if (key == "cylinder")
        {
            s.allowKeys({"point1", "point2", "radius"});
            const auto p1 = s.get<Vec<3>>("point1"), p2 = s.get<Vec<3>>("point2");
            const Real r = s.getPositive("radius");
            if (!((p2 - p1).norm() > 0)) s.fatal("point2", "point2 must differ from point1");
            return std::make_unique<CylinderShape>(p1, p2, r);
        }
        if (key == "stl")
        {
            s.allowKeys({"file"});
            const fs::path file = s.get<std::string>("file");
            return std::make_unique<StlSurface>(file.is_absolute() ? file : caseDir / file, s,
                                                "file");
        }
    }
    if constexpr (Dim == 2)
    {
        if (key == "annulus")
        {
            s.allowKeys({"centre", "innerRadius", "outerRadius"});
            const Real inner = s.getPositive("innerRadius"), outer = s.getPositive("outerRadius");
            if (!(outer > inner))
                s.fatal("outerRadius", "outerRadius " + str(outer) + " must exceed innerRadius " +
                                           str(inner));
            return std::make_unique<AnnulusShape>(s.get<Vec<2>>("centre"), inner, outer);
        }
        if (key == "polygon")
        {
            s.allowKeys({"points"});
            auto p = s.get<std::vector<Vec<2>>>("points");
            if (p.size() < 3)
                s.fatal("points", "a polygon needs at least 3 points (" +
                                      std::to_string(p.size()) + " given)");
            Real area2 = 0;
            for (std::size_t k = 0; k < p.size(); ++k)
            {
                const auto& a = p[k];
                const auto& b = p[(k + 1) % p.size()];
                area2 += a[0] * b[1] - a[1] * b[0];
                if (!((b - a).norm() > 0))
                    s.fatal("points", "the polygon repeats the point " + point<2>(a));
            }
            if (area2 == 0) s.fatal("points", "the polygon encloses no area");
            return std::make_unique<PolygonShape>(std::move(p));
        }
    }
    auto parts = readParts<Dim>(s, key, caseDir);
    if (key == "union") return std::make_unique<UnionShape<Dim>>(std::move(parts));
    ShapePtr<Dim> base = std::move(parts.front());
    parts.erase(parts.begin());
    return std::make_unique<SubtractShape<Dim>>(std::move(base), std::move(parts));
}

template <int Dim>
struct Region
{
    std::string name, type;
    const Dictionary* dict = nullptr;
    ShapePtr<Dim> shape;
    Vec<Dim> velocity = Vec<Dim>::Zero();
    int layers = -1;  // wall layers behind the interface; -1: the whole shape
    bool staggered = false;  // a wall on the volumes' cell centres (no interface layer)
    bool hydrostatic = false;
    Vec<Dim> gravity = Vec<Dim>::Zero();
    Real freeSurface = 0;
    bool fixed = false;       // a solid's clamp: ParticleType::SolidFixed
    ShapePtr<Dim> fixedPart;  // a solid's particles inside it are its clamp (SolidFixed)
    bool mode = false;        // 'modeShape': the first clamped-free bending mode's velocity
    Real clampAt = 0, modeLength = 0;
    Vec<Dim> tipVelocity = Vec<Dim>::Zero();
    bool concentric = false;  // 'lattice concentric': an annulus filled in rings (2D)
    Vec<Dim> centre = Vec<Dim>::Zero();
    Real innerRadius = 0;
    int rings = 0;
};

template <int Dim>
Region<Dim> readRegion(const Dictionary& regions, const std::string& name, const fs::path& caseDir,
                       Real dx)
{
    if (!regions.isDict(name))
        regions.fatal(name, "a region is a sub-dictionary: " + name +
                                " { type fluid; box { ... } }");
    const Dictionary& d = regions.subDict(name);
    std::vector<std::string> keys = {"type", "velocity", "layers", "staggered", "hydrostatic",
                                     "fixed", "lattice", "fixedPart", "modeShape"};
    const auto all = allShapes();
    keys.insert(keys.end(), all.begin(), all.end());
    d.allowKeys(keys);
    Region<Dim> r;
    r.name = name;
    r.dict = &d;
    r.type = d.getWord("type", {"fluid", "wall", "solid"});
    r.shape = readShape<Dim>(d, shapeKey(d, "region '" + name + "'"), caseDir);
    if (d.found("velocity"))
    {
        if (r.type == "wall")
            d.fatal("velocity", "walls are fixed boundary particles: a wall region has no "
                                "velocity");
        r.velocity = d.get<Vec<Dim>>("velocity");
    }
    if (d.found("layers"))
    {
        if (r.type != "wall") d.fatal("layers", "layers is a wall region's key");
        r.layers = d.get<int>("layers");
        if (r.layers < 0 || r.layers > 20) d.fatal("layers", "layers must be 0 to 20");
    }
    if (d.found("fixed"))
    {
        if (r.type != "solid") d.fatal("fixed", "fixed is a solid region's key (a clamp)");
        r.fixed = d.get<bool>("fixed");
        if (r.fixed && d.found("velocity"))
            d.fatal("velocity", "a fixed solid region is held at rest: it has no velocity");
    }
    if (d.found("fixedPart"))
    {
        if (r.type != "solid") d.fatal("fixedPart", "fixedPart is a solid region's key (a clamp)");
        if (r.fixed)
            d.fatal("fixedPart", "the region is 'fixed yes;' as a whole: it has no fixedPart");
        if (!d.isDict("fixedPart"))
            d.fatal("fixedPart", "fixedPart expects a sub-dictionary holding one shape: "
                                 "fixedPart { box { min (...); max (...); } }");
        const Dictionary& f = d.subDict("fixedPart");
        f.allowKeys(all);
        r.fixedPart = readShape<Dim>(f, shapeKey(f, "fixedPart of region '" + name + "'"),
                                     caseDir);
    }
    if (d.found("modeShape"))
    {
        if (r.type != "solid") d.fatal("modeShape", "modeShape is a solid region's key");
        if (r.fixed) d.fatal("modeShape", "a fixed solid region is held at rest: no modeShape");
        if (d.found("velocity"))
            d.fatal("modeShape", "give either velocity or modeShape, not both");
        if (!d.isDict("modeShape"))
            d.fatal("modeShape", "modeShape expects a sub-dictionary: modeShape { clampAt 0; "
                                 "length 0.2; tipVelocity (0 2.85); }");
        const Dictionary& m = d.subDict("modeShape");
        m.allowKeys({"clampAt", "length", "tipVelocity"});
        r.mode = true;
        r.clampAt = m.get<double>("clampAt");
        r.modeLength = m.getPositive("length");
        r.tipVelocity = m.get<Vec<Dim>>("tipVelocity");
        if (r.tipVelocity[0] != 0)
            m.fatal("tipVelocity", "the beam lies along x: its bending velocity is transverse, "
                                   "tipVelocity's x component must be 0");
    }
    if (d.found("lattice") && d.getWord("lattice", {"cartesian", "concentric"}) == "concentric")
    {
        if (r.fixedPart || r.mode)
            d.fatal("lattice", "lattice concentric takes no fixedPart or modeShape");
        if (r.type == "wall")
            d.fatal("lattice", "lattice concentric fills a fluid or solid region");
        if (!d.found("annulus"))
            d.fatal("lattice", "lattice concentric fills an annulus { } region (2D)");
        if constexpr (Dim == 2)
        {
            const Dictionary& a = d.subDict("annulus");
            r.concentric = true;
            r.centre = a.get<Vec<2>>("centre");
            r.innerRadius = a.getPositive("innerRadius");
            const Real width = a.getPositive("outerRadius") - r.innerRadius;
            const Real rings = width / dx;
            r.rings = static_cast<int>(std::lround(rings));
            if (r.rings < 1 || std::abs(rings - r.rings) > 1e-9 * rings)
                a.fatal("outerRadius", "lattice concentric: outerRadius - innerRadius = " +
                                           str(width) + " must be a whole number of dx = " +
                                           str(dx) + " (it is " + str(rings) + " dx)");
        }
    }
    if (d.found("staggered"))
    {
        if (r.type != "wall") d.fatal("staggered", "staggered is a wall region's key");
        r.staggered = d.get<bool>("staggered");
    }
    if (d.found("hydrostatic"))
    {
        if (r.type != "fluid") d.fatal("hydrostatic", "hydrostatic is a fluid region's key");
        const Dictionary& h = d.subDict("hydrostatic");
        h.allowKeys({"gravity", "freeSurface"});
        r.hydrostatic = true;
        r.gravity = h.get<Vec<Dim>>("gravity");
        if (!(r.gravity.norm() > 0)) h.fatal("gravity", "gravity must not be zero");
        r.freeSurface = h.get<double>("freeSurface");
    }
    return r;
}

// Whether a region (or a part of one) is built with an STL surface.
bool holdsStl(const Dictionary& d)
{
    if (d.found("stl")) return true;
    for (const auto& k : d.keys())
        if (d.isDict(k) && holdsStl(d.subDict(k))) return true;
    return false;
}

// The shapes of the wall regions, those built with an STL surface left out and named in
// 'skipped' (if given): what insideWalls and wallDistance test at every step.
template <int Dim>
std::vector<std::shared_ptr<const Shape<Dim>>>
wallShapes(const Dictionary& regionsDict, const fs::path& caseDir, Real dx,
           std::vector<std::string>* skipped)
{
    std::vector<std::shared_ptr<const Shape<Dim>>> walls;
    for (const auto& name : regionsDict.keys())
    {
        if (!regionsDict.isDict(name) ||
            regionsDict.subDict(name).getOrDefault<std::string>("type", "") != "wall")
            continue;
        if (holdsStl(regionsDict.subDict(name)))
        {
            if (skipped) skipped->push_back(name);
            continue;
        }
        walls.emplace_back(readRegion<Dim>(regionsDict, name, caseDir, dx).shape);
    }
    return walls;
}

// A lattice point's integer indices as one key (each index within +-2^20).
template <int Dim>
std::uint64_t latticeKey(const std::array<long, Dim>& i)
{
    std::uint64_t key = 0;
    for (int k = 0; k < Dim; ++k) key = (key << 21) | std::uint64_t(i[k] + (1L << 20));
    return key;
}

// 'lattice concentric' (2D annulus): rings of particles at radii innerRadius + (k + 1/2) dx,
// k = 0 .. rings - 1, each of round(2 pi r / dx) equally spaced particles, every other ring
// turned by half a spacing; a particle's volume is its share of its ring's annulus 2 pi r dx,
// so the region's area is exact (the rings of Monaghan 2000 and ringCollisionSPH).
template <int Dim>
void addConcentric(const Region<Dim>& reg, int index, ParticleType type,
                   GeneratedParticles<Dim>& g)
{
    if constexpr (Dim == 2)
    {
        const Real dx = g.dx;
        std::size_t count = 0;
        for (int k = 0; k < reg.rings; ++k)
        {
            const Real r = reg.innerRadius + (k + 0.5) * dx;
            const int n = static_cast<int>(std::lround(2.0 * M_PI * r / dx));
            const Real volume = 2.0 * M_PI * r * dx / n;
            for (int a = 0; a < n; ++a)
            {
                const Real angle = 2.0 * M_PI * (a + 0.5 * (k % 2)) / n;
                g.x.push_back(reg.centre + r * Vec<2>(std::cos(angle), std::sin(angle)));
                g.v.push_back(reg.velocity);
                g.type.push_back(type);
                g.region.push_back(index);
                g.depth.push_back(0);
                g.gravity.push_back(0);
                g.volume.push_back(volume);
                g.wallDepth.push_back(0);
                ++count;
            }
        }
        g.regionNames.push_back(reg.name);
        g.regionTypes.push_back(reg.type);
        g.regionCounts.push_back(count);
    }
}

// 'periodic { x (lower upper); ... }': the axes along which the case repeats, each period a
// whole multiple of dx (else the lattice would not close on itself across the faces).
void readPeriodic(const Dictionary& dict, int dims, Real dx, std::vector<PeriodicAxis>& out)
{
    if (!dict.isDict("periodic"))
        dict.fatal("periodic", "periodic expects a sub-dictionary: periodic { x (0 1e-3); }");
    const Dictionary& p = dict.subDict("periodic");
    const std::vector<std::string> names =
        dims == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    p.allowKeys(names);
    if (p.keys().empty()) dict.fatal("periodic", "periodic { } names no axis (x, y or z)");
    for (const auto& name : p.keys())
    {
        PeriodicAxis a;
        a.axis = int(std::find(names.begin(), names.end(), name) - names.begin());
        const auto range = p.get<Vec<2>>(name);
        a.lower = range[0];
        a.upper = range[1];
        if (!range.allFinite() || !(a.upper > a.lower))
            p.fatal(name, "the periodic range (lower upper) needs upper > lower, both finite");
        const Real cells = a.length() / dx;
        if (std::abs(cells - std::round(cells)) > 1e-6)
            p.fatal(name, "the period " + str(a.length()) + " is not a whole multiple of dx = " +
                              str(dx) + " (" + str(cells) + " dx): the lattice would not close "
                              "on itself across the periodic faces");
        out.push_back(a);
    }
}

// The point brought into the periodic box along every periodic axis.
template <int Dim>
Vec<Dim> wrapped(Vec<Dim> x, const std::vector<PeriodicAxis>& axes, Real tol)
{
    for (const auto& a : axes)
        x[a.axis] -= a.length() * std::floor((x[a.axis] - a.lower + tol) / a.length());
    return x;
}

template <int Dim>
bool outsidePeriodicBox(const Vec<Dim>& x, const std::vector<PeriodicAxis>& axes, Real tol)
{
    for (const auto& a : axes)
        if (x[a.axis] < a.lower - tol || x[a.axis] >= a.upper - tol) return true;
    return false;
}

// Wall particles within this many dx of a periodic face must match their images across it.
constexpr int periodicBand = 4;

} // namespace

GeometryDict GeometryDict::read(const fs::path& caseDir)
{
    return GeometryDict(Dictionary::fromFile(caseDir / "constant" / "geometryDict"), caseDir);
}

GeometryDict::GeometryDict(Dictionary dict, fs::path caseDir)
    : dict_(std::move(dict)), caseDir_(std::move(caseDir))
{
    dict_.allowKeys({"dimensions", "dx", "origin", "periodic", "regions"});
    dimensions_ = dict_.get<int>("dimensions");
    if (dimensions_ != 2 && dimensions_ != 3)
        dict_.fatal("dimensions", "dimensions must be 2 or 3");
    dx_ = dict_.getPositive("dx");
    if (dict_.found("origin"))
    {
        if (dimensions_ == 2)
        {
            const auto o = dict_.get<Vec<2>>("origin");
            origin_ = {o[0], o[1], 0.0};
        }
        else
        {
            const auto o = dict_.get<Vec<3>>("origin");
            origin_ = {o[0], o[1], o[2]};
        }
        for (const Real c : origin_)
            if (!std::isfinite(c)) dict_.fatal("origin", "the origin must be finite");
    }
    if (dict_.found("periodic")) readPeriodic(dict_, dimensions_, dx_, periodic_);
    const Dictionary& regions = dict_.subDict("regions");
    if (regions.keys().empty()) dict_.fatal("regions", "no region is given");
}

template <int Dim>
GeneratedParticles<Dim> GeometryDict::generate() const
{
    if (Dim != dimensions_)
        dict_.fatal("dimensions", "this geometryDict is " + std::to_string(dimensions_) +
                                      "D; the application asked for " + std::to_string(Dim) +
                                      "D particles");
    const Dictionary& regionsDict = dict_.subDict("regions");
    std::vector<Region<Dim>> regions;
    for (const auto& name : regionsDict.keys())
        regions.push_back(readRegion<Dim>(regionsDict, name, caseDir_, dx_));

    GeneratedParticles<Dim> g;
    g.dx = dx_;
    const Real dx = dx_, tol = 1e-9 * dx_;
    const Vec<Dim> origin = this->origin<Dim>();
    const auto& periodic = periodic_;
    const char* axisNames[] = {"x", "y", "z"};
    // Lattice points taken, per lattice (0 cell centres, 1 nodes): which region took each.
    std::unordered_map<std::uint64_t, int> taken[2];
    for (std::size_t r = 0; r < regions.size(); ++r)
    {
        const auto& reg = regions[r];
        const bool wall = reg.type == "wall";
        const ParticleType volumeType = reg.type == "fluid" ? ParticleType::Fluid
                                        : reg.fixed         ? ParticleType::SolidFixed
                                                            : ParticleType::Solid;
        if (reg.concentric)
        {
            addConcentric(reg, int(r), volumeType, g);
            continue;
        }
        // Walls on the lattice's nodes, volumes (and staggered walls) on its cell centres.
        const bool nodes = wall && !reg.staggered;
        const Real offset = nodes ? 0.0 : 0.5;
        const auto b = reg.shape->bounds();
        std::array<long, Dim> lo, hi, i;
        double points = 1;
        for (int k = 0; k < Dim; ++k)
        {
            lo[k] = static_cast<long>(std::floor((b.lo[k] - origin[k]) / dx - offset)) - 1;
            hi[k] = static_cast<long>(std::ceil((b.hi[k] - origin[k]) / dx - offset)) + 1;
            // Along a periodic axis: the period and a band of periodicBand dx either side, whose
            // points are not generated but checked against their images inside.
            for (const auto& a : periodic)
                if (a.axis == k)
                {
                    lo[k] = std::max(lo[k], static_cast<long>(std::floor(
                                                (a.lower - origin[k]) / dx - offset)) -
                                                periodicBand);
                    hi[k] = std::min(hi[k], static_cast<long>(std::ceil(
                                                (a.upper - origin[k]) / dx - offset)) +
                                                periodicBand);
                }
            points *= double(std::max(hi[k] - lo[k] + 1, 0L));
            if (std::max(std::abs(lo[k]), std::abs(hi[k])) >= (1L << 20))
                regionsDict.fatal(reg.name, "region '" + reg.name + "' spans more than 2^20 dx "
                                            "from the origin along an axis: dx too small?");
        }
        if (points > 5e8)
            regionsDict.fatal(reg.name, "region '" + reg.name + "' would test " + str(points) +
                                            " lattice points: dx too small?");
        // Whether a lattice point is one of the region's particles (and a wall's wet distance).
        const auto member = [&](const Vec<Dim>& x, Real& wet) {
            const Real d = reg.shape->signedDistance(x);
            bool in = wall ? d <= tol : d < -tol;
            wet = 0;
            if (in && wall)
            {
                wet = reg.shape->wetDistance(x);
                in = reg.layers < 0 || wet <= reg.layers * dx + tol;
            }
            return in;
        };
        // Periodic faces: a wall particle within dx of a face, and the first point near a face
        // whose image across it differs (in or out, or its depth behind the wetted surface).
        bool touchesFace = false, mismatch = false;
        Vec<Dim> mismatchAt = Vec<Dim>::Zero();
        std::size_t count = 0;
        i = lo;
        while (points > 0)  // 0: the region lies beyond the periodic band
        {
            Vec<Dim> x;
            for (int k = 0; k < Dim; ++k) x[k] = origin[k] + (Real(i[k]) + offset) * dx;
            Real wet = 0;
            const bool in = member(x, wet);
            if (!periodic.empty() && outsidePeriodicBox<Dim>(x, periodic, tol))
            {
                // Beyond a periodic face: not a particle; its image inside must be one if it is.
                const Vec<Dim> image = wrapped<Dim>(x, periodic, tol);
                Real wetImage = 0;
                const bool inImage = member(image, wetImage);
                if (in && !inImage)
                    regionsDict.fatal(reg.name,
                                      "region '" + reg.name + "' crosses a periodic face: it "
                                      "holds " + point<Dim>(x) + " beyond the period but not its "
                                      "image " + point<Dim>(image) + " (geometryDict periodic: "
                                      "a region must repeat across the faces or end inside)");
                if (wall && !mismatch &&
                    (in != inImage || (in && std::abs(wet - wetImage) > 1e-6 * dx)))
                    mismatch = true, mismatchAt = image;
            }
            else if (in)
            {
                for (const auto& a : periodic)
                    touchesFace = touchesFace || (wall && std::min(x[a.axis] - a.lower,
                                                                   a.upper - x[a.axis]) <
                                                              dx - tol);
                const auto [it, fresh] = taken[nodes].emplace(latticeKey<Dim>(i), int(r));
                if (!fresh)
                    regionsDict.fatal(reg.name, "regions '" + regions[it->second].name +
                                                    "' and '" + reg.name +
                                                    "' overlap: both place a particle at " +
                                                    point<Dim>(x));
                Real depth = 0, gNorm = 0;
                if (reg.hydrostatic)
                {
                    gNorm = reg.gravity.norm();
                    depth = reg.freeSurface - x.dot(-reg.gravity / gNorm);
                    if (depth < -tol)
                        reg.dict->subDict("hydrostatic")
                            .fatal("freeSurface", "the particle at " + point<Dim>(x) +
                                                      " lies above the free surface (height " +
                                                      str(reg.freeSurface) + " against gravity)");
                }
                const bool clamp = reg.fixedPart && reg.fixedPart->signedDistance(x) < -tol;
                Vec<Dim> v = reg.velocity;
                if (clamp) v.setZero();
                else if (reg.mode)
                {
                    const Real s = x[0] - reg.clampAt;
                    if (s < -tol || s > reg.modeLength + tol)
                        reg.dict->subDict("modeShape")
                            .fatal("clampAt", "the particle at " + point<Dim>(x) + " of region '" +
                                                  reg.name + "' lies outside the beam, x from " +
                                                  str(reg.clampAt) + " to " +
                                                  str(reg.clampAt + reg.modeLength) +
                                                  " (clampAt, clampAt + length)");
                    v = cantileverModeVelocity(reg.tipVelocity, s, reg.modeLength);
                }
                g.x.push_back(x);
                g.v.push_back(v);
                g.type.push_back(!wall                  ? (clamp ? ParticleType::SolidFixed
                                                                 : volumeType)
                                 : wet < 0.5 * dx - tol ? ParticleType::WallInterface
                                                        : ParticleType::Wall);
                g.volume.push_back(0);
                g.region.push_back(int(r));
                g.depth.push_back(depth);
                g.gravity.push_back(gNorm);
                g.wallDepth.push_back(wall ? wet : 0.0);
                ++count;
            }
            int k = 0;  // next lattice point, x fastest
            for (; k < Dim && ++i[k] > hi[k]; ++k) i[k] = lo[k];
            if (k == Dim) break;
        }
        if (touchesFace && mismatch)
        {
            std::string faces;
            for (const auto& a : periodic) faces += (faces.empty() ? "" : ", ") +
                                                    std::string(axisNames[a.axis]);
            regionsDict.fatal(reg.name, "wall region '" + reg.name + "' reaches a periodic face (" +
                                        faces + ") but does not continue across it as it is "
                                        "inside: near " + point<Dim>(mismatchAt) + " its "
                                        "particles and their images differ. A wall at a "
                                        "periodic face must run through it: extend its shape "
                                        "(and each part of a subtract or union) " +
                                        std::to_string(periodicBand) + " dx or more past both "
                                        "faces");
        }
        if (count == 0)
            regionsDict.fatal(reg.name, "region '" + reg.name + "' yields no particle: its shape "
                                        "holds no lattice point (smaller than dx = " + str(dx) +
                                        "?)");
        g.regionNames.push_back(reg.name);
        g.regionTypes.push_back(reg.type);
        g.regionCounts.push_back(count);
    }

    // A concentric region's particles are off the lattice: no other fluid or solid region's
    // particle may lie inside its shape, nor its particles inside another's.
    for (std::size_t c = 0; c < regions.size(); ++c)
    {
        if (!regions[c].concentric) continue;
        for (std::size_t n = 0; n < g.size(); ++n)
        {
            const auto& reg = regions[g.region[n]];
            if (reg.type == "wall" || g.region[n] == int(c)) continue;
            if (regions[c].shape->signedDistance(g.x[n]) < 0)
                regionsDict.fatal(regions[c].name, "regions '" + reg.name + "' and '" +
                                                       regions[c].name + "' overlap at " +
                                                       point<Dim>(g.x[n]));
        }
        for (std::size_t n = 0; n < g.size(); ++n)
            if (g.region[n] == int(c))
                for (std::size_t o = 0; o < regions.size(); ++o)
                    if (o != c && regions[o].type != "wall" &&
                        regions[o].shape->signedDistance(g.x[n]) < 0)
                        regionsDict.fatal(regions[c].name, "regions '" + regions[o].name +
                                                               "' and '" + regions[c].name +
                                                               "' overlap at " +
                                                               point<Dim>(g.x[n]));
    }

    // Fluid and solid particles must sit at least dx/2 in front of every wall surface.
    for (std::size_t w = 0; w < regions.size(); ++w)
    {
        if (regions[w].type != "wall") continue;
        auto b = regions[w].shape->bounds();
        b.lo.array() -= dx;
        b.hi.array() += dx;
        for (std::size_t n = 0; n < g.size(); ++n)
        {
            const auto& reg = regions[g.region[n]];
            if (reg.type == "wall") continue;
            const Vec<Dim>& x = g.x[n];
            if ((x - b.lo).minCoeff() < 0 || (b.hi - x).minCoeff() < 0) continue;
            const Real d = regions[w].shape->signedDistance(x);
            if (d < 0.5 * dx - tol)
                regionsDict.fatal(reg.name,
                                  reg.type + " region '" + reg.name + "' overlaps wall region '" +
                                      regions[w].name + "': its particle at " + point<Dim>(x) +
                                      (d < 0 ? " lies inside the wall"
                                             : " is " + str(d / dx) + " dx from the wall surface") +
                                      " (at least dx/2 is needed)");
        }
    }
    return g;
}

template <int Dim>
std::function<bool(const Vec<Dim>&)>
GeometryDict::insideWalls(std::vector<std::string>* skipped, Real depth) const
{
    const auto walls = wallShapes<Dim>(dict_.subDict("regions"), caseDir_, dx_, skipped);
    std::vector<Bounds<Dim>> boxes;
    for (const auto& w : walls) boxes.push_back(w->bounds());
    if (walls.empty()) return {};
    return [walls, boxes, depth](const Vec<Dim>& x) {
        for (std::size_t w = 0; w < walls.size(); ++w)
            if ((x - boxes[w].lo).minCoeff() >= 0 && (boxes[w].hi - x).minCoeff() >= 0 &&
                walls[w]->signedDistance(x) < -depth)
                return true;
        return false;
    };
}

template <int Dim>
std::function<Real(const Vec<Dim>&)>
GeometryDict::wallDistance(std::vector<std::string>* skipped) const
{
    const auto walls = wallShapes<Dim>(dict_.subDict("regions"), caseDir_, dx_, skipped);
    if (walls.empty()) return {};
    return [walls](const Vec<Dim>& x) {
        Real d = std::numeric_limits<Real>::max();
        for (const auto& w : walls) d = std::min(d, w->signedDistance(x));
        return std::max(d, Real(0));
    };
}

template <int Dim>
ParticleSet<Dim> toParticleSet(const GeneratedParticles<Dim>& g, const eos::Tait& eos)
{
    ParticleSet<Dim> ps;
    const Real rho0 = eos.rho0();
    for (std::size_t n = 0; n < g.size(); ++n)
    {
        const bool fluid = g.type[n] == ParticleType::Fluid;
        const Real head = rho0 * g.gravity[n] * g.depth[n];
        const Real rho = fluid && g.gravity[n] > 0 ? eos.density(eos.p0() + head) : rho0;
        Real m = fluid ? rho : rho0;
        if (g.volume[n] > 0) m *= g.volume[n];
        else
            for (int k = 0; k < Dim; ++k) m *= g.dx;
        ps.addReal(g.x[n], g.v[n], rho, m, g.type[n]);
        ps.p.back() = eos.p0() + (fluid ? head : 0.0);
    }
    return ps;
}

template <int Dim>
std::string regionSummary(const GeneratedParticles<Dim>& g)
{
    std::string s;
    for (std::size_t r = 0; r < g.regionNames.size(); ++r)
    {
        char line[200];
        std::snprintf(line, sizeof line, "  %-20s %-6s %10zu particles\n",
                      g.regionNames[r].c_str(), g.regionTypes[r].c_str(), g.regionCounts[r]);
        s += line;
    }
    char total[120];
    std::snprintf(total, sizeof total, "  %-27s %10zu particles (%dD, dx %g)\n", "total",
                  g.size(), Dim, g.dx);
    return s + total;
}

template <int Dim>
fs::path writeParticles(const fs::path& caseDir, const std::string& caseName,
                        const GeneratedParticles<Dim>& g, const ParticleSet<Dim>& ps)
{
    io::VtpWriter writer(caseDir / "sphParticles", caseName);
    writer.write(ps, 0.0, {{"region", 1, std::vector<double>(g.region.begin(), g.region.end())}});
    return caseDir / "sphParticles" / writer.written().back().second;
}

#define SPH_GEOMETRY_INSTANTIATE(D)                                                              \
    template GeneratedParticles<D> GeometryDict::generate<D>() const;                           \
    template std::function<bool(const Vec<D>&)> GeometryDict::insideWalls<D>(                     \
        std::vector<std::string>*, Real) const;                                                  \
    template std::function<Real(const Vec<D>&)> GeometryDict::wallDistance<D>(                    \
        std::vector<std::string>*) const;                                                        \
    template ParticleSet<D> toParticleSet(const GeneratedParticles<D>&, const eos::Tait&);       \
    template std::string regionSummary(const GeneratedParticles<D>&);                            \
    template fs::path writeParticles(const fs::path&, const std::string&,                        \
                                     const GeneratedParticles<D>&, const ParticleSet<D>&);
SPH_GEOMETRY_INSTANTIATE(2)
SPH_GEOMETRY_INSTANTIATE(3)

} // namespace sph::geometry
