// MemoryUse: the bytes a scene, its integrator and the time loop hold per particle, field by
// field, as allocated (capacity, not size). Each application logs it after its first step
// ("Memory  : ..."), so a user sees what the Model switched on costs; the table of every
// application's fields is benchmarks/modelCost (issue 6, "each scene pays only for the physics
// it uses").
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace sph
{

struct FieldBytes
{
    std::string name;
    std::size_t bytes = 0;
};

// One group of fields (the particles', the rates, the integrator's state, ...).
struct MemoryGroup
{
    std::string name;
    std::vector<FieldBytes> fields;

    template <class T>
    void add(const std::string& field, const std::vector<T>& v)
    {
        if (v.capacity() > 0) fields.push_back({field, v.capacity() * sizeof(T)});
    }
    std::size_t bytes() const
    {
        std::size_t b = 0;
        for (const auto& f : fields) b += f.bytes;
        return b;
    }
};

using MemoryUse = std::vector<MemoryGroup>;

// "254 bytes per particle: particles 96 (x 16, v 16, ...), rates 40 (...), ..." for n particles.
inline std::string describeMemory(const MemoryUse& use, std::size_t n)
{
    if (n == 0) return "no particles";
    auto perParticle = [n](std::size_t bytes) {
        char b[32];
        std::snprintf(b, sizeof b, "%.3g", static_cast<double>(bytes) / static_cast<double>(n));
        return std::string(b);
    };
    std::size_t total = 0;
    for (const auto& g : use) total += g.bytes();
    std::string s = perParticle(total) + " bytes per particle:";
    bool firstGroup = true;
    for (const auto& g : use)
    {
        if (g.fields.empty()) continue;
        s += (firstGroup ? " " : ", ") + g.name + " " + perParticle(g.bytes()) + " (";
        firstGroup = false;
        for (std::size_t k = 0; k < g.fields.size(); ++k)
            s += (k ? " " : "") + g.fields[k].name + " " + perParticle(g.fields[k].bytes);
        s += ")";
    }
    return s;
}

} // namespace sph
