// The term contract (terms/TermList.hpp) is checked at compile time: a Scene built from a Model
// whose term misspells a hook, or has one it does not declare, must not compile, and the error
// names the hook. CTest builds this file once per CONTRACT_CASE_* (tests/CMakeLists.txt) and looks
// for the message; without a case it is the well-formed term, which must compile.
#include "sph/boundary/FixedParticles.hpp"
#include "sph/eos/Tait.hpp"
#include "sph/integrators/PredictorCorrector.hpp"
#include "sph/kernels/CubicSpline.hpp"
#include "sph/scene/FluidScene.hpp"
#include "sph/terms/ContinuityEquation.hpp"
#include "sph/terms/TermList.hpp"

namespace
{
using namespace sph;

// A drag towards rest, -k v_i, as a per-particle term (the shape of a new term).
struct LinearDrag
{
    static constexpr const char* name = "linearDrag";
#if defined(CONTRACT_CASE_misspeltParticle) || defined(CONTRACT_CASE_undeclaredParticle)
    static constexpr unsigned hooks = terms::hook::finish;
#else
    static constexpr unsigned hooks = terms::hook::particle;
#endif
    static std::vector<std::string> keywords() { return {"linearDrag"}; }
    template <int Dim>
    static LinearDrag fromCase(const terms::TermContext<Dim>&) { return {}; }

#if defined(CONTRACT_CASE_misspeltParticle)
    void finsh(std::size_t, terms::Rates<2>& r) const { r.dvdt *= 0.5; }  // misspelt: 'finish'
#else
    void particle(std::size_t, terms::Rates<2>& r) const { r.dvdt *= 0.5; }
#endif
};

// A pair term whose hook is misspelt ('pairs'), or present but not declared.
struct Misspelt
{
    static constexpr const char* name = "misspelt";
#if defined(CONTRACT_CASE_undeclaredPair)
    static constexpr unsigned hooks = terms::hook::particle;
    void particle(std::size_t, terms::Rates<2>&) const {}
#else
    static constexpr unsigned hooks = terms::hook::pair;
#endif
    static std::vector<std::string> keywords() { return {}; }
    template <int Dim>
    static Misspelt fromCase(const terms::TermContext<Dim>&) { return {}; }
    template <int Dim>
#if defined(CONTRACT_CASE_misspeltPair)
    void pairs(const terms::FieldView<Dim>&, std::size_t, std::size_t,
               const terms::PairGeometry<Dim>&, terms::Rates<Dim>&) const {}
#else
    void pair(const terms::FieldView<Dim>&, std::size_t, std::size_t,
              const terms::PairGeometry<Dim>&, terms::Rates<Dim>&) const {}
#endif
};

struct ContractModel
{
    static constexpr int dim = 2;
    using Kernel = kernels::CubicSpline<dim>;
    using Eos = eos::Tait;
    using Terms = terms::TermList<terms::ContinuityEquation, Misspelt, LinearDrag>;
    using Boundary = boundary::NoWalls<dim>;
    using Integrator = integrators::PredictorCorrector<dim>;
};
} // namespace

// Instantiating the scene runs the contract's static_asserts.
template class sph::Scene<ContractModel, sph::materials::WeaklyCompressibleFluid<ContractModel>>;
