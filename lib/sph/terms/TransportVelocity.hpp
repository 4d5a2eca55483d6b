// TransportVelocity: the background-pressure correction of the transport-velocity formulation
// (Adami, Hu & Adams 2013, J. Comput. Phys. 241, 292-307: the transport velocity and its time
// integration):
// particles are moved with a transport velocity
//   v~_i = v_i + dt/2 a_b,i,   a_b,i = - (p_b / m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij,
// V = m / rho, where the momentum velocity v keeps the physical pressure only. A constant
// background pressure p_b has no net force on a uniform particle distribution (sum_j V_j grad W
// = 0 there); where the particles bunch or open up it moves them back towards an even spacing.
// Boundary particles take part as neighbours, so the same correction keeps fluid off a wall
// whatever the sign of the flow's pressure there.
//
// Why in sphSuite (validation/periodicHill/README.md): a background pressure p0 in the equation
// of state keeps the particles regular and off the walls, but it acts in the momentum equation,
// where it made the particle lattice resist shear (the plane channel's wall force rose with p0,
// the hill's bubble shortened as the mean pressure rose). Here p_b moves particles only.
//
// The density follows the particles: ContinuityEquation uses v~ (FieldView::transportOffset) in
// place of v, the time derivative of the summation density Adami et al. use. The offset dt/2 a_b
// is of the step the integrator announces (FluidScene::beginStep).
//
// 'momentumCorrection on' adds Adami et al.'s extra momentum term for the momentum the particles carry
// across the flow as they move with v~ instead of v, (1/rho) div A with A = rho v (v~ - v):
//   (dv_i/dt)_A = (1/m_i) sum_j (V_i^2 + V_j^2) 1/2 (A_i + A_j) . grad_i W_ij,
// (A . grad W)_a = rho v_a ((v~ - v) . grad W), with the offsets of the last evaluation.
// Off by default: measured, it made things worse (the hill at h/10: profile RMS 0.043 against
// 0.020 U_b, reattachment -18.7% against -2.9%; the plane channel of the hill's walls at h/20:
// wall force +3.9% against -0.6%). A likely reason: div(rho v (v~ - v)) holds, besides the
// advection (v~ - v) . grad v the particles' drift causes, a part rho v div(v~ - v) of the size of
// the flow speed (the hill's mean flow) times the offset's divergence.
//
// Usage (system/sphSchemes):  transportVelocity { backgroundPressure 225; }   // Pa; or: off
//                             transportVelocity { backgroundPressure 225; momentumCorrection on; }
//   Adami et al. take p_b = rho0 c0^2 (their equation of state's p0 with gamma = 1).
#pragma once

#include "sph/terms/FieldView.hpp"
#include "sph/terms/PairGeometry.hpp"
#include "sph/terms/TermContext.hpp"
#include "sph/terms/TermHooks.hpp"

#include <cmath>

#include <string>
#include <vector>

namespace sph::terms
{

class TransportVelocity
{
public:
    static constexpr const char* name = "transportVelocity";
    static constexpr unsigned hooks = hook::pair;
    static std::vector<std::string> keywords() { return {"transportVelocity"}; }
    template <int D>
    using Rate = TransportRate<D>;

    explicit TransportVelocity(Real backgroundPressure, bool momentumCorrection = false)
        : pb_(backgroundPressure), momentumCorrection_(momentumCorrection)
    {
    }

    template <int Dim>
    static TransportVelocity fromCase(const TermContext<Dim>& c)
    {
        Real pb = 0;
        bool momentumCorrection = false;
        if (c.schemes && c.schemes->found("transportVelocity"))
        {
            if (c.schemes->isDict("transportVelocity"))
            {
                const auto& d = c.schemes->subDict("transportVelocity");
                d.allowKeys({"backgroundPressure", "momentumCorrection"});
                if (d.found("momentumCorrection"))
                    momentumCorrection = d.getWord("momentumCorrection", {"on", "off"}) == "on";
                pb = d.template get<double>("backgroundPressure");
                if (!(pb > 0) || !std::isfinite(pb))
                    d.fatal("backgroundPressure",
                            "'backgroundPressure' must be positive and finite (write "
                            "'transportVelocity off;' to switch the term off)");
            }
            else
            {
                c.schemes->getWord("transportVelocity", {"off"});
            }
        }
        return TransportVelocity(pb, momentumCorrection);
    }

    // R: a rate record with TransportRate (a_b) and Rates (the momentum correction's dv/dt).
    template <int Dim, class R>
    void pair(const FieldView<Dim>& f, std::size_t i, std::size_t j, const PairGeometry<Dim>& g,
              R& rates) const
    {
        if (pb_ == 0.0) return;
        const Real Vi = f.m[i] / f.rho[i];
        const Real Vj = f.m[j] / f.rho[j];
        const Real weight = (Vi * Vi + Vj * Vj) / f.m[i];
        rates.transport -= (pb_ * weight) * g.gradW;
        if (momentumCorrection_ && f.transportOffset)
            rates.dvdt += (0.5 * weight) *
                          (f.rho[i] * f.transportOffset[i].dot(g.gradW) * f.v[i] +
                           f.rho[j] * f.transportOffset[j].dot(g.gradW) * f.v[j]);
    }

    Real backgroundPressure() const { return pb_; }
    bool momentumCorrection() const { return momentumCorrection_; }
    bool active() const { return pb_ > 0; }

private:
    Real pb_;
    bool momentumCorrection_;
};

} // namespace sph::terms
