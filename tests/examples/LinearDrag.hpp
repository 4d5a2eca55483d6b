// Example of a new term (lib/sph/README.md): a linear drag towards rest, dv_i/dt += -k v_i (the
// Darcy term of a porous medium). Its contract: name, hooks, keywords, fromCase, the hook itself.
// Usage (system/sphSchemes):  linearDrag 0.5;   // k [1/s]
#pragma once

#include "sph/terms/TermList.hpp"

struct LinearDrag
{
    static constexpr const char* name = "linearDrag";
    static constexpr unsigned hooks = sph::terms::hook::finish;  // after the pair sums, per particle
    static std::vector<std::string> keywords() { return {"linearDrag"}; }
    template <int Dim>
    static LinearDrag fromCase(const sph::terms::TermContext<Dim>& c)
    {
        return {c.schemes && c.schemes->found("linearDrag") ? c.schemes->getPositive("linearDrag") : 0.0};
    }
    template <class Fields, int Dim>
    void finish(const Fields& f, std::size_t i, sph::terms::Rates<Dim>& rates) const
    {
        rates.dvdt -= k * f.v[i];
    }
    double k;
};
