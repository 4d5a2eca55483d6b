// FluidProperties: the fluid's physical constants, from constant/transportProperties and
// constant/equationOfState, each checked for range.
//
// Usage (constant/transportProperties):   nu 1e-6;   // [m^2/s] kinematic viscosity, > 0
//                                          rho0 1000; // [kg/m^3] reference density, > 0
// Usage (constant/equationOfState):        equationOfState Tait;
//                                          c0 0.01;   // [m/s] reference sound speed, > 0
//                                          gamma 7;   // Tait exponent, >= 1 (default 7)
//                                          p0 0;      // [Pa] background pressure, >= 0 (default 0)
#pragma once

#include "sph/eos/Tait.hpp"
#include "sph/io/CaseFiles.hpp"

namespace sph::setups
{

struct FluidProperties
{
    Real nu = 0;
    Real rho0 = 0;
    Real c0 = 0;
    Real gamma = 7;
    Real p0 = 0;

    // 'nuElsewhere': the scene gives nu another way (the periodic hill's Re); then nu may be
    // missing here and is 0 until the scene sets it.
    static FluidProperties read(io::CaseFiles& files, bool nuElsewhere = false)
    {
        FluidProperties f;
        const auto& tp = files.dict("constant/transportProperties");
        tp.allowKeys({"nu", "rho0"});
        if (!nuElsewhere || tp.found("nu")) f.nu = tp.getPositive("nu");
        f.rho0 = tp.getPositive("rho0");
        const auto& es = files.dict("constant/equationOfState");
        es.allowKeys({"equationOfState", "c0", "gamma", "p0"});
        es.getWord("equationOfState", {eos::Tait::name});
        f.c0 = es.getPositive("c0");
        if (es.found("gamma")) f.gamma = es.getInRange("gamma", 1.0, 20.0);
        if (es.found("p0")) f.p0 = es.getNonNegative("p0");
        return f;
    }

    eos::Tait tait() const { return eos::Tait(rho0, c0, gamma, p0); }
};

} // namespace sph::setups
