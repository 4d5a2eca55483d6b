// Laminar flow in a straight duct of rectangular cross-section 0 < y < a, 0 < z < b, driven by
// a uniform body force F along the duct (x), walls at rest, kinematic viscosity nu: the
// solution u(y, z) of nu (u_yy + u_zz) = -F with u = 0 on the walls (White, Viscous Fluid Flow,
// 3rd ed. 2006, §3-3.3, eqs. (3-47)-(3-48), there with half-widths and -dp/dx = rho F).
// Steady, as the plane channel plus a harmonic correction that brings it to 0 at z = 0 and b:
//   u(y,z) = F/(2 nu) y (a - y)
//            - 4 F a^2/(nu pi^3) sum_{m odd} sin(m pi y/a) / m^3
//                                  cosh(m pi (z - b/2)/a) / cosh(m pi b/(2a)),
// and the same with y, z (and a, b) swapped; the series in the direction whose walls are
// farther from the point (relative to the side) is summed, as its terms fall fastest
// (exp(-m pi d / a), d the distance from the nearer of the walls the cosh ratio is about).
// Mean speed (the series integrated over the section, White eq. (3-48)):
//   u_mean = F a^2/(12 nu) [1 - 192 a/(pi^5 b) sum_{m odd} tanh(m pi b/(2a)) / m^5].
// Start-up from rest (the double sine series of the Poisson problem, each mode decaying at its
// own rate lambda_mn = pi^2 (m^2/a^2 + n^2/b^2)):
//   u(y,z,t) = u(y,z) - sum_{m,n odd} 16 F/(nu pi^2 m n lambda_mn) sin(m pi y/a) sin(n pi z/b)
//                                      exp(-nu lambda_mn t).
// Truncation: every series is summed until the bound of what is left (the next term's
// magnitude times a geometric factor for the terms after it) is below 1e-15 F a^2/nu (about
// 1e-14 of the centre speed of a square duct; the mean's bracket to 1e-15), at most 10^5 terms
// per sum (the start-up series needs t > 0; at nu t / a^2 = 1e-4 some 10^4 terms).
// For a square (a = b) the mean is 0.4770 of the centre speed (u_max/u_mean = 2.096: Shah &
// London 1978; Spiga & Morini 1994, Int. Comm. Heat Mass Transfer 21, 469). Tested in
// tests/unit/analytic/testRectangularDuct.cpp.
#pragma once

#include <algorithm>
#include <cmath>

namespace sph::analytic
{

namespace ductDetail
{
// cosh(p) / cosh(q) for |p| <= q without overflow.
inline double coshRatio(double p, double q)
{
    const double ap = std::abs(p);
    return std::exp(ap - q) * (1.0 + std::exp(-2.0 * ap)) / (1.0 + std::exp(-2.0 * q));
}

// The plane channel across y (0 < y < a) minus its harmonic correction, the point at z in
// (0, b): the steady series above.
inline double steadySeries(double y, double z, double a, double b, double F, double nu)
{
    double u = F / (2.0 * nu) * y * (a - y);
    const double scale = 4.0 * F * a * a / (nu * M_PI * M_PI * M_PI);
    const double d = std::min(z, b - z);                  // from the nearer z wall
    const double r = std::exp(-2.0 * M_PI * d / a);       // term ratio bound (odd m step 2)
    const double floor = 1e-15 * F * a * a / nu;
    for (int k = 0; k < 100000; ++k)
    {
        const double m = 2.0 * k + 1.0;
        const double ratio = coshRatio(m * M_PI * (z - 0.5 * b) / a, m * M_PI * 0.5 * b / a);
        const double term = scale / (m * m * m) * ratio;
        u -= term * std::sin(m * M_PI * y / a);
        if (term / (1.0 - r) < floor) break;
    }
    return u;
}
} // namespace ductDetail

// Steady speed at (y, z) of the section 0 <= y <= a, 0 <= z <= b (0 on and outside the walls).
inline double ductVelocity(double y, double z, double a, double b, double F, double nu)
{
    if (!(y > 0 && y < a && z > 0 && z < b)) return 0.0;
    // Sum across the direction whose cosh ratios fall fastest at this point.
    const double alongZ = std::min(z, b - z) / a, alongY = std::min(y, a - y) / b;
    return alongZ >= alongY ? ductDetail::steadySeries(y, z, a, b, F, nu)
                            : ductDetail::steadySeries(z, y, b, a, F, nu);
}

// Steady mean speed over the section (White eq. (3-48)).
inline double ductMeanVelocity(double a, double b, double F, double nu)
{
    double sum = 0;
    for (int k = 0; k < 100000; ++k)
    {
        const double m = 2.0 * k + 1.0, m5 = m * m * m * m * m;
        const double term = std::tanh(m * M_PI * b / (2.0 * a)) / m5;
        sum += term;
        if (192.0 * a / (std::pow(M_PI, 5) * b) * term < 1e-15) break;  // of the bracket
    }
    return F * a * a / (12.0 * nu) * (1.0 - 192.0 * a / (std::pow(M_PI, 5) * b) * sum);
}

// Start-up from rest under F switched on at t = 0: the speed at (y, z) at time t > 0.
inline double ductVelocity(double y, double z, double t, double a, double b, double F, double nu)
{
    double u = ductVelocity(y, z, a, b, F, nu);
    if (!(y > 0 && y < a && z > 0 && z < b)) return 0.0;
    const double floor = 1e-15 * F * a * a / nu;
    for (int i = 0; i < 100000; ++i)
    {
        const double m = 2.0 * i + 1.0;
        const double sy = std::sin(m * M_PI * y / a);
        bool anyAbove = false;
        for (int j = 0; j < 100000; ++j)
        {
            const double n = 2.0 * j + 1.0;
            const double lambda = M_PI * M_PI * (m * m / (a * a) + n * n / (b * b));
            const double e = std::exp(-nu * lambda * t);
            const double amplitude = 16.0 * F / (nu * M_PI * M_PI * m * n * lambda);
            // The terms after this one along n fall at least by e^{-8 nu pi^2 t / b^2} (n -> n+2)
            // and by n/(n+2) < 1: bounded by a geometric tail (or by the count left, if t tiny).
            const double step = std::exp(-8.0 * nu * M_PI * M_PI * t / (b * b));
            const double tail = amplitude * e / std::max(1.0 - step, 1e-5);
            u -= amplitude * sy * std::sin(n * M_PI * z / b) * e;
            if (j == 0 && tail >= floor) anyAbove = true;
            if (tail < floor) break;
        }
        if (!anyAbove && i > 0) break;
    }
    return u;
}

} // namespace sph::analytic
