// The case entries of the total-Lagrangian solid (TotalLagrangianScene.hpp), for the solid
// applications that offer it: 'solidFormulation totalLagrangian;' in system/sphSchemes chooses
// it ('updatedLagrangian', the default, the seed's solid), and the terms it has no use for are
// refused rather than ignored: artificialStress (no tensile instability to stabilise), xsph,
// velocityGradient (it always uses the reference configuration's kernel-corrected gradient),
// reorderInterval (its reference neighbour lists are never re-sorted); it is stepped by
// kick-drift-kick, 'timeIntegration leapfrog;'.
#pragma once

#include "sph/io/Dictionary.hpp"

#include <string>

namespace sph::solid
{

// Whether the schemes choose the total-Lagrangian solid.
inline bool totalLagrangianChosen(const io::Dictionary& schemes)
{
    return schemes.found("solidFormulation") &&
           schemes.getWord("solidFormulation", {"updatedLagrangian", "totalLagrangian"}) ==
               "totalLagrangian";
}

// The refusals above (FatalError naming the file, line and key).
inline void checkTotalLagrangianSchemes(const io::Dictionary& s)
{
    const std::string why = " is a term of the updated-Lagrangian solid; the total-Lagrangian "
                            "solid (solidFormulation totalLagrangian) ";
    if (s.found("artificialStress"))
        s.fatal("artificialStress", "artificialStress" + why + "has no tensile instability "
                                    "to stabilise: remove the entry");
    if (s.found("xsph"))
        s.fatal("xsph", "xsph" + why + "moves particles with their own velocity only: "
                        "remove the entry");
    if (s.found("velocityGradient"))
        s.fatal("velocityGradient", "velocityGradient" + why + "always uses the reference "
                                    "configuration's kernel-corrected gradient: remove it");
    if (s.found("reorderInterval"))
        s.fatal("reorderInterval", "reorderInterval: the total-Lagrangian solid keeps its "
                                   "reference neighbour lists and never re-sorts");
    if (s.get<std::string>("timeIntegration") != "leapfrog")
        s.fatal("timeIntegration", "the total-Lagrangian solid is stepped by kick-drift-kick: "
                                   "use 'timeIntegration leapfrog;'");
}

} // namespace sph::solid
