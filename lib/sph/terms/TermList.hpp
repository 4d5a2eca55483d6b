// TermList: a compile-time list of terms evaluated together inside ONE neighbour loop
// (a C++17 fold expression over the pack). A term a scene's Model does not list is not in
// that scene's binary and costs nothing; W(r) is evaluated only if some listed term needs it.
//
// A term provides any of
//   void pair(const FieldView<Dim>&, i, j, const PairGeometry<Dim>&, Rates<Dim>&) const;
//   void particle(i, Rates<Dim>&) const;        // once per particle, outside the pair loop
//   void finish(const Fields&, i, Rates&) const; // once per particle after all pair sums,
//                                                // with the fields (e.g. the Jaumann stress rate
//                                                // from the summed velocity gradient)
// and declares 'static constexpr bool needsW' if it has pair(); a pair term that changes only
// the density declares 'static constexpr bool changesDensity = true' (a particle that does not
// move gets only those). The field view may be a
// scene's extension of FieldView (SolidFieldView adds the stress tensors), the rates an
// extension of Rates; a term takes the most general types it needs.
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"

#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace sph::terms
{

namespace detail
{
template <class T, class = void>
struct HasPair : std::false_type {};
template <class T>
struct HasPair<T, std::void_t<decltype(T::needsW)>> : std::true_type {};

template <class T, class = void>
struct HasParticle : std::false_type {};
template <class T>
struct HasParticle<T, std::void_t<decltype(&T::particle)>> : std::true_type {};

template <class T, class F, class R, class = void>
struct HasFinish : std::false_type {};
template <class T, class F, class R>
struct HasFinish<T, F, R,
                 std::void_t<decltype(std::declval<const T&>().finish(
                     std::declval<const F&>(), std::size_t(), std::declval<R&>()))>>
    : std::true_type {};

template <class T>
constexpr bool needsW()
{
    if constexpr (HasPair<T>::value) return T::needsW;
    else return false;
}

template <class T, class = void>
struct HasActive : std::false_type {};
template <class T>
struct HasActive<T, std::void_t<decltype(std::declval<const T&>().active())>> : std::true_type {};

// A term that needs W(r) and is switched on in this case (a term without active() always is).
template <class T>
bool wantsW(const T& term)
{
    if constexpr (!needsW<T>()) return false;
    else if constexpr (HasActive<T>::value) return term.active();
    else return true;
}

template <class T, class = void>
struct ChangesDensity : std::false_type {};
template <class T>
struct ChangesDensity<T, std::void_t<decltype(T::changesDensity)>>
    : std::bool_constant<T::changesDensity> {};
} // namespace detail

template <class... Terms>
class TermList
{
public:
    static constexpr bool needsW = (detail::needsW<Terms>() || ... || false);

    explicit TermList(Terms... terms) : terms_(std::move(terms)...) {}

    // Each listed term builds itself from the case.
    template <int Dim>
    static TermList fromCase(const TermContext<Dim>& c)
    {
        return TermList(Terms::fromCase(c)...);
    }

    template <class T>
    static constexpr bool has() { return (std::is_same_v<T, Terms> || ...); }

    // Every listed term's pair sum for the pair (i, j): a fold over the terms, forced inline into
    // the neighbour loop (SPH_ALWAYS_INLINE) so the loop has no call per pair.
    template <class F, int Dim, class R>
    SPH_ALWAYS_INLINE void pair(const F& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
                                R& rates) const
    {
        pairAll(f, i, j, g, rates, std::index_sequence_for<Terms...>{});
    }

    // Only the terms that change the density (static constexpr bool changesDensity = true):
    // all a particle that does not move needs (a wall layer evolving its density).
    template <class F, int Dim, class R>
    SPH_ALWAYS_INLINE void densityPair(const F& f, std::size_t i, std::size_t j,
                                       const PairGeometry<Dim>& g, R& rates) const
    {
        densityPairAll(f, i, j, g, rates, std::index_sequence_for<Terms...>{});
    }

    // Whether some listed term needs W(r) in this case: with XSPH and artificial stress both off
    // the loop skips the kernel value.
    bool wantsW() const
    {
        return std::apply([](const auto&... term) { return (detail::wantsW(term) || ... || false); },
                          terms_);
    }

    template <class R>
    void particle(std::size_t i, R& rates) const
    {
        std::apply([&](const auto&... term) { (particleOne(term, i, rates), ...); }, terms_);
    }

    // After the pair loop of particle i: the terms that finish a particle from its sums.
    template <class F, class R>
    void finish(const F& f, std::size_t i, R& rates) const
    {
        std::apply([&](const auto&... term) { (finishOne(term, f, i, rates), ...); }, terms_);
    }

    template <class T>
    T& get() { return std::get<T>(terms_); }
    template <class T>
    const T& get() const { return std::get<T>(terms_); }

    // Names of the listed terms, for logs and the "terms compiled in" table.
    static std::string names()
    {
        std::string s;
        ((s += (s.empty() ? "" : " "), s += Terms::name), ...);
        return s;
    }

private:
    template <class F, int Dim, class R, std::size_t... I>
    SPH_ALWAYS_INLINE void pairAll(const F& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
                                   R& rates, std::index_sequence<I...>) const
    {
        (pairOne(std::get<I>(terms_), f, i, j, g, rates), ...);
    }

    template <class F, int Dim, class R, std::size_t... I>
    SPH_ALWAYS_INLINE void densityPairAll(const F& f, std::size_t i, std::size_t j,
                                          const PairGeometry<Dim>& g, R& rates,
                                          std::index_sequence<I...>) const
    {
        (densityPairOne(std::get<I>(terms_), f, i, j, g, rates), ...);
    }

    template <class T, class F, int Dim, class R>
    SPH_ALWAYS_INLINE static void pairOne(const T& term, const F& f, std::size_t i, std::size_t j,
                                          const PairGeometry<Dim>& g, R& rates)
    {
        if constexpr (detail::HasPair<T>::value) term.pair(f, i, j, g, rates);
    }

    template <class T, class F, int Dim, class R>
    SPH_ALWAYS_INLINE static void densityPairOne(const T& term, const F& f, std::size_t i,
                                                 std::size_t j, const PairGeometry<Dim>& g, R& rates)
    {
        if constexpr (detail::ChangesDensity<T>::value) term.pair(f, i, j, g, rates);
    }

    template <class T, class R>
    static void particleOne(const T& term, std::size_t i, R& rates)
    {
        if constexpr (detail::HasParticle<T>::value) term.particle(i, rates);
    }

    template <class T, class F, class R>
    static void finishOne(const T& term, const F& f, std::size_t i, R& rates)
    {
        if constexpr (detail::HasFinish<T, F, R>::value) term.finish(f, i, rates);
    }

    std::tuple<Terms...> terms_;
};

} // namespace sph::terms
