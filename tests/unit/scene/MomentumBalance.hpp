// The momentum balance of a scene, for tests: sum_i m_i v_i, and how far the rates are from
// keeping it, |sum_i m_i dv_i/dt| / sum_i m_i |dv_i/dt| (0 to round-off when every pair term is
// antisymmetric and no body force acts; infinite when no particle accelerates, so a test of it
// cannot pass vacuously).
#pragma once

#include "sph/particles/ParticleSet.hpp"

#include <limits>

namespace sph::test
{

template <int Dim>
struct Momentum
{
    Vec<Dim> total = Vec<Dim>::Zero();  // sum m v
    double magnitudes = 0;              // sum m |v|
};

template <int Dim>
Momentum<Dim> momentumOf(const ParticleSet<Dim>& ps)
{
    Momentum<Dim> p;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        p.total += ps.m[i] * ps.v[i];
        p.magnitudes += ps.m[i] * ps.v[i].norm();
    }
    return p;
}

template <class Scene>
double forceImbalance(const Scene& scene)
{
    const auto& ps = scene.particles();
    Vec<Scene::Dim> total = Vec<Scene::Dim>::Zero();
    double scale = 0;
    for (std::size_t i = 0; i < ps.realCount(); ++i)
    {
        total += ps.m[i] * scene.rates()[i].dvdt;
        scale += ps.m[i] * scene.rates()[i].dvdt.norm();
    }
    return scale > 0 ? total.norm() / scale : std::numeric_limits<double>::infinity();
}

} // namespace sph::test
