// Basic numeric types shared by the whole library. The core is written for any dimension
// (template<int Dim>); the seed paper's cases are 2D.
#pragma once

#include <Eigen/Core>

// The fused pair loop calls every listed term per pair through small forwarding functions.
// Whether they are inlined is the compiler's heuristic: with the optional terms added to
// poiseuilleSPH's Model GCC 12 left the pair sum a function call per pair (perf: +55% on the
// ghost-wall tutorial), while the periodic hill's nine terms were inlined. So they are forced.
#if defined(__GNUC__) || defined(__clang__)
#define SPH_ALWAYS_INLINE inline __attribute__((always_inline))
#define SPH_LAMBDA_INLINE __attribute__((always_inline))  // after a lambda's parameter list
#else
#define SPH_ALWAYS_INLINE inline
#define SPH_LAMBDA_INLINE
#endif

namespace sph
{

using Real = double;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Tensor = Eigen::Matrix<Real, Dim, Dim>;

} // namespace sph
