// FunctionObjectTable: the run-time selection of function objects, OpenFOAM's run-time
// selection table in small: the types an application offers (a name, the entries an entry of
// that type may have, how to build one from its entry and the scene), and, from a case's
// 'functions' dictionary, the list of function objects the run executes.
//
// Usage (the run tail of an application, lib/sph/setups/FluidRunSettings.hpp):
//   FunctionObjectTable<SceneView<2, Kernel>> table;
//   table.add<Probes<View>>("probes");
//   table.add<FieldMinMax<View>>("fieldMinMax");
//   table.add<FluidMonitor<2, View>>("fluidMonitor");
//   table.addDefault("fluidMonitor", "fluidMonitor");   // on unless the case says otherwise
//   auto functions = table.create(control.functions.get(), view, caseDir, resumeAfter, &std::cout);
//
// Every entry of 'functions' must be a sub-dictionary with a known 'type' (else: "Unknown
// function object type X. Valid types are: (fieldMinMax fluidMonitor probes)") and only the
// entries its type reads (Dictionary::allowKeys), so nothing is accepted and then ignored; a
// disabled entry ('enabled no;') is checked the same way but not built. A default entry (a
// built-in monitor) is there unless the case has an entry of its name, which then replaces it
// (e.g. 'fluidMonitor { type fluidMonitor; enabled no; }' switches the monitor off).
#pragma once

#include "sph/functionObjects/FunctionObject.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <ostream>

namespace sph::functionObjects
{

template <class View>
class FunctionObjectTable
{
public:
    using Factory =
        std::function<std::unique_ptr<FunctionObject>(const FunctionObjectContext&, const View&)>;

    // A type: its word in 'type', the entries it reads besides FunctionObject::commonKeys(),
    // and how to build one.
    void add(const std::string& type, std::vector<std::string> keys, Factory make)
    {
        types_[type] = Type{std::move(keys), std::move(make)};
    }

    // A type T built as T(context, view), reading the entries T::keys().
    template <class T>
    void add(const std::string& type)
    {
        add(type, T::keys(), [](const FunctionObjectContext& c, const View& v) {
            return std::make_unique<T>(c, v);
        });
    }

    // An entry 'name { type <type>; }' that every run has unless its case has one named so.
    void addDefault(const std::string& name, const std::string& type)
    {
        defaults_.push_back({name, type});
    }

    // The valid words of 'type', sorted.
    std::vector<std::string> types() const
    {
        std::vector<std::string> t;
        for (const auto& entry : types_) t.push_back(entry.first);
        return t;
    }

    // The function objects of a run: the defaults (or the case's entries of their names) first,
    // then the case's other entries in file order. 'functions': the case's dictionary, null
    // without one. 'log': where the list is announced (only when the case has 'functions').
    FunctionObjectList create(const io::Dictionary* functions, const View& view,
                              const std::filesystem::path& caseDir, double resumeAfter,
                              std::ostream* log = nullptr) const
    {
        FunctionObjectList list;
        std::vector<std::string> caseEntries;
        if (functions)
            for (const auto& name : functions->keys())
            {
                if (!functions->isDict(name))
                    functions->fatal(name, "'" + name + "' in 'functions' must be a function "
                                           "object's sub-dictionary: " + name +
                                           " { type probes; ... }");
                caseEntries.push_back(name);
            }
        std::vector<std::string> order;
        for (const auto& d : defaults_)
        {
            order.push_back(d.name);
            if (functions && functions->found(d.name))
            {
                const io::Dictionary& entry = functions->subDict(d.name);
                if (entry.found("type") && entry.get<std::string>("type") != d.type)
                    entry.fatal("type", "the entry '" + d.name + "' replaces the built-in " +
                                            d.type + " and must have 'type " + d.type +
                                            ";' (give the other function object another name)");
            }
        }
        for (const auto& name : caseEntries)
            if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);

        std::vector<std::string> announced;
        for (const auto& name : order)
        {
            const bool given = functions && functions->found(name);
            const io::Dictionary builtIn =
                given ? io::Dictionary()
                      : io::Dictionary::fromString("type " + defaultType(name) + ";",
                                                   "(built-in function object " + name + ")");
            const io::Dictionary& entry = given ? functions->subDict(name) : builtIn;
            const auto type = entry.get<std::string>("type");
            const auto found = types_.find(type);
            if (found == types_.end())
            {
                std::string valid;
                for (const auto& t : types()) valid += (valid.empty() ? "" : " ") + t;
                entry.fatal("type", "Unknown function object type " + type +
                                        ". Valid types are: (" + valid + ")");
            }
            auto keys = FunctionObject::commonKeys();
            keys.insert(keys.end(), found->second.keys.begin(), found->second.keys.end());
            entry.allowKeys(keys);
            if (!entry.getOrDefault<bool>("enabled", true))
            {
                announced.push_back(name + " (" + type + "): disabled");
                continue;
            }
            list.add(found->second.make(FunctionObjectContext{name, entry, caseDir, resumeAfter},
                                        view));
            announced.push_back(list[list.size() - 1].summary());
        }
        if (log && functions)
        {
            *log << "Function objects:\n";
            for (const auto& line : announced) *log << "    " << line << "\n";
        }
        return list;
    }

private:
    struct Type
    {
        std::vector<std::string> keys;
        Factory make;
    };
    struct Default
    {
        std::string name, type;
    };

    std::string defaultType(const std::string& name) const
    {
        for (const auto& d : defaults_)
            if (d.name == name) return d.type;
        return {};
    }

    std::map<std::string, Type> types_;
    std::vector<Default> defaults_;
};

} // namespace sph::functionObjects
