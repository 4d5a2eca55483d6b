// SteadyState: decides that a driven flow has stopped changing. Over the trailing window of
// length 'window' (default one flow-through time L / U_b) every sample of the bulk velocity must
// lie within 'bulkTolerance' of its target, and the driving force and the kinetic energy must
// each vary by less than 'forceTolerance' and 'energyTolerance' of their window means. The
// criterion is stated in the case and printed in the log when it fires.
//
// Usage (constant/periodicHillProperties):
//   steadyState { window 9; bulkTolerance 0.01; forceTolerance 0.01; energyTolerance 0.005; }
//   steadyState off;   // run to endTime
#pragma once

#include "sph/core/Format.hpp"
#include "sph/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace sph::control
{

struct SteadyStateCriterion
{
    Real window = 0;
    Real bulkTolerance = 0.01;
    Real forceTolerance = 0.01;
    Real energyTolerance = 0.005;
};

class SteadyState
{
public:
    SteadyState(SteadyStateCriterion criterion, Real targetBulk)
        : c_(criterion), target_(targetBulk)
    {
    }

    // Add a sample; returns the reason the flow is steady, or "" while it is not (yet).
    std::string sample(Real time, Real bulk, Real force, Real kineticEnergy)
    {
        samples_.push_back({time, bulk, force, kineticEnergy});
        while (samples_.size() > 2 && samples_[1].time <= time - c_.window) samples_.pop_front();
        if (samples_.front().time > time - c_.window || samples_.size() < 10) return "";
        Real bulkDev = 0;
        Real fMin = samples_.front().force, fMax = fMin, fSum = 0;
        Real eMin = samples_.front().energy, eMax = eMin, eSum = 0;
        for (const auto& s : samples_)
        {
            bulkDev = std::max(bulkDev, std::abs(s.bulk - target_) / target_);
            fMin = std::min(fMin, s.force);
            fMax = std::max(fMax, s.force);
            fSum += s.force;
            eMin = std::min(eMin, s.energy);
            eMax = std::max(eMax, s.energy);
            eSum += s.energy;
        }
        const Real n = Real(samples_.size());
        const Real fVar = (fMax - fMin) / std::abs(fSum / n);
        const Real eVar = (eMax - eMin) / std::abs(eSum / n);
        if (bulkDev > c_.bulkTolerance || fVar > c_.forceTolerance || eVar > c_.energyTolerance)
            return "";
        return "steady state: over the last " + str(c_.window) + " s the bulk velocity stayed within " +
               str(100 * bulkDev) + "% of its target (allowed " + str(100 * c_.bulkTolerance) +
               "%), the force varied by " + str(100 * fVar) + "% (allowed " +
               str(100 * c_.forceTolerance) + "%) and the kinetic energy by " + str(100 * eVar) +
               "% (allowed " + str(100 * c_.energyTolerance) + "%)";
    }

private:
    struct Sample { Real time, bulk, force, energy; };
    SteadyStateCriterion c_;
    Real target_;
    std::deque<Sample> samples_;
};

} // namespace sph::control
