// TermList: a compile-time list of terms evaluated together inside ONE neighbour loop
// (a C++17 fold expression over the pack). A term a scene's Model does not list is not in
// that scene's binary and costs nothing; W(r) is evaluated only if some listed term needs it.
//
// The contract of a term (checked at compile time by checkContract, called by the scene with
// its field view F and rate record R; a hook that is declared but not callable, or callable but
// not declared, is a compile error naming the hook):
//   static constexpr const char* name;                 // for logs and tables
//   static constexpr unsigned hooks = hook::pair | ...; // the hooks it has, and their needs
//   static std::vector<std::string> keywords();         // the system/sphSchemes entries it reads
//   static T fromCase(const TermContext<Dim>&);         // builds itself from the case
//   template <int Dim> using Rate = SomeRate<Dim>;      // optional: a field of the rate record
// and, as its hooks declare,
//   hook::pair      void pair(const F&, i, j, const PairGeometry<Dim>&, R&) const;
//                   (+ hook::needsW if it reads W(r); + hook::changesDensity if it changes only
//                   the density: a particle that does not move gets only those)
//   hook::particle  void particle(i, R&) const;       // once per particle, outside the pair loop
//   hook::finish    void finish(const F&, i, R&) const; // once per particle after the pair sums
//                                                   // (the Jaumann stress rate from grad v)
//   hook::check     void check(const ParticleSet<Dim>&) const; // at set-up: throws FatalError
//                                                   // if the particles lack what it needs
// A term takes the most general field view and rate field it needs (FieldView<Dim>, Rates<Dim>,
// XsphRate<Dim>, ...): the scene's composed record converts to each.
//
// A term with an active() switch that the case turns off costs nothing per pair: the scene's
// loop runs inside withActive(fn), which asks each such term once and calls fn with an
// ActiveTerms whose pair sums fold over the terms that are on only (and read W(r) only if one of
// those needs it), fixed at compile time. For k switchable pair terms that is 2^k
// instantiations of the loop, one of which runs; a term off by its own switch adds nothing
// (its pair() returns first), so the sums are the same bit for bit.
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace sph::terms
{

namespace detail
{
template <class T, class = void>
struct DeclaresHooks : std::false_type {};
template <class T>
struct DeclaresHooks<T, std::void_t<decltype(T::hooks)>> : std::true_type {};

template <class T, class = void>
struct DeclaresKeywords : std::false_type {};
template <class T>
struct DeclaresKeywords<T, std::void_t<decltype(std::vector<std::string>(T::keywords()))>>
    : std::true_type {};

template <class T, class = void>
struct DeclaresName : std::false_type {};
template <class T>
struct DeclaresName<T, std::void_t<decltype(static_cast<const char*>(T::name))>> : std::true_type {};

template <class T, class F, class G, class R, class = void>
struct PairCallable : std::false_type {};
template <class T, class F, class G, class R>
struct PairCallable<T, F, G, R,
                    std::void_t<decltype(std::declval<const T&>().pair(
                        std::declval<const F&>(), std::size_t(), std::size_t(),
                        std::declval<const G&>(), std::declval<R&>()))>> : std::true_type {};

template <class T, class R, class = void>
struct ParticleCallable : std::false_type {};
template <class T, class R>
struct ParticleCallable<T, R,
                        std::void_t<decltype(std::declval<const T&>().particle(
                            std::size_t(), std::declval<R&>()))>> : std::true_type {};

template <class T, class F, class R, class = void>
struct FinishCallable : std::false_type {};
template <class T, class F, class R>
struct FinishCallable<T, F, R,
                      std::void_t<decltype(std::declval<const T&>().finish(
                          std::declval<const F&>(), std::size_t(), std::declval<R&>()))>>
    : std::true_type {};

template <class T, class P, class = void>
struct CheckCallable : std::false_type {};
template <class T, class P>
struct CheckCallable<T, P, std::void_t<decltype(std::declval<const T&>().check(std::declval<const P&>()))>>
    : std::true_type {};

template <class T>
constexpr bool declares(unsigned h)
{
    return (T::hooks & h) != 0;
}

template <class T, class = void>
struct HasActive : std::false_type {};
template <class T>
struct HasActive<T, std::void_t<decltype(std::declval<const T&>().active())>> : std::true_type {};

// A pair term the case may switch off (it has active()): the loop is chosen by its switch.
template <class T>
constexpr bool switchable()
{
    return declares<T>(hook::pair) && HasActive<T>::value;
}

// The contract of one term with the scene's field view F and rate record R.
template <class T, class F, int Dim, class R>
constexpr bool checkTerm()
{
    static_assert(DeclaresName<T>::value, "a term must declare 'static constexpr const char* name'");
    static_assert(DeclaresHooks<T>::value,
                  "a term must declare 'static constexpr unsigned hooks' (hook::pair | ...)");
    static_assert(DeclaresKeywords<T>::value,
                  "a term must declare 'static std::vector<std::string> keywords()' (the "
                  "system/sphSchemes entries it reads; {} if none)");
    constexpr bool pairOk = PairCallable<T, F, PairGeometry<Dim>, R>::value;
    static_assert(!declares<T>(hook::pair) || pairOk,
                  "a term declares hook::pair but has no pair(fields, i, j, geometry, rates) "
                  "callable with the scene's field view and rate record (misspelt hook? wrong "
                  "argument types? a rate field the term does not declare?)");
    static_assert(declares<T>(hook::pair) || !pairOk,
                  "a term has a pair(...) hook but does not declare hook::pair in 'hooks'");
    static_assert(declares<T>(hook::pair) || !declares<T>(hook::needsW | hook::changesDensity),
                  "hook::needsW and hook::changesDensity qualify a pair hook: declare hook::pair");
    constexpr bool particleOk = ParticleCallable<T, R>::value;
    static_assert(!declares<T>(hook::particle) || particleOk,
                  "a term declares hook::particle but has no particle(i, rates) callable with the "
                  "scene's rate record (misspelt hook?)");
    static_assert(declares<T>(hook::particle) || !particleOk,
                  "a term has a particle(...) hook but does not declare hook::particle in 'hooks'");
    constexpr bool finishOk = FinishCallable<T, F, R>::value;
    static_assert(!declares<T>(hook::finish) || finishOk,
                  "a term declares hook::finish but has no finish(fields, i, rates) callable with "
                  "the scene's field view and rate record (misspelt hook?)");
    static_assert(declares<T>(hook::finish) || !finishOk,
                  "a term has a finish(...) hook but does not declare hook::finish in 'hooks'");
    constexpr bool checkOk = CheckCallable<T, ParticleSet<Dim>>::value;
    static_assert(!declares<T>(hook::check) || checkOk,
                  "a term declares hook::check but has no check(particles) (misspelt hook?)");
    static_assert(declares<T>(hook::check) || !checkOk,
                  "a term has a check(...) hook but does not declare hook::check in 'hooks'");
    static_assert(T::hooks != 0, "a term must declare at least one hook");
    return true;
}
} // namespace detail

template <class... Terms>
class TermList
{
    static_assert(sizeof...(Terms) <= 32, "TermList: at most 32 terms (one bit each in a mask)");

public:
    static constexpr bool needsW = (detail::declares<Terms>(hook::needsW) || ... || false);

    // The pair sums of the terms in bit set 'On' (bit k: the k-th listed term), for one loop.
    template <unsigned On>
    class ActiveTerms
    {
    public:
        explicit ActiveTerms(const TermList& list) : list_(list) {}

        // Whether a term that is on reads W(r): otherwise the loop skips the kernel value.
        static constexpr bool needsW = TermList::needsWOf(On);

        template <class F, int Dim, class R>
        SPH_ALWAYS_INLINE void pair(const F& f, std::size_t i, std::size_t j,
                                    const PairGeometry<Dim>& g, R& rates) const
        {
            list_.template pairAll<On>(f, i, j, g, rates, std::index_sequence_for<Terms...>{});
        }

        template <class F, int Dim, class R>
        SPH_ALWAYS_INLINE void densityPair(const F& f, std::size_t i, std::size_t j,
                                           const PairGeometry<Dim>& g, R& rates) const
        {
            list_.template densityPairAll<On>(f, i, j, g, rates,
                                              std::index_sequence_for<Terms...>{});
        }

    private:
        const TermList& list_;
    };

    // fn(active) with the ActiveTerms of this case's switches (see the header): the loop that
    // fn runs is compiled for exactly the terms that are on.
    template <class Fn>
    void withActive(Fn&& fn) const
    {
        dispatch<0u, 0>(fn);
    }

    // The contract of every listed term with the scene's field view F and rate record R
    // (compile time; see the header).
    template <class F, int Dim, class R>
    static constexpr bool checkContract()
    {
        return (detail::checkTerm<Terms, F, Dim, R>() && ... && true);
    }

    // The system/sphSchemes entries the listed terms read (with repeats: two terms may share one).
    static std::vector<std::string> keywords()
    {
        std::vector<std::string> all;
        (appendKeywords<Terms>(all), ...);
        return all;
    }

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

    // At set-up: every term's requirements on the particle set (hook::check).
    template <int Dim>
    void check(const ParticleSet<Dim>& ps) const
    {
        std::apply([&](const auto&... term) { (checkOne(term, ps), ...); }, terms_);
    }

    // Whether a listed term that declares the rate field Field is switched on in this case (a
    // term without active() always is): the scene then uses the field (the transport offset).
    template <int Dim, template <int> class Field>
    bool fieldActive() const
    {
        return std::apply(
            [](const auto&... term) { return (fieldActiveOne<Field<Dim>, Dim>(term) || ... || false); },
            terms_);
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
    template <class T>
    static void appendKeywords(std::vector<std::string>& all)
    {
        for (auto& k : T::keywords()) all.push_back(k);
    }

    using Tuple = std::tuple<Terms...>;
    template <std::size_t K>
    using TermAt = std::tuple_element_t<K, Tuple>;
    static constexpr unsigned allOn = sizeof...(Terms) == 32 ? ~0u : (1u << sizeof...(Terms)) - 1;

    static constexpr bool needsWOf(unsigned on)
    {
        return needsWOf(on, std::index_sequence_for<Terms...>{});
    }
    template <std::size_t... I>
    static constexpr bool needsWOf(unsigned on, std::index_sequence<I...>)
    {
        return (((on >> I) & 1u && detail::declares<Terms>(hook::needsW)) || ... || false);
    }

    // Term K onwards: a switchable term's bit from its switch, every other term's set.
    template <unsigned On, std::size_t K, class Fn>
    void dispatch(Fn& fn) const
    {
        if constexpr (K == sizeof...(Terms)) fn(ActiveTerms<On>(*this));
        else if constexpr (!detail::switchable<TermAt<K>>()) dispatch<On | (1u << K), K + 1>(fn);
        else if (std::get<K>(terms_).active()) dispatch<On | (1u << K), K + 1>(fn);
        else dispatch<On, K + 1>(fn);
    }

    template <unsigned On = allOn, class F, int Dim, class R, std::size_t... I>
    SPH_ALWAYS_INLINE void pairAll(const F& f, std::size_t i, std::size_t j,
                                   const PairGeometry<Dim>& g, R& rates,
                                   std::index_sequence<I...>) const
    {
        (pairOne<((On >> I) & 1u) != 0>(std::get<I>(terms_), f, i, j, g, rates), ...);
    }

    template <unsigned On = allOn, class F, int Dim, class R, std::size_t... I>
    SPH_ALWAYS_INLINE void densityPairAll(const F& f, std::size_t i, std::size_t j,
                                          const PairGeometry<Dim>& g, R& rates,
                                          std::index_sequence<I...>) const
    {
        (densityPairOne<((On >> I) & 1u) != 0>(std::get<I>(terms_), f, i, j, g, rates), ...);
    }

    // Term 'term' if it is on in this loop ('on') and has the hook.
    template <bool on, class T, class F, int Dim, class R>
    SPH_ALWAYS_INLINE static void pairOne(const T& term, const F& f, std::size_t i, std::size_t j,
                                          const PairGeometry<Dim>& g, R& rates)
    {
        if constexpr (on && detail::declares<T>(hook::pair)) term.pair(f, i, j, g, rates);
    }

    template <bool on, class T, class F, int Dim, class R>
    SPH_ALWAYS_INLINE static void densityPairOne(const T& term, const F& f, std::size_t i,
                                                 std::size_t j, const PairGeometry<Dim>& g, R& rates)
    {
        if constexpr (on && detail::declares<T>(hook::changesDensity)) term.pair(f, i, j, g, rates);
    }

    template <class T, int Dim>
    static void checkOne(const T& term, const ParticleSet<Dim>& ps)
    {
        if constexpr (detail::declares<T>(hook::check)) term.check(ps);
    }

    template <class Field, int Dim, class T>
    static bool fieldActiveOne(const T& term)
    {
        if constexpr (!std::is_same_v<typename detail::RateFieldOf<Dim, T>::type, Field>) return false;
        else if constexpr (detail::HasActive<T>::value) return term.active();
        else return true;
    }

    template <class T, class R>
    static void particleOne(const T& term, std::size_t i, R& rates)
    {
        if constexpr (detail::declares<T>(hook::particle)) term.particle(i, rates);
    }

    template <class T, class F, class R>
    static void finishOne(const T& term, const F& f, std::size_t i, R& rates)
    {
        if constexpr (detail::declares<T>(hook::finish)) term.finish(f, i, rates);
    }

    std::tuple<Terms...> terms_;
};

} // namespace sph::terms
