// Example of a new function object (lib/sph/README.md): the number of particles of each type,
// postProcessing/<name>/<startTime>/particleCount.csv. Registered with one line of a run tail:
//   table.add<ParticleCount<View>>("particleCount");
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"

template <class View>
class ParticleCount : public sph::functionObjects::FunctionObject
{
public:
    static std::vector<std::string> keys() { return {}; }  // its entries besides the common ones
    ParticleCount(const sph::functionObjects::FunctionObjectContext& c, const View& scene)
        : FunctionObject(c), ps_(scene.particles),
          csv_(c.timeFolder() / "particleCount.csv", {"time", "fluid", "other"})
    {
    }
    std::string summary() const override { return name() + " (particleCount)"; }

protected:
    void write(const sph::functionObjects::RunState& now) override
    {
        double fluid = 0;
        for (std::size_t i = 0; i < ps_.realCount(); ++i)
            fluid += ps_.type[i] == static_cast<int>(sph::ParticleType::Fluid);
        csv_.row({now.time, fluid, double(ps_.realCount()) - fluid});
    }

private:
    const sph::ParticleSet<View::dim>& ps_;
    sph::io::CsvWriter csv_;
};
