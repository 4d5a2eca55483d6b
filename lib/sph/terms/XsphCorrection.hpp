// XsphCorrection: Monaghan's XSPH particle-motion correction, seed paper eq. (22),
//   dr_i/dt = v_i + epsilon sum_j 2 m_j (v_j - v_i) / (rho_i + rho_j) W_ij,
// 0 <= epsilon <= 1. Only the position moves with the smoothed velocity; v itself, and so the
// momentum, is unchanged (PHYSICS-NOTES). A scene whose Model lists this term stores the correction (XsphRate).
//
// Usage (system/sphSchemes):  xsph 0.5;    // epsilon; 0 or off switches it off
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <vector>

namespace sph::terms
{

class XsphCorrection
{
public:
    static constexpr const char* name = "xsph";
    static constexpr unsigned hooks = hook::pair | hook::needsW;
    static std::vector<std::string> keywords() { return {"xsph"}; }
    template <int D>
    using Rate = XsphRate<D>;

    explicit XsphCorrection(Real epsilon) : epsilon_(epsilon) {}

    template <int Dim>
    static XsphCorrection fromCase(const TermContext<Dim>& c)
    {
        Real eps = 0;
        if (c.schemes && c.schemes->found("xsph"))
        {
            const auto& tokens = c.schemes->tokens("xsph");
            if (tokens.size() == 1 && tokens[0].text == "off") eps = 0;
            else eps = c.schemes->getInRange("xsph", 0.0, 1.0);
        }
        return XsphCorrection(eps);
    }

    template <int Dim>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              XsphRate<Dim>& rates) const
    {
        if (epsilon_ == 0.0) return;
        rates.xsph += (epsilon_ * 2.0 * f.m[j] / (f.rho[i] + f.rho[j]) * g.W) * (f.v[j] - f.v[i]);
    }

    Real epsilon() const { return epsilon_; }
    bool active() const { return epsilon_ > 0; }

private:
    Real epsilon_;
};

} // namespace sph::terms
