// PairGeometry: what every pair term needs about particles i and j, computed once per pair
// inside the fused neighbour loop and shared by all terms of a TermList.
#pragma once

#include "sph/core/Types.hpp"

namespace sph::terms
{

template <int Dim>
struct PairGeometry
{
    Vec<Dim> rij;    // r_i - r_j (minimum image)
    Real r2;         // |r_ij|^2
    Real r;          // |r_ij|
    Vec<Dim> gradW;  // grad_i W(|r_ij|, h)
    Real W = 0;      // W(|r_ij|, h); computed only when a term that is on asks for it
};

// Per-particle sums a term list accumulates for particle i over its neighbours.
template <int Dim>
struct Rates
{
    Vec<Dim> dvdt = Vec<Dim>::Zero();   // acceleration
    Real drhodt = 0.0;                  // density rate
};

// Rates of a scene whose Model lists the XSPH correction: also the smoothed velocity
// correction of dr/dt (seed eq. 22). Only such scenes store it (16 bytes a particle in 2D).
template <int Dim>
struct RatesWithXsph : Rates<Dim>
{
    Vec<Dim> xsph = Vec<Dim>::Zero();   // epsilon sum_j 2 m_j (v_j - v_i) / (rho_i + rho_j) W_ij
};

// Rates of a scene whose Model lists the transport-velocity correction (TransportVelocity): also
// its background-pressure acceleration a_b, from which the particle's transport velocity
// v + dt/2 a_b is made. It extends the XSPH rates (the only Model that lists it, the periodic
// hill, lists XSPH too), so the scene's rates type stays one of four.
template <int Dim>
struct RatesWithTransport : RatesWithXsph<Dim>
{
    Vec<Dim> transport = Vec<Dim>::Zero();  // - (p_b / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij
};

// Rates of an elastic-solid scene (SolidScene): besides dv/dt, drho/dt and the XSPH correction,
// the SPH velocity gradient (grad v)^{ab} = dv^a/dx^b summed by VelocityGradient, and the
// deviatoric stress rate dS/dt that HookeJaumannRate derives from it.
template <int Dim>
struct SolidRates : RatesWithXsph<Dim>
{
    Tensor<Dim> gradV = Tensor<Dim>::Zero();
    Tensor<Dim> gradVNormalisation = Tensor<Dim>::Zero();  // sum_j V_j (r_j - r_i) (x) grad_i W_ij
    Tensor<Dim> dSdt = Tensor<Dim>::Zero();
};

} // namespace sph::terms
