// flattenRateField / unflattenRateField: one vector field of every rate record (dvdt, xsph, the
// transport velocity's a_b), its Dim components particle after particle, as a checkpoint holds
// it, and back: the integrators' saveState/restoreState.
#pragma once

#include <cstddef>
#include <vector>

namespace sph::integrators
{

template <int Dim, class Rates, class Field>
std::vector<double> flattenRateField(const std::vector<Rates>& F, Field field)
{
    std::vector<double> values;
    values.reserve(Dim * F.size());
    for (const auto& r : F)
        for (int k = 0; k < Dim; ++k) values.push_back(field(r)[k]);
    return values;
}

template <int Dim, class Rates, class Field>
void unflattenRateField(const std::vector<double>& values, std::vector<Rates>& F, Field field)
{
    for (std::size_t i = 0; i < F.size(); ++i)
        for (int k = 0; k < Dim; ++k) field(F[i])[k] = values[Dim * i + k];
}

} // namespace sph::integrators
