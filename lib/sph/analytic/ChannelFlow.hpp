// Analytic start-up solutions of the two channel flows (Morris, Fox & Zhu 1997, J. Comput.
// Phys. 136, 214-226, eqs. (21)-(22)), walls at y = 0 and y = L, fluid at rest at t = 0.
// Shared by the tests, the validation utility and the benchmarks.
//
// Couette, upper plate moving at U0 from t = 0:
//   u(y,t) = U0 y/L + sum_{n>=1} 2 U0 (-1)^n / (n pi) sin(n pi y/L) exp(-n^2 pi^2 nu t / L^2)
// Poiseuille, body force F from t = 0:
//   u(y,t) = F/(2 nu) y (L - y)
//            - sum_{n>=0} 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)
// The series are summed until the exponential factor drops below 1e-17 (t > 0), at most 10^5
// terms: at short times (nu t / L^2 ~ 1e-9) that many are needed, so the mode numbers and their
// powers are floating point (n^2 and k^3 overflow an int from n = 46341 and k = 1291).
#pragma once

#include <cmath>

namespace sph::analytic
{

inline double couetteVelocity(double y, double t, double L, double U0, double nu)
{
    double u = U0 * y / L;
    const double decay = M_PI * M_PI * nu * t / (L * L);
    for (int n = 1; n < 100000; ++n)
    {
        const double dn = n;
        const double e = std::exp(-dn * dn * decay);
        if (e < 1e-17 && n > 2) break;
        u += 2.0 * U0 * ((n % 2) ? -1.0 : 1.0) / (dn * M_PI) * std::sin(dn * M_PI * y / L) * e;
    }
    return u;
}

inline double poiseuilleVelocity(double y, double t, double L, double F, double nu)
{
    double u = F / (2.0 * nu) * y * (L - y);
    const double decay = M_PI * M_PI * nu * t / (L * L);
    for (int n = 0; n < 100000; ++n)
    {
        const double k = 2.0 * n + 1.0;
        const double e = std::exp(-k * k * decay);
        if (e < 1e-17 && n > 2) break;
        u -= 4.0 * F * L * L / (nu * M_PI * M_PI * M_PI * k * k * k) * std::sin(k * M_PI * y / L) *
             e;
    }
    return u;
}

// Steady centre-line speed of Poiseuille flow, F L^2 / (8 nu).
inline double poiseuilleCentreSpeed(double L, double F, double nu) { return F * L * L / (8.0 * nu); }

} // namespace sph::analytic
