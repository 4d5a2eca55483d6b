// HillProfile: the lower wall of the ERCOFTAC periodic hill (UFR 3-30; Mellen, Froehlich & Rodi
// 2000; Breuer et al. 2009), y_w(x), for a hill of height h and period 9h. The published
// polynomial is in millimetres for h = 28 mm; here it is evaluated in units of h and scaled, so
// any h works. The crest is at x = 0 (and 9h), the foot at 54/28 h; the bottom is flat between
// the feet and the second hill mirrors the first (y_w(x) = y_w(9h - x)).
// Source of the coefficients: ../shared/reference/periodic-hill-geometry.md (ERCOFTAC geom.dat).
#pragma once

#include "sph/core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace sph::modules
{

class HillProfile
{
public:
    static constexpr Real period = 9.0;        // in units of h
    static constexpr Real topWall = 3.035;     // flat top wall, in units of h
    static constexpr Real footPosition = 54.0 / 28.0;

    // 'flat': the lower wall at the crest height everywhere: a plane channel 2.035h wide with the
    // same walls, for checking the wall model against the analytic Poiseuille flow.
    explicit HillProfile(Real hillHeight = 1.0, bool flat = false) : h_(hillHeight), flat_(flat) {}

    bool flat() const { return flat_; }

    Real hillHeight() const { return h_; }
    Real length() const { return period * h_; }
    Real top() const { return topWall * h_; }

    // Lower-wall height y_w(x), x taken modulo the period.
    Real height(Real x) const { return flat_ ? h_ : h_ * evaluate(toMillimetres(x), false) / 28.0; }
    // Slope dy_w/dx.
    Real slope(Real x) const
    {
        if (flat_) return 0.0;
        const Real xm = toMillimetres(x);
        const Real sign = mirrored(x) ? -1.0 : 1.0;
        return sign * evaluate(xm, true);  // d(mm)/d(mm) = d(y/h)/d(x/h): dimensionless
    }

private:
    // Distance from the nearer crest in mm (the profile is symmetric about x = 4.5 h).
    Real toMillimetres(Real x) const
    {
        Real s = std::fmod(x / h_, period);
        if (s < 0) s += period;
        if (s > 0.5 * period) s = period - s;
        return 28.0 * s;
    }
    bool mirrored(Real x) const
    {
        Real s = std::fmod(x / h_, period);
        if (s < 0) s += period;
        return s > 0.5 * period;
    }

    // The piecewise cubic in mm, or its derivative (the min/max clips are flat where active).
    static Real evaluate(Real x, bool derivative)
    {
        struct Piece { Real upTo, a0, a1, a2, a3; };
        static constexpr Piece pieces[] = {
            {9.0, 28.0, 0.0, 6.775070969851e-3, -2.124527775800e-3},
            {14.0, 25.07355893131, 0.9754803562315, -0.1016116352781, 1.889794677828e-3},
            {20.0, 25.79601052357, 0.8206693007457, -9.055370274339e-2, 1.626510569859e-3},
            {30.0, 40.46435022819, -1.379581654948, 1.945884504128e-2, -2.070318932190e-4},
            {40.0, 17.92461334664, 0.8743920332081, -5.567361123058e-2, 6.277731764683e-4},
            {54.0, 56.39011190988, -2.010520359035, 1.644919857549e-2, 2.674976141766e-5}};
        if (x > 54.0) return 0.0;
        int k = 0;
        while (x > pieces[k].upTo) ++k;
        const Piece& c = pieces[k];
        const Real y = c.a0 + x * (c.a1 + x * (c.a2 + x * c.a3));
        const Real dy = c.a1 + x * (2 * c.a2 + x * 3 * c.a3);
        // The first piece is clipped at the crest height, the last at the floor.
        if (k == 0 && y > 28.0) return derivative ? 0.0 : 28.0;
        if (k == 5 && y < 0.0) return 0.0;
        return derivative ? dy : y;
    }

    Real h_;
    bool flat_ = false;
};

} // namespace sph::modules
