// Basic numeric types shared by the whole library. The core is written for any dimension
// (template<int Dim>); the seed paper's cases are 2D.
#pragma once

#include <Eigen/Core>

namespace sph
{

using Real = double;

template <int Dim>
using Vec = Eigen::Matrix<Real, Dim, 1>;

template <int Dim>
using Tensor = Eigen::Matrix<Real, Dim, Dim>;

} // namespace sph
