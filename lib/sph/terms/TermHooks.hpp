// The hooks a term may declare in its 'static constexpr unsigned hooks' (see TermList.hpp for
// the whole contract of a term, which the scene checks at compile time).
#pragma once

namespace sph::terms
{

// The hooks a term declares (its 'hooks' bit set).
namespace hook
{
enum : unsigned
{
    pair = 1u,            // a sum over neighbours
    particle = 2u,        // a per-particle contribution (a body force)
    finish = 4u,          // per particle, after its pair sums
    needsW = 8u,          // its pair sum reads the kernel value W(r)
    changesDensity = 16u, // its pair sum changes d rho/dt only
    check = 32u           // checks the particle set at set-up (what the term needs of it)
};
} // namespace hook

} // namespace sph::terms
