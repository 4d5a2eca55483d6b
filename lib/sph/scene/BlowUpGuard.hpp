// BlowUpGuard: a cheap check after every step that the state is still physical. It stops the
// run at the first particle whose position, velocity or density is not finite, whose density
// left the band [rhoMin, rhoMax], which crossed a wall, or (a fluid particle) which left the
// domain box by more than the box's own size along a non-periodic axis (or at all along a
// periodic one), and says which particle, where, which quantity, and what its nearest
// neighbours look like. The time-step collapse floor is TimeLoop's (RunControl::minDeltaT).
#pragma once

#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace sph
{

template <int Dim>
class BlowUpGuard
{
public:
    BlowUpGuard(Real rhoMin, Real rhoMax) : rhoMin_(rhoMin), rhoMax_(rhoMax) {}

    // Fluid particles must stay in this box: along periodic axes exactly in it, along the others
    // within one box size of it (free surfaces may splash above an open tank). Not set: no check.
    void setDomain(const Domain<Dim>& domain)
    {
        hasDomain_ = true;
        for (int a = 0; a < Dim; ++a)
        {
            const Real margin = domain.periodic[a] ? 0.0 : domain.length(a);
            lower_[a] = domain.lower[a] - margin;
            upper_[a] = domain.upper[a] + margin;
        }
    }

    // The first failure found, as a message, or nothing. 'crossed(x)' tells whether a position
    // is behind a wall.
    template <class CrossedWall>
    std::optional<std::string> check(const ParticleSet<Dim>& ps, CrossedWall&& crossed) const
    {
        const std::size_t n = ps.realCount();
        std::size_t bad = n;
        std::string what;
#pragma omp parallel for schedule(static) reduction(min : bad)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!ps.x[i].allFinite() || !ps.v[i].allFinite() || !std::isfinite(ps.rho[i]) ||
                ps.rho[i] < rhoMin_ || ps.rho[i] > rhoMax_ ||
                ((ps.type[i] == static_cast<int>(ParticleType::Fluid) ||
                  ps.type[i] == static_cast<int>(ParticleType::Solid)) &&
                 (crossed(ps.x[i]) || outside(ps.x[i]))))
                bad = std::min(bad, i);
        }
        if (bad == n) return std::nullopt;

        const std::size_t i = bad;
        if (!ps.x[i].allFinite()) what = "position is not finite";
        else if (!ps.v[i].allFinite()) what = "velocity is not finite";
        else if (!std::isfinite(ps.rho[i])) what = "density is not finite";
        else if (ps.rho[i] < rhoMin_ || ps.rho[i] > rhoMax_)
            what = "density " + fmt(ps.rho[i]) + " left the band [" + fmt(rhoMin_) + ", " +
                   fmt(rhoMax_) + "]";
        else if (crossed(ps.x[i])) what = "the particle crossed a wall";
        else what = "the particle left the domain " + vec(lower_) + " - " + vec(upper_);
        return diagnose(ps, i, what);
    }

    // The message for particle i failing by 'what': the particle and its nearest neighbours.
    static std::string diagnose(const ParticleSet<Dim>& ps, std::size_t i, const std::string& what)
    {
        std::ostringstream s;
        s << "particle id " << ps.id[i] << " (" << typeName(ps.type[i]) << ") failed: " << what
          << "\n    " << describe(ps, i) << "\n    nearest neighbours:";
        std::vector<std::pair<Real, std::size_t>> near;
        for (std::size_t j = 0; j < ps.size(); ++j)
            if (j != i && ps.x[j].allFinite() && ps.x[i].allFinite())
                near.emplace_back((ps.x[j] - ps.x[i]).norm(), j);
        const std::size_t k = std::min<std::size_t>(5, near.size());
        std::partial_sort(near.begin(), near.begin() + k, near.end());
        for (std::size_t a = 0; a < k; ++a)
            s << "\n      " << describe(ps, near[a].second) << "  distance " << fmt(near[a].first);
        return s.str();
    }

private:
    bool outside(const Vec<Dim>& x) const
    {
        if (!hasDomain_) return false;
        for (int a = 0; a < Dim; ++a)
            if (x[a] < lower_[a] || x[a] > upper_[a]) return true;
        return false;
    }

    static std::string fmt(double v)
    {
        std::ostringstream s;
        s.precision(6);
        s << v;
        return s.str();
    }
    static std::string vec(const Vec<Dim>& a)
    {
        std::string s = "(";
        for (int d = 0; d < Dim; ++d) s += (d ? " " : "") + fmt(a[d]);
        return s + ")";
    }
    static const char* typeName(int t)
    {
        switch (t)
        {
        case 0: return "fluid";
        case 1: return "wall";
        case 2: return "ghost";
        case 3: return "wall interface";
        case 4: return "solid";
        case 5: return "fixed solid";
        default: return "unknown";
        }
    }
    static std::string describe(const ParticleSet<Dim>& ps, std::size_t i)
    {
        return "id " + std::to_string(ps.id[i]) + " " + typeName(ps.type[i]) + "  x = " +
               vec(ps.x[i]) + "  U = " + vec(ps.v[i]) + "  rho = " + fmt(ps.rho[i]) +
               "  p = " + fmt(ps.p[i]);
    }

    Real rhoMin_, rhoMax_;
    bool hasDomain_ = false;
    Vec<Dim> lower_ = Vec<Dim>::Zero(), upper_ = Vec<Dim>::Zero();
};

} // namespace sph
