// The per-particle rate record a scene's pair loop fills: d v/dt and d rho/dt (every scene),
// plus the fields the Model's terms declare (a term's 'template <int Dim> using Rate = ...').
// The scene composes its record from them (ComposeRates), so a scene without XSPH stores no
// XSPH velocity and a term's new field touches only its own header.
#pragma once

#include "sph/core/Types.hpp"

#include <string>
#include <type_traits>

namespace sph::terms
{

// What every scene sums for particle i over its neighbours.
template <int Dim>
struct Rates
{
    static constexpr const char* fields = "dvdt,drhodt";  // for the log's Memory line
    Vec<Dim> dvdt = Vec<Dim>::Zero();  // acceleration
    Real drhodt = 0.0;                 // density rate
};

// The smoothed velocity correction of dr/dt (XsphCorrection, seed eq. 22).
template <int Dim>
struct XsphRate
{
    static constexpr const char* fields = "xsph";  // for the log's Memory line
    Vec<Dim> xsph = Vec<Dim>::Zero();  // epsilon sum_j 2 m_j (v_j - v_i) / (rho_i + rho_j) W_ij
};

// The background-pressure acceleration a_b of the transport velocity v + dt/2 a_b
// (TransportVelocity).
template <int Dim>
struct TransportRate
{
    static constexpr const char* fields = "transport";  // for the log's Memory line
    Vec<Dim> transport = Vec<Dim>::Zero();  // - (p_b / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij
};

// The SPH velocity gradient (grad v)^{ab} = dv^a/dx^b and its kernel normalisation
// (VelocityGradient).
template <int Dim>
struct VelocityGradientRate
{
    static constexpr const char* fields = "gradV,gradVNormalisation";  // for the log's Memory line
    Tensor<Dim> gradV = Tensor<Dim>::Zero();
    Tensor<Dim> gradVNormalisation = Tensor<Dim>::Zero();  // sum_j V_j (r_j - r_i) (x) grad_i W_ij
};

// The deviatoric stress rate dS/dt (HookeJaumannRate).
template <int Dim>
struct StressRate
{
    static constexpr const char* fields = "dSdt";  // for the log's Memory line
    Tensor<Dim> dSdt = Tensor<Dim>::Zero();
};

namespace detail
{
template <class T, class = void>
struct HasRate : std::false_type {};
template <class T>
struct HasRate<T, std::void_t<typename T::template Rate<2>>> : std::true_type {};

// A pack of distinct types, built one at a time.
template <class... T>
struct TypeSet {};
template <class Set, class T>
struct AddUnique;
template <class... S, class T>
struct AddUnique<TypeSet<S...>, T>
{
    using type = std::conditional_t<(std::is_same_v<S, T> || ...), TypeSet<S...>, TypeSet<S..., T>>;
};
template <class Set, class... T>
struct Collect { using type = Set; };
template <class Set, class T, class... Rest>
struct Collect<Set, T, Rest...>
{
    using type = typename Collect<typename AddUnique<Set, T>::type, Rest...>::type;
};

template <class... S>
struct AddUnique<TypeSet<S...>, void>
{
    using type = TypeSet<S...>;  // a term without a rate field
};

template <int Dim, class Term, bool = HasRate<Term>::value>
struct RateFieldOf { using type = void; };
template <int Dim, class Term>
struct RateFieldOf<Dim, Term, true> { using type = typename Term::template Rate<Dim>; };

template <int Dim, class Set>
struct RecordFrom;
template <int Dim, class... Fields>
struct RecordFrom<Dim, TypeSet<Fields...>>
{
    struct type : Rates<Dim>, Fields...
    {
        // The names of the record's fields, for the log's Memory line.
        static std::string fieldNames()
        {
            std::string s = Rates<Dim>::fields;
            ((s += ",", s += Fields::fields), ...);
            return s;
        }
        // This record's fields of a record that has them all (a larger composition), and back.
        template <class From>
        static type of(const From& r)
        {
            type t;
            static_cast<Rates<Dim>&>(t) = r;
            ((static_cast<Fields&>(t) = r), ...);
            return t;
        }
        template <class To>
        void copyTo(To& to) const
        {
            static_cast<Rates<Dim>&>(to) = *this;
            ((static_cast<Fields&>(to) = static_cast<const Fields&>(*this)), ...);
        }
    };
};

// The set without T.
template <class Set, class T>
struct Remove;
template <class... S, class T>
struct Remove<TypeSet<S...>, T>
{
    using type =
        typename Collect<TypeSet<>, std::conditional_t<std::is_same_v<S, T>, void, S>...>::type;
};

template <int Dim, class... Terms>
using FieldsOf = typename Collect<TypeSet<>, typename RateFieldOf<Dim, Terms>::type...>::type;
} // namespace detail

// The record of Rates<Dim> plus each distinct field the terms declare (a term without a Rate
// adds nothing; two terms may share one field).
template <int Dim, class... Terms>
using ComposeRates = typename detail::RecordFrom<Dim, detail::FieldsOf<Dim, Terms...>>::type;

// The same record without the field Excluded (a field a scene keeps in a vector of its own,
// allocated only while its term is on: the XSPH correction); Record::of(r) copies the rest.
template <int Dim, class Excluded, class... Terms>
using ComposeRatesWithout = typename detail::RecordFrom<
    Dim, typename detail::Remove<detail::FieldsOf<Dim, Terms...>, Excluded>::type>::type;

} // namespace sph::terms
