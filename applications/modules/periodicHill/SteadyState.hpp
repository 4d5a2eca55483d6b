// SteadyState: decides that a driven flow has stopped changing. Over the trailing window of
// length 'window' (default one flow-through time L / U_b) the mean bulk velocity must lie within
// 'bulkTolerance' of its target, and the means of the driving force and of the kinetic energy
// over the window's second half may differ from those over its first half by no more than
// 'forceTolerance' and 'energyTolerance' of the window mean. The criterion is stated in the case
// and printed in the log when it fires.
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
#include <vector>

namespace sph::modules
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
        // Means over the two halves of the window: the trend, not the step-to-step noise (the
        // force's proportional part follows the bulk velocity's particle noise, a few per cent).
        const Real middle = time - 0.5 * c_.window;
        Sample first{0, 0, 0, 0}, second{0, 0, 0, 0};
        int n1 = 0, n2 = 0;
        for (const auto& s : samples_)
        {
            Sample& half = s.time < middle ? first : second;
            (s.time < middle ? n1 : n2) += 1;
            half.bulk += s.bulk;
            half.force += s.force;
            half.energy += s.energy;
        }
        if (n1 == 0 || n2 == 0) return "";
        const Real bulkDev = std::abs((first.bulk + second.bulk) / (n1 + n2) - target_) / target_;
        const Real fMean = (first.force + second.force) / (n1 + n2);
        const Real eMean = (first.energy + second.energy) / (n1 + n2);
        const Real fVar = std::abs(second.force / n2 - first.force / n1) / std::abs(fMean);
        const Real eVar = std::abs(second.energy / n2 - first.energy / n1) / std::abs(eMean);
        if (bulkDev > c_.bulkTolerance || fVar > c_.forceTolerance || eVar > c_.energyTolerance)
            return "";
        return "steady state: over the last " + str(c_.window) + " s the mean bulk velocity is within " +
               str(100 * bulkDev) + "% of its target (allowed " + str(100 * c_.bulkTolerance) +
               "%), and between the window's halves the mean force changed by " + str(100 * fVar) +
               "% (allowed " + str(100 * c_.forceTolerance) + "%) and the mean kinetic energy by " +
               str(100 * eVar) + "% (allowed " + str(100 * c_.energyTolerance) + "%)";
    }

    // The window's samples as four arrays (time, bulk, force, energy), for checkpoints.
    std::vector<std::vector<double>> save() const
    {
        std::vector<std::vector<double>> out(4);
        for (const auto& s : samples_)
        {
            out[0].push_back(s.time);
            out[1].push_back(s.bulk);
            out[2].push_back(s.force);
            out[3].push_back(s.energy);
        }
        return out;
    }
    void restore(const std::vector<double>& t, const std::vector<double>& b,
                 const std::vector<double>& f, const std::vector<double>& e)
    {
        samples_.clear();
        for (std::size_t k = 0; k < t.size(); ++k) samples_.push_back({t[k], b[k], f[k], e[k]});
    }

private:
    struct Sample { Real time, bulk, force, energy; };
    SteadyStateCriterion c_;
    Real target_;
    std::deque<Sample> samples_;
};

} // namespace sph::modules
