// BulkVelocityController: the body force that holds a channel's bulk velocity at its target,
// the role OpenFOAM's meanVelocityForce plays (there a pressure-gradient source corrected every
// iteration). A proportional-integral law, corrected every time step:
//   e = U_target - U_measured,   I += e dt,   f = Kp e + Ki I,
// with Kp = 2 / tau and Ki = 1 / tau^2. The bulk velocity responds to the force at once
// (dU/dt = f - drag), so the error obeys e'' + Kp e' + Ki e = 0: critically damped, settling in
// a few tau whatever the (unknown) drag of the geometry is; the integral part then IS the
// steady force, with no offset. The integral starts at the case's first guess of the force.
//
// Usage (constant/periodicHillProperties):
//   controller { timeScale 2; }   // [s] tau, > 0 (default 2 h / U_b)
#pragma once

#include "sph/core/Types.hpp"

namespace sph::modules
{

class BulkVelocityController
{
public:
    BulkVelocityController(Real target, Real timeScale, Real initialForce)
        : target_(target), kp_(2.0 / timeScale), ki_(1.0 / (timeScale * timeScale)),
          integral_(initialForce / ki_), force_(initialForce)
    {
    }

    // One correction after a step of length dt in which the bulk velocity became 'measured'.
    Real update(Real measured, Real dt)
    {
        const Real error = target_ - measured;
        integral_ += error * dt;
        force_ = kp_ * error + ki_ * integral_;
        return force_;
    }

    Real force() const { return force_; }
    Real target() const { return target_; }
    // The controller's whole state (for checkpoints).
    Real integral() const { return integral_; }
    void restore(Real integral, Real force)
    {
        integral_ = integral;
        force_ = force;
    }

private:
    Real target_, kp_, ki_, integral_, force_;
};

} // namespace sph::modules
