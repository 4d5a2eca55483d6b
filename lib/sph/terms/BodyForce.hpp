// BodyForce: a uniform body force per unit mass f, the f_i of the seed paper's eq. (4)
// (gravity, or the pressure-gradient surrogate that drives Poiseuille flow).
// A per-particle term: it adds f once to each particle's acceleration, outside the pair loop.
//
// Usage (constant/channelProperties):  bodyForce (6.25e-5 0);
#pragma once

#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

template <int Dim>
class BodyForce
{
public:
    static constexpr const char* name = "bodyForce";
    static constexpr unsigned hooks = hook::particle;
    static std::vector<std::string> keywords() { return {}; }

    explicit BodyForce(const Vec<Dim>& force) : force_(force) {}

    static BodyForce fromCase(const TermContext<Dim>& c) { return BodyForce(c.bodyForce); }

    void particle(std::size_t /*i*/, Rates<Dim>& rates) const { rates.dvdt += force_; }

    const Vec<Dim>& force() const { return force_; }
    void setForce(const Vec<Dim>& f) { force_ = f; }

private:
    Vec<Dim> force_;
};

} // namespace sph::terms
