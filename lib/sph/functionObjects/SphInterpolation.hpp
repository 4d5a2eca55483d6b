// SphInterpolation: the velocity at arbitrary points by the SPH interpolant of the seed paper's
// eq. (1), normalised by the Shepard sum,
//   u(x) = sum_j V_j u_j W(x - x_j, h) / sum_j V_j W(x - x_j, h),   V_j = m_j / rho_j,
// over the fluid AND the boundary particles (these carry the wall's velocity, 0 for a static
// wall), so that near a wall the interpolant sees the no-slip condition as the scheme does.
// Without the Shepard division a probe near a wall would read low by the missing kernel mass.
// Used for sampling lines (profiles, the near-wall velocity), never inside the time step.
#pragma once

#include "sph/neighbour/CellList.hpp"
#include "sph/neighbour/Domain.hpp"
#include "sph/particles/ParticleSet.hpp"

#include <optional>
#include <vector>

namespace sph::functionObjects
{

template <int Dim, class Kernel>
class SphInterpolation
{
public:
    SphInterpolation(const ParticleSet<Dim>& ps, const Domain<Dim>& domain, const Kernel& kernel)
        : ps_(ps), domain_(domain), kernel_(kernel)
    {
        cells_.build(ps.x, ps.realCount(), domain, kernel.support());
    }

    // Velocity at x; empty if no particle is within the kernel support.
    std::optional<Vec<Dim>> velocity(Vec<Dim> x) const
    {
        domain_.wrap(x);
        const Real support2 = kernel_.support() * kernel_.support();
        Vec<Dim> sum = Vec<Dim>::Zero();
        Real shepard = 0;
        cells_.forEachCandidate(cells_.cellIndex(x), [&](std::size_t j) {
            const Real r2 = domain_.separation(x, ps_.x[j]).squaredNorm();
            if (r2 >= support2) return;
            const Real w = ps_.m[j] / ps_.rho[j] * kernel_.value(std::sqrt(r2));
            sum += w * ps_.v[j];
            shepard += w;
        });
        if (shepard <= 0) return std::nullopt;
        return Vec<Dim>(sum / shepard);
    }

private:
    const ParticleSet<Dim>& ps_;
    const Domain<Dim>& domain_;
    const Kernel& kernel_;
    CellList<Dim> cells_;
};

} // namespace sph::functionObjects
