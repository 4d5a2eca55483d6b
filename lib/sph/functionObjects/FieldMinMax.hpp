// FieldMinMax: the smallest and largest value of each listed field over the material particles
// (fluid or solid; wall and ghost particles excluded), with where they are, as OpenFOAM's
// 'fieldMinMax' reports a mesh field's range. U is reported by its magnitude. One CSV,
// postProcessing/<name>/<startTime>/fieldMinMax.csv:
//
//   time,pMin,pMinX,pMinY,pMax,pMaxX,pMaxY,magUMin,magUMinX,magUMinY,magUMax,...
//
// Entry (system/controlDict, functions { minMax { ... } }):
//   type            fieldMinMax;
//   fields          (p U rho);      // any of p U rho
// Where several particles share the extreme value the location is the first of them in the
// particle order of the moment.
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"
#include "sph/io/CsvWriter.hpp"

#include <limits>
#include <utility>

namespace sph::functionObjects
{

// The particles whose fields a range or a summary is about: what the scene moves or deforms.
inline bool isMaterialParticle(int type)
{
    return type == static_cast<int>(ParticleType::Fluid) ||
           type == static_cast<int>(ParticleType::Solid) ||
           type == static_cast<int>(ParticleType::SolidFixed);
}

template <class View>
class FieldMinMax : public FunctionObject
{
public:
    static constexpr int Dim = View::dim;

    static std::vector<std::string> keys() { return {"fields"}; }

    FieldMinMax(const FunctionObjectContext& c, const View& scene)
        : FunctionObject(c), ps_(scene.particles), fields_(readParticleFields(c.dict, "fields")),
          csv_(c.timeFolder() / "fieldMinMax.csv", columns(fields_))
    {
    }

    std::string summary() const override
    {
        std::string fields;
        for (const ParticleField f : fields_) fields += " " + fieldName(f);
        return name() + " (fieldMinMax): fields" + fields + ", " + schedule().describe() +
               " -> " + csv_.path().string();
    }

    // The range of one field (U: |U|) and the first particle with each extreme; -1 if none.
    struct Range
    {
        Real min = std::numeric_limits<Real>::quiet_NaN();
        Real max = std::numeric_limits<Real>::quiet_NaN();
        long argMin = -1, argMax = -1;
    };

    static Range rangeOf(const ParticleSet<Dim>& ps, ParticleField f)
    {
        Range r;
        for (std::size_t i = 0; i < ps.realCount(); ++i)
        {
            if (!isMaterialParticle(ps.type[i])) continue;
            const Real v = f == ParticleField::p ? ps.p[i]
                           : f == ParticleField::rho ? ps.rho[i]
                                                     : ps.v[i].norm();
            if (r.argMin < 0 || v < r.min) r.min = v, r.argMin = static_cast<long>(i);
            if (r.argMax < 0 || v > r.max) r.max = v, r.argMax = static_cast<long>(i);
        }
        return r;
    }

protected:
    void write(const RunState& now) override
    {
        std::vector<double> row{now.time};
        for (const ParticleField f : fields_)
        {
            const Range r = rangeOf(ps_, f);
            for (const auto& [value, at] : {std::pair{r.min, r.argMin}, std::pair{r.max, r.argMax}})
            {
                row.push_back(value);
                for (int a = 0; a < Dim; ++a)
                    row.push_back(at < 0 ? std::numeric_limits<Real>::quiet_NaN()
                                         : ps_.x[static_cast<std::size_t>(at)][a]);
            }
        }
        csv_.row(row);
    }

private:
    static std::vector<std::string> columns(const std::vector<ParticleField>& fields)
    {
        static const char* axes[] = {"X", "Y", "Z"};
        std::vector<std::string> c{"time"};
        for (const ParticleField f : fields)
        {
            const std::string base = f == ParticleField::U ? "magU" : fieldName(f);
            for (const char* end : {"Min", "Max"})
            {
                c.push_back(base + end);
                for (int a = 0; a < Dim; ++a) c.push_back(base + end + axes[a]);
            }
        }
        return c;
    }

    const ParticleSet<Dim>& ps_;
    std::vector<ParticleField> fields_;
    io::CsvWriter csv_;
};

} // namespace sph::functionObjects
